"""What re-indexing with a collection's own words, and a recipe change, buy through the service.

Run ``python benchmarks/bench_reindex.py [--data DIR] [--recipe NAME] [--report FILE]``.

Uploads every SHREC'07 watertight mesh (20 classes × 6) into a fresh server
(two workers, the shipped words, recipe ``bag``), measures leave-one-out class
retrieval through ``POST .../search`` by shape id (mAP and nearest-neighbour
accuracy), re-indexes the collection with ``POST .../vocabulary`` and measures
again, then re-indexes it to the default recipe, or to ``--recipe`` (composed from
the stored samples and parts, nothing described again) and measures once more. Uses
:mod:`vhks.client`; asserts nothing. Without the meshes (``--data`` or
``VHKS_DATA``) it says so and stops.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from service.testing import LiveServer
from vhks.client import Client
from vhks.evaluation.metrics import average_precision
from vhks.evaluation.report import Report, add_report_option, default_report_path, script_argv
from vhks.recipe import DEFAULT_RECIPE, RECIPES


def class_retrieval(client: Client, labels: dict[int, str]) -> tuple[float, float]:
    """Leave-one-out mAP and nearest-neighbour accuracy, in %, over every stored shape."""
    precisions, nearest = [], []
    for shape_id, label in labels.items():
        hits = client.search("classes", shape_id=shape_id, k=len(labels), exclude_self=True)
        relevant = np.array([labels[hit["id"]] == label for hit in hits])
        precisions.append(average_precision(relevant))
        nearest.append(bool(relevant[0]))
    return 100 * float(np.mean(precisions)), 100 * float(np.mean(nearest))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument(
        "--recipe", default=DEFAULT_RECIPE, choices=list(RECIPES), help="the last re-index's recipe"
    )
    add_report_option(parser, "reindex")
    args = parser.parse_args(argv)
    meshes = sorted(Path(args.data, "shrec07_watertight").glob("*/*.ply"))
    if not meshes:
        print(f"no SHREC'07 meshes under {args.data}; nothing measured", file=sys.stderr)
        return 0
    path = args.report
    if args.recipe != DEFAULT_RECIPE and path == str(default_report_path("reindex")):
        path = str(default_report_path(f"reindex-{args.recipe}"))  # keep the default's report
    report = Report("Re-indexing with the collection's own words", path, script_argv(argv))
    with tempfile.TemporaryDirectory() as folder:
        server = LiveServer(Path(folder)).start()
        try:
            with Client(server.url) as client:
                client.create_collection("classes", {"recipe": "bag"})
                labels = {}
                jobs = []
                for path in meshes:
                    accepted = client.upload("classes", path)
                    labels[accepted["shape"]["id"]] = path.parent.name
                    jobs.append(accepted["job"]["id"])
                for job_id in jobs:
                    client.wait_job(job_id, timeout=3600)
                indexed = client.shapes("classes", state="indexed")
                labels = {shape["id"]: labels[shape["id"]] for shape in indexed}
                shipped = class_retrieval(client, labels)
                started = time.perf_counter()
                job = client.reindex("classes")
                finished = client.wait_job(job["id"], timeout=3600)
                seconds = time.perf_counter() - started
                own = class_retrieval(client, labels)
                started = time.perf_counter()
                switch = client.reindex("classes", recipe=args.recipe)
                switched = client.wait_job(switch["id"], timeout=3600)
                switch_seconds = time.perf_counter() - started
                switched_maps = class_retrieval(client, labels)
        finally:
            server.stop()
    report.add(
        "\n".join(
            [
                f"{len(labels)} SHREC'07 watertight meshes in 20 classes, leave-one-out through "
                "the HTTP API (search by shape id, the query left out).",
                "",
                "| recipe | words | mAP % | nearest neighbour % |",
                "|---|---|---|---|",
                f"| bag | shipped (default) | {shipped[0]:.1f} | {shipped[1]:.1f} |",
                f"| bag | fitted to the collection (re-index) | {own[0]:.1f} | {own[1]:.1f} |",
                f"| {args.recipe} (re-index naming it) | fitted to the collection "
                f"| {switched_maps[0]:.1f} | {switched_maps[1]:.1f} |",
                "",
                f"The re-index job {finished['state']} in {seconds:.1f} s "
                f"({finished['seconds']:.1f} s in its worker); the one switching to "
                f"`{args.recipe}` "
                f"{switched['state']} in {switch_seconds:.1f} s ({switched['seconds']:.1f} s "
                "in its worker), from the stored samples.",
            ]
        )
    )
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
