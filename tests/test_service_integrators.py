"""What integrators build on, over real HTTP: stable ids, metadata updates, external ids."""

from __future__ import annotations

import io
import json
import time
import zipfile

import pytest
import trimesh

from vhks.recipe import DEFAULT_DIM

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


def _search(client, **body) -> dict:
    reply = client.post("/v1/collections/shop/search", json=body)
    assert reply.status_code == 200, reply.text
    return reply.json()


def test_paging_thresholds_exclusions_and_hit_cards(client) -> None:
    for i in range(6):
        _upload(client, _box(2.0 + 0.15 * i))
    query = _upload(client, _box(2.0))["shape"]["id"]
    top = _search(client, shape_id=query, k=8)["results"]
    pages = [_search(client, shape_id=query, k=3, offset=o)["results"] for o in (0, 3, 6)]
    assert [h["id"] for page in pages for h in page][:8] == [h["id"] for h in top]

    limit = top[3]["distance"]
    near = _search(client, shape_id=query, k=50, max_distance=limit)["results"]
    assert near and all(h["distance"] <= limit for h in near)
    others = _search(client, shape_id=query, k=5, exclude_self=True, exclude=[top[1]["id"]])
    ids = [h["id"] for h in others["results"]]
    assert query not in ids and top[1]["id"] not in ids and len(ids) == 5

    card = _search(client, shape_id=query, k=1, with_features=True)["results"][0]
    assert card["id"] == query and len(card["features"]) == DEFAULT_DIM
    assert client.get(card["thumbnail_url"]).headers["content-type"] == "image/png"
    assert client.get(card["view_url"]).status_code == 200
    assert _search(client, shape_id=query, k=1)["results"][0]["features"] is None


def test_a_batch_answers_like_its_searches_one_by_one(client) -> None:
    ids = [s["id"] for s in client.get("/v1/collections/shop/shapes").json()["items"][:3]]
    bag = client.get(f"/v1/collections/shop/shapes/{ids[0]}/features").json()["bag"]
    searches = [
        {"shape_id": ids[1], "k": 4},
        {"vector": bag, "k": 2, "exclude_self": True},
        {"shape_id": ids[2], "k": 3, "filter": {"sku": "nothing"}},
        {"shape_id": ids[0], "k": 2, "offset": 1},
    ]
    reply = client.post("/v1/collections/shop/search/batch", json={"searches": searches})
    assert reply.status_code == 200, reply.text
    batch = [r["results"] for r in reply.json()["results"]]
    assert batch == [_search(client, **body)["results"] for body in searches]
    assert batch[2] == []

    for bad in ({"searches": []}, {"searches": [{"k": 3}]}, {"searches": [{"shape_id": 1}] * 101}):
        refused = client.post("/v1/collections/shop/search/batch", json=bad)
        assert refused.status_code == 422, refused.text
    deep = b'{"searches": ' + b"[" * 50_000 + b"]" * 50_000 + b"}"
    too_deep = client.post(
        "/v1/collections/shop/search/batch",
        content=deep,
        headers={"content-type": "application/json"},
    )
    assert too_deep.status_code == 400


def test_json_bodies_of_any_route_that_nest_too_deeply_are_400(client) -> None:
    deep = b'{"metadata": ' + b'{"a": ' * 50_000 + b"1" + b"}" * 50_000 + b"}"
    headers = {"content-type": "application/json"}
    for method, path in (("PATCH", "/v1/collections/shop/shapes/1"), ("POST", "/v1/collections")):
        reply = client.request(method, path, content=deep, headers=headers)
        assert reply.status_code == 400, reply.text
        assert reply.json()["error"]["code"] == "bad_request"


