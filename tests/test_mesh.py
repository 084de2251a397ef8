"""Mesh loading and validation: every bad input names its problem."""

from __future__ import annotations

import io
import json
import struct
import sys

import numpy as np
import pytest
import trimesh

from vhks.errors import MeshError
from vhks.mesh import SUPPORTED_FORMATS, MeshLimits, load_mesh, load_mesh_bytes


def _export(mesh: trimesh.Trimesh, fmt: str) -> bytes:
    data = mesh.export(file_type=fmt)
    return data.encode() if isinstance(data, str) else data


@pytest.mark.parametrize("fmt", SUPPORTED_FORMATS)
def test_each_format_round_trips(box_mesh, fmt):
    loaded = load_mesh_bytes(_export(box_mesh, fmt), fmt)
    assert loaded.is_watertight
    assert len(loaded.faces) == 12
    np.testing.assert_allclose(loaded.volume, 60.0, rtol=1e-6)


def test_load_from_path_uses_extension(tmp_path, box_mesh):
    path = tmp_path / "box.PLY"
    path.write_bytes(_export(box_mesh, "ply"))
    assert len(load_mesh(path).faces) == 12


def test_glb_scene_is_flattened_with_transforms():
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.creation.box(extents=(1, 1, 1)))
    scene.add_geometry(
        trimesh.creation.box(extents=(1, 1, 1)),
        transform=trimesh.transformations.translation_matrix((3, 0, 0)),
    )
    mesh = load_mesh_bytes(scene.export(file_type="glb"), "glb")
    assert len(mesh.faces) == 24
    np.testing.assert_allclose(mesh.bounds, [[-0.5, -0.5, -0.5], [3.5, 0.5, 0.5]], atol=1e-6)


@pytest.fixture
def opened(monkeypatch):
    """Paths passed to ``open`` during the test."""
    paths = []
    real_open = open

    def spy(file, *args, **kwargs):
        paths.append(str(file))
        return real_open(file, *args, **kwargs)

    monkeypatch.setattr("builtins.open", spy)
    return paths


