"""Sheets: surfaces that enclose no volume, and the thin solid given to them.

Single-sided quads (a table top, a leaf, a sail), open shells (a cup modelled
as one surface) and parts thinner than the fine grid have no inside for the
winding-number test, so they would vanish from the solid and stop connecting
the parts they touch. A piece of surface is a *sheet* when the points a little
in front of it and a little behind it are both outside the solid; the solid
then gains a slab of thickness τ = √3 h_f centred on the sheet (h_f the fine
voxel edge): the fine voxels whose centres lie within τ / 2 of it. √3 h_f is
the thinnest constant thickness whose digital slab is face-connected at every
orientation (a digital plane is 6-connected when its thickness is at least
‖n‖₁ h_f ≤ √3 h_f), so heat flows along a sheet whatever its direction.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import trimesh

SHELL_THICKNESS = math.sqrt(3)
"""Thickness of the slab given to a sheet, in fine voxels."""

PROBE_DEPTH = 1.5
"""Distance in front of and behind a sheet candidate that is tested, in fine voxels."""

_MAX_CANDIDATES = 2_000_000  # (triangle, fine voxel) pairs measured at once


def split_to_size(triangles: np.ndarray, max_edge: float) -> np.ndarray:
    """Split triangles until no edge is longer than ``max_edge``.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Corner coordinates, mesh units.
    max_edge : float
        Longest edge kept, mesh units.

    Returns
    -------
    np.ndarray, shape (M', 3, 3)
        The same surface in triangles no longer than ``max_edge`` (those
        already short are returned unchanged).
    """
    edges = np.linalg.norm(triangles - np.roll(triangles, 1, axis=1), axis=2).max(axis=1)
    long = edges > max_edge
    if not long.any():
        return triangles
    vertices = triangles[long].reshape(-1, 3)
    faces = np.arange(len(vertices)).reshape(-1, 3)
    vertices, faces = trimesh.remesh.subdivide_to_size(vertices, faces, max_edge, max_iter=12)
    return np.concatenate([triangles[~long], vertices[faces]])


def probe_points(triangles: np.ndarray, depth: float) -> tuple[np.ndarray, np.ndarray]:
    """Points at ``depth`` in front of and behind each triangle's centroid.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Corner coordinates, mesh units.
    depth : float
        Distance from the triangle's plane, mesh units.

    Returns
    -------
    front, back : np.ndarray, shape (M, 3)
        Mesh-unit points; a degenerate triangle gets its centroid twice.
    """
    centroid = triangles.mean(axis=1)
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    normal = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    return centroid + depth * normal, centroid - depth * normal


def slab_voxels(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    radius: float,
) -> np.ndarray:
    """Voxels of a grid whose centres lie within ``radius`` of some triangle.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Corner coordinates, mesh units; best no larger than a few voxels, since
        each triangle's bounding box is searched.
    origin : np.ndarray, shape (3,)
        Centre of voxel (0, 0, 0), mesh units.
    shape : tuple of int
        Grid size.
    pitch : float
        Voxel edge, mesh units.
    radius : float
        Half the slab thickness, mesh units.

    Returns
    -------
    np.ndarray of int64, shape (P,)
        Flat (C-order) indices of the voxels, sorted and unique.
    """
    if len(triangles) == 0:
        return np.zeros(0, dtype=np.int64)
    grid = np.array(shape)
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    unit = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    lo = np.ceil((triangles.min(axis=1) - radius - origin) / pitch).astype(np.int64)
    hi = np.floor((triangles.max(axis=1) + radius - origin) / pitch).astype(np.int64)
    lo, hi = np.clip(lo, 0, grid - 1), np.clip(hi, 0, grid - 1)
    spans = np.clip(hi - lo + 1, 0, None)
    n_voxels = spans.prod(axis=1)
    found = []
    total = np.cumsum(n_voxels)
    edges = np.unique(
        np.r_[0, np.searchsorted(total, np.arange(0, total[-1], _MAX_CANDIDATES)), len(total)]
    )
    for start, stop in itertools.pairwise(edges):
        chunk = slice(start, stop)
        counts = n_voxels[chunk]
        tri = np.repeat(np.arange(start, stop), counts)
        local = np.arange(len(tri)) - np.repeat(np.cumsum(counts) - counts, counts)
        span = spans[tri]
        index = lo[tri] + np.stack(
            [
                local // (span[:, 1] * span[:, 2]),
                (local // span[:, 2]) % span[:, 1],
                local % span[:, 2],
            ],
            axis=1,
        )
        points = origin + index * pitch
        # the plane's distance first: it rules out most of a bounding box cheaply
        near_plane = np.abs(np.einsum("ij,ij->i", points - triangles[tri, 0], unit[tri])) <= radius
        points, index, tri = points[near_plane], index[near_plane], tri[near_plane]
        near = point_triangle_distance_squared(points, triangles[tri]) <= radius**2
        found.append(np.ravel_multi_index(index[near].T, shape))
    return np.unique(np.concatenate(found))


def slab_spills(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    radius: float,
) -> bool:
    """Whether the slab of :func:`slab_voxels` may reach past the grid's edge.

    Parameters
    ----------
    triangles, origin, shape, pitch, radius
        As for :func:`slab_voxels`.

    Returns
    -------
    bool
        True when some triangle, widened by ``radius``, reaches a voxel centre
        beyond the grid (a sheet on the bounding box would lose half its slab).
    """
    if len(triangles) == 0:
        return False
    lo = np.ceil((triangles.min(axis=1) - radius - origin) / pitch)
    hi = np.floor((triangles.max(axis=1) + radius - origin) / pitch)
    return bool((lo < 0).any() or (hi > np.array(shape) - 1).any())


def point_triangle_distance_squared(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Squared distance from each point to its triangle.

    Parameters
    ----------
    points : np.ndarray, shape (P, 3)
        Mesh units.
    triangles : np.ndarray, shape (P, 3, 3)
        One triangle per point, mesh units.

    Returns
    -------
    np.ndarray, shape (P,)
        Mesh units².
    """
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    normal = np.cross(b - a, c - a)
    area2 = np.einsum("ij,ij->i", normal, normal)
    offset = np.einsum("ij,ij->i", points - a, normal)
    projected = (
        points
        - np.divide(offset, area2, out=np.zeros_like(offset), where=area2 > 0)[:, None] * normal
    )
    inside = area2 > 0
    for p, q in ((a, b), (b, c), (c, a)):
        side = np.einsum("ij,ij->i", np.cross(q - p, projected - p), normal)
        inside &= side >= 0
    plane = np.divide(offset**2, area2, out=np.full_like(offset, np.inf), where=area2 > 0)
    best = np.where(inside, plane, np.inf)
    for p, q in ((a, b), (b, c), (c, a)):
        best = np.minimum(best, _segment_distance_squared(points, p, q))
    return best


def _segment_distance_squared(points: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    edge = q - p
    length2 = np.einsum("ij,ij->i", edge, edge)
    t = np.divide(
        np.einsum("ij,ij->i", points - p, edge),
        length2,
        out=np.zeros_like(length2),
        where=length2 > 0,
    )
    closest = p + np.clip(t, 0, 1)[:, None] * edge
    return np.einsum("ij,ij->i", points - closest, points - closest)
