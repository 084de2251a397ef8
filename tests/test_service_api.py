"""The HTTP API against a real server: uploads, jobs, search, pagination, errors."""

from __future__ import annotations

import base64
import io
import json
import re
import tarfile
import time
import zipfile

import numpy as np
import pytest

from vhks.recipe import DEFAULT_DIM, DEFAULT_RECIPE, FALLBACK_RECIPE, get_recipe

from live_server import mesh_bytes, sample_shapes

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}


def _error(response, status: int, code: str | None = None) -> dict:
    assert response.status_code == status, response.text
    body = response.json()
    assert set(body) == {"error"}
    assert {"code", "message", "details"} <= set(body["error"])
    assert body["error"]["message"]
    if code is not None:
        assert body["error"]["code"] == code
    return body["error"]


def _wait_job(client, job_id: int, timeout: float = 120) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["state"] in ("succeeded", "failed"):
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} did not finish: {job}")


@pytest.fixture(scope="module")
def client(server):
    with server.client() as http:
        yield http


@pytest.fixture(scope="module")
def shapes() -> dict[str, bytes]:
    return {name: mesh_bytes(mesh) for name, mesh in sample_shapes().items()}


@pytest.fixture(scope="module")
def collection(client, shapes):
    """A collection of small solids holding box, ball, blob, torus and capsule."""
    response = client.post("/v1/collections", json={"name": "api", "config": SMALL})
    assert response.status_code == 201, response.text
    ids = {}
    for name in ("box", "ball", "blob", "torus", "capsule"):
        reply = client.post(
            "/v1/collections/api/shapes?wait=true",
            files={"file": (f"{name}.stl", shapes[name])},
            data={"metadata": json.dumps({"kind": name, "round": name != "box"})},
        )
        assert reply.status_code == 201, reply.text
        ids[name] = reply.json()["shape"]["id"]
    return ids


def test_health_ready_metrics_and_openapi(client) -> None:
    assert client.get("/healthz").json() == {"status": "ok"}
    ready = client.get("/readyz")
    assert ready.status_code == 200 and ready.json()["status"] == "ready"
    metrics = client.get("/metrics")
    assert metrics.status_code == 200
    assert "vhks_http_requests_total" in metrics.text and "vhks_jobs" in metrics.text
    # this replica's own changes count until its next poll reads them
    assert re.search(r"^vhks_change_lag \d+\.0$", metrics.text, flags=re.MULTILINE)
    assert "vhks_replicas 1.0" in metrics.text
    spec = client.get("/openapi.json").json()
    assert "/v1/collections/{name}/search" in spec["paths"]
    assert client.get("/docs").status_code == 200


def test_default_collection_exists_on_a_fresh_start(client) -> None:
    default = client.get("/v1/collections/default").json()
    assert default["state"] == "ready"
    assert default["config"]["target_voxels"] == 10_000
    assert default["vocabulary"]["words"] == 64
    names = [c["name"] for c in client.get("/v1/collections").json()["items"]]
    assert "default" in names


def test_upload_wait_indexes_and_search_by_file_finds_itself(client, collection, shapes) -> None:
    shape = client.get(f"/v1/collections/api/shapes/{collection['blob']}").json()
    assert shape["state"] == "indexed"
    assert 1500 <= shape["voxels"] <= 2600 and shape["pitch"] > 0
    assert shape["metadata"] == {"kind": "blob", "round": True}
    assert shape["timings"]["spectrum"] > 0
    for name in ("box", "blob", "torus"):
        reply = client.post("/v1/collections/api/search", files={"file": ("q.stl", shapes[name])})
        assert reply.status_code == 200, reply.text
        results = reply.json()["results"]
        assert results[0]["id"] == collection[name]
        assert results[0]["distance"] == pytest.approx(0, abs=1e-6)
        distances = [r["distance"] for r in results]
        assert distances == sorted(distances) and len(results) == 5
        assert reply.json()["timings"]["describe_ms"] > 0


