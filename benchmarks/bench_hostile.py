"""Replay of a hostile corpus against a real server: status codes, hangs, the server's memory.

Run ``python benchmarks/bench_hostile.py [--seed N] [--report FILE]``.

The corpus is built in code from small valid meshes: every supported format
truncated, bit-flipped and overwritten with noise; meshes that are empty, flat,
degenerate, of extreme size or coordinates, or that declare more than the caps
(PLY/OFF counts, GLB scenes chained, cyclic or instancing); search bodies that
nest, overflow, lie about types or hold lone surrogates; metadata that could not
be stored; unsafe or inflating archives; odd path and query parameters. Each
request goes to a fresh server (two workers) with a client timeout of 120 s.

Afterwards every stored shape is listed, fetched and searched. The report counts
replies by status, 5xx replies, requests slower than 60 s (hangs), and the
server's peak resident memory; asserts nothing.
"""

from __future__ import annotations

import argparse
import io
import json
import struct
import sys
import tarfile
import tempfile
import time
import zipfile
from collections import Counter
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import trimesh

from service.testing import LiveServer, PostgresServer
from vhks.evaluation.report import Report, add_report_option, script_argv

BASE = "/v1/collections/hostile"
FORMATS = ("off", "obj", "ply", "stl", "glb")
SLOW_S = 60.0
"""A request slower than this counts as a hang."""

Request = tuple[str, str, str, dict]
"""(label, method, path, httpx keyword arguments)."""


def _meshes() -> dict[str, trimesh.Trimesh]:
    box = trimesh.creation.box((2.0, 1.0, 0.5))
    blob = trimesh.creation.icosphere(subdivisions=2)
    blob.vertices *= 1 + 0.2 * np.sin(3 * blob.vertices[:, :1])
    return {"box": box, "blob": blob}


def _file(mesh: trimesh.Trimesh, fmt: str) -> bytes:
    data = mesh.export(file_type=fmt)
    return data.encode() if isinstance(data, str) else data


def _upload(label: str, name: str, data: bytes, **fields) -> Request:
    return (label, "POST", f"{BASE}/shapes", {"files": {"file": (name, data)}, "data": fields})


def _search_file(label: str, name: str, data: bytes) -> Request:
    return (label, "POST", f"{BASE}/search", {"files": {"file": (name, data)}})


def _json(label: str, path: str, body: bytes | str) -> Request:
    content = body.encode() if isinstance(body, str) else body
    headers = {"content-type": "application/json"}
    return (label, "POST", path, {"content": content, "headers": headers})


