"""Coordinate weights learned from triplets: their gaps and what the fit learns."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import learned_weights as lw

from vhks.evaluation.benchmark import Query


def _query(label: str, transformation: str = "null") -> Query:
    return Query(label, Path(f"{label}.ply"), transformation, 0 if transformation == "null" else 3)


def test_the_gaps_are_the_other_nulls_distance_less_the_own_ones_per_coordinate() -> None:
    queries = [_query("a"), _query("b"), _query("c"), _query("a", "noise")]
    vectors = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 3.0], [0.5, 1.0]])
    gaps = lw.triplet_gaps(vectors, queries)
    # the query lies |0.5|, |1| from a; |0.5|, |1| from b; |0.5|, |2| from c
    np.testing.assert_allclose(gaps, [[0.0, 0.0], [0.0, 1.0]])
    left_out = lw.triplet_gaps(vectors, queries, left_out="b")
    np.testing.assert_allclose(left_out, [[0.0, 1.0]])
    assert lw.triplet_gaps(vectors, queries, left_out="a").shape == (0, 2)


def test_the_fit_weighs_the_coordinate_that_separates_the_shapes_above_the_noisy_one() -> None:
    rng = np.random.default_rng(0)
    nulls = np.stack([np.arange(6.0), 3 * rng.normal(size=6)], axis=1)
    queries, vectors = [_query(str(i)) for i in range(6)], list(nulls)
    for i in range(6):
        for _ in range(10):
            # a small move along the shapes' coordinate, a large one along the other
            vectors.append(nulls[i] + rng.normal(size=2) * [0.05, 2.0])
            queries.append(_query(str(i), "noise"))
    gaps = lw.triplet_gaps(np.array(vectors), queries)
    weights = lw.fit_coordinate_weights(gaps, ridge=0.01, temperature=0.03)
    assert weights[1] < 0.5 < 1 < weights[0]
    assert np.mean(gaps.sum(axis=1) > 0) < 0.95
    assert np.mean(gaps @ weights > 0) == 1.0
    held = lw.fit_coordinate_weights(gaps, ridge=1e6, temperature=0.03)
    np.testing.assert_allclose(held, 1.0, atol=1e-3)
