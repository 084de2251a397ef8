"""Shape distribution D2 (Osada, Funkhouser, Chazelle and Dobkin 2002): a global baseline.

D2 is the histogram of distances between random pairs of points drawn
uniformly (by area) on the surface. It needs no solid, no orientation and no
connectivity, so polygon soups do not trouble it, which makes it the
reference a volumetric descriptor has to beat on real-world models. Distances
are divided by their mean (scale invariance) and compared by L1.
"""

from __future__ import annotations

import numpy as np
import trimesh

from vhks.errors import MeshError

D2_BINS = 64
"""Histogram bins over [0, D2_RANGE) mean distances."""

D2_RANGE = 3.0
"""Upper end of the histogram, in mean distances (longer pairs land in the last bin)."""

D2_PAIRS = 20_000
"""Random point pairs per shape."""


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
    triangles = np.asarray(mesh.triangles, dtype=np.float64)
    areas = 0.5 * np.linalg.norm(
        np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1
    )
    total = float(areas.sum())
    if not np.isfinite(total) or total <= 0:
        raise MeshError("the surface has no area: D2 needs points on it")
    rng = np.random.default_rng(seed)
    points = _surface_points(triangles, areas / total, 2 * n_pairs, rng)
    distances = np.linalg.norm(points[:n_pairs] - points[n_pairs:], axis=1)
    scale = float(distances.mean())
    if scale <= 0:
        raise MeshError("the surface has no extent: D2 needs distinct points")
    relative = np.minimum(distances / scale, D2_RANGE * (1 - 1e-12))
    histogram, _ = np.histogram(relative, bins=bins, range=(0.0, D2_RANGE))
    return histogram / n_pairs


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
