"""What VHKS sees that surface HKS cannot: a bump and its dent (the paper's Section 6.1).

Run ``python benchmarks/bench_dent.py [--motions 5] [--report FILE]``.

A unit ball and the same surface with a cap of height 0.35 reflected through its
base plane (:func:`vhks.synthetic.bump_and_dent`): every edge keeps its length, so
the surfaces are isometric, while the solid loses twice the cap's volume. For each
descriptor, the L1 distance between the bags of the bump and the dent is set
against the descriptor's own noise: the distances between the bump and copies of it
moved rigidly off the grid's axes. Surface HKS bags use 32 words fitted to the
bump; VHKS bags the shipped vocabulary with the default settings. Asserts nothing.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import trimesh

from vhks.bof import Vocabulary, l1_distances
from vhks.describe import DescribeConfig, describe
from vhks.evaluation.report import Report, add_report_option, script_argv
from vhks.surface import surface_hks
from vhks.synthetic import bump_and_dent


def moved(mesh: trimesh.Trimesh, seed: int) -> trimesh.Trimesh:
    """A copy after a random rotation and translation."""
    rng = np.random.default_rng(seed)
    copy = mesh.copy()
    copy.apply_transform(trimesh.transformations.random_rotation_matrix(seed=seed))
    copy.apply_translation(rng.uniform(-0.5, 0.5, 3))
    return copy


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motions", type=int, default=5, help="rigid motions of the bump")
    add_report_option(parser, "dent")
    args = parser.parse_args(argv)
    report = Report("A bump and its dent: volume against surface", args.report, script_argv(argv))
    bump, dent = bump_and_dent()
    copies = [moved(bump, seed) for seed in range(1, args.motions + 1)]
    shapes = [bump, dent, *copies]

    surfaces = [surface_hks(mesh) for mesh in shapes]
    words = Vocabulary(32, seed=0).fit(surfaces[0].descriptor, surfaces[0].weights)
    hks = np.stack([words.encode(s.descriptor, s.weights) for s in surfaces])
    default = Vocabulary.default()
    solids = [describe(mesh, DescribeConfig()) for mesh in shapes]
    vhks = np.stack([default.encode(d.descriptor, d.weights) for d in solids])

    rows = []
    for label, bags in (("surface HKS", hks), ("VHKS", vhks)):
        distances = l1_distances(bags[0], bags[1:])
        gap, noise = float(distances[0]), distances[1:]
        ratio = gap / noise.max() if noise.max() > 0 else float("inf")
        rows.append(
            f"| {label} | {gap:.3g} | {noise.mean():.3g} | {noise.max():.3g} | {ratio:.3g} |"
        )
    report.add(
        "\n".join(
            [
                f"Volumes: bump {bump.volume:.3f}, dent {dent.volume:.3f}; largest change of an "
                "edge length between them "
                f"{np.abs(bump.edges_unique_length - dent.edges_unique_length).max():.1e}.",
                "",
                f"| descriptor | L1 bump → dent | L1 bump → moved bump, mean of "
                f"{args.motions} | max | dent ÷ max noise |",
                "|---|---|---|---|---|",
                *rows,
            ]
        )
    )
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
