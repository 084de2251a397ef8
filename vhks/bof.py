"""Bags of features (ShapeGoogle): a vocabulary of descriptor words, soft bags, L1 ranking.

A shape's local descriptors h(x) are soft-assigned to the words h_k of a
[`Vocabulary`][vhks.bof.Vocabulary],

    θ_k(x) = exp(−|h_k − h(x)|² / 2σ²) / Σ_j exp(−|h_j − h(x)|² / 2σ²),

and integrated over the volume into a bag f = Σ_x θ(x) m_x / Σ_x m_x, which sums
to 1 and does not depend on the resolution. Shapes are compared by the L1
distance of their bags.

σ is relative to the vocabulary's own scale: ``sigma_scale`` times the median,
over the words, of the distance from a word to its nearest other word.
Descriptors are clustered and assigned in log space by default (``log=True``):
VHKS spans one to two decades within a shape, and a few extremity voxels would
otherwise pull the words.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vhks.errors import ConfigError

logger = logging.getLogger(__name__)

DEFAULT_VOCABULARY = "data/default_vocabulary.npz"
"""Package-relative path of the shipped vocabulary."""
SURFACE_VOCABULARY = "data/surface_vocabulary.npz"
"""Package-relative path of the shipped words of the solid's boundary HKS
([`vhks.solid_surface`][vhks.solid_surface])."""
BAG_WEIGHTINGS: tuple[str, ...] = ("volume", "boundary")
"""Cell weights a bag can integrate with (see [`bag_weights`][vhks.bof.bag_weights])."""
DEFAULT_SIGMA_SCALE = 0.7
"""Default soft-assignment width σ, in units of the median nearest-word distance.

