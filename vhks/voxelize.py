"""Solid: rasterize the inside of a triangle mesh or polygon soup to a regular voxel grid.

Inside test
-----------
The faces are grouped into parts (faces joined by manifold edges, see
[`vhks.orientation`][vhks.orientation]). Occupancy is decided at the centres of a fine grid by
ray crossings along each of the three grid axes (see [`vhks.rays`][vhks.rays]): within
each part the crossings of a column pair up into entry and exit, and a centre
is inside when some part's parity says so, so the solid is the union of the
parts' parity solids. The three axes vote; a column whose parts are crossed an
odd number of times (a ray through a hole or crack) abstains.

Guarantees: for a closed mesh the result equals the exact point-in-solid test
at every fine centre (crossings exactly at a centre are resolved
consistently); separate parts that overlap give their union, whatever their
orientation; a single part that passes through itself keeps parity (the doubly
covered region is left out, which keeps touching limbs apart). A hole or crack
smaller than a few voxels only corrupts the columns through it, which the two
other axes out-vote, so the interior is kept. Surfaces that enclose no volume
(single-sided sheets, open shells, plates thinner than a fine voxel) are given
a thin slab (see [`vhks.sheets`][vhks.sheets]), so they count and connect what they
touch; a mesh that is one closed part is left as it is.

Cells
-----
The solid is described on cells of edge ``pitch``; each cell is split into
``supersampling``³ fine voxels. A cell's ``fill`` is the fraction of its fine
voxels inside, and the ``conductance`` between two face-adjacent cells is the
fraction of their shared face crossed by inside fine-voxel pairs, but at least
the harmonic mean of the two fills (see `_aggregate`). This is a
cut-cell finite-volume description: thin parts keep their mass and
connectivity, and the heat kernel converges much faster with resolution than
on binary voxels. With ``supersampling=1`` it is exactly the paper's binary
rasterization (fill and conductance all 1).

Grid placement is symmetric about the mesh's bounding-box centre, so integer
translations and 90° rotations of the mesh give the same (permuted) cells.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np
import scipy.sparse as sp
import trimesh
from scipy.sparse import csgraph

from vhks.errors import ConfigError, MeshError
from vhks.orientation import orient_parts
from vhks.rays import GridRays, chunk_slices, winding_inside
from vhks.sheets import find_sheets

logger = logging.getLogger(__name__)
_MAX_CANDIDATES = 1_000_000  # (triangle, column) pairs tested at once: bounds memory
_MAX_FINE_VOXELS = 2**28

MIN_COMPACTNESS = 0.005
"""Floor of the compactness V / A^(3/2) used to choose the grid.

