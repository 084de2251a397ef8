"""The thickness distribution's depth search: the lattice walk against the k-d tree.

Run ``python benchmarks/bench_thickness.py [--data DIR] [--shapes 10] [--report FILE]``.

For solids of SHREC'07 watertight and ``psb_soups`` (every ``--shapes``-th file of
each, in file order, described with the default settings) and for voxelized balls of
10⁴ and 5·10⁴ cells, the exact depth search of
[`vhks.thickness`][vhks.thickness] (lattice vectors by length on a dense grid of
the crossed cells' offsets) is timed against the k-d tree search over the same cells,
one BLAS thread, the best of three runs each; the depths must agree bit for bit, and
the whole distribution is timed too. Asserts nothing but prints whether they agree.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import trimesh

from vhks.describe import describe
from vhks.evaluation.report import Report, add_report_option, script_argv
from vhks.mesh import load_mesh
from vhks.thickness import (
    _lattice_least_offset_distances,
    _least_offset_distances,
    crossed_cells,
    thickness_histogram,
)
from vhks.threads import limit_threads
from vhks.voxelize import voxelize


def best_of(runs: int, work: Callable[[], object]) -> tuple[float, object]:
    """Least wall time of ``runs`` calls, in seconds, and the last result."""
    seconds = []
    for _ in range(runs):
        clock = time.perf_counter()
        result = work()
        seconds.append(time.perf_counter() - clock)
    return min(seconds), result


def compare(voxels: np.ndarray, fill: np.ndarray, pitch: float) -> tuple[float, float, float, bool]:
    """Seconds of the lattice search, of the k-d tree, of the distribution; whether equal."""
    voxels = np.asarray(voxels, dtype=np.int64)
    centres, offsets = crossed_cells(voxels, fill)
    lattice, found = best_of(3, lambda: _lattice_least_offset_distances(voxels, centres, offsets))
    points, sites = voxels.astype(np.float64), centres.astype(np.float64)
    tree, expected = best_of(3, lambda: _least_offset_distances(points, sites, offsets))
    weights = fill * pitch**3
    histogram, _ = best_of(3, lambda: thickness_histogram(voxels, weights, pitch))
    return lattice, tree, histogram, bool(np.array_equal(found, expected))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--shapes", type=int, default=10, help="take every n-th file of each set")
    add_report_option(parser, "thickness")
    args = parser.parse_args(argv)
    limit_threads()
    data = Path(args.data)
    files = sorted((data / "shrec07_watertight").glob("*/*.ply"))[:: args.shapes]
    files += sorted((data / "psb_soups").glob("*/*.obj"))[:: args.shapes]
    report = Report("Thickness depth search", args.report, script_argv(argv))
    rows, figures = [], []
    for path in files:
        description = describe(load_mesh(path))
        fill = description.weights / description.pitch**3
        result = compare(description.voxels, fill, description.pitch)
        figures.append(result)
        name = f"{path.parent.parent.name}/{path.parent.name}/{path.name}"
        rows.append((name, len(fill), *result))
    for cells in (10_000, 50_000):
        solid = voxelize(trimesh.creation.icosphere(subdivisions=4), target_voxels=cells)
        rows.append((f"ball, {cells} cells asked", len(solid.fill), *compare(
            solid.voxels, solid.fill, solid.pitch
        )))  # fmt: skip
    lines = [
        "| solid | cells | lattice s | k-d tree s | ratio | distribution s | equal |",
        "|---|---:|---:|---:|---:|---:|---|",
    ]
    for name, cells, lattice, tree, histogram, equal in rows:
        lines.append(
            f"| {name} | {cells} | {lattice:.4f} | {tree:.4f} | {tree / lattice:.1f}× "
            f"| {histogram:.4f} | {'yes' if equal else 'NO'} |"
        )
    if figures:
        lattice, tree, histogram = (np.median([f[i] for f in figures]) for i in range(3))
        report.add(
            f"{len(figures)} described solids (every {args.shapes}th file of SHREC'07 "
            f"watertight and psb_soups): median lattice search {lattice:.4f} s, k-d tree "
            f"{tree:.4f} s ({tree / lattice:.1f}×), whole distribution {histogram:.4f} s; "
            f"depths equal bit for bit in {sum(f[3] for f in figures)} of {len(figures)}."
        )
    else:
        report.add(f"(shrec07_watertight and psb_soups missing under {data}: balls only)")
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