Chosen on the robust retrieval benchmark against wider and narrower widths: it
lowered no row against 1.0 and left class retrieval unchanged (the figures are in
the benchmark reports, ``docs/results/``)."""


class Vocabulary:
    """Words of local descriptors, learned by weighted k-means.

    Parameters
    ----------
    n_words : int
        Number of words V.
    sigma_scale : float
        Soft-assignment width σ in units of the median nearest-word distance
        (default [`DEFAULT_SIGMA_SCALE`][vhks.bof.DEFAULT_SIGMA_SCALE]).
    log : bool
        Cluster and assign log descriptors.
    n_init : int
        k-means restarts; the one of least weighted inertia is kept.
    max_iter : int
        Lloyd iterations per restart.
    seed : int
        Seed of the k-means++ initialisation.

    Attributes
    ----------
    words_ : np.ndarray, shape (V, D)
        Learned words, in the (log) descriptor space.
    sigma_ : float
        Soft-assignment width in that space.
    inertia_ : float
        Weighted mean squared distance of the training descriptors to their word.
    """

    def __init__(
        self,
        n_words: int = 64,
        sigma_scale: float = DEFAULT_SIGMA_SCALE,
        log: bool = True,
        n_init: int = 3,
        max_iter: int = 100,
        seed: int = 0,
    ) -> None:
        if n_words < 2:
            raise ConfigError(f"a vocabulary needs at least 2 words, got {n_words}")
        if not sigma_scale > 0:
            raise ConfigError(f"sigma_scale must be positive, got {sigma_scale}")
        self.n_words = n_words
        self.sigma_scale = sigma_scale
        self.log = log
        self.n_init = n_init
        self.max_iter = max_iter
        self.seed = seed

    def fit(self, descriptors: np.ndarray, weights: np.ndarray | None = None) -> Vocabulary:
        """Learn the words from training descriptors.

        Parameters
        ----------
        descriptors : np.ndarray, shape (n, D)
            Local descriptors of training shapes (positive when ``log``).
        weights : np.ndarray, shape (n,), optional
            Volume each descriptor stands for; uniform when omitted.

        Returns
        -------
        Vocabulary
            ``self``, fitted.
        """
        points = self._transform(descriptors)
        weights = _check_weights(weights, len(points))
        if len(points) < self.n_words:
            raise ConfigError(
                f"{len(points)} descriptors cannot make a vocabulary of {self.n_words} words"
            )
        rng = np.random.default_rng(self.seed)
        best = None
        for _ in range(self.n_init):
            words, inertia = _weighted_kmeans(points, weights, self.n_words, self.max_iter, rng)
            if best is None or inertia < best[1]:
                best = (words, inertia)
        self.words_, self.inertia_ = best
        self.sigma_ = self.sigma_scale * _median_nearest_distance(self.words_)
        return self

    def assign(self, descriptors: np.ndarray) -> np.ndarray:
        """Soft assignment θ of each descriptor to the words.

        Parameters
        ----------
        descriptors : np.ndarray, shape (n, D)
            Local descriptors.

        Returns
        -------
        np.ndarray, shape (n, V)
            Rows sum to 1.
        """
        self._check_fitted()
        squared = _squared_distances(self._transform(descriptors), self.words_)
        # subtract the row minimum: far-away descriptors would underflow to 0/0
        logits = -(squared - squared.min(axis=1, keepdims=True)) / (2 * self.sigma_**2)
        theta = np.exp(logits)
        return theta / theta.sum(axis=1, keepdims=True)

    def encode(self, descriptors: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
        """The bag of features of one shape.

        Parameters
        ----------
        descriptors : np.ndarray, shape (n, D)
            The shape's local descriptors.
        weights : np.ndarray, shape (n,), optional
            Volume of each descriptor's cell (e.g. ``Description.weights``).

        Returns
        -------
        np.ndarray of float32, shape (V,)
            Σ θ(x) m_x / Σ m_x: non-negative, sums to 1.
        """
        return self.encode_weighted(descriptors, [weights])[0]

    def encode_weighted(
        self, descriptors: np.ndarray, weightings: list[np.ndarray | None]
    ) -> list[np.ndarray]:
        """Bags of one shape under several cell weightings, assigning its descriptors once.

        Parameters
        ----------
        descriptors : np.ndarray, shape (n, D)
            The shape's local descriptors.
        weightings : list of np.ndarray, shape (n,) each, or None (uniform)
            Cell weights of each bag (e.g. the volume, and the boundary of
            [`bag_weights`][vhks.bof.bag_weights]).

        Returns
        -------
        list of np.ndarray of float32, shape (V,) each
            One bag per weighting, each summing to 1.
        """
        theta = self.assign(descriptors)
        bags = []
        for weights in weightings:
            checked = _check_weights(weights, len(descriptors))
            bags.append((checked @ theta / checked.sum()).astype(np.float32))
        return bags

    def save(self, path: str | Path) -> None:
        """Write the vocabulary to a small ``.npz`` file (words and settings)."""
        self._check_fitted()
        settings = {
            "n_words": self.n_words,
            "sigma_scale": self.sigma_scale,
            "log": self.log,
            "n_init": self.n_init,
            "max_iter": self.max_iter,
            "seed": self.seed,
            "sigma": self.sigma_,
            "inertia": self.inertia_,
        }
        np.savez(path, words=self.words_, settings=np.array(json.dumps(settings)))

    @classmethod
    def default(cls) -> Vocabulary:
        """The vocabulary shipped with the package.

        64 words for the default VHKS settings, trained on shapes the package builds
        itself (``vhks vocabulary --out vhks/data/default_vocabulary.npz`` rebuilds it;
        see [`vhks.synthetic.synthetic_vocabulary`][vhks.synthetic.synthetic_vocabulary]).
        """
        return cls._shipped(DEFAULT_VOCABULARY)

    @classmethod
    def surface(cls) -> Vocabulary:
        """The shipped words of the solid's boundary HKS, fixed for every collection.

        64 words trained on the same synthetic shapes as [`default`][vhks.bof.Vocabulary.default]
        (``vhks vocabulary --surface --out vhks/data/surface_vocabulary.npz`` rebuilds them).
        """
        return cls._shipped(SURFACE_VOCABULARY)

    @classmethod
    def _shipped(cls, name: str) -> Vocabulary:
        from importlib import resources

        with resources.as_file(resources.files("vhks") / name) as path:
            return cls.load(path)

    @classmethod
    def load(cls, path: str | Path) -> Vocabulary:
        """Read a vocabulary written by [`save`][vhks.bof.Vocabulary.save]."""
        with np.load(path) as data:
            settings = json.loads(str(data["settings"]))
            words = np.array(data["words"])
        vocabulary = cls(
            n_words=settings["n_words"],
            sigma_scale=settings["sigma_scale"],
            log=settings["log"],
            n_init=settings["n_init"],
            max_iter=settings["max_iter"],
            seed=settings["seed"],
        )
        vocabulary.words_ = words
        vocabulary.sigma_ = float(settings["sigma"])
        vocabulary.inertia_ = float(settings["inertia"])
        return vocabulary

    def _transform(self, descriptors: np.ndarray) -> np.ndarray:
        points = np.asarray(descriptors, dtype=np.float64)
        if points.ndim != 2:
            raise ConfigError(f"descriptors must be an (n, D) array, got shape {points.shape}")
        if hasattr(self, "words_") and points.shape[1] != self.words_.shape[1]:
            raise ConfigError(
                f"descriptors have {points.shape[1]} values, the vocabulary's words "
                f"{self.words_.shape[1]}"
            )
        if self.log:
            if np.any(points <= 0):
                raise ConfigError("log vocabularies need positive descriptors")
            points = np.log(points)
        return points

    def _check_fitted(self) -> None:
        if not hasattr(self, "words_"):
            raise ConfigError("the vocabulary is not fitted: call fit() or load() first")


def _check_weights(weights: np.ndarray | None, n: int) -> np.ndarray:
    if weights is None:
        return np.ones(n)
    weights = np.asarray(weights, dtype=np.float64)
    if weights.shape != (n,) or np.any(weights < 0) or not weights.sum() > 0:
        raise ConfigError("weights must be n non-negative numbers with a positive sum")
    return weights


def _squared_distances(points: np.ndarray, words: np.ndarray) -> np.ndarray:
    squared = (
        np.square(points).sum(axis=1)[:, None]
        - 2 * points @ words.T
        + np.square(words).sum(axis=1)[None, :]
    )
    return np.maximum(squared, 0.0)


def _median_nearest_distance(words: np.ndarray) -> float:
    squared = _squared_distances(words, words)
    np.fill_diagonal(squared, np.inf)
    return float(np.median(np.sqrt(squared.min(axis=1))))


def _weighted_kmeans(
    points: np.ndarray, weights: np.ndarray, n_words: int, max_iter: int, rng: np.random.Generator
) -> tuple[np.ndarray, float]:
    """Weighted Lloyd iterations from a weighted k-means++ start."""
    words = _kmeans_plus_plus(points, weights, n_words, rng)
    previous = np.inf
    for _ in range(max_iter):
        squared = _squared_distances(points, words)
        label = squared.argmin(axis=1)
        inertia = float(weights @ squared[np.arange(len(points)), label] / weights.sum())
        mass = np.bincount(label, weights, minlength=n_words)
        sums = np.zeros_like(words)
        np.add.at(sums, label, weights[:, None] * points)
        empty = mass == 0
        words = np.where(empty[:, None], words, sums / np.maximum(mass, 1e-300)[:, None])
        if empty.any():
            # re-seed empty words at the worst-fitted points
            worst = np.argsort(weights * squared[np.arange(len(points)), label])[::-1]
            words[empty] = points[worst[: int(empty.sum())]]
        if previous - inertia <= 1e-10 * max(previous, 1e-300):
            break
        previous = inertia
    squared = _squared_distances(points, words)
    inertia = float(weights @ squared.min(axis=1) / weights.sum())
    return words, inertia


def _kmeans_plus_plus(
    points: np.ndarray, weights: np.ndarray, n_words: int, rng: np.random.Generator
) -> np.ndarray:
    first = rng.choice(len(points), p=weights / weights.sum())
    words = [points[first]]
    closest = _squared_distances(points, points[first : first + 1])[:, 0]
    for _ in range(1, n_words):
        score = weights * closest
        if not score.sum() > 0:
            index = rng.integers(len(points))
        else:
            index = rng.choice(len(points), p=score / score.sum())
        words.append(points[index])
        closest = np.minimum(closest, _squared_distances(points, points[index : index + 1])[:, 0])
    return np.array(words)


def bag_weights(weights: np.ndarray, weighting: str = "volume") -> np.ndarray:
    """Cell weights of a bag: the solid's volume, or only its boundary cells.

    Parameters
    ----------
    weights : np.ndarray, shape (N,)
        Volume of the solid in each cell (fill · h³, ``Description.weights``).
    weighting : {"volume", "boundary"}
        ``"volume"``: the weights as they are (the bag integrates over the volume).
        ``"boundary"``: weight 1 for cut cells (fill < 1, the boundary layer) and 0
        for full ones — an area-like weighting of the volumetric descriptor, which a
        locally inflated part sways less than the volume does.

    Returns
    -------
    np.ndarray, shape (N,)
    """
    if weighting == "volume":
        return weights
    if weighting != "boundary":
        raise ConfigError(f"unknown bag weighting {weighting!r}; choose one of {BAG_WEIGHTINGS}")
    boundary = weights < weights.max() * (1 - 1e-9)
    if not boundary.any():  # a solid of full cells only: fall back to the volume
        return weights
    return boundary.astype(np.float64)


def l1_distances(bag: np.ndarray, bags: np.ndarray) -> np.ndarray:
    """L1 distance of one bag to each row of a matrix of bags.

    Parameters
    ----------
    bag : np.ndarray, shape (V,)
    bags : np.ndarray, shape (M, V)

    Returns
    -------
    np.ndarray, shape (M,)
        Σ_k |bag_k − bags_mk|, computed in float64.
    """
    return np.abs(np.asarray(bags, dtype=np.float64) - np.asarray(bag, dtype=np.float64)).sum(
        axis=1
    )


def rank(bag: np.ndarray, bags: np.ndarray, k: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The rows of ``bags`` nearest to ``bag`` in L1, ties broken by row index.

    Parameters
    ----------
    bag : np.ndarray, shape (V,)
    bags : np.ndarray, shape (M, V)
    k : int, optional
        Number of results; all rows when omitted.

    Returns
    -------
    indices : np.ndarray of int, shape (k,)
        Row indices, nearest first.
    distances : np.ndarray, shape (k,)
        Their L1 distances.
    """
    distances = l1_distances(bag, bags)
    order = np.argsort(distances, kind="stable")[:k]
    return order, distances[order]