The pitch of volume normalization is that of a solid of volume
max(V, κ A^(3/2)), A the surface area less the faces buried inside other parts.
For compact shapes (a ball has 1 / (6√π) ≈ 0.094; the clean benchmark shapes
lie above the floor) nothing changes; a model that encloses little or no volume (a
sheet, an open shell) gets a grid sized by its area instead of a pitch that
follows a near-zero volume."""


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
    dropped_volume : float
        Volume of the components dropped as too small, mesh units³.
    component : np.ndarray of int64, shape (N,), optional
        Component of each cell, 0 … n_components − 1 (None when not labelled).
    surface_area : float
        Area of the input surface, mesh units².
    boundary_area : float
        Estimated area of the solid's boundary, mesh units²: the surface with
        one side inside, plus both sides of the sheets.
    sheet_area : float
        Area of the surface that enclosed no volume and was given a slab.
    open_area : float
        Area of the surface in parts with a boundary or non-manifold edge.
    shell_thickness : float
        Thickness of the slab given to sheets, mesh units.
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
    dropped_volume: float = 0.0
    component: np.ndarray | None = field(default=None, repr=False)
    surface_area: float = 0.0
    boundary_area: float = 0.0
    sheet_area: float = 0.0
    open_area: float = 0.0
    shell_thickness: float = 0.0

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

    def summary(self) -> dict:
        """JSON-ready description of what the solid is made of."""
        area = self.surface_area or 1.0
        return {
            "volume": self.volume,
            "components": self.n_components,
            "dropped_volume": self.dropped_volume,
            "shell": self.sheet_area > 0,
            "shell_thickness": self.shell_thickness if self.sheet_area > 0 else 0.0,
            "sheet_fraction": self.sheet_area / area,
            "open_fraction": self.open_area / area,
        }


def voxelize(
    mesh: trimesh.Trimesh,
    pitch: float | None = None,
    target_voxels: int = 10_000,
    supersampling: int = 3,
    min_component_fraction: float = 0.01,
    min_compactness: float = MIN_COMPACTNESS,
    sheets: bool = True,
) -> Solid:
    """Rasterize the solid bounded by a mesh or polygon soup.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        A triangle mesh: closed or not, in one or many parts, which may
        overlap and be oriented any way.
    pitch : float, optional
        Cell edge in mesh units (the paper's fixed voxel size). When omitted, the
        pitch is chosen so the solid's volume is about ``target_voxels`` cells,
        h = (V / target_voxels)^(1/3), with V floored by ``min_compactness``: a
        shape and its scaled copy get the same grid.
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
    min_compactness : float
        κ of [`MIN_COMPACTNESS`][vhks.voxelize.MIN_COMPACTNESS]: the pitch never falls below that of
        a solid of volume κ A^(3/2), A the surface area.
    sheets : bool
        Give surfaces that enclose no volume a slab (see [`vhks.sheets`][vhks.sheets]);
        only with ``supersampling`` > 1.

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
    if not 0 <= min_compactness <= 0.09:
        raise ConfigError(f"min_compactness must lie in [0, 0.09], got {min_compactness}")
    surface = oriented_surface(mesh)
    if pitch is not None:
        if not np.isfinite(pitch) or pitch <= 0:
            raise ConfigError(f"pitch must be a positive number, got {pitch}")
        pitch = float(pitch)
    else:
        if target_voxels < 1:
            raise ConfigError(f"target_voxels must be at least 1, got {target_voxels}")
        pitch = volume_normalized_pitch(surface, target_voxels, min_compactness)
    origin, shape = grid_for_bounds(surface.bounds, pitch)
    if math.prod(shape) * supersampling**3 > _MAX_FINE_VOXELS:
        raise ConfigError(
            f"pitch {pitch:g} with supersampling {supersampling} needs a grid of {shape} "
            f"cells of {supersampling}^3 voxels, too large: use a larger pitch or fewer "
            "target voxels"
        )
    solid = cut_cells(surface, origin, shape, pitch, supersampling, sheets)
    return keep_components(solid, min_component_fraction)


@dataclass(frozen=True)
class OrientedSurface:
    """Triangles of a mesh, oriented outward part by part.

    See [`vhks.orientation`][vhks.orientation].

    Attributes
    ----------
    triangles : np.ndarray, shape (M, 3, 3)
        Corner coordinates, mesh units.
    part : np.ndarray of int64, shape (M,)
        Part of each triangle.
    closed : np.ndarray of bool, shape (n_parts,)
        Parts without a boundary or non-manifold edge.
    """

    triangles: np.ndarray
    part: np.ndarray
    closed: np.ndarray

    @property
    def bounds(self) -> np.ndarray:
        """Lower and upper corner, shape (2, 3), mesh units."""
        corners = self.triangles.reshape(-1, 3)
        return np.stack([corners.min(axis=0), corners.max(axis=0)])

    @cached_property
    def areas(self) -> np.ndarray:
        """Triangle areas, shape (M,), mesh units²."""
        return triangle_areas(self.triangles)

    @property
    def open_area(self) -> float:
        """Area of the triangles in open parts, mesh units²."""
        return float(self.areas[~self.closed[self.part]].sum())

    def closed_volume(self) -> float | None:
        """Signed volume when the surface is one closed part, else None (mesh units³)."""
        if len(self.closed) != 1 or not self.closed[0]:
            return None
        t = self.triangles - self.triangles.reshape(-1, 3).mean(axis=0)
        return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6)


