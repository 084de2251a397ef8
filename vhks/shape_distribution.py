"""Shape distributions: D2 and D1 (Osada et al. 2002, global baselines) and the inside/outside D2.

D2 (Osada, Funkhouser, Chazelle and Dobkin) is the histogram of distances
between random pairs of points drawn uniformly (by area) on the surface. It
needs no solid, no orientation and no connectivity, so polygon soups do not
trouble it, which makes it the reference a volumetric descriptor has to beat
on real-world models. D1 is the
histogram of distances from the surface's centroid to random surface points.
Distances are divided by their mean (scale invariance) and compared by L1.

The inside/outside D2 (Ip, Lapadat, Sieger and Regli 2002) splits D2's pairs by
whether the segment between them runs inside the solid, outside it or both; it
needs the solid, and so is a part of the descriptor rather than a baseline. A chord
between two points of one flat face runs along the boundary cells, so the recipes test
its points against the cells within half a cell
([`Description.contains`][vhks.describe.Description.contains] with ``near``): tested
against the nearest cell alone, the chord was inside or not as the face happened to lie
on the grid.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import trimesh

from vhks.errors import ConfigError, MeshError

D2_BINS = 64
"""Histogram bins over [0, D2_RANGE) mean distances."""

D2_RANGE = 3.0
"""Upper end of the histogram, in mean distances (longer pairs land in the last bin)."""

D2_PAIRS = 20_000
"""Random point pairs per shape."""

D1_BINS = 32
"""Bins of the D1 histogram over [0, D2_RANGE) mean distances."""

D1_POINTS = 20_000
"""Random surface points of D1."""


INOUT_BINS = 16
"""Bins per segment kind of the inside/outside D2, over [0, D2_RANGE) mean distances."""

INOUT_PAIRS = 8_000
"""Random point pairs of the inside/outside D2."""

INOUT_SAMPLES = 24
"""Points tested along each pair's segment."""


def d2_histogram(
    mesh: trimesh.Trimesh, n_pairs: int = D2_PAIRS, bins: int = D2_BINS, seed: int = 0
) -> np.ndarray:
    """The D2 shape distribution of a surface.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Any triangle surface (closed or not, in any number of parts).
    n_pairs : int
        Random point pairs.
    bins : int
        Histogram bins over [0, [`D2_RANGE`][vhks.shape_distribution.D2_RANGE]) mean distances.
    seed : int
        Seed of the point sampling: the same seed gives the same histogram.

    Returns
    -------
    np.ndarray, shape (bins,)
        Fractions of the pairs per bin, summing to 1; dimensionless.

    Raises
    ------
    MeshError
        If the surface has no area.
    """
    points = _random_points(mesh, 2 * n_pairs, seed)
    return _relative_histogram(np.linalg.norm(points[:n_pairs] - points[n_pairs:], axis=1), bins)


def d1_histogram(
    mesh: trimesh.Trimesh, n_points: int = D1_POINTS, bins: int = D1_BINS, seed: int = 0
) -> np.ndarray:
    """The D1 shape distribution: distances from the surface's centroid to its points.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Any triangle surface (closed or not, in any number of parts).
    n_points : int
        Random surface points; their mean is the centroid.
    bins : int
        Histogram bins over [0, [`D2_RANGE`][vhks.shape_distribution.D2_RANGE]) mean distances.
    seed : int
        Seed of the point sampling.

    Returns
    -------
    np.ndarray, shape (bins,)
        Fractions of the points per bin, summing to 1; dimensionless.

    Raises
    ------
    MeshError
        If the surface has no area or no extent.
    """
    points = _random_points(mesh, n_points, seed)
    return _relative_histogram(np.linalg.norm(points - points.mean(axis=0), axis=1), bins)


