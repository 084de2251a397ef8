"""Hostile input against a real server: clear 4xx replies, and a collection it cannot break."""

from __future__ import annotations

import json
import struct

import pytest

from live_server import mesh_bytes, sample_shapes

pytest.importorskip("fastapi")

SMALL = {"target_voxels": 2000, "k_max": 60}
BASE = "/v1/collections/hostile"


def _tetrahedron(scale: float = 1.0, comment: str = "") -> bytes:
    corners = [(0, 0, 0), (2, 0, 0), (0, 1, 0), (0, 0, 1)]
    lines = ["OFF", *([f"# {comment}"] if comment else []), "4 4 0"]
    lines += [" ".join(repr(float(x) * scale) for x in corner) for corner in corners]
    lines += ["3 0 2 1", "3 0 1 3", "3 0 3 2", "3 1 2 3"]
    return ("\n".join(lines) + "\n").encode("latin-1")


def _code(reply, status: int) -> str:
    assert reply.status_code == status, reply.text
    return reply.json()["error"]["code"]


@pytest.fixture(scope="module")
def client(server):
    with server.client() as http:
        reply = http.post("/v1/collections", json={"name": "hostile", "config": SMALL})
        assert reply.status_code == 201, reply.text
        box = mesh_bytes(sample_shapes()["box"])
        stored = http.post(
            f"{BASE}/shapes?wait=true",
            files={"file": ("box.stl", box)},
            data={"metadata": json.dumps({"kind": "box", "n": 1})},
        )
        assert stored.status_code == 201, stored.text
        yield http


def _search_file(client, name: str, data: bytes):
    return client.post(f"{BASE}/search", files={"file": (name, data)})


def _stored_shapes_still_serve(client) -> None:
    listed = client.get(f"{BASE}/shapes")
    assert listed.status_code == 200, listed.text
    shapes = listed.json()["items"]
    for shape in shapes:
        assert client.get(f"{BASE}/shapes/{shape['id']}").status_code == 200
        if shape["state"] == "indexed":
            found = client.post(f"{BASE}/search", json={"shape_id": shape["id"], "k": 100})
            assert found.status_code == 200, found.text
    first = shapes[0]["id"]
    filtered = client.post(f"{BASE}/search", json={"shape_id": first, "filter": {"kind": "box"}})
    assert filtered.status_code == 200, filtered.text
    assert [hit["id"] for hit in filtered.json()["results"]] == [first]


def test_a_face_past_the_last_vertex_is_an_invalid_mesh(client) -> None:
    header = (
        b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
        b"property float y\nproperty float z\nelement face 1\n"
        b"property list uchar int vertex_indices\nend_header\n"
    )
    ply = header + struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1)
    ply += struct.pack("<B3i", 3, 7, 7, 7)
    upload = client.post(f"{BASE}/shapes", files={"file": ("bad.ply", ply)})
    assert _code(upload, 422) == "invalid_mesh"
    assert _code(_search_file(client, "bad.ply", ply), 422) == "invalid_mesh"


def test_meshes_of_any_representable_size_are_described_or_refused_clearly(client) -> None:
    for scale in (1e-300, 1e300):
        reply = _search_file(client, "far.off", _tetrahedron(scale))
        assert _code(reply, 422) == "invalid_mesh"
        assert "units across are supported" in reply.json()["error"]["message"]
    unit = client.post(f"{BASE}/shapes?wait=true", files={"file": ("t.off", _tetrahedron())})
    assert unit.status_code == 201, unit.text
    for scale in (1e-20, 1e20):
        reply = _search_file(client, "scaled.off", _tetrahedron(scale))
        assert reply.status_code == 200, reply.text
        nearest = reply.json()["results"][0]
        assert nearest["id"] == unit.json()["shape"]["id"] and nearest["distance"] < 1e-4


def test_text_meshes_in_latin1_are_read(client) -> None:
    off = _tetrahedron(3.0, comment="pièce moulée")
    reply = client.post(f"{BASE}/shapes?wait=true", files={"file": ("latin.off", off)})
    assert reply.status_code == 201, reply.text
    obj = "# café\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    reply = client.post(
        f"{BASE}/shapes?wait=true", files={"file": ("latin.obj", obj.encode("latin-1"))}
    )
    assert reply.status_code == 201, reply.text


