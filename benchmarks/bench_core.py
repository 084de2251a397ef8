"""Benchmark of the VHKS core: time per stage, memory, eigenpairs, descriptor error.

Run ``make bench`` or ``python benchmarks/bench_core.py [--data DIR] [--report FILE]``.

* Timing: every TOSCA-5k mesh of the data folder (and a synthetic blob) at the
  default setting; median and range per stage, peak memory of the process.
* Accuracy, on a few reference shapes: the descriptor of each setting (solver,
  resolution) against references with k = 150 eigenpairs at 1e5 voxels — cut
  cells (supersampling 3, the default discretization) and binary voxels (the
  paper's) — and against k = 150 on the setting's own grid (the truncation
  error alone). Descriptors of a coarser grid are interpolated trilinearly to the
  reference's voxel centres; the error is ‖D − D_ref‖_F / ‖D_ref‖_F over all
  voxels and times, and the median of the per-voxel relative error at t_min.

Prints markdown tables and writes them as a report (date, machine, commit and
command in its header) to ``--report``, by default ``docs/results/core.md``;
asserts nothing. The meshes are read from ``--data`` or
``VHKS_DATA`` (default ``../shared/data/meshes``); without them only the
synthetic shape is measured.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import trimesh
from scipy import ndimage
from scipy.interpolate import RegularGridInterpolator

from vhks import DescribeConfig, Description, describe, load_mesh
from vhks.evaluation.report import Report, add_report_option, script_argv

REFERENCE_SHAPES = ("cat/cat0", "david/david0", "horse/horse0", "centaur/centaur0")


def synthetic_blob() -> trimesh.Trimesh:
    """A bumpy ball with two limbs' worth of asymmetry, closed, built in code."""
    ball = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
    x, y, z = ball.vertices.T
    radius = 1 + 0.3 * np.sin(2.1 * x + 0.4) * np.cos(1.7 * y) + 0.25 * z * x + 0.2 * z
    return trimesh.Trimesh(ball.vertices * radius[:, None], ball.faces, process=False)


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far, MiB."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def resample(description: Description, points: np.ndarray) -> np.ndarray:
    """Trilinear interpolation of a description's descriptor at points (P, 3)."""
    shape = tuple(int(s) for s in description.voxels.max(axis=0) + 1)
    occupied = np.zeros(shape, dtype=bool)
    occupied[tuple(description.voxels.T)] = True
    grid = np.zeros((*shape, description.descriptor.shape[1]))
    grid[tuple(description.voxels.T)] = description.descriptor
    # outside cells take their nearest inside cell's value, so the boundary
    # is interpolated from inside values only
    nearest = ndimage.distance_transform_edt(~occupied, return_distances=False, return_indices=True)
    grid = grid[tuple(nearest)]
    axes = [description.origin[a] + np.arange(shape[a]) * description.pitch for a in range(3)]
    return RegularGridInterpolator(axes, grid, bounds_error=False, fill_value=None)(points)


def descriptor_error(candidate: Description, reference: Description) -> tuple[float, ...]:
    """Relative Frobenius error, volume-weighted mean and median per-voxel relative error."""
    points = reference.origin + reference.voxels * reference.pitch
    values = resample(candidate, points)
    ref = reference.descriptor
    frobenius = float(np.linalg.norm(values - ref) / np.linalg.norm(ref))
    per_voxel = np.linalg.norm(values - ref, axis=1) / np.linalg.norm(ref, axis=1)
    mean = float(per_voxel @ reference.weights / reference.weights.sum())
    return frobenius, mean, float(np.median(per_voxel))


def timed(mesh, config: DescribeConfig) -> tuple[Description, float]:
    start = time.perf_counter()
    description = describe(mesh, config)
    return description, time.perf_counter() - start


def timing_table(meshes: dict[str, trimesh.Trimesh | Path], config: DescribeConfig) -> list[str]:
    rows = []
    for name, mesh in meshes.items():
        description, total = timed(mesh, config)
        rows.append((name, total, description))
        print(f"  {name}: {total:.2f} s", file=sys.stderr, flush=True)
    stages = ["load", "voxelize", "operator", "spectrum", "signature"]
    totals = np.array([r[1] for r in rows])
    shapes = rows[0][0] if len(rows) == 1 else f"{len(rows)} meshes"
    lines = [
        f"## Default setting on {shapes} "
        f"(target_voxels={config.target_voxels}, supersampling={config.supersampling}, "
        f"tol={config.truncation_tol})",
        "",
        "| stage | median s | min s | max s |",
        "|---|---|---|---|",
    ]
    for stage in stages:
        values = np.array([r[2].timings[stage] for r in rows])
        lines.append(
            f"| {stage} | {np.median(values):.3f} | {values.min():.3f} | {values.max():.3f} |"
        )
    lines.append(
        f"| **end to end** | **{np.median(totals):.3f}** | "
        f"{totals.min():.3f} | {totals.max():.3f} |"
    )
    counts = np.array([len(r[2].eigenvalues) for r in rows])
    cells = np.array([r[2].n_voxels for r in rows])
    errors = np.array([r[2].truncation_error for r in rows])
    lines += [
        "",
        f"cells: median {np.median(cells):.0f} [{cells.min()}–{cells.max()}]; "
        f"eigenpairs: median {np.median(counts):.0f} [{counts.min()}–{counts.max()}]; "
        f"truncation estimate: median {np.median(errors):.4f}, max {errors.max():.4f}; "
        f"peak RSS of the process so far: {peak_rss_mb():.0f} MiB",
        "",
    ]
    return lines


