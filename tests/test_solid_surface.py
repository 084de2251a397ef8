"""The solid's boundary surface and its surface HKS, against closed forms."""

from __future__ import annotations

import numpy as np
import trimesh

from vhks.describe import describe
from vhks.solid_surface import MIN_PIECE_SHARE, boundary_hks, boundary_surface


def test_a_spheres_boundary_has_its_area_volume_and_laplace_spectrum() -> None:
    radius = 1.5
    description = describe(trimesh.creation.icosphere(4, radius=radius))
    surface = boundary_surface(description)
    assert surface.is_watertight
    assert abs(surface.area / (4 * np.pi * radius**2) - 1) < 0.01
    assert abs(surface.volume / (4 / 3 * np.pi * radius**3) - 1) < 0.01  # outward normals
    # the sphere's Laplace-Beltrami spectrum: l(l + 1) / R², multiplicity 2l + 1 (R in cells)
    values = boundary_hks(description).eigenvalues * (radius / description.pitch) ** 2
    assert abs(values[0]) < 1e-8
    np.testing.assert_allclose(values[1:4], 2.0, rtol=0.01)
    np.testing.assert_allclose(values[4:9], 6.0, rtol=0.015)


def test_the_surface_is_placed_where_the_solid_is() -> None:
    box = trimesh.creation.box((2.0, 1.0, 0.5))
    box.apply_translation((10.0, -3.0, 4.0))
    surface = boundary_surface(describe(box))
    np.testing.assert_allclose(surface.bounds, box.bounds, atol=0.1)


def test_small_pieces_are_dropped_and_large_ones_kept() -> None:
    big = [
        trimesh.creation.icosphere(3, radius=1.0).apply_translation((3.0 * i, 0, 0))
        for i in range(2)
    ]
    crumb = trimesh.creation.box((0.08, 0.08, 0.08)).apply_translation((1.5, 3.0, 0))
    description = describe(trimesh.util.concatenate([*big, crumb]))
    surface = boundary_surface(description)
    pieces = surface.split(only_watertight=False)
    assert len(pieces) == 2
    assert min(piece.area for piece in pieces) > MIN_PIECE_SHARE * surface.area
    # one zero eigenvalue per piece
    values = boundary_hks(description).eigenvalues
    assert np.sum(values < 1e-8 * values.max()) == 2


def test_a_sheet_without_volume_still_has_a_surface() -> None:
    bent = trimesh.creation.box((1.0, 1.0, 1.0))  # two unit squares meeting at an edge
    bent.update_faces((bent.face_normals[:, 2] > 0.5) | (bent.face_normals[:, 0] > 0.5))
    bent.remove_unreferenced_vertices()
    surface = boundary_surface(describe(bent))
    # both sides of the slab the sheet is given
    assert surface.is_watertight and abs(surface.area / 4.0 - 1) < 0.1


def test_a_solid_without_a_surface_gets_the_uniform_surface_bag() -> None:
    from dataclasses import replace

    from vhks.recipe import SURFACE_WORDS, surface_bag

    empty = replace(describe(trimesh.creation.box()), weights=np.zeros(1))
    empty = replace(empty, voxels=empty.voxels[:1])
    np.testing.assert_allclose(surface_bag(empty), np.full(SURFACE_WORDS, 1 / SURFACE_WORDS))
