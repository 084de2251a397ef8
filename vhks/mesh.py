"""Mesh input: load a triangle mesh from a path or from bytes, and validate it.

Loading never touches another file: the bytes are handed to trimesh with an
explicit ``file_type`` and no resolver, so an OBJ ``mtllib`` or a GLTF external
``uri`` cannot make the loader read the file system.
"""

from __future__ import annotations

import io
import logging
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import trimesh

from vhks.errors import MeshError
from vhks.mesh_headers import check_declared_sizes

logger = logging.getLogger(__name__)

SUPPORTED_FORMATS: tuple[str, ...] = ("off", "obj", "ply", "stl", "glb")
"""File formats accepted by [`load_mesh`][vhks.mesh.load_mesh] (lower-case extensions)."""


@dataclass(frozen=True)
class MeshLimits:
    """Caps on the size of an input mesh.

    Attributes
    ----------
    max_bytes : int
        Largest accepted file, in bytes.
    max_vertices : int
        Largest accepted number of vertices.
    max_faces : int
        Largest accepted number of triangles.
    """

    max_bytes: int = 256 * 2**20
    max_vertices: int = 2_000_000
    max_faces: int = 4_000_000


def normalize_format(file_type: str) -> str:
    """Return the canonical lower-case format name, or raise [`MeshError`][vhks.errors.MeshError].

    Parameters
    ----------
    file_type : str
        A format name or file extension, with or without a leading dot.

    Returns
    -------
    str
        One of [`SUPPORTED_FORMATS`][vhks.mesh.SUPPORTED_FORMATS].
    """
    name = file_type.strip().lower().lstrip(".")
    if name not in SUPPORTED_FORMATS:
        supported = ", ".join(SUPPORTED_FORMATS)
        raise MeshError(f"unsupported mesh format {file_type!r}; supported: {supported}")
    return name


def load_mesh(
    source: str | Path | bytes,
    file_type: str | None = None,
    limits: MeshLimits | None = None,
) -> trimesh.Trimesh:
    """Load and validate a triangle mesh.

    Parameters
    ----------
    source : str, Path or bytes
        A file path, or the file's content.
    file_type : str, optional
        Format name (see [`SUPPORTED_FORMATS`][vhks.mesh.SUPPORTED_FORMATS]). Required for bytes;
        for a path it defaults to the file's extension.
    limits : MeshLimits, optional
        Size caps; the defaults of [`MeshLimits`][vhks.mesh.MeshLimits] when omitted.

    Returns
    -------
    trimesh.Trimesh
        One mesh (a GLB scene is flattened with its node transforms applied),
        with duplicate vertices merged.

    Raises
    ------
    MeshError
        If the file is missing, empty, of an unsupported format, unparsable,
        has no faces, non-finite coordinates, a degenerate bounding box, or
        exceeds a cap.
    """
    limits = limits or MeshLimits()
    if isinstance(source, bytes | bytearray | memoryview):
        if file_type is None:
            raise MeshError("a format name is required when loading a mesh from bytes")
        data = bytes(source)
    else:
        path = Path(source)
        file_type = file_type or path.suffix
        if not file_type:
            raise MeshError(f"cannot tell the format of {path.name!r}: it has no extension")
        normalize_format(file_type)
        if not path.is_file():
            raise MeshError(f"no such file: {path}")
        size = path.stat().st_size
        if size > limits.max_bytes:
            raise MeshError(f"file is {size} bytes, more than the cap of {limits.max_bytes}")
        data = path.read_bytes()
    return load_mesh_bytes(data, file_type, limits)


def load_mesh_bytes(
    data: bytes, file_type: str, limits: MeshLimits | None = None
) -> trimesh.Trimesh:
    """Parse mesh bytes of a known format and validate the result.

    Parameters
    ----------
    data : bytes
        File content.
    file_type : str
        Format name (see [`SUPPORTED_FORMATS`][vhks.mesh.SUPPORTED_FORMATS]).
    limits : MeshLimits, optional
        Size caps.

    Returns
    -------
    trimesh.Trimesh
        The validated mesh.

    Raises
    ------
    MeshError
        See [`load_mesh`][vhks.mesh.load_mesh].
    """
    limits = limits or MeshLimits()
    fmt = normalize_format(file_type)
    if len(data) == 0:
        raise MeshError("the mesh file is empty")
    if len(data) > limits.max_bytes:
        raise MeshError(f"file is {len(data)} bytes, more than the cap of {limits.max_bytes}")
    # before merging, a file may repeat each triangle's corners (STL always does)
    unmerged = replace(limits, max_vertices=max(limits.max_vertices, 3 * limits.max_faces))
    check_declared_sizes(data, fmt, unmerged.max_vertices, limits.max_faces)
    mesh = _parse(data, fmt)
    validate_mesh(mesh, unmerged)
    # Merging duplicate vertices makes shared edges share vertices, which the
    # rasterizer's parity relies on.
    mesh.merge_vertices(digits_vertex=_merge_digits(mesh))
    if len(mesh.vertices) > limits.max_vertices:
        raise MeshError(
            f"the mesh has {len(mesh.vertices)} vertices, more than the cap of "
            f"{limits.max_vertices} (duplicates merged)"
        )
    return mesh


