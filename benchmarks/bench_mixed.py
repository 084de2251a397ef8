"""Where the robust suite's mixed row fails, and what was tried against it.

Run ``python benchmarks/bench_mixed.py [--data DIR] [--out DIR] [--k-max K]``. It reads (or
fills) the descriptor cache of [`bench_recipes`][bench_recipes] under ``OUT/cache`` and
reports, for the default recipe, ``combined_inout`` (the default before, and the fallback
of other descriptor settings) and ``combined_spatial``:

- the mixed row (mAP % at strength ≤ 5) of each of the nine draws, 0–6 (the recipes'
  selection) and 7–8 (held out), and over all of them;
- the default's misses: the query, its three transformations
  ([`mixed_draw`][vhks.evaluation.transformations.mixed_draw]) and the shape ranked first;
  how often each transformation is in a missed query;
- each part alone among TOSCA's three people (David, Michael, Victoria), where most misses
  are: how often a person's mixed query ranks its own null shape first of the three;
- variants of the default (a heavier inside/outside D2, a smaller power, the thickness):
  the mixed row on the selection and fresh draws, isometry, SHREC'07;
- the finer shell harmonics (12 degrees, the candidate part ``harmonics_fine``) in place
  of the default's 8: a grid over the default's parts with them, ShapeDNA and the spatial
  bag ([`FINE_GRID`][bench_mixed.FINE_GRID]) scored on the recipes' selection data as the
  recipes benchmark scores its grid, the best rows its points reach on the selection and
  fresh draws, and per weight of the spatial bag the point with the best selection mixed
  row among those meeting the isometry and local-scale targets there (ties broken by the
  score), on every set;
- a weight per coordinate of the default vector, learned from the queries of the
  selection draws ([`learned_weights`][learned_weights]): the robust rows with the weights
  fitted on every shape, with each shape's queries ranked by weights fitted without it, and
  with weights fitted on SHREC'07's half A under the mixed transformations;
- with ``--k-max K``, the null shapes and mixed queries described again with ``k_max = K``
  (cache ``OUT/cache-kK``): the default's mixed row over the nine draws at K and at the
  shipped cap, and how many queries stop at the shipped cap.

Asserts nothing.
"""

from __future__ import annotations

import argparse
import os
from collections import Counter
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import bench_recipes as br
import numpy as np
from learned_weights import TRAINING_SEEDS, learned_weights_table, transformed_shapes

from vhks import load_mesh
from vhks.describe import DescribeConfig
from vhks.evaluation.benchmark import (
    CELLS,
    Query,
    class_shapes,
    collect_queries,
    method_features,
)
from vhks.evaluation.report import Report, add_report_option, script_argv
from vhks.evaluation.transformations import TRANSFORMATIONS, mixed_draw
from vhks.recipe import DEFAULT_RECIPE, FALLBACK_RECIPE, Recipe, get_recipe
from vhks.threads import limit_threads

SEEDS = (*br.SELECTION_SEEDS, *br.FRESH_SEEDS)
"""The draws of the transformations measured: the recipes' selection, then its fresh ones."""

PEOPLE = ("tosca_5k/david", "tosca_5k/michael", "tosca_5k/victoria")
"""The near twins behind most misses."""

VARIANTS: dict[str, Callable[[Recipe], dict]] = {
    "inside/outside D2 × 2": lambda recipe: {"d2_inout": 2 * recipe.d2_inout},
    "inside/outside D2 × 4": lambda recipe: {"d2_inout": 4 * recipe.d2_inout},
    "inside/outside D2 × 6": lambda recipe: {"d2_inout": 6 * recipe.d2_inout},
    "power 0.4": lambda recipe: {"power": 0.4},
    "power ⅓": lambda recipe: {"power": 1 / 3},
    "thickness 0.25": lambda recipe: {"thickness": 0.25},
    "thickness 1": lambda recipe: {"thickness": 1.0},
}
"""Changes to the default recipe measured, from its weights (the thickness is a candidate
part it does not hold)."""


