"""Shell harmonics: invariances, and values the addition theorem gives in closed form."""

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from vhks.harmonics import DEGREES, HARMONICS_LENGTH, SHELL_REACH, SHELLS, shell_harmonics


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


def test_two_antipodal_masses_give_the_addition_theorems_energies() -> None:
    # Σ_m |Σ_i w_i Y_lm(x_i)|² = Σ_ij w_i w_j (2l+1)/4π P_l(x_i·x_j): for two halves at
    # opposite poles (2l+1)/4π for even l and 0 for odd l, at RMS radius 1
    amplitudes = shell_harmonics(np.array([[0, 0, 1.0], [0, 0, -1.0]]), np.ones(2))
    grid = amplitudes.reshape(SHELLS, DEGREES)
    position = 1.0 / SHELL_REACH * SHELLS - 0.5
    inner = int(position)
    outer_share = position - inner
    degrees = np.arange(DEGREES)
    energy = np.where(degrees % 2 == 0, (2 * degrees + 1) / (4 * np.pi), 0.0)
    expected = np.zeros((SHELLS, DEGREES))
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
