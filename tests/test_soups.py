"""Polygon soups: overlapping parts, open and single-sided surfaces, many parts, bad orientation."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.describe import DescribeConfig, describe
from vhks.errors import MeshError
from vhks.mesh import validate_mesh
from vhks.orientation import orient_parts
from vhks.voxelize import voxelize


def _cube(size: float, centre: tuple[float, float, float]) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=(size, size, size)).apply_translation(centre)


def _grid(solid) -> np.ndarray:
    grid = np.zeros(solid.shape)
    grid[tuple(solid.voxels.T)] = solid.fill
    return grid


def _table(top: trimesh.Trimesh) -> trimesh.Trimesh:
    legs = [
        trimesh.creation.box(extents=(0.1, 0.1, 1.0)).apply_translation((x, y, 0.5))
        for x in (-0.9, 0.9)
        for y in (-0.4, 0.4)
    ]
    return trimesh.util.concatenate([*legs, top])


def test_overlapping_boxes_give_their_union():
    first = trimesh.creation.box(extents=(2.0, 1.0, 1.0))
    second = trimesh.creation.box(extents=(1.0, 2.0, 1.0))
    solid = voxelize(trimesh.util.concatenate([first, second]))
    assert solid.volume == pytest.approx(3.0, rel=0.01)
    assert solid.n_components == 1


def test_an_inside_out_part_does_not_cancel_an_overlapping_one():
    first = trimesh.creation.box(extents=(2.0, 1.0, 1.0))
    second = trimesh.creation.box(extents=(1.0, 2.0, 1.0))
    second.invert()
    solid = voxelize(trimesh.util.concatenate([first, second]), pitch=0.1)
    assert solid.volume == pytest.approx(3.0, rel=1e-9)


def test_a_box_missing_a_face_is_the_closed_box():
    box = trimesh.creation.box(extents=(2.0, 1.5, 1.0))
    opened = box.copy()
    opened.update_faces(np.arange(len(box.faces)) != 0)
    assert not opened.is_watertight
    closed, holed = voxelize(box, pitch=0.1), voxelize(opened, pitch=0.1)
    np.testing.assert_array_equal(holed.voxels, closed.voxels)
    np.testing.assert_array_equal(holed.fill, closed.fill)
    assert holed.summary()["open_fraction"] == 1.0


def test_a_box_with_faces_flipped_at_random_is_the_closed_box():
    box = trimesh.creation.box(extents=(2.0, 1.5, 1.0)).subdivide()
    faces = np.array(box.faces)
    flip = np.random.default_rng(0).random(len(faces)) < 0.5
    faces[flip] = faces[flip][:, ::-1]
    shuffled = trimesh.Trimesh(box.vertices, faces, process=False)
    closed, flipped = voxelize(box), voxelize(shuffled)
    assert flipped.pitch == closed.pitch
    np.testing.assert_array_equal(_grid(flipped), _grid(closed))


def test_orientation_repairs_flips_and_inverted_parts():
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    faces = np.array(box.faces)
    faces[[0, 3, 7]] = faces[[0, 3, 7]][:, ::-1]
    oriented = orient_parts(box.vertices, faces)
    assert oriented.n_parts == 1 and oriented.closed.all()
    assert trimesh.Trimesh(box.vertices, oriented.faces).volume == pytest.approx(1.0)
    inverted = orient_parts(box.vertices, np.array(box.faces)[:, ::-1])
    np.testing.assert_array_equal(np.sort(inverted.faces, axis=1), np.sort(box.faces, axis=1))
    assert trimesh.Trimesh(box.vertices, inverted.faces).volume == pytest.approx(1.0)


def test_a_single_sided_table_top_is_part_of_one_solid():
    quad = trimesh.Trimesh(
        [[-1, -0.5, 1], [1, -0.5, 1], [1, 0.5, 1], [-1, 0.5, 1]], [[0, 1, 2], [0, 2, 3]]
    )
    solid = voxelize(_table(quad))
    assert solid.n_components == 1
    centres = solid.centers()
    top = np.abs(centres[:, 2] - 1.0) < solid.pitch
    # the top spans the table, not just the legs' ends
    assert np.ptp(centres[top, 0]) > 1.8 and np.ptp(centres[top, 1]) > 0.8
    summary = solid.summary()
    assert summary["shell"] and 0.5 < summary["sheet_fraction"] < 0.6
    # the slab is √3 fine voxels thick on average: its volume is area × that
    legs = 4 * 0.1 * 0.1 * 1.0
    assert (solid.volume - legs) / 2.0 == pytest.approx(solid.shell_thickness, rel=0.35)


def test_a_thin_slab_top_overlapping_the_legs_is_one_solid():
    slab = trimesh.creation.box(extents=(2.0, 1.0, 0.05)).apply_translation((0, 0, 1.0))
    solid = voxelize(_table(slab))
    assert solid.n_components == 1
    assert solid.volume > 0.1 + 0.9 * 4 * 0.01


def test_an_open_tube_thinner_than_the_grid_becomes_a_thin_ring():
    ring = trimesh.creation.torus(major_radius=1.0, minor_radius=0.03)
    ring.update_faces(np.arange(len(ring.faces)) != 0)  # open: a sheet, not a solid
    solid = voxelize(ring, pitch=0.3, supersampling=3)
    assert solid.n_components == 1 and solid.summary()["shell"]
    # the slab runs all the way round
    angles = np.arctan2(solid.centers()[:, 1], solid.centers()[:, 0])
    assert np.histogram(angles, bins=12, range=(-np.pi, np.pi))[0].min() > 0


def test_a_mesh_of_one_closed_part_gets_no_slab():
    box = trimesh.creation.box(extents=(2.0, 1.0, 0.05))
    solid = voxelize(box, pitch=0.1)
    assert not solid.summary()["shell"] and solid.volume == pytest.approx(0.1, rel=0.35)


def test_a_chain_of_overlapping_cubes_is_one_component():
    chain = trimesh.util.concatenate([_cube(1.0, (0.8 * i, 0, 0)) for i in range(50)])
    assert voxelize(chain).n_components == 1
    aligned = voxelize(chain, pitch=0.1)
    assert aligned.n_components == 1
    assert aligned.volume == pytest.approx(1.0 + 49 * 0.8, rel=1e-9)


def test_far_apart_cubes_are_separate_components_solved_apart():
    def spread(n: int) -> trimesh.Trimesh:
        return trimesh.util.concatenate([_cube(1.0, (3.0 * i, 0, 0)) for i in range(n)])

    # cubes of 6 x 6 x 6 cells on one lattice: all have the same spectrum
    config = DescribeConfig(pitch=1 / 6, times=(4.0, 8.0, 16.0))
    many, few = describe(spread(50), config), describe(spread(5), config)
    assert many.n_components == 50 and few.n_components == 5
    per_cube = len(few.eigenvalues) // 5
    assert len(few.eigenvalues) == 5 * per_cube and len(many.eigenvalues) == 50 * per_cube
    # each cube alone is a 6 x 6 x 6 box: its Neumann spectrum is known
    n = np.arange(6)
    lam = (2 - 2 * np.cos(np.pi * n / 6)) / (1 / 6) ** 2
    box = np.sort((lam[:, None, None] + lam[None, :, None] + lam[None, None, :]).ravel())
    expected = np.repeat(box[:per_cube], 50)
    np.testing.assert_allclose(many.eigenvalues, expected, atol=1e-8)
    # the descriptor of a cell does not depend on how many other cubes there are
    first = len(few.descriptor) // 5  # cells in C order: the first cube's come first
    np.testing.assert_allclose(many.descriptor[:first], few.descriptor[:first], rtol=1e-9)


def test_tiny_far_islands_are_still_dropped():
    body = _cube(2.0, (0, 0, 0))
    specks = [_cube(0.1, (5.0 + i, 0, 0)) for i in range(20)]
    solid = voxelize(trimesh.util.concatenate([body, *specks]), pitch=0.1)
    assert solid.n_components == 1 and solid.volume == pytest.approx(8.0)


def test_a_model_enclosing_almost_no_volume_gets_a_bounded_grid():
    # an open cylinder wall: a single-sided tube of tiny enclosed volume
    tube = trimesh.creation.cylinder(radius=1.0, height=2.0, sections=64)
    walls = tube.faces[np.abs(tube.face_normals[:, 2]) < 0.5]
    wall = trimesh.Trimesh(tube.vertices, walls)
    solid = voxelize(wall, target_voxels=10_000)
    assert solid.n_components == 1
    assert solid.n_voxels < 40_000
    assert 1_000 < np.prod(solid.shape) < 200_000


def test_only_degenerate_faces_are_a_named_error():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    faces = np.array([[0, 0, 1], [1, 2, 2], [3, 3, 3]])
    with pytest.raises(MeshError, match="no area"):
        validate_mesh(trimesh.Trimesh(vertices, faces, process=False))


def test_a_face_past_the_last_vertex_is_a_named_error():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    mesh = trimesh.Trimesh(vertices, np.array([[0, 1, 2], [7, 7, 7]]), process=False)
    with pytest.raises(MeshError, match="vertex 7"):
        validate_mesh(mesh)


def test_the_summary_says_what_the_solid_is():
    quad = trimesh.Trimesh(
        [[-1, -0.5, 1], [1, -0.5, 1], [1, 0.5, 1], [-1, 0.5, 1]], [[0, 1, 2], [0, 2, 3]]
    )
    description = describe(_table(quad), DescribeConfig(target_voxels=3000))
    solid = description.summary()["solid"]
    assert solid["components"] == 1 and solid["shell"]
    assert solid["shell_thickness"] > 0 and 0 < solid["sheet_fraction"] < 1
    assert solid["volume"] == pytest.approx(description.volume)


def test_block_inside_test_equals_the_voxel_one():
    # two overlapping boxes, one of them inverted: the per-block search of the column
    # ends must give exactly the per-voxel answer, in the same order
    from vhks.rays import GridRays
    from vhks.voxelize import grid_for_bounds, oriented_surface

    first = trimesh.creation.box((2.0, 1.0, 1.0))
    second = trimesh.creation.box((1.0, 2.0, 1.3))
    second.invert()
    surface = oriented_surface(trimesh.util.concatenate([first, second]))
    r = 3
    origin, shape = grid_for_bounds(surface.bounds, 0.1)
    rays = GridRays(surface.triangles, origin, shape, 0.1, surface.part)
    cells = np.random.default_rng(0).integers(0, np.array(shape) // r, size=(200, 3))
    offsets = np.stack(np.unravel_index(np.arange(r**3), (r, r, r)), axis=1)
    voxels = (cells[:, None, :] * r + offsets[None]).reshape(-1, 3)
    blocks = rays.inside_blocks(cells, r)
    np.testing.assert_array_equal(blocks, rays.inside(voxels))
    assert 0 < blocks.sum() < len(blocks)
