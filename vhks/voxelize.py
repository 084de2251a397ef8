"""Solid: rasterize the inside of a closed triangle mesh to a regular voxel grid.

Inside test
-----------
Occupancy is decided at the centres of a fine grid by ray parity along each of
the three grid axes, and the three answers are combined by a vote:

* One ray per grid column and axis. Every triangle whose projection contains the
  column centre is a crossing; a centre is inside for that axis when an odd
  number of crossings lie before it. The point-in-triangle test evaluates edge
  functions with the edge's end points in a canonical order and perturbs the ray
  symbolically (simulation of simplicity), so a ray through a shared edge or
  vertex of a closed mesh is counted exactly once: the parity is exact for a
  closed surface, with no epsilon.
* A column crossed an odd number of times cannot be right (the ray went through
  a hole or crack); it abstains from the vote.
* A centre is inside when more valid axes say inside than outside; a tie is
  broken by the raw parity of all three axes.

Guarantees: for a closed (watertight) mesh the result equals the exact
point-in-solid test at every fine centre (crossings exactly at a centre are
resolved consistently). Where a self-intersecting mesh overlaps itself, the
overlap counts as outside (parity, not winding number). A hole or crack smaller
than a few voxels only corrupts the columns through it, which the two other axes
out-vote, so the interior is kept.

Cells
-----
The solid is described on cells of edge ``pitch``; each cell is split into
``supersampling``³ fine voxels. A cell's ``fill`` is the fraction of its fine
voxels inside, and the ``conductance`` between two face-adjacent cells is the
fraction of their shared face crossed by inside fine-voxel pairs, but at least
the harmonic mean of the two fills (see :func:`_aggregate`). This is a
cut-cell finite-volume description: thin parts keep their mass and
connectivity, and the heat kernel converges much faster with resolution than
on binary voxels. With ``supersampling=1`` it is exactly the paper's binary
rasterization (fill and conductance all 1).

Grid placement is symmetric about the mesh's bounding-box centre, so integer
translations and 90° rotations of the mesh give the same (permuted) cells.
"""

from __future__ import annotations

import itertools
import logging
import math
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp
import trimesh
from scipy.sparse import csgraph

from vhks.errors import ConfigError, MeshError

logger = logging.getLogger(__name__)

_MAX_CANDIDATES = 1_000_000  # (triangle, column) pairs tested at once: bounds memory
_MAX_FINE_VOXELS = 2**28


@dataclass(frozen=True)
class Solid:
    """The inside of a mesh as cells of a regular grid.

    Attributes
    ----------
    voxels : np.ndarray of int32, shape (N, 3)
        Grid indices of the cells that hold some of the solid, in C order.
    shape : tuple of int
        Grid size (nx, ny, nz) in cells.
    origin : np.ndarray of float, shape (3,)
        Mesh-unit coordinates of the centre of cell (0, 0, 0).
    pitch : float
        Cell edge h, in mesh units.
    fill : np.ndarray of float, shape (N,)
        Fraction of each cell inside the solid, in (0, 1].
    links : np.ndarray of int64, shape (E, 2)
        Face-adjacent cell pairs (i < j) through which the solid is connected.
    conductance : np.ndarray of float, shape (E,)
        Open fraction of each link's shared face, in (0, 1].
    n_components : int
        Number of connected components kept.
    supersampling : int
        Fine voxels per cell edge used to measure fill and conductance.
    """

    voxels: np.ndarray
    shape: tuple[int, int, int]
    origin: np.ndarray
    pitch: float
    fill: np.ndarray
    links: np.ndarray
    conductance: np.ndarray
    n_components: int = 1
    supersampling: int = 1
    dropped_volume: float = field(default=0.0)

    @property
    def n_voxels(self) -> int:
        """Number of cells N."""
        return len(self.voxels)

    @property
    def voxel_volume(self) -> float:
        """Volume of one cell, h³, in mesh units³."""
        return self.pitch**3

    @property
    def mass(self) -> np.ndarray:
        """Volume of the solid in each cell, fill · h³, shape (N,), mesh units³."""
        return self.fill * self.voxel_volume

    @property
    def volume(self) -> float:
        """Volume of the solid, Σ fill · h³, in mesh units³."""
        return float(self.fill.sum()) * self.voxel_volume

    @property
    def occupancy(self) -> np.ndarray:
        """Boolean grid of shape ``shape``, True on the cells of the solid."""
        grid = np.zeros(self.shape, dtype=bool)
        grid[tuple(self.voxels.T)] = True
        return grid

    def centers(self) -> np.ndarray:
        """Mesh-unit coordinates of the cell centres, shape (N, 3)."""
        return self.origin + self.voxels * self.pitch