def accuracy_table(meshes: dict[str, trimesh.Trimesh], default: DescribeConfig) -> list[str]:
    reference_configs = {
        "cut 1e5 k150": replace(default, target_voxels=100_000, k=150),
        "binary 1e5 k150": replace(default, target_voxels=100_000, supersampling=1, k=150),
    }
    settings = {
        "default": default,
        "default, superlu": replace(default, solver="superlu"),
        "target 5e3": replace(default, target_voxels=5_000),
        "target 2e4": replace(default, target_voxels=20_000),
        "target 1e4, binary": replace(default, supersampling=1),
        "target 1e4, k150": replace(default, k=150),
    }
    results: dict[str, dict[str, list]] = {name: {} for name in settings}
    reference_times: dict[str, list[float]] = {name: [] for name in reference_configs}
    for shape, mesh in meshes.items():
        references = {}
        for name, config in reference_configs.items():
            references[name], seconds = timed(mesh, config)
            reference_times[name].append(seconds)
            print(f"  reference {name} of {shape}: {seconds:.1f} s", file=sys.stderr, flush=True)
        for name, config in settings.items():
            description, seconds = timed(mesh, config)
            own = describe(mesh, replace(config, k=150)) if config.k is None else description
            row = results[name]
            row.setdefault("time", []).append(seconds)
            row.setdefault("k", []).append(len(description.eigenvalues))
            row.setdefault("cells", []).append(description.n_voxels)
            row.setdefault("truncation", []).append(descriptor_error(description, own))
            for ref_name, reference in references.items():
                row.setdefault(ref_name, []).append(descriptor_error(description, reference))
    lines = [
        f"## Accuracy on {', '.join(meshes)}",
        "",
        "Errors: relative Frobenius ‖D − D_ref‖/‖D_ref‖ / volume-weighted mean of the per-voxel",
        "relative error ‖D(x) − D_ref(x)‖/‖D_ref(x)‖ / its median; each averaged over the shapes.",
        "",
        "| setting | cells | eigenpairs | time s | vs k150 same grid | vs cut 1e5 k150 | "
        "vs binary 1e5 k150 | speed-up vs cut ref | vs binary ref |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    cut_time = float(np.mean(reference_times["cut 1e5 k150"]))
    binary_time = float(np.mean(reference_times["binary 1e5 k150"]))
    for name, row in results.items():
        mean_time = float(np.mean(row["time"]))

        def pair(key: str, row=row) -> str:
            values = np.array(row[key])
            return " / ".join(f"{m:.4f}" for m in values.mean(axis=0))

        lines.append(
            f"| {name} | {np.mean(row['cells']):.0f} | {np.mean(row['k']):.0f} | "
            f"{mean_time:.2f} | {pair('truncation')} | {pair('cut 1e5 k150')} | "
            f"{pair('binary 1e5 k150')} | {cut_time / mean_time:.0f}× | "
            f"{binary_time / mean_time:.0f}× |"
        )
    lines += [
        "",
        f"Reference paths, mean time per shape: cut 1e5 k150 {cut_time:.1f} s, "
        f"binary 1e5 k150 {binary_time:.1f} s.",
        "",
    ]
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    add_report_option(parser, "core")
    parser.add_argument(
        "--reference-shapes",
        type=int,
        default=len(REFERENCE_SHAPES),
        help="how many reference shapes to use (each costs minutes: two 1e5-voxel references)",
    )
    parser.add_argument("--limit", type=int, help="time at most this many TOSCA meshes")
    args = parser.parse_args(argv)
    report = Report("VHKS core benchmark", args.report, script_argv(argv))
    default = DescribeConfig()
    lines = []
    lines += timing_table({"synthetic blob": synthetic_blob()}, default)
    tosca = Path(args.data) / "tosca_5k"
    if not tosca.is_dir():
        lines.append(f"(no mesh data at {args.data}: real-mesh benchmarks skipped)")
    else:
        files = sorted(tosca.glob("*/*.ply"))[: args.limit]
        # timed from the file: parsing is part of end to end
        lines += timing_table({f"{p.parent.name}/{p.stem}": p for p in files}, default)
        meshes = {f"{p.parent.name}/{p.stem}": load_mesh(p) for p in files}
        chosen = {n: meshes[n] for n in REFERENCE_SHAPES[: args.reference_shapes] if n in meshes}
        if chosen:
            lines += accuracy_table(chosen, default)
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
