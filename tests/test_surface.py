"""Surface HKS baseline: the cotangent Laplacian against the sphere's known spectrum."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.surface import cotangent_laplacian, surface_hks


@pytest.fixture(scope="module")
def sphere():
    return trimesh.creation.icosphere(subdivisions=4, radius=2.0)


def test_cotangent_operator_is_symmetric_with_constant_kernel(sphere):
    stiffness, mass = cotangent_laplacian(sphere)
    assert abs(stiffness - stiffness.T).max() < 1e-12
    np.testing.assert_allclose(stiffness @ np.ones(len(mass)), 0, atol=1e-10)
    assert mass.sum() == pytest.approx(sphere.area, rel=1e-12)


def test_sphere_spectrum_is_l_times_l_plus_one(sphere):
    description = surface_hks(sphere, k=25)
    values = description.eigenvalues * 2.0**2  # radius 2
    assert abs(values[0]) < 1e-8
    # l = 1, 2, 3 with multiplicities 3, 5, 7
    np.testing.assert_allclose(values[1:4], 2.0, rtol=0.01)
    np.testing.assert_allclose(values[4:9], 6.0, rtol=0.01)
    np.testing.assert_allclose(values[9:16], 12.0, rtol=0.01)


def test_hks_of_a_sphere_is_uniform_and_scale_free(sphere):
    # 64 = 8² pairs: complete groups l = 0 … 7, whose φ² sum to a constant
    # (the addition theorem); a cut inside a group would not be uniform
    small = surface_hks(sphere, k=64)
    big = surface_hks(sphere.copy().apply_scale(3.5), k=64)
    spread = small.descriptor.std(axis=0) / small.descriptor.mean(axis=0)
    assert np.all(spread < 0.02)
    np.testing.assert_allclose(big.descriptor, small.descriptor, rtol=1e-6)
    assert big.area == pytest.approx(3.5**2 * small.area, rel=1e-9)
