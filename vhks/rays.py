"""Rays: the inside test by ray crossings along the grid's three axes.

One ray runs along every grid column of each axis. Every triangle whose
projection contains the column centre is a crossing. The point-in-triangle
test evaluates edge functions with the edge's end points in a canonical order
and perturbs the ray symbolically (simulation of simplicity), so a ray through
a shared edge or vertex of a closed mesh is counted exactly once, with no
epsilon. Crossings are counted one of two ways:

* by part (the default of the solids, ``part`` given): within each part, the
  crossings along a column pair up in depth order into entry and exit, +1 and
  −1; the count of a voxel centre is the number of parts whose parity puts it
  inside, so the solid is the **union of the parts' parity solids**. Parts that
  overlap (CAD assemblies) give their union whatever their orientation, while a
  single part that passes through itself (a pose with self-contact) keeps ray
  parity, which leaves the doubly covered region out and the limbs apart;
* by orientation (``part`` omitted): +1 or −1 by the side the triangle faces,
  the count being the winding number (the non-zero rule).

The three axes then vote ([`vote`][vhks.rays.vote]): a column whose crossings do not sum
to zero went through a hole or crack and abstains; a centre is inside when
more valid axes say inside than outside, a tie being broken by the raw answers
of all three.
"""

from __future__ import annotations

import itertools

import numpy as np

_MAX_CANDIDATES = 1_000_000  # (triangle, column) pairs tested at once: bounds memory


def winding_inside(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    part: np.ndarray | None = None,
) -> np.ndarray:
    """The voted inside test at every voxel centre of a grid.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangles, mesh units (oriented when ``part`` is omitted).
    origin : np.ndarray, shape (3,)
        Centre of voxel (0, 0, 0), mesh units.
    shape : tuple of int
        Grid size.
    pitch : float
        Voxel edge, mesh units.
    part : np.ndarray of int, shape (M,), optional
        Part of each triangle: count crossings by part (see the module notes).

    Returns
    -------
    np.ndarray of bool, shape ``shape``
    """
    votes = []
    for axis in range(3):
        inside, valid_columns = _axis_winding(triangles, origin, shape, pitch, axis, part)
        votes.append((inside, np.expand_dims(valid_columns, axis)))
    return vote(votes)