def test_obj_material_library_is_not_read(tmp_path, opened):
    secret = tmp_path / "materials.mtl"
    secret.write_text("newmtl leak\nKd 1 0 0\n")
    obj = (
        f"mtllib {secret}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    )
    opened.clear()
    mesh = load_mesh_bytes(obj.encode(), "obj")
    assert len(mesh.faces) == 4
    assert str(secret) not in opened


@pytest.mark.parametrize(
    ("data", "fmt", "message"),
    [
        (b"", "ply", "empty"),
        (b"this is not a mesh", "ply", "cannot parse"),
        (b"OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "off", "no faces"),
        (b"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 nan\n3 0 1 3\n", "off", "non-finite"),
        (b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off", "degenerate"),
        (b"solid x\nendsolid x\n", "step", "unsupported mesh format"),
    ],
)
def test_bad_bytes_raise_named_error(data, fmt, message):
    with pytest.raises(MeshError, match=message):
        load_mesh_bytes(data, fmt)


def test_bytes_without_format_are_refused(box_mesh):
    with pytest.raises(MeshError, match="format name is required"):
        load_mesh(_export(box_mesh, "ply"))


def test_missing_file_and_missing_extension(tmp_path):
    with pytest.raises(MeshError, match="no such file"):
        load_mesh(tmp_path / "absent.ply")
    with pytest.raises(MeshError, match="no extension"):
        load_mesh(tmp_path / "noext")


def test_caps_on_size_faces_and_vertices(box_mesh):
    data = _export(box_mesh, "ply")
    with pytest.raises(MeshError, match="more than the cap"):
        load_mesh_bytes(data, "ply", MeshLimits(max_bytes=len(data) - 1))
    with pytest.raises(MeshError, match="12 faces, more than the cap of 11"):
        load_mesh_bytes(data, "ply", MeshLimits(max_faces=11))
    with pytest.raises(MeshError, match="8 vertices, more than the cap of 7"):
        load_mesh_bytes(data, "ply", MeshLimits(max_vertices=7))


def test_stl_vertices_are_merged(box_mesh):
    buffer = io.BytesIO(_export(box_mesh, "stl"))
    mesh = load_mesh_bytes(buffer.getvalue(), "stl")
    assert len(mesh.vertices) == 8
    assert mesh.is_watertight


def _glb_with_external_buffer(uri: str, byte_length: int) -> bytes:
    gltf = {
        "asset": {"version": "2.0"},
        "buffers": [{"uri": uri, "byteLength": byte_length}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": 3,
                "type": "VEC3",
                "max": [1, 1, 0],
                "min": [0, 0, 0],
            },
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    chunk = struct.pack("<I4s", len(text), b"JSON") + text
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunk)) + chunk


def test_glb_external_buffer_is_not_read(tmp_path, opened):
    payload = np.array([0, 0, 0, 1, 0, 0, 0, 1, 0], dtype=np.float32).tobytes()
    payload += np.array([0, 1, 2], dtype=np.uint16).tobytes() + b"\0\0"
    secret = tmp_path / "secret.bin"
    secret.write_bytes(payload)
    opened.clear()
    with pytest.raises(MeshError):
        load_mesh_bytes(_glb_with_external_buffer(str(secret), len(payload)), "glb")
    assert str(secret) not in opened


def test_text_meshes_that_are_not_utf8_are_read_as_latin1(monkeypatch, box_mesh):
    # no encoding detector installed: the decoding must not depend on one
    for module in ("charset_normalizer", "chardet"):
        monkeypatch.setitem(sys.modules, module, None)
    for fmt in ("off", "obj", "stl_ascii"):
        text = box_mesh.export(file_type=fmt)
        data = (
            "# pièce café\n" + text
            if fmt != "stl_ascii"
            else text.replace("solid", "solid café", 1)
        )
        mesh = load_mesh_bytes(data.encode("latin-1"), "stl" if fmt == "stl_ascii" else fmt)
        assert len(mesh.faces) == 12 and mesh.volume == pytest.approx(60.0)
    with pytest.raises(MeshError, match=r"cannot parse|no triangle mesh"):
        load_mesh_bytes(b"\xff\xfe\x00 not a mesh \x80\x81", "stl")


@pytest.mark.parametrize("scale", [1e-99, 1e-20, 1e20, 1e99])
def test_meshes_far_from_unit_size_keep_their_shape(box_mesh, scale):
    scaled = box_mesh.copy()
    scaled.apply_scale(scale)
    corners = scaled.triangles.reshape(-1, 3)  # unmerged, as an STL stores them
    mesh = load_mesh_bytes(_off(corners, np.arange(len(corners)).reshape(-1, 3)), "off")
    assert len(mesh.vertices) == 8  # corners merged relative to the size, not to 1e-8
    a, b, c = (mesh.vertices[mesh.faces[:, i]] for i in range(3))
    volume = np.einsum("ij,ij->", a, np.cross(b, c)) / 6
    assert volume == pytest.approx(60.0 * scale**3, rel=1e-9)


@pytest.mark.parametrize("scale", [1e-150, 1e150])
def test_meshes_beyond_the_supported_extent_are_refused(box_mesh, scale):
    scaled = box_mesh.copy()
    scaled.apply_scale(scale)
    with pytest.raises(MeshError, match="units across are supported"):
        load_mesh_bytes(_off(scaled.vertices, scaled.faces), "off")


def _off(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """OFF text with every float64 digit (trimesh's export rounds to 10 decimals)."""
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [" ".join(repr(float(x)) for x in vertex) for vertex in vertices]
    lines += ["3 " + " ".join(str(int(i)) for i in face) for face in faces]
    return ("\n".join(lines) + "\n").encode()