def test_a_soup_upload_says_what_its_solid_is(client) -> None:
    import trimesh

    legs = [
        trimesh.creation.box(extents=(0.1, 0.1, 1.0)).apply_translation((x, y, 0.5))
        for x in (-0.9, 0.9)
        for y in (-0.4, 0.4)
    ]
    top = trimesh.Trimesh(
        [[-1, -0.5, 1], [1, -0.5, 1], [1, 0.5, 1], [-1, 0.5, 1]], [[0, 1, 2], [0, 2, 3]]
    )
    table = trimesh.util.concatenate([*legs, top])
    created = client.post("/v1/collections", json={"name": "soups", "config": SMALL})
    assert created.status_code == 201, created.text
    reply = client.post(
        "/v1/collections/soups/shapes?wait=true",
        files={"file": ("table.obj", table.export(file_type="obj").encode())},
    )
    assert reply.status_code == 201, reply.text
    solid = reply.json()["shape"]["description"]["solid"]
    assert solid["components"] == 1 and solid["shell"] and solid["shell_thickness"] > 0
    assert 0.4 < solid["sheet_fraction"] < 0.7 and solid["open_fraction"] > 0.4
    assert solid["volume"] > 0


def test_upload_without_wait_gives_202_a_job_and_its_location(client, shapes) -> None:
    reply = client.post("/v1/collections/api/shapes", files={"file": ("slab.stl", shapes["slab"])})
    assert reply.status_code == 202
    body = reply.json()
    assert body["shape"]["state"] == "pending" and body["job"]["state"] in ("queued", "running")
    assert reply.headers["location"] == f"/v1/jobs/{body['job']['id']}"
    job = _wait_job(client, body["job"]["id"])
    assert job["state"] == "succeeded" and job["attempts"] == 1
    assert job["shape_id"] == body["shape"]["id"] and job["error"] is None


def test_identical_bytes_return_the_existing_shape(client, collection, shapes) -> None:
    before = client.get("/v1/collections/api").json()["counts"]["total"]
    reply = client.post("/v1/collections/api/shapes", files={"file": ("again.stl", shapes["box"])})
    assert reply.status_code == 200
    assert reply.json()["shape"]["id"] == collection["box"]
    assert client.get("/v1/collections/api").json()["counts"]["total"] == before


def test_search_by_shape_id_and_by_vector_agree(client, collection) -> None:
    by_id = client.post("/v1/collections/api/search", json={"shape_id": collection["torus"]})
    assert by_id.status_code == 200
    features = client.get(f"/v1/collections/api/shapes/{collection['torus']}/features").json()
    # the default recipe's vector: the volume bag enters first, as square roots
    assert features["dim"] == DEFAULT_DIM
    assert sum(v * v for v in features["bag"][:64]) == pytest.approx(1, abs=1e-4)
    by_vector = client.post("/v1/collections/api/search", json={"vector": features["bag"]})
    assert [r["id"] for r in by_vector.json()["results"]] == [
        r["id"] for r in by_id.json()["results"]
    ]
    assert by_id.json()["results"][0]["id"] == collection["torus"]


def test_search_k_from_query_or_body_and_metadata_filter(client, collection) -> None:
    query = {"shape_id": collection["ball"]}
    assert len(client.post("/v1/collections/api/search?k=2", json=query).json()["results"]) == 2
    body = query | {"k": 3}
    assert len(client.post("/v1/collections/api/search", json=body).json()["results"]) == 3
    flat = client.post("/v1/collections/api/search", json=query | {"filter": {"round": False}})
    assert [r["id"] for r in flat.json()["results"]] == [collection["box"]]
    kind = client.post("/v1/collections/api/search", json=query | {"filter": {"kind": "torus"}})
    assert [r["id"] for r in kind.json()["results"]] == [collection["torus"]]
    none = client.post("/v1/collections/api/search", json=query | {"filter": {"kind": "cone"}})
    assert none.json()["results"] == []


