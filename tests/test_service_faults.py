"""Faults of the machine under a real server: full disk, lost files, dead workers, kills."""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

from live_server import LiveServer, mesh_bytes, sample_shapes

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}
HEAVY = {"target_voxels": 40000}


def _until(predicate, timeout: float = 60, step: float = 0.1) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(step)
    raise AssertionError("condition not reached")


def _finished(client, job_id: int, timeout: float = 240) -> dict:
    job: dict = {}

    def done() -> bool:
        nonlocal job
        job = client.get(f"/v1/jobs/{job_id}").json()
        return job["state"] in ("succeeded", "failed")

    _until(done, timeout, 0.2)
    return job


def _running(client) -> list[dict]:
    return client.get("/v1/jobs", params={"state": "running"}).json()["items"]


@pytest.fixture
def small_disk(tmp_path):
    """A 24 MiB tmpfs, for a disk that fills up (needs the right to mount)."""
    folder = tmp_path / "disk"
    folder.mkdir()
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=24m", "tmpfs", str(folder)], capture_output=True
    )
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {mounted.stderr.decode().strip()}")
    yield folder
    subprocess.run(["umount", "-l", str(folder)], check=False)


def _fill(folder: Path) -> Path:
    filler = folder / "filler"
    handle = open(filler, "wb", buffering=0)  # closed below, where closing may fail too
    try:
        while True:
            handle.write(b"\0" * 4096)
    except OSError:
        pass
    try:
        handle.close()
    except OSError:
        pass
    return filler


def test_a_full_disk_answers_507_reports_not_ready_and_heals(small_disk, tmp_path) -> None:
    server = LiveServer(small_disk / "data", log=tmp_path / "server.log").start()
    shapes = {name: mesh_bytes(mesh) for name, mesh in sample_shapes().items()}
    try:
        with server.client() as client:
            assert client.post("/v1/collections", json={"name": "d", "config": SMALL}).is_success
            filler = _fill(small_disk)
            full = client.post("/v1/collections/d/shapes", files={"file": ("b.stl", shapes["box"])})
            assert full.status_code == 507, full.text
            assert full.json()["error"]["code"] == "storage_full"
            ready = client.get("/readyz")
            assert ready.status_code == 503 and ready.json()["checks"]["storage"] is False
            assert not list((small_disk / "data" / "blobs").rglob(".partial-*"))

            filler.unlink()
            _until(lambda: client.get("/readyz").status_code == 200, 10)
            reply = client.post(
                "/v1/collections/d/shapes?wait=true", files={"file": ("b.stl", shapes["box"])}
            )
            assert reply.status_code == 201, reply.text
            assert _running(client) == []
    finally:
        server.stop()


def test_a_lost_file_is_reported_and_restored_by_its_upload(tmp_path) -> None:
    server = LiveServer(tmp_path / "data").start()
    box = mesh_bytes(sample_shapes()["box"])
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "lost", "config": SMALL})
            shape = client.post(
                "/v1/collections/lost/shapes?wait=true", files={"file": ("box.stl", box)}
            ).json()["shape"]
            (tmp_path / "data" / "blobs" / shape["sha256"][:2] / shape["sha256"]).unlink()
            missing = client.get(f"/v1/collections/lost/shapes/{shape['id']}/mesh")
            assert missing.status_code == 503 and missing.json()["error"]["code"] == "mesh_missing"
            assert str(tmp_path) not in missing.text
            again = client.post("/v1/collections/lost/shapes", files={"file": ("box.stl", box)})
            assert again.status_code == 200 and again.json()["shape"]["id"] == shape["id"]
            restored = client.get(f"/v1/collections/lost/shapes/{shape['id']}/mesh")
            assert restored.status_code == 200 and restored.content == box
    finally:
        server.stop()


def test_a_dead_worker_charges_no_attempt_to_the_job_beside_it(tmp_path) -> None:
    server = LiveServer(tmp_path / "data").start()  # two workers
    shapes = sample_shapes()
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "pair", "config": HEAVY})
            jobs = [
                client.post(
                    "/v1/collections/pair/shapes",
                    files={"file": (f"{name}.stl", mesh_bytes(shapes[name]))},
                ).json()["job"]["id"]
                for name in ("blob", "torus")
            ]
            _until(lambda: len(_running(client)) == 2)
            time.sleep(0.3)
            os.kill(server.worker_pids()[0], signal.SIGKILL)
            finished = [_finished(client, job_id) for job_id in jobs]
            assert [job["state"] for job in finished] == ["succeeded", "succeeded"]
            # neither is charged: which of the two killed its worker cannot be told
            assert [job["attempts"] for job in finished] == [1, 1]
    finally:
        server.stop()


def test_workers_exit_when_the_server_is_killed(tmp_path) -> None:
    server = LiveServer(tmp_path / "data").start()
    try:
        with server.client() as client:
            reply = client.post(
                "/v1/collections/default/shapes?wait=true",
                files={"file": ("box.stl", mesh_bytes(sample_shapes()["box"]))},
            )
            assert reply.status_code == 201
        assert server.worker_pids()
        server.kill_server_only()
        _until(lambda: server.children() == [], timeout=15, step=0.2)
    finally:
        server.kill()


def test_a_stop_waits_a_bounded_time_for_open_requests(tmp_path) -> None:
    env = {"VHKS_SHUTDOWN_TIMEOUT_S": "2", "VHKS_WORKERS": "1"}
    server = LiveServer(tmp_path / "data", env).start()
    blob = mesh_bytes(sample_shapes()["blob"])
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "slow", "config": HEAVY})

            def waited_upload() -> None:
                try:
                    client.post(
                        "/v1/collections/slow/shapes?wait=true", files={"file": ("b.stl", blob)}
                    )
                except Exception:  # the server goes away under it
                    pass

            thread = threading.Thread(target=waited_upload, daemon=True)
            thread.start()
            _until(lambda: _running(client))
            started = time.monotonic()
            server.process.send_signal(signal.SIGTERM)
            server.process.wait(timeout=30)
            assert time.monotonic() - started < 15
    finally:
        server.kill()