def mixed_ranks(
    nulls: np.ndarray, queries: np.ndarray, own: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Rank of each query's own null by L1, and the null ranked first.

    Parameters
    ----------
    nulls : np.ndarray, shape (n_nulls, dim)
    queries : np.ndarray, shape (n, dim)
    own : np.ndarray, shape (n,)
        Row of each query's own null in ``nulls``.

    Returns
    -------
    rank : np.ndarray, shape (n,)
        How many nulls lie strictly nearer than the own one (0: found first).
    first : np.ndarray, shape (n,)
        Row of the nearest null.
    """
    distances = np.abs(queries[:, None, :].astype(np.float64) - nulls[None]).sum(axis=2)
    mine = distances[np.arange(len(queries)), own]
    return (distances < mine[:, None]).sum(axis=1), distances.argmin(axis=1)


def _row_map(ranks: np.ndarray) -> float:
    """mAP % of a row with one relevant shape per query: the mean of 1 / (rank + 1)."""
    return 100 * float(np.mean(1 / (ranks + 1)))


def per_draw_table(
    null_parts: br.Parts, drawn: list[br.Parts], own: np.ndarray, recipes: list[Recipe]
) -> list[str]:
    """Markdown rows: each recipe's mixed row per draw, then pooled."""
    head = " | ".join(f"draw {s}" for s in SEEDS)
    lines = [
        f"| recipe | {head} | 0–6 | 7–8 | all nine | misses |",
        "|---|" + "---:|" * (len(SEEDS) + 4),
    ]
    for recipe in recipes:
        nulls = null_parts.vectors(recipe)
        ranks = [mixed_ranks(nulls, parts.vectors(recipe), own)[0] for parts in drawn]
        cells = " | ".join(f"{_row_map(r):.1f}" for r in ranks)
        selection, fresh = len(br.SELECTION_SEEDS), len(SEEDS)
        lines.append(
            f"| `{recipe.name}` | {cells} | {_row_map(np.concatenate(ranks[:selection])):.2f} "
            f"| {_row_map(np.concatenate(ranks[selection:fresh])):.2f} "
            f"| {_row_map(np.concatenate(ranks)):.2f} | {sum(int((r > 0).sum()) for r in ranks)} |"
        )
    return lines


def misses(
    null_parts: br.Parts,
    drawn: list[br.Parts],
    queries: list[Query],
    own: np.ndarray,
    null_labels: list[str],
    recipe: Recipe,
) -> tuple[list[str], str]:
    """The recipe's missed mixed queries as markdown rows, and how often each
    transformation is in a missed query against in any query (``own``: each query's null
    row, as in [`mixed_ranks`][bench_mixed.mixed_ranks])."""
    meshes = {q.path: load_mesh(q.path) for q in queries}
    lines = [
        "| draw | query | strength | its transformations | ranked first |",
        "|---:|---|---:|---|---|",
    ]
    missed, drawn_names = Counter(), Counter()
    nulls = null_parts.vectors(recipe)
    for seed, parts in zip(SEEDS, drawn, strict=True):
        ranks, first = mixed_ranks(nulls, parts.vectors(recipe), own)
        for query, rank, nearest in zip(queries, ranks, first, strict=True):
            names = mixed_draw(meshes[query.path], query.strength, seed)
            drawn_names.update(names)
            if rank > 0:
                missed.update(names)
                lines.append(
                    f"| {seed} | {query.label} | {query.strength} | {', '.join(names)} "
                    f"| {null_labels[nearest]} |"
                )
    shares = ", ".join(
        f"{name} {missed[name]} of {drawn_names[name]}"
        for name in TRANSFORMATIONS
        if name in drawn_names
    )
    return lines, shares


def people_alone(
    null_parts: br.Parts, drawn: list[br.Parts], own: np.ndarray, null_labels: list[str]
) -> list[str]:
    """Markdown rows: per part alone, the people's mixed queries ranked first among them."""
    people = np.array([null_labels.index(label) for label in PEOPLE])
    theirs = np.isin(own, people)
    lines = [
        f"{int(theirs.sum()) * len(drawn)} mixed queries of the three people over "
        f"{len(drawn)} draws.",
        "",
        "| part (as a recipe of power ½ enters it) | own null first of the three, % "
        "| median L1 to it over that to the nearer other |",
        "|---|---:|---:|",
    ]
    null_vectors = br._entered(null_parts)
    for name, nulls in null_vectors.items():
        if name == "thickness":
            continue
        queries = np.concatenate([br._entered(parts)[name] for parts in drawn])
        targets = np.tile(own, len(drawn))
        chosen = np.tile(theirs, len(drawn))
        distances = np.abs(queries[chosen][:, None, :] - nulls[people][None]).sum(axis=2)
        mine = distances[people[None] == targets[chosen][:, None]]
        others = np.where(people[None] == targets[chosen][:, None], np.inf, distances).min(axis=1)
        lines.append(
            f"| {name} | {100 * float(np.mean(mine < others)):.1f} "
            f"| {float(np.median(mine / others)):.3f} |"
        )
    return lines


FINE_GRID = {
    "boundary_bag": (0.375, 0.5, 0.625),
    "shapedna": (0.0, 0.03),
    "surface_bag": (1.75, 2.0, 2.25, 2.5),
    "harmonics_fine": (1.5, 1.75, 2.0, 2.25, 2.5),
    "d2_inout": (0.2, 0.3, 0.4, 0.5, 0.6),
    "spatial_bag": (0.0, 0.25, 0.5),
}
"""Weights tried with the 12-degree shell harmonics, in the recipes grid's median-L1 units
(the 8-degree harmonics, D2 and D1 weigh 0): around the default's point (boundary ½,
surface 2, harmonics 2, inside/outside D2 0.15), the inside/outside D2 heavier, as a pilot
on the same data had the finer harmonics keep isometry with it."""


def finer_harmonics(
    selection: dict[str, br.Parts],
    robust: tuple,
    fresh: tuple,
    held_out: dict[str, br.Parts],
    default: Recipe,
) -> list[str]:
    """Markdown lines: what the recipes grid reaches with the 12-degree harmonics.

    Parameters
    ----------
    selection : dict of str to Parts
        The recipes' selection sets (TOSCA + Sumner classes first, SHREC'07 half A).
    robust, fresh : (Parts, list of Query)
        The selection draws and the fresh draws of the robust suite.
    held_out : dict of str to Parts
        The held-out sets (SHREC'07 half B, psb_soups).
    default : Recipe
        The recipe compared with.
    """
    points = br.grid(selection, robust, FINE_GRID)
    lines = [f"{len(points)} grid points.", ""]
    lines += br.reach_table([point.robust for point in points], "the selection draws")
    lines += ["", *br.held_out_ceiling(points, fresh)]
    targets = br.ROBUST_TARGETS
    keeping = [
        p for p in points if all(p.robust[r] >= t - br.TIE_TOLERANCE for r, t in targets.items())
    ]
    picks = {f"`{default.name}`": default}
    column = list(FINE_GRID).index("spatial_bag")
    for spatial in FINE_GRID["spatial_bag"]:
        same = [p for p in keeping if p.values[column] == spatial]
        if same:
            best = max(same, key=lambda p: (p.robust["mixed"], p.score))
            picks[", ".join(f"{v:g}" for v in best.values)] = best.recipe
    lines += [
        "",
        "Per spatial-bag weight, the point with the best selection mixed row among those "
        "with "
        + " and ".join(f"{row} ≥ {target:g}" for row, target in targets.items())
        + " there, ties broken by the score (weights in the order "
        + ", ".join(FINE_GRID)
        + "):",
        "",
        "| recipe | dim | selection: isometry / local scale / mixed / lowest other "
        "| fresh: isometry / local scale / mixed / lowest other | fresh targets met "
        "| T+S classes | SHREC'07 A | SHREC'07 B | psb_soups | lower than the default on |",
        "|---|---:|---|---|---|---|---|---|---|---|",
    ]
    sets = {**selection, **held_out}
    for name, recipe in picks.items():
        cells = [_rows_cell(br.robust_rows(*draws, recipe)) for draws in (robust, fresh)]
        maps = " | ".join("{:.1f} / {:.1f}".format(*br.class_map(p, recipe)) for p in sets.values())
        lower = br.lower_figures(recipe, default, held_out, fresh)
        met = br.meets_robust_targets(br.robust_rows(*fresh, recipe))
        lines.append(
            f"| {name} | {recipe.dim(br.DEFAULT_WORDS)} | {cells[0]} | {cells[1]} "
            f"| {'yes' if met else 'no'} | {maps} | {', '.join(lower) or 'nothing'} |"
        )
    return lines


def _rows_cell(rows: dict[str, float]) -> str:
    """Isometry, local scale, mixed and the lowest other robust row, as one table cell."""
    named = ("isometry", "local scale", "mixed")
    others = np.nanmin([v for name, v in rows.items() if name not in named])
    return " / ".join(f"{v:.2f}" for v in (*(rows[name] for name in named), others))


def variants_table(default: Recipe, selection: tuple, fresh: tuple, shrec: br.Parts) -> list[str]:
    """Markdown rows: the default and its variants on the robust rows and SHREC'07."""
    lines = [
        "| recipe | mixed, draws 0–6 | mixed, draws 7–8 | isometry | local scale "
        "| SHREC'07 mAP / NN |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    recipes = {f"`{default.name}`": default}
    recipes |= {name: replace(default, **change(default)) for name, change in VARIANTS.items()}
    for name, recipe in recipes.items():
        chosen, held_out = br.robust_rows(*selection, recipe), br.robust_rows(*fresh, recipe)
        classes = br.class_map(shrec, recipe)
        lines.append(
            f"| {name} | {chosen['mixed']:.2f} | {held_out['mixed']:.2f} "
            f"| {chosen['isometry']:.2f} | {chosen['local scale']:.2f} "
            f"| {classes[0]:.1f} / {classes[1]:.1f} |"
        )
    return lines


def more_eigenpairs(
    queries: list[Query], nulls: list[Query], cache: Path, k_max: int, workers: int
) -> list[str]:
    """Markdown lines: the default's nine-draw mixed row with ``k_max`` and the shipped cap."""
    shipped = DescribeConfig().k_max
    recipe = get_recipe(DEFAULT_RECIPE)
    labels = [q.label for q in nulls]
    own = np.array([labels.index(q.label) for q in queries])
    lines = [
        "| eigenpair cap | mixed, all nine draws | queries at the shipped cap |",
        "|---:|---:|---:|",
    ]
    for k, folder in ((shipped, cache), (k_max, cache.with_name(f"cache-k{k_max}"))):
        config = DescribeConfig(k_max=k)
        ranks, capped = [], 0
        null_features = _capped_features(nulls, folder, cache, 0, config, workers)
        null_vectors = br.parts_of(null_features, nulls).vectors(recipe)
        for seed in SEEDS:
            features = _capped_features(queries, folder, cache, seed, config, workers)
            capped += sum(int(f["eigenpairs"]) >= shipped for f in features)
            vectors = br.parts_of(features, queries).vectors(recipe)
            ranks.append(mixed_ranks(null_vectors, vectors, own)[0])
        lines.append(f"| {k} | {_row_map(np.concatenate(ranks)):.2f} | {capped} |")
    return lines


def _capped_features(
    queries: list[Query], folder: Path, cache: Path, seed: int, config: DescribeConfig, workers: int
) -> list[dict]:
    """The ``combined`` features at a cap from ``folder``, with the cell parts of ``cache``
    (the cells do not depend on the eigenpairs)."""
    features = method_features("combined", queries, folder, seed, config, workers=workers)
    return br.with_cells(features, method_features(CELLS, queries, cache, seed, workers=workers))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--out", default="benchmarks/results/retrieval")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--k-max", type=int, default=0, help="also describe at this eigenpair cap")
    add_report_option(parser, "mixed")
    args = parser.parse_args(argv)
    data, cache = Path(args.data), Path(args.out) / "cache"
    limit_threads()
    everything = collect_queries(data)
    shrec_folder, soups_folder = data / "shrec07_watertight", data / "psb_soups"
    if not everything or not shrec_folder.is_dir() or not soups_folder.is_dir():
        print(f"(TOSCA/Sumner, shrec07_watertight or psb_soups missing under {data}: skipped)")
        return 0
    report = Report("Where the mixed row fails", args.report, script_argv(argv))
    nulls = [q for q in everything if q.transformation == "null"]
    queries = [q for q in everything if q.transformation == "mixed"]
    labels = [q.label for q in nulls]
    own = np.array([labels.index(q.label) for q in queries])
    null_parts = br._parts(nulls, cache, args.workers)
    drawn = [br._parts(queries, cache, args.workers, seed) for seed in SEEDS]
    default = get_recipe(DEFAULT_RECIPE)
    report.add(
        f"{len(queries)} mixed queries of {len(nulls)} null shapes per draw, draws "
        f"{', '.join(map(str, SEEDS))}; each query draws its own three transformations. "
        f"Descriptor cache `{cache}`.\n\n"
        "## The mixed row per draw, mAP % at strength ≤ 5\n\n"
        + "\n".join(
            per_draw_table(
                null_parts,
                drawn,
                own,
                [default, get_recipe(FALLBACK_RECIPE), get_recipe("combined_spatial")],
            )
        )
    )
    rows, shares = misses(null_parts, drawn, queries, own, labels, default)
    report.add(
        f"## The default's misses over the nine draws\n\n{len(rows) - 2} queries rank another "
        "shape first.\n\n" + "\n".join(rows) + "\n\nA transformation in a missed query, "
        f"against in any mixed query: {shares}."
    )
    report.add(
        "## Each part alone among the three people\n\n"
        + "\n".join(people_alone(null_parts, drawn, own, labels))
    )
    selection_draws = br._draws(everything, cache, args.workers, br.SELECTION_SEEDS)
    fresh = br._draws(everything, cache, args.workers, br.FRESH_SEEDS)
    shrec_shapes = class_shapes(shrec_folder)
    shrec = br._parts(shrec_shapes, cache, args.workers)
    report.add(
        "## Variants of the default\n\nRobust rows of draws 0–6 but the held-out mixed one; "
        "SHREC'07 as a whole.\n\n"
        + "\n".join(variants_table(default, selection_draws, fresh, shrec))
    )
    classes = br._parts(br._class_queries(data), cache, args.workers)
    soups = br._parts(class_shapes(soups_folder), cache, args.workers)
    half_a, half_b = br._halves(shrec.labels)
    report.add(
        "## Finer shell harmonics\n\n"
        "The default's parts with the shell harmonics at 12 degrees in place of 8, ShapeDNA "
        "and the spatial bag, reweighted by a grid scored on the recipes' selection data "
        "(TOSCA + Sumner classes, SHREC'07 half A, draws 0–6), as the recipes benchmark "
        "scores its own.\n\n"
        + "\n".join(
            finer_harmonics(
                {"tosca + sumner classes": classes, "shrec07 half A": shrec.subset(half_a)},
                selection_draws,
                fresh,
                {"SHREC'07 B": shrec.subset(half_b), "psb_soups": soups},
                default,
            )
        )
    )
    other = transformed_shapes([shrec_shapes[i] for i in half_a], cache, args.workers)
    report.add(
        "## A weight per coordinate, learned\n\n"
        "The default's vector with a weight per coordinate (still one vector compared by "
        "L1), fitted on triplets (a query, its own null, another null): of the selection "
        "draws' queries once on every shape, and once per shape without its queries and "
        "null, that shape's queries then ranked by those weights, as an upload the weights "
        "never saw would be; and of SHREC'07's half A, each shape its own null under the "
        f"mixed transformations (draws {', '.join(map(str, TRAINING_SEEDS))}), shapes the "
        "suite does not hold. SHREC'07's half B and psb_soups are held out of every fit."
        "\n\n"
        + "\n".join(
            learned_weights_table(
                selection_draws,
                fresh,
                ("SHREC'07 half A, transformed", other),
                {"SHREC'07 half B": shrec.subset(half_b), "psb_soups": soups},
                default,
            )
        )
    )
    if args.k_max:
        report.add(
            "## More eigenpairs\n\nThe null shapes and the mixed queries described again.\n\n"
            + "\n".join(more_eigenpairs(queries, nulls, cache, args.k_max, args.workers))
        )
    report.publish()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
