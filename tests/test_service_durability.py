"""Crash safety, dead workers, timeouts, API keys, CORS and migrations, against real servers."""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import pytest

from live_server import LiveServer, mesh_bytes, sample_shapes

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}


def _finished(client, job_ids: list[int], timeout: float = 180) -> list[dict]:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        jobs = [client.get(f"/v1/jobs/{job_id}").json() for job_id in job_ids]
        if all(job["state"] in ("succeeded", "failed") for job in jobs):
            return jobs
        time.sleep(0.2)
    raise AssertionError(f"jobs did not finish: {jobs}")


def _wait_for(predicate, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError("condition not reached")


def test_kill_9_loses_no_accepted_upload_and_duplicates_nothing(tmp_path) -> None:
    server = LiveServer(tmp_path / "data").start()
    shapes = {name: mesh_bytes(mesh) for name, mesh in sample_shapes().items()}
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "crash", "config": {"k_max": 60}})
            accepted = {}
            for name, data in shapes.items():
                reply = client.post(
                    "/v1/collections/crash/shapes", files={"file": (f"{name}.stl", data)}
                )
                assert reply.status_code == 202
                accepted[name] = reply.json()
            _wait_for(lambda: client.get("/v1/jobs", params={"state": "running"}).json()["items"])
        server.kill()  # jobs queued and running, workers killed with the server
        server.start()
        with server.client() as client:
            jobs = _finished(client, [a["job"]["id"] for a in accepted.values()])
            assert [job["state"] for job in jobs] == ["succeeded"] * len(shapes)
            collection = client.get("/v1/collections/crash").json()
            assert collection["counts"] == {
                "pending": 0,
                "indexed": len(shapes),
                "failed": 0,
                "total": len(shapes),
            }
            for name, reply in accepted.items():
                shape_id = reply["shape"]["id"]
                found = client.post("/v1/collections/crash/search", json={"shape_id": shape_id})
                results = found.json()["results"]
                assert results[0]["id"] == shape_id and results[0]["distance"] == 0
                assert len({r["id"] for r in results}) == len(results) == len(shapes)
                again = client.post(
                    "/v1/collections/crash/shapes", files={"file": (f"{name}.stl", shapes[name])}
                )
                assert again.status_code == 200 and again.json()["shape"]["id"] == shape_id
    finally:
        server.stop()


def test_a_dead_worker_retries_its_job_and_the_pool_goes_on(tmp_path) -> None:
    server = LiveServer(tmp_path / "data", {"VHKS_WORKERS": "1"}).start()
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "big", "config": {"target_voxels": 40000}})
            reply = client.post(
                "/v1/collections/big/shapes",
                files={"file": ("blob.stl", mesh_bytes(sample_shapes()["blob"]))},
            )
            job_id = reply.json()["job"]["id"]
            _wait_for(lambda: client.get(f"/v1/jobs/{job_id}").json()["state"] == "running")
            time.sleep(0.5)
            for pid in server.worker_pids():
                os.kill(pid, signal.SIGKILL)
            job = _finished(client, [job_id])[0]
            assert job["state"] == "succeeded" and job["attempts"] == 2
            small = client.post(
                "/v1/collections/default/shapes?wait=true",
                files={"file": ("box.stl", mesh_bytes(sample_shapes()["box"]))},
            )
            assert small.status_code == 201
    finally:
        server.stop()


def _heavy_job_fails_then_a_quick_one_runs(server: LiveServer, config: dict) -> dict:
    """Upload a blob into a collection of ``config`` and a box into a small one (both waited)."""
    with server.client() as client:
        client.post("/v1/collections", json={"name": "heavy", "config": config})
        client.post("/v1/collections", json={"name": "quick", "config": SMALL})
        heavy = client.post(
            "/v1/collections/heavy/shapes?wait=true",
            files={"file": ("blob.stl", mesh_bytes(sample_shapes()["blob"]))},
        )
        assert heavy.status_code == 422, heavy.text
        assert heavy.json()["error"]["details"]["shape"]["state"] == "failed"
        quick = client.post(
            "/v1/collections/quick/shapes?wait=true",
            files={"file": ("box.stl", mesh_bytes(sample_shapes()["box"]))},
        )
        assert quick.status_code == 201, quick.text
    return heavy.json()["error"]


def test_a_job_past_its_timeout_fails_and_later_jobs_run(tmp_path) -> None:
    # the heavy job needs ~15 s on one core, the quick one ~0.2 s: wide margins both ways
    server = LiveServer(tmp_path / "data", {"VHKS_JOB_TIMEOUT_S": "2"}).start()
    try:
        error = _heavy_job_fails_then_a_quick_one_runs(server, {"target_voxels": 60000})
        assert error["code"] == "timeout"
    finally:
        server.stop()