def test_search_bodies_out_of_bounds_are_refused(client) -> None:
    deep = b'{"vector": ' + b"[" * 100_000 + b"]" * 100_000 + b"}"
    headers = {"content-type": "application/json"}
    assert _code(client.post(f"{BASE}/search", content=deep, headers=headers), 400) == "bad_request"
    huge = client.post(f"{BASE}/search", json={"vector": [1e39] * 64})
    assert _code(huge, 422) == "validation_error"
    infinite = client.post(f"{BASE}/search", content=b'{"vector": [1e400]}', headers=headers)
    assert _code(infinite, 422) == "validation_error"
    surrogate = b'{"vector": [0.5, 0.5], "filter": {"kind": "\\ud800"}}'
    lone = client.post(f"{BASE}/search", content=surrogate, headers=headers)
    assert _code(lone, 422) == "validation_error"


@pytest.mark.parametrize(
    "metadata",
    [
        '{"a":' * 500 + "1" + "}" * 500,
        '{"x": "\\ud800"}',
        '{"\\udfff": 1}',
        '{"x": 1e400}',
        '{"x": 1' + "0" * 30 + "}",
        json.dumps({"x": "y" * 70_000}),
        '{"a": [[[[[[[[[[1]]]]]]]]]]}',
    ],
    ids=["deep", "surrogate", "surrogate-key", "infinite", "bigint", "large", "nested-lists"],
)
def test_metadata_that_could_not_be_stored_is_refused_before_anything_is_written(
    client, metadata
) -> None:
    before = client.get(f"{BASE}").json()["counts"]["total"]
    blob = _tetrahedron(7.0)
    reply = client.post(
        f"{BASE}/shapes", files={"file": ("t.off", blob)}, data={"metadata": metadata}
    )
    assert _code(reply, 400) == "invalid_metadata"
    assert client.get(f"{BASE}").json()["counts"]["total"] == before
    _stored_shapes_still_serve(client)


def test_archive_manifests_are_held_to_the_same_metadata_rules(client) -> None:
    import io
    import zipfile

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        archive.writestr("manifest.csv", "file,note\nt.off," + "z" * 70_000 + "\n")
        archive.writestr("t.off", _tetrahedron(9.0))
    reply = client.post(f"{BASE}/archives", files={"file": ("a.zip", buffer.getvalue())})
    error = reply.json()["error"]
    assert _code(reply, 422) == "no_valid_mesh"
    assert error["details"][0]["error"]["code"] == "invalid_metadata"
    _stored_shapes_still_serve(client)


def _peak_rss_mib(pid: int) -> int:
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) // 1024
    raise AssertionError("no VmHWM")


def test_an_archive_that_expands_to_gigabytes_is_read_one_entry_at_a_time(tmp_path) -> None:
    import io
    import zipfile

    from live_server import LiveServer

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
        archive.writestr("box.stl", mesh_bytes(sample_shapes()["box"]))
        for i in range(12):  # over the 64 MiB entry cap: never read
            archive.writestr(f"huge{i:02d}.stl", bytes(120 * 2**20))
        for i in range(2):  # under it: read, checked by a worker, refused
            archive.writestr(f"zeros{i}.stl", bytes(50 * 2**20))
    data = buffer.getvalue()
    assert len(data) < 16 * 2**20  # ~1.5 GiB inside
    server = LiveServer(tmp_path / "data").start()
    try:
        before = _peak_rss_mib(server.process.pid)
        with server.client() as client:
            reply = client.post("/v1/collections/default/archives", files={"file": ("z.zip", data)})
        assert reply.status_code == 202, reply.text
        body = reply.json()
        assert [item["file"] for item in body["items"]] == ["box.stl"]
        codes = {r["file"]: r["error"]["code"] for r in body["rejected"]}
        assert [codes[f"huge{i:02d}.stl"] for i in range(12)] == ["payload_too_large"] * 12
        assert [codes[f"zeros{i}.stl"] for i in range(2)] == ["invalid_mesh"] * 2
        growth = _peak_rss_mib(server.process.pid) - before
        assert growth < 400
    finally:
        server.stop()


def test_a_request_head_past_its_cap_is_refused_by_the_parser(server) -> None:
    import socket

    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as connection:
        head = b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Padding: " + b"a" * 2**20 + b"\r\n\r\n"
        try:
            connection.sendall(head)
        except OSError:  # the server may close before all of it is sent
            pass
        reply = connection.recv(4096)
    assert reply == b"" or reply.split(b" ")[1][:1] == b"4", reply[:100]
