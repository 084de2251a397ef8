"""What integrators build on, over real HTTP: stable ids, metadata updates, external ids."""

from __future__ import annotations

import io
import json
import zipfile

import pytest
import trimesh

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}


def _box(x: float) -> bytes:
    return trimesh.creation.box((1.0, 1.0 + x, 0.5)).export(file_type="stl")


@pytest.fixture(scope="module")
def client(server):
    with server.client() as http:
        reply = http.post("/v1/collections", json={"name": "shop", "config": SMALL})
        assert reply.status_code == 201, reply.text
        yield http


def _upload(client, data: bytes, wait: bool = True, **fields) -> dict:
    reply = client.post(
        f"/v1/collections/shop/shapes{'?wait=true' if wait else ''}",
        files={"file": ("part.stl", data)},
        data=fields,
    )
    assert reply.status_code in (200, 201, 202), reply.text
    return reply.json()


def test_ids_are_never_reused_and_pictures_carry_a_content_etag(client) -> None:
    first = _upload(client, _box(0.1))["shape"]["id"]
    last = _upload(client, _box(0.2))["shape"]["id"]
    assert client.delete(f"/v1/collections/shop/shapes/{last}").status_code == 204
    again = _upload(client, _box(0.3))["shape"]["id"]
    assert again > last > first

    thumbnail = client.get(f"/v1/collections/shop/shapes/{again}/thumbnail")
    etag = thumbnail.headers["etag"]
    assert thumbnail.status_code == 200 and len(etag) > 8
    cached = client.get(
        f"/v1/collections/shop/shapes/{again}/thumbnail", headers={"If-None-Match": etag}
    )
    assert cached.status_code == 304 and cached.content == b""
    view = client.get(f"/v1/collections/shop/shapes/{again}/view")
    assert view.headers["etag"] != etag


def test_metadata_is_merged_replaced_and_shown_in_search_at_once(client) -> None:
    shape = _upload(client, _box(0.4), metadata=json.dumps({"sku": "A-1", "year": 2007}))
    shape_id = shape["shape"]["id"]
    path = f"/v1/collections/shop/shapes/{shape_id}"
    merged = client.patch(path, json={"metadata": {"year": 2008, "color": "red"}})
    assert merged.status_code == 200, merged.text
    assert merged.json()["metadata"] == {"sku": "A-1", "year": 2008, "color": "red"}
    replaced = client.patch(path, json={"metadata": {"sku": "A-2"}, "mode": "replace"})
    assert replaced.json()["metadata"] == {"sku": "A-2"}
    hits = client.post("/v1/collections/shop/search", json={"shape_id": shape_id, "k": 1})
    assert hits.json()["results"][0]["metadata"] == {"sku": "A-2"}
    found = client.post(
        "/v1/collections/shop/search", json={"shape_id": shape_id, "filter": {"sku": "A-2"}}
    )
    assert [hit["id"] for hit in found.json()["results"]] == [shape_id]

    assert client.patch(path, json={"external_id": "EXT-9"}).json()["external_id"] == "EXT-9"
    by_id = client.get("/v1/collections/shop/shapes/by-external-id/EXT-9")
    assert by_id.status_code == 200 and by_id.json()["id"] == shape_id
    listed = client.get("/v1/collections/shop/shapes", params={"external_id": "EXT-9"})
    assert [s["id"] for s in listed.json()["items"]] == [shape_id]
    assert client.patch(path, json={"external_id": None}).json()["external_id"] is None
    assert client.get("/v1/collections/shop/shapes/by-external-id/EXT-9").status_code == 404


def test_patch_errors(client) -> None:
    a = _upload(client, _box(0.5), external_id="P-1")["shape"]["id"]
    b = _upload(client, _box(0.6))["shape"]["id"]
    path = f"/v1/collections/shop/shapes/{b}"
    clash = client.patch(path, json={"external_id": "P-1"})
    assert clash.status_code == 409 and clash.json()["error"]["code"] == "external_id_exists"
    assert clash.json()["error"]["details"] == {"shape_id": a}
    deep = client.patch(path, json={"metadata": {"a": [[[[[[[[[[1]]]]]]]]]]}})
    assert deep.status_code == 400 and deep.json()["error"]["code"] == "invalid_metadata"
    unknown = client.patch("/v1/collections/shop/shapes/999999", json={"metadata": {}})
    assert unknown.status_code == 404
    extra = client.patch(path, json={"metadta": {}})
    assert extra.status_code == 422


def test_the_same_bytes_with_other_metadata_say_what_was_ignored(client) -> None:
    data = _box(0.7)
    _upload(client, data, metadata=json.dumps({"a": 1}))
    again = _upload(client, data, metadata=json.dumps({"a": 2}), external_id="NEW")
    assert again["ignored"] == ["metadata", "external_id"]
    quiet = _upload(client, data)
    assert quiet["ignored"] == []


def test_upsert_by_external_id_creates_updates_and_replaces(client) -> None:
    path = "/v1/collections/shop/shapes/by-external-id/SKU-1"
    first = client.put(path, files={"file": ("a.stl", _box(0.8))}, data={"metadata": '{"v": 1}'})
    assert first.status_code == 202, first.text
    created = first.json()["shape"]
    assert created["external_id"] == "SKU-1" and created["metadata"] == {"v": 1}

    same = client.put(path, files={"file": ("a.stl", _box(0.8))}, data={"metadata": '{"v": 2}'})
    assert same.status_code == 200, same.text
    assert same.json()["shape"]["id"] == created["id"]
    assert same.json()["shape"]["metadata"] == {"v": 2}

    other = client.put(path, files={"file": ("b.stl", _box(0.9))})
    assert other.status_code == 202, other.text
    assert other.json()["shape"]["id"] > created["id"]
    assert client.get(f"/v1/collections/shop/shapes/{created['id']}").status_code == 404
    assert client.get(path).json()["id"] == other.json()["shape"]["id"]

    _upload(client, _box(1.0), external_id="SKU-2")
    conflict = client.put(path, files={"file": ("c.stl", _box(1.0))})
    assert conflict.status_code == 409 and conflict.json()["error"]["code"] == "conflict"
    bad = client.put(path, files={"file": ("x.stl", b"not a mesh")})
    assert bad.status_code == 422


def test_manifest_values_are_typed_like_json_metadata(client) -> None:
    manifest = "file,external_id,year,flag,code,price\nm.stl,M-1,2007,true,007,9.5\n"
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        archive.writestr("manifest.csv", manifest)
        archive.writestr("m.stl", _box(1.1))
    reply = client.post(
        "/v1/collections/shop/archives", files={"file": ("a.zip", buffer.getvalue())}
    )
    assert reply.status_code == 202, reply.text
    from_archive = reply.json()["items"][0]["shape"]["metadata"]
    single = _upload(
        client,
        _box(1.2),
        metadata=json.dumps({"year": 2007, "flag": True, "code": "007", "price": 9.5}),
    )
    assert (
        from_archive
        == single["shape"]["metadata"]
        == {
            "year": 2007,
            "flag": True,
            "code": "007",
            "price": 9.5,
        }
    )
