"""The service on a Dask cluster: jobs and searches by file run on its workers."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from live_server import LiveServer, mesh_bytes, sample_shapes

pytest.importorskip("fastapi")
pytest.importorskip("distributed")

SMALL = {"target_voxels": 2000, "k_max": 60}


def test_uploads_and_searches_by_file_run_on_the_cluster(dask_cluster, tmp_path) -> None:
    env = {"VHKS_EXECUTOR": "dask", "VHKS_DASK_SCHEDULER": dask_cluster.address}
    server = LiveServer(tmp_path / "data", env).start()
    shapes = sample_shapes()
    try:
        assert server.worker_pids() == []  # no local worker processes
        with server.client() as client:
            client.post("/v1/collections", json={"name": "dask", "config": SMALL})
            ids = {}
            for name in ("box", "torus"):
                reply = client.post(
                    "/v1/collections/dask/shapes?wait=true",
                    files={"file": (f"{name}.stl", mesh_bytes(shapes[name]))},
                )
                assert reply.status_code == 201, reply.text
                ids[name] = reply.json()["shape"]["id"]
            found = client.post(
                "/v1/collections/dask/search",
                files={"file": ("q.stl", mesh_bytes(shapes["torus"]))},
            )
            assert found.status_code == 200, found.text
            assert found.json()["results"][0]["id"] == ids["torus"]
            bad = client.post(
                "/v1/collections/dask/shapes", files={"file": ("x.stl", b"not a mesh")}
            )
            assert bad.status_code == 422 and bad.json()["error"]["code"] == "invalid_mesh"
    finally:
        server.stop()


def test_a_dask_setting_without_a_scheduler_is_refused(tmp_path) -> None:
    log = tmp_path / "server.log"
    server = LiveServer(tmp_path / "data", {"VHKS_EXECUTOR": "dask"}, log=log)
    with pytest.raises(RuntimeError):
        server.start()
    deadline = time.monotonic() + 5
    while "VHKS_DASK_SCHEDULER" not in log.read_text() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert "VHKS_DASK_SCHEDULER" in log.read_text()


def test_the_job_code_imports_without_the_service_extra() -> None:
    # what a Dask worker runs: vhks and the cluster extra, no web framework, ORM or pydantic
    blocked = ("fastapi", "starlette", "pydantic", "pydantic_settings", "sqlalchemy", "faiss")
    code = (
        "import sys\n"
        f"for name in {blocked!r}: sys.modules[name] = None\n"
        "import service.worker, service.executor, service.tasks\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_killing_one_replicas_calls_restarts_only_the_workers_running_them(dask_cluster) -> None:
    from concurrent.futures import CancelledError

    from service.executor import DaskExecutor

    stuck, other = DaskExecutor(dask_cluster.address), DaskExecutor(dask_cluster.address)
    try:
        hung = stuck.submit(time.sleep, 120.0)
        deadline = time.monotonic() + 30
        while not any(stuck._client.processing().values()):
            assert time.monotonic() < deadline
            time.sleep(0.05)
        busy = {w for w, keys in stuck._client.processing().items() if keys}
        fine = other.submit(time.sleep, 3.0)  # on the other, idle worker
        pids = set(dask_cluster.worker_pids())
        stuck.kill()
        with pytest.raises(CancelledError):
            hung.result(timeout=30)
        assert fine.result(timeout=60) is None  # the other replica's call went on
        assert len(busy) == 1
        deadline = time.monotonic() + 60
        while len(set(dask_cluster.worker_pids()) - pids) < 1:  # one worker was restarted
            assert time.monotonic() < deadline
            time.sleep(0.2)
        assert len(pids & set(dask_cluster.worker_pids())) == 1  # the other kept its process
    finally:
        stuck.shutdown()
        other.shutdown()