@dataclass(frozen=True)
class DescriptorSample:
    """A compact, weighted sample of a shape's local descriptors.

    Stored with each shape so that a new vocabulary can re-encode it without
    recomputing the spectrum; encoding the sample estimates the full bag
    without bias.

    Attributes
    ----------
    descriptors : np.ndarray of float32, shape (n, D)
        Sampled local descriptors.
    weights : np.ndarray of float32, shape (n,)
        Volume each sampled descriptor stands for (sums to the solid's volume).
    """

    descriptors: np.ndarray
    weights: np.ndarray


def _principal_order(descriptors: np.ndarray) -> np.ndarray:
    """Order of the descriptors along their first principal axis (of the logs if positive)."""
    points = np.log(descriptors) if np.all(descriptors > 0) else descriptors
    centred = points - points.mean(axis=0)
    axis = np.linalg.svd(centred, full_matrices=False)[2][0]
    return np.argsort(centred @ axis, kind="stable")


def sample_descriptors(
    descriptors: np.ndarray, weights: np.ndarray, size: int = 2048, seed: int = 0
) -> DescriptorSample:
    """Systematic sample of descriptors with probability proportional to volume.

    The descriptors are ordered along their first principal axis before the
    systematic draw, which stratifies the sample over the descriptor
    distribution: the bag of the sample then varies far less than that of a
    simple random sample of the same size.

    Parameters
    ----------
    descriptors : np.ndarray, shape (N, D)
        All local descriptors of a shape.
    weights : np.ndarray, shape (N,)
        Volume of each descriptor's cell.
    size : int
        Sample size n; a shape with at most n cells is kept whole.
    seed : int
        Seed of the random order and offset.

    Returns
    -------
    DescriptorSample
        n descriptors, each standing for 1/n of the volume (the whole shape,
        with its own weights, when N ≤ n).
    """
    weights = _check_weights(weights, len(descriptors))
    if size < 1:
        raise ConfigError(f"sample size must be at least 1, got {size}")
    if len(descriptors) <= size:
        return DescriptorSample(
            np.asarray(descriptors, dtype=np.float32), weights.astype(np.float32)
        )
    rng = np.random.default_rng(seed)
    order = _principal_order(np.asarray(descriptors, dtype=np.float64))
    cumulative = np.cumsum(weights[order])
    total = cumulative[-1]
    # one point per 1/n of the volume, at a random common offset
    marks = (rng.random() + np.arange(size)) * (total / size)
    picked = order[np.minimum(np.searchsorted(cumulative, marks, side="right"), len(order) - 1)]
    return DescriptorSample(
        np.asarray(descriptors[picked], dtype=np.float32),
        np.full(size, total / size, dtype=np.float32),
    )
