"""Benchmark of the service: ingestion throughput and search latency over real HTTP.

Run ``make bench`` or ``python benchmarks/bench_service.py [--data DIR] [--report FILE]``.

* Ingestion: every TOSCA-5k mesh of the data folder uploaded to a fresh server
  with 2 worker processes; shapes per minute from the first upload to the last
  job's success (uploads, validation, description, encoding, storage, indexing).
* Search: 1k, 10k and 100k stored vectors (inserted directly into the database,
  random distributions of the default recipe's length, or of each of ``--dims``),
  then ``POST .../search`` by vector and by shape id from one client (latency
  p50/p99; a server per length at once, the client's requests taken by the lengths in
  turns of 25, so that their p50s share the host's slow spells and compare) and from 16
  concurrent clients, each its own process, one server at a time (latency and
  requests per second). Client-side wall-clock times on localhost: the clients
  share the machine's cores with the server. ``--codes on,off`` measures each
  setting with and without the 8-bit codes of large indexes.

Prints markdown tables and writes them as a report (date, machine, commit and
command in its header) to ``--report``, by default ``docs/results/service.md``;
asserts nothing. Without the meshes (``--data`` or
``VHKS_DATA``, default ``../shared/data/meshes``) the ingestion part is skipped.
"""

from __future__ import annotations

import argparse
import contextlib
import multiprocessing
import os
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np
from sqlalchemy import insert

from service.db.migrate import upgrade
from service.db.models import Feature, Shape
from service.db.session import make_engine
from service.index import CODES_FROM
from service.testing import LiveServer
from vhks.client import Client
from vhks.evaluation.report import Report, add_report_option, script_argv
from vhks.recipe import DEFAULT_DIM

DIM = DEFAULT_DIM
"""Length of the stored vectors: the default recipe's with the shipped words."""
WARM_UP = 300
"""Searches run before each measurement (the first few hundred are slower)."""
TURN = 25
"""Requests one client sends a server before the next length's turn: the first of a turn
finds the caches holding another server's data, the rest their own, as back to back."""
CLIENT_START_S = 2.0
"""Seconds given to the client processes to start before they all begin."""


def percentiles(seconds: list[float]) -> tuple[float, float]:
    """p50 and p99 in milliseconds."""
    values = np.asarray(seconds) * 1e3
    return float(np.percentile(values, 50)), float(np.percentile(values, 99))


def ingestion(data: Path, workers: int) -> str:
    """Upload every TOSCA-5k mesh and time until all are indexed."""
    meshes = sorted((data / "tosca_5k").glob("*/*.ply"))
    if not meshes:
        return "Ingestion: no TOSCA-5k meshes found; skipped.\n"
    with tempfile.TemporaryDirectory() as folder:
        server = LiveServer(Path(folder), {"VHKS_WORKERS": str(workers)}).start()
        try:
            with Client(server.url) as client:
                started = time.perf_counter()
                jobs = [client.upload("default", path)["job"]["id"] for path in meshes]
                uploaded = time.perf_counter() - started
                states = [client.wait_job(job_id, timeout=3600) for job_id in jobs]
                elapsed = time.perf_counter() - started
                seconds = [job["seconds"] for job in states if job["seconds"] is not None]
        finally:
            server.stop()
    succeeded = sum(job["state"] == "succeeded" for job in states)
    return (
        f"Ingestion ({workers} workers, {len(meshes)} TOSCA-5k meshes): "
        f"{succeeded} indexed in {elapsed:.1f} s = **{60 * succeeded / elapsed:.1f} shapes/min** "
        f"(uploads {uploaded:.1f} s; describe per shape in a worker: median "
        f"{np.median(seconds):.2f} s, range {min(seconds):.2f}–{max(seconds):.2f} s)\n"
    )