def vote(votes: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Combine the three axes' answers: valid axes vote, raw answers break ties.

    Parameters
    ----------
    votes : list of (inside, valid)
        Per axis, whether the winding number is non-zero (bool) and whether the
        column's crossings sum to zero (bool, broadcastable to the former).

    Returns
    -------
    np.ndarray of bool
        Inside.
    """
    shape = np.broadcast_shapes(*(p.shape for p, _ in votes))
    inside_votes = np.zeros(shape, dtype=np.uint8)
    valid_votes = np.zeros(shape, dtype=np.uint8)
    raw_inside = np.zeros(shape, dtype=np.uint8)
    for inside, valid in votes:
        inside = inside.astype(np.uint8)
        valid = valid.astype(np.uint8)
        raw_inside += inside
        inside_votes += inside * valid
        valid_votes += valid
    inside_votes *= 2
    tie = (inside_votes == valid_votes) & (raw_inside >= 2)
    return (inside_votes > valid_votes) | tie


class GridRays:
    """The voted inside test at chosen voxels of one grid.

    The test is that of [`winding_inside`][vhks.rays.winding_inside].

    The signed crossings of every column are computed once per axis and kept
    sorted, so any set of voxels is then tested by binary search.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangles, mesh units (oriented when ``part`` is omitted).
    origin, shape, pitch
        The grid.
    part : np.ndarray of int, shape (M,), optional
        Part of each triangle (see [`winding_inside`][vhks.rays.winding_inside]).
    """

    def __init__(
        self,
        triangles: np.ndarray,
        origin: np.ndarray,
        shape: tuple[int, int, int],
        pitch: float,
        part: np.ndarray | None = None,
    ) -> None:
        self.origin, self.shape, self.pitch = origin, shape, pitch
        self._axes = []
        for axis in range(3):
            keys, signs = _crossing_keys(triangles, origin, shape, pitch, axis, part)
            order = np.argsort(keys, kind="stable")
            prefix = np.r_[0, np.cumsum(signs[order], dtype=np.int64)]
            self._axes.append((keys[order], prefix))

    def nearest_voxel(self, points: np.ndarray) -> np.ndarray:
        """Grid indices of the voxels holding mesh-unit points, clipped to the grid, (P, 3)."""
        index = np.rint((points - self.origin) / self.pitch).astype(np.int64)
        return np.clip(index, 0, np.array(self.shape) - 1)

    def inside(self, points: np.ndarray) -> np.ndarray:
        """Inside test at voxels given by grid indices, shape (P, 3) → (P,) bool."""
        votes = []
        for axis, (keys, prefix) in enumerate(self._axes):
            u_axis, v_axis = (a for a in range(3) if a != axis)
            nv, nw = self.shape[v_axis], self.shape[axis]
            column = (points[:, u_axis] * nv + points[:, v_axis]) * (nw + 1)
            start = np.searchsorted(keys, column, side="left")
            before = np.searchsorted(keys, column + points[:, axis], side="right")
            end = np.searchsorted(keys, column + nw, side="right")
            winding = prefix[before] - prefix[start]
            total = prefix[end] - prefix[start]
            votes.append((winding != 0, total == 0))
        return vote(votes)


def column_hits(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    axis: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every crossing of a grid column along one axis by a triangle.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangle corner coordinates, mesh units.
    origin, shape, pitch
        The grid.
    axis : int
        Ray direction, 0, 1 or 2.

    Returns
    -------
    iu, iv : np.ndarray of int64, shape (H,)
        Column indices along the other two axes, in order.
    depth : np.ndarray, shape (H,)
        Crossing coordinate along the ray, mesh units.
    sign : np.ndarray of int8, shape (H,)
        +1 or −1 by the side the triangle faces along the ray.
    triangle : np.ndarray of int64, shape (H,)
        The crossing triangle.
    """
    u_axis, v_axis = (a for a in range(3) if a != axis)
    nu, nv = shape[u_axis], shape[v_axis]
    # Column centres sit on the integer lattice of these grid coordinates.
    plane = (triangles[:, :, [u_axis, v_axis]] - origin[[u_axis, v_axis]]) / pitch
    depth = triangles[:, :, axis]
    lo = np.clip(np.ceil(plane.min(axis=1)), 0, None).astype(np.int64)
    hi = np.minimum(np.floor(plane.max(axis=1)).astype(np.int64), [nu - 1, nv - 1])
    spans = np.clip(hi - lo + 1, 0, None)
    n_columns = spans[:, 0] * spans[:, 1]
    parts = []
    for chunk in chunk_slices(n_columns, _MAX_CANDIDATES):
        iu, iv, hit_depth, sign, tri = _column_crossings(
            plane[chunk], depth[chunk], lo[chunk], spans[chunk], n_columns[chunk]
        )
        parts.append((iu, iv, hit_depth, sign, tri + chunk.start))
    if not parts:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, np.zeros(0), np.zeros(0, dtype=np.int8), empty
    iu, iv, hit_depth, sign, tri = (np.concatenate(column) for column in zip(*parts, strict=True))
    return iu, iv, hit_depth, sign, tri


def _crossing_keys(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    axis: int,
    part: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Counted crossings of the grid columns along one axis, as flat toggle indices.

    Returns
    -------
    keys : np.ndarray of int64, shape (H,)
        For each crossing, ``column * (nw + 1) + w``, where ``column = iu * nv + iv``
        indexes the other two axes in order and w is the first voxel beyond the
        crossing along the ray (0 … nw): the crossing changes the winding
        number of voxels w … nw − 1.
    signs : np.ndarray of int8, shape (H,)
        +1 or −1: entry or exit of the crossing's part in depth order when
        ``part`` is given, else the side the triangle faces along the ray.
    """
    _, v_axis = (a for a in range(3) if a != axis)
    nv, nw = shape[v_axis], shape[axis]
    iu, iv, depth, sign, tri = column_hits(triangles, origin, shape, pitch, axis)
    column = iu * nv + iv
    if part is not None:
        sign = _entry_exit(column, np.asarray(part)[tri], depth)
    first_after = np.floor((depth - origin[axis]) / pitch).astype(np.int64) + 1
    np.clip(first_after, 0, nw, out=first_after)
    return column * (nw + 1) + first_after, sign


def _entry_exit(column: np.ndarray, part: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """+1 for the 1st, 3rd, … crossing of each part along each column in depth order, else −1."""
    order = np.lexsort((depth, part, column))
    c, p = column[order], part[order]
    new_group = np.r_[True, (c[1:] != c[:-1]) | (p[1:] != p[:-1])]
    start = np.maximum.accumulate(np.where(new_group, np.arange(len(c)), 0))
    signs = np.empty(len(c), dtype=np.int8)
    signs[order] = np.where((np.arange(len(c)) - start) % 2 == 0, 1, -1)
    return signs


def _axis_winding(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    axis: int,
    part: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Non-zero crossing count of every voxel centre for rays along one axis.

    Returns
    -------
    inside : np.ndarray of bool, shape ``shape``
        True where the signed crossings before the voxel centre do not sum to zero.
    valid_columns : np.ndarray of bool, shape ``shape`` without ``axis``
        False for columns whose crossings do not sum to zero.
    """
    u_axis, v_axis = (a for a in range(3) if a != axis)
    nu, nv, nw = shape[u_axis], shape[v_axis], shape[axis]
    keys, signs = _crossing_keys(triangles, origin, shape, pitch, axis, part)
    counts = np.bincount(keys, weights=signs, minlength=nu * nv * (nw + 1))
    toggles = np.rint(counts).astype(np.int32).reshape(nu, nv, nw + 1)
    winding = np.cumsum(toggles[:, :, :nw], axis=2, dtype=np.int32)
    valid_columns = toggles.sum(axis=2) == 0
    return np.moveaxis(winding != 0, 2, axis), valid_columns


def chunk_slices(weights: np.ndarray, budget: int) -> list[slice]:
    """Consecutive slices of ``weights`` whose sums stay near ``budget``."""
    total = np.cumsum(weights)
    if len(total) == 0 or total[-1] == 0:
        return []
    cuts = np.searchsorted(total, np.arange(budget, total[-1], budget), side="right")
    edges = np.unique(np.r_[0, cuts, len(weights)])
    return [slice(a, b) for a, b in itertools.pairwise(edges)]


def _column_crossings(
    plane: np.ndarray,
    depth: np.ndarray,
    lo: np.ndarray,
    spans: np.ndarray,
    n_columns: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Columns whose centre lies in a projected triangle, and the crossing depth.

    Parameters
    ----------
    plane : np.ndarray, shape (M, 3, 2)
        Projected corners in grid units (column centres are integer points).
    depth : np.ndarray, shape (M, 3)
        Corner coordinates along the ray, mesh units.
    lo, spans : np.ndarray, shape (M, 2)
        First column and number of columns of each triangle's bounding box.
    n_columns : np.ndarray, shape (M,)
        ``spans[:, 0] * spans[:, 1]``.

    Returns
    -------
    iu, iv : np.ndarray of int64, shape (H,)
        Column indices of the H crossings.
    hit_depth : np.ndarray, shape (H,)
        Crossing coordinate along the ray, mesh units.
    sign : np.ndarray of int8, shape (H,)
        Orientation of the projected triangle, ±1.
    tri : np.ndarray of int64, shape (H,)
        Index of the crossing triangle in ``plane``.
    """
    tri = np.repeat(np.arange(len(plane)), n_columns)
    local = np.arange(len(tri)) - np.repeat(np.cumsum(n_columns) - n_columns, n_columns)
    span_v = spans[tri, 1]
    iu = lo[tri, 0] + local // span_v
    iv = lo[tri, 1] + local % span_v
    point = np.stack([iu, iv], axis=1).astype(np.float64)
    corners = plane[tri]
    edge = [
        _edge_function(corners[:, a], corners[:, b], point) for a, b in ((1, 2), (2, 0), (0, 1))
    ]
    values = np.stack([e[0] for e in edge], axis=1)
    signs = np.stack([e[1] for e in edge], axis=1)
    area = values.sum(axis=1)
    hit = (signs[:, 0] == signs[:, 1]) & (signs[:, 1] == signs[:, 2]) & (area != 0)
    weights = values[hit] / area[hit, None]
    hit_depth = np.einsum("ij,ij->i", weights, depth[tri[hit]])
    sign = np.where(area[hit] > 0, 1, -1).astype(np.int8)
    return iu[hit], iv[hit], hit_depth, sign, tri[hit]


def _edge_function(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed area of (a, b, p) and its sign under a symbolic perturbation of p.

    The value is computed with the edge's end points in lexicographic order and
    negated afterwards, so the two triangles sharing an edge evaluate the very
    same number; a zero is replaced by the sign the point would get when moved
    by (ε, ε²). Together this counts a ray through an edge or vertex once.

    Parameters
    ----------
    a, b : np.ndarray, shape (H, 2)
        Edge end points.
    p : np.ndarray, shape (H, 2)
        Query points.

    Returns
    -------
    value : np.ndarray, shape (H,)
        Twice the signed area of (a, b, p).
    sign : np.ndarray of int8, shape (H,)
        Never zero.
    """
    swap = (a[:, 0] > b[:, 0]) | ((a[:, 0] == b[:, 0]) & (a[:, 1] > b[:, 1]))
    first = np.where(swap[:, None], b, a)
    second = np.where(swap[:, None], a, b)
    du, dv = (second - first).T
    value = du * (p[:, 1] - first[:, 1]) - dv * (p[:, 0] - first[:, 0])
    tie = np.where(dv != 0, -dv, du)
    sign = np.sign(np.where(value != 0, value, tie)).astype(np.int8)
    orientation = np.where(swap, -1, 1)
    return value * orientation, sign * orientation.astype(np.int8)
