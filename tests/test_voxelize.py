"""Solid rasterization: exact on boxes, robust to holes, symmetric under rigid motions."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.errors import ConfigError, MeshError
from vhks.voxelize import voxelize

from conftest import make_blob, rotate_90


@pytest.mark.parametrize("supersampling", [1, 3])
def test_box_gives_exact_cells(box_mesh, supersampling):
    solid = voxelize(box_mesh, pitch=0.5, supersampling=supersampling)
    assert solid.shape == (10, 8, 6)
    assert solid.n_voxels == 10 * 8 * 6
    np.testing.assert_array_equal(solid.fill, 1.0)
    np.testing.assert_array_equal(solid.conductance, 1.0)
    # 6-neighbour links of a 10 x 8 x 6 block
    assert len(solid.links) == 9 * 8 * 6 + 10 * 7 * 6 + 10 * 8 * 5
    np.testing.assert_allclose(solid.volume, 60.0)


def test_ball_volume_converges(ball_mesh):
    exact = ball_mesh.volume
    binary = voxelize(ball_mesh, pitch=0.1, supersampling=1).volume
    cut = voxelize(ball_mesh, pitch=0.1, supersampling=3).volume
    assert abs(binary / exact - 1) < 0.02
    assert abs(cut / exact - 1) < 0.005


def test_fill_is_fractional_on_the_boundary(ball_mesh):
    solid = voxelize(ball_mesh, pitch=0.2, supersampling=3)
    assert solid.fill.min() > 0 and solid.fill.max() == 1.0
    partial = solid.fill < 1
    radius = np.linalg.norm(solid.centers(), axis=1)
    # partial cells sit on the sphere, full cells inside it
    assert np.all(radius[partial] > 1 - 0.2 * np.sqrt(3))
    assert np.all(radius[~partial] < 1)


def test_small_holes_keep_the_interior(ball_mesh):
    closed = voxelize(ball_mesh, pitch=0.05, supersampling=1)
    holed = ball_mesh.copy()
    # remove a patch of faces around one vertex: a hole a few voxels wide
    centre = holed.vertices[0]
    near = np.linalg.norm(holed.triangles_center - centre, axis=1) < 0.15
    holed.update_faces(~near)
    assert not holed.is_watertight and near.sum() > 10
    opened = voxelize(holed, pitch=0.05, supersampling=1)
    assert abs(opened.n_voxels / closed.n_voxels - 1) < 0.002


def test_cracks_along_a_seam_keep_the_interior(box_mesh):
    # a box whose faces are not welded: shift one face's vertices by a hair
    box = trimesh.creation.box(extents=(4.0, 3.0, 2.0))
    box = box.subdivide().subdivide()
    vertices = np.array(box.vertices)[box.faces].reshape(-1, 3)
    faces = np.arange(len(vertices)).reshape(-1, 3)
    lifted = vertices[:, 2] > 0.999
    vertices[lifted] += (1e-4, 0, 0)
    cracked = trimesh.Trimesh(vertices, faces, process=False)
    solid = voxelize(cracked, pitch=0.25, supersampling=1)
    assert solid.n_voxels == 16 * 12 * 8
    # on cut cells, the top's 1e-4 overhang past the side is a sheet where a fine
    # column centre hits it: it adds a lip of slab, the interior stays whole
    lipped = voxelize(cracked, pitch=0.25, supersampling=3)
    inside = lipped.fill == 1
    assert inside.sum() >= 14 * 10 * 6 and lipped.n_components == 1


def test_rotation_by_90_degrees_is_exact(blob_mesh):
    solid = voxelize(blob_mesh, target_voxels=3000, supersampling=3)
    turned = voxelize(rotate_90(blob_mesh, (0, 1)), target_voxels=3000, supersampling=3)
    assert turned.pitch == pytest.approx(solid.pitch, rel=1e-12)
    # (x, y) -> (-y, x): cell (i, j, k) moves to (ny - 1 - j, i, k)
    grid = np.zeros(solid.shape)
    grid[tuple(solid.voxels.T)] = solid.fill
    expected = np.rot90(grid, k=1, axes=(0, 1))
    got = np.zeros(turned.shape)
    got[tuple(turned.voxels.T)] = turned.fill
    np.testing.assert_array_equal(got, expected)


def test_integer_translation_is_exact(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.1, supersampling=3)
    moved = voxelize(
        blob_mesh.copy().apply_translation((3.0, -2.0, 5.0)), pitch=0.1, supersampling=3
    )
    np.testing.assert_array_equal(moved.voxels, solid.voxels)
    np.testing.assert_array_equal(moved.fill, solid.fill)
    np.testing.assert_allclose(moved.origin - solid.origin, (3.0, -2.0, 5.0), atol=1e-9)


def test_volume_normalization_gives_a_scaled_copy_the_same_grid(blob_mesh):
    solid = voxelize(blob_mesh, target_voxels=4000)
    big = voxelize(blob_mesh.copy().apply_scale(7.3), target_voxels=4000)
    assert abs(solid.volume / solid.voxel_volume / 4000 - 1) < 0.03
    assert big.pitch == pytest.approx(7.3 * solid.pitch, rel=1e-9)
    np.testing.assert_array_equal(big.voxels, solid.voxels)
    np.testing.assert_array_equal(big.fill, solid.fill)


def test_separate_bodies_are_components():
    first = trimesh.creation.box(extents=(1, 1, 1))
    second = trimesh.creation.box(extents=(1, 1, 1)).apply_translation((3, 0, 0))
    solid = voxelize(trimesh.util.concatenate([first, second]), pitch=0.25)
    assert solid.n_components == 2
    assert solid.n_voxels == 2 * 64


def test_tiny_islands_are_dropped():
    body = trimesh.creation.box(extents=(2, 2, 2))
    speck = trimesh.creation.box(extents=(0.3, 0.3, 0.3)).apply_translation((3, 0, 0))
    mesh = trimesh.util.concatenate([body, speck])
    kept = voxelize(mesh, pitch=0.25, supersampling=1)
    assert kept.n_components == 1 and kept.n_voxels == 512
    assert kept.dropped_volume == pytest.approx(4 * 0.25**3)
    everything = voxelize(mesh, pitch=0.25, supersampling=1, min_component_fraction=0)
    assert everything.n_components == 2 and everything.n_voxels == 516


def test_a_solid_too_thin_for_the_grid_is_an_error():
    ring = trimesh.creation.torus(major_radius=1.0, minor_radius=0.03)
    with pytest.raises(MeshError, match="encloses no volume"):
        voxelize(ring, pitch=0.3, supersampling=1)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"pitch": 0.0},
        {"pitch": float("nan")},
        {"target_voxels": 0},
        {"supersampling": 0},
        {"min_component_fraction": 2.0},
        {"pitch": 1e-6},
    ],
)
def test_bad_settings_are_config_errors(kwargs):
    with pytest.raises(ConfigError):
        voxelize(make_blob(2), **kwargs)


def test_surface_sampling_equals_the_dense_fine_grid(blob_mesh):
    from vhks.voxelize import cut_cells, grid_for_bounds, rasterize

    r, pitch = 3, 0.2
    origin, shape = grid_for_bounds(np.asarray(blob_mesh.bounds), pitch)
    solid = cut_cells(blob_mesh, origin, shape, pitch, r)
    fine = rasterize(
        blob_mesh, origin - (r - 1) / 2 * pitch / r, tuple(3 * s for s in shape), pitch / r
    )
    blocks = fine.reshape(shape[0], r, shape[1], r, shape[2], r).sum(axis=(1, 3, 5)) / r**3
    np.testing.assert_array_equal(np.argwhere(blocks > 0), solid.voxels)
    np.testing.assert_array_equal(blocks[blocks > 0], solid.fill)
    # conductance: inside fine pairs across each face, over r²
    along_x = (
        (fine[r - 1 : -1 : r] & fine[r::r])
        .reshape(shape[0] - 1, shape[1], r, shape[2], r)
        .sum(axis=(2, 4))
    )
    x_links = solid.links[solid.voxels[solid.links[:, 1], 0] != solid.voxels[solid.links[:, 0], 0]]
    assert len(x_links) == np.count_nonzero(along_x)


@pytest.mark.parametrize("scale", [2.0**-70, 1e-20, 1e20])
def test_a_description_does_not_depend_on_the_mesh_units(box_mesh, scale):
    from vhks import describe
    from vhks.bof import Vocabulary

    words = Vocabulary.default()
    reference = describe(box_mesh)
    scaled = box_mesh.copy()
    scaled.apply_scale(scale)
    description = describe(scaled)
    assert description.pitch == pytest.approx(reference.pitch * scale, rel=1e-12)
    assert description.volume == pytest.approx(reference.volume * scale**3, rel=1e-9)
    np.testing.assert_allclose(description.eigenvalues * scale**2, reference.eigenvalues, rtol=1e-6)
    np.testing.assert_allclose(description.origin, reference.origin * scale, rtol=1e-9)
    bags = [words.encode(d.descriptor, d.weights) for d in (reference, description)]
    assert np.abs(bags[0] - bags[1]).sum() < 1e-6