def test_search_ties_are_broken_by_id(client, collection) -> None:
    uniform = [1 / DEFAULT_DIM] * DEFAULT_DIM
    results = client.post("/v1/collections/api/search?k=100", json={"vector": uniform}).json()
    keys = [(r["distance"], r["id"]) for r in results["results"]]
    assert keys == sorted(keys)


def test_pagination_is_stable_and_complete(client, shapes) -> None:
    assert (
        client.post("/v1/collections", json={"name": "pages", "config": SMALL}).status_code == 201
    )
    uploaded, jobs = [], []
    for name in ("box", "slab", "ball", "cylinder", "capsule"):
        reply = client.post(
            "/v1/collections/pages/shapes", files={"file": (name + ".stl", shapes[name])}
        )
        uploaded.append(reply.json()["shape"]["id"])
        jobs.append(reply.json()["job"]["id"])
    seen, cursor = [], None
    while True:
        params = {"limit": 2} | ({"cursor": cursor} if cursor else {})
        page = client.get("/v1/collections/pages/shapes", params=params).json()
        assert len(page["items"]) <= 2
        seen += [item["id"] for item in page["items"]]
        cursor = page["next_cursor"]
        if cursor is None:
            break
    assert seen == sorted(uploaded)
    _error(
        client.get("/v1/collections/pages/shapes", params={"cursor": "%%%"}), 400, "invalid_cursor"
    )
    _error(client.get("/v1/collections/pages/shapes", params={"limit": 0}), 422)
    for job_id in jobs:
        assert _wait_job(client, job_id)["state"] == "succeeded"
    indexed = client.get("/v1/collections/pages/shapes", params={"state": "indexed"}).json()
    assert len(indexed["items"]) == 5


def test_delete_shape_leaves_the_index_at_once(client, shapes) -> None:
    assert (
        client.post("/v1/collections", json={"name": "deletes", "config": SMALL}).status_code == 201
    )
    ids = []
    for name in ("box", "ball"):
        reply = client.post(
            "/v1/collections/deletes/shapes?wait=true",
            files={"file": (name + ".stl", shapes[name])},
        )
        ids.append(reply.json()["shape"]["id"])
    assert client.delete(f"/v1/collections/deletes/shapes/{ids[0]}").status_code == 204
    results = client.post("/v1/collections/deletes/search", json={"shape_id": ids[1]}).json()
    assert [r["id"] for r in results["results"]] == [ids[1]]
    _error(client.get(f"/v1/collections/deletes/shapes/{ids[0]}"), 404, "shape_not_found")
    _error(client.delete(f"/v1/collections/deletes/shapes/{ids[0]}"), 404, "shape_not_found")
    assert client.get("/v1/collections/deletes").json()["counts"]["total"] == 1


def test_original_bytes_come_back(client, collection, shapes) -> None:
    reply = client.get(f"/v1/collections/api/shapes/{collection['ball']}/mesh")
    assert reply.status_code == 200 and reply.content == shapes["ball"]


def _zip(entries: dict[str, bytes]) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        for name, data in entries.items():
            archive.writestr(name, data)
    return buffer.getvalue()


