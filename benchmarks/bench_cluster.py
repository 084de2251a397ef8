"""The cluster parts measured on one machine: Dask's overhead per job, scaling, replicas.

Run ``python benchmarks/bench_cluster.py [--data DIR] [--rebuild 100000,1000000]
[--limit N] [--report FILE]``.

- **Ingestion**: the TOSCA-5k meshes uploaded through the API into a fresh server
  on PostgreSQL (the pgserver wheel), jobs on the local process pool with 2 workers,
  then on a Dask cluster of 2 and of 1 one-thread workers (same machine); SQLite with
  the local pool for reference. Wall time from the first upload to the last job done.
- **Executors alone**: the same ingest tasks submitted at once to a local pool of 2 and
  to a Dask cluster of 2, without the API: Dask's overhead per job.
- **Search**: searches by shape id from 4 client threads, against one replica and
  spread over two (same database), p50 / p99 latency and throughput.
- **Staleness**: a metadata change committed on replica A (its reply received) until a
  filtered search on replica B returns it, p50 / p99 / max.
- **Start-up**: the time a replica takes to rebuild its indexes from PostgreSQL, with
  synthetic bags (64 float32 each) for the given numbers of stored shapes.

Asserts nothing. Without the meshes (``--data`` or ``VHKS_DATA``) it says so and stops.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from service.testing import DaskCluster, LiveServer, PostgresServer
from vhks.client import Client
from vhks.evaluation.report import Report, add_report_option, script_argv

BIG = 1000
"""Id of the synthetic collection (the migrations create ``default`` with id 1)."""
SEARCHES = 400
CHANGES = 60


def ingest(env: dict, folder: Path, meshes: list[Path]) -> tuple[float, int, float]:
    """Seconds from the first upload to the last job done, shapes indexed, and the jobs'
    summed seconds (claim to outcome)."""
    server = LiveServer(folder, env).start()
    try:
        with Client(server.url, timeout=600) as client:
            client.create_collection("tosca")
            started = time.perf_counter()
            jobs = [client.upload("tosca", path)["job"]["id"] for path in meshes]
            done = [client.wait_job(job_id, timeout=3600) for job_id in jobs]
            seconds = time.perf_counter() - started
            indexed = [job["state"] for job in done].count("succeeded")
            return seconds, indexed, sum(job["seconds"] or 0.0 for job in done)
    finally:
        server.stop()


def ingest_tasks(meshes: list[Path]) -> list:
    """The ingest task of each mesh, as the dispatcher builds it (default collection)."""
    from service.config import CollectionConfig
    from service.tasks import IngestTask
    from service.vocabularies import default_vocabulary_bytes

    config = CollectionConfig().model_dump()
    words = default_vocabulary_bytes()
    return [
        IngestTask(path.read_bytes(), path.suffix[1:], config, words, config["sample_size"], 300)
        for path in meshes
    ]


def executor_seconds(executor, tasks: list) -> float:
    """Seconds to run every task on an executor, all submitted at once (after a warm-up)."""
    from service import worker

    for future in [executor.submit(worker.run, task) for task in tasks[:2]]:
        future.result()
    started = time.perf_counter()
    for future in [executor.submit(worker.run, task) for task in tasks]:
        future.result()
    return time.perf_counter() - started


def search_load(urls: list[str], shape_ids: list[int], threads: int = 4) -> dict:
    """Latency percentiles (ms) and throughput of searches by id spread over ``urls``."""
    latencies: list[float] = []
    lock = threading.Lock()

    def run(worker: int) -> None:
        clients = [Client(url) for url in urls]
        mine = []
        for i in range(worker, SEARCHES, threads):
            client = clients[i % len(clients)]
            start = time.perf_counter()
            client.search("tosca", shape_id=shape_ids[i % len(shape_ids)], k=10)
            mine.append(1000 * (time.perf_counter() - start))
        for client in clients:
            client.close()
        with lock:
            latencies.extend(mine)

    started = time.perf_counter()
    workers = [threading.Thread(target=run, args=(i,)) for i in range(threads)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    seconds = time.perf_counter() - started
    return {
        "p50": float(np.percentile(latencies, 50)),
        "p99": float(np.percentile(latencies, 99)),
        "rps": len(latencies) / seconds,
    }


def staleness(a: Client, b: Client, shape_ids: list[int]) -> list[float]:
    """Seconds from a metadata change committed on A until B's search shows it."""
    delays = []
    rng = np.random.default_rng(0)
    for i in range(CHANGES):
        time.sleep(rng.uniform(0, 0.25))  # changes at any phase of B's polls
        shape_id = shape_ids[i % len(shape_ids)]
        tag = f"t{i}"
        a.patch_shape("tosca", shape_id, metadata={"tag": tag})
        committed = time.perf_counter()
        while True:
            hits = b.search("tosca", shape_id=shape_id, k=1, filter={"tag": tag})
            if hits:
                break
            if time.perf_counter() - committed > 10:
                raise RuntimeError(f"change {i} not seen on B within 10 s")
            time.sleep(0.005)
        delays.append(time.perf_counter() - committed)
    return delays


