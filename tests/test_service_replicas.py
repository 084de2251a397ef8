"""Several replicas over one PostgreSQL database: they follow each other, share the jobs,
and take over those of a replica that died."""

from __future__ import annotations

import time

import pytest
import trimesh

from vhks.recipe import DEFAULT_DIM

from live_server import LiveServer, mesh_bytes, sample_shapes

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}
STALENESS_S = 1.0
"""What the other replicas may lag behind a commit."""


def _replicas(tmp_path, url: str, count: int, env: dict | None = None) -> list[LiveServer]:
    shared = {
        "VHKS_DATABASE_URL": url,
        "VHKS_BLOB_STORE": str(tmp_path / "blobs"),
        "VHKS_WORKERS": "1",
        "VHKS_REPLICA_LEASE_S": "3",
    } | (env or {})
    return [LiveServer(tmp_path / f"replica-{i}", shared) for i in range(count)]


def _until(probe, timeout: float) -> float:
    """Seconds until ``probe()`` is true; fails after ``timeout``."""
    start = time.monotonic()
    while not probe():
        if time.monotonic() - start > timeout:
            raise AssertionError(f"not reached within {timeout} s")
        time.sleep(0.02)
    return time.monotonic() - start


def _found(client, collection: str, shape_id: int) -> bool:
    reply = client.post(f"/v1/collections/{collection}/search", json={"shape_id": shape_id})
    return reply.status_code == 200 and any(r["id"] == shape_id for r in reply.json()["results"])


def _finished(client, job_ids, timeout: float = 180) -> list[dict]:
    jobs: list[dict] = []

    def done() -> bool:
        jobs[:] = [client.get(f"/v1/jobs/{job_id}").json() for job_id in job_ids]
        return all(job["state"] in ("succeeded", "failed") for job in jobs)

    _until(done, timeout)
    return jobs


def _boxes(count: int) -> list[bytes]:
    return [mesh_bytes(trimesh.creation.box((1.0, 1.0 + i / 7, 2.0))) for i in range(count)]


def test_alembic_on_postgresql_equals_the_models_and_round_trips(postgres) -> None:
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    from alembic import command
    from service.db.migrate import alembic_config, upgrade
    from service.db.models import Base
    from service.db.session import make_engine

    url = postgres("migrations")
    upgrade(url)
    command.downgrade(alembic_config(url), "base")
    upgrade(url)
    engine = make_engine(url)
    with engine.connect() as connection:
        assert compare_metadata(MigrationContext.configure(connection), Base.metadata) == []
    engine.dispose()


def test_a_change_on_one_replica_is_searchable_on_the_other_within_a_second(
    postgres, tmp_path
) -> None:
    a, b = _replicas(tmp_path, postgres("follow"), 2)
    a.start()
    b.start()
    try:
        with a.client() as on_a, b.client() as on_b:
            assert on_a.post("/v1/collections", json={"name": "f", "config": SMALL}).is_success
            _until(lambda: on_b.get("/v1/collections/f").status_code == 200, STALENESS_S)
            reply = on_a.post(
                "/v1/collections/f/shapes?wait=true",
                files={"file": ("box.stl", _boxes(1)[0])},
                data={"metadata": '{"color": "red"}'},
            )
            assert reply.status_code == 201, reply.text
            shape_id = reply.json()["shape"]["id"]
            assert _until(lambda: _found(on_b, "f", shape_id), STALENESS_S) < STALENESS_S

            patched = on_a.patch(f"/v1/collections/f/shapes/{shape_id}",
                                 json={"metadata": {"color": "blue"}})  # fmt: skip
            assert patched.status_code == 200, patched.text

            def blue_on_b() -> bool:
                body = {"shape_id": shape_id, "filter": {"color": "blue"}}
                results = on_b.post("/v1/collections/f/search", json=body).json()["results"]
                return [r["id"] for r in results] == [shape_id]

            _until(blue_on_b, STALENESS_S)

            assert on_b.delete(f"/v1/collections/f/shapes/{shape_id}").status_code == 204
            vector = on_b.get(f"/v1/collections/f/shapes/{shape_id}/features")
            assert vector.status_code == 404

            def gone_on_a() -> bool:
                reply = on_a.post("/v1/collections/f/search", json={"vector": [0.01] * DEFAULT_DIM})
                return shape_id not in [r["id"] for r in reply.json()["results"]]

            _until(gone_on_a, STALENESS_S)
            assert on_b.delete("/v1/collections/f").status_code == 204
            _until(lambda: on_a.get("/v1/collections/f").status_code == 404, STALENESS_S)
    finally:
        a.stop()
        b.stop()


def test_a_replica_that_starts_late_catches_up_and_says_so(postgres, tmp_path) -> None:
    a, b = _replicas(tmp_path, postgres("late"), 2)
    a.start()
    try:
        with a.client() as on_a:
            on_a.post("/v1/collections", json={"name": "late", "config": SMALL})
            ids = []
            for data in _boxes(2):
                reply = on_a.post("/v1/collections/late/shapes?wait=true",
                                  files={"file": ("b.stl", data)})  # fmt: skip
                ids.append(reply.json()["shape"]["id"])
        b.start()  # ready only once it has loaded and caught up
        with b.client() as on_b:
            ready = on_b.get("/readyz").json()
            assert ready["checks"]["changes"] is True and ready["status"] == "ready"
            assert all(_found(on_b, "late", shape_id) for shape_id in ids)
    finally:
        a.stop()
        b.stop()