def d2_inside_outside(
    mesh: trimesh.Trimesh,
    contains: Callable[[np.ndarray], np.ndarray],
    n_pairs: int = INOUT_PAIRS,
    bins: int = INOUT_BINS,
    seed: int = 0,
) -> np.ndarray:
    """D2 split by where each pair's segment runs: inside the solid, outside it, or both.

    Ip, Lapadat, Sieger and Regli's refinement of D2 (2002) for solid models: a
    cup and a vase draw alike distances, but the cup's run through its hollow.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface the points are drawn on (closed or not, in any number of parts).
    contains : callable
        ``contains(points)`` with points of shape (M, 3) in mesh units returns whether
        each lies inside the solid, bool of shape (M,).
    n_pairs : int
        Random point pairs.
    bins : int
        Histogram bins per kind over [0, [`D2_RANGE`][vhks.shape_distribution.D2_RANGE])
        mean distances.
    seed : int
        Seed of the point sampling.

    Returns
    -------
    np.ndarray, shape (3 * bins,)
        Fractions of all pairs per kind (inside, outside, mixed; outer index) and
        distance bin (inner index), summing to 1; dimensionless. A segment is inside
        when at least 95 % of its samples (between 5 % and 95 % of its length) are,
        outside when at most 5 % are.

    Raises
    ------
    MeshError
        If the surface has no area or no extent.
    """
    if n_pairs < 1 or bins < 1:
        raise ConfigError(f"the inside/outside D2 needs pairs and bins, got {n_pairs}, {bins}")
    points = _random_points(mesh, 2 * n_pairs, seed)
    start, end = points[:n_pairs], points[n_pairs:]
    along = 0.05 + 0.9 * (np.arange(INOUT_SAMPLES) + 0.5) / INOUT_SAMPLES
    samples = start[:, None] + along[None, :, None] * (end - start)[:, None]
    inside = contains(samples.reshape(-1, 3)).reshape(n_pairs, INOUT_SAMPLES).mean(axis=1)
    kind = np.where(inside >= 0.95, 0, np.where(inside <= 0.05, 1, 2))
    relative = _relative_distances(np.linalg.norm(start - end, axis=1))
    cells = kind * bins + (relative / D2_RANGE * bins).astype(np.int64)
    return np.bincount(cells, minlength=3 * bins) / n_pairs


def _random_points(mesh: trimesh.Trimesh, n: int, seed: int) -> np.ndarray:
    """Points uniform by area on the surface, shape (n, 3)."""
    triangles = np.asarray(mesh.triangles, dtype=np.float64)
    areas = 0.5 * np.linalg.norm(
        np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1
    )
    total = float(areas.sum())
    if not np.isfinite(total) or total <= 0:
        raise MeshError("the surface has no area: a shape distribution needs points on it")
    return _surface_points(triangles, areas / total, n, np.random.default_rng(seed))


def _relative_distances(distances: np.ndarray) -> np.ndarray:
    """Distances over their mean, the longer ones clipped just below D2_RANGE, shape (n,)."""
    scale = float(distances.mean())
    if not scale > 0:
        raise MeshError("the surface has no extent: a shape distribution needs distinct points")
    return np.minimum(distances / scale, D2_RANGE * (1 - 1e-12))


def _relative_histogram(distances: np.ndarray, bins: int) -> np.ndarray:
    """Histogram of distances over their mean, fractions summing to 1, shape (bins,)."""
    relative = _relative_distances(distances)
    histogram, _ = np.histogram(relative, bins=bins, range=(0.0, D2_RANGE))
    return histogram / len(distances)


def _surface_points(
    triangles: np.ndarray, probabilities: np.ndarray, n: int, rng: np.random.Generator
) -> np.ndarray:
    """Points uniform by area on triangles, shape (n, 3)."""
    chosen = rng.choice(len(triangles), size=n, p=probabilities)
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    corners = triangles[chosen]
    return (
        corners[:, 0]
        + u[:, None] * (corners[:, 1] - corners[:, 0])
        + v[:, None] * (corners[:, 2] - corners[:, 0])
    )
