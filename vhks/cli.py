"""Command line: ``vhks describe | benchmark | vocabulary | render``, plus ``serve``.

The service adds ``serve`` through the ``vhks.commands`` entry point.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from collections.abc import Sequence
from importlib.metadata import entry_points

from vhks import __version__
from vhks.describe import NORMALIZATIONS, SIGNATURES, DescribeConfig, Description, describe
from vhks.errors import VhksError
from vhks.mesh import load_mesh
from vhks.render import DEFAULT_VIEW, descriptor_colors, render, save_png
from vhks.spectrum import SOLVERS

logger = logging.getLogger("vhks")

COMMANDS_GROUP = "vhks.commands"
"""Entry-point group through which installed packages add ``vhks`` sub-commands."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``vhks`` command."""
    parser = argparse.ArgumentParser(
        prog="vhks", description="Shape description by volumetric heat kernel signatures."
    )
    parser.add_argument("--version", action="version", version=f"vhks {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress")
    commands = parser.add_subparsers(dest="command", required=True)
    _add_benchmark(
        commands.add_parser(
            "benchmark",
            help="SHREC'10-style retrieval benchmark with mAP tables",
            description="Describe the null shapes and their transformed queries (cached), "
            "rank the queries against the nulls and print mAP by transformation and strength.",
        )
    )
    _add_vocabulary(
        commands.add_parser(
            "vocabulary",
            help="train a vocabulary on shapes the package builds itself",
            description="Describe synthetic box figures and blobs with the default settings "
            "and fit a vocabulary to samples of their descriptors (the shipped default is "
            "built with the defaults of this command).",
        )
    )
    _add_describe(
        commands.add_parser(
            "describe",
            help="voxelize a mesh and compute its per-voxel signatures",
            description="Voxelize a closed mesh, compute the Neumann Laplacian's smallest "
            "eigenpairs and the per-voxel VHKS; print a summary.",
        )
    )
    _add_render(
        commands.add_parser(
            "render",
            help="draw a mesh offscreen to a PNG picture",
            description="Render a mesh with an orthographic camera fitted to it, shaded by "
            "its normals and coloured by its VHKS (principal components as RGB) or plain.",
        )
    )
    _add_plugin_commands(commands)
    return parser


def _add_plugin_commands(commands: argparse._SubParsersAction) -> None:
    """Let installed packages add sub-commands (the service adds ``vhks serve``).

    Each entry point of the group ``vhks.commands`` names a callable that takes the
    sub-parsers and adds its command, with ``set_defaults(run=...)``; the library itself
    never imports the service.
    """
    for entry in sorted(entry_points(group=COMMANDS_GROUP), key=lambda e: e.name):
        entry.load()(commands)


def _add_render(sub: argparse.ArgumentParser) -> None:
    sub.add_argument("mesh", help="mesh file (off, obj, ply, stl, glb)")
    sub.add_argument("--out", required=True, help="PNG file to write")
    sub.add_argument("--format", help="mesh format when the file name has no usable extension")
    sub.add_argument("--size", type=int, default=512, help="image edge in pixels (default 512)")
    sub.add_argument(
        "--color",
        choices=("descriptor", "normals"),
        default="descriptor",
        help="descriptor: principal components of the log VHKS as RGB (describes the mesh); "
        "normals: plain grey, shaded only (default descriptor)",
    )
    sub.add_argument(
        "--view",
        type=float,
        nargs=2,
        metavar=("ELEV", "AZIM"),
        default=DEFAULT_VIEW,
        help=f"camera elevation and azimuth in degrees, z up (default {DEFAULT_VIEW[0]:g} "
        f"{DEFAULT_VIEW[1]:g})",
    )
    sub.add_argument(
        "--target-voxels",
        type=int,
        default=DescribeConfig().target_voxels,
        help="cells of the solid described for --color descriptor "
        f"(default {DescribeConfig().target_voxels})",
    )
    sub.add_argument(
        "--supersampling",
        type=int,
        default=2,
        help="antialiasing samples per pixel edge (default 2)",
    )