def voxelize(
    mesh: trimesh.Trimesh,
    pitch: float | None = None,
    target_voxels: int = 10_000,
    supersampling: int = 3,
    min_component_fraction: float = 0.01,
) -> Solid:
    """Rasterize the solid bounded by a mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        A closed (or nearly closed) triangle mesh.
    pitch : float, optional
        Cell edge in mesh units (the paper's fixed voxel size). When omitted, the
        pitch is chosen so the solid's volume is about ``target_voxels`` cells,
        h = (V / target_voxels)^(1/3): a shape and its scaled copy get the same grid.
    target_voxels : int
        Solid volume, in cells, aimed at in volume-normalized mode. Partly filled
        boundary cells make the cell count N somewhat larger.
    supersampling : int
        Fine voxels per cell edge (1 gives binary voxels).
    min_component_fraction : float
        Connected components holding less than this fraction of the largest
        one's volume are dropped: they are discretization islands (a thin part
        cut by the grid), whose heat kernel would be a large constant. Use 0 to
        keep every component.

    Returns
    -------
    Solid
        The cells of the solid.

    Raises
    ------
    MeshError
        If the mesh encloses no volume at the chosen resolution.
    ConfigError
        If a parameter is out of range.
    """
    if supersampling < 1:
        raise ConfigError(f"supersampling must be at least 1, got {supersampling}")
    if not 0 <= min_component_fraction <= 1:
        raise ConfigError(
            f"min_component_fraction must lie in [0, 1], got {min_component_fraction}"
        )
    if pitch is not None:
        if not np.isfinite(pitch) or pitch <= 0:
            raise ConfigError(f"pitch must be a positive number, got {pitch}")
        pitch = float(pitch)
    else:
        if target_voxels < 1:
            raise ConfigError(f"target_voxels must be at least 1, got {target_voxels}")
        pitch = volume_normalized_pitch(mesh, target_voxels)
    origin, shape = grid_for_bounds(np.asarray(mesh.bounds), pitch)
    if math.prod(shape) * supersampling**3 > _MAX_FINE_VOXELS:
        raise ConfigError(
            f"pitch {pitch:g} with supersampling {supersampling} needs a grid of {shape} "
            f"cells of {supersampling}^3 voxels, too large: use a larger pitch or fewer "
            "target voxels"
        )
    solid = cut_cells(mesh, origin, shape, pitch, supersampling)
    return keep_components(solid, min_component_fraction)


