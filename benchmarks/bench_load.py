"""A bounded load run with Locust against a real server: throughput, latency, errors, losses.

Run ``python benchmarks/bench_load.py [--users 16] [--seconds 60] [--report FILE]``
(needs the ``load`` extra: ``pip install 'vhks[load]'``).

A fresh server (two workers) gets a collection seeded with a few shapes; Locust
then runs headless for ``--seconds`` with ``--users`` clients of
``benchmarks/locustfile.py`` (searches by vector and by id, listings, uploads of
small boxes, health checks). Afterwards every upload Locust saw accepted must be
indexed. The report gives requests per second, p50/p99 by request kind, failures
and lost uploads; it asserts nothing. Clients and server share the machine.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import trimesh

from service.testing import LiveServer
from vhks.evaluation.report import Report, add_report_option, script_argv

HERE = Path(__file__).resolve().parent
SEEDED = 8


def _seed(client, collection: str) -> None:
    client.post("/v1/collections", json={"name": collection, "config": {"target_voxels": 2000}})
    for i in range(SEEDED):
        mesh = trimesh.creation.box((1.0 + 0.1 * i, 1.0, 0.5)).export(file_type="stl")
        reply = client.post(
            f"/v1/collections/{collection}/shapes?wait=true", files={"file": (f"{i}.stl", mesh)}
        )
        reply.raise_for_status()


def _lost(client, collection: str, accepted: list[int], timeout: float = 600) -> list[int]:
    """Accepted shapes that are not indexed once their jobs have had ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    pending = set(accepted)
    while pending and time.monotonic() < deadline:
        for shape_id in sorted(pending):
            shape = client.get(f"/v1/collections/{collection}/shapes/{shape_id}")
            if shape.status_code == 200 and shape.json()["state"] == "indexed":
                pending.discard(shape_id)
        time.sleep(1)
    return sorted(pending)


def _stats_table(stats_csv: Path) -> tuple[list[str], dict]:
    rows = list(csv.DictReader(stats_csv.open()))
    lines = [
        "| request | count | failures | req/s | p50 ms | p99 ms |",
        "|---|---|---|---|---|---|",
    ]
    total = {}
    for row in rows:
        name = "all" if row["Name"] == "Aggregated" else f"{row['Type']} {row['Name']}"
        lines.append(
            f"| {name} | {row['Request Count']} | {row['Failure Count']} | "
            f"{float(row['Requests/s']):.1f} | {row['50%']} | {row['99%']} |"
        )
        if row["Name"] == "Aggregated":
            total = row
    return lines, total


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--users", type=int, default=16)
    parser.add_argument("--seconds", type=int, default=60)
    add_report_option(parser, "load")
    args = parser.parse_args(argv)
    report = Report("Load run (Locust)", args.report, script_argv(argv))
    collection = "load"
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        server = LiveServer(folder / "data").start()
        try:
            with server.client() as client:
                _seed(client, collection)
                env = os.environ | {
                    "VHKS_LOAD_COLLECTION": collection,
                    "VHKS_LOAD_SEEDED": str(SEEDED),
                    "VHKS_LOAD_ACCEPTED": str(folder / "accepted.json"),
                }
                command = [
                    sys.executable, "-m", "locust", "-f", str(HERE / "locustfile.py"),
                    "--headless", "--users", str(args.users), "--spawn-rate", str(args.users),
                    "--run-time", f"{args.seconds}s", "--host", server.url,
                    "--csv", str(folder / "load"), "--only-summary", "--loglevel", "WARNING",
                ]  # fmt: skip
                subprocess.run(command, env=env, check=False, capture_output=True)
                accepted = json.loads((folder / "accepted.json").read_text())
                lost = _lost(client, collection, accepted)
            lines, total = _stats_table(folder / "load_stats.csv")
        finally:
            server.stop()
    report.add(
        "\n".join(
            [
                f"{args.users} Locust users for {args.seconds} s against one server (two "
                f"workers), a collection seeded with {SEEDED} shapes.",
                "",
                *lines,
                "",
                f"- throughput: {float(total.get('Requests/s', 0)):.0f} requests/s; "
                f"failures: {total.get('Failure Count', '?')}",
                f"- uploads accepted: {len(accepted)}; not indexed afterwards (lost): {len(lost)}",
            ]
        )
    )
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
