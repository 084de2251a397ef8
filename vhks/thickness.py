"""Thickness distribution: how deep inside its solid each part of the volume lies.

Each cell's depth is the distance from its centre to the solid's boundary,
in units of the cube root of the solid's volume (so the distribution ignores
the scale), and the histogram weighs each cell by the volume it holds. A sword
is all shallow volume, a vase a thin wall, a bust mostly deep: rigid objects
that the heat signatures find alike often differ here. Bending a shape keeps
its depths, so the distribution stays put under the isometries the volumetric
signatures are built for; a local change of scale or surface noise moves it.

Depths are measured between cell centres: a cell at least half full lies
inside, and its depth is the distance to the nearest centre of a cell that is
not (a cut cell below half full or an empty neighbour), less half a cell; a
cell below half full has a depth of half its fill, in cells.

Depths come in steps of one cell, several bins wide at the default resolution, so
each is spread over a cell. A turned box still moves the distribution by about as much
as a box of other proportions does, since a cut cell's depth (half its fill) and a full
cell's (from its centre) disagree at half full: it is a candidate part
([`CANDIDATE_PARTS`][vhks.recipe.CANDIDATE_PARTS]).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import erf

from vhks.errors import MeshError
from vhks.voxelize import find_cells

THICKNESS_BINS = 32
"""Histogram bins."""

THICKNESS_REACH = 0.4
"""Upper end of the histogram, in cube roots of the volume (deeper cells count in the last bin)."""

DEPTH_SPREAD = 1.0
"""Standard deviation of the Gaussian each cell's depth is spread by, in cells: depths come
in steps of one cell, several bins wide, and unspread they make a comb whose teeth move
when the solid is turned."""

_STEPS = np.array(
    [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.int64
)


def cell_depths(voxels: np.ndarray, fill: np.ndarray) -> np.ndarray:
    """Distance of each cell's centre to the solid's boundary, in cells.

    Parameters
    ----------
    voxels : np.ndarray of int, shape (N, 3)
        Grid indices of the solid's cells (distinct).
    fill : np.ndarray, shape (N,)
        Fraction of each cell inside the solid, in [0, 1].

    Returns
    -------
    np.ndarray of float64, shape (N,)
        Depths in cell edges: the nearest centre not inside, less ½, for cells at
        least half full; half the fill for the others.
    """
    voxels = np.asarray(voxels, dtype=np.int64)
    fill = np.asarray(fill, dtype=np.float64)
    inside = fill >= 0.5
    depths = 0.5 * fill
    if not inside.any():
        return depths
    neighbours = (voxels[inside][:, None, :] + _STEPS[None]).reshape(-1, 3)
    empty = neighbours[find_cells(voxels, neighbours) < 0]
    outside = np.concatenate([voxels[~inside], empty])
    distances, _ = cKDTree(outside).query(voxels[inside])
    depths[inside] = distances - 0.5
    return depths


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
