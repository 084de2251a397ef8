"""Bag variants on the robust-retrieval benchmark: cell weights, vocabulary size, combined bags.

Run ``python benchmarks/bench_bag_variants.py [--data DIR] [--out DIR] [--report FILE]`` after (or
instead of) ``vhks benchmark --method all``: it reuses the benchmark's descriptor
cache under ``OUT/cache`` (computing what is missing), so only the bags change.
Each variant trains its own 64-word vocabulary on the nulls (seed 0), like the
benchmark. Prints mAP % at strength ≤ 5 per transformation as a markdown table
and writes it as a report (date, machine, commit and command in its header) to
``--report``, by default ``docs/results/bag-variants.md``; asserts nothing.

Variants
--------
- ``volume``: the paper's bag, cells weighted by their volume (the default).
- ``boundary``: only cut cells, weight 1 (an area-like weighting).
- ``volume·K^p``: volume times the first VHKS value to the power p; in a part thin
  against √t the heat kernel grows like 1 / cross-section, so p = ½ makes a part's
  weight scale like its area rather than its volume.
- ``V = 128``: twice the words.
- ``a + b``: bags side by side, each a share of the mass (L1 adds their distances).
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from vhks.bof import bag_weights, l1_distances
from vhks.evaluation.benchmark import (
    TRANSFORMATIONS,
    collect_queries,
    encode_bags,
    ensure_features,
    load_features,
    strength_table,
)
from vhks.evaluation.report import Report, add_report_option, script_argv

Weights = Callable[[dict], np.ndarray]
"""Cell weights of one shape's cached features, shape (N,)."""


def _bags(features: list[dict], nulls: list[int], weights: Weights, words: int) -> np.ndarray:
    return encode_bags(features, [weights(f) for f in features], nulls, n_words=words)


def _row(queries, nulls: list[int], bags: np.ndarray) -> dict[str, float]:
    """mAP % at strength ≤ 5 per transformation."""
    distances = np.array([l1_distances(bag, bags[nulls]) for bag in bags])
    table = strength_table(distances, queries, nulls, ["isometry", *TRANSFORMATIONS])
    return {name: 100 * row[-1] for name, row in table.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--out", default="benchmarks/results/retrieval")
    parser.add_argument("--workers", type=int, default=2)
    add_report_option(parser, "bag-variants")
    args = parser.parse_args(argv)
    report = Report("Bag variants on the robust benchmark", args.report, script_argv(argv))
    queries = collect_queries(Path(args.data))
    if not queries:
        print(f"(no benchmark meshes under {args.data}: skipped)")
        return 0
    cache = Path(args.out) / "cache"
    features = {
        method: load_features(ensure_features(method, queries, cache, workers=args.workers))
        for method in ("vhks", "si-vhks", "hks")
    }
    nulls = [i for i, q in enumerate(queries) if q.transformation == "null"]
    volume: Weights = lambda f: f["weights"]  # noqa: E731
    boundary: Weights = lambda f: bag_weights(f["weights"], "boundary")  # noqa: E731

    def heat_weighted(p: float) -> Weights:
        return lambda f: f["weights"] * f["descriptor"][:, 0] ** p

    start = time.perf_counter()
    bag = {
        "vhks": _bags(features["vhks"], nulls, volume, 64),
        "vhks boundary": _bags(features["vhks"], nulls, boundary, 64),
        "vhks volume·K^0.5": _bags(features["vhks"], nulls, heat_weighted(0.5), 64),
        "vhks volume·K^1": _bags(features["vhks"], nulls, heat_weighted(1.0), 64),
        "vhks V = 128": _bags(features["vhks"], nulls, volume, 128),
        "si-vhks": _bags(features["si-vhks"], nulls, volume, 64),
        "si-vhks boundary": _bags(features["si-vhks"], nulls, boundary, 64),
        "hks": _bags(features["hks"], nulls, volume, 64),
    }
    combined = {
        "vhks + si-vhks": ["vhks", "si-vhks"],
        "vhks + hks": ["vhks", "hks"],
        "vhks + boundary + hks": ["vhks", "vhks boundary", "hks"],
    }
    for name, parts in combined.items():
        bag[name] = np.hstack([bag[p] for p in parts]) / len(parts)
    rows = {name: _row(queries, nulls, bags) for name, bags in bag.items()}
    names = list(next(iter(rows.values())))
    seconds = time.perf_counter() - start
    report.add(
        f"{len(queries)} shapes, {len(nulls)} nulls; descriptor cache `{cache}`; "
        f"bags in {seconds:.0f} s."
    )
    lines = ["| bag (mAP % at ≤ 5) | " + " | ".join(names) + " |", "|---|" + "---:|" * len(names)]
    for variant, row in rows.items():
        lines.append(f"| {variant} | " + " | ".join(f"{row[n]:.2f}" for n in names) + " |")
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