def run_render(args: argparse.Namespace) -> int:
    """Run ``vhks render``: draw a mesh to a PNG file."""
    mesh = load_mesh(args.mesh, args.format)
    colors = None
    if args.color == "descriptor":
        description = describe(mesh, DescribeConfig(target_voxels=args.target_voxels))
        colors = descriptor_colors(mesh, description)
    image = render(
        mesh, args.size, colors=colors, view=tuple(args.view), supersampling=args.supersampling
    )
    save_png(image, args.out)
    sys.stdout.write(
        f"{args.size}x{args.size} PNG of {len(mesh.faces)} faces ({args.color} colours) "
        f"written to {args.out}\n"
    )
    return 0


def _add_describe(sub: argparse.ArgumentParser) -> None:
    defaults = DescribeConfig()
    sub.add_argument("mesh", help="mesh file (off, obj, ply, stl, glb)")
    sub.add_argument("--format", help="mesh format when the file name has no usable extension")
    grid = sub.add_mutually_exclusive_group()
    grid.add_argument(
        "--pitch", type=float, help="fixed voxel edge in mesh units (times then in voxel^2)"
    )
    grid.add_argument(
        "--target-voxels",
        type=int,
        default=defaults.target_voxels,
        help=f"volume-normalized mode: solid volume in voxels (default {defaults.target_voxels})",
    )
    sub.add_argument(
        "--supersampling",
        type=int,
        default=defaults.supersampling,
        help="fine voxels per cell edge for fill fractions; 1 gives binary voxels "
        f"(default {defaults.supersampling})",
    )
    sub.add_argument(
        "--times",
        type=float,
        nargs="+",
        metavar="T",
        help="time scales, ascending (l^2, or voxel^2 with --pitch)",
    )
    count = sub.add_mutually_exclusive_group()
    count.add_argument("--k", type=int, help="use exactly K eigenpairs")
    count.add_argument(
        "--k-max",
        type=int,
        default=defaults.k_max,
        help=f"cap on the adaptive eigenpair count (default {defaults.k_max})",
    )
    sub.add_argument(
        "--tol",
        type=float,
        default=defaults.truncation_tol,
        help=f"largest estimated relative truncation error (default {defaults.truncation_tol})",
    )
    sub.add_argument("--signature", choices=SIGNATURES, default=defaults.signature)
    sub.add_argument("--normalization", choices=NORMALIZATIONS, default=defaults.normalization)
    sub.add_argument("--solver", choices=SOLVERS, default=defaults.solver)
    sub.add_argument("--out", help="write the arrays to this .npz file")
    sub.add_argument("--json", action="store_true", help="print the summary as JSON")


def _add_benchmark(sub: argparse.ArgumentParser) -> None:
    from vhks.evaluation.benchmark import METHODS, WEIGHTINGS
    from vhks.evaluation.transformations import TRANSFORMATIONS

    sub.add_argument(
        "--data",
        default=os.environ.get("VHKS_DATA", "../shared/data/meshes"),
        help="data folder with tosca_5k/ and sumner/ (default $VHKS_DATA or ../shared/data/meshes)",
    )
    sub.add_argument(
        "--method",
        choices=(*METHODS, "all"),
        default="vhks",
        help="descriptor to evaluate; 'all' runs every method on the same queries in one "
        "run and writes a side-by-side table (all.md, all-map.png)",
    )
    sub.add_argument("--out", default="benchmark-results", help="tables and descriptor cache")
    sub.add_argument(
        "--report",
        help="markdown report of the run (header with date, machine, commit and command; "
        "tables; pictures next to it); default docs/results/SUITE-METHOD.md",
    )
    sub.add_argument("--workers", type=int, default=1, help="processes computing descriptors")
    sub.add_argument("--seed", type=int, default=0, help="seed of transformations and words")
    sub.add_argument(
        "--transformations",
        nargs="+",
        choices=list(TRANSFORMATIONS),
        metavar="NAME",
        help="subset of the synthetic transformations",
    )
    sub.add_argument("--target-voxels", type=int, default=DescribeConfig().target_voxels)
    sub.add_argument(
        "--vocabulary",
        default="trained",
        help="'trained' (64 words from the database shapes), 'default' (shipped) or a "
        "vocabulary .npz file",
    )
    sub.add_argument(
        "--weighting",
        choices=WEIGHTINGS,
        default="volume",
        help="cell weights of the volumetric bags: volume (default, the paper's), boundary "
        "(cut cells only) or both (the two bags side by side)",
    )
    sub.add_argument(
        "--suite",
        choices=("robust", "classes", "soups"),
        default="robust",
        help="robust: transformed queries against nulls (tosca_5k, sumner); "
        "classes: leave-one-out by class (shrec07_watertight); soups: leave-one-out by "
        "class over real-world models (--data holding psb_soups/, or any folder of class "
        "sub-folders), vhks, hks, shapedna and d2 side by side with their cost (soups.md)",
    )


