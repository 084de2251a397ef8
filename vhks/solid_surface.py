"""The boundary surface of a described solid, and its surface heat kernel signatures.

A description's cells carry their fill fractions (weights / h³: 1 inside, the
cut share in cut cells). Marching cubes at ½ over those fractions
(scikit-image) gives a closed triangle surface of the solid. It is the same
kind of surface whether the upload was a clean closed mesh or a polygon soup of
overlapping, open and single-sided parts, and its size follows the grid, not
the upload. Its surface HKS ([`vhks.surface`][vhks.surface]) measures the
solid's boundary intrinsically: a view the volumetric signatures, which see
distances through the solid, do not give.

Only the largest pieces of the surface are kept (at most
[`MAX_PIECES`][vhks.solid_surface.MAX_PIECES], each at least
[`MIN_PIECE_SHARE`][vhks.solid_surface.MIN_PIECE_SHARE] of the kept area):
every piece adds a zero eigenvalue, and a scatter of small pieces (leaves of a
tree, the rungs of a ladder) would fill the spectrum with them.
"""

from __future__ import annotations

import numpy as np
import trimesh
from skimage.measure import marching_cubes

from vhks.describe import Description
from vhks.errors import MeshError
from vhks.surface import SurfaceDescription, surface_hks

SURFACE_LEVEL = 0.5
"""Fill fraction the surface passes through."""

MAX_PIECES = 8
"""Largest number of connected pieces of the surface kept."""

MIN_PIECE_SHARE = 0.01
"""Smallest share of the kept area a kept piece may have."""

SURFACE_EIGENPAIRS = 100
"""Eigenpairs of the surface Laplacian the signatures use."""


def fill_grid(description: Description) -> tuple[np.ndarray, np.ndarray]:
    """The cells' fill fractions on a dense grid with an empty layer around them.

    Returns
    -------
    grid : np.ndarray of float32, shape (a, b, c)
        Fill fraction per cell, in [0, 1].
    low : np.ndarray of int, shape (3,)
        Index (in the description's voxel indices) of grid cell (0, 0, 0).
    """
    low = description.voxels.min(axis=0) - 1
    cells = description.voxels - low
    grid = np.zeros(tuple(cells.max(axis=0) + 2), dtype=np.float32)
    fill = description.weights / description.pitch**3
    grid[tuple(cells.T)] = np.clip(fill, 0.0, 1.0)
    return grid, low


def boundary_surface(description: Description, in_cells: bool = False) -> trimesh.Trimesh:
    """The solid's boundary as a closed triangle mesh.

    Parameters
    ----------
    description : Description
        A described solid.
    in_cells : bool
        Give the vertices in voxel-index coordinates (a pitch of 1) instead of mesh
        units: the same numbers whatever the mesh's units.

    Returns
    -------
    trimesh.Trimesh
        Its largest pieces (see the module notes).

    Raises
    ------
    MeshError
        If the solid has no cells, no volume in them, or no surface through them.
    """
    if len(description.weights) == 0:
        raise MeshError("the solid has no cells")
    grid, low = fill_grid(description)
    if not grid.max() > 0:
        raise MeshError("the solid's cells hold no volume")
    # a solid of cut cells only (a thin sheet) may nowhere reach ½: then take half its fill
    level = min(SURFACE_LEVEL, 0.5 * float(grid.max()))
    try:
        vertices, faces, _, _ = marching_cubes(grid, level)
    except (RuntimeError, ValueError) as exc:  # no surface crosses the level
        raise MeshError(f"the solid has no boundary surface: {exc}") from None
    vertices = vertices + low
    if not in_cells:
        vertices = description.origin + vertices * description.pitch
    # scikit-image winds the triangles with their normals towards higher fill: turn them outward
    return _largest_pieces(trimesh.Trimesh(vertices, faces[:, ::-1], process=True))


def _largest_pieces(surface: trimesh.Trimesh) -> trimesh.Trimesh:
    pieces = surface.split(only_watertight=False)
    if len(pieces) <= 1:
        return surface
    pieces = sorted(pieces, key=lambda piece: -piece.area)[:MAX_PIECES]
    kept_area = sum(piece.area for piece in pieces)
    return trimesh.util.concatenate([p for p in pieces if p.area >= MIN_PIECE_SHARE * kept_area])


def boundary_hks(description: Description, k: int = SURFACE_EIGENPAIRS) -> SurfaceDescription:
    """Surface HKS of the solid's boundary surface, at the default surface times.

    Parameters
    ----------
    description : Description
        A described solid.
    k : int
        Eigenpairs used.

    Returns
    -------
    SurfaceDescription
        Per-vertex signatures (times in units of the surface's area) and vertex areas,
        in voxel units (cell areas): the signatures K·A do not depend on units, and
        the eigen-solver works on the same numbers for a mesh of any size.
    """
    return surface_hks(boundary_surface(description, in_cells=True), k=k)
