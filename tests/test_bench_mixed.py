"""The mixed-row benchmark's ranking: a query's own null found first, or behind others."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import bench_mixed as bm


def test_mixed_ranks_count_the_nulls_nearer_than_the_own_one() -> None:
    nulls = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 2.0]])
    queries = np.array([[0.1, 0.0], [0.9, 0.0], [0.6, 0.0]])
    rank, first = bm.mixed_ranks(nulls, queries, own=np.array([0, 1, 2]))
    # the third query lies 0.4 from null 1, 0.6 from null 0 and 2.6 from its own
    np.testing.assert_array_equal(rank, [0, 0, 2])
    np.testing.assert_array_equal(first, [0, 1, 1])
    assert bm._row_map(rank) == 100 * (1 + 1 + 1 / 3) / 3


def test_a_rows_cell_names_the_three_rows_and_the_lowest_other() -> None:
    rows = {"isometry": 99.4, "noise": 98.5, "local scale": 96.0, "mixed": 95.7, "holes": 99.0}
    assert bm._rows_cell(rows) == "99.40 / 96.00 / 95.70 / 98.50"