def fill_database(folder: Path, count: int, seed: int = 0, dim: int = DIM) -> None:
    """Migrate a fresh database and insert ``count`` shapes with random ``dim`` vectors into
    ``default``."""
    url = f"sqlite:///{folder / 'vhks.db'}"
    upgrade(url)
    rng = np.random.default_rng(seed)
    bags = rng.dirichlet(np.full(dim, 0.3), size=count).astype(np.float32)
    engine = make_engine(url)
    with engine.begin() as connection:
        for start in range(0, count, 10_000):
            stop = min(start + 10_000, count)
            shapes = [
                {
                    "id": i + 1,
                    "collection_id": 1,
                    "sha256": f"{i:064x}",
                    "name": f"shape{i}.ply",
                    "format": "ply",
                    "size_bytes": 0,
                    "metadata": {},
                    "state": "indexed",
                }
                for i in range(start, stop)
            ]
            connection.execute(insert(Shape.__table__), shapes)
            features = [
                {
                    "shape_id": i + 1,
                    "collection_id": 1,
                    "bag": bags[i].tobytes(),
                    "dim": dim,
                    "sample_descriptors": b"",
                    "sample_weights": b"",
                    "sample_size": 0,
                    "descriptor_dim": 6,
                }
                for i in range(start, stop)
            ]
            connection.execute(insert(Feature.__table__), features)
    engine.dispose()


def _queries(
    kind: str, count: int, size: int, rng: np.random.Generator, dim: int = DIM
) -> list[dict]:
    if kind == "vector":
        return [
            {"vector": bag.tolist(), "k": 10}
            for bag in rng.dirichlet(np.full(dim, 0.3), size=count)
        ]
    return [{"shape_id": int(i), "k": 10} for i in rng.integers(1, size + 1, size=count)]


def _timed(client: httpx.Client, bodies: list[dict], out: list[float]) -> None:
    for body in bodies:
        started = time.perf_counter()
        reply = client.post("/v1/collections/default/search", json=body)
        out.append(time.perf_counter() - started)
        reply.raise_for_status()


def search_latency(
    size: int,
    requests: int,
    clients: int,
    dims: list[int],
    threads: int = 0,
    codes: bool = True,
) -> list[str]:
    """Rows of the latency table for one database size, search threads and whether the index
    may scan 8-bit codes first (the default) or only the vectors, for each vector length.

    A server per length runs at once; one client's searches go to them in turns of
    [`TURN`][bench_service.TURN] requests, so that the host's slow spells weigh on every
    length alike and their p50s compare. Concurrent clients then measure each server on its own.
    """
    rng = np.random.default_rng(size)
    environment = {"VHKS_SEARCH_THREADS": str(threads)}
    if not codes:
        environment["VHKS_SEARCH_CODES_FROM"] = "0"
    with contextlib.ExitStack() as stack:
        servers = {}
        for dim in dims:
            folder = Path(stack.enter_context(tempfile.TemporaryDirectory()))
            fill_database(folder, size, dim=dim)
            servers[dim] = LiveServer(folder, environment).start()
            stack.callback(servers[dim].stop)
        rows = {dim: [] for dim in dims}
        for kind in ("vector", "id"):
            single = _interleaved(servers, kind, requests, size, rng)
            for dim in dims:
                rows[dim].append(_row(size, dim, threads, codes, kind, 1, single[dim]))
                many, rate = _concurrent(servers[dim].url, kind, requests, clients, size, rng, dim)
                rows[dim].append(_row(size, dim, threads, codes, kind, clients, many, rate))
    return [row for dim in dims for row in rows[dim]]


def _interleaved(
    servers: dict, kind: str, requests: int, size: int, rng: np.random.Generator
) -> dict[int, list[float]]:
    """One client's latencies per vector length, the lengths' requests taken in turn."""
    with contextlib.ExitStack() as stack:
        clients = {dim: stack.enter_context(server.client()) for dim, server in servers.items()}
        bodies = {dim: _queries(kind, WARM_UP + requests, size, rng, dim) for dim in servers}
        seconds: dict[int, list[float]] = {dim: [] for dim in servers}
        for start in range(0, WARM_UP + requests, TURN):  # the first WARM_UP: caches, allocator
            for dim, client in clients.items():
                _timed(client, bodies[dim][start : start + TURN], seconds[dim])
    return {dim: times[WARM_UP:] for dim, times in seconds.items()}


