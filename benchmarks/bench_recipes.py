"""Descriptor recipes: how the default recipe's weights were chosen, and what it gives.

Run ``python benchmarks/bench_recipes.py [--data DIR] [--out DIR] [--report FILE]``;
``--cost-only`` measures the cost table alone (describe with either eigen-solver, then
each recipe's work), reported to ``docs/results/recipe-cost.md``.
It reuses (or fills) the benchmark's descriptor cache under ``OUT/cache``: VHKS
features (bags, ShapeDNA), D2/D1 and the cell parts (the candidate finer harmonics, from
the solid alone) of every shape of

- the *selection* data: TOSCA-5k + Sumner as classes (leave-one-out), their
  robust-suite queries over seven draws of its transformations
  ([`SELECTION_SEEDS`][bench_recipes.SELECTION_SEEDS], pooled), and one half of
  SHREC'07 watertight (the shapes of even rank within their class);
- the *held-out* data: the other half of SHREC'07, all of ``psb_soups``, and two more
  draws of the robust suite's transformations
  ([`FRESH_SEEDS`][bench_recipes.FRESH_SEEDS], pooled).

The weights are chosen on the selection data only, by a grid over each part's
weight in units of that part's median L1 on the TOSCA + Sumner classes: the
score is the mean of three mAPs — TOSCA + Sumner classes, SHREC'07 selection
half, and the robust suite (mean over its rows at strength ≤ 5). Among the grid
points that meet every robust target (isometry ≥ 99, local scale ≥ 95, every
other row ≥ 98) or, when none does, those that meet the first two and are no lower than
the default on any robust row of the selection draws
([`eligible_points`][bench_recipes.eligible_points]), the grid's choice is the shortest
vector whose score is level with the best of them: a gap no larger than its bootstrap
standard error (classes and null shapes resampled), which the selection data cannot
tell from chance. The best score without the targets is reported beside it. A choice
that holds a candidate part ([`CANDIDATE_PARTS`][vhks.recipe.CANDIDATE_PARTS]) is
reported but not shipped. A choice replaces the default only if it scores no lower
than it on every held-out set and every robust row of the fresh draws; the report says
whether this run's does, and which figures keep it out.
The default (``combined_inout_spatial``) is the choice of the run at 6749fe0 (draws 0 to
6 selected, 7 and 8 held out, no point meeting every target) that met that rule against
``combined_inout``, itself the choice of an earlier run that met it against
``combined_robust``. After the
choice, the report gives the best rows any grid point reaches on the selection draws
and on the fresh ones, as a ceiling of what the weights alone can reach there, and how
far each transformation moves a shape against the distance between null shapes. The
weight of the shell harmonics in ``combined_rigid`` is chosen on top of
``combined_surface``'s weights, by a
score for rigid objects: the mean of the SHREC'07 selection half's mAP and of
the robust rows other than isometry (a bent shape is another rigid object).
Then every variant and the chosen weights are reported on all sets in the same
run, with the shipped words (what a new collection uses). Asserts nothing.
"""

from __future__ import annotations

import argparse
import functools
import itertools
import os
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from vhks.bof import Vocabulary, bag_weights
from vhks.describe import DescribeConfig
from vhks.evaluation.benchmark import (
    CELL_PARTS,
    CELLS,
    ISOMETRY_COLLECTIONS,
    TRANSFORMATIONS,
    Query,
    class_shapes,
    collect_queries,
    method_features,
    volume_and_boundary_bags,
)
from vhks.evaluation.metrics import average_precision, average_precisions
from vhks.evaluation.report import Report, add_report_option, default_report_path, script_argv
from vhks.evaluation.transformations import STRENGTHS
from vhks.recipe import (
    CANDIDATE_PARTS,
    DEFAULT_RECIPE,
    DEFAULT_WORDS,
    GLOBAL_PARTS,
    PARTS,
    Recipe,
    get_recipe,
    log_shapedna,
)
from vhks.spatial_bag import spatial_part
from vhks.threads import limit_threads

GRID = {
    "boundary_bag": (0.375, 0.5, 0.625),
    "shapedna": (0.0, 0.03),
    "d2": (0.0, 0.03),
    "d1": (0.0, 0.06),
    "surface_bag": (1.75, 2.0, 2.25),
    "harmonics": (0.0, 1.5, 2.0),
    "harmonics_fine": (0.0, 1.5, 2.0),
    "d2_inout": (0.15, 0.25, 0.4, 0.5),
    "spatial_bag": (0.0, 0.25, 0.5),
}
"""Weights tried per part, in units of the part's median L1 (the volume bag's is 1).

The grid of the run before (the recipes report at 431bb6b) with the shell harmonics at
12 degrees beside (or in place of) the 8-degree ones: the mixed report's grid of the
finer harmonics had its best points hold them at 1.5–2, the inside/outside D2 at 0.4–0.5
and the spatial bag at ½ or less. ``combined_inout``'s point (boundary ½, surface 2,
harmonics 2, inside/outside D2 0.15) is on it; the axes the run before never chose
above their lowest weights (ShapeDNA, D2, D1, the spatial bag above ½) are thinner."""

ROBUST_TARGETS = {"isometry": 99.0, "local scale": 95.0}
"""The robust suite's targets at strength ≤ 5 (mAP %) for these rows; every other row's is
[`OTHER_ROW_TARGET`][bench_recipes.OTHER_ROW_TARGET]."""

OTHER_ROW_TARGET = 98.0
"""The target of every robust row not in [`ROBUST_TARGETS`][bench_recipes.ROBUST_TARGETS]."""

SELECTION_SEEDS = (0, 1, 2, 3, 4, 5, 6)
"""Seeds of the draws of the robust suite's transformations the choice is made on, pooled:
one draw's row of a transformation holds 55 queries, where one miss is 1.8 points. Draws 5
and 6 were held out of the run before; having been seen, they now join the selection."""

FRESH_SEEDS = (7, 8)
"""Seeds of further draws of the robust suite's transformations, pooled and held out of the
choice (first drawn for the run that moved draws 5 and 6 into the selection)."""

BOOTSTRAP_ROUNDS = 1000
"""Resamplings of the selection data behind a score gap's standard error."""

TIE_TOLERANCE = 1e-9
"""Percentage points below which two figures are equal: the same precisions averaged over
queries in another order differ in the last bits."""