def volume_normalized_pitch(mesh: trimesh.Trimesh, target_voxels: int) -> float:
    """Pitch h at which the solid's volume is about ``target_voxels`` cells.

    A watertight mesh's own volume gives the pitch at once. For open meshes it
    is unreliable, so the volume is counted by rasterization at trial pitches,
    refined until it agrees with the target to 1 %. (Where a mesh overlaps
    itself, the parity fill holds 3–5 % less than its signed volume: the grid is
    then 1–2 % finer than the target, and the descriptor, normalized by the
    cells' own volume, does not change unit.)

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The mesh.
    target_voxels : int
        Aimed-at volume in cells.

    Returns
    -------
    float
        The pitch, in mesh units.
    """
    if mesh.is_watertight and mesh.volume > 0:
        return float(mesh.volume / target_voxels) ** (1 / 3)
    bounds = np.asarray(mesh.bounds)
    pitch = float(np.prod(bounds[1] - bounds[0]) / target_voxels) ** (1 / 3)
    for _ in range(6):
        origin, shape = grid_for_bounds(bounds, pitch)
        count = int(np.count_nonzero(rasterize(mesh, origin, shape, pitch)))
        if count == 0:
            pitch /= 2
            continue
        new_pitch = pitch * (count / target_voxels) ** (1 / 3)
        if abs(new_pitch / pitch - 1) < 0.01:
            return new_pitch
        pitch = new_pitch
    return pitch


def grid_for_bounds(bounds: np.ndarray, pitch: float) -> tuple[np.ndarray, tuple[int, int, int]]:
    """Grid covering a bounding box, centred on it.

    Parameters
    ----------
    bounds : np.ndarray, shape (2, 3)
        Lower and upper corner, mesh units.
    pitch : float
        Cell edge, mesh units.

    Returns
    -------
    origin : np.ndarray, shape (3,)
        Centre of cell (0, 0, 0).
    shape : tuple of int
        Grid size (nx, ny, nz).
    """
    centre = (bounds[0] + bounds[1]) / 2
    # One cell per pitch of extent: a box of a x b x c pitches gives exactly
    # a x b x c cells, none of whose centres lies on the surface.
    counts = np.maximum(np.ceil((bounds[1] - bounds[0]) / pitch - 1e-6), 1).astype(int)
    origin = centre - (counts - 1) / 2 * pitch
    return origin, (int(counts[0]), int(counts[1]), int(counts[2]))


def rasterize(
    mesh: trimesh.Trimesh, origin: np.ndarray, shape: tuple[int, int, int], pitch: float
) -> np.ndarray:
    """Inside test at the centres of a grid, by three-axis ray parity with a vote.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface.
    origin : np.ndarray, shape (3,)
        Centre of voxel (0, 0, 0), mesh units.
    shape : tuple of int
        Grid size.
    pitch : float
        Voxel edge, mesh units.

    Returns
    -------
    np.ndarray of bool, shape ``shape``
        True where the centre is inside.
    """
    triangles = np.asarray(mesh.vertices, dtype=np.float64)[np.asarray(mesh.faces)]
    votes = []
    for axis in range(3):
        parity, valid_columns = _axis_parity(triangles, origin, shape, pitch, axis)
        votes.append((parity, np.expand_dims(valid_columns, axis)))
    return _vote(votes)


