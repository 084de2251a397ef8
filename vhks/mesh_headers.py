"""What a mesh file declares before it is parsed, checked against the caps.

A parser's cost follows what the file declares, not its byte size: a PLY header
can announce a billion vertices in a few bytes, and a small GLB can chain
thousands of nodes (its scene graph costs more than linear time in the depth)
or instance one large mesh thousands of times. These checks read only the
headers (and a GLB's JSON chunk), in time linear in their size, and refuse such
files before any array is allocated.
"""

from __future__ import annotations

import json
import re
import struct

from vhks.errors import MeshError

MAX_GLB_NODES = 10_000
"""Most nodes of a GLB scene."""
MAX_GLB_DEPTH = 64
"""Deepest nesting of a GLB scene's nodes."""
GLB_MAGIC = 0x46546C67
GLB_JSON_CHUNK = 0x4E4F534A
TRIANGLES = 4
"""glTF primitive mode of triangle lists (the default)."""


def check_declared_sizes(data: bytes, fmt: str, max_vertices: int, max_faces: int) -> None:
    """Refuse a file whose header declares more than the caps allow.

    Parameters
    ----------
    data : bytes
        The file.
    fmt : str
        Its canonical format.
    max_vertices, max_faces : int
        The caps.

    Raises
    ------
    MeshError
        Naming what the file declares.
    """
    if fmt == "glb":
        check_glb(data, max_faces)
    elif fmt == "ply":
        _check_counts(_ply_counts(data), max_vertices, max_faces)
    elif fmt == "off":
        _check_counts(_off_counts(data), max_vertices, max_faces)


def _check_counts(counts: tuple[int, int] | None, max_vertices: int, max_faces: int) -> None:
    if counts is None:
        return
    vertices, faces = counts
    if vertices > max_vertices:
        raise MeshError(
            f"the file declares {vertices} vertices, more than the cap of {max_vertices}"
        )
    if faces > max_faces:
        raise MeshError(f"the file declares {faces} faces, more than the cap of {max_faces}")


def _ply_counts(data: bytes) -> tuple[int, int] | None:
    header = data[: 64 * 1024].split(b"end_header", 1)[0]
    counts = dict(re.findall(rb"^element\s+(\w+)\s+(\d+)", header, flags=re.MULTILINE))
    return int(counts.get(b"vertex", 0)), int(counts.get(b"face", 0))


def _off_counts(data: bytes) -> tuple[int, int] | None:
    lines = (line.split(b"#", 1)[0].strip() for line in data[: 64 * 1024].splitlines())
    words = [line for line in lines if line]
    if not words:
        return None
    first = words[0].split()
    if first and first[0].upper().endswith(b"OFF"):
        first, words = first[1:], words[1:]
    counts = first if len(first) >= 2 else (words[0].split() if words else [])
    try:
        return int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        return None  # not a count line: the parser reports the file


def check_glb(data: bytes, max_faces: int) -> None:
    """Refuse a GLB whose scene is too large, too deep, cyclic or instances too many faces.

    Raises
    ------
    MeshError
        Naming the problem.
    """
    document = _glb_json(data)
    nodes = document.get("nodes") or []
    if not isinstance(nodes, list) or len(nodes) > MAX_GLB_NODES:
        count = len(nodes) if isinstance(nodes, list) else "invalid"
        raise MeshError(f"the GLB scene has {count} nodes; the cap is {MAX_GLB_NODES}")
    faces = _mesh_faces(document)
    roots = _scene_roots(document, len(nodes))
    instanced = 0
    seen: set[int] = set()
    stack = [(root, 1) for root in roots]
    while stack:
        index, depth = stack.pop()
        if index in seen:
            raise MeshError(f"GLB node {index} appears twice in the scene (a cycle or shared node)")
        if depth > MAX_GLB_DEPTH:
            raise MeshError(f"the GLB scene nests deeper than {MAX_GLB_DEPTH} nodes")
        seen.add(index)
        node = nodes[index] if isinstance(nodes[index], dict) else {}
        mesh = node.get("mesh")
        if isinstance(mesh, int) and 0 <= mesh < len(faces):
            instanced += faces[mesh]
            if instanced > max_faces:
                raise MeshError(f"the GLB scene instances more than the cap of {max_faces} faces")
        stack.extend((_node_index(child, len(nodes)), depth + 1) for child in _children(node))


def _glb_json(data: bytes) -> dict:
    if len(data) < 20:
        raise MeshError("the GLB file is shorter than its header")
    magic, _version, _length = struct.unpack_from("<III", data, 0)
    chunk_length, chunk_type = struct.unpack_from("<II", data, 12)
    if magic != GLB_MAGIC or chunk_type != GLB_JSON_CHUNK or 20 + chunk_length > len(data):
        raise MeshError("not a GLB file: no glTF header and JSON chunk")
    try:
        document = json.loads(data[20 : 20 + chunk_length])
    except (ValueError, RecursionError) as exc:
        raise MeshError(f"the GLB's JSON chunk cannot be read: {exc}") from None
    if not isinstance(document, dict):
        raise MeshError("the GLB's JSON chunk is not an object")
    return document


def _mesh_faces(document: dict) -> list[int]:
    """Triangles of each mesh, from its accessors' declared counts."""
    accessors = document.get("accessors") or []
    faces = []
    for mesh in document.get("meshes") or []:
        total = 0
        for primitive in (mesh or {}).get("primitives") or []:
            if not isinstance(primitive, dict) or primitive.get("mode", TRIANGLES) != TRIANGLES:
                continue
            index = primitive.get("indices", (primitive.get("attributes") or {}).get("POSITION"))
            if isinstance(index, int) and 0 <= index < len(accessors):
                count = (accessors[index] or {}).get("count", 0)
                total += count // 3 if isinstance(count, int) else 0
        faces.append(total)
    return faces


def _scene_roots(document: dict, n_nodes: int) -> list[int]:
    """Root nodes of the scene a loader draws: the default one, else every parentless node."""
    scenes = document.get("scenes")
    if isinstance(scenes, list) and scenes:
        chosen = document.get("scene", 0)
        scene = scenes[chosen] if isinstance(chosen, int) and 0 <= chosen < len(scenes) else None
        if not isinstance(scene, dict):
            raise MeshError(f"the GLB names scene {chosen!r}, which does not exist")
        return [_node_index(node, n_nodes) for node in scene.get("nodes") or []]
    children = {c for node in document.get("nodes") or [] for c in _children(node)}
    return [i for i in range(n_nodes) if i not in children]


def _children(node: object) -> list:
    children = node.get("children") if isinstance(node, dict) else None
    return children if isinstance(children, list) else []


def _node_index(value: object, n_nodes: int) -> int:
    if not isinstance(value, int) or not 0 <= value < n_nodes:
        raise MeshError(f"the GLB scene names node {value!r}, which does not exist")
    return value