def _damaged(rng: np.random.Generator) -> Iterator[Request]:
    """Every format truncated, bit-flipped and overwritten with noise."""
    for name, mesh in _meshes().items():
        for fmt in FORMATS:
            data = _file(mesh, fmt)
            for cut in (0, 1, 8, 64, len(data) // 3, len(data) // 2, len(data) - 1):
                yield _upload(f"truncated {fmt}", f"{name}.{fmt}", data[:cut])
            for _ in range(6):
                flipped = bytearray(data)
                for at in rng.integers(0, len(data), size=8):
                    flipped[at] ^= 1 << int(rng.integers(0, 8))
                yield _upload(f"bit flips {fmt}", f"{name}.{fmt}", bytes(flipped))
            for _ in range(2):
                noisy = bytearray(data)
                start = int(rng.integers(0, len(data)))
                noisy[start : start + 64] = rng.integers(0, 256, 64, dtype=np.uint8).tobytes()
                yield _upload(f"noise {fmt}", f"{name}.{fmt}", bytes(noisy))
                yield _search_file(f"search noise {fmt}", f"{name}.{fmt}", bytes(noisy))
            yield _upload(f"garbage {fmt}", f"x.{fmt}", rng.bytes(int(rng.integers(1, 4096))))


def _off(vertices, faces) -> bytes:
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [" ".join(repr(float(x)) for x in vertex) for vertex in vertices]
    lines += ["3 " + " ".join(str(int(i)) for i in face) for face in faces]
    return ("\n".join(lines) + "\n").encode()


def _glb(nodes: list[dict], roots: list[int], index_count: int = 12) -> bytes:
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32).tobytes()
    indices = np.array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], np.uint16).tobytes()
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": 72}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 24},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": index_count, "type": "SCALAR"},
        ],
    }
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", 72, 0x004E4942) + positions + indices
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def _crafted() -> Iterator[Request]:
    """Meshes that parse but must not be described, or that declare too much."""
    tet_v = np.array([[0, 0, 0], [2, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    tet_f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    for scale in (1e-300, 1e-150, 1e-20, 1e20, 1e150, 1e300):
        yield _upload(f"scale {scale:g}", "t.off", _off(tet_v * scale, tet_f))
        yield _search_file(f"search scale {scale:g}", "t.off", _off(tet_v * scale, tet_f))
    yield _upload("nan vertex", "n.off", _off(np.vstack([tet_v[:3], [np.nan, 0, 0]]), tet_f))
    yield _upload("face past last vertex", "f.off", _off(tet_v, [[0, 1, 7]]))
    yield _upload("negative index", "f.off", _off(tet_v, [[0, 1, -3]]))
    yield _upload("collinear", "c.off", _off([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]]))
    yield _upload("flat", "p.off", _off([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], tet_f[:2]))
    yield _upload("one triangle", "o.off", _off(tet_v[:3], [[0, 1, 2]]))
    yield _upload("repeated vertex", "r.off", _off(tet_v, [[0, 0, 0]] * 4))
    far = np.vstack([tet_v, tet_v * 0.01 + [1e4, 0, 0]])
    yield _upload("far speck", "s.off", _off(far, np.vstack([tet_f, tet_f + 4])))
    cube = trimesh.creation.box()
    yield _upload(
        "open cube", "open.stl", _file(trimesh.Trimesh(cube.vertices, cube.faces[2:]), "stl")
    )
    yield _upload(
        "declared vertices", "d.ply", b"ply\nformat ascii 1.0\nelement vertex 99999999999\n"
    )
    yield _upload("declared faces", "d.off", b"OFF\n4 999999999 0\n0 0 0\n")
    chain = [{"children": [i + 1], "mesh": 0} for i in range(4999)] + [{"mesh": 0}]
    yield _upload("glb chain 5000", "c.glb", _glb(chain, [0]))
    yield _upload("glb cycle", "c.glb", _glb([{"children": [1]}, {"children": [0]}], [0]))
    yield _upload("glb self child", "c.glb", _glb([{"children": [0], "mesh": 0}], [0]))
    many = [{"children": list(range(1, 3001))}] + [{"mesh": 0}] * 3000
    yield _upload("glb instancing", "i.glb", _glb(many, [0], index_count=6_000))
    yield _upload("glb missing node", "m.glb", _glb([{"children": [9]}], [0]))
    yield _upload("latin-1 obj", "l.obj", "# café\n".encode("latin-1") + _file(cube, "obj"))


def _bodies() -> Iterator[Request]:
    """Search bodies, metadata and parameters out of bounds."""
    search = f"{BASE}/search"
    yield _json("deep body", search, '{"vector": ' + "[" * 100_000 + "]" * 100_000 + "}")
    for body in (
        '{"vector": [1e39]}', '{"vector": [1e400]}', '{"vector": [NaN]}', '{"vector": []}',
        '{"vector": "x"}', '{"vector": [true]}', '{"shape_id": -1}', '{"shape_id": 1e30}',
        '{"shape_id": 18446744073709551616}', '{"shape_id": 1, "k": 0}',
        '{"shape_id": 1, "k": 100000}', '{"shape_id": 1, "filter": {"a": {"b": 1}}}',
        '{"shape_id": 1, "filter": {"a": [1, 2]}}', '{"shape_id": 1, "filter": {"a": "\\ud800"}}',
        '{"shape_id": 1, "filter": {"\'; DROP": 1}}', '{"shape_id": 1, "filter": {"a": 1e400}}',
        '{"shape_id": 1, "vector": [1]}', "[]", '"x"', "null", "", "{",
    ):  # fmt: skip
        yield _json("search body", search, body)
    yield _json("invalid utf-8 body", search, b'{"vector": "\xff\xfe"}')
    tet = _file(trimesh.creation.box((1.0, 1.5, 2.0)), "stl")
    for metadata in (
        '{"a":' * 500 + "1" + "}" * 500, '{"x": "\\ud800"}', '{"x": 1e400}', '{"x": NaN}',
        '{"x": 1' + "0" * 40 + "}", json.dumps({"x": "y" * 100_000}), "[1]", "1", "{",
    ):  # fmt: skip
        yield _upload("metadata", "t.stl", tet, metadata=metadata)
    yield _upload("external id 300", "t.stl", tet, external_id="e" * 300)
    for path in (
        f"{BASE}/shapes/0", f"{BASE}/shapes/-1", f"{BASE}/shapes/{2**64}", f"{BASE}/shapes/x",
        f"{BASE}/shapes?cursor=%%%", f"{BASE}/shapes?limit=0", f"{BASE}/shapes?state=nope",
        "/v1/collections/%00", "/v1/collections/" + "n" * 5000, "/v1/jobs/0", "/v1/jobs?limit=-1",
    ):  # fmt: skip
        yield (f"GET {path[:40]}", "GET", path, {})


def _archives() -> Iterator[Request]:
    """Unsafe, damaged and inflating archives."""
    box = _file(trimesh.creation.box((1.0, 2.0, 2.5)), "stl")

    def zipped(entries: dict[str, bytes]) -> bytes:
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
            for name, data in entries.items():
                archive.writestr(name, data)
        return buffer.getvalue()

    def upload(label: str, name: str, data: bytes) -> Request:
        return (label, "POST", f"{BASE}/archives", {"files": {"file": (name, data)}})

    yield upload("traversal", "t.zip", zipped({"../../etc/x.stl": box}))
    yield upload("absolute", "t.zip", zipped({"/etc/x.stl": box}))
    yield upload("bomb", "b.zip", zipped({f"z{i}.stl": bytes(100 * 2**20) for i in range(15)}))
    yield upload("nested", "n.zip", zipped({"inner.zip": zipped({"a.stl": box})}))
    yield upload("manifest bad", "m.zip", zipped({"manifest.csv": b"\xff\xfe", "a.stl": box}))
    yield upload("manifest no file", "m.zip", zipped({"manifest.csv": b"x,y\n1,2\n", "a.stl": box}))
    yield upload("many entries", "e.zip", zipped({f"{i}.txt": b"" for i in range(2500)}))
    yield upload("truncated zip", "t.zip", zipped({"a.stl": box})[:-30])
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w:gz") as archive:
        link = tarfile.TarInfo("evil.stl")
        link.type, link.linkname = tarfile.SYMTYPE, "/etc/passwd"
        archive.addfile(link)
    yield upload("symlink", "s.tgz", buffer.getvalue())
    yield upload("not an archive", "x.zip", b"nonsense" * 100)
    yield upload("damaged gzip", "x.tgz", b"\x1f\x8b" + bytes(200))


def corpus(seed: int) -> list[Request]:
    """Every request of the corpus, in a fixed order for a seed."""
    rng = np.random.default_rng(seed)
    return [*_damaged(rng), *_crafted(), *_bodies(), *_archives()]


def _peak_rss_mib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) // 1024
    return -1


def replay(requests: list[Request], postgres: bool = False) -> dict:
    """Run the corpus against a fresh server (SQLite, or PostgreSQL); figures of what came
    back."""
    with tempfile.TemporaryDirectory() as folder:
        database = PostgresServer(Path(folder) / "postgres").start() if postgres else None
        env = {"VHKS_DATABASE_URL": database.database()} if database else {}
        server = LiveServer(Path(folder) / "data", env).start()
        statuses: Counter[int] = Counter()
        server_errors, slow, errors = [], [], []
        try:
            with server.client() as client:  # a 120 s timeout
                config = {"target_voxels": 2000, "k_max": 60}
                client.post("/v1/collections", json={"name": "hostile", "config": config})
                seed = _file(_meshes()["box"], "stl")
                client.post(f"{BASE}/shapes?wait=true", files={"file": ("seed.stl", seed)})
                started = time.perf_counter()
                for label, method, path, kwargs in requests:
                    clock = time.perf_counter()
                    try:
                        status = client.request(method, path, **kwargs).status_code
                    except httpx.HTTPError as exc:
                        errors.append(f"{label}: {type(exc).__name__}")
                        continue
                    seconds = time.perf_counter() - clock
                    statuses[status] += 1
                    if status >= 500:
                        server_errors.append(f"{label} → {status}")
                    if seconds > SLOW_S:
                        slow.append(f"{label} ({seconds:.0f} s)")
                elapsed = time.perf_counter() - started
                after = _stored_shapes_serve(client)
            peak = _peak_rss_mib(server.process.pid)
        finally:
            server.stop()
            if database is not None:
                database.stop()
    return {
        "requests": len(requests),
        "statuses": dict(sorted(statuses.items())),
        "server_errors": server_errors,
        "slow": slow,
        "client_errors": errors,
        "seconds": elapsed,
        "peak_rss_mib": peak,
        "after": after,
    }


def _stored_shapes_serve(client: httpx.Client) -> str:
    """List, fetch and search every stored shape once the jobs have finished."""
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        busy = [
            client.get("/v1/jobs", params={"state": s}).json()["items"]
            for s in ("queued", "running")
        ]
        if not any(busy):
            break
        time.sleep(1)
    shapes, cursor = [], None
    while True:
        page = client.get(f"{BASE}/shapes", params={"limit": 1000, "cursor": cursor})
        if page.status_code != 200:
            return f"listing failed: {page.status_code}"
        shapes += page.json()["items"]
        cursor = page.json()["next_cursor"]
        if cursor is None:
            break
    failures = 0
    for shape in shapes:
        failures += client.get(f"{BASE}/shapes/{shape['id']}").status_code != 200
        if shape["state"] == "indexed":
            reply = client.post(f"{BASE}/search", json={"shape_id": shape["id"], "k": 100})
            failures += reply.status_code != 200
    states = Counter(shape["state"] for shape in shapes)
    return (
        f"{len(shapes)} shapes stored ({dict(states)}); {failures} failed to list, fetch or search"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="seed of the damaged files")
    parser.add_argument(
        "--postgres", action="store_true", help="store in PostgreSQL (pgserver) instead of SQLite"
    )
    add_report_option(parser, "hostile")
    args = parser.parse_args(argv)
    report = Report("Hostile corpus", args.report, script_argv(argv))
    requests = corpus(args.seed)
    figures = replay(requests, args.postgres)
    lines = [
        f"{figures['requests']} requests in {figures['seconds']:.0f} s against one server "
        f"(two workers, default settings, {'PostgreSQL' if args.postgres else 'SQLite'}).",
        "",
        "| status | replies |",
        "|---|---|",
        *[f"| {status} | {count} |" for status, count in figures["statuses"].items()],
        "",
        f"- 5xx replies: {len(figures['server_errors'])} {figures['server_errors'] or ''}",
        f"- requests slower than {SLOW_S:g} s: {len(figures['slow'])} {figures['slow'] or ''}",
        f"- requests without a reply: {len(figures['client_errors'])} "
        f"{figures['client_errors'] or ''}",
        f"- server peak resident memory: {figures['peak_rss_mib']} MiB",
        f"- afterwards: {figures['after']}",
    ]
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