def test_archive_upload_with_manifest(client, shapes) -> None:
    assert client.post("/v1/collections", json={"name": "bulk", "config": SMALL}).status_code == 201
    manifest = "file,external_id,category\nmeshes/box.stl,B-1,boxes\ncylinder.stl,C-1,round\n"
    archive = _zip(
        {
            "meshes/box.stl": shapes["box"],
            "cylinder.stl": shapes["cylinder"],
            "torus.stl": shapes["torus"],
            "broken.stl": b"not a mesh",
            "manifest.csv": manifest.encode(),
        }
    )
    reply = client.post("/v1/collections/bulk/archives", files={"file": ("set.zip", archive)})
    assert reply.status_code == 202, reply.text
    body = reply.json()
    assert sorted(item["file"] for item in body["items"]) == [
        "cylinder.stl",
        "meshes/box.stl",
        "torus.stl",
    ]
    assert [r["file"] for r in body["rejected"]] == ["broken.stl"]
    assert body["rejected"][0]["error"]["code"] == "invalid_mesh"
    for item in body["items"]:
        assert _wait_job(client, item["job"]["id"])["state"] == "succeeded"
    box = next(i["shape"] for i in body["items"] if i["file"] == "meshes/box.stl")
    assert box["external_id"] == "B-1" and box["metadata"] == {"category": "boxes"}
    again = client.post("/v1/collections/bulk/archives", files={"file": ("set.zip", archive)})
    assert all(item["duplicate"] for item in again.json()["items"])
    assert client.get("/v1/collections/bulk").json()["counts"]["total"] == 3


def test_tar_gz_archive_and_unsafe_archives(client, shapes) -> None:
    assert client.post("/v1/collections", json={"name": "tars", "config": SMALL}).status_code == 201
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w:gz") as archive:
        info = tarfile.TarInfo("ball.stl")
        info.size = len(shapes["ball"])
        archive.addfile(info, io.BytesIO(shapes["ball"]))
    reply = client.post(
        "/v1/collections/tars/archives", files={"file": ("a.tar.gz", buffer.getvalue())}
    )
    assert reply.status_code == 202 and len(reply.json()["items"]) == 1
    traversal = _zip({"../evil.stl": shapes["box"]})
    _error(
        client.post("/v1/collections/tars/archives", files={"file": ("t.zip", traversal)}),
        400,
        "unsafe_archive",
    )
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w") as archive:
        link = tarfile.TarInfo("link.stl")
        link.type, link.linkname = tarfile.SYMTYPE, "/etc/passwd"
        archive.addfile(link)
    _error(
        client.post("/v1/collections/tars/archives", files={"file": ("l.tar", buffer.getvalue())}),
        400,
        "unsafe_archive",
    )
    _error(
        client.post("/v1/collections/tars/archives", files={"file": ("x.zip", b"nonsense")}), 415
    )
    assert client.get("/v1/collections/tars").json()["counts"]["total"] == 1


def test_collections_lifecycle_and_errors(client) -> None:
    created = client.post("/v1/collections", json={"name": "life", "config": SMALL})
    assert created.status_code == 201 and created.json()["state"] == "ready"
    _error(client.post("/v1/collections", json={"name": "life"}), 409, "collection_exists")
    _error(client.post("/v1/collections", json={"name": "bad name!"}), 422, "validation_error")
    _error(client.post("/v1/collections", json={"name": "x", "config": {"pitch": 1}}), 422)
    wrong = {"name": "y", "config": {"signature": "si-vhks", "vocabulary": "default"}}
    _error(client.post("/v1/collections", json=wrong), 422)
    spatial = {"name": "z", "config": {"times": [32.0, 64.0], "recipe": "combined_spatial"}}
    refused = _error(client.post("/v1/collections", json=spatial), 422, "validation_error")
    assert "spatial bag" in refused["message"]
    assert client.delete("/v1/collections/life").status_code == 204
    _error(client.get("/v1/collections/life"), 404, "collection_not_found")
    _error(client.delete("/v1/collections/life"), 404, "collection_not_found")