def test_request_ids_come_back_in_headers_errors_and_json_logs(tmp_path) -> None:
    from live_server import LiveServer

    server = LiveServer(tmp_path / "data", {"VHKS_LOG_FORMAT": "json"}, log_level="info").start()
    try:
        with server.client() as client:
            mine = client.get("/v1/collections/nope", headers={"X-Request-ID": "abc-123"})
            assert mine.headers["x-request-id"] == "abc-123"
            assert mine.json()["error"]["request_id"] == "abc-123"
            fresh = client.get("/healthz", headers={"X-Request-ID": "bad id with spaces"})
            assert len(fresh.headers["x-request-id"]) == 32
        lines = [
            json.loads(line) for line in server.log.read_text().splitlines() if line.startswith("{")
        ]
        ours = [line for line in lines if line["request_id"] == "abc-123"]
        assert ours and ours[0]["logger"] == "service.access" and "404" in ours[0]["message"]
    finally:
        server.stop()


def test_openapi_names_operations_states_security_and_docs_work_offline(client) -> None:
    spec = client.get("/openapi.json").json()
    operations = {
        o["operationId"]: o for methods in spec["paths"].values() for o in methods.values()
    }
    assert {"search", "search_batch", "upload_shape", "patch_shape", "upsert_shape"} <= set(
        operations
    )
    assert set(spec["components"]["securitySchemes"]) == {"bearer", "apiKey"}
    assert operations["upload_shape"]["security"] == [{"bearer": []}, {"apiKey": []}]
    assert "401" in operations["upload_shape"]["responses"]
    assert not any(
        p["name"].lower() in ("authorization", "x-api-key")
        for p in operations["upload_shape"].get("parameters", [])
    )
    assert "application/json" not in operations["get_shape_mesh"]["responses"]["200"]["content"]
    schemas = spec["components"]["schemas"]
    assert all(schema.get("description") for schema in schemas.values())
    assert "HTTPValidationError" not in json.dumps(spec)  # every 422 is the error envelope
    assert schemas["ShapePatch"]["examples"] and schemas["ErrorBody"]["examples"]
    page = client.get("/docs").text
    assert "cdn" not in page and "/static/swagger/swagger-ui-bundle.js" in page
    for asset in ("swagger-ui-bundle.js", "swagger-ui.css"):
        assert client.get(f"/static/swagger/{asset}").status_code == 200


def test_structured_filters_over_http(client) -> None:
    ids = [
        _upload(client, _box(3.0 + 0.1 * i), metadata=json.dumps({"year": 2000 + i, "line": "L"}))[
            "shape"
        ]["id"]
        for i in range(4)
    ]
    body = {
        "shape_id": ids[0],
        "k": 10,
        "filter": {
            "must": [{"key": "line", "match": {"value": "L"}}],
            "must_not": [{"key": "year", "range": {"lt": 2002}}],
        },
    }
    assert sorted(h["id"] for h in _search(client, **body)["results"]) == ids[2:]
    bad = client.post(
        "/v1/collections/shop/search",
        json={"shape_id": ids[0], "filter": {"must": [{"key": "year", "range": {"over": 1}}]}},
    )
    assert bad.status_code == 422 and bad.json()["error"]["code"] == "validation_error"


def _finished(client, job_id: int) -> dict:
    """The job once it succeeded or failed (within two minutes)."""
    for _ in range(600):
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["state"] in ("succeeded", "failed"):
            break
        time.sleep(0.2)
    return job


def _reindex_to_the_bag_recipe(client, ids: list[int]) -> None:
    """A re-index naming a recipe composes it from the stored samples and keeps it."""
    unknown = client.post("/v1/collections/own/vocabulary", json={"recipe": "nope"})
    assert unknown.status_code == 422
    started = client.post("/v1/collections/own/vocabulary", json={"recipe": "bag"})
    assert started.status_code == 202 and started.json()["redescribe"] == 0, started.text
    job_id = started.json()["job"]["id"]
    job = _finished(client, job_id)
    assert job["state"] == "succeeded", job
    assert client.get("/v1/collections/own").json()["config"]["recipe"] == "bag"
    bag = client.get(f"/v1/collections/own/shapes/{ids[0]}/features").json()["bag"]
    assert len(bag) == 64 and abs(sum(bag) - 1) < 1e-4
    for shape_id in ids:
        hits = client.post("/v1/collections/own/search", json={"shape_id": shape_id, "k": 1})
        assert hits.json()["results"][0]["id"] == shape_id