def _merge_digits(mesh: trimesh.Trimesh) -> int:
    """Decimal digits kept when merging vertices: trimesh's 1e-8 for meshes of safe extent,
    the same tolerance relative to the extent for meshes described in scaled units."""
    digits = int(-np.log10(trimesh.tol.merge))
    return digits + round(float(np.log10(unit_scale(mesh))))


def _is_text(data: bytes, fmt: str) -> bool:
    """Whether mesh bytes are a text encoding (OFF, OBJ, ASCII STL or PLY)."""
    if fmt in ("off", "obj"):
        return True
    if fmt == "stl":
        count = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
        return len(data) != 84 + 50 * count  # a binary STL has exactly this size
    if fmt == "ply":
        header = data[:1024].split(b"end_header", 1)[0]
        return b"format ascii" in header
    return False


def _as_utf8(data: bytes) -> bytes:
    """Text bytes as UTF-8: bytes that are not UTF-8 are read as Latin-1 (every byte is).

    Only comments, names and material references hold non-ASCII text in these
    formats, so no guessing of the encoding is needed.
    """
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1").encode("utf-8")
    return data


def _parse(data: bytes, fmt: str) -> trimesh.Trimesh:
    if _is_text(data, fmt):
        data = _as_utf8(data)
    try:
        loaded = trimesh.load(
            io.BytesIO(data),
            file_type=fmt,
            resolver=None,
            process=False,
            skip_materials=True,
        )
    except MeshError:
        raise
    except Exception as exc:  # trimesh raises many types for malformed input
        raise MeshError(f"cannot parse the {fmt} data: {_describe_exception(exc)}") from exc
    if isinstance(loaded, trimesh.Scene):
        meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        if not meshes:
            raise MeshError(f"the {fmt} scene holds no triangle mesh")
        loaded = trimesh.util.concatenate(meshes)
    if not isinstance(loaded, trimesh.Trimesh):
        raise MeshError(f"the {fmt} data holds no triangle mesh (got {type(loaded).__name__})")
    return loaded


def _describe_exception(exc: Exception) -> str:
    text = str(exc).strip().splitlines()
    return text[0][:200] if text else type(exc).__name__


SUPPORTED_EXTENT = (1e-100, 1e100)
"""Smallest and largest bounding-box extent of a mesh, in its units."""
SAFE_EXTENT = (2.0**-12, 2.0**24)
"""Largest bounding-box extents, in mesh units, that the pipeline runs on as given; a mesh
outside is described in units scaled by a power of two (exact), so that volumes, areas and
eigenvalues neither overflow nor underflow."""


def unit_scale(mesh: trimesh.Trimesh) -> float:
    """The power of two that brings a mesh's largest extent into [1, 2), or 1 when it is safe.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        A validated mesh.

    Returns
    -------
    float
        Factor to multiply the coordinates by: 1.0 when the largest extent lies
        within :data:`SAFE_EXTENT`.
    """
    vertices = np.asarray(mesh.vertices)
    extent = float((vertices.max(axis=0) - vertices.min(axis=0)).max())
    low, high = SAFE_EXTENT
    if low <= extent <= high:
        return 1.0
    return float(2.0 ** -np.floor(np.log2(extent)))


def validate_mesh(mesh: trimesh.Trimesh, limits: MeshLimits | None = None) -> None:
    """Check that a mesh can be voxelized.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The mesh to check.
    limits : MeshLimits, optional
        Size caps.

    Raises
    ------
    MeshError
        Naming the first problem found.
    """
    limits = limits or MeshLimits()
    vertices = np.asarray(mesh.vertices)
    faces = np.asarray(mesh.faces)
    if len(vertices) == 0:
        raise MeshError("the mesh has no vertices")
    if len(faces) == 0:
        raise MeshError("the mesh has no faces")
    if len(vertices) > limits.max_vertices:
        raise MeshError(
            f"the mesh has {len(vertices)} vertices, more than the cap of {limits.max_vertices}"
        )
    if len(faces) > limits.max_faces:
        raise MeshError(f"the mesh has {len(faces)} faces, more than the cap of {limits.max_faces}")
    if not np.all(np.isfinite(vertices)):
        raise MeshError("the mesh has non-finite vertex coordinates (NaN or infinity)")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise MeshError(
            f"a face refers to vertex {int(faces.max())}, but the mesh has only "
            f"{len(vertices)} vertices"
        )
    used = vertices[np.unique(faces)]
    extents = used.max(axis=0) - used.min(axis=0)
    scale = float(extents.max())
    if 0 < scale and not SUPPORTED_EXTENT[0] <= scale <= SUPPORTED_EXTENT[1]:
        raise MeshError(
            f"the mesh spans {scale:.3g} units; meshes from {SUPPORTED_EXTENT[0]:g} to "
            f"{SUPPORTED_EXTENT[1]:g} units across are supported (their volumes must be "
            "representable): rescale it"
        )
    if scale <= 0 or float(extents.min()) <= 1e-9 * scale:
        raise MeshError(
            "the mesh's bounding box is degenerate (flat or a point): "
            f"extents {np.array2string(extents, precision=4)}"
        )
    triangles = vertices[faces] / scale  # relative units: no underflow at any scale
    doubled_areas = np.linalg.norm(
        np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1
    )
    if not doubled_areas.max() > 1e-12:
        raise MeshError(
            f"the mesh's {len(faces)} faces have no area: every one is degenerate "
            "(repeated or collinear vertices)"
        )