def _concurrent(
    url: str, kind: str, requests: int, clients: int, size: int, rng: np.random.Generator, dim: int
) -> tuple[list[float], float]:
    """Latencies of ``clients`` concurrent clients, and the requests per second of them all."""
    per_client = [_queries(kind, requests // clients, size, rng, dim) for _ in range(clients)]
    with multiprocessing.get_context("fork").Pool(clients) as pool:
        start_at = time.perf_counter() + CLIENT_START_S  # all clients at once
        parts = pool.starmap(_client_run, [(url, b, start_at) for b in per_client])
    elapsed = max(end for end, _ in parts) - start_at
    many = [seconds for _, part in parts for seconds in part]
    return many, len(many) / elapsed


def _row(
    size: int,
    dim: int,
    threads: int,
    codes: bool,
    kind: str,
    clients: int,
    seconds: list[float],
    rate: float | None = None,
) -> str:
    scan = "codes first" if codes and size * dim >= CODES_FROM else "vectors"
    p50, p99 = percentiles(seconds)
    rate = 1 / np.mean(seconds) if rate is None else rate
    return (
        f"| {size:,} | {dim} | {threads or 'per core'} | {scan} | {kind} | {clients} | "
        f"{p50:.2f} | {p99:.2f} | {rate:.0f} |"
    )


def _client_run(url: str, bodies: list[dict], start_at: float) -> tuple[float, list[float]]:
    """One concurrent client, in its own process so that clients share no GIL.

    Starts at ``start_at`` (``time.perf_counter`` is one clock for all processes
    on Linux); returns its end time and its latencies.
    """
    out: list[float] = []
    with httpx.Client(base_url=url, timeout=60) as client:
        _timed(client, bodies[:5], [])  # connection set up
        time.sleep(max(0.0, start_at - time.perf_counter()))
        _timed(client, bodies, out)
    return time.perf_counter(), out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    add_report_option(parser, "service")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--requests", type=int, default=800, help="searches per measurement")
    parser.add_argument("--clients", type=int, default=16)
    parser.add_argument("--skip-ingestion", action="store_true")
    parser.add_argument(
        "--dims",
        default=f"{DIM}",
        help="comma-separated vector lengths to measure search at (64: the bag recipe)",
    )
    parser.add_argument(
        "--search-threads",
        default="0",
        help="comma-separated VHKS_SEARCH_THREADS of the server to measure search with "
        "(0: one per core, the default; 1: one scan, as before the index had slices)",
    )
    parser.add_argument(
        "--codes",
        default="on",
        help="comma-separated: 'on' (the default: a large index scans 8-bit codes first), "
        "'off' (VHKS_SEARCH_CODES_FROM=0: the vectors only), or both",
    )
    args = parser.parse_args(argv)
    report = Report("Service benchmark", args.report, script_argv(argv))
    lines = []
    if not args.skip_ingestion:
        lines.append(ingestion(Path(args.data), args.workers))
    lines += [
        "Search latency (client-side, localhost, k = 10, ms):",
        "",
        "| stored vectors | dim | search threads | scan | query | clients | p50 ms | p99 ms "
        "| requests/s |",
        "|---:|---:|---:|---|---|---:|---:|---:|---:|",
    ]
    for codes in (c.strip() == "on" for c in args.codes.split(",") if c.strip()):
        for threads in (int(t) for t in args.search_threads.split(",") if t):
            dims = [int(d) for d in args.dims.split(",") if d]
            for size in (int(s) for s in args.sizes.split(",") if s):
                lines += search_latency(size, args.requests, args.clients, dims, threads, codes)
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
