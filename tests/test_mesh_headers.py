"""Files that declare more than the caps are refused from their headers, before parsing."""

from __future__ import annotations

import json
import struct
import time

import numpy as np
import pytest

from vhks.errors import MeshError
from vhks.mesh import MeshLimits, load_mesh_bytes


def _glb(nodes: list[dict], roots: list[int], index_count: int = 12) -> bytes:
    """A GLB of one tetrahedron mesh drawn by the given nodes."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32).tobytes()
    indices = np.array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], np.uint16).tobytes()
    binary = positions + indices
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 24},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5123, "count": index_count, "type": "SCALAR"},
        ],
    }  # fmt: skip
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def test_a_small_scene_of_instances_loads() -> None:
    nodes = [{"children": [1, 2]}, {"mesh": 0}, {"mesh": 0, "translation": [3, 0, 0]}]
    mesh = load_mesh_bytes(_glb(nodes, [0]), "glb")
    assert len(mesh.faces) == 8


@pytest.mark.parametrize(
    ("nodes", "roots", "message"),
    [
        ([{"children": [i + 1], "mesh": 0} for i in range(4999)] + [{"mesh": 0}], [0], "deeper"),
        ([{"children": [1], "mesh": 0}, {"children": [0], "mesh": 0}], [0], "appears twice"),
        ([{"mesh": 0}] * 10_001, [0], "nodes; the cap"),
        ([{"children": [7]}], [0], "does not exist"),
    ],
    ids=["chain-of-5000", "cycle", "too-many-nodes", "missing-child"],
)
def test_scenes_that_would_cost_unbounded_work_are_refused_at_once(nodes, roots, message) -> None:
    started = time.perf_counter()
    with pytest.raises(MeshError, match=message):
        load_mesh_bytes(_glb(nodes, roots), "glb")
    assert time.perf_counter() - started < 1.0


def test_instancing_past_the_face_cap_is_refused() -> None:
    nodes = [{"children": list(range(1, 2001))}] + [{"mesh": 0}] * 2000
    with pytest.raises(MeshError, match="instances more than the cap"):
        load_mesh_bytes(_glb(nodes, [0], index_count=9_000), "glb", MeshLimits(max_faces=5_000_000))


def test_declared_element_counts_past_the_caps_are_refused() -> None:
    ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\n"
    ply += b"property float x\nproperty float y\nproperty float z\nelement face 1\n"
    ply += b"property list uchar int vertex_indices\nend_header\n" + b"\0" * 64
    with pytest.raises(MeshError, match="declares 999999999999 vertices"):
        load_mesh_bytes(ply, "ply")
    off = b"OFF\n# a comment\n4 900000000 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n"
    with pytest.raises(MeshError, match="declares 900000000 faces"):
        load_mesh_bytes(off, "off")
