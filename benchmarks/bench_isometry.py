"""Isometry and class retrieval on TOSCA-5k with the default descriptor and bags of features.

Run ``python benchmarks/bench_isometry.py [--data DIR] [--report FILE]``. The null pose of each
class (lowest number) forms the database and the other poses are the queries
(mAP = mean of 1 / rank of the right class); class mAP is leave-one-out over all
shapes. Each figure is the mean over three vocabulary seeds, for log and raw
descriptors. Prints a markdown table and writes it as a report (date, machine,
commit and command in its header) to ``--report``, by default
``docs/results/isometry.md``; asserts nothing.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import time
from pathlib import Path

import numpy as np

from vhks import describe
from vhks.bof import Vocabulary, l1_distances, sample_descriptors
from vhks.evaluation import average_precision, mean_average_precision
from vhks.evaluation.report import Report, add_report_option, script_argv


def _pose_number(path: Path) -> int:
    return int(re.findall(r"(\d+)$", path.stem)[0])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--words", type=int, default=64)
    add_report_option(parser, "isometry")
    args = parser.parse_args(argv)
    command = script_argv(argv)
    report = Report("Isometry and class retrieval on TOSCA-5k", args.report, command)
    files = sorted((Path(args.data) / "tosca_5k").glob("*/*.ply"))
    if not files:
        print(f"(no TOSCA meshes under {args.data}: skipped)")
        return 0
    start = time.perf_counter()
    descriptions = {f: describe(f) for f in files}
    elapsed = time.perf_counter() - start
    labels = np.array([f.parent.name for f in files])
    nulls = {}
    for f in files:
        if f.parent.name not in nulls or _pose_number(f) < _pose_number(nulls[f.parent.name]):
            nulls[f.parent.name] = f
    database = list(nulls.values())
    queries = [f for f in files if f not in database]
    training = np.concatenate(
        [
            sample_descriptors(
                descriptions[f].descriptor, descriptions[f].weights, 1000
            ).descriptors
            for f in database
        ]
    )
    lines = [
        f"TOSCA-5k: {len(files)} shapes, {len(database)} nulls, described in {elapsed:.0f} s; "
        f"{args.words} words trained on the nulls, mean of 3 vocabulary seeds.",
        "",
        "| descriptors | isometry mAP | class mAP |",
        "|---|---|---|",
    ]
    for log in (True, False):
        scores = []
        for seed in range(3):
            vocabulary = Vocabulary(args.words, log=log, seed=seed).fit(training)
            bags = np.array(
                [
                    vocabulary.encode(descriptions[f].descriptor, descriptions[f].weights)
                    for f in files
                ]
            )
            index = {f: i for i, f in enumerate(files)}
            db_bags = bags[[index[f] for f in database]]
            distances = np.array([l1_distances(bags[index[f]], db_bags) for f in queries])
            isometry = mean_average_precision(
                distances, labels[[index[f] for f in queries]], labels[[index[f] for f in database]]
            )
            precisions = []
            for i in range(len(files)):
                order = np.argsort(l1_distances(bags[i], bags), kind="stable")
                order = order[order != i]
                precisions.append(average_precision(labels[order] == labels[i]))
            scores.append((isometry, float(np.mean(precisions))))
        iso, cls = np.mean(scores, axis=0)
        lines.append(f"| {'log' if log else 'raw'} | {iso:.3f} | {cls:.3f} |")
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
