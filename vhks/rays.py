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
from dataclasses import dataclass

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

    def inside_blocks(self, cells: np.ndarray, r: int) -> np.ndarray:
        """Inside test at every voxel of r³ blocks: cells of a grid r times coarser.

        Equal to ``inside`` at the block's voxels, in the order of
        ``(cells[:, None] * r + offsets).reshape(-1, 3)`` with ``offsets`` the r³
        offsets in C order; the start and end of each column are searched once per
        block row rather than once per voxel.

        Parameters
        ----------
        cells : np.ndarray of int, shape (C, 3)
            Coarse cell indices.
        r : int
            Voxels per cell edge.

        Returns
        -------
        np.ndarray of bool, shape (C · r³,)
        """
        steps = np.arange(r)
        grid = [
            (cells[:, axis] * r).reshape(-1, 1, 1, 1) + steps.reshape(shape)
            for axis, shape in enumerate([(1, r, 1, 1), (1, 1, r, 1), (1, 1, 1, r)])
        ]
        votes = []
        for axis, (keys, prefix) in enumerate(self._axes):
            u_axis, v_axis = (a for a in range(3) if a != axis)
            nv, nw = self.shape[v_axis], self.shape[axis]
            # the column does not change along the ray's own axis: one search per row
            column = (grid[u_axis] * nv + grid[v_axis]) * (nw + 1)
            start = np.searchsorted(keys, column, side="left")
            end = np.searchsorted(keys, column + nw, side="right")
            before = np.searchsorted(keys, column + grid[axis], side="right")
            winding = prefix[before] - prefix[start]
            votes.append((winding != 0, prefix[end] == prefix[start]))
        return vote(votes).reshape(-1)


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
    # integer toggles added in place: a weighted bincount would make a float64 grid
    toggles = np.zeros(nu * nv * (nw + 1), dtype=np.int32)
    np.add.at(toggles, keys, signs)
    toggles = toggles.reshape(nu, nv, nw + 1)
    winding = np.cumsum(toggles[:, :, :nw], axis=2, dtype=np.int32)
    valid_columns = winding[:, :, -1] + toggles[:, :, nw] == 0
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
    pu, pv = iu.astype(np.float64), iv.astype(np.float64)
    values, signs = [], []
    for a, b in ((1, 2), (2, 0), (0, 1)):
        value, sign = _edge_function(_Edge.of(plane[:, a], plane[:, b]), tri, pu, pv)
        values.append(value)
        signs.append(sign)
    area = values[0] + values[1] + values[2]
    hit = (signs[0] == signs[1]) & (signs[1] == signs[2]) & (area != 0)
    weights = np.stack([v[hit] for v in values], axis=1) / area[hit, None]
    hit_depth = np.einsum("ij,ij->i", weights, depth[tri[hit]])
    sign = np.where(area[hit] > 0, 1, -1).astype(np.int8)
    return iu[hit], iv[hit], hit_depth, sign, tri[hit]


@dataclass(frozen=True)
class _Edge:
    """One edge of each triangle, its end points in lexicographic order.

    Attributes
    ----------
    first_u, first_v : np.ndarray, shape (M,)
        The lexicographically first end point.
    du, dv : np.ndarray, shape (M,)
        Second end point less the first.
    tie : np.ndarray of int8, shape (M,)
        Sign a point on the edge's line gets when moved by (ε, ε²).
    orientation : np.ndarray of int8, shape (M,)
        −1 where the ordering swapped the edge's end points, else +1.
    """

    first_u: np.ndarray
    first_v: np.ndarray
    du: np.ndarray
    dv: np.ndarray
    tie: np.ndarray
    orientation: np.ndarray

    @classmethod
    def of(cls, a: np.ndarray, b: np.ndarray) -> _Edge:
        """The edges from corners ``a`` to ``b``, both of shape (M, 2)."""
        swap = (a[:, 0] > b[:, 0]) | ((a[:, 0] == b[:, 0]) & (a[:, 1] > b[:, 1]))
        first = np.where(swap[:, None], b, a)
        second = np.where(swap[:, None], a, b)
        du, dv = (second - first).T
        tie = np.sign(np.where(dv != 0, -dv, du)).astype(np.int8)
        orientation = np.where(swap, -1, 1).astype(np.int8)
        return cls(first[:, 0], first[:, 1], du, dv, tie, orientation)


def _edge_function(
    edge: _Edge, tri: np.ndarray, pu: np.ndarray, pv: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Signed area of (a, b, p) and its sign under a symbolic perturbation of p.

    The value is computed with the edge's end points in lexicographic order and
    negated afterwards, so the two triangles sharing an edge evaluate the very
    same number; a zero is replaced by the sign the point would get when moved
    by (ε, ε²). Together this counts a ray through an edge or vertex once.

    Parameters
    ----------
    edge : _Edge
        One edge of each of M triangles.
    tri : np.ndarray of int64, shape (H,)
        Triangle of each query.
    pu, pv : np.ndarray, shape (H,)
        Query points.

    Returns
    -------
    value : np.ndarray, shape (H,)
        Twice the signed area of (a, b, p).
    sign : np.ndarray of int8, shape (H,)
        Never zero.
    """
    value = edge.du[tri] * (pv - edge.first_v[tri]) - edge.dv[tri] * (pu - edge.first_u[tri])
    sign = np.sign(value).astype(np.int8)
    zero = sign == 0
    sign[zero] = edge.tie[tri[zero]]
    orientation = edge.orientation[tri]
    return value * orientation, sign * orientation
