"""Thickness distribution and the inside/outside D2: exact depths, known distributions."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks import voxelize as voxelize_module
from vhks.errors import MeshError
from vhks.shape_distribution import INOUT_BINS, d2_inside_outside
from vhks.thickness import (
    DEPTH_SPREAD,
    THICKNESS_REACH,
    cell_depths,
    spread_histogram,
    thickness_histogram,
)
from vhks.voxelize import any_marked, find_cells, voxelize


def _cube_cells(n: int) -> np.ndarray:
    axis = np.arange(n)
    return np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)


def test_a_full_cube_of_cells_has_its_depths_to_the_nearest_face() -> None:
    n = 7
    cells = _cube_cells(n)
    depths = cell_depths(cells, np.ones(len(cells)))
    to_face = np.minimum(cells + 1, n - cells).min(axis=1) - 0.5
    np.testing.assert_allclose(depths, to_face)


def test_cells_below_half_full_lie_at_half_their_fill() -> None:
    cells = _cube_cells(3)
    fill = np.ones(len(cells))
    fill[0] = 0.4
    depths = cell_depths(cells, fill)
    assert depths[0] == pytest.approx(0.2)
    # the corner's neighbours now see it as outside: one cell away, less half a cell
    neighbours = np.abs(cells - cells[0]).sum(axis=1) == 1
    np.testing.assert_allclose(depths[neighbours], 0.5)


def test_a_depth_moves_continuously_as_the_boundary_crosses_a_cell() -> None:
    # a column 5 cells high whose top cell fills from 0.3 to 0.7: the boundary, a
    # face-parallel plane, rises through it, and every depth rises with it
    cells = np.array([[0, 0, z] for z in range(5)])
    top = []
    for f in np.linspace(0.3, 0.7, 9):
        fill = np.ones(5)
        fill[-1] = f
        depths = cell_depths(cells, fill)
        # in a column one cell wide the sides are a cell's half away: depth ½ for all but
        # the top, whose volume lies f/2 deep on average
        np.testing.assert_allclose(depths[:-1], 0.5)
        top.append(depths[-1])
    np.testing.assert_allclose(top, 0.5 * np.linspace(0.3, 0.7, 9))
    # a slab: a full layer below a layer of fill f lies 1 + f − ½ below the boundary
    cells = _cube_cells(5)
    for f in (0.45, 0.5, 0.55):
        fill = np.where(cells[:, 2] == 4, f, 1.0)
        depths = cell_depths(cells, fill)
        middle = np.all(cells == [2, 2, 3], axis=1)
        assert depths[middle][0] == pytest.approx(min(0.5 + f, 2.5))


def test_a_turned_box_keeps_its_thickness() -> None:
    box = trimesh.creation.box((2.0, 1.0, 1.0))
    turned = box.copy().apply_transform(trimesh.transformations.rotation_matrix(0.3, [0.3, 0.2, 1]))
    other = trimesh.creation.box((2.0, 1.2, 0.8))
    parts = []
    for mesh in (box, turned, other):
        solid = voxelize(mesh)
        parts.append(
            np.sqrt(thickness_histogram(solid.voxels, solid.fill * solid.pitch**3, solid.pitch))
        )
    moved, apart = np.abs(parts[0] - parts[1]).sum(), np.abs(parts[0] - parts[2]).sum()
    assert moved < 0.035 and apart > 5 * moved


def test_the_depth_search_is_exact_however_many_rounds_it_takes() -> None:
    from vhks.thickness import _least_offset_distances

    rng = np.random.default_rng(7)
    # a sphere of centres around the points, at nearly one distance: the nearest few
    # need not settle a point
    directions = rng.normal(size=(3000, 3))
    centres = 20 * directions / np.linalg.norm(directions, axis=1, keepdims=True)
    centres = np.concatenate([centres, rng.uniform(-25, 25, size=(500, 3))])
    offsets = rng.uniform(-0.5, 0.5, len(centres))
    points = rng.uniform(-3, 3, size=(400, 3))
    brute = (np.linalg.norm(points[:, None] - centres[None], axis=2) + offsets).min(axis=1)
    np.testing.assert_allclose(_least_offset_distances(points, centres, offsets), brute)


@pytest.mark.parametrize(
    ("grid_cells_per_cell", "largest_grid"), [(64, 1 << 24), (1, 1 << 24), (64, 30_000)]
)
def test_the_lattice_depth_search_is_exact_on_a_round_solid(
    monkeypatch: pytest.MonkeyPatch, grid_cells_per_cell: int, largest_grid: int
) -> None:
    # a ball of cells with random fills in its outer layers: the centre's depth needs
    # vectors past the first reach (the grid is padded again); a grid of one cell per
    # cell is too small, so every cell goes to the k-d tree; and a cap between the first
    # padded grid (27³ cells) and the second (35³) sends the cells left after the first
    # reach to the tree
    from vhks import thickness
    from vhks.thickness import _lattice_least_offset_distances, crossed_cells

    monkeypatch.setattr(thickness, "GRID_CELLS_PER_CELL", grid_cells_per_cell)
    monkeypatch.setattr(thickness, "DENSE_LOOKUP_CELLS", largest_grid)
    rng = np.random.default_rng(3)
    axis = np.arange(-9, 10)
    grid = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    radius = np.linalg.norm(grid, axis=1)
    cells = grid[radius <= 8.5]
    fill = np.where(np.linalg.norm(cells, axis=1) > 6.5, rng.uniform(0.05, 1.0, len(cells)), 1.0)
    centres, offsets = crossed_cells(cells, fill)
    found = _lattice_least_offset_distances(cells, centres, offsets)
    brute = (np.linalg.norm(cells[:, None] - centres[None], axis=2) + offsets).min(axis=1)
    np.testing.assert_allclose(found, brute, rtol=0, atol=1e-12)
    assert brute.max() > thickness.FIRST_REACH  # the search went past its first reach


def test_an_empty_set_of_cells_has_no_depths() -> None:
    assert cell_depths(np.empty((0, 3), dtype=int), np.empty(0)).shape == (0,)


def test_a_ball_has_the_volume_fraction_of_its_depth_shells() -> None:
    # the volume within depth d of a ball of radius R is 1 − (1 − d/R)³ of it
    ball = trimesh.creation.icosphere(subdivisions=5, radius=1.0)
    solid = voxelize(ball, target_voxels=30_000)
    weights = solid.fill * solid.pitch**3
    histogram = thickness_histogram(solid.voxels, weights, solid.pitch)
    radius = (4 * np.pi / 3) ** (-1 / 3)  # R in cube roots of the volume
    edges = np.linspace(0, THICKNESS_REACH, len(histogram) + 1)[1:-1]
    expected = 1 - (1 - edges / radius) ** 3
    # depths are resolved to half a cell and spread by a Gaussian of DEPTH_SPREAD cells,
    # which moves a depth by σ√(2/π) on average; the fraction grows at most 3/R per unit
    cell = solid.pitch / float(weights.sum()) ** (1 / 3)
    shift = (0.5 + DEPTH_SPREAD * np.sqrt(2 / np.pi)) * cell
    error = np.abs(np.cumsum(histogram)[:-1] - expected).max()
    assert error <= 3 / radius * shift
    deeper = (1 - THICKNESS_REACH / radius) ** 3  # the last bin holds the deeper volume
    assert abs(histogram[-1] - deeper) <= 3 / radius * shift


def test_the_thickness_distribution_ignores_the_scale_and_the_position() -> None:
    rng = np.random.default_rng(0)
    cells = _cube_cells(6)[rng.random(216) < 0.8]
    fill = rng.uniform(0.2, 1.0, len(cells))
    first = thickness_histogram(cells, fill * 0.1**3, 0.1)
    second = thickness_histogram(cells + 40, fill * 3.0**3, 3.0)
    np.testing.assert_allclose(first, second)
    assert first.sum() == pytest.approx(1.0)


def test_a_solid_without_volume_is_refused() -> None:
    with pytest.raises(MeshError, match="no volume"):
        thickness_histogram(_cube_cells(2), np.zeros(8), 1.0)


def test_a_spread_histogram_shares_a_value_as_its_gaussian_does() -> None:
    # the tails beyond 0 and 1 fold into the end bins
    histogram = spread_histogram(np.array([0.25]), np.array([2.0]), 4, 1.0, spread=0.1)
    # below 0.25 (the tail below 0 included): half; from 0.25 to 0.5, 2.5 σ: erf(2.5/√2)/2
    erf_25 = 0.9875806693484477
    np.testing.assert_allclose(histogram[:2], [0.5, 0.5 * erf_25], rtol=1e-9)
    np.testing.assert_allclose(histogram[2:].sum(), 0.5 * (1 - erf_25), rtol=1e-9)
    assert histogram.sum() == pytest.approx(1.0)


def test_find_cells_gives_the_row_of_each_cell_and_minus_one_elsewhere() -> None:
    cells = np.array([[0, 0, 0], [2, 1, 0], [5, 5, 5]])
    found = find_cells(cells, np.array([[5, 5, 5], [0, 0, 0], [1, 1, 1], [2, 1, 0], [-3, 9, 0]]))
    np.testing.assert_array_equal(found, [2, 0, -1, 1, -1])
    # points far outside the cells' box are none of them (no wrapped keys)
    far = np.array([[0, 2**32 - 1, 2**32 - 1], [7, 0, 0], [-(2**40), 0, 0]])
    np.testing.assert_array_equal(find_cells(cells, far), [-1, -1, -1])
    assert find_cells(cells, np.empty((0, 3), dtype=int)).shape == (0,)


def test_any_marked_looks_up_a_dense_grid_as_it_searches_the_cells(monkeypatch) -> None:
    rng = np.random.default_rng(4)
    cells = np.unique(rng.integers(0, 12, size=(600, 3)), axis=0)
    marked = rng.random(len(cells)) < 0.5
    points = np.concatenate([rng.integers(-3, 15, size=(3000, 3)), [[2**40, 0, 0]]])
    steps = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    steps = np.concatenate([steps, [[-2, 0, 1], [0, -1, -1]]])  # steps either way
    dense = any_marked(cells, marked, points, steps)
    monkeypatch.setattr(voxelize_module, "DENSE_LOOKUP_CELLS", 0)
    searched = any_marked(cells, marked, points, steps)
    np.testing.assert_array_equal(dense, searched)
    # by hand: a point is flagged when a marked cell lies at one of its steps
    wanted = {tuple(c) for c in cells[marked]}
    expected = [any(tuple(p + s) in wanted for s in steps) for p in points]
    np.testing.assert_array_equal(dense, expected)
    assert not any_marked(cells, np.zeros(len(cells), bool), points, steps).any()


def test_a_histogram_without_weight_is_refused() -> None:
    with pytest.raises(MeshError, match="positive sum"):
        spread_histogram(np.array([0.1, 0.2]), np.zeros(2), bins=4, reach=1.0, spread=0.1)


def _in_boxes(centres: list[np.ndarray]):
    def contains(points: np.ndarray) -> np.ndarray:
        return np.any([np.all(np.abs(points - c) <= 1 + 1e-9, axis=1) for c in centres], axis=0)

    return contains


def test_the_segments_of_a_convex_solid_all_run_inside() -> None:
    cube = trimesh.creation.box(extents=(2, 2, 2))
    histogram = d2_inside_outside(cube, _in_boxes([np.zeros(3)]))
    assert histogram.shape == (3 * INOUT_BINS,)
    assert histogram[:INOUT_BINS].sum() == pytest.approx(1.0)


def test_two_apart_cubes_draw_half_their_pairs_across_the_gap() -> None:
    centres = [np.zeros(3), np.array([10.0, 0, 0])]
    boxes = trimesh.util.concatenate(
        [trimesh.creation.box(extents=(2, 2, 2)).apply_translation(c) for c in centres]
    )
    inside, outside, mixed = d2_inside_outside(boxes, _in_boxes(centres)).reshape(3, -1)
    # a pair joins the two cubes with probability ½ (equal areas), and its segment
    # crosses the gap: mixed, or outside when it leaves from the facing sides
    across = outside + mixed
    assert across.sum() == pytest.approx(0.5, abs=0.03) and mixed.sum() > 0.1
    assert inside.sum() == pytest.approx(1 - across.sum())
    # the pairs across are the long ones: beyond the mean distance, and no others are
    assert across[: INOUT_BINS // 3].sum() == 0 and inside[INOUT_BINS // 3 :].sum() == 0


def test_a_turned_box_keeps_its_inside_outside_d2() -> None:
    from vhks.describe import describe
    from vhks.recipe import global_parts

    box = trimesh.creation.box((2.0, 1.0, 1.0))
    turned = box.copy().apply_transform(trimesh.transformations.rotation_matrix(0.3, [0.3, 0.2, 1]))
    parts = [global_parts(m, describe(m), ("d2_inout",))["d2_inout"] for m in (box, turned)]
    # a convex solid: every chord inside, wherever its faces lie on the grid
    assert all(p[:INOUT_BINS].sum() > 0.99 for p in parts)
    # the turn moves it far less than a box of other proportions differs (0.08 apart)
    assert np.abs(np.sqrt(parts[0]) - np.sqrt(parts[1])).sum() < 0.05