def _vocabulary_from_arg(value: str):
    from vhks.bof import Vocabulary

    if value == "trained":
        return None
    if value == "default":
        return Vocabulary.default()
    try:
        return Vocabulary.load(value)
    except (OSError, KeyError, ValueError) as exc:
        raise VhksError(f"cannot read the vocabulary {value!r}: {exc}") from exc


def _add_vocabulary(sub: argparse.ArgumentParser) -> None:
    sub.add_argument("--out", required=True, help="vocabulary .npz file to write")
    sub.add_argument("--shapes", type=int, default=24, help="synthetic training shapes")
    sub.add_argument("--words", type=int, default=64, help="vocabulary size")
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument(
        "--surface",
        action="store_true",
        help="fit the words of the solid's boundary HKS (the shipped surface_vocabulary.npz)",
    )


def run_vocabulary(args: argparse.Namespace) -> int:
    """Run ``vhks vocabulary``: train words on synthetic shapes and save them."""
    from vhks.synthetic import synthetic_vocabulary

    vocabulary = synthetic_vocabulary(args.shapes, args.seed, args.words, surface=args.surface)
    vocabulary.save(args.out)
    sys.stdout.write(
        f"{args.words} words from {args.shapes} synthetic shapes (sigma {vocabulary.sigma_:.4f}, "
        f"inertia {vocabulary.inertia_:.4f}) written to {args.out}\n"
    )
    return 0


def run_benchmark(args: argparse.Namespace) -> int:
    """Run ``vhks benchmark``; returns the exit status."""
    from pathlib import Path
    from shutil import copyfile

    import numpy as np
    from tqdm import tqdm

    from vhks.evaluation.benchmark import (
        METHODS,
        SOUP_METHODS,
        run_all,
        run_class_benchmark,
        run_name,
        run_soups_benchmark,
        side_by_side,
        soups_report,
    )
    from vhks.evaluation.benchmark import run_benchmark as run
    from vhks.evaluation.report import Report, default_report_path

    data, out = Path(args.data), Path(args.out)
    if not data.is_dir():
        raise VhksError(f"no data folder at {data}")
    if args.workers < 1:
        raise VhksError(f"--workers must be at least 1, got {args.workers}")

    def progress(iterable, total):
        return tqdm(iterable, total=total, desc="features")

    config = DescribeConfig(target_voxels=args.target_voxels)
    vocabulary = _vocabulary_from_arg(args.vocabulary)
    options = {"seed": args.seed, "config": config, "workers": args.workers}
    options |= {"progress": progress, "vocabulary": vocabulary, "weighting": args.weighting}
    methods = METHODS if args.method == "all" else (args.method,)
    name = run_name(args.method, args.weighting)
    report = Report(
        f"Retrieval benchmark: {args.suite} suite, {name}",
        args.report or default_report_path(f"{args.suite}-{name}"),
        ["vhks", *args.argv],
    )
    report.add(
        f"Data `{data}`; descriptor cache `{out / 'cache'}`; "
        f"target_voxels {config.target_voxels}, k_max {config.k_max}, "
        f"truncation_tol {config.truncation_tol}; bags: vocabulary `{args.vocabulary}`, "
        f"weighting {args.weighting}; seed {args.seed}; {args.workers} worker(s)."
    )
    if args.suite == "soups":
        methods = SOUP_METHODS if args.method == "all" else methods
        results = run_soups_benchmark(data, out, methods, **options)
        table = soups_report(results, config.k_max)
        report.add(f"{len(results[0].names)} shapes, leave-one-out by class.")
        report.add(table)
        sys.stdout.write(table + "\n")
    elif args.suite == "classes":
        for method in methods:
            classes = run_class_benchmark(data, method, out, **options)
            median = float(np.median(classes.seconds)) if len(classes.seconds) else float("nan")
            report.add(
                f"{classes.method}: {len(classes.names)} shapes, leave-one-out by class; "
                f"median {median:.2f} s per shape."
            )
            report.add(classes.markdown())
            sys.stdout.write(classes.markdown() + "\n\n")
    else:
        options["transformations"] = args.transformations
        if args.method == "all":
            results = run_all(data, out, methods, **options)
            table = side_by_side(results)
            report.add(f"{len(results[0].queries)} shapes; mAP % at strength ≤ 5.")
            report.add(table)
            copyfile(
                out / "all-map.png", report.picture("map", "mAP against strength, every method")
            )
            for result in results:
                report.add(result.markdown())
            sys.stdout.write(table + "\n")
            sys.stdout.write(f"\ntables written to {out} (all.md and one per method)\n")
        else:
            result = run(data, args.method, out, **options)
            report.add(
                f"{len(result.queries)} shapes, {result.seconds:.2f} s per shape; "
                "mAP % for strength ≤ n."
            )
            report.add(result.markdown())
            for picture, caption in (("distances", "Query × null distances"), ("map", "mAP")):
                copyfile(out / f"{result.method}-{picture}.png", report.picture(picture, caption))
            sys.stdout.write(result.markdown() + "\n")
            sys.stdout.write(
                f"\n{len(result.queries)} shapes, {result.seconds:.2f} s per shape; "
                f"table written to {out / (result.method + '.md')}\n"
            )
    sys.stdout.write(f"report written to {report.write()}\n")
    return 0


