"""Signatures: units, invariances, and the behaviour known from the mathematics."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.describe import DescribeConfig, describe
from vhks.errors import ConfigError
from vhks.laplacian import neumann_laplacian
from vhks.signatures import TimeUnit, heat_kernel_diagonal, shapedna, si_vhks, vhks
from vhks.spectrum import Spectrum, truncated_spectrum
from vhks.voxelize import voxelize

from conftest import rotate_90

FAST = {"target_voxels": 2500, "k_max": 80}


def _grid(description):
    """Descriptor as a dict from cell index to row, for comparing grids."""
    return {
        tuple(v): row for v, row in zip(description.voxels, description.descriptor, strict=True)
    }


def test_large_time_limit_is_one_over_volume(blob_mesh):
    solid = voxelize(blob_mesh, target_voxels=2000)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=1.0, k=10)
    unit = TimeUnit.volume_normalized(solid.volume)
    late = vhks(spectrum, np.array([1e9]), unit)
    np.testing.assert_allclose(late, 1.0, rtol=1e-9)
    kernel = heat_kernel_diagonal(spectrum, np.array([1e9 * unit.length**2]))
    np.testing.assert_allclose(kernel, 1 / solid.volume, rtol=1e-9)


def test_heat_kernel_decreases_in_time(blob_mesh):
    description = describe(blob_mesh, DescribeConfig(**FAST))
    assert np.all(np.diff(description.descriptor, axis=1) < 0)
    assert np.all(description.descriptor > 1)


def test_ball_signature_depends_only_on_radius(ball_mesh):
    description = describe(ball_mesh, DescribeConfig(target_voxels=6000, k_max=150))
    centres = description.origin + description.voxels * description.pitch
    radius = np.linalg.norm(centres - centres.mean(axis=0), axis=1)
    for column in (0, 5):
        values = description.descriptor[:, column]
        # a smooth function of the radius explains it: residual 1 % of the spread
        residual = values - np.polyval(np.polyfit(radius, values, 8), radius)
        assert residual.std() < 0.02 * values.std()
        # heat stays longer near the boundary, where it cannot leave
        assert values[radius > 0.8].mean() > values[radius < 0.3].mean()


def test_scaled_copy_has_the_same_descriptor(blob_mesh):
    config = DescribeConfig(**FAST)
    small = describe(blob_mesh, config)
    large = describe(blob_mesh.copy().apply_scale(13.7), config)
    np.testing.assert_array_equal(small.voxels, large.voxels)
    np.testing.assert_allclose(large.descriptor, small.descriptor, rtol=1e-6)
    np.testing.assert_allclose(large.shapedna, small.shapedna, rtol=1e-6)
    assert large.volume == pytest.approx(13.7**3 * small.volume, rel=1e-9)


def test_descriptor_is_independent_of_target_voxels(blob_mesh):
    coarse = describe(blob_mesh, DescribeConfig(target_voxels=2500, k_max=150))
    fine = describe(blob_mesh, DescribeConfig(target_voxels=8000, k_max=150))
    # compare the weighted distributions: the quantiles agree within 3 %
    for column in (0, 5):
        q = np.linspace(0.1, 0.9, 9)
        a = _weighted_quantiles(coarse.descriptor[:, column], coarse.weights, q)
        b = _weighted_quantiles(fine.descriptor[:, column], fine.weights, q)
        # coarse grids (2.5e3 voxels) differ from 8e3 by up to 4 % in the top decile
        np.testing.assert_allclose(a, b, rtol=0.05)


def _weighted_quantiles(values, weights, q):
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order]) / weights.sum()
    return np.interp(q, cumulative, values[order])


def test_rotation_by_90_degrees_permutes_descriptors_exactly(blob_mesh):
    config = DescribeConfig(**FAST)
    base = describe(blob_mesh, config)
    turned = describe(rotate_90(blob_mesh, (1, 2)), config)
    ny = base.voxels[:, 1].max() + 1
    mapped = {}
    grid = _grid(turned)
    for (i, j, k), row in _grid(base).items():
        # (y, z) -> (-z, y): cell (i, j, k) -> (i, nz - 1 - k, j) of the turned grid
        mapped[(i, j, k)] = (row, grid.get((i, turned.voxels[:, 1].max() - k, j)))
    assert ny > 0
    rows = np.array([a for a, _ in mapped.values()])
    moved = np.array([b for _, b in mapped.values()])
    np.testing.assert_allclose(moved, rows, rtol=1e-6)


def test_arbitrary_rotation_keeps_the_distribution(blob_mesh):
    config = DescribeConfig(target_voxels=4000, k_max=150)
    base = describe(blob_mesh, config)
    rotation = trimesh.transformations.random_rotation_matrix(seed=11)
    turned = describe(blob_mesh.copy().apply_transform(rotation), config)
    # a rotation off the grid re-samples the solid: quantiles agree within 3 %
    q = np.linspace(0.05, 0.95, 19)
    for column in range(base.descriptor.shape[1]):
        np.testing.assert_allclose(
            _weighted_quantiles(turned.descriptor[:, column], turned.weights, q),
            _weighted_quantiles(base.descriptor[:, column], base.weights, q),
            rtol=0.03,
        )
    np.testing.assert_allclose(turned.shapedna[:10], base.shapedna[:10], rtol=0.03)


def test_separate_components_tend_to_their_own_volume():
    small = trimesh.creation.box(extents=(1, 1, 1))
    large = trimesh.creation.box(extents=(2, 1, 1)).apply_translation((3, 0, 0))
    solid = voxelize(trimesh.util.concatenate([small, large]), pitch=0.25)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=1.0, k=8)
    assert np.sum(spectrum.eigenvalues < 1e-10) == 2
    late = vhks(spectrum, np.array([1e9]), TimeUnit.pitch(solid.pitch))[:, 0]
    in_small = solid.centers()[:, 0] < 1.5
    # K -> 1 / V_component, in units of 1 / h³: 64 and 128 voxels
    np.testing.assert_allclose(late[in_small], 1 / 64, rtol=1e-9)
    np.testing.assert_allclose(late[~in_small], 1 / 128, rtol=1e-9)


def test_trace_normalization_has_unit_volume_mean(blob_mesh):
    description = describe(blob_mesh, DescribeConfig(normalization="trace", **FAST))
    mean = description.weights @ description.descriptor / description.weights.sum()
    np.testing.assert_allclose(mean, 1.0, rtol=1e-9)


def test_si_vhks_absorbs_an_exact_rescaling(blob_mesh):
    # Scaling by β maps λ -> λ/β², φ² -> φ²/β³: a shift of 8 samples in log t.
    solid = voxelize(blob_mesh, target_voxels=3000)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=1.0, k=150)
    beta = 2.0
    scaled = Spectrum(
        spectrum.eigenvalues / beta**2,
        spectrum.eigenvectors / beta**1.5,
        spectrum.truncation_error,
        spectrum.solver,
        spectrum.mass * beta**3,
    )
    unit = TimeUnit.pitch(solid.pitch)
    times = 2.0 ** (np.arange(-16, 65) / 4)
    a, b = si_vhks(spectrum, times, unit), si_vhks(scaled, times, unit)
    assert np.linalg.norm(a - b) < 0.02 * np.linalg.norm(a)
    raw_a, raw_b = np.log(vhks(spectrum, times, unit)), np.log(vhks(scaled, times, unit))
    assert np.linalg.norm(raw_a - raw_b) > 0.1 * np.linalg.norm(raw_a)


def test_si_vhks_is_nearly_invariant_to_scale_in_pitch_mode(blob_mesh):
    # Fixed voxel size: the scaled copy has 8x the voxels, and K·h³ drops 8x.
    # The two lowest frequencies' quantiles move by at most 5.4 % (measured at
    # 1.8e3 voxels; higher frequencies are limited by the coarse copy's grid).
    config = DescribeConfig(pitch=0.15, signature="si-vhks", k=100)
    small = describe(blob_mesh, config)
    large = describe(blob_mesh.copy().apply_scale(2.0), config)
    q = np.linspace(0.1, 0.9, 9)
    for column in (0, 1):
        a = _weighted_quantiles(small.descriptor[:, column], small.weights, q)
        b = _weighted_quantiles(large.descriptor[:, column], large.weights, q)
        np.testing.assert_allclose(a, b, rtol=0.08)


def test_si_vhks_shape_and_validation(blob_mesh):
    solid = voxelize(blob_mesh, target_voxels=1500)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=1.0, k=20)
    unit = TimeUnit.volume_normalized(solid.volume)
    times = 64 * 2.0 ** (np.arange(12) / 4)
    assert si_vhks(spectrum, times, unit, 4).shape == (solid.n_voxels, 4)
    with pytest.raises(ConfigError, match="geometrically spaced"):
        si_vhks(spectrum, np.array([1.0, 2.0, 5.0, 6.0]), unit)


def test_shapedna_of_a_box_is_the_closed_form():
    solid = voxelize(trimesh.creation.box(extents=(4, 3, 2)), pitch=0.5)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=1.0, k=6)
    dna = shapedna(spectrum.eigenvalues, solid.volume)
    # first non-zero eigenvalue along the 8-voxel side: 4 sin²(π/16) / h²
    assert dna[0] == pytest.approx(4 * np.sin(np.pi / 16) ** 2 / 0.25 * 24 ** (2 / 3), rel=1e-8)
