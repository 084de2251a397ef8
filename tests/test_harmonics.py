"""Shell harmonics: invariances, and values the addition theorem gives in closed form."""

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation
from scipy.special import sph_harm_y

from vhks.errors import ConfigError
from vhks.harmonics import (
    DEGREES,
    FINE_DEGREES,
    FINE_HARMONICS_LENGTH,
    HARMONICS_LENGTH,
    SHELL_REACH,
    SHELLS,
    associated_legendre,
    shell_harmonics,
)


def _cloud(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """An irregular cloud of weighted cells: a box, a blob and a rod."""
    rng = np.random.default_rng(seed)
    centers = np.vstack(
        [
            rng.random((400, 3)) * [3.0, 1.0, 0.5],
            rng.normal([2.0, 2.0, 0.0], 0.4, (300, 3)),
            np.c_[np.linspace(-2, 0, 100), np.zeros(100), np.zeros(100)],
        ]
    )
    return centers, rng.random(len(centers)) + 0.5


def test_the_recurrence_gives_scipys_spherical_harmonics_and_they_are_orthonormal() -> None:
    rng = np.random.default_rng(4)
    cosine = np.r_[-1.0, 1.0, 0.0, rng.uniform(-1, 1, 200)]
    polar, azimuth = np.arccos(cosine), rng.uniform(-np.pi, np.pi, len(cosine))
    orders = list(associated_legendre(cosine, FINE_DEGREES))
    assert [o.shape for o in orders] == [(len(cosine), FINE_DEGREES - m) for m in range(12)]
    for order, legendre in enumerate(orders):
        for degree in range(order, FINE_DEGREES):
            expected = sph_harm_y(degree, order, polar, azimuth)
            ours = legendre[:, degree - order] * np.exp(1j * order * azimuth)
            np.testing.assert_allclose(ours, expected, atol=1e-12)
    # Gauss–Legendre in cos θ integrates P̄_l^m P̄_k^m exactly: 2π ∫ P̄_l^m P̄_k^m = δ_lk
    nodes, weights = np.polynomial.legendre.leggauss(FINE_DEGREES + 1)
    for legendre in associated_legendre(nodes, FINE_DEGREES):
        gram = 2 * np.pi * legendre.T @ (weights[:, None] * legendre)
        np.testing.assert_allclose(gram, np.eye(len(gram)), atol=1e-12)


def test_rigid_motions_reflections_and_scale_leave_the_harmonics_unchanged() -> None:
    centers, mass = _cloud()
    reference = shell_harmonics(centers, mass)
    assert reference.shape == (HARMONICS_LENGTH,) and reference.sum() == pytest.approx(1.0)
    rotation = Rotation.random(random_state=3).as_matrix()
    moved = 2.5 * centers @ rotation.T + [10.0, -4.0, 7.0]
    np.testing.assert_allclose(shell_harmonics(moved, 3.0 * mass), reference, atol=1e-12)
    mirrored = centers * [-1.0, 1.0, 1.0]
    np.testing.assert_allclose(shell_harmonics(mirrored, mass), reference, atol=1e-12)
    other = shell_harmonics(*_cloud(seed=1))
    assert np.abs(other - reference).sum() > 0.05


def test_more_degrees_keep_the_lower_ones_and_their_invariances() -> None:
    centers, mass = _cloud()
    fine = shell_harmonics(centers, mass, FINE_DEGREES)
    assert fine.shape == (FINE_HARMONICS_LENGTH,) and fine.sum() == pytest.approx(1.0)
    # each degree's energy does not depend on how many degrees are kept: only the sum
    # the amplitudes are divided by does
    lower = fine.reshape(SHELLS, FINE_DEGREES)[:, :DEGREES]
    np.testing.assert_allclose(
        (lower / lower.sum()).ravel(), shell_harmonics(centers, mass), atol=1e-12
    )
    assert fine.reshape(SHELLS, FINE_DEGREES)[:, DEGREES:].sum() > 0.05
    moved = 0.3 * centers @ Rotation.random(random_state=4).as_matrix().T - [1.0, 2.0, 3.0]
    np.testing.assert_allclose(shell_harmonics(moved, mass, FINE_DEGREES), fine, atol=1e-12)
    with pytest.raises(ConfigError, match="at least one degree"):
        shell_harmonics(centers, mass, 0)


@pytest.mark.parametrize("kept", [DEGREES, FINE_DEGREES])
def test_two_antipodal_masses_give_the_addition_theorems_energies(kept: int) -> None:
    # Σ_m |Σ_i w_i Y_lm(x_i)|² = Σ_ij w_i w_j (2l+1)/4π P_l(x_i·x_j): for two halves at
    # opposite poles (2l+1)/4π for even l and 0 for odd l, at RMS radius 1
    amplitudes = shell_harmonics(np.array([[0, 0, 1.0], [0, 0, -1.0]]), np.ones(2), kept)
    grid = amplitudes.reshape(SHELLS, kept)
    position = 1.0 / SHELL_REACH * SHELLS - 0.5
    inner = int(position)
    outer_share = position - inner
    degrees = np.arange(kept)
    energy = np.where(degrees % 2 == 0, (2 * degrees + 1) / (4 * np.pi), 0.0)
    expected = np.zeros((SHELLS, kept))
    expected[inner] = (1 - outer_share) * np.sqrt(energy)
    expected[inner + 1] = outer_share * np.sqrt(energy)
    np.testing.assert_allclose(grid, expected / expected.sum(), atol=1e-12)


def test_a_ball_of_cubic_cells_has_no_energy_in_degrees_its_symmetry_forbids() -> None:
    # a ball cut from the cubic grid keeps the cube's symmetry: its mass on every
    # sphere has no harmonics of degree 1, 2, 3, 5 or 7; degrees 0, 4 and 6 remain
    axis = np.arange(-12, 13)
    cells = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
    cells = cells[np.linalg.norm(cells, axis=1) <= 12].astype(float)
    grid = shell_harmonics(cells, np.ones(len(cells))).reshape(SHELLS, DEGREES)
    assert np.all(grid[:, [1, 2, 3, 5, 7]] < 1e-9)
    assert grid[:, 0].sum() > 0.5 and grid[:, 4].max() > 1e-4
    # the cube's even invariants go on at 8 and 10; odd degrees stay empty
    fine = shell_harmonics(cells, np.ones(len(cells)), FINE_DEGREES).reshape(SHELLS, -1)
    assert np.all(fine[:, [1, 2, 3, 5, 7, 9, 11]] < 1e-9)
    assert fine[:, 8].max() > 1e-4 and fine[:, 10].max() > 1e-4


def test_the_harmonics_of_a_described_solid_tell_a_plate_from_a_rod() -> None:
    from vhks.describe import describe
    from vhks.recipe import global_parts

    def part(mesh: trimesh.Trimesh) -> np.ndarray:
        return global_parts(mesh, describe(mesh), ("harmonics",))["harmonics"]

    plate, rod = trimesh.creation.box((2.0, 2.0, 0.2)), trimesh.creation.box((2.0, 0.3, 0.3))
    turned = plate.copy().apply_transform(trimesh.transformations.rotation_matrix(0.7, [1, 1, 0]))
    reference = part(plate)
    noise = np.abs(part(turned) - reference).sum()
    assert noise < 0.1 * np.abs(part(rod) - reference).sum()
    directional = np.arange(HARMONICS_LENGTH) % DEGREES > 0
    assert np.abs(part(rod) - reference)[directional].sum() > 10 * noise


def test_a_cell_next_to_the_centroid_moves_the_harmonics_continuously() -> None:
    # a symmetric ball puts its centroid on a cell; nudging that cell's mass shifts the
    # centroid by a hair and must not hand the cell a full-weight random direction
    axis = np.arange(-6, 7)
    cells = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
    cells = cells[np.linalg.norm(cells, axis=1) <= 6].astype(float)
    mass = np.ones(len(cells))
    reference = np.sqrt(shell_harmonics(cells, mass))

    def change(nudge: float) -> float:  # as recipes compare the part: square roots
        nudged = mass.copy()
        nudged[np.argmin(np.linalg.norm(cells - [1, 0, 0], axis=1))] += nudge
        return float(np.abs(np.sqrt(shell_harmonics(cells, nudged)) - reference).sum())

    # without the fade, the centre cell's direction alone moves the part by about 0.015
    # at any nudge; a switch at a fixed radius, by 0.34 once the nudge passes it
    assert change(1e-8) < 1e-3 and change(1e-4) < 0.02


def test_one_point_gives_the_centre_shell_and_no_mass_is_refused() -> None:
    from vhks.errors import MeshError

    point = shell_harmonics(np.full((3, 3), 7.0), np.array([0.1, 0.2, 0.3]))
    np.testing.assert_allclose(point, np.eye(HARMONICS_LENGTH)[0], atol=1e-12)
    with pytest.raises(MeshError):
        shell_harmonics(np.zeros((2, 3)), np.zeros(2))
    with pytest.raises(MeshError):
        shell_harmonics(np.array([[0, 0, np.nan]]), np.ones(1))
    with pytest.raises(MeshError):
        shell_harmonics(np.eye(3), np.array([1.0, 1.0, -0.5]))


def test_a_cloud_far_from_the_origin_or_tiny_keeps_its_harmonics() -> None:
    centers, mass = _cloud()
    reference = shell_harmonics(centers, mass)
    for moved in (centers + 1e9, centers * 1e-200, centers * 1e150):
        np.testing.assert_allclose(shell_harmonics(moved, mass), reference, atol=1e-6)


def test_solid_of_gives_the_cells_describe_gives() -> None:
    from vhks.describe import describe, solid_of
    from vhks.mesh import unit_scale

    # a mesh too small to run on as given: describe scales it by a power of two
    mesh = trimesh.creation.box((2e-5, 1e-5, 6e-6))
    scale = unit_scale(mesh)
    assert scale != 1.0
    description, solid = describe(mesh), solid_of(mesh)
    np.testing.assert_array_equal(solid.voxels, description.voxels)
    # the solid's lengths are the mesh's times the scale, its masses the scale cubed
    assert solid.pitch == pytest.approx(scale * description.pitch, rel=1e-12)
    np.testing.assert_allclose(solid.origin, scale * description.origin, rtol=1e-12)
    np.testing.assert_allclose(solid.mass, scale**3 * description.weights, rtol=1e-12)
    np.testing.assert_allclose(
        shell_harmonics(solid.voxels, solid.mass),
        shell_harmonics(description.voxels, description.weights),
        atol=1e-14,
    )