def _vote(votes: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Combine the three axes' parities: valid axes vote, raw parity breaks ties.

    Parameters
    ----------
    votes : list of (parity, valid)
        Per axis, the inside parity (uint8, 0 or 1) and whether the column was
        crossed an even number of times (bool, broadcastable to the parity).

    Returns
    -------
    np.ndarray of bool
        Inside.
    """
    shape = np.broadcast_shapes(*(p.shape for p, _ in votes))
    inside_votes = np.zeros(shape, dtype=np.uint8)
    valid_votes = np.zeros(shape, dtype=np.uint8)
    raw_inside = np.zeros(shape, dtype=np.uint8)
    for parity, valid in votes:
        valid = valid.astype(np.uint8)
        raw_inside += parity
        inside_votes += parity * valid
        valid_votes += valid
    inside_votes *= 2
    tie = (inside_votes == valid_votes) & (raw_inside >= 2)
    return (inside_votes > valid_votes) | tie


def cut_cells(
    mesh: trimesh.Trimesh,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    supersampling: int,
) -> Solid:
    """Cells of ``supersampling``³ fine voxels: fill fractions and face conductances.

    Only the cells that a triangle's bounding box touches are sampled finely; any
    other cell lies wholly inside or wholly outside, which its centre tells. The
    cost therefore grows with the surface, not with the bounding box.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface.
    origin, shape, pitch
        The cell grid (see :func:`grid_for_bounds`).
    supersampling : int
        Fine voxels per cell edge, r.

    Returns
    -------
    Solid
        All cells holding part of the solid (components not yet filtered).

    Raises
    ------
    MeshError
        If no cell holds any of the solid.
    """
    r = supersampling
    triangles = np.asarray(mesh.vertices, dtype=np.float64)[np.asarray(mesh.faces)]
    centre_inside = rasterize(mesh, origin, shape, pitch)
    surface = _surface_cells(triangles, origin, shape, pitch) if r > 1 else np.zeros(shape, bool)
    surface_index = np.argwhere(surface)
    offsets = np.stack(np.unravel_index(np.arange(r**3), (r, r, r)), axis=1)
    fine_points = (surface_index[:, None, :] * r + offsets[None]).reshape(-1, 3)
    fine_origin = origin - (r - 1) / 2 * (pitch / r)
    fine_shape = (shape[0] * r, shape[1] * r, shape[2] * r)
    fine_inside = _inside_at(triangles, fine_points, fine_origin, fine_shape, pitch / r)
    surface_blocks = fine_inside.reshape(-1, r, r, r)

    whole = centre_inside & ~surface
    partial = np.zeros(shape, dtype=bool)
    partial[tuple(surface_index.T)] = surface_blocks.any(axis=(1, 2, 3))
    occupied = whole | partial
    if not occupied.any():
        raise MeshError(
            "the mesh encloses no volume at this resolution (is it an open surface, "
            "or thinner than one voxel?)"
        )
    voxels = np.argwhere(occupied)
    cell_id = np.full(shape, -1, dtype=np.int64)
    cell_id[occupied] = np.arange(len(voxels))
    blocks = np.ones((len(voxels), r, r, r), dtype=bool)
    keep_surface = surface_blocks.any(axis=(1, 2, 3))
    blocks[cell_id[tuple(surface_index[keep_surface].T)]] = surface_blocks[keep_surface]
    fill = blocks.sum(axis=(1, 2, 3)) / r**3
    links, conductance = _cell_links(occupied, cell_id, blocks, fill)
    return Solid(
        voxels=voxels.astype(np.int32),
        shape=shape,
        origin=origin,
        pitch=pitch,
        fill=fill,
        links=links,
        conductance=conductance,
        supersampling=r,
    )


def _cell_links(
    occupied: np.ndarray, cell_id: np.ndarray, blocks: np.ndarray, fill: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Face-adjacent cell pairs with inside fine-voxel pairs across the face."""
    r = blocks.shape[1]
    links, conductance = [], []
    for axis in range(3):
        lower = [slice(None)] * 3
        upper = [slice(None)] * 3
        lower[axis] = slice(0, -1)
        upper[axis] = slice(1, None)
        both = occupied[tuple(lower)] & occupied[tuple(upper)]
        a = cell_id[tuple(lower)][both]
        b = cell_id[tuple(upper)][both]
        # last fine layer of the lower cell against the first of the upper one
        crossing = blocks[a].take(r - 1, axis=axis + 1) & blocks[b].take(0, axis=axis + 1)
        count = crossing.sum(axis=(1, 2))
        linked = count > 0
        a, b, count = a[linked], b[linked], count[linked]
        # Fine sampling misses necks thinner than a fine voxel and would trap
        # heat in the tips beyond them (ear and finger tips: 10x the heat
        # kernel of a 1e5-voxel reference). The harmonic mean of the two
        # fills, the face coefficient of a diffusion whose conductivity is the
        # fill, bounds the conductance from below.
        harmonic = 2 * fill[a] * fill[b] / (fill[a] + fill[b])
        links.append(np.stack([a, b], axis=1))
        conductance.append(np.maximum(count / r**2, harmonic))
    return np.concatenate(links), np.concatenate(conductance)


def _surface_cells(
    triangles: np.ndarray, origin: np.ndarray, shape: tuple[int, int, int], pitch: float
) -> np.ndarray:
    """Cells that some triangle's bounding box overlaps, as a boolean grid."""
    # cell i spans [origin + (i - 1/2) h, origin + (i + 1/2) h)
    lo = np.floor((triangles.min(axis=1) - origin) / pitch + 0.5).astype(np.int64)
    hi = np.floor((triangles.max(axis=1) - origin) / pitch + 0.5).astype(np.int64)
    lo = np.clip(lo, 0, np.array(shape) - 1)
    hi = np.clip(hi, 0, np.array(shape) - 1)
    spans = hi - lo + 1
    n_cells = spans.prod(axis=1)
    surface = np.zeros(math.prod(shape), dtype=bool)
    for chunk in _chunk_slices(n_cells, _MAX_CANDIDATES):
        counts = n_cells[chunk]
        tri = np.repeat(np.arange(len(counts)), counts)
        local = np.arange(len(tri)) - np.repeat(np.cumsum(counts) - counts, counts)
        span = spans[chunk][tri]
        index = lo[chunk][tri] + np.stack(
            [
                local // (span[:, 1] * span[:, 2]),
                (local // span[:, 2]) % span[:, 1],
                local % span[:, 2],
            ],
            axis=1,
        )
        surface[np.ravel_multi_index(index.T, shape)] = True
    return surface.reshape(shape)


def keep_components(solid: Solid, min_component_fraction: float = 0.01) -> Solid:
    """Drop connected components much smaller than the largest.

    Parameters
    ----------
    solid : Solid
        The rasterized solid.
    min_component_fraction : float
        Components with less than this fraction of the largest one's volume are
        dropped; 0 keeps every component.

    Returns
    -------
    Solid
        The solid with ``n_components`` set to the number of components kept.
        Each kept component contributes one zero eigenvalue to the Laplacian;
        the heat kernel is block diagonal and stays well defined, tending to
        1 / (volume of the component) at large t.
    """
    n = solid.n_voxels
    graph = sp.coo_array(
        (np.ones(len(solid.links)), (solid.links[:, 0], solid.links[:, 1])), shape=(n, n)
    )
    n_labels, labels = csgraph.connected_components(graph, directed=False)
    volumes = np.bincount(labels, weights=solid.fill, minlength=n_labels)
    keep_label = volumes >= min_component_fraction * volumes.max()
    if keep_label.all():
        return replace(solid, n_components=n_labels)
    keep = keep_label[labels]
    new_index = np.cumsum(keep) - 1
    kept_links = keep[solid.links[:, 0]] & keep[solid.links[:, 1]]
    dropped = float(solid.fill[~keep].sum()) * solid.voxel_volume
    logger.debug("dropped %d small components (volume %.3g)", int((~keep_label).sum()), dropped)
    return Solid(
        voxels=solid.voxels[keep],
        shape=solid.shape,
        origin=solid.origin,
        pitch=solid.pitch,
        fill=solid.fill[keep],
        links=new_index[solid.links[kept_links]],
        conductance=solid.conductance[kept_links],
        n_components=int(keep_label.sum()),
        supersampling=solid.supersampling,
        dropped_volume=solid.dropped_volume + dropped,
    )


def _crossing_keys(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    axis: int,
) -> np.ndarray:
    """Crossings of the grid columns along one axis, as flat toggle indices.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangle corner coordinates, mesh units.
    origin, shape, pitch
        The grid (see :func:`grid_for_bounds`).
    axis : int
        Ray direction, 0, 1 or 2.

    Returns
    -------
    np.ndarray of int64, shape (H,)
        For each crossing, ``column * (nw + 1) + w``, where ``column = iu * nv + iv``
        indexes the other two axes in order and w is the first voxel beyond the
        crossing along the ray (0 … nw): the crossing toggles voxels w … nw − 1.
    """
    u_axis, v_axis = (a for a in range(3) if a != axis)
    nu, nv, nw = shape[u_axis], shape[v_axis], shape[axis]
    # Column centres sit on the integer lattice of these grid coordinates.
    plane = (triangles[:, :, [u_axis, v_axis]] - origin[[u_axis, v_axis]]) / pitch
    depth = triangles[:, :, axis]
    lo = np.clip(np.ceil(plane.min(axis=1)), 0, None).astype(np.int64)
    hi = np.minimum(np.floor(plane.max(axis=1)).astype(np.int64), [nu - 1, nv - 1])
    spans = np.clip(hi - lo + 1, 0, None)
    n_columns = spans[:, 0] * spans[:, 1]
    keys = []
    for chunk in _chunk_slices(n_columns, _MAX_CANDIDATES):
        iu, iv, hit_depth = _column_crossings(
            plane[chunk], depth[chunk], lo[chunk], spans[chunk], n_columns[chunk]
        )
        first_after = np.floor((hit_depth - origin[axis]) / pitch).astype(np.int64) + 1
        np.clip(first_after, 0, nw, out=first_after)
        keys.append((iu * nv + iv) * (nw + 1) + first_after)
    return np.concatenate(keys) if keys else np.zeros(0, dtype=np.int64)


def _axis_parity(
    triangles: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    axis: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Inside parity of every voxel centre for rays along one axis.

    Returns
    -------
    parity : np.ndarray of uint8, shape ``shape``
        1 where an odd number of crossings lie before the voxel centre.
    valid_columns : np.ndarray of bool, shape ``shape`` without ``axis``
        False for columns crossed an odd number of times.
    """
    u_axis, v_axis = (a for a in range(3) if a != axis)
    nu, nv, nw = shape[u_axis], shape[v_axis], shape[axis]
    keys = _crossing_keys(triangles, origin, shape, pitch, axis)
    counts = np.bincount(keys, minlength=nu * nv * (nw + 1))
    # Only parities matter, so uint8 sums that wrap modulo 256 are exact here.
    toggles = counts.astype(np.uint8).reshape(nu, nv, nw + 1)
    parity = np.cumsum(toggles[:, :, :nw], axis=2, dtype=np.uint8)
    parity &= 1
    valid_columns = (toggles.sum(axis=2, dtype=np.uint8) & 1) == 0
    return np.moveaxis(parity, 2, axis), valid_columns


def _inside_at(
    triangles: np.ndarray,
    points: np.ndarray,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
) -> np.ndarray:
    """The inside test of :func:`rasterize` at some voxels of a grid only.

    Parameters
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Triangle corners, mesh units.
    points : np.ndarray of int, shape (P, 3)
        Grid indices of the voxels to test.
    origin, shape, pitch
        The grid.

    Returns
    -------
    np.ndarray of bool, shape (P,)
        Same answers as ``rasterize(...)[tuple(points.T)]``.
    """
    votes = []
    for axis in range(3):
        u_axis, v_axis = (a for a in range(3) if a != axis)
        nv, nw = shape[v_axis], shape[axis]
        keys = np.sort(_crossing_keys(triangles, origin, shape, pitch, axis))
        column = (points[:, u_axis] * nv + points[:, v_axis]) * (nw + 1)
        start = np.searchsorted(keys, column, side="left")
        before = np.searchsorted(keys, column + points[:, axis], side="right") - start
        total = np.searchsorted(keys, column + nw, side="right") - start
        votes.append(((before & 1).astype(np.uint8), (total & 1) == 0))
    return _vote(votes)


def _chunk_slices(weights: np.ndarray, budget: int) -> list[slice]:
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
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
    return iu[hit], iv[hit], hit_depth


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
