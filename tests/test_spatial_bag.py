"""Spatially-sensitive bags: the heat-kernel double integral, checked against the heat operator."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
import trimesh

from vhks.describe import describe
from vhks.errors import ConfigError
from vhks.spatial_bag import spatial_bag, word_groups, word_projections


def _chain(masses: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Neumann stiffness of a chain of cells, with its mass-orthonormal eigenpairs."""
    n = len(masses)
    stiffness = np.zeros((n, n))
    for i in range(n - 1):
        stiffness[[i, i + 1], [i, i + 1]] += 1.0
        stiffness[i, i + 1] = stiffness[i + 1, i] = -1.0
    values, vectors = scipy.linalg.eigh(stiffness, np.diag(masses))
    return stiffness, np.maximum(values, 0.0), vectors


def _upper(matrix: np.ndarray) -> np.ndarray:
    rows, cols = np.triu_indices(len(matrix))
    return np.where(rows == cols, 1.0, 2.0) * matrix[rows, cols]


def test_spatial_bag_is_the_double_integral_of_the_heat_operator():
    rng = np.random.default_rng(0)
    masses = rng.uniform(0.5, 1.5, 9)
    stiffness, values, vectors = _chain(masses)
    theta = rng.dirichlet(np.ones(4), size=9)
    t = 0.7
    # heat operator exp(−t M⁻¹ S) = K_t M, independent of the eigen-decomposition
    kernel_times_mass = scipy.linalg.expm(-t * np.diag(1 / masses) @ stiffness)
    expected = theta.T @ np.diag(masses) @ kernel_times_mass @ theta / masses.sum()
    bag = spatial_bag(word_projections(theta, masses, vectors), np.exp(-values * t))
    assert expected.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(bag, _upper(expected), atol=1e-6)


def test_spatial_bag_tells_arrangements_a_plain_bag_cannot():
    masses = np.ones(8)
    _, values, vectors = _chain(masses)
    one_hot = np.eye(2)
    apart = one_hot[[0, 0, 0, 0, 1, 1, 1, 1]]  # two halves
    mixed = one_hot[[0, 1, 0, 1, 0, 1, 0, 1]]  # alternating
    decays = np.exp(-values * 0.5)
    bag_apart = spatial_bag(word_projections(apart, masses, vectors), decays)
    bag_mixed = spatial_bag(word_projections(mixed, masses, vectors), decays)
    np.testing.assert_allclose(apart.sum(axis=0), mixed.sum(axis=0))  # the same plain bag
    # (F_00, F_01 + F_10, F_11): heat crosses between the words far more when they alternate
    assert bag_mixed[1] > 2 * bag_apart[1]
    assert bag_apart[0] == pytest.approx(bag_apart[2], abs=1e-6)  # mirror symmetry


def test_long_times_give_the_outer_product_of_the_bag():
    rng = np.random.default_rng(1)
    masses = rng.uniform(0.5, 1.5, 7)
    _, values, vectors = _chain(masses)
    theta = rng.dirichlet(np.ones(3), size=7)
    bag = masses @ theta / masses.sum()
    long = spatial_bag(word_projections(theta, masses, vectors), np.exp(-values * 1e6))
    np.testing.assert_allclose(long, _upper(np.outer(bag, bag)), atol=1e-6)


def test_groups_merge_words_before_the_product():
    rng = np.random.default_rng(2)
    masses = np.ones(6)
    _, values, vectors = _chain(masses)
    theta = rng.dirichlet(np.ones(4), size=6)
    groups = np.array([0, 1, 0, 1])
    merged = np.stack([theta[:, 0] + theta[:, 2], theta[:, 1] + theta[:, 3]], axis=1)
    decays = np.exp(-values * 0.3)
    grouped = spatial_bag(word_projections(theta, masses, vectors), decays, groups)
    direct = spatial_bag(word_projections(merged, masses, vectors), decays)
    np.testing.assert_allclose(grouped, direct, atol=1e-6)


def test_word_groups_cover_every_word_and_repeat():
    words = np.concatenate([np.zeros((5, 2)), np.full((5, 2), 10.0)])
    words += np.random.default_rng(3).normal(0, 0.1, words.shape)
    groups = word_groups(words, 2)
    assert groups.tolist() == [0] * 5 + [1] * 5
    np.testing.assert_array_equal(groups, word_groups(words, 2))
    with pytest.raises(ConfigError):
        word_groups(words, 11)


def test_projections_reject_mismatched_rows():
    with pytest.raises(ConfigError):
        word_projections(np.ones((3, 2)) / 2, np.ones(4), np.ones((3, 1)))


def test_kept_eigenvectors_are_mass_orthonormal_in_mesh_units():
    box = trimesh.creation.box((1.0, 1.4, 0.8))
    small = trimesh.Trimesh(box.vertices * 1e-4, box.faces)  # described rescaled, then back
    bags = []
    for mesh in (box, small):
        description = describe(mesh, keep_eigenvectors=True)
        vectors, weights = description.eigenvectors, description.weights
        gram = vectors.T @ (weights[:, None] * vectors)
        np.testing.assert_allclose(gram, np.eye(len(gram)), atol=1e-6)
        rates = description.eigenvalues * description.unit.length**2
        theta = np.stack([description.descriptor[:, 0] > np.median(description.descriptor[:, 0])])
        theta = np.stack([theta[0], ~theta[0]], axis=1).astype(float)
        bags.append(spatial_bag(word_projections(theta, weights, vectors), np.exp(-rates * 64)))
    assert describe(box).eigenvectors is None
    np.testing.assert_allclose(bags[0], bags[1], atol=1e-4)  # in the descriptor's own time unit


def test_only_descriptors_like_the_shipped_words_get_the_stored_part():
    from dataclasses import replace

    from vhks.describe import DescribeConfig
    from vhks.spatial_bag import boundary_projections, fits_shipped_words

    default = DescribeConfig(target_voxels=800, k_max=30)
    assert fits_shipped_words(default)
    others = [
        replace(default, times=(32.0, 64.0, 128.0)),
        replace(default, normalization="trace"),
        replace(default, signature="si-vhks", times=None),
        replace(default, pitch=0.1),
    ]
    assert not any(fits_shipped_words(config) for config in others)
    box = trimesh.creation.box((1.0, 0.7, 0.5))
    own = describe(box, others[0], keep_eigenvectors=True)
    with pytest.raises(ConfigError, match="shipped words"):
        boundary_projections(own)


def test_an_empty_group_still_counts_in_the_length():
    _, values, vectors = _chain(np.ones(4))
    theta = np.full((4, 2), 0.5)
    bag = spatial_bag(
        word_projections(theta, np.ones(4), vectors), np.ones(len(values)), np.array([0, 0]), 2
    )
    np.testing.assert_allclose(bag, [1.0, 0.0, 0.0], atol=1e-7)
    with pytest.raises(ConfigError):
        spatial_bag(
            word_projections(theta, np.ones(4), vectors), np.ones(len(values)), np.array([0, 2]), 2
        )
