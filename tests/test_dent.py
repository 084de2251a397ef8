"""What the volume sees and the surface cannot (the paper's Section 6.1): a bump and its dent."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.bof import Vocabulary, l1_distances
from vhks.describe import DescribeConfig, describe
from vhks.surface import surface_hks
from vhks.synthetic import bump_and_dent


def _moved(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The mesh after a rigid motion off the grid's axes."""
    moved = mesh.copy()
    moved.apply_transform(trimesh.transformations.random_rotation_matrix(seed=7))
    moved.apply_translation((0.31, -0.17, 0.05))
    return moved


@pytest.fixture(scope="module")
def shapes():
    bump, dent = bump_and_dent()
    return {"bump": bump, "moved": _moved(bump), "dent": dent}


def test_the_dent_keeps_every_edge_length_and_loses_twice_the_cap(shapes) -> None:
    bump, dent = shapes["bump"], shapes["dent"]
    edges = bump.edges_unique

    def lengths(mesh):
        return np.linalg.norm(mesh.vertices[edges[:, 0]] - mesh.vertices[edges[:, 1]], axis=1)

    np.testing.assert_allclose(lengths(dent), lengths(bump), rtol=0, atol=1e-12)
    assert dent.is_watertight and dent.is_winding_consistent
    height = 1 - dent.vertices[:, 2].max()  # the plane's ring is the top now
    cap = np.pi * height**2 * (3 - height) / 3
    assert bump.volume - dent.volume == pytest.approx(2 * cap, rel=0.02)


def test_surface_hks_cannot_tell_the_dent_from_the_bump_and_vhks_can(shapes) -> None:
    surfaces = {name: surface_hks(mesh) for name, mesh in shapes.items()}
    words = Vocabulary(32, seed=0).fit(surfaces["bump"].descriptor, surfaces["bump"].weights)
    hks = {name: words.encode(s.descriptor, s.weights) for name, s in surfaces.items()}
    config = DescribeConfig(target_voxels=5000)
    solids = {name: describe(mesh, config) for name, mesh in shapes.items()}
    default = Vocabulary.default()
    vhks = {name: default.encode(d.descriptor, d.weights) for name, d in solids.items()}

    def gaps(bags):
        noise, dent = l1_distances(bags["bump"], np.stack([bags["moved"], bags["dent"]]))
        return noise, dent

    hks_noise, hks_dent = gaps(hks)
    vhks_noise, vhks_dent = gaps(vhks)
    assert hks_dent <= hks_noise + 1e-4  # isometric: the surface sees no difference
    assert vhks_dent > 3 * vhks_noise  # the solid does, well above its grid noise
