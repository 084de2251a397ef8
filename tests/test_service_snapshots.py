"""Snapshots over real HTTP: taken while serving, fetched, restored into a new data folder."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import trimesh

from live_server import LiveServer

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}


def _state(client) -> dict:
    """What a restore must give back: collections, shapes (ids, metadata) and a search."""
    shapes = client.get("/v1/collections/snap/shapes").json()["items"]
    first = shapes[0]["id"]
    search = client.post("/v1/collections/snap/search", json={"shape_id": first, "k": 5})
    return {
        "collections": sorted(c["name"] for c in client.get("/v1/collections").json()["items"]),
        "shapes": [(s["id"], s["external_id"], s["metadata"], s["state"]) for s in shapes],
        "search": [(h["id"], round(h["distance"], 6)) for h in search.json()["results"]],
    }


def test_a_snapshot_restores_the_same_collections_ids_metadata_and_results(tmp_path) -> None:
    server = LiveServer(tmp_path / "first").start()
    try:
        with server.client() as client:
            client.post("/v1/collections", json={"name": "snap", "config": SMALL})
            for i in range(3):
                mesh = trimesh.creation.box((1.0, 1.0 + 0.3 * i, 0.5)).export(file_type="stl")
                reply = client.post(
                    "/v1/collections/snap/shapes?wait=true",
                    files={"file": (f"b{i}.stl", mesh)},
                    data={"metadata": json.dumps({"i": i}), "external_id": f"E{i}"},
                )
                assert reply.status_code == 201, reply.text
            client.delete("/v1/collections/snap/shapes/" + str(reply.json()["shape"]["id"]))
            before = _state(client)
            taken = client.post("/v1/snapshots")
            assert taken.status_code == 201, taken.text
            listed = client.get("/v1/snapshots").json()["items"]
            assert [s["name"] for s in listed] == [taken.json()["name"]]
            download = client.get(taken.json()["url"])
            assert download.status_code == 200
            assert client.get("/v1/snapshots/../etc").status_code == 404
    finally:
        server.stop()
    snapshot = tmp_path / "snapshot.tar"
    snapshot.write_bytes(download.content)
    target = tmp_path / "second"
    restored = subprocess.run(
        [sys.executable, "-m", "vhks", "restore", str(snapshot), "--data-dir", str(target)],
        capture_output=True,
        text=True,
    )
    assert restored.returncode == 0, restored.stderr
    again = subprocess.run(
        [sys.executable, "-m", "vhks", "restore", str(snapshot), "--data-dir", str(target)],
        capture_output=True,
        text=True,
    )
    assert again.returncode == 2 and "empty" in again.stderr
    server = LiveServer(target).start()
    try:
        with server.client() as client:
            assert _state(client) == before
            mesh = client.get(f"/v1/collections/snap/shapes/{before['shapes'][0][0]}/mesh")
            assert mesh.status_code == 200
            new = client.post(
                "/v1/collections/snap/shapes?wait=true",
                files={"file": ("n.stl", trimesh.creation.icosphere().export(file_type="stl"))},
            ).json()["shape"]["id"]
            assert (
                new > max(shape[0] for shape in before["shapes"]) + 1
            )  # the deleted id stays used
    finally:
        server.stop()


def test_snapshots_need_the_key(tmp_path) -> None:
    server = LiveServer(tmp_path / "data", {"VHKS_API_KEY": "k"}).start()
    try:
        with server.client() as client:
            assert client.post("/v1/snapshots").status_code == 401
            assert client.get("/v1/snapshots").status_code == 401
            allowed = client.get("/v1/snapshots", headers={"Authorization": "Bearer k"})
            assert allowed.status_code == 200 and allowed.json()["items"] == []
    finally:
        server.stop()
