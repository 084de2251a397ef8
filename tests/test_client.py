"""The Python client against a real server: every call, and errors as ApiError."""

from __future__ import annotations

import io
import zipfile

import pytest
import trimesh

from vhks.client import ApiError, Client
from vhks.recipe import DEFAULT_DIM

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}


def _box(x: float) -> bytes:
    return trimesh.creation.box((1.0, 1.0 + x, 0.5)).export(file_type="stl")


@pytest.fixture(scope="module")
def vhks(server):
    with Client(server.url) as client:
        client.create_collection("client", SMALL)
        yield client


def test_collections_uploads_jobs_and_shapes(vhks, tmp_path) -> None:
    assert "client" in [c["name"] for c in vhks.collections()]
    assert vhks.collection("client")["config"]["target_voxels"] == 2000
    path = tmp_path / "box.stl"
    path.write_bytes(_box(0.1))
    waited = vhks.upload("client", path, metadata={"sku": "A"}, external_id="A", wait=True)
    shape = waited["shape"]
    assert shape["state"] == "indexed" and shape["name"] == "box.stl"
    queued = vhks.upload("client", _box(0.2), format="stl")
    assert vhks.wait_job(queued["job"]["id"])["state"] == "succeeded"
    assert vhks.shape("client", shape["id"])["metadata"] == {"sku": "A"}
    assert vhks.shape_by_external_id("client", "A")["id"] == shape["id"]
    assert vhks.mesh("client", shape["id"]) == _box(0.1)
    assert vhks.thumbnail("client", shape["id"]).startswith(b"\x89PNG")
    assert len(vhks.features("client", shape["id"])) == DEFAULT_DIM
    patched = vhks.patch_shape("client", shape["id"], metadata={"color": "red"})
    assert patched["metadata"] == {"sku": "A", "color": "red"} and patched["external_id"] == "A"
    cleared = vhks.patch_shape("client", shape["id"], metadata={}, replace=True, external_id=None)
    assert cleared["metadata"] == {} and cleared["external_id"] is None
    all_ids = [s["id"] for s in vhks.shapes("client", page_size=1)]  # one page at a time
    assert all_ids == sorted(all_ids) and shape["id"] in all_ids and len(all_ids) >= 2


def test_search_by_mesh_id_vector_and_batch(vhks) -> None:
    stored = vhks.upload("client", _box(0.3), name="b.stl", wait=True)["shape"]["id"]
    by_mesh = vhks.search("client", mesh=_box(0.3), format="stl", k=2)
    assert by_mesh[0]["id"] == stored and by_mesh[0]["distance"] < 1e-4
    by_id = vhks.search("client", shape_id=stored, k=3, exclude_self=True)
    assert stored not in [h["id"] for h in by_id]
    bag = vhks.features("client", stored)
    by_vector = vhks.search("client", vector=bag, k=1, with_features=True)
    assert by_vector[0]["id"] == stored and by_vector[0]["features"] is not None
    batch = vhks.search_batch("client", [{"shape_id": stored, "k": 2}, {"vector": bag, "k": 1}])
    assert batch[0] == vhks.search("client", shape_id=stored, k=2) and batch[1][0]["id"] == stored


def test_archives_upserts_and_deletes(vhks) -> None:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        archive.writestr("manifest.csv", "file,year\nz.stl,2001\n")
        archive.writestr("z.stl", _box(0.4))
    reply = vhks.upload_archive("client", buffer.getvalue())
    assert reply["items"][0]["shape"]["metadata"] == {"year": 2001}
    created = vhks.upsert("client", "SKU-9", _box(0.5), format="stl", metadata={"v": 1})
    assert created["shape"]["external_id"] == "SKU-9"
    vhks.delete_shape("client", created["shape"]["id"])
    with pytest.raises(ApiError) as missing:
        vhks.shape("client", created["shape"]["id"])
    assert missing.value.status == 404 and missing.value.code == "shape_not_found"


def test_reindex_returns_its_job(vhks) -> None:
    job = vhks.reindex("client")
    assert job["kind"] == "reindex"
    assert vhks.wait_job(job["id"])["state"] == "succeeded"
    assert vhks.collection("client")["vocabulary"]["source"] == "collection"


def test_errors_carry_the_envelope(vhks) -> None:
    with pytest.raises(ApiError) as bad:
        vhks.upload("client", b"not a mesh", format="stl")
    assert bad.value.status == 422 and bad.value.code == "invalid_mesh"
    assert bad.value.message and bad.value.request_id
    with pytest.raises(ApiError) as exists:
        vhks.create_collection("client")
    assert exists.value.code == "collection_exists"
    with pytest.raises(TypeError):
        vhks.search("client", k=3)
    with pytest.raises(TypeError, match="name"):
        vhks.upload("client", _box(0.6))
    vhks.create_collection("doomed", SMALL)
    vhks.delete_collection("doomed")
    with pytest.raises(ApiError):
        vhks.collection("doomed")
