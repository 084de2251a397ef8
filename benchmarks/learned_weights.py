"""A weight per coordinate of the default vector, learned from the robust suite's queries.

The L1 distance of vectors scaled by w ≥ 0 is Σ_j w_j |x_j − y_j|: still one vector compared
by L1. [`fit_coordinate_weights`][learned_weights.fit_coordinate_weights] fits w on triplets
of the selection draws (a query, its own null shape, another null shape) so that the other
null lies farther than the own one: a softplus of the scaled gap, plus a ridge pulling w
towards 1 (the default). [`learned_weights_table`][learned_weights.learned_weights_table]
reports the robust rows three ways: with w fitted on every shape's queries (the figures a weighting
reaches on the shapes it was fitted on), and with each shape's queries ranked by a w fitted
without that shape (its queries and its null left out), which is what an upload, a shape the
weighting never saw, would get; and with w fitted on other shapes altogether
([`transformed_shapes`][learned_weights.transformed_shapes]: SHREC'07's half A, each shape
its own null, under the mixed transformations), which asks whether robustness learned on
some shapes carries over to others.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import bench_recipes as br
import numpy as np
from scipy.optimize import minimize

from vhks.evaluation.benchmark import Query
from vhks.evaluation.transformations import STRENGTHS
from vhks.recipe import Recipe

FITS: tuple[tuple[float, float], ...] = ((0.01, 0.03), (0.001, 0.03))
"""(ridge, temperature) pairs fitted: the ridge's weight against the mean softplus, and the
softplus's temperature as a share of the triplets' median summed gap."""

ROWS = ("isometry", "local scale", "mixed")
"""The robust rows reported."""

TRAINING_SEEDS = (0, 1)
"""The draws of the mixed transformations of the other shapes the weights are fitted on."""


def transformed_shapes(
    shapes: list[Query], cache: Path, workers: int
) -> tuple[br.Parts, list[Query]]:
    """Shapes as a robust suite of their own: each its own null, under mixed transformations.

    Parameters
    ----------
    shapes : list of Query
        Null shapes (of a class set: their labels are classes).
    cache : Path
        The benchmark's descriptor cache.
    workers : int
        Processes describing what the cache lacks.

    Returns
    -------
    tuple of (br.Parts, list of Query)
        The nulls, then their mixed queries at strengths 1 … 5 of each draw of
        [`TRAINING_SEEDS`][learned_weights.TRAINING_SEEDS], labelled by their own file.
    """
    nulls = [Query(f"{q.label}/{q.path.stem}", q.path, "null", 0) for q in shapes]
    moved = [replace(q, transformation="mixed", strength=s) for q in nulls for s in STRENGTHS]
    drawn = [br._parts(nulls, cache, workers)]
    drawn += [br._parts(moved, cache, workers, seed) for seed in TRAINING_SEEDS]
    return br.pooled(drawn), nulls + moved * len(TRAINING_SEEDS)


def triplet_gaps(
    vectors: np.ndarray, queries: list[Query], left_out: str | None = None
) -> np.ndarray:
    """Per coordinate, how much farther another null lies from a query than its own null.

    Parameters
    ----------
    vectors : numpy.ndarray
        The shapes' vectors, shape (n, dim), in the order of ``queries``.
    queries : list of Query
        The null shapes and their queries.
    left_out : str, optional
        A shape whose queries and null take no part.

    Returns
    -------
    numpy.ndarray
        |q − other| − |q − own| per (query, other null) pair, shape (m, dim).
    """
    nulls = np.array(br._nulls(queries))
    null_labels = np.array([queries[i].label for i in nulls])
    kept = nulls[null_labels != left_out]
    gaps = []
    for i, query in enumerate(queries):
        if query.transformation == "null" or query.label == left_out:
            continue
        own = nulls[null_labels == query.label][0]
        others = kept[kept != own]
        gaps.append(np.abs(vectors[i] - vectors[others]) - np.abs(vectors[i] - vectors[own]))
    return np.concatenate(gaps) if gaps else np.empty((0, vectors.shape[1]))


def fit_coordinate_weights(gaps: np.ndarray, ridge: float, temperature: float) -> np.ndarray:
    """Coordinate weights w ≥ 0 that put other null shapes farther than the own one.

    Minimizes mean(softplus(−gaps·w / τ)) + ridge · mean((w − 1)²) by L-BFGS-B, with τ the
    temperature times the median of |gaps.sum(axis=1)|.

    Parameters
    ----------
    gaps : numpy.ndarray
        Triplet gaps, shape (m, dim) (see [`triplet_gaps`][learned_weights.triplet_gaps]).
    ridge : float
        Weight of the pull towards w = 1.
    temperature : float
        The softplus's temperature as a share of the median summed gap.

    Returns
    -------
    numpy.ndarray
        w, shape (dim,).
    """
    scaled = gaps / (temperature * float(np.median(np.abs(gaps.sum(axis=1)))))
    dim = scaled.shape[1]

    def loss(weights: np.ndarray) -> tuple[float, np.ndarray]:
        margins = scaled @ weights
        value = float(np.logaddexp(0, -margins).mean()) + ridge * float(np.mean((weights - 1) ** 2))
        gradient = -(scaled.T @ (1 / (1 + np.exp(margins)))) / len(scaled)
        return value, gradient + 2 * ridge * (weights - 1) / dim

    result = minimize(
        loss,
        np.ones(dim),
        jac=True,
        method="L-BFGS-B",
        bounds=[(0, None)] * dim,
        options={"maxiter": 500},
    )
    return result.x


def _row_precisions(
    vectors: np.ndarray, queries: list[Query], label: str | None = None
) -> dict[str, np.ndarray]:
    """Per robust row, the average precision of each query (of ``label``'s only, if given)."""
    rows = br._row_queries(queries)
    if label is not None:
        mine = np.flatnonzero([q.label == label for q in queries])
        rows = {name: chosen[np.isin(chosen, mine)] for name, chosen in rows.items()}
    distances = br._l1(vectors, np.array(br._nulls(queries)))
    return br._robust_precisions(distances, queries, {name: rows[name] for name in ROWS})


def _left_out_rows(
    suite: tuple[np.ndarray, list[Query]],
    held: tuple[np.ndarray, list[Query]],
    ridge: float,
    temperature: float,
) -> tuple[dict[str, float], dict[str, float]]:
    """The rows of the selection and fresh draws (vectors and queries), each shape's queries
    ranked by weights fitted without it."""
    (vectors, queries), (held_vectors, held_queries) = suite, held
    pooled: dict[str, list] = {}
    pooled_held: dict[str, list] = {}
    for i in br._nulls(queries):
        label = queries[i].label
        weights = fit_coordinate_weights(
            triplet_gaps(vectors, queries, left_out=label), ridge, temperature
        )
        for name, values in _row_precisions(vectors * weights, queries, label).items():
            pooled.setdefault(name, []).extend(values)
        for name, values in _row_precisions(held_vectors * weights, held_queries, label).items():
            pooled_held.setdefault(name, []).extend(values)
    return _means(pooled), _means(pooled_held)


def _means(precisions: dict) -> dict[str, float]:
    """Per row, the mean of its queries' average precisions, %."""
    return {name: 100 * float(np.mean(values)) for name, values in precisions.items()}


def learned_weights_table(
    selection: tuple,
    fresh: tuple,
    other: tuple[str, tuple],
    classes: dict[str, br.Parts],
    recipe: Recipe,
) -> list[str]:
    """Markdown rows: the robust rows of the recipe and of learned weightings of its vector.

    Parameters
    ----------
    selection, fresh : tuple of (br.Parts, list of Query)
        The robust suite over the selection draws (the weights are fitted on them) and over
        the fresh ones.
    other : tuple of (str, (br.Parts, list of Query))
        The name of other shapes and their own robust suite
        ([`transformed_shapes`][learned_weights.transformed_shapes]).
    classes : dict of str to br.Parts
        Class sets held out of every fit, by name: their leave-one-out mAP / nearest
        neighbour with the weights fitted on every shape or on the other shapes.
    recipe : Recipe
        The recipe whose vectors are weighted.
    """
    lines = [
        "| weights | fitted on | isometry | local scale | mixed, draws 0–6 | mixed, draws 7–8 | "
        + " | ".join(f"{name} mAP / NN" for name in classes)
        + " |",
        "|---|---|---:|---:|---:|---:|" + "---:|" * len(classes),
    ]

    suite = (selection[0].vectors(recipe), selection[1])
    held = (fresh[0].vectors(recipe), fresh[1])
    other_suite = (other[1][0].vectors(recipe), other[1][1])
    class_sets = [(parts.vectors(recipe), parts.labels) for parts in classes.values()]

    def line(
        name: str,
        fitted: str,
        chosen: dict[str, float],
        fresh_rows: dict[str, float],
        weights: np.ndarray | None = None,
    ) -> str:
        cells = []
        for vectors, labels in class_sets:
            if weights is None:
                cells.append("—")
                continue
            figures = br.leave_one_out(vectors * weights, labels)
            cells.append(f"{figures[0]:.1f} / {figures[1]:.1f}")
        return (
            f"| {name} | {fitted} | {chosen['isometry']:.2f} | {chosen['local scale']:.2f} "
            f"| {chosen['mixed']:.2f} | {fresh_rows['mixed']:.2f} | " + " | ".join(cells) + " |"
        )

    def weighted(weights: np.ndarray) -> tuple[dict[str, float], dict[str, float]]:
        return tuple(
            _means(_row_precisions(vectors * weights, queries))
            for vectors, queries in (suite, held)
        )

    ones = np.ones(suite[0].shape[1])
    lines.append(line(f"`{recipe.name}`", "—", *weighted(ones), ones))
    for ridge, temperature in FITS:
        name = f"learned, ridge {ridge:g}, temperature {temperature:g}"
        weights = fit_coordinate_weights(triplet_gaps(*suite), ridge, temperature)
        lines.append(line(name, "every shape", *weighted(weights), weights))
        left_out = _left_out_rows(suite, held, ridge, temperature)
        lines.append(line(name, "the others of the suite", *left_out))
        weights = fit_coordinate_weights(triplet_gaps(*other_suite), ridge, temperature)
        lines.append(line(name, other[0], *weighted(weights), weights))
    return lines