def test_upload_errors_have_their_status_and_envelope(client, shapes) -> None:
    url = "/v1/collections/api/shapes"
    _error(client.post(url, files={"file": ("x.stl", b"garbage bytes")}), 422, "invalid_mesh")
    _error(client.post(url, files={"file": ("x.stl", b"")}), 422, "invalid_mesh")
    _error(client.post(url, files={"file": ("x.txt", shapes["box"])}), 415, "unsupported_format")
    _error(client.post(url, files={"file": ("noext", shapes["box"])}), 415, "unsupported_format")
    _error(client.post(url, files={"file": ("big.stl", b"0" * (3 * 2**20 // 2))}), 413)
    _error(client.post(url, files={"file": ("huge.stl", b"0" * (3 * 2**20))}), 413)
    _error(client.post(url, data={"metadata": "{}"}), 422, "validation_error")
    bad_metadata = {"metadata": "[1, 2]"}
    _error(client.post(url, files={"file": ("b.stl", shapes["box"])}, data=bad_metadata), 400)
    _error(
        client.post("/v1/collections/nope/shapes", files={"file": ("b.stl", shapes["box"])}), 404
    )


def test_upload_with_format_field_when_the_name_has_no_extension(client, shapes) -> None:
    reply = client.post(
        "/v1/collections/api/shapes",
        files={"file": ("noext", shapes["cylinder"])},
        data={"format": "stl"},
    )
    assert reply.status_code == 202


def test_external_id_clash_is_a_conflict(client, shapes) -> None:
    url = "/v1/collections/api/shapes"
    first = client.post(
        url, files={"file": ("s.stl", shapes["stretched-blob"])}, data={"external_id": "E-7"}
    )
    assert first.status_code == 202
    clash = client.post(
        url,
        files={"file": ("s.obj", mesh_bytes(sample_shapes()["slab"], "obj"))},
        data={"external_id": "E-7"},
    )
    _error(clash, 409, "external_id_exists")


def test_search_and_lookup_errors(client, collection) -> None:
    url = "/v1/collections/api/search"
    _error(client.post(url, json={"shape_id": 999_999}), 404, "shape_not_found")
    _error(client.post(url, json={"vector": [0.5, 0.5]}), 422, "validation_error")
    _error(client.post(url, json={}), 422)
    _error(client.post(url, json={"shape_id": collection["box"], "vector": [1.0] * 64}), 422)
    _error(client.post(url + "?k=0", json={"shape_id": collection["box"]}), 422)
    _error(client.post(url + "?k=100000", json={"shape_id": collection["box"]}), 422)
    _error(client.post(url + "?k=ten", json={"shape_id": collection["box"]}), 422)
    _error(client.post(url, json={"shape_id": collection["box"], "k": -1}), 422)
    _error(
        client.post(url, content=b"{not json", headers={"content-type": "application/json"}), 400
    )
    _error(client.post(url, files={"file": ("q.stl", b"junk")}), 422, "invalid_mesh")
    _error(client.post(url, files={"file": ("q.doc", b"junk")}), 415)
    _error(client.post("/v1/collections/nope/search", json={"shape_id": 1}), 404)
    _error(client.get("/v1/jobs/999999"), 404, "job_not_found")
    _error(client.get("/v1/collections/api/shapes/999999"), 404, "shape_not_found")
    _error(client.get("/v1/collections/api/shapes/abc"), 422)
    _error(client.get("/v1/nothing-here"), 404)


def test_vectors_are_float32_with_the_volume_bag_first(client, collection) -> None:
    for shape_id in collection.values():
        bag = np.array(client.get(f"/v1/collections/api/shapes/{shape_id}/features").json()["bag"])
        assert bag.shape == (DEFAULT_DIM,) and np.all(bag >= 0)
        # the default recipe starts with the square roots of the volume bag (weight 1)
        assert np.square(bag[:64]).sum() == pytest.approx(1, abs=1e-4)


def test_collection_with_its_own_times_trains_a_synthetic_vocabulary(client, shapes) -> None:
    config = {"times": [32.0, 64.0, 128.0], "target_voxels": 1000, "k_max": 40}
    created = client.post("/v1/collections", json={"name": "own-times", "config": config})
    assert created.status_code == 201, created.text
    assert created.json()["state"] == "preparing"
    assert created.json()["config"]["vocabulary"] == "synthetic"
    # the default recipe's spatial bag needs the shipped words: these settings get the
    # default's parts without it, unless they name a recipe
    assert created.json()["config"]["recipe"] == FALLBACK_RECIPE != DEFAULT_RECIPE
    named = {"name": "own-times-default", "config": config | {"recipe": DEFAULT_RECIPE}}
    refused = client.post("/v1/collections", json=named)
    assert "spatial bag" in _error(refused, 422, "validation_error")["message"]
    early = client.post(
        "/v1/collections/own-times/shapes", files={"file": ("ball.stl", shapes["ball"])}
    )
    assert early.status_code == 202  # accepted now, indexed once the words exist
    deadline = time.monotonic() + 180
    while client.get("/v1/collections/own-times").json()["state"] == "preparing":
        assert time.monotonic() < deadline
        time.sleep(0.2)
    collection = client.get("/v1/collections/own-times").json()
    assert collection["state"] == "ready"
    assert collection["vocabulary"]["source"] == "synthetic"
    assert collection["vocabulary"]["descriptor_dim"] == 3
    assert _wait_job(client, early.json()["job"]["id"])["state"] == "succeeded"
    found = client.post(
        "/v1/collections/own-times/search", files={"file": ("q.stl", shapes["ball"])}
    )
    assert found.json()["results"][0]["id"] == early.json()["shape"]["id"]
    # the spatial bag's words are the shipped ones, which descriptors of other times miss
    spatial = client.post(
        "/v1/collections/own-times/vocabulary", json={"recipe": "combined_spatial"}
    )
    assert "spatial bag" in _error(spatial, 422, "validation_error")["message"]


def _png(client, path: str) -> np.ndarray:
    from matplotlib.image import imread

    reply = client.get(path)
    assert reply.status_code == 200 and reply.headers["content-type"] == "image/png"
    return imread(io.BytesIO(reply.content))


def test_thumbnails_are_pictures_of_each_shape(client, collection) -> None:
    base = "/v1/collections/api/shapes"
    box = _png(client, f"{base}/{collection['box']}/thumbnail")
    torus = _png(client, f"{base}/{collection['torus']}/thumbnail")
    assert box.shape == torus.shape == (192, 192, 4)
    covered = box[..., 3] > 0.5
    assert 0.1 < covered.mean() < 0.9 and box[covered, :3].std() > 0.02
    assert np.abs(box - torus).mean() > 0.05
    _error(client.get(f"{base}/999999/thumbnail"), 404, "shape_not_found")


def test_the_3d_view_is_the_boundary_coloured_by_its_signature(client, collection) -> None:
    import trimesh

    reply = client.get(f"/v1/collections/api/shapes/{collection['blob']}/view")
    assert reply.status_code == 200
    view = trimesh.load(io.BytesIO(reply.content), file_type="ply", process=False)
    colors = np.asarray(view.visual.vertex_colors)[:, :3].astype(float)
    assert len(view.faces) > 100 and colors.std(axis=0).min() > 5  # not one flat colour


def test_odd_inputs_get_clear_errors_not_500s(client, collection, shapes) -> None:
    base = "/v1/collections/api"
    odd = client.post(f"{base}/shapes", files={"file": ('形 "x".stl', shapes["cylinder"])})
    assert odd.status_code in (200, 202), odd.text
    download = client.get(f"{base}/shapes/{odd.json()['shape']['id']}/mesh")
    assert download.status_code == 200 and download.content == shapes["cylinder"]
    assert "filename*=UTF-8''" in download.headers["content-disposition"]
    nan = {"metadata": '{"a": NaN}'}
    _error(
        client.post(f"{base}/shapes", files={"file": ("c.stl", shapes["capsule"])}, data=nan), 400
    )
    huge = 2**70
    _error(client.get(f"{base}/shapes/{huge}"), 422)
    _error(client.get(f"/v1/jobs/{huge}"), 422)
    _error(client.post(f"{base}/search", json={"shape_id": huge}), 422)
    _error(client.post(f"{base}/search", json={"shape_id": 1, "filter": {"n": huge}}), 422)
    cursor = base64.urlsafe_b64encode(str(huge).encode()).decode()
    _error(client.get(f"{base}/shapes", params={"cursor": cursor}), 400, "invalid_cursor")
    twice = _zip({"a.stl": shapes["box"], "./a.stl": shapes["ball"]})
    _error(client.post(f"{base}/archives", files={"file": ("d.zip", twice)}), 400)
    _error(client.post(f"{base}/archives", files={"file": ("c.tgz", b"\x1f\x8b" + b"0" * 64)}), 400)
    as_file = {"file": ("q.stl", shapes["box"]), "filter": ("f.json", b"{}")}
    _error(client.post(f"{base}/search", files=as_file), 400, "bad_request")


def test_text_no_database_can_store_is_refused_and_long_names_are_cut(client) -> None:
    import trimesh

    client.post("/v1/collections", json={"name": "texts", "config": SMALL})
    box = mesh_bytes(trimesh.creation.box((1.0, 1.3, 2.0)))
    long_name = "x" * 300 + ".stl"
    stored = client.post("/v1/collections/texts/shapes", files={"file": (long_name, box)})
    assert stored.status_code == 202, stored.text
    assert stored.json()["shape"]["name"] == long_name[-255:]
    nul_value = {"metadata": json.dumps({"a": "x\u0000y"})}
    nul_key = {"metadata": json.dumps({"a\u0000": 1})}
    for data in (nul_value, nul_key):
        refused = client.post(
            "/v1/collections/texts/shapes", files={"file": ("m.stl", box)}, data=data
        )
        assert "NUL" in _error(refused, 400, "invalid_metadata")["message"]
    shape_id = stored.json()["shape"]["id"]
    refusals = [
        client.post(
            "/v1/collections/texts/shapes",
            files={"file": ("e.stl", box)},
            data={"external_id": "a\x00b"},
        ),
        client.get("/v1/collections/texts/shapes/by-external-id/a%00b"),
        client.get("/v1/collections/texts/shapes", params={"external_id": "a\x00b"}),
        client.patch(f"/v1/collections/texts/shapes/{shape_id}", json={"external_id": "a\x00"}),
    ]
    for refused in refusals:
        assert "external_id" in _error(refused, 422, "validation_error")["message"]


def test_a_reindex_to_the_spatial_recipe_describes_shapes_again_with_the_spatial_bag(
    client, shapes
) -> None:
    config = SMALL | {"recipe": FALLBACK_RECIPE}
    created = client.post("/v1/collections", json={"name": "to-spatial", "config": config})
    assert created.status_code == 201, created.text
    url = "/v1/collections/to-spatial"
    reply = client.post(f"{url}/shapes?wait=true", files={"file": ("box.stl", shapes["box"])})
    assert reply.status_code == 201, reply.text
    shape_id = reply.json()["shape"]["id"]
    lean = get_recipe(FALLBACK_RECIPE)
    assert client.get(f"{url}/shapes/{shape_id}/features").json()["dim"] == lean.dim(64)
    # an ingest for a recipe without the spatial bag leaves it out: described again
    started = client.post(f"{url}/vocabulary", json={"recipe": "combined_spatial"})
    assert started.status_code == 202 and started.json()["redescribe"] == 1, started.text
    assert _wait_job(client, started.json()["job"]["id"])["state"] == "succeeded"
    assert client.get(url).json()["config"]["recipe"] == "combined_spatial"
    features = client.get(f"{url}/shapes/{shape_id}/features").json()
    assert features["dim"] == 544
    found = client.post(f"{url}/search", files={"file": ("q.stl", shapes["box"])})
    assert found.json()["results"][0]["id"] == shape_id
