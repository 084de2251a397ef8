"""Thickness distribution: how deep inside its solid each part of the volume lies.

Each cell's depth is the distance from its centre to the solid's boundary,
in units of the cube root of the solid's volume (so the distribution ignores
the scale), and the histogram weighs each cell by the volume it holds. A sword
is all shallow volume, a vase a thin wall, a bust mostly deep: rigid objects
that the heat signatures find alike often differ here. Bending a shape keeps
its depths, so the distribution stays put under the isometries the volumetric
signatures are built for; a local change of scale or surface noise moves it.

Depths are continuous in the fills, so that a turned solid keeps its distribution:
the boundary is taken to cross a cell that is not full as a plane would, at a depth of
its fill less ½ from its centre (an empty neighbour, at −½). A cell's centre lies at the
least of its distance to such a cell plus that cell's offset, over the nearest ones (its
own offset, for a cell not full), and the volume it holds lies (1 − fill)/2 deeper on
average: half its fill, for a cell the boundary crosses as a face-parallel plane would.
Every cell not full counts as crossed, so a cell just short of full inside the solid (a
void smaller than a cell) is a boundary that its neighbours' depths fall to: the depths
are continuous in the fills where the boundary crosses cells, not as an inner cell
empties. The search for each centre's depth is exact: it walks the lattice vectors in
order of length on a dense grid of the crossed cells' offsets, and stops for each centre
once no longer vector can give less; it costs most for the centres of a round solid,
which have much of the boundary at nearly their depth.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import erf

from vhks.errors import MeshError
from vhks.voxelize import DENSE_LOOKUP_CELLS

THICKNESS_BINS = 32
"""Histogram bins."""

THICKNESS_REACH = 0.4
"""Upper end of the histogram, in cube roots of the volume (deeper cells count in the last bin)."""

DEPTH_SPREAD = 1.0
"""Standard deviation of the Gaussian each cell's depth is spread by, in cells: depths are
measured from a lattice of cell centres, a cell apart, which is several bins wide."""

NEAREST_CROSSED = 8
"""Crossed cells a centre's depth is first sought among by the k-d tree (a solid too
sparse in its box for a dense grid); four times as many are tried for the centres where
a farther one could still give a smaller depth."""

FIRST_REACH = 4
"""Longest lattice vector, in cells, the depth search first pads its grid for."""

GRID_CELLS_PER_CELL = 64
"""Largest dense grid the depth search builds, in grid cells per cell of the solid (one
float64 offset each: 512 bytes per cell, 5 MiB for 10⁴ cells)."""

_QUERY_VALUES = 1 << 21
"""Distances one step of the depth search holds at once (16 MiB of float64, and as much
again of int64 grid indices)."""

_FULL_TOLERANCE = 1e-6
"""A cell whose fill is within this of 1 is full: the boundary does not cross it."""

_STEPS = np.array(
    [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.int64
)


def cell_depths(voxels: np.ndarray, fill: np.ndarray) -> np.ndarray:
    """Mean depth below the solid's boundary of the volume in each cell, in cells.

    Parameters
    ----------
    voxels : np.ndarray of int, shape (N, 3)
        Grid indices of the solid's cells (distinct).
    fill : np.ndarray, shape (N,)
        Fraction of each cell inside the solid, in [0, 1].

    Returns
    -------
    np.ndarray of float64, shape (N,)
        Depths in cell edges: the centre's depth plus (1 − fill)/2, where the centre's
        depth is the least, over the crossed cells (cells not full and empty neighbours),
        of the distance to that cell plus its fill less ½. A full cube of cells gets
        its distance to the nearest face less ½; a cell of fill f whose neighbours are
        full, f/2.
    """
    voxels = np.asarray(voxels, dtype=np.int64)
    fill = np.asarray(fill, dtype=np.float64)
    if len(voxels) == 0:
        return np.empty(0)
    centre_depths = _lattice_least_offset_distances(voxels, *crossed_cells(voxels, fill))
    return centre_depths + 0.5 * (1.0 - fill)


def crossed_cells(voxels: np.ndarray, fill: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The grid points the boundary crosses, and how far from each it lies.

    Parameters
    ----------
    voxels : np.ndarray of int64, shape (N, 3)
        Grid indices of the solid's cells (distinct).
    fill : np.ndarray, shape (N,)
        Fraction of each cell inside the solid, in [0, 1].

    Returns
    -------
    centres : np.ndarray of int64, shape (M, 3)
        The cells not full, then the empty face-neighbours of cells.
    offsets : np.ndarray of float64, shape (M,)
        Each one's fill less ½ (−½ for an empty neighbour), in cells.
    """
    crossed = fill < 1.0 - _FULL_TOLERANCE
    empty = _empty_neighbours(voxels)
    centres = np.concatenate([voxels[crossed], empty])
    return centres, np.concatenate([fill[crossed], np.zeros(len(empty))]) - 0.5


