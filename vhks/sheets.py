"""Sheets: surfaces that enclose no volume, and the thin solid given to them.

Single-sided quads (a table top, a leaf, a sail), open shells (a cup modelled
as one surface) and parts thinner than the fine grid have no inside for the
winding-number test, so they would vanish from the solid and stop connecting
the parts they touch. A piece of surface is a *sheet* when the fine voxels a
little in front of it and a little behind it are both outside the solid; the
solid then gains a slab of thickness τ = √3 h_f centred on the sheet (h_f the
fine voxel edge). √3 h_f is the thinnest constant thickness whose digital slab
is face-connected at every orientation (a digital plane is 6-connected when
its thickness is at least ‖n‖₁ h_f, and ‖n‖₁ ≤ √3 for a unit normal), so heat
flows along a sheet whatever its direction.

Both the test and the slab work on the fine grid's columns along each
triangle's dominant normal axis: where a column crosses the triangle, the
probes are the column's voxels at [`PROBE_DEPTH`][vhks.sheets.PROBE_DEPTH] fine voxels (measured
along the normal) in front and behind, and the slab is the run of the
column's voxels whose centres lie within τ / 2 of the triangle's plane. The
cost follows the surface's area in fine voxels; no triangle is split.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vhks.rays import GridRays, column_hits

SHELL_THICKNESS = math.sqrt(3)
"""Thickness of the slab given to a sheet, in fine voxels."""

PROBE_DEPTH = 1.5
"""Distance in front of and behind the surface that is tested, in fine voxels."""


@dataclass(frozen=True)
class Sheets:
    """The part of a surface that encloses no volume, and its slab.

    Attributes
    ----------
    voxels : np.ndarray of int64, shape (P,)
        Flat (C-order) indices of the fine voxels of the slab, sorted, unique.
    spills : bool
        True when the slab reaches past the grid (a sheet on the bounding box).
    area : float
        Area of the sheets, mesh units².
    boundary_area : float
        Estimated area of the solid's boundary, mesh units²: the surface with
        the solid on one side, plus both sides of the sheets.
    thickness : float
        Slab thickness τ, mesh units.
    """

    voxels: np.ndarray
    spills: bool
    area: float
    boundary_area: float
    thickness: float


def find_sheets(
    triangles: np.ndarray, rays: GridRays, eligible: np.ndarray | None = None
) -> Sheets:
    """Sheets of a surface and their slab, on the grid of ``rays``.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangles, mesh units.
    rays : GridRays
        The inside test on the (fine) grid.
    eligible : np.ndarray of bool, shape (M,), optional
        Triangles that may be sheets (all when omitted).

    Returns
    -------
    Sheets
    """
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    length = np.linalg.norm(normal, axis=1)
    proper = length > 0
    unit = np.zeros_like(normal)
    unit[proper] = normal[proper] / length[proper, None]
    dominant = np.argmax(np.abs(unit), axis=1)
    found, spills, sheet_area, boundary_area = [], False, 0.0, 0.0
    for axis in range(3):
        chosen = np.flatnonzero(proper & (dominant == axis))
        if len(chosen) == 0:
            continue
        iu, iv, depth, _, tri = column_hits(
            triangles[chosen], rays.origin, rays.shape, rays.pitch, axis
        )
        cosine = np.abs(unit[chosen[tri], axis])
        position = (depth - rays.origin[axis]) / rays.pitch
        # both probes in one inside test
        probes = np.concatenate([position + PROBE_DEPTH / cosine, position - PROBE_DEPTH / cosine])
        inside = _inside_column(rays, axis, np.tile(iu, 2), np.tile(iv, 2), probes)
        inside_front, inside_back = inside[: len(position)], inside[len(position) :]
        area = rays.pitch**2 / cosine
        sheet = ~inside_front & ~inside_back
        if eligible is not None:
            sheet &= eligible[chosen[tri]]
        sheet_area += float(area[sheet].sum())
        boundary_area += float(area[inside_front != inside_back].sum())
        half = SHELL_THICKNESS / 2 / cosine[sheet]
        voxels, spilled = _slab_runs(rays.shape, axis, iu[sheet], iv[sheet], position[sheet], half)
        found.append(voxels)
        spills |= spilled
    voxels = np.unique(np.concatenate(found)) if found else np.zeros(0, dtype=np.int64)
    return Sheets(
        voxels=voxels,
        spills=spills,
        area=sheet_area,
        boundary_area=boundary_area + 2 * sheet_area,
        thickness=SHELL_THICKNESS * rays.pitch,
    )


def _grid_points(axis: int, iu: np.ndarray, iv: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Grid indices (P, 3) of column (iu, iv) along ``axis`` at position w."""
    u_axis, v_axis = (a for a in range(3) if a != axis)
    points = np.empty((len(w), 3), dtype=np.int64)
    points[:, u_axis], points[:, v_axis], points[:, axis] = iu, iv, w
    return points


def _inside_column(
    rays: GridRays, axis: int, iu: np.ndarray, iv: np.ndarray, position: np.ndarray
) -> np.ndarray:
    """Inside test at the voxel nearest ``position`` in each column; beyond the grid is outside."""
    w = np.rint(position).astype(np.int64)
    within = (w >= 0) & (w < rays.shape[axis])
    inside = np.zeros(len(w), dtype=bool)
    inside[within] = rays.inside(_grid_points(axis, iu[within], iv[within], w[within]))
    return inside


def _slab_runs(
    shape: tuple[int, int, int],
    axis: int,
    iu: np.ndarray,
    iv: np.ndarray,
    position: np.ndarray,
    half: np.ndarray,
) -> tuple[np.ndarray, bool]:
    """Voxels of each column whose centre lies within ``half`` of ``position`` along ``axis``.

    Returns
    -------
    voxels : np.ndarray of int64
        Flat indices of the voxels inside the grid.
    spills : bool
        Whether some run reached past the grid.
    """
    if len(position) == 0:
        return np.zeros(0, dtype=np.int64), False
    lo = np.ceil(position - half).astype(np.int64)
    hi = np.floor(position + half).astype(np.int64)
    spills = bool((lo < 0).any() or (hi >= shape[axis]).any())
    runs = []
    for offset in range(int((hi - lo).max()) + 1):
        w = lo + offset
        keep = (w <= hi) & (w >= 0) & (w < shape[axis])
        points = _grid_points(axis, iu[keep], iv[keep], w[keep])
        runs.append(np.ravel_multi_index(points.T, shape))
    return np.concatenate(runs), spills