def rebuild_seconds(url: str, shapes: int) -> float:
    """Seconds :meth:`IndexRegistry.load` takes over ``shapes`` stored bags."""
    from sqlalchemy import insert

    from service.db.migrate import upgrade
    from service.db.models import Collection, Feature, Shape
    from service.db.session import make_engine, make_session_factory
    from service.index import IndexRegistry

    upgrade(url)
    engine = make_engine(url)
    rng = np.random.default_rng(0)
    with engine.begin() as connection:
        connection.execute(insert(Collection), [{"id": BIG, "name": "big", "config": {}}])
    batch = 20_000
    for first in range(0, shapes, batch):
        ids = range(first + 1, min(first + batch, shapes) + 1)
        bags = rng.random((len(ids), 64), dtype=np.float32)
        bags /= bags.sum(axis=1, keepdims=True)
        with engine.begin() as connection:
            connection.execute(insert(Shape), [
                {"id": i, "collection_id": BIG, "sha256": f"{i:064x}", "name": f"s{i}.ply",
                 "format": "ply", "size_bytes": 1, "metadata_": {"n": i}, "state": "indexed"}
                for i in ids
            ])  # fmt: skip
            connection.execute(insert(Feature), [
                {"shape_id": i, "collection_id": BIG, "bag": bag.tobytes(), "dim": 64,
                 "sample_descriptors": b"", "sample_weights": b"", "sample_size": 0,
                 "descriptor_dim": 6}
                for i, bag in zip(ids, bags, strict=True)
            ])  # fmt: skip
    indexes = IndexRegistry()
    sessions = make_session_factory(engine)
    started = time.perf_counter()
    with sessions() as session:
        loaded = indexes.load(session)
    seconds = time.perf_counter() - started
    engine.dispose()
    assert loaded == shapes
    return seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("VHKS_DATA", "../shared/data/meshes"))
    parser.add_argument("--rebuild", default="100000,1000000", help="stored shapes to rebuild")
    parser.add_argument("--limit", type=int, default=0, help="use the first N meshes (0: all)")
    add_report_option(parser, "cluster")
    args = parser.parse_args(argv)
    meshes = sorted(Path(args.data, "tosca_5k").glob("*/*.ply"))
    meshes = meshes[: args.limit or None]
    if not meshes:
        print(f"no TOSCA-5k meshes under {args.data}; nothing measured", file=sys.stderr)
        return 0
    report = Report("The cluster parts on one machine", args.report, script_argv(argv))
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        pg = PostgresServer(root / "postgres").start()
        database = pg.database
        rows = []
        runs = [
            ("SQLite, local pool of 2", {"VHKS_WORKERS": "2"}, None),
            ("PostgreSQL, local pool of 2", {"VHKS_WORKERS": "2"}, "pg"),
            ("PostgreSQL, Dask, 2 workers", {}, 2),
            ("PostgreSQL, Dask, 1 worker", {}, 1),
        ]
        for label, env, backend in runs:
            cluster = None
            env = dict(env)
            if backend is not None:
                env["VHKS_DATABASE_URL"] = database()
            if isinstance(backend, int):
                cluster = DaskCluster(workers=backend, memory_limit="4GiB").start()
                env |= {"VHKS_EXECUTOR": "dask", "VHKS_DASK_SCHEDULER": cluster.address}
            try:
                seconds, indexed, in_jobs = ingest(env, root / label.replace(" ", "_"), meshes)
            finally:
                if cluster is not None:
                    cluster.stop()
            rows.append((label, seconds, indexed, in_jobs))
            print(f"{label}: {seconds:.1f} s, {indexed} indexed, jobs {in_jobs:.1f} s",
                  file=sys.stderr)  # fmt: skip

        from service.executor import DaskExecutor, ProcessExecutor

        tasks = ingest_tasks(meshes)
        pool = ProcessExecutor(2, 4096)
        on_pool = executor_seconds(pool, tasks)
        pool.shutdown()
        cluster = DaskCluster(workers=2, memory_limit="4GiB").start()
        dask = DaskExecutor(cluster.address)
        on_dask = executor_seconds(dask, tasks)
        dask.shutdown()
        cluster.stop()
        print(f"executors alone: pool {on_pool:.1f} s, Dask {on_dask:.1f} s", file=sys.stderr)

        shared = {
            "VHKS_DATABASE_URL": database(),
            "VHKS_BLOB_STORE": str(root / "blobs"),
            "VHKS_WORKERS": "2",
        }
        a = LiveServer(root / "a", shared).start()
        b = LiveServer(root / "b", shared).start()
        try:
            with Client(a.url, timeout=600) as on_a, Client(b.url) as on_b:
                on_a.create_collection("tosca")
                jobs = [on_a.upload("tosca", path) for path in meshes]
                for accepted in jobs:
                    on_a.wait_job(accepted["job"]["id"], timeout=3600)
                ids = [accepted["shape"]["id"] for accepted in jobs]
                time.sleep(1)
                one = search_load([a.url], ids)
                two = search_load([a.url, b.url], ids)
                delays = staleness(on_a, on_b, ids)
            print(f"search one {one}, two {two}; staleness max {max(delays):.3f} s",
                  file=sys.stderr)  # fmt: skip
        finally:
            a.stop()
            b.stop()

        rebuilds = []
        for count in [int(n) for n in args.rebuild.split(",") if n]:
            rebuilds.append((count, rebuild_seconds(database(), count)))
            print(f"rebuild of {count}: {rebuilds[-1][1]:.1f} s", file=sys.stderr)
        pg.stop()

    base = rows[1][1]
    lines = [
        f"{len(meshes)} TOSCA-5k meshes uploaded through the API (default collection "
        "settings), wall time from the first upload to the last job done; the ratio is "
        "against the local pool on the same database.",
        "",
        "| store, executor | seconds | shapes/min | indexed | ratio | job seconds, summed |",
        "|---|---|---|---|---|---|",
    ]
    for label, seconds, indexed, in_jobs in rows:
        rate = 60 * indexed / seconds
        lines.append(
            f"| {label} | {seconds:.1f} | {rate:.0f} | {indexed} | {seconds / base:.2f} "
            f"| {in_jobs:.0f} |"
        )
    dask_two, dask_one = rows[2][1], rows[3][1]
    lines += [
        "",
        f"Through the API, Dask against the local pool: {100 * (dask_two / base - 1):+.1f} % "
        f"of the wall time; 1 → 2 Dask workers: {dask_one / dask_two:.2f}× faster "
        f"(this machine has {os.cpu_count()} cores; the API, the database, the scheduler and "
        "the nannies share them, and with Dask the upload checks run on the same two workers "
        "while the local pool has a query process of its own).",
        "",
        f"The executors alone (the same {len(meshes)} ingest tasks submitted at once, no API): "
        f"local pool of 2 {on_pool:.1f} s, Dask cluster of 2 {on_dask:.1f} s: "
        f"**{100 * (on_dask / on_pool - 1):+.1f} %** per job for Dask.",
        "",
        f"Searches by shape id (k = 10), {SEARCHES} from 4 client threads, PostgreSQL store:",
        "",
        "| replicas | p50 ms | p99 ms | searches/s |",
        "|---|---|---|---|",
        f"| one | {one['p50']:.1f} | {one['p99']:.1f} | {one['rps']:.0f} |",
        f"| two, alternating | {two['p50']:.1f} | {two['p99']:.1f} | {two['rps']:.0f} |",
        "",
        f"Staleness over {CHANGES} metadata changes (PATCH on A answered → a filtered search "
        f"on B returns the shape; B polls every 0.25 s): p50 "
        f"{1000 * statistics.median(delays):.0f} ms, p99 "
        f"{1000 * float(np.percentile(delays, 99)):.0f} ms, max {1000 * max(delays):.0f} ms.",
    ]
    if rebuilds:
        lines += [
            "",
            "Index rebuild at start (a replica loading every bag from PostgreSQL; synthetic "
            "64-float bags):",
            "",
            "| stored shapes | seconds |",
            "|---|---|",
            *[f"| {count:,} | {seconds:.1f} |" for count, seconds in rebuilds],
        ]
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