def _quick_worker_peak_mib(data_dir) -> int:
    """Peak address space of the workers after one quick job, MiB (~360 here)."""
    server = LiveServer(data_dir).start()
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "quick", "config": SMALL})
            reply = client.post(
                "/v1/collections/quick/shapes?wait=true",
                files={"file": ("box.stl", mesh_bytes(sample_shapes()["box"]))},
            )
            assert reply.status_code == 201, reply.text
        peaks = []
        for pid in server.worker_pids():
            status = Path(f"/proc/{pid}/status").read_text()
            peaks.append(int(status.split("VmPeak:")[1].split()[0]) // 1024)
        return max(peaks)
    finally:
        server.stop()


def test_a_job_over_the_memory_cap_fails_and_later_jobs_run(tmp_path) -> None:
    # the cap leaves a quick job 200 MiB over what it needed on this machine; the
    # heavy one (5e4 cells, 500 pairs) needs over 600 MiB more
    cap = _quick_worker_peak_mib(tmp_path / "probe") + 200
    server = LiveServer(tmp_path / "data", {"VHKS_JOB_MEMORY_MB": str(cap)}).start()
    try:
        big = {"target_voxels": 50_000, "k_max": 500, "truncation_tol": 1e-6}
        error = _heavy_job_fails_then_a_quick_one_runs(server, big)
        assert error["code"] == "memory_exceeded"
    finally:
        server.stop()


def test_api_key_guards_writes_and_cors_answers_allowed_origins(tmp_path) -> None:
    env = {"VHKS_API_KEY": "s3cret", "VHKS_CORS_ORIGINS": "http://app.example"}
    server = LiveServer(tmp_path / "data", env).start()
    box = mesh_bytes(sample_shapes()["box"])
    try:
        with server.client() as client:
            denied = client.post("/v1/collections", json={"name": "x"})
            assert denied.status_code == 401 and denied.json()["error"]["code"] == "unauthorized"
            wrong = client.post(
                "/v1/collections/default/shapes",
                files={"file": ("b.stl", box)},
                headers={"Authorization": "Bearer nope"},
            )
            assert wrong.status_code == 401
            allowed = client.post(
                "/v1/collections", json={"name": "x"}, headers={"Authorization": "Bearer s3cret"}
            )
            assert allowed.status_code == 201
            assert client.get("/v1/collections/x").status_code == 200  # reads stay open
            preflight = client.options(
                "/v1/collections",
                headers={
                    "Origin": "http://app.example",
                    "Access-Control-Request-Method": "POST",
                },
            )
            assert preflight.headers["access-control-allow-origin"] == "http://app.example"
            other = client.get("/v1/collections", headers={"Origin": "http://evil.example"})
            assert "access-control-allow-origin" not in other.headers
            by_file = client.post("/v1/collections/x/search", files={"file": ("b.stl", box)})
            assert by_file.status_code == 401  # worker compute, not a read
            twice = client.post(  # the app reads the first Content-Type, and so does the guard
                "/v1/collections/x/search",
                content=b"--x--",
                headers=[
                    ("Content-Type", "multipart/form-data; boundary=x"),
                    ("Content-Type", "application/json"),
                ],
            )
            assert twice.status_code == 401
            by_vector = client.post("/v1/collections/x/search", json={"vector": [1.0]})
            assert by_vector.status_code == 200  # an empty collection: no results
            cross = client.post(
                "/v1/collections", json={"name": "y"}, headers={"Origin": "http://app.example"}
            )
            assert cross.status_code == 401
            assert cross.headers["access-control-allow-origin"] == "http://app.example"
        assert _answer_without_body(server.port, "/v1/collections/x/archives").startswith(
            b"HTTP/1.1 401"
        )
    finally:
        server.stop()


def _answer_without_body(port: int, path: str) -> bytes:
    """Announce a 300 MiB upload, send none of it, and read the reply (within 10 s)."""
    import socket

    with socket.create_connection(("127.0.0.1", port), timeout=10) as connection:
        connection.sendall(
            f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n"
            "Content-Type: multipart/form-data; boundary=x\r\n"
            f"Content-Length: {300 * 2**20}\r\n\r\n".encode()
        )
        return connection.recv(4096)


def test_alembic_head_equals_the_models(tmp_path) -> None:
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext
    from sqlalchemy import inspect

    from service.db.migrate import upgrade
    from service.db.models import Base
    from service.db.session import make_engine

    url = f"sqlite:///{tmp_path / 'fresh.db'}"
    upgrade(url)
    engine = make_engine(url)
    with engine.connect() as connection:
        context = MigrationContext.configure(connection)
        assert compare_metadata(context, Base.metadata) == []
        assert set(inspect(connection).get_table_names()) >= {
            "collections",
            "shapes",
            "features",
            "jobs",
        }
        assert connection.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
    engine.dispose()


def test_migration_0005_gives_the_empty_default_the_default_recipe_only(tmp_path) -> None:
    from sqlalchemy import text

    from alembic import command
    from service.db.migrate import alembic_config, upgrade
    from service.db.session import make_engine

    url = f"sqlite:///{tmp_path / 'old.db'}"
    upgrade(url, "0004")
    engine = make_engine(url)
    config = '{"target_voxels": 600, "vocabulary": "default"}'
    with engine.begin() as connection:  # an empty user collection and a used one
        for collection_id, name in [(7, "empty"), (8, "used")]:
            connection.execute(
                text(
                    "INSERT INTO collections (id, name, config, state, created_at) "
                    "VALUES (:id, :name, :config, 'ready', '2026-01-01')"
                ),
                {"id": collection_id, "name": name, "config": config},
            )
        connection.execute(
            text(
                "INSERT INTO shapes (id, collection_id, sha256, name, format, size_bytes, "
                "metadata, state, created_at) VALUES (1, 8, 'x', 'a.ply', 'ply', 1, '{}', "
                "'indexed', '2026-01-01')"
            )
        )
    upgrade(url)
    with engine.connect() as connection:
        rows = connection.execute(text("SELECT name, config FROM collections")).all()
    recipes = {name: json.loads(config).get("recipe") for name, config in rows}
    assert recipes == {"default": "combined", "empty": None, "used": None}
    command.downgrade(alembic_config(url), "0004")  # and back, without the new columns
    upgrade(url)
    engine.dispose()