def oriented_surface(mesh: trimesh.Trimesh | OrientedSurface) -> OrientedSurface:
    """The mesh's triangles with each part oriented consistently and outward.

    Parameters
    ----------
    mesh : trimesh.Trimesh or OrientedSurface
        The surface (an [`OrientedSurface`][vhks.voxelize.OrientedSurface] is returned as it is).

    Returns
    -------
    OrientedSurface
    """
    if isinstance(mesh, OrientedSurface):
        return mesh
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    oriented = orient_parts(vertices, np.asarray(mesh.faces))
    return OrientedSurface(vertices[oriented.faces], oriented.part, oriented.closed)


def triangle_areas(triangles: np.ndarray) -> np.ndarray:
    """Areas of triangles given by corners, shape (M, 3, 3) → (M,)."""
    cross = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    return 0.5 * np.linalg.norm(cross, axis=1)


def volume_normalized_pitch(
    mesh: trimesh.Trimesh | OrientedSurface,
    target_voxels: int,
    min_compactness: float = MIN_COMPACTNESS,
) -> float:
    """Pitch h at which the solid's volume is about ``target_voxels`` cells.

    The volume is floored by κ A^(3/2) (A the area of the surface less the
    faces buried inside overlapping parts), so a model that
    encloses little or no volume still gets a grid of about ``target_voxels``
    cells' worth. A single closed part's own volume gives the pitch at once;
    otherwise (open, overlapping or many parts) the volume is counted by
    rasterization at trial pitches, refined until it agrees with the target to
    1 %.

    Parameters
    ----------
    mesh : trimesh.Trimesh or OrientedSurface
        The surface.
    target_voxels : int
        Aimed-at volume in cells.
    min_compactness : float
        κ, see [`MIN_COMPACTNESS`][vhks.voxelize.MIN_COMPACTNESS].

    Returns
    -------
    float
        The pitch, in mesh units.
    """
    surface = oriented_surface(mesh)
    bounds = surface.bounds
    pitch = float(np.prod(bounds[1] - bounds[0]) / target_voxels) ** (1 / 3)
    floor = (min_compactness * _outer_area(surface, pitch) ** 1.5 / target_voxels) ** (1 / 3)
    volume = surface.closed_volume()
    if volume is not None and volume > 0:
        return max(float(volume / target_voxels) ** (1 / 3), floor)
    pitch = max(pitch, floor)
    for _ in range(6):
        origin, shape = grid_for_bounds(bounds, pitch)
        count = int(np.count_nonzero(rasterize(surface, origin, shape, pitch)))
        new_pitch = pitch * (count / target_voxels) ** (1 / 3) if count else pitch / 2
        new_pitch = max(new_pitch, floor)
        if abs(new_pitch / pitch - 1) < 0.01:
            return new_pitch
        pitch = new_pitch
    return pitch