def test_a_collection_reindexed_with_its_own_words_keeps_searching(client) -> None:
    client.post("/v1/collections", json={"name": "own", "config": SMALL})
    ids = []
    for i in range(4):
        mesh = trimesh.creation.box((1.0, 1.0 + 0.4 * i, 0.5 + 0.2 * i)).export(file_type="stl")
        reply = client.post(
            "/v1/collections/own/shapes?wait=true", files={"file": (f"{i}.stl", mesh)}
        )
        ids.append(reply.json()["shape"]["id"])
    before = client.get(f"/v1/collections/own/shapes/{ids[0]}/features").json()["bag"]
    started = client.post("/v1/collections/own/vocabulary")
    assert started.status_code == 202, started.text
    assert started.headers["location"] == f"/v1/jobs/{started.json()['job']['id']}"
    again = client.post("/v1/collections/own/vocabulary")
    assert again.status_code in (202, 409)  # 409 while the first is queued or running
    job_id = started.json()["job"]["id"]
    job = _finished(client, job_id)
    assert job["state"] == "succeeded" and job["kind"] == "reindex", job
    collection = client.get("/v1/collections/own").json()
    assert collection["vocabulary"]["source"] == "collection"
    after = client.get(f"/v1/collections/own/shapes/{ids[0]}/features").json()["bag"]
    assert after != before and len(after) == DEFAULT_DIM
    assert abs(sum(v * v for v in after[:64]) - 1) < 1e-4  # √ of the volume bag first
    for shape_id in ids:
        hits = client.post("/v1/collections/own/search", json={"shape_id": shape_id, "k": 1})
        assert hits.json()["results"][0]["id"] == shape_id
    _reindex_to_the_bag_recipe(client, ids)
    mesh = trimesh.creation.icosphere().export(file_type="stl")
    query = client.post("/v1/collections/own/search", files={"file": ("q.stl", mesh)})
    assert query.status_code == 200 and len(query.json()["results"]) == 4
    empty = client.post("/v1/collections", json={"name": "bare", "config": SMALL})
    assert empty.status_code == 201
    assert client.post("/v1/collections/bare/vocabulary").status_code == 409


def test_upsert_gives_the_external_id_to_stored_bytes_that_had_none(client) -> None:
    holder = client.put(
        "/v1/collections/shop/shapes/by-external-id/MOVE", files={"file": ("a.stl", _box(4.0))}
    )
    assert holder.status_code == 202, holder.text
    other = _upload(client, _box(4.1))["shape"]["id"]  # no external id
    moved = client.put(
        "/v1/collections/shop/shapes/by-external-id/MOVE", files={"file": ("b.stl", _box(4.1))}
    )
    assert moved.status_code == 200, moved.text
    assert moved.json()["shape"]["id"] == other and moved.json()["shape"]["external_id"] == "MOVE"
    gone = client.get(f"/v1/collections/shop/shapes/{holder.json()['shape']['id']}")
    assert gone.status_code == 404


def test_an_archive_damaged_past_its_headers_keeps_what_was_accepted(client) -> None:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_STORED) as archive:
        archive.writestr("a.stl", _box(4.2))
        archive.writestr("b.stl", _box(4.3))
    data = bytearray(buffer.getvalue())
    start = data.find(b"b.stl") + len(b"b.stl") + 40  # inside b.stl's stored bytes
    data[start] ^= 0xFF
    reply = client.post("/v1/collections/shop/archives", files={"file": ("d.zip", bytes(data))})
    assert reply.status_code == 202, reply.text
    body = reply.json()
    assert [item["file"] for item in body["items"]] == ["a.stl"]
    assert body["rejected"][0]["error"]["code"] == "invalid_archive"