RIGID_GRID = (0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
"""Weights of the shell harmonics tried for ``combined_rigid``, in the same units."""


PART_FIELDS = {"surface_bag": "surface", "spatial_bag": "spatial"}
"""The [`Parts`][bench_recipes.Parts] field of each part whose name differs."""


@dataclass
class Parts:
    """Every part of each shape of one set (bags with the shipped words, the word-free parts)."""

    volume: np.ndarray
    boundary: np.ndarray
    shapedna: np.ndarray
    d2: np.ndarray
    d1: np.ndarray
    surface: np.ndarray
    harmonics: np.ndarray
    thickness: np.ndarray
    d2_inout: np.ndarray
    spatial: np.ndarray
    harmonics_fine: np.ndarray
    labels: np.ndarray
    seconds: np.ndarray

    def vectors(self, recipe: Recipe) -> np.ndarray:
        """The recipe's vectors of the set, shape (n, dim)."""
        names = tuple(PARTS)
        fields = [getattr(self, PART_FIELDS.get(name, name)) for name in names]
        rows = zip(self.volume, self.boundary, *fields, strict=True)
        return np.array(
            [
                recipe.vector(volume, boundary, dict(zip(names, parts, strict=True)))
                for volume, boundary, *parts in rows
            ]
        )

    def subset(self, rows: np.ndarray) -> Parts:
        return Parts(*(getattr(self, f)[rows] for f in self.__dataclass_fields__))


def _draws(
    queries: list[Query], cache: Path, workers: int, seeds: tuple[int, ...]
) -> tuple[Parts, list[Query]]:
    """The robust suite's shapes over one or more draws of its transformations, pooled.

    The nulls and the isometry queries (real poses, the same in every draw) come once,
    then each seed's transformed queries, with the queries in that order.
    """
    fixed = [q for q in queries if q.transformation in ("null", "isometry")]
    moved = [q for q in queries if q.transformation not in ("null", "isometry")]
    drawn = [_parts(fixed, cache, workers)]
    drawn += [_parts(moved, cache, workers, seed) for seed in seeds]
    return pooled(drawn), fixed + moved * len(seeds)


def pooled(drawn: list[Parts]) -> Parts:
    """Sets of shapes' parts as one set, in order."""
    fields = Parts.__dataclass_fields__
    return Parts(*(np.concatenate([getattr(p, f) for p in drawn]) for f in fields))


def _parts(queries: list[Query], cache: Path, workers: int, seed: int = 0) -> Parts:
    features = method_features("combined", queries, cache, seed, workers=workers)
    cells = method_features(CELLS, queries, cache, seed, workers=workers)
    return parts_of(with_cells(features, cells), queries)


def with_cells(features: list[dict], cells: list[dict]) -> list[dict]:
    """Each shape's ``combined`` features with its cell parts
    ([`CELL_PARTS`][vhks.evaluation.benchmark.CELL_PARTS]; the timing stays describe's)."""
    return [
        f | {name: c[name] for name in CELL_PARTS} for f, c in zip(features, cells, strict=True)
    ]


def parts_of(features: list[dict], queries: list[Query]) -> Parts:
    """The parts of shapes from their cached features.

    Parameters
    ----------
    features : list of dict
        Each shape's ``combined`` features with its cell parts (see
        [`with_cells`][bench_recipes.with_cells]).
    queries : list of Query
        The shapes, in the same order (their labels).

    Returns
    -------
    Parts
    """
    words = Vocabulary.default()
    bags = np.array([volume_and_boundary_bags(words, f) for f in features])
    return Parts(
        bags[:, 0],
        bags[:, 1],
        np.array([log_shapedna(f["shapedna"]) for f in features]),
        np.array([f["d2"] for f in features]),
        np.array([f["d1"] for f in features]),
        np.array([f["surface_bag"] for f in features]),
        np.array([f["harmonics"] for f in features]),
        np.array([f["thickness"] for f in features]),
        np.array([f["d2_inout"] for f in features]),
        np.array([spatial_part(f["spatial_boundary"], f["mode_rates"]) for f in features]),
        np.array([f["harmonics_fine"] for f in features]),
        np.array([q.label for q in queries]),
        np.array([float(f["seconds"]) for f in features]),
    )


def _l1(vectors: np.ndarray, columns: np.ndarray | None = None) -> np.ndarray:
    """L1 distances of every vector to every vector (or to those of ``columns``)."""
    others = vectors if columns is None else vectors[columns]
    return np.abs(vectors[:, None, :].astype(np.float64) - others[None]).sum(axis=2)


def class_map(parts: Parts, recipe: Recipe) -> tuple[float, float]:
    """Leave-one-out class retrieval of a recipe, (mAP %, nearest-neighbour %)."""
    return leave_one_out(parts.vectors(recipe), parts.labels)


def leave_one_out(vectors: np.ndarray, labels: np.ndarray) -> tuple[float, float]:
    """Leave-one-out class retrieval by L1, (mAP %, nearest-neighbour %)."""
    precision, accuracy = _class_precisions(_l1(vectors), labels)
    return 100 * float(np.mean(precision)), 100 * float(np.mean(accuracy))


def _class_precisions(distances: np.ndarray, labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each shape's average precision and nearest-neighbour hit (1 or 0), shapes (n,), left out."""
    precision, accuracy = [], []
    for i, label in enumerate(labels):
        order = np.argsort(distances[i], kind="stable")
        relevant = labels[order[order != i]] == label
        precision.append(average_precision(relevant))
        accuracy.append(float(relevant[0]))
    return np.array(precision), np.array(accuracy)


def robust_rows(parts: Parts, queries: list[Query], recipe: Recipe) -> dict[str, float]:
    """mAP % at strength ≤ 5 per row of the robust suite."""
    distances = _l1(parts.vectors(recipe), np.array(_nulls(queries)))
    precisions = _robust_precisions(distances, queries, _row_queries(queries))
    return {name: 100 * float(np.mean(p)) for name, p in precisions.items()}


def _nulls(queries: list[Query]) -> list[int]:
    return [i for i, q in enumerate(queries) if q.transformation == "null"]


def _row_queries(queries: list[Query]) -> dict[str, np.ndarray]:
    """Rows of the queries of each robust row at strength ≤ 5, by row name."""
    rows = {}
    for name in ("isometry", *TRANSFORMATIONS):
        chosen = [
            i
            for i, q in enumerate(queries)
            if q.transformation == name and q.strength <= max(STRENGTHS)
        ]
        rows[name] = np.array(chosen, dtype=int)
    return rows


def _robust_precisions(
    distances: np.ndarray, queries: list[Query], rows: dict[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """Each robust row's per-query average precision, from query-to-null distances."""
    null_labels = np.array([queries[i].label for i in _nulls(queries)])
    labels = np.array([q.label for q in queries])
    return {
        name: average_precisions(distances[chosen], labels[chosen], null_labels)
        for name, chosen in rows.items()
    }


def meets_robust_targets(rows: dict[str, float]) -> bool:
    """Whether every robust row reaches its target (mAP % at strength ≤ 5).

    A row at its target to within [`TIE_TOLERANCE`][bench_recipes.TIE_TOLERANCE]
    reaches it; a row without queries (NaN) does not.
    """
    return all(
        value >= ROBUST_TARGETS.get(name, OTHER_ROW_TARGET) - TIE_TOLERANCE
        for name, value in rows.items()
    )


def top_misses(parts: Parts, queries: list[Query], recipe: Recipe) -> list[tuple[str, str, str]]:
    """The robust queries at strength ≤ 5 whose own null shape is not the nearest.

    Returns
    -------
    list of (row, query's label, label of the null ranked first)
    """
    nulls = _nulls(queries)
    distances = _l1(parts.vectors(recipe), np.array(nulls))
    misses = []
    for name, chosen in _row_queries(queries).items():
        for i in chosen:
            first = queries[nulls[int(np.argmin(distances[i]))]].label
            if first != queries[i].label:
                misses.append((name, queries[i].label, first))
    return misses


def misses_line(name: str, misses: list[tuple[str, str, str]]) -> str:
    """One report line: how many queries a recipe ranks wrong, and behind which shapes."""
    counts: dict[tuple[str, str, str], int] = {}
    for miss in misses:
        counts[miss] = counts.get(miss, 0) + 1
    pairs = ", ".join(
        f"{query} → {first} ({row}) ×{count}" for (row, query, first), count in counts.items()
    )
    return f"- `{name}`: {len(misses)}" + (f": {pairs}" if pairs else "")


def _class_queries(data: Path) -> list[Query]:
    """TOSCA-5k and Sumner poses as classes (a class per collection and folder)."""
    queries = []
    for collection in ISOMETRY_COLLECTIONS:
        for query in class_shapes(data / collection):
            queries.append(replace(query, label=f"{collection}/{query.label}"))
    return queries


def _halves(labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of even and of odd rank within their class."""
    rank = np.array([np.sum(labels[:i] == labels[i]) for i in range(len(labels))])
    return np.flatnonzero(rank % 2 == 0), np.flatnonzero(rank % 2 == 1)


def _entered(parts: Parts) -> dict[str, np.ndarray]:
    """Each part of a set as a recipe of power ½ enters it (square roots of histograms)."""
    return {
        "volume_bag": np.sqrt(parts.volume),
        "boundary_bag": np.sqrt(parts.boundary),
        "shapedna": parts.shapedna,
        "d2": np.sqrt(parts.d2),
        "d1": np.sqrt(parts.d1),
        "surface_bag": np.sqrt(parts.surface),
        "harmonics": np.sqrt(parts.harmonics),
        "thickness": np.sqrt(parts.thickness),
        "d2_inout": np.sqrt(parts.d2_inout),
        "spatial_bag": np.sqrt(parts.spatial),
        "harmonics_fine": np.sqrt(parts.harmonics_fine),
    }


def _median_l1(parts: Parts) -> dict[str, float]:
    """Median L1 between shapes of each part as the recipe enters it (square roots)."""
    upper = np.triu_indices(len(parts.labels), 1)
    return {name: float(np.median(_l1(v)[upper])) for name, v in _entered(parts).items()}


@dataclass
class GridPoint:
    """One grid point's recipe and what it scores on the selection data.

    Attributes
    ----------
    values : tuple of float
        The point's weights, one per axis of its grid (by default
        [`GRID`][bench_recipes.GRID]), in median-L1 units.
    recipe : Recipe
        The recipe of those weights.
    precisions : list of np.ndarray, shape (n_i,)
        Each selection set's per-shape average precisions, leave-one-out.
    robust_precisions : dict of str to np.ndarray, shape (q_r,)
        Each robust row's per-query average precisions at strength ≤ 5.
    clusters : list of np.ndarray, shape (n_i,) or (q_r,)
        The label of each of those shapes and queries, sets first, then the rows in
        order: the class, or the null shape a query is a transformed copy of. The same
        for every point; the bootstrap resamples these groups.
    """

    values: tuple[float, ...]
    recipe: Recipe
    precisions: list[np.ndarray]
    robust_precisions: dict[str, np.ndarray]
    clusters: list[np.ndarray]

    @functools.cached_property
    def maps(self) -> list[float]:
        """mAP % of each selection set."""
        return [100 * float(np.mean(p)) for p in self.precisions]

    @functools.cached_property
    def robust(self) -> dict[str, float]:
        """mAP % of each robust row at strength ≤ 5."""
        return {name: 100 * float(np.mean(p)) for name, p in self.robust_precisions.items()}

    @functools.cached_property
    def score(self) -> float:
        """Mean of the selection sets' mAPs and the robust rows' mean."""
        return float(np.mean([*self.maps, np.mean(list(self.robust.values()))]))


def grid(
    selection: dict[str, Parts],
    robust: tuple[Parts, list[Query]],
    axes: dict[str, tuple[float, ...]] = GRID,
) -> list[GridPoint]:
    """Every point of a grid, best score first (grid order among ties).

    A point's distances are the weighted sums of the parts' L1 distances (float64),
    which is what L1 between the recipe's vectors is, up to their float32 rounding.

    Parameters
    ----------
    selection : dict of str to Parts
        The class sets scored leave-one-out, TOSCA + Sumner classes first (whose median
        L1 per part sets the units).
    robust : (Parts, list of Query)
        The robust suite's shapes and their queries.
    axes : dict of str to tuple of float
        The weights tried per part, in median-L1 units; [`GRID`][bench_recipes.GRID] by
        default. A part not named weighs 0.

    Returns
    -------
    list of GridPoint
    """
    scale = _median_l1(selection["tosca + sumner classes"])
    robust_parts, queries = robust
    nulls, rows = np.array(_nulls(queries)), _row_queries(queries)
    part_distances = [
        {name: _l1(v) for name, v in _entered(parts).items()} for parts in selection.values()
    ]
    robust_distances = {name: _l1(v, nulls) for name, v in _entered(robust_parts).items()}
    query_labels = np.array([q.label for q in queries])
    clusters = [parts.labels for parts in selection.values()]
    clusters += [query_labels[chosen] for chosen in rows.values()]
    points = []
    for values in itertools.product(*axes.values()):
        weights = {
            name: value * scale["volume_bag"] / scale[name]
            for name, value in zip(axes, values, strict=True)
        }
        recipe = Recipe("grid", volume_bag=1.0, power=0.5, **weights)
        weights["volume_bag"] = 1.0
        precisions = [
            _class_precisions(_summed(d, weights), parts.labels)[0]
            for d, parts in zip(part_distances, selection.values(), strict=True)
        ]
        robust_precisions = _robust_precisions(_summed(robust_distances, weights), queries, rows)
        points.append(GridPoint(values, recipe, precisions, robust_precisions, clusters))
    return sorted(points, key=lambda point: -point.score)


def held_out_ceiling(points: list[GridPoint], fresh: tuple[Parts, list[Query]]) -> list[str]:
    """What reweighting can reach on the held-out draws: the best of every grid point.

    Each point's robust rows on the fresh draws (its recipe's weight of every part); no
    choice is made from them. Returns the markdown lines of
    [`reach_table`][bench_recipes.reach_table].
    """
    robust_parts, queries = fresh
    nulls, rows = np.array(_nulls(queries)), _row_queries(queries)
    distances = {name: _l1(v, nulls) for name, v in _entered(robust_parts).items()}
    tables = []
    for point in points:
        weights = {name: getattr(point.recipe, name) for name in distances}
        precisions = _robust_precisions(_summed(distances, weights), queries, rows)
        tables.append({name: 100 * float(np.mean(p)) for name, p in precisions.items()})
    return reach_table(tables, "the held-out draws")


def reach_table(tables: list[dict[str, float]], where: str) -> list[str]:
    """Markdown lines of the best robust rows over grid points.

    How many points meet every target, and for each row the best any point reaches and
    the best among points that keep isometry ≥ its target (each row's best may come from
    another point). ``tables`` holds each point's rows (mAP %), ``where`` names the draws.
    """
    meeting = sum(meets_robust_targets(row) for row in tables)
    keeping = [row for row in tables if row["isometry"] >= ROBUST_TARGETS["isometry"]]
    lines = [
        f"{meeting} of {len(tables)} grid points meet every robust target on {where}; "
        f"{len(keeping)} keep isometry ≥ {ROBUST_TARGETS['isometry']:g}.",
        "",
        "| row | target | best of any point | best of a point keeping isometry |",
        "|---|---:|---:|---:|",
    ]
    for name in tables[0]:
        target = ROBUST_TARGETS.get(name, OTHER_ROW_TARGET)
        kept = max((row[name] for row in keeping), default=float("nan"))
        best = max(row[name] for row in tables)
        lines.append(f"| {name} | {target:g} | {best:.2f} | {kept:.2f} |")
    return lines


def ships(choice: Recipe, default: Recipe, held_out: dict[str, Parts], fresh: tuple) -> bool:
    """Whether the choice scores no lower than the default on every held-out set and row.

    The sets' mAP and nearest-neighbour rates, and the fresh draws' robust rows (a row
    without queries is skipped): the rule by which a new choice replaces the default.
    Equal figures summed in another order count as equal (within
    [`TIE_TOLERANCE`][bench_recipes.TIE_TOLERANCE]); a choice that holds a candidate
    part never ships.
    """
    if any(getattr(choice, name) > 0 for name in CANDIDATE_PARTS):
        return False
    return not lower_figures(choice, default, held_out, fresh)


def verdict_text(choice: Recipe, default: Recipe, held_out: dict[str, Parts], fresh: tuple) -> str:
    """What the shipping rule ([`ships`][bench_recipes.ships]) says of a choice, and why."""
    if _same_weights(choice, default):
        return "the default itself (its weights to within their stored digits)"
    lower = lower_figures(choice, default, held_out, fresh)
    if lower:
        return "it does not ship, and the default stays: it is lower on " + ", ".join(lower)
    held = [name for name in CANDIDATE_PARTS if getattr(choice, name) > 0]
    if held:
        return (
            "it is lower on no held-out figure, but holds the candidate part "
            + ", ".join(f"`{name}`" for name in held)
            + ": it can replace the default once collections store that part"
        )
    return "it is lower on no held-out figure: it replaces the default"


def _same_weights(a: Recipe, b: Recipe, tolerance: float = 1e-4) -> bool:
    """Whether two recipes weigh every part alike (the default's weights are rounded)."""
    names = ("volume_bag", "boundary_bag", *PARTS, "power")
    return all(abs(getattr(a, name) - getattr(b, name)) <= tolerance for name in names)


def lower_figures(
    choice: Recipe, default: Recipe, held_out: dict[str, Parts], fresh: tuple
) -> list[str]:
    """The held-out figures where ``choice`` scores lower than ``default``, by name.

    The figures of [`ships`][bench_recipes.ships]: each held-out set's mAP and
    nearest-neighbour rate, and each robust row of the fresh draws (a row without queries
    is skipped), equal to within [`TIE_TOLERANCE`][bench_recipes.TIE_TOLERANCE].
    """
    lower = []
    for name, parts in held_out.items():
        pairs = zip(class_map(parts, choice), class_map(parts, default), strict=True)
        for figure, (new, old) in zip(("mAP", "NN"), pairs, strict=True):
            if not new >= old - TIE_TOLERANCE:
                lower.append(f"{name} {figure}")
    new, old = robust_rows(*fresh, choice), robust_rows(*fresh, default)
    return lower + [f"fresh {row}" for row in _lower_rows(new, old)]


def twin_gaps(robust: tuple[Parts, list[Query]], recipe: Recipe) -> list[str]:
    """How far each robust row's strongest transformations move a shape, against its twin.

    Markdown rows: per row at the strongest strength (the isometry row: every real
    pose), the median L1 of a query to its own null shape, and the median over null
    shapes of the L1 to the nearest other null.
    """
    parts, queries = robust
    nulls = np.array(_nulls(queries))
    distances = _l1(parts.vectors(recipe), nulls)
    own = {queries[i].label: k for k, i in enumerate(nulls)}
    between = distances[nulls].copy()
    np.fill_diagonal(between, np.inf)
    twin = float(np.median(between.min(axis=1)))
    strongest = max(STRENGTHS)
    lines = [
        f"Median L1 from a null shape to the nearest other null: {twin:.3f}.",
        "",
        f"| row | median L1 to its own null at strength {strongest} (isometry: every pose) "
        "| over the twin gap |",
        "|---|---:|---:|",
    ]
    for name, chosen in _row_queries(queries).items():
        if name != "isometry":  # a real pose's strength is only the order it was dealt in
            chosen = [i for i in chosen if queries[i].strength == strongest]
        if len(chosen) == 0:
            continue
        moved = float(np.median([distances[i, own[queries[i].label]] for i in chosen]))
        lines.append(f"| {name} | {moved:.3f} | {moved / twin:.2f} |")
    return lines


def _summed(distances: dict[str, np.ndarray], weights: dict[str, float]) -> np.ndarray:
    """The weighted sum of the parts' distance matrices (the parts of weight 0 left out)."""
    return sum(weight * distances[name] for name, weight in weights.items() if weight > 0)


def score_gap_error(first: GridPoint, second: GridPoint, seed: int = 0) -> float:
    """Bootstrap standard error of ``first.score − second.score``, in score points.

    The shapes of each selection set are resampled by class, and the queries of each
    robust row by the null shape they were made from (a class's shapes, or one shape's
    transformed copies, rank alike, so they are drawn together);
    [`BOOTSTRAP_ROUNDS`][bench_recipes.BOOTSTRAP_ROUNDS] draws, the same for both
    points (the gap of paired measurements).
    """
    rng = np.random.default_rng(seed)
    gaps = [
        _cluster_means(a - b, labels, rng)
        for a, b, labels in zip(
            [*first.precisions, *first.robust_precisions.values()],
            [*second.precisions, *second.robust_precisions.values()],
            first.clusters,
            strict=True,
        )
    ]
    sets = len(first.precisions)
    score_gaps = 100 * np.mean([*gaps[:sets], np.mean(gaps[sets:], axis=0)], axis=0)
    return float(np.std(score_gaps))


def _cluster_means(values: np.ndarray, labels: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Means of ``values``, shape (n,), over resampled label groups: shape (rounds,)."""
    _, group, counts = np.unique(labels, return_inverse=True, return_counts=True)
    sums = np.bincount(group, weights=values)
    draws = rng.integers(0, len(counts), size=(BOOTSTRAP_ROUNDS, len(counts)))
    return sums[draws].sum(axis=1) / counts[draws].sum(axis=1)


def eligible_points(
    points: list[GridPoint], default_rows: dict[str, float]
) -> tuple[list[GridPoint], str]:
    """The grid points the choice is made among, and the rule that admitted them.

    Those that meet every robust target on the selection draws
    ([`meets_robust_targets`][bench_recipes.meets_robust_targets]). When none does, those
    that meet the targets of [`ROBUST_TARGETS`][bench_recipes.ROBUST_TARGETS] and score
    no lower than the default on any robust row there: a choice may then raise a row
    short of its target, never trade one row for another.

    Parameters
    ----------
    points : list of GridPoint
        The grid, best score first.
    default_rows : dict of str to float
        The default's robust rows on the selection draws (mAP %; a NaN row is skipped).

    Returns
    -------
    eligible : list of GridPoint
        The admitted points, best score first (empty when none is).
    rule : str
        The rule that admitted them, as the report states it.
    """
    meeting = [point for point in points if meets_robust_targets(point.robust)]
    if meeting:
        return meeting, "meet every robust target"
    level = [
        point
        for point in points
        if all(point.robust[row] >= t - TIE_TOLERANCE for row, t in ROBUST_TARGETS.items())
        and not _lower_rows(point.robust, default_rows)
    ]
    targets = " and ".join(f"{row} ≥ {t:g}" for row, t in ROBUST_TARGETS.items())
    return level, f"meet {targets} and are no lower than the default on any robust row"


def _lower_rows(rows: dict[str, float], reference: dict[str, float]) -> list[str]:
    """The robust rows lower than the reference's; a row without a figure (NaN) where the
    reference has one counts as lower, one the reference lacks is skipped."""
    return [
        row
        for row, value in reference.items()
        if not np.isnan(value) and not rows[row] >= value - TIE_TOLERANCE
    ]


def choose_default(meeting: list[GridPoint]) -> tuple[GridPoint, list[tuple[GridPoint, float]]]:
    """The shortest vector among the points that meet the robust targets and score level.

    A point scores level with the best when its gap to it is at most the gap's
    bootstrap standard error: the selection data cannot tell them apart, and a shorter
    vector is less memory and a faster search for every stored shape.

    Parameters
    ----------
    meeting : list of GridPoint
        The points that meet every robust target, best score first (not empty).

    Returns
    -------
    chosen : GridPoint
        The shortest level point (the best score among equal lengths).
    level : list of (GridPoint, float)
        The level points, best score first, with their gap's standard error.
    """
    best = meeting[0]
    level = [(point, score_gap_error(best, point)) for point in meeting]
    level = [(point, error) for point, error in level if best.score - point.score <= error]
    chosen = min(level, key=lambda pair: (pair[0].recipe.dim(DEFAULT_WORDS), -pair[0].score))[0]
    return chosen, level


def level_table(level: list[tuple[GridPoint, float]]) -> list[str]:
    """Markdown rows of the points level with the best: dim, score, gap and its error."""
    best = level[0][0].score
    lines = [
        "| " + " | ".join(GRID) + " | dim | score | gap to the best | standard error |",
        "|" + "---:|" * (len(GRID) + 4),
    ]
    for point, error in level:
        cells = " | ".join(f"{v:g}" for v in point.values)
        lines.append(
            f"| {cells} | {point.recipe.dim(DEFAULT_WORDS)} | {point.score:.2f} "
            f"| {best - point.score:.2f} | {error:.2f} |"
        )
    return lines


def grid_table(points: list[GridPoint]) -> list[str]:
    """Markdown rows of grid points: score, weights, the selection's mAPs, robust rows."""
    lines = [
        "| score | " + " | ".join(GRID) + " | T+S classes | SHREC'07 half A | isometry "
        "| local scale | noise | mixed | rotation | robust mean |",
        "|---:|" + "---:|" * (len(GRID) + 8),
    ]
    for point in points:
        cells = " | ".join(f"{v:g}" for v in point.values)
        rows = point.robust
        lines.append(
            f"| {point.score:.2f} | {cells} | {point.maps[0]:.1f} | {point.maps[1]:.1f} "
            f"| {rows['isometry']:.2f} | {rows['local scale']:.2f} | {rows['noise']:.2f} "
            f"| {rows['mixed']:.2f} | {rows['rotation']:.2f} "
            f"| {np.mean(list(rows.values())):.2f} |"
        )
    return lines


def choose_rigid(
    chosen: Recipe, selection: dict, robust: tuple[Parts, list[Query]]
) -> tuple[Recipe, list[str]]:
    """The weight of the shell harmonics on top of ``chosen`` that rigid objects score best.

    Returns the recipe and a table of every weight tried: the rigid score (SHREC'07
    selection half and the robust rows but isometry), the default's score, and the rows.
    """
    scale = _median_l1(selection["tosca + sumner classes"])
    rows = []
    for value in (0.0, *RIGID_GRID):
        recipe = replace(chosen, harmonics=value * scale["volume_bag"] / scale["harmonics"])
        maps = [class_map(parts, recipe)[0] for parts in selection.values()]
        rows_robust = robust_rows(*robust, recipe)
        rigid_rows = [v for name, v in rows_robust.items() if name != "isometry"]
        rigid = float(np.mean([maps[1], np.mean(rigid_rows)]))
        score = float(np.mean([*maps, np.mean(list(rows_robust.values()))]))
        rows.append((rigid, value, recipe, score, maps, rows_robust["isometry"], rigid_rows))
    lines = [
        "| harmonics | rigid score | score | T+S classes | SHREC'07 half A | isometry "
        "| other robust rows |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for rigid, value, _, score, maps, isometry, rigid_rows in rows:
        lines.append(
            f"| {value:g} | {rigid:.2f} | {score:.2f} | {maps[0]:.1f} | {maps[1]:.1f} "
            f"| {isometry:.2f} | {np.mean(rigid_rows):.2f} |"
        )
    best = max(rows, key=lambda row: row[0])[2]
    return replace(best, name="grid's rigid"), lines


def variants(
    chosen: Recipe, targeted: tuple[Recipe, Recipe] | None, rigid: Recipe
) -> dict[str, Recipe]:
    """The recipes compared: the paper's bag, each step of the recipes, this run's choices.

    ``targeted`` holds the best score among the eligible points
    ([`eligible_points`][bench_recipes.eligible_points]) and the choice among those level
    with it (None when no grid point is eligible).
    """
    surface = get_recipe("combined_surface")
    steps = {
        "bag (the paper's, power 1)": get_recipe("bag"),
        "√bag": Recipe("v", power=0.5),
        "√bag + √boundary": Recipe("v", boundary_bag=surface.boundary_bag, power=0.5),
        "+ ShapeDNA": replace(surface, d2=0.0, d1=0.0, surface_bag=0.0),
        "+ ShapeDNA + D2": replace(surface, d1=0.0, surface_bag=0.0),
        "+ ShapeDNA + D2 + D1 (combined)": get_recipe("combined"),
        "+ surface bag (combined_surface)": surface,
        "+ shell harmonics (combined_rigid)": get_recipe("combined_rigid"),
        "combined_robust (the default before)": get_recipe("combined_robust"),
        f"default ({DEFAULT_RECIPE})": get_recipe(DEFAULT_RECIPE),
        "combined_spatial (for classes)": get_recipe("combined_spatial"),
        "grid's best score (this run)": chosen,
    }
    if targeted is not None:
        steps["grid's best score among the eligible points (this run)"] = targeted[0]
        steps["grid's choice: the shortest level with it (this run)"] = targeted[1]
    steps["grid's rigid best (this run)"] = rigid
    return steps


COSTED = (
    "combined",
    "combined_surface",
    "combined_rigid",
    "combined_robust",
    "combined_inout",
    "combined_spatial",
    "combined_inout_spatial",
)
"""Recipes the cost table times, besides every part (what every ingest computes)."""

EVERY_PART = "every part"
"""The cost table's step that computes every stored part an ingest computes whatever the
recipe: all of [`GLOBAL_PARTS`][vhks.recipe.GLOBAL_PARTS] but the spatial bag, which only a
recipe weighing it computes (timed as ``combined_spatial``)."""

INGEST_PARTS = tuple(name for name in GLOBAL_PARTS if name != "spatial_bag")
"""The parts of [`EVERY_PART`][bench_recipes.EVERY_PART]."""

EVERY_PART_SPATIAL = "every part and the spatial bag"
"""The cost table's step of an ingest for a recipe that weighs the spatial bag (the default
among them): every part of [`GLOBAL_PARTS`][vhks.recipe.GLOBAL_PARTS]."""

STEPS = {
    **{recipe: None for recipe in COSTED},
    EVERY_PART: INGEST_PARTS,
    EVERY_PART_SPATIAL: tuple(GLOBAL_PARTS),
}
"""The steps timed after describe: each recipe's parts (None), or the parts named."""


def recipe_cost(paths: list[Path]) -> str:
    """Seconds per shape of describing, and of what follows it under each recipe.

    ``bag``: the volume bag and sample. ``combined``: both bags from one soft
    assignment, both samples, D2, D1 and ShapeDNA's logs. ``combined_surface``: and
    the surface bag. ``combined_rigid``: and the shell harmonics. ``combined_robust`` and
    ``combined_inout``: their parts, with both bags and samples as every ingest keeps
    them; ``combined_spatial`` and ``combined_inout_spatial`` the same with the spatial
    bag. ``every part``, as an ingest computes it for any recipe but a spatial one: both
    bags and samples and the parts of [`INGEST_PARTS`][bench_recipes.INGEST_PARTS]; ``every
    part and the spatial bag``, as it computes them for a spatial recipe, the default
    among them. One process, in turn.
    """
    from vhks.bof import sample_descriptors
    from vhks.describe import describe
    from vhks.mesh import load_mesh
    from vhks.recipe import global_parts

    words = Vocabulary.default()
    arpack = DescribeConfig(solver="cholmod")
    seconds: dict[str, list[float]] = {
        "describe": [],
        "describe, ARPACK (`solver='cholmod'`)": [],
        "bag: after it": [],
        **{f"{step}: after it": [] for step in STEPS},
    }
    for path in paths:
        mesh = load_mesh(path)
        clock = time.perf_counter()
        description = describe(mesh, keep_eigenvectors=True)
        seconds["describe"].append(time.perf_counter() - clock)
        clock = time.perf_counter()
        describe(mesh, arpack)
        seconds["describe, ARPACK (`solver='cholmod'`)"].append(time.perf_counter() - clock)
        descriptors, volume = description.descriptor, description.weights
        clock = time.perf_counter()
        words.encode(descriptors, volume)
        sample_descriptors(descriptors, volume, 2048)
        seconds["bag: after it"].append(time.perf_counter() - clock)
        for recipe, parts in STEPS.items():
            names = parts if parts is not None else get_recipe(recipe).global_parts
            clock = time.perf_counter()
            boundary = bag_weights(volume, "boundary")
            words.encode_weighted(descriptors, [volume, boundary])
            sample_descriptors(descriptors, volume, 2048)
            sample_descriptors(descriptors, boundary, 2048)
            global_parts(mesh, description, tuple(names))
            seconds[f"{recipe}: after it"].append(time.perf_counter() - clock)
    lines = ["| step | median s | max s |", "|---|---:|---:|"]
    for step, values in seconds.items():
        lines.append(f"| {step} | {np.median(values):.3f} | {np.max(values):.3f} |")
    median = {step: float(np.median(values)) for step, values in seconds.items()}
    bag_path = median["describe"] + median["bag: after it"]
    for recipe, parts in STEPS.items():
        extra = median[f"{recipe}: after it"] - median["bag: after it"]
        name = recipe.capitalize() if parts is not None else f"`{recipe}`"
        lines.append(
            f"\n{name} adds {extra:.3f} s per shape: {100 * extra / bag_path:.1f} % of the "
            "`bag` path."
        )
    before = median["describe, ARPACK (`solver='cholmod'`)"] + median["bag: after it"]
    spatial = "spatial_bag" in get_recipe(DEFAULT_RECIPE).global_parts
    step = EVERY_PART_SPATIAL if spatial else EVERY_PART
    now = median["describe"] + median[f"{step}: after it"]
    lines.append(
        f"An ingest's description under the default recipe (`{DEFAULT_RECIPE}`) then costs "
        f"{now:.3f} s (describe, {step}) against {before:.3f} s for ARPACK's describe and "
        f"`bag`, the path before the Lanczos solver and the recipes: {now / before:.2f}×."
    )
    return "\n".join(lines)


def _cost_only(data: Path, args: argparse.Namespace, argv: list[str] | None) -> int:
    timed = _timed_shapes(data, args.cost_shapes)
    if not timed:
        print(f"(tosca_5k missing under {data}: skipped)")
        return 0
    path = args.report
    if path == str(default_report_path("recipes")):
        path = str(default_report_path("recipe-cost"))
    report = Report("Ingestion cost per shape by recipe and solver", path, script_argv(argv))
    report.add(
        f"{len(timed)} TOSCA-5k meshes, one process, one BLAS thread, each step in turn.\n\n"
        + recipe_cost(timed)
    )
    report.publish()
    return 0


def _timed_shapes(data: Path, count: int) -> list[Path]:
    """The TOSCA-5k meshes the cost table times."""
    return sorted((data / "tosca_5k").glob("*/*.ply"))[:count]


def _cell(figures: tuple[float, float]) -> str:
    return f"{figures[0]:.1f} / {figures[1]:.1f}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--out", default="benchmarks/results/retrieval")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--cost-shapes", type=int, default=20, help="TOSCA-5k meshes timed for the cost table"
    )
    parser.add_argument(
        "--cost-only",
        action="store_true",
        help="only the cost table, reported to docs/results/recipe-cost.md unless --report",
    )
    add_report_option(parser, "recipes")
    args = parser.parse_args(argv)
    data, cache = Path(args.data), Path(args.out) / "cache"
    limit_threads()  # the cost table times one BLAS thread, as a service worker runs
    if args.cost_only:
        return _cost_only(data, args, argv)
    shrec, soups = data / "shrec07_watertight", data / "psb_soups"
    robust_queries = collect_queries(data)
    if not robust_queries or not shrec.is_dir() or not soups.is_dir():
        print(f"(TOSCA/Sumner, shrec07_watertight or psb_soups missing under {data}: skipped)")
        return 0
    report = Report("Descriptor recipes", args.report, script_argv(argv))
    start = time.perf_counter()
    classes = _parts(_class_queries(data), cache, args.workers)
    shrec_parts = _parts(class_shapes(shrec), cache, args.workers)
    half_a, half_b = _halves(shrec_parts.labels)
    soups_parts = _parts(class_shapes(soups), cache, args.workers)
    robust = _draws(robust_queries, cache, args.workers, SELECTION_SEEDS)
    selection = {
        "tosca + sumner classes": classes,
        "shrec07 half A": shrec_parts.subset(half_a),
    }
    points = grid(selection, robust)
    chosen = replace(points[0].recipe, name="grid's best")
    meeting = [point for point in points if meets_robust_targets(point.robust)]
    default = get_recipe(DEFAULT_RECIPE)
    eligible, rule = eligible_points(points, robust_rows(*robust, default))
    targeted, level = None, []
    if eligible:
        point, level = choose_default(eligible)
        targeted = (
            replace(eligible[0].recipe, name="grid's best eligible"),
            replace(point.recipe, name="grid's choice"),
        )
    report.add(
        f"Selection: {len(classes.labels)} TOSCA + Sumner shapes in "
        f"{len(set(classes.labels))} classes, {len(robust[1]) - len(_nulls(robust[1]))} "
        f"robust-suite queries of {len(_nulls(robust[1]))} null shapes "
        f"(draws {', '.join(map(str, SELECTION_SEEDS))} pooled), "
        f"{len(half_a)} SHREC'07 shapes (half A). Held out: {len(half_b)} SHREC'07 shapes "
        f"(half B) and {len(soups_parts.labels)} psb_soups models. Shipped words; "
        f"descriptor cache `{cache}`; {len(points)} grid points; "
        f"{time.perf_counter() - start:.0f} s."
    )
    report.add(
        "## Grid on the selection data (top 10 of the score)\n\n"
        + "\n".join(grid_table(points[:10]))
    )
    targets = ", ".join(f"{name} ≥ {value:g}" for name, value in ROBUST_TARGETS.items())
    report.add(
        f"## Grid points meeting every robust target ({targets}, every other row ≥ "
        f"{OTHER_ROW_TARGET:g}; top 10 of the score)\n\n"
        f"{len(meeting)} of {len(points)} points meet them.\n\n"
        + "\n".join(grid_table(meeting[:10]))
    )
    if not meeting:
        report.add(
            f"## Grid points the choice is made among (top 10 of the score)\n\n"
            f"No point meets every target: the choice is made among the {len(eligible)} "
            f"points that {rule} on the selection draws.\n\n" + "\n".join(grid_table(eligible[:10]))
        )
    if level:
        report.add(
            "## Level with the best of them (score gap ≤ its bootstrap standard error)\n\n"
            + "\n".join(level_table(level))
            + "\n\nThe grid's choice is the shortest vector of these (the highest score "
            "among equal lengths). It replaces the default only under the shipping rule "
            "below, and never while it holds a candidate part."
        )
    picks = {
        "best score": chosen,
        **({"choice": targeted[1]} if targeted is not None else {}),
    }
    for label, recipe in picks.items():
        weights = {n: round(getattr(recipe, n), 5) for n in GRID}
        report.add(f"Grid's {label}, weights against the volume bag's 1: {weights}.")
    rigid, rigid_lines = choose_rigid(get_recipe("combined_surface"), selection, robust)
    report.add(
        "## Shell harmonics on top of `combined_surface` (`combined_rigid`)\n\n"
        + "\n".join(rigid_lines)
        + f"\n\nBest rigid score: harmonics weight {rigid.harmonics:.4f} against the volume "
        "bag's 1."
    )
    sets = {
        "T+S classes": classes,
        "SHREC'07 A": shrec_parts.subset(half_a),
        "SHREC'07 B (held out)": shrec_parts.subset(half_b),
        "SHREC'07 all": shrec_parts,
        "psb_soups (held out)": soups_parts,
    }
    lines = [
        "| recipe | dim | " + " | ".join(f"{s} mAP / NN" for s in sets) + " |",
        "|---|---:|" + "---:|" * len(sets),
    ]
    robust_lines, fresh_lines = [], []
    fresh = _draws(robust_queries, cache, args.workers, FRESH_SEEDS)
    for name, recipe in variants(chosen, targeted, rigid).items():
        cells = " | ".join(
            "{:.1f} / {:.1f}".format(*class_map(parts, recipe)) for parts in sets.values()
        )
        lines.append(f"| {name} | {recipe.dim(DEFAULT_WORDS)} | {cells} |")
        row = robust_rows(*robust, recipe)
        if not robust_lines:
            robust_lines = ["| recipe | " + " | ".join(row) + " |", "|---|" + "---:|" * len(row)]
        robust_lines.append(f"| {name} | " + " | ".join(f"{v:.2f}" for v in row.values()) + " |")
        row = robust_rows(*fresh, recipe)
        fresh_lines.append(f"| {name} | " + " | ".join(f"{v:.2f}" for v in row.values()) + " |")
    baselines = {
        "D2 (Osada et al.)": "d2",
        "log ShapeDNA": "shapedna",
        "surface bag": "surface",
        "shell harmonics (Kazhdan et al.)": "harmonics",
        "thickness": "thickness",
        "shell harmonics, 12 degrees": "harmonics_fine",
        "inside/outside D2 (Ip et al.)": "d2_inout",
        "spatial bag (ShapeGoogle SS-BoF)": "spatial",
    }
    for name, field in baselines.items():
        cells = " | ".join(
            "{:.1f} / {:.1f}".format(*leave_one_out(getattr(p, field), p.labels))
            for p in sets.values()
        )
        lines.append(f"| {name}, alone | {getattr(classes, field).shape[1]} | {cells} |")
    report.add("## Class retrieval, leave-one-out\n\n" + "\n".join(lines))
    if targeted is not None:
        held_out = {"SHREC'07 B": sets["SHREC'07 B (held out)"], "psb_soups": soups_parts}
        report.add(
            f"Shipping rule: the grid's choice replaces the default (`{DEFAULT_RECIPE}`) only "
            "if it scores no lower on every held-out set (mAP and nearest neighbour) and "
            "every robust row of the fresh draws, and holds no candidate part. This run's "
            f"choice: {verdict_text(targeted[1], default, held_out, fresh)}."
        )
    report.add(
        f"## Robust suite, mAP % at strength ≤ 5 (draws {', '.join(map(str, SELECTION_SEEDS))}"
        " pooled, the selection's)\n\n" + "\n".join(robust_lines)
    )
    report.add(
        f"## Robust suite on fresh draws of the transformations (draws "
        f"{', '.join(map(str, FRESH_SEEDS))} pooled), "
        "mAP % at strength ≤ 5\n\n"
        "The same shapes and strengths, each transformation drawn again: no weight was "
        "chosen on these queries (the isometry row, real poses, is the selection's).\n\n"
        + "\n".join([*robust_lines[:2], *fresh_lines])
    )
    report.add(
        "## What reweighting can reach on the selection draws (every grid point)\n\n"
        "The same table on the draws the choice was made on: how far the grid's weights "
        "are from the targets on the data they were chosen on.\n\n"
        + "\n".join(reach_table([point.robust for point in points], "the selection draws"))
    )
    report.add(
        "## What reweighting can reach on the fresh draws (every grid point)\n\n"
        "Measured after the choice, which they took no part in: a ceiling of the grid's "
        "weights on data the choice did not see.\n\n" + "\n".join(held_out_ceiling(points, fresh))
    )
    report.add(
        f"## How far the transformations move a shape (`{DEFAULT_RECIPE}`, selection draws)\n\n"
        + "\n".join(twin_gaps(robust, get_recipe(DEFAULT_RECIPE)))
    )
    report.add(
        "## Robust queries at strength ≤ 5 that rank another shape first\n\n"
        + "\n".join(
            misses_line(name, top_misses(*robust, get_recipe(name)))
            for name in ("combined_surface", "combined_robust", DEFAULT_RECIPE)
        )
    )
    timed = _timed_shapes(data, args.cost_shapes)
    if timed:
        report.add(
            f"## Cost per shape ({len(timed)} TOSCA-5k meshes, one process)\n\n"
            + recipe_cost(timed)
        )
    report.publish()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