def _config_from_args(args: argparse.Namespace) -> DescribeConfig:
    return DescribeConfig(
        pitch=args.pitch,
        target_voxels=args.target_voxels,
        supersampling=args.supersampling,
        times=tuple(args.times) if args.times else None,
        k=args.k,
        k_max=args.k_max,
        truncation_tol=args.tol,
        signature=args.signature,
        normalization=args.normalization,
        solver=args.solver,
    )


def _print_summary(description: Description) -> None:
    s = description.summary()
    stages = "  ".join(f"{name} {seconds:.3f}s" for name, seconds in s["timings"].items())
    times = ", ".join(f"{t:g}" for t in s["times"])
    solid = s["solid"]
    slab = f"slab {solid['shell_thickness']:.3g} thick" if solid["shell"] else "no slab"
    stretch = f", stretched x{s['time_stretch']:.3g}" if s["time_stretch"] > 1 else ""
    lines = [
        f"voxels        {s['voxels']}  ({s['components']} component(s), volume {s['volume']:.6g})",
        f"pitch         {s['pitch']:.6g}",
        f"solid         {slab}; sheets {100 * solid['sheet_fraction']:.1f} % of the surface, "
        f"open parts {100 * solid['open_fraction']:.1f} %",
        f"eigenpairs    {s['eigenpairs']}  (solver {s['solver']})",
        f"truncation    {s['truncation_error']:.2e}  (estimated relative heat-trace error)",
        f"signature     {s['signature']}, {s['descriptor_dim']} values per voxel",
        f"times         {times}  ({s['time_unit']}{stretch})",
        f"time          {sum(s['timings'].values()):.3f}s  ({stages})",
    ]
    sys.stdout.write("\n".join(lines) + "\n")


def run_describe(args: argparse.Namespace) -> int:
    """Run ``vhks describe``; returns the exit status."""
    description = describe(args.mesh, _config_from_args(args), file_type=args.format)
    if args.out:
        description.save_npz(args.out)
    if args.json:
        sys.stdout.write(json.dumps(description.summary(), indent=2) + "\n")
    else:
        _print_summary(description)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``vhks`` command."""
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        runners = {
            "benchmark": run_benchmark,
            "vocabulary": run_vocabulary,
            "render": run_render,
        }
        run = getattr(args, "run", None) or runners.get(args.command, run_describe)
        return run(args)
    except VhksError as exc:
        sys.stderr.write(f"vhks: error: {exc}\n")
        return 2
    except OSError as exc:
        sys.stderr.write(f"vhks: error: {exc}\n")
        return 2


if __name__ == "__main__":
    sys.exit(main())
