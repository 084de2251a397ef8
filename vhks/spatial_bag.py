"""Spatially-sensitive bags of features (ShapeGoogle's SS-BoF), on the solid.

A bag f = ∫ θ(x) dx counts which words a solid holds, not where they lie. The
spatially-sensitive bag counts which words lie *near* which, with nearness
measured by heat diffusion inside the solid:

    F_ij(t) = (1 / V) ∫∫ θ_i(x) K_t(x, y) θ_j(y) dx dy,

θ the soft assignment of [`Vocabulary.assign`][vhks.bof.Vocabulary.assign] and K_t the
volumetric heat kernel. With mass-orthonormal eigenpairs,
K_t(x, y) = Σ_l exp(−λ_l t) φ_l(x) φ_l(y), so

    F(t) = (1 / V) Σ_l exp(−λ_l t) p_l p_lᵀ,   p_l = Θᵀ M φ_l  (the word projections),

a V × V matrix built from the k projections alone. It is symmetric, non-negative
(K_t is positive) and, with the cells weighted by their masses, sums to 1 at every t:
Σ_i θ_i = 1, every mode but the constant ones is orthogonal to constants, and the
constant mode of a component of volume V_c adds V_c. As t grows it tends to the outer
product of the bag with itself on a connected solid (with several components, to the
volume-weighted mean of theirs), so small times carry what a bag cannot. With other
cell weights (the boundary cells') the total depends on t, and the bag is divided by it.

The projections do not depend on t, so a shape's projections are computed once
with its spectrum and any time scale or word grouping follows from them. Words
can be merged into fewer groups (summing their rows of Θ) to keep the V(V + 1)/2
values of the upper triangle few.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import numpy as np

from vhks.bof import Vocabulary, _weighted_kmeans, bag_weights
from vhks.errors import ConfigError
from vhks.signatures import DEFAULT_TIMES

if TYPE_CHECKING:
    from vhks.describe import DescribeConfig, Description


def word_projections(
    theta: np.ndarray, weights: np.ndarray, eigenvectors: np.ndarray
) -> np.ndarray:
    """The words' projections on the heat modes, P = Θᵀ M Φ.

    Parameters
    ----------
    theta : np.ndarray, shape (N, V)
        Soft assignment of each cell to the words (rows sum to 1).
    weights : np.ndarray, shape (N,)
        Cell weights of the integral (the cell masses, mesh-unit³, or a
        re-weighting such as the boundary cells').
    eigenvectors : np.ndarray, shape (N, k)
        Mass-orthonormal eigenvectors φ_l, 1 / mesh-unit^(3/2).

    Returns
    -------
    np.ndarray, shape (V, k)
        Column l is p_l = Σ_x θ(x) w_x φ_l(x): the weights' unit × mesh-unit^(−3/2)
        (mesh-unit^(3/2) for the masses).
    """
    theta = np.asarray(theta, dtype=np.float64)
    weights = np.asarray(weights, dtype=np.float64)
    if theta.ndim != 2 or len(theta) != len(weights) or len(eigenvectors) != len(weights):
        raise ConfigError("theta, weights and eigenvectors must hold one row per cell")
    return (theta * weights[:, None]).T @ np.asarray(eigenvectors, dtype=np.float64)


def spatial_bag(
    projections: np.ndarray,
    decays: np.ndarray,
    groups: np.ndarray | None = None,
    n_groups: int | None = None,
) -> np.ndarray:
    """The upper triangle of F = Σ_l exp(−λ_l t) p_l p_lᵀ, normalized to sum 1.

    Parameters
    ----------
    projections : np.ndarray, shape (V, k)
        Word projections of [`word_projections`][vhks.spatial_bag.word_projections].
    decays : np.ndarray, shape (k,)
        exp(−λ_l t) of each mode at the chosen time (dimensionless).
    groups : np.ndarray of int, shape (V,), optional
        Group of each word, 0 … G − 1 (see [`word_groups`][vhks.spatial_bag.word_groups]);
        every word is its own group when omitted.
    n_groups : int, optional
        G; one more than the largest group by default (an empty group then counts).

    Returns
    -------
    np.ndarray of float32, shape (G (G + 1) / 2,)
        F_ii on the diagonal and F_ij + F_ji off it, row by row: non-negative, sums to 1.
    """
    projections = np.asarray(projections, dtype=np.float64)
    if groups is not None:
        count = int(groups.max()) + 1 if n_groups is None else n_groups
        if groups.min() < 0 or groups.max() >= count:
            raise ConfigError(f"word groups must lie in [0, {count})")
        merged = np.zeros((count, projections.shape[1]))
        np.add.at(merged, groups, projections)
        projections = merged
    matrix = (projections * np.asarray(decays, dtype=np.float64)[None, :]) @ projections.T
    # mode truncation and rounding can leave tiny negative entries: F is positive in exact terms
    matrix = np.maximum((matrix + matrix.T) / 2, 0.0)
    upper = np.triu_indices(len(matrix))
    values = np.where(upper[0] == upper[1], 1.0, 2.0) * matrix[upper]
    total = values.sum()
    if not total > 0:
        raise ConfigError("a spatial bag needs projections with mass")
    return (values / total).astype(np.float32)


def word_groups(words: np.ndarray, n_groups: int, seed: int = 0) -> np.ndarray:
    """Merge words into groups of nearby words by k-means on the words themselves.

    Parameters
    ----------
    words : np.ndarray, shape (V, D)
        Words in the vocabulary's (log) descriptor space.
    n_groups : int
        Groups G, 1 ≤ G ≤ V.
    seed : int
        Seed of the k-means++ start (the grouping is deterministic given it).

    Returns
    -------
    np.ndarray of int, shape (V,)
        Group of each word, numbered by the groups' first word; fewer than G numbers
        when some words coincide (k-means leaves a centre without a nearest word).
    """
    words = np.asarray(words, dtype=np.float64)
    if not 1 <= n_groups <= len(words):
        raise ConfigError(f"n_groups must lie in [1, {len(words)}], got {n_groups}")
    rng = np.random.default_rng(seed)
    centres, _ = _weighted_kmeans(words, np.ones(len(words)), n_groups, 100, rng)
    nearest = np.argmin(((words[:, None, :] - centres[None]) ** 2).sum(axis=2), axis=1)
    _, first = np.unique(nearest, return_index=True)
    order = np.argsort(np.argsort(first))
    renumber = dict(zip(np.unique(nearest), order, strict=True))
    return np.array([renumber[g] for g in nearest], dtype=np.int64)


SPATIAL_GROUPS = 16
"""Groups of the shipped words in the recipe's spatial bag: 136 values."""

SPATIAL_TIME = 128.0
"""Time of the recipe's spatial bag, in the descriptor's time unit (ℓ², stretched as the
descriptor's was): the middle of the VHKS times, √t about a quarter of V^(1/3)."""


@functools.cache
def shipped_groups() -> np.ndarray:
    """Groups of the shipped volume words, shape (V,): the same for every collection."""
    return word_groups(Vocabulary.default().words_, SPATIAL_GROUPS)


def boundary_projections(description: Description) -> tuple[np.ndarray, np.ndarray]:
    """The shipped words' projections with the boundary cells' weights, and the mode rates.

    Parameters
    ----------
    description : Description
        Described with ``keep_eigenvectors=True``.

    Returns
    -------
    projections : np.ndarray, shape (V, k)
        [`word_projections`][vhks.spatial_bag.word_projections] of the shipped words'
        assignment, the cells weighted as in the boundary bag.
    rates : np.ndarray, shape (k,)
        λ_l in the inverse of the descriptor's time unit: exp(−rate · t) is the decay at t.
    """
    if description.eigenvectors is None:
        raise ConfigError("a spatial bag needs a description that kept its eigenvectors")
    if not fits_shipped_words(description.config):
        raise ConfigError(
            "a spatial bag needs descriptors like the shipped words' (vhks signature, the "
            "default times, no normalization, volume-normalized units)"
        )
    theta = Vocabulary.default().assign(description.descriptor)
    weights = bag_weights(description.weights, "boundary")
    projections = word_projections(theta, weights, description.eigenvectors)
    return projections, description.eigenvalues * description.unit.length**2


def spatial_part(projections: np.ndarray, rates: np.ndarray) -> np.ndarray:
    """The recipe's spatial bag: the shipped word groups at one time.

    The time is [`SPATIAL_TIME`][vhks.spatial_bag.SPATIAL_TIME], the groups those of
    [`shipped_groups`][vhks.spatial_bag.shipped_groups].

    Parameters
    ----------
    projections : np.ndarray, shape (V, k)
        Of [`boundary_projections`][vhks.spatial_bag.boundary_projections].
    rates : np.ndarray, shape (k,)
        The mode rates beside them.

    Returns
    -------
    np.ndarray of float32, shape (136,)
        Fractions summing to 1.
    """
    decays = np.exp(-np.asarray(rates) * SPATIAL_TIME)
    return spatial_bag(projections, decays, shipped_groups(), SPATIAL_GROUPS)


def fits_shipped_words(config: DescribeConfig) -> bool:
    """Whether descriptors of these settings are what the shipped words were fitted to.

    Only those get a spatial bag, whose words are the shipped ones whatever a collection's
    own words are; a collection of other settings fits its own vocabulary.
    """
    times = np.asarray(config.time_scales, dtype=np.float64)
    return (
        config.signature == "vhks"
        and config.normalization == "none"
        and config.pitch is None
        and times.shape == (len(DEFAULT_TIMES),)
        and bool(np.allclose(times, DEFAULT_TIMES, rtol=1e-9, atol=0))
    )
