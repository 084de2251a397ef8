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
empties. The search for each centre's depth is exact, and costs most for the centres
of a round solid, which have much of the boundary at nearly their depth.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import erf

from vhks.errors import MeshError

THICKNESS_BINS = 32
"""Histogram bins."""

THICKNESS_REACH = 0.4
"""Upper end of the histogram, in cube roots of the volume (deeper cells count in the last bin)."""

DEPTH_SPREAD = 1.0
"""Standard deviation of the Gaussian each cell's depth is spread by, in cells: depths are
measured from a lattice of cell centres, a cell apart, which is several bins wide."""

NEAREST_CROSSED = 8
"""Crossed cells each centre's depth is first sought among; four times as many are tried
for the centres where a farther one could still give a smaller depth."""

_QUERY_VALUES = 1 << 21
"""Distances one k-nearest query of the depth search holds at once (16 MiB of float64)."""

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
    crossed = fill < 1.0 - _FULL_TOLERANCE
    empty = _empty_neighbours(voxels)
    centres = np.concatenate([voxels[crossed], empty]).astype(np.float64)
    offsets = np.concatenate([fill[crossed], np.zeros(len(empty))]) - 0.5
    centre_depths = _least_offset_distances(voxels.astype(np.float64), centres, offsets)
    return centre_depths + 0.5 * (1.0 - fill)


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
