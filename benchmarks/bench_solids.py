"""Benchmark of the solid on clean and real-world meshes: cost per shape, and drift of the bags.

Run ``python benchmarks/bench_solids.py [--data DIR] [--out FILE] [--compare FILE]
[--report FILE]``.

* Every mesh of TOSCA-5k, Sumner, SHREC'07 watertight and psb_soups under the
  data folder is described at the default settings in this one process (one
  BLAS thread), from its file's bytes to the bag of the shipped vocabulary.
* Prints, per collection and over all: the time per shape (median, p95, max),
  the cells, the eigenpairs, how many shapes kept ``k_max`` of them and how
  many had their time unit stretched for it (the cap, not the tolerance, set
  their count), the components, and how many shapes were given a sheet slab.
* ``--baseline-solver NAME`` describes every shape a second time with that
  eigen-solver back end, right after the default one, and prints its table, the
  ratio of the medians and the L1 between the two bags of each shape.
* ``--out FILE`` writes every shape's bag and figures as JSON; ``--compare
  FILE`` reads such a file from another run (another commit) and prints the
  L1 distance between the two bags of each shape: how far a change of the
  solid moves the descriptor.

Prints markdown and writes it as a report (date, machine, commit and command in
its header) to ``--report``, by default ``docs/results/solids.md``; asserts
nothing. Meshes are read from ``--data`` or
``VHKS_DATA`` (default ``../shared/data/meshes``); without them it says so
and stops.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from vhks import DescribeConfig, describe
from vhks.bof import Vocabulary
from vhks.evaluation.report import Report, add_report_option, script_argv
from vhks.mesh import SUPPORTED_FORMATS
from vhks.threads import limit_threads

COLLECTIONS = ("tosca_5k", "sumner", "shrec07_watertight", "psb_soups")


def mesh_files(data: Path) -> list[Path]:
    """Mesh files of the benchmark collections, sorted."""
    files = []
    for collection in COLLECTIONS:
        files += sorted(
            p
            for p in (data / collection).glob("*/*")
            if p.suffix.lower().lstrip(".") in SUPPORTED_FORMATS
        )
    return files


def measure(path: Path, vocabulary: Vocabulary, config: DescribeConfig) -> dict:
    """Describe one file; its bag, time and what the solid was."""
    start = time.perf_counter()
    description = describe(path, config)
    bag = vocabulary.encode(description.descriptor, description.weights)
    seconds = time.perf_counter() - start
    solid = description.solid
    return {
        "seconds": seconds,
        "cells": description.n_voxels,
        "eigenpairs": len(description.eigenvalues),
        "components": description.n_components,
        "shell": bool(solid["shell"]),
        "sheet_fraction": solid["sheet_fraction"],
        "truncation_error": description.truncation_error,
        "time_stretch": description.time_stretch,
        "timings": description.timings,
        "bag": bag.tolist(),
    }


def table(rows: dict[str, dict], k_max: int) -> str:
    """Per collection and overall: time, cells, eigenpairs, k_max hits, components, slabs."""
    groups: dict[str, list[dict]] = {}
    for name, row in rows.items():
        groups.setdefault(name.split("/")[0], []).append(row)
    groups["all"] = list(rows.values())
    lines = [
        "| collection | shapes | median s | p95 s | max s | median cells | median k | "
        "median spectrum s | at k_max | stretched | median components | with slab |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, group in groups.items():
        seconds = np.array([r["seconds"] for r in group])
        median, p95, top = np.percentile(seconds, [50, 95, 100])
        lines.append(
            f"| {name} | {len(group)} | {median:.2f} | {p95:.2f} | {top:.2f} | "
            f"{np.median([r['cells'] for r in group]):.0f} | "
            f"{np.median([r['eigenpairs'] for r in group]):.0f} | "
            f"{np.median([r['timings']['spectrum'] for r in group]):.2f} | "
            f"{sum(r['eigenpairs'] >= k_max for r in group)} | "
            f"{sum(r['time_stretch'] > 1 for r in group)} | "
            f"{np.median([r['components'] for r in group]):.0f} | "
            f"{sum(r['shell'] for r in group)} |"
        )
    return "\n".join(lines)


def speedup(rows: dict[str, dict], baseline: dict[str, dict]) -> str:
    """Per collection: the baseline's median time over the default's, whole and spectrum."""
    groups: dict[str, list[str]] = {}
    for name in rows:
        groups.setdefault(name.split("/")[0], []).append(name)
    groups["all"] = list(rows)
    lines = [
        "| collection | median s, baseline / default | median spectrum s, baseline / default |",
        "|---|---:|---:|",
    ]
    for group, names in groups.items():

        def ratio(key, names=names) -> float:
            default = np.median([key(rows[n]) for n in names])
            return float(np.median([key(baseline[n]) for n in names]) / default)

        whole = ratio(lambda r: r["seconds"])
        spectrum = ratio(lambda r: r["timings"]["spectrum"])
        lines.append(f"| {group} | {whole:.2f}× | {spectrum:.2f}× |")
    return "\n".join(lines)


def drift(rows: dict[str, dict], reference: dict[str, dict]) -> str:
    """L1 between this run's bags and a reference run's, per collection."""
    distances: dict[str, list[float]] = {}
    worst: list[tuple[float, str]] = []
    for name, row in rows.items():
        if name not in reference or "bag" not in reference[name]:
            continue
        gap = float(np.abs(np.array(row["bag"]) - np.array(reference[name]["bag"])).sum())
        distances.setdefault(name.split("/")[0], []).append(gap)
        worst.append((gap, name))
    lines = [
        "| collection | shapes | median L1 | p90 L1 | max L1 | below 0.017 |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, gaps in distances.items():
        gaps_ = np.array(gaps)
        lines.append(
            f"| {name} | {len(gaps_)} | {np.median(gaps_):.4f} | "
            f"{np.percentile(gaps_, 90):.4f} | {gaps_.max():.4f} | {int((gaps_ < 0.017).sum())} |"
        )
    worst.sort(reverse=True)
    lines.append("")
    lines.append("largest: " + ", ".join(f"{n} {g:.3f}" for g, n in worst[:8]))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--out", help="JSON file for every shape's bag and figures")
    parser.add_argument("--compare", help="JSON file of another run: print the bags' L1 drift")
    parser.add_argument("--limit", type=int, help="only the first N files (a quick look)")
    parser.add_argument(
        "--baseline-solver", help="also describe every shape with this solver, for comparison"
    )
    add_report_option(parser, "solids")
    args = parser.parse_args(argv)
    data = Path(args.data)
    files = mesh_files(data)[: args.limit]
    if not files:
        sys.stdout.write(f"no meshes under {data}: nothing to measure\n")
        return 0
    command = script_argv(argv)
    # the header is read now: the commit is the code measured, whatever is committed meanwhile
    report = Report("Solids benchmark", args.report, command)
    limit_threads()
    config = DescribeConfig()
    vocabulary = Vocabulary.default()
    baseline_config = replace(config, solver=args.baseline_solver or config.solver)
    rows, baseline = {}, {}
    from tqdm import tqdm

    for path in tqdm(files, desc="describe"):
        name = str(path.relative_to(data))
        rows[name] = measure(path, vocabulary, config)
        if args.baseline_solver:
            baseline[name] = measure(path, vocabulary, baseline_config)
    report.add(
        f"{len(rows)} shapes from `{data}`, default settings, one process, one BLAS thread; "
        "time from the file's bytes to the bag of the shipped vocabulary."
    )
    report.add(table(rows, config.k_max))
    if baseline:
        report.add(
            f"The same shapes with `solver={args.baseline_solver!r}`, each described right "
            "after the default:"
        )
        report.add(table(baseline, config.k_max))
        report.add(speedup(rows, baseline))
        report.add(f"Bag L1 between the default and `{args.baseline_solver}`:")
        report.add(drift(rows, baseline))
    if args.compare:
        reference = json.loads(Path(args.compare).read_text())
        report.add(f"Bag L1 against `{args.compare}`:")
        report.add(drift(rows, reference))
    report.publish()
    if args.out:
        Path(args.out).write_text(json.dumps(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