def _outer_area(surface: OrientedSurface, pitch: float) -> float:
    """Surface area less the faces buried inside the solid (mesh units²).

    Overlapping parts bring faces that lie inside other parts; they are no
    boundary, and counting them would floor the pitch too high. A face is
    buried when the grid voxels half a cell in front of and behind it are
    both inside, on a grid of the given (coarse) pitch.
    """
    areas = surface.areas
    if len(surface.closed) == 1:
        return float(areas.sum())
    origin, shape = grid_for_bounds(surface.bounds, pitch)
    rays = GridRays(surface.triangles, origin, shape, pitch, surface.part)
    triangles = surface.triangles
    centroid = triangles.mean(axis=1)
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    offset = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0) * pitch / 2
    buried = rays.inside(rays.nearest_voxel(centroid + offset)) & rays.inside(
        rays.nearest_voxel(centroid - offset)
    )
    return float(areas[~buried].sum())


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
    mesh: trimesh.Trimesh | OrientedSurface,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
) -> np.ndarray:
    """Inside test at the centres of a grid: the union of the parts' ray parity, three axes voting.

    Parameters
    ----------
    mesh : trimesh.Trimesh or OrientedSurface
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
    surface = oriented_surface(mesh)
    return winding_inside(surface.triangles, origin, shape, pitch, surface.part)


def cut_cells(
    mesh: trimesh.Trimesh | OrientedSurface,
    origin: np.ndarray,
    shape: tuple[int, int, int],
    pitch: float,
    supersampling: int,
    sheets: bool = True,
) -> Solid:
    """Cells of ``supersampling``³ fine voxels: fill fractions and face conductances.

    Only the cells near a triangle or a sheet's slab are sampled finely; any other cell lies
    wholly inside or wholly outside, which its centre tells. The cost therefore
    grows with the surface, not with the bounding box.

    Parameters
    ----------
    mesh : trimesh.Trimesh or OrientedSurface
        The surface.
    origin, shape, pitch
        The cell grid (see [`grid_for_bounds`][vhks.voxelize.grid_for_bounds]).
    supersampling : int
        Fine voxels per cell edge, r.
    sheets : bool
        Give surfaces that enclose no volume a slab of √3 fine voxels (only
        with ``supersampling`` > 1 — binary voxels are the paper's — and not
        on a mesh that is one closed part).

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
    surface = oriented_surface(mesh)
    triangles = surface.triangles
    fine_pitch = pitch / r
    fine_origin = origin - (r - 1) / 2 * fine_pitch
    fine_shape = (shape[0] * r, shape[1] * r, shape[2] * r)
    fine_rays = GridRays(triangles, fine_origin, fine_shape, fine_pitch, surface.part)
    areas = surface.areas
    # binary voxels (r = 1) stay the paper's rasterization: no slabs
    # one closed part is a clean solid: its thin details are left as the cut cells see them
    one_body = len(surface.closed) == 1 and bool(surface.closed[0])
    sheet = find_sheets(triangles, fine_rays) if sheets and r > 1 and not one_body else None
    if sheet is not None and sheet.spills:
        # a sheet on the bounding box: one more cell on every side holds its slab
        # (the same cell centres, so nothing else changes)
        grown = (shape[0] + 2, shape[1] + 2, shape[2] + 2)
        return cut_cells(surface, origin - pitch, grown, pitch, supersampling, sheets)
    slab = sheet.voxels if sheet is not None else np.zeros(0, dtype=np.int64)
    centre_inside = rasterize(surface, origin, shape, pitch)
    surface_cells = (
        _surface_cells(triangles, origin, shape, pitch) if r > 1 else np.zeros(shape, bool)
    )
    slab_index = np.stack(np.unravel_index(slab, fine_shape), axis=1)
    surface_cells[tuple((slab_index // r).T)] = True
    surface_index = np.argwhere(surface_cells)
    offsets = np.stack(np.unravel_index(np.arange(r**3), (r, r, r)), axis=1)
    fine_points = (surface_index[:, None, :] * r + offsets[None]).reshape(-1, 3)
    fine_inside = fine_rays.inside_blocks(surface_index, r)
    if len(slab):
        fine_inside |= np.isin(np.ravel_multi_index(fine_points.T, fine_shape), slab)
    surface_blocks = fine_inside.reshape(-1, r, r, r)

    whole = centre_inside & ~surface_cells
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
        surface_area=float(areas.sum()),
        boundary_area=sheet.boundary_area if sheet is not None else float(areas.sum()),
        sheet_area=sheet.area if sheet is not None else 0.0,
        open_area=surface.open_area,
        shell_thickness=sheet.thickness if len(slab) else 0.0,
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
        # heat in the tips beyond them (ear and finger tips, far above the heat
        # kernel of a fine reference grid). The harmonic mean of the two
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
    for chunk in chunk_slices(n_cells, _MAX_CANDIDATES):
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
    """Drop connected components much smaller than the largest, and label the rest.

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
        The solid with ``n_components`` set to the number of components kept
        and ``component`` labelling each cell. Each kept component contributes
        one zero eigenvalue to the Laplacian; the heat kernel is block diagonal
        and stays well defined, tending to 1 / (volume of the component) at
        large t.
    """
    n = solid.n_voxels
    graph = sp.coo_array(
        (np.ones(len(solid.links)), (solid.links[:, 0], solid.links[:, 1])), shape=(n, n)
    )
    n_labels, labels = csgraph.connected_components(graph, directed=False)
    volumes = np.bincount(labels, weights=solid.fill, minlength=n_labels)
    keep_label = volumes >= min_component_fraction * volumes.max()
    new_label = np.cumsum(keep_label) - 1
    if keep_label.all():
        return replace(solid, n_components=n_labels, component=labels.astype(np.int64))
    keep = keep_label[labels]
    new_index = np.cumsum(keep) - 1
    kept_links = keep[solid.links[:, 0]] & keep[solid.links[:, 1]]
    dropped = float(solid.fill[~keep].sum()) * solid.voxel_volume
    logger.debug("dropped %d small components (volume %.3g)", int((~keep_label).sum()), dropped)
    return replace(
        solid,
        voxels=solid.voxels[keep],
        fill=solid.fill[keep],
        links=new_index[solid.links[kept_links]],
        conductance=solid.conductance[kept_links],
        n_components=int(keep_label.sum()),
        dropped_volume=solid.dropped_volume + dropped,
        component=new_label[labels[keep]].astype(np.int64),
    )


def find_cells(voxels: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Where grid points lie among a solid's cells.

    Parameters
    ----------
    voxels : np.ndarray of int, shape (N, 3)
        Grid indices of the cells (distinct).
    points : np.ndarray of int, shape (M, 3)
        Grid indices to look up.

    Returns
    -------
    np.ndarray of int64, shape (M,)
        The row of ``voxels`` each point is, −1 where it is none of them.
    """
    voxels = np.asarray(voxels, dtype=np.int64)
    points = np.asarray(points, dtype=np.int64)
    rows = np.full(len(points), -1, dtype=np.int64)
    if len(voxels) == 0 or len(points) == 0:
        return rows
    # keys over the cells' own box: a point outside it is no cell, and the keys stay
    # below the box's cell count, which a grid of cells cannot push past int64
    low, high = voxels.min(axis=0), voxels.max(axis=0)
    within = np.all((points >= low) & (points <= high), axis=1)
    shape = tuple(int(n) for n in high - low + 1)
    cell_keys = np.ravel_multi_index(tuple((voxels - low).T), shape)
    wanted = np.ravel_multi_index(tuple((points[within] - low).T), shape)
    order = np.argsort(cell_keys)
    found = order[np.searchsorted(cell_keys, wanted, sorter=order).clip(max=len(order) - 1)]
    rows[within] = np.where(cell_keys[found] == wanted, found, -1)
    return rows


DENSE_LOOKUP_CELLS = 1 << 24
"""Largest box, in cells, that [`any_marked`][vhks.voxelize.any_marked] looks points up in
as a dense grid (16 MiB of flags); a larger box is searched cell by cell."""


def any_marked(
    voxels: np.ndarray, marked: np.ndarray, points: np.ndarray, steps: np.ndarray
) -> np.ndarray:
    """Whether any of the grid points ``points + steps`` is a marked cell, for each point.

    Parameters
    ----------
    voxels : np.ndarray of int, shape (N, 3)
        Grid indices of the cells (distinct).
    marked : np.ndarray of bool, shape (N,)
        Which cells count.
    points : np.ndarray of int, shape (M, 3)
        Grid indices.
    steps : np.ndarray of int, shape (S, 3)
        Offsets from each point to the grid points looked at.

    Returns
    -------
    np.ndarray of bool, shape (M,)
    """
    voxels, points = np.asarray(voxels, dtype=np.int64), np.asarray(points, dtype=np.int64)
    steps = np.asarray(steps, dtype=np.int64)
    result = np.zeros(len(points), dtype=bool)
    if not np.any(marked) or len(points) == 0:
        return result
    # a point's steps reach the marked box when it lies within the box less the steps
    low = voxels[marked].min(axis=0) - steps.max(axis=0)
    high = voxels[marked].max(axis=0) - steps.min(axis=0)
    shape = high - low + 1
    if np.prod(shape.astype(np.float64)) > DENSE_LOOKUP_CELLS:
        rows = find_cells(voxels, (points[None] + steps[:, None]).reshape(-1, 3))
        hits = (rows >= 0) & np.asarray(marked)[rows.clip(min=0)]
        return hits.reshape(len(steps), -1).any(axis=0)
    within = np.all((points >= low) & (points <= high), axis=1)
    grid = np.zeros(tuple(int(n) for n in shape), dtype=bool)
    for step in steps:  # a point is flagged when a marked cell lies at one of its steps
        cells = voxels[marked] - step - low
        grid[tuple(cells.T)] = True
    result[within] = grid[tuple((points[within] - low).T)]
    return result