def test_replicas_share_the_jobs_and_run_each_once(postgres, tmp_path) -> None:
    a, b = _replicas(tmp_path, postgres("share"), 2)
    a.start()
    b.start()
    try:
        with a.client() as on_a, b.client() as on_b:
            on_a.post("/v1/collections", json={"name": "s", "config": SMALL})
            _until(lambda: on_b.get("/v1/collections/s").status_code == 200, STALENESS_S)
            accepted = []
            for i, data in enumerate(_boxes(8)):
                on = on_a if i % 2 else on_b
                reply = on.post("/v1/collections/s/shapes", files={"file": (f"{i}.stl", data)})
                assert reply.status_code == 202, reply.text
                accepted.append(reply.json()["job"]["id"])
            jobs = _finished(on_a, accepted)
            assert [job["state"] for job in jobs] == ["succeeded"] * 8
            assert [job["attempts"] for job in jobs] == [1] * 8  # no job ran twice
            for on in (on_a, on_b):
                counts = _counts_when_followed(on, "s", 8)
                assert counts == {"pending": 0, "indexed": 8, "failed": 0, "total": 8}
    finally:
        a.stop()
        b.stop()


def _counts_when_followed(client, collection: str, indexed: int) -> dict:
    def complete() -> bool:
        body = {"vector": [0.01] * DEFAULT_DIM, "k": 100}
        reply = client.post(f"/v1/collections/{collection}/search", json=body)
        return len(reply.json()["results"]) == indexed

    _until(complete, STALENESS_S)
    return client.get(f"/v1/collections/{collection}").json()["counts"]


def test_the_jobs_of_a_replica_killed_9_run_on_the_other_exactly_once(postgres, tmp_path) -> None:
    a, b = _replicas(tmp_path, postgres("takeover"), 2)
    a.start()
    shapes = {name: mesh_bytes(mesh) for name, mesh in sample_shapes().items()}
    try:
        with a.client() as on_a:
            on_a.post("/v1/collections", json={"name": "t", "config": {"k_max": 60}})
            accepted = {}
            for name, data in shapes.items():
                reply = on_a.post("/v1/collections/t/shapes", files={"file": (f"{name}.stl", data)})
                accepted[name] = reply.json()
            _until(lambda: on_a.get("/v1/jobs", params={"state": "running"}).json()["items"], 60)
        a.kill()  # one job running under its claim, the others queued
        b.start()
        with b.client() as on_b:
            jobs = _finished(on_b, [r["job"]["id"] for r in accepted.values()])
            assert [job["state"] for job in jobs] == ["succeeded"] * len(shapes)
            a.start()  # everything up again: each upload indexed exactly once
            with a.client() as on_a:
                for on in (on_a, on_b):
                    counts = _counts_when_followed(on, "t", len(shapes))
                    assert counts["indexed"] == counts["total"] == len(shapes)
                for name, reply in accepted.items():
                    again = on_a.post("/v1/collections/t/shapes",
                                      files={"file": (f"{name}.stl", shapes[name])})  # fmt: skip
                    assert again.status_code == 200
                    assert again.json()["shape"]["id"] == reply["shape"]["id"]
    finally:
        a.stop()
        b.stop()


def test_a_dask_worker_killed_9_mid_job_is_retried_and_the_job_succeeds(
    postgres, dask_cluster, tmp_path
) -> None:
    env = {"VHKS_EXECUTOR": "dask", "VHKS_DASK_SCHEDULER": dask_cluster.address}
    (server,) = _replicas(tmp_path, postgres("dask_kill"), 1, env)
    server.start()
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "d", "config": {"k_max": 60}})
            blob = mesh_bytes(sample_shapes()["blob"])
            reply = client.post("/v1/collections/d/shapes", files={"file": ("blob.stl", blob)})
            job_id = reply.json()["job"]["id"]
            _until(lambda: client.get(f"/v1/jobs/{job_id}").json()["state"] == "running", 60)
            time.sleep(0.5)  # on a worker now
            assert dask_cluster.kill_workers()
            (job,) = _finished(client, [job_id])
            assert job["state"] == "succeeded", job
            assert _found(client, "d", reply.json()["shape"]["id"])
    finally:
        server.stop()
        _until(lambda: len(dask_cluster.worker_pids()) == dask_cluster.workers, 60)


def test_replicas_migrating_an_empty_database_at_once_all_succeed(postgres) -> None:
    import subprocess
    import sys

    url = postgres("together")
    code = f"from service.db.migrate import upgrade; upgrade({url!r})"
    starts = [subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE)
              for _ in range(4)]  # fmt: skip
    errors = [start.communicate(timeout=120)[1] for start in starts]
    assert [start.returncode for start in starts] == [0] * 4, errors[-1].decode()[-2000:]