def _empty_neighbours(voxels: np.ndarray) -> np.ndarray:
    """The grid points next to a cell (across a face) that are no cell, shape (E, 3)."""
    # keys over the box grown by a cell: no dense grid, whatever the box's size
    low = voxels.min(axis=0) - 1
    shape = tuple(int(n) for n in voxels.max(axis=0) - low + 2)
    cells = np.ravel_multi_index(tuple((voxels - low).T), shape)
    neighbours = (voxels[:, None, :] + _STEPS[None]).reshape(-1, 3) - low
    keys = np.unique(np.ravel_multi_index(tuple(neighbours.T), shape))
    keys = keys[~np.isin(keys, cells)]
    return np.stack(np.unravel_index(keys, shape), axis=1) + low


def _lattice_least_offset_distances(
    voxels: np.ndarray, centres: np.ndarray, offsets: np.ndarray
) -> np.ndarray:
    """min over j of ‖voxels_i − centres_j‖ + offsets_j, exactly, on the integer lattice.

    The cells' centres and the crossed cells are grid points, so the differences are
    lattice vectors: they are tried in order of length, each a lookup in a dense grid
    of the offsets (∞ where no crossed cell is), and a cell is done once the next
    length less ½ is no less than its least. The grid is padded by the longest vector
    tried so far, which doubles from [`FIRST_REACH`][vhks.thickness.FIRST_REACH] while
    cells are left; cells left when the padded grid would be too large (a sparse solid
    in a large box) are searched by a k-d tree instead.

    Parameters
    ----------
    voxels : np.ndarray of int64, shape (N, 3)
        The cells (each face-neighbour of one is a cell or a crossed cell).
    centres : np.ndarray of int64, shape (M, 3)
        The crossed cells.
    offsets : np.ndarray of float64, shape (M,)
        Their offsets, in [−½, ½).

    Returns
    -------
    np.ndarray of float64, shape (N,)
    """
    low = centres.min(axis=0)
    box = centres.max(axis=0) - low + 1
    longest = _search_reach(len(voxels), box)
    largest_grid = min(DENSE_LOOKUP_CELLS, GRID_CELLS_PER_CELL * len(voxels))
    least = np.full(len(voxels), np.inf)
    rows = np.arange(len(voxels))
    reach, tried = min(FIRST_REACH, longest), -1.0
    while len(rows):
        shape = box + 2 * reach
        if np.prod(shape.astype(np.float64)) > largest_grid:
            points = voxels[rows].astype(np.float64)
            least[rows] = _least_offset_distances(points, centres.astype(np.float64), offsets)
            break
        strides = np.array([shape[1] * shape[2], shape[2], 1], dtype=np.int64)
        grid = np.full(int(np.prod(shape)), np.inf)
        grid[(centres - low + reach) @ strides] = offsets
        flat = (voxels - low + reach) @ strides
        vectors, lengths, starts = _lattice_shells(reach)
        steps = vectors @ strides
        ends = [*starts[1:], len(lengths)]
        for start, end in zip(starts, ends, strict=True):
            if lengths[start] <= tried:
                continue
            rows = rows[lengths[start] - 0.5 < least[rows]]
            if len(rows) == 0:
                break
            for block in np.array_split(rows, -(-len(rows) * (end - start) // _QUERY_VALUES)):
                nearest = grid[flat[block, None] + steps[None, start:end]].min(axis=1)
                least[block] = np.minimum(least[block], nearest + lengths[start])
        if reach == longest:
            break
        reach, tried = min(2 * reach, longest), float(reach)
    return least


def _search_reach(cells: int, box: np.ndarray) -> int:
    """The longest lattice vector the depth search of a solid can need, in cells.

    A centre's least is at most its distance to the nearest crossed cell plus ½, so no
    vector longer than that distance plus 1 can lower it. Every grid point nearer than
    that distance is a full cell (a face-connected path inside the ball would otherwise
    step from a cell to an empty neighbour), so the ball holds at most ``cells`` grid
    points and its radius is at most (3·cells/4π)^(1/3) + √3/2; and a line from the
    centre along the box's shortest edge leaves the solid within half that edge plus 1.
    """
    ball = (3 * cells / (4 * np.pi)) ** (1 / 3) + np.sqrt(3) / 2 + 1
    return int(np.ceil(min(ball, int(box.min()) // 2 + 2)))


def _lattice_shells(reach: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The lattice vectors no longer than ``reach``, by length.

    Returns
    -------
    vectors : np.ndarray of int64, shape (n, 3)
        Sorted by length.
    lengths : np.ndarray of float64, shape (n,)
        Their lengths.
    starts : np.ndarray of int, shape (s,)
        Where each length begins.
    """
    axis = np.arange(-reach, reach + 1)
    vectors = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    squared = np.einsum("ij,ij->i", vectors, vectors)
    inside = np.flatnonzero(squared <= reach * reach)
    order = inside[np.argsort(squared[inside], kind="stable")]
    squared = squared[order]
    return (
        vectors[order],
        np.sqrt(squared.astype(np.float64)),
        np.flatnonzero(np.diff(squared, prepend=-1)),
    )


def _least_offset_distances(
    points: np.ndarray, centres: np.ndarray, offsets: np.ndarray
) -> np.ndarray:
    """min over j of ‖points_i − centres_j‖ + offsets_j, exactly, for offsets ≥ −½.

    The nearest few centres are tried first, and more for the points whose farthest
    tried centre could still give less (its distance less ½ below the least found).
    """
    tree = cKDTree(centres)
    least = np.full(len(points), np.inf)
    open_rows = np.arange(len(points))
    nearest = NEAREST_CROSSED
    while len(open_rows):
        nearest = min(nearest, len(centres))
        still_open = []
        for block in np.array_split(open_rows, -(-len(open_rows) * nearest // _QUERY_VALUES)):
            distances, rows = tree.query(points[block], k=nearest)
            distances = distances.reshape(len(block), -1)
            least[block] = (distances + offsets[rows.reshape(len(block), -1)]).min(axis=1)
            still_open.append(block[distances[:, -1] - 0.5 < least[block]])
        if nearest == len(centres):
            break
        open_rows = np.concatenate(still_open)
        nearest *= 4
    return least


def thickness_histogram(
    voxels: np.ndarray, weights: np.ndarray, pitch: float, bins: int = THICKNESS_BINS
) -> np.ndarray:
    """The thickness distribution of a solid.

    Parameters
    ----------
    voxels : np.ndarray of int, shape (N, 3)
        Grid indices of the cells.
    weights : np.ndarray, shape (N,)
        Volume of the solid in each cell, mesh-unit³ (fill · pitch³).
    pitch : float
        Cell edge, mesh units.
    bins : int
        Histogram bins over [0, [`THICKNESS_REACH`][vhks.thickness.THICKNESS_REACH]).

    Returns
    -------
    np.ndarray of float64, shape (bins,)
        Fraction of the volume per depth bin, summing to 1; each cell's depth is spread
        as a Gaussian of [`DEPTH_SPREAD`][vhks.thickness.DEPTH_SPREAD] cells. Dimensionless.

    Raises
    ------
    MeshError
        If the solid has no volume.
    """
    weights = np.asarray(weights, dtype=np.float64)
    volume = float(weights.sum())
    if not (np.isfinite(volume) and volume > 0 and np.isfinite(pitch) and pitch > 0):
        raise MeshError("the solid has no volume: a thickness distribution needs one")
    cell = pitch / volume ** (1 / 3)
    depths = cell_depths(voxels, weights / pitch**3) * cell
    return spread_histogram(depths, weights, bins, THICKNESS_REACH, DEPTH_SPREAD * cell)


def spread_histogram(
    values: np.ndarray, weights: np.ndarray, bins: int, reach: float, spread: float
) -> np.ndarray:
    """Weighted histogram over [0, reach), each value spread as a Gaussian over the bins.

    Parameters
    ----------
    values : np.ndarray, shape (n,)
        Values, in the unit of ``reach``.
    weights : np.ndarray, shape (n,)
        Non-negative weights with a positive sum.
    bins : int
        Number of bins.
    reach : float
        Upper end of the last bin: the mass beyond it counts in the last bin, the mass
        below 0 in the first.
    spread : float
        Standard deviation of each value's Gaussian, in the unit of ``reach`` (> 0).

    Returns
    -------
    np.ndarray of float64, shape (bins,)
        Fractions of the weight, summing to 1.

    Raises
    ------
    MeshError
        If the weights do not have a positive sum.
    """
    weights = np.asarray(weights, dtype=np.float64)
    total = float(np.sum(weights))
    if not (np.isfinite(total) and total > 0):
        raise MeshError("a histogram needs weights with a positive sum")
    edges = np.linspace(0.0, reach, bins + 1)
    below = 0.5 * (1 + erf((edges[None, :] - np.asarray(values)[:, None]) / (spread * np.sqrt(2))))
    below[:, 0], below[:, -1] = 0.0, 1.0
    histogram = weights @ np.diff(below, axis=1)
    return histogram / histogram.sum()
