"""How the recipes benchmark picks the default: robust targets, a level score, the shortest."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import bench_recipes as br

from vhks.recipe import PARTS, Recipe

ROWS = ("isometry", "local scale", "noise")
CLASSES = np.repeat(np.arange(10), 6)
NULLS = np.repeat(np.arange(6), 5)


def _point(name: str, class_ap: np.ndarray, row_ap: float, **weights: float) -> br.GridPoint:
    rows = {row: np.full(len(NULLS), row_ap) for row in ROWS}
    clusters = [CLASSES, *[NULLS] * len(ROWS)]
    return br.GridPoint((0.0,), Recipe(name, power=0.5, **weights), [class_ap], rows, clusters)


def test_the_robust_targets_are_the_issue_rows() -> None:
    assert br.meets_robust_targets({"isometry": 99.0, "local scale": 95.0, "noise": 98.0})
    assert not br.meets_robust_targets({"isometry": 98.9, "local scale": 99.0, "noise": 99.0})
    assert not br.meets_robust_targets({"isometry": 100.0, "local scale": 94.9})
    assert not br.meets_robust_targets({"isometry": 100.0, "noise": 97.9})


def _rows_point(name: str, score_ap: float, **rows: float) -> br.GridPoint:
    precisions = {row: np.full(len(NULLS), value / 100) for row, value in rows.items()}
    clusters = [CLASSES, *[NULLS] * len(rows)]
    ap = np.full(len(CLASSES), score_ap)
    return br.GridPoint((0.0,), Recipe(name), [ap], precisions, clusters)


def test_without_a_point_meeting_every_target_the_choice_keeps_every_row_of_the_default() -> None:
    default_rows = {"isometry": 99.5, "local scale": 96.0, "mixed": 95.0}
    better = _rows_point("better", 0.8, isometry=99.5, **{"local scale": 96.5, "mixed": 97.0})
    trades = _rows_point("trades", 0.9, isometry=100.0, **{"local scale": 95.5, "mixed": 97.5})
    no_iso = _rows_point("no_iso", 0.9, isometry=98.0, **{"local scale": 99.0, "mixed": 99.0})
    points = [trades, no_iso, better]
    eligible, rule = br.eligible_points(points, default_rows)
    # the trade of local scale for mixed is out, and so is a point short of isometry
    assert eligible == [better]
    assert rule == (
        "meet isometry ≥ 99 and local scale ≥ 95 and are no lower than the default on any "
        "robust row"
    )
    # once a point meets every target, the targets alone admit
    meets = _rows_point("meets", 0.5, isometry=99.0, **{"local scale": 95.0, "mixed": 98.0})
    assert br.eligible_points([*points, meets], default_rows) == (
        [meets],
        "meet every robust target",
    )


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_the_verdict_names_what_keeps_a_choice_out() -> None:
    fresh = _robust_set()
    classes = _parts([[1, 0], [0.9, 0.1], [0, 1], [0.1, 0.9]], [[0, 1]] * 4, ["x", "x", "y", "y"])
    held_out = {"classes": classes}
    volume_only = Recipe("v")
    assert br.verdict_text(Recipe("v2", d2=5e-5), volume_only, held_out, fresh).startswith(
        "the default itself"
    )
    assert br.verdict_text(Recipe("d", d2=4.0), volume_only, held_out, fresh) == (
        "it does not ship, and the default stays: it is lower on fresh noise"
    )
    assert "candidate part `harmonics_fine`" in br.verdict_text(
        Recipe("f", harmonics_fine=1.0), volume_only, held_out, fresh
    )
    assert br.verdict_text(Recipe("b", boundary_bag=1.0), volume_only, held_out, fresh) == (
        "it is lower on no held-out figure: it replaces the default"
    )


def test_identical_points_have_no_gap_and_no_error() -> None:
    ap = np.random.default_rng(0).random(len(CLASSES))
    a, b = _point("a", ap, 1.0), _point("b", ap.copy(), 1.0)
    assert a.score == b.score and br.score_gap_error(a, b) == 0.0


def test_the_gap_error_follows_the_spread_of_the_paired_differences() -> None:
    rng = np.random.default_rng(1)
    ap = rng.random(len(CLASSES))
    small = _point("small", ap + rng.normal(0, 0.01, len(ap)), 1.0)
    large = _point("large", ap + rng.normal(0, 0.1, len(ap)), 1.0)
    base = _point("base", ap, 1.0)
    assert 0 < br.score_gap_error(base, small) < br.score_gap_error(base, large)


def test_the_shortest_level_point_is_chosen_and_a_clear_loser_is_not() -> None:
    rng = np.random.default_rng(2)
    ap = rng.uniform(0.5, 1.0, len(CLASSES))
    best = _point("best", ap, 1.0, boundary_bag=1.0, d2=1.0)  # 64 + 64 + 64 values
    level = _point("level", ap - rng.normal(0.002, 0.02, len(ap)), 1.0, d2=1.0)  # 128
    loser = _point("loser", ap - 0.3, 1.0)  # 64 values, but far behind
    points = sorted([best, level, loser], key=lambda p: -p.score)
    chosen, kept = br.choose_default(points)
    assert chosen is level
    assert [p for p, _ in kept] == [best, level]
    assert kept[0][1] == 0.0


def test_the_gap_resamples_whole_classes() -> None:
    # one class of 10 (6 shapes each) carries a gap of 0.5 in AP: a draw of 10 classes
    # holds it k ~ Binomial(10, 0.1) times, so the set's gap is 0.05 k, with standard
    # deviation 0.05 · √0.9; the score halves it (one set beside the robust rows' mean)
    shifted = np.where(CLASSES == 0, 0.5, 0.0)
    a, b = _point("a", shifted, 1.0), _point("b", np.zeros(len(CLASSES)), 1.0)
    expected = 100 * 0.05 * np.sqrt(0.9) / 2
    assert br.score_gap_error(a, b) == pytest.approx(expected, rel=0.1)
    # resampled shape by shape the error would be about half as large
    assert br.score_gap_error(a, b) > 1.7 * 100 * 0.5 * np.sqrt(60 / 6 * 5 / 6) / 60 / 2


def _parts(volume: list[list[float]], d2: list[list[float]], labels: list[str]) -> br.Parts:
    n = len(labels)
    empty = np.zeros((n, 1))
    return br.Parts(
        np.array(volume), empty, empty, np.array(d2), empty, empty, empty, empty, empty, empty,
        empty, np.array(labels), np.zeros(n),
    )  # fmt: skip


def _robust_set() -> tuple[br.Parts, list[br.Query]]:
    # null shapes a and b; a noisy copy of a whose D2 moved towards b's
    queries = [
        br.Query("a", Path("a"), "null", 0),
        br.Query("b", Path("b"), "null", 0),
        br.Query("a", Path("a"), "isometry", 1),
        br.Query("a", Path("a"), "noise", 5),
    ]
    volume = [[1.0, 0.0], [0.0, 1.0], [0.9, 0.1], [0.8, 0.2]]
    d2 = [[1.0, 0.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]
    return _parts(volume, d2, [q.label for q in queries]), queries


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_a_choice_ships_only_if_no_held_out_set_or_row_falls() -> None:
    fresh = _robust_set()
    classes = _parts([[1, 0], [0.9, 0.1], [0, 1], [0.1, 0.9]], [[0, 1]] * 4, ["x", "x", "y", "y"])
    held_out = {"classes": classes}
    volume_only, with_d2 = Recipe("v"), Recipe("d", d2=4.0)
    # the D2 weight sends the noisy copy to b: its noise row falls, so it does not ship
    assert br.robust_rows(*fresh, with_d2)["noise"] < br.robust_rows(*fresh, volume_only)["noise"]
    assert not br.ships(with_d2, volume_only, held_out, fresh)
    assert br.ships(volume_only, with_d2, held_out, fresh)
    assert br.ships(volume_only, volume_only, held_out, fresh)
    # a candidate part keeps a choice out, however it scores
    assert not br.ships(Recipe("t", thickness=1e-6), volume_only, held_out, fresh)
    assert not br.ships(Recipe("f", harmonics_fine=1e-6), volume_only, held_out, fresh)
    # the figures it falls on, by name
    assert br.lower_figures(with_d2, volume_only, held_out, fresh) == ["fresh noise"]
    assert br.lower_figures(volume_only, with_d2, held_out, fresh) == []
    # on a set whose D2 pairs each shape with the other class, D2 sends both figures down
    crossed = _parts(
        [[1, 0], [0.9, 0.1], [0, 1], [0.1, 0.9]], [[1, 0], [0, 1], [0, 1], [1, 0]], list("xxyy")
    )
    two_sets = held_out | {"crossed": crossed}
    assert br.lower_figures(with_d2, volume_only, two_sets, fresh) == [
        "crossed mAP",
        "crossed NN",
        "fresh noise",
    ]


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_the_held_out_ceiling_takes_each_row_at_its_best_over_the_points() -> None:
    fresh = _robust_set()
    points = [
        _point("v", np.ones(len(CLASSES)), 1.0),
        _point("d", np.ones(len(CLASSES)), 1.0, d2=4.0),
    ]
    lines = br.held_out_ceiling(points, fresh)
    # rows without queries meet no target, so no point meets them all
    assert lines[0] == (
        "0 of 2 grid points meet every robust target on the held-out draws; 2 keep isometry ≥ 99."
    )
    rows = {line.split(" | ")[0][2:]: line for line in lines[4:]}
    assert rows["noise"] == "| noise | 98 | 100.00 | 100.00 |"
    assert rows["isometry"] == "| isometry | 99 | 100.00 | 100.00 |"


def test_the_reach_table_counts_points_meeting_every_target_and_keeping_isometry() -> None:
    meets = dict.fromkeys(("isometry", "local scale", "mixed"), 100.0)
    low_mixed = meets | {"mixed": 97.0}
    no_isometry = meets | {"isometry": 90.0, "mixed": 99.5}
    lines = br.reach_table([meets, low_mixed, no_isometry], "the selection draws")
    assert lines[0] == (
        "1 of 3 grid points meet every robust target on the selection draws; 2 keep isometry ≥ 99."
    )
    rows = {line.split(" | ")[0][2:]: line for line in lines[4:]}
    assert rows["mixed"] == "| mixed | 98 | 100.00 | 100.00 |"
    assert br.reach_table([low_mixed, no_isometry], "x")[4:][2] == "| mixed | 98 | 99.50 | 97.00 |"


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_the_twin_gap_table_measures_each_row_against_the_nearest_other_null() -> None:
    lines = br.twin_gaps(_robust_set(), Recipe("v"))
    # the nulls are 2 apart in L1; the noisy copy 0.4 from a, the pose 0.2
    assert lines[0] == "Median L1 from a null shape to the nearest other null: 2.000."
    rows = {line.split(" | ")[0][2:]: line for line in lines[4:]}
    assert rows["noise"] == "| noise | 0.400 | 0.20 |"
    assert rows["isometry"] == "| isometry | 0.200 | 0.10 |"


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_a_grid_over_named_axes_weighs_only_those_parts() -> None:
    robust = _robust_set()
    classes = _parts(
        [[1, 0], [0.9, 0.1], [0, 1], [0.1, 0.9]], [[1, 0], [0, 1], [1, 0], [0, 1]], list("xxyy")
    )
    points = br.grid({"tosca + sumner classes": classes}, robust, {"d2": (0.0, 1.0)})
    by_weight = {point.values: point for point in points}
    assert set(by_weight) == {(0.0,), (1.0,)}
    assert by_weight[(0.0,)].recipe.d2 == 0 and by_weight[(1.0,)].recipe.d2 > 0
    weighed = by_weight[(1.0,)].recipe
    assert weighed.volume_bag == 1
    assert all(getattr(weighed, name) == 0 for name in ("boundary_bag", *PARTS) if name != "d2")
    # D2 ranks the noisy copy of a behind b, as in the shipping rule's example
    assert by_weight[(1.0,)].robust["noise"] < by_weight[(0.0,)].robust["noise"] == 100
