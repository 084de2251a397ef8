"""Offscreen pictures of triangle meshes: [`render`][vhks.render.render] and PNG helpers.

A small software rasterizer in numpy, for thumbnails and figures without a
display or an OpenGL context. The camera is orthographic and fitted to the
mesh, so any scale or position fills the frame. Every triangle is tested
against the pixel centres of its bounding box at once (all triangles in a few
vectorized batches), and a z-buffer keeps the nearest surface per pixel.
Pixels are shaded by a headlight,

    I = a + (1 − a) |n · l|,

with l pointing at the viewer and a the ambient share, times the
interpolated per-vertex colour. Normals are smooth across gentle edges and
flat across creases, so both a sphere and a box read correctly.

[`descriptor_colors`][vhks.render.descriptor_colors] paints the boundary with its descriptor as
RGB, as Figure 3 of the VHKS paper does: the first three principal components of the log
VHKS, because the values at neighbouring times are nearly equal.
"""

from __future__ import annotations

import itertools
import logging
import math
import struct
import time
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from vhks.errors import ConfigError, MeshError

if TYPE_CHECKING:
    from vhks.describe import Description

logger = logging.getLogger(__name__)

DEFAULT_VIEW: tuple[float, float] = (20.0, -60.0)
"""Default (elevation, azimuth) of the camera, degrees; z is up."""

TRANSPARENT: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 0.0)
"""Default background: white RGB with zero alpha."""

DEFAULT_GREY = 0.8
"""Grey level of a mesh drawn without colours."""

THUMBNAIL_COLOR: tuple[float, float, float] = (0.62, 0.70, 0.84)
"""Grey-blue of [`thumbnail_png`][vhks.render.thumbnail_png]."""

AMBIENT = 0.25
"""Share of the light that does not depend on the normal."""

MARGIN = 0.05
"""Empty border on each side, as a fraction of the image edge."""

CREASE_DEG = 40.0
"""Edges sharper than this are shaded flat, gentler ones smooth."""

MAX_SIZE = 4096
"""Largest accepted image edge, pixels (after supersampling)."""

_BATCH_CANDIDATES = 1 << 21
"""Triangle-pixel pairs tested per batch: bounds the memory of large images."""

_INSIDE_TOL = 1e-9
"""Slack on barycentric coordinates so that shared edges leave no cracks."""


@dataclass(frozen=True)
class Camera:
    """An orthographic camera fitted to a mesh.

    Attributes
    ----------
    toward_viewer : np.ndarray, shape (3,)
        Unit vector from the scene to the eye (also the headlight direction).
    right : np.ndarray, shape (3,)
        Unit vector along the image's columns.
    up : np.ndarray, shape (3,)
        Unit vector against the image's rows.
    centre : np.ndarray, shape (2,)
        Point of the view plane, in mesh units along (right, up), at the image centre.
    scale : float
        Pixels per mesh unit.
    size : int
        Image edge, pixels.
    """

    toward_viewer: np.ndarray
    right: np.ndarray
    up: np.ndarray
    centre: np.ndarray
    scale: float
    size: int

    @classmethod
    def fit(
        cls, vertices: np.ndarray, view: tuple[float, float], size: int, margin: float = MARGIN
    ) -> Camera:
        """Look at ``vertices`` from ``view`` so that they fill a ``size``² image.

        Parameters
        ----------
        vertices : np.ndarray, shape (V, 3)
            Points to frame, mesh units.
        view : tuple of float
            (elevation, azimuth) in degrees, z up, as in matplotlib's ``view_init``.
        size : int
            Image edge, pixels.
        margin : float
            Empty border on each side, fraction of ``size``.

        Returns
        -------
        Camera
        """
        elevation, azimuth = np.radians(view)
        toward_viewer = np.array(
            [
                math.cos(elevation) * math.cos(azimuth),
                math.cos(elevation) * math.sin(azimuth),
                math.sin(elevation),
            ]
        )
        # z × toward_viewer, normalised: defined even looking straight down
        right = np.array([-math.sin(azimuth), math.cos(azimuth), 0.0])
        up = np.cross(toward_viewer, right)
        plane = vertices @ np.stack([right, up], axis=1)
        low, high = plane.min(axis=0), plane.max(axis=0)
        extent = float((high - low).max())
        scale = (1 - 2 * margin) * size / extent if extent > 0 else 1.0
        return cls(toward_viewer, right, up, (low + high) / 2, scale, size)

    def project(self, points: np.ndarray) -> np.ndarray:
        """Image coordinates and depth of points.

        Parameters
        ----------
        points : np.ndarray, shape (n, 3)
            Mesh-unit coordinates.

        Returns
        -------
        np.ndarray, shape (n, 3)
            Column and row in pixels (pixel (i, j) spans [j, j+1) × [i, i+1)),
            and depth in mesh units, smaller nearer.
        """
        half = self.size / 2
        column = (points @ self.right - self.centre[0]) * self.scale + half
        row = half - (points @ self.up - self.centre[1]) * self.scale
        return np.stack([column, row, -(points @ self.toward_viewer)], axis=1)


@dataclass(frozen=True)
class Fragments:
    """The nearest surface point under each covered pixel.

    Attributes
    ----------
    pixel : np.ndarray of int64, shape (P,)
        Flat pixel index, row · size + column, ascending.
    face : np.ndarray of int64, shape (P,)
        Triangle seen at the pixel centre.
    barycentric : np.ndarray, shape (P, 3)
        Weights of the triangle's corners at the pixel centre (sum 1).
    """

    pixel: np.ndarray
    face: np.ndarray
    barycentric: np.ndarray


def render(
    mesh: trimesh.Trimesh,
    size: int = 256,
    colors: np.ndarray | None = None,
    view: tuple[float, float] = DEFAULT_VIEW,
    background: tuple[float, ...] = TRANSPARENT,
    supersampling: int = 1,
) -> np.ndarray:
    """Picture a mesh offscreen, shaded by its normals.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The triangles to draw; neither closed nor consistently wound need it be.
    size : int
        Image edge, pixels.
    colors : np.ndarray, shape (V, 3), optional
        Per-vertex RGB in [0, 1], interpolated over the triangles and
        multiplied by the shading; light grey when omitted.
    view : tuple of float
        (elevation, azimuth) of the camera in degrees, z up.
    background : tuple of float
        RGBA (or RGB, opaque) in [0, 1] of the uncovered pixels.
    supersampling : int
        Render at this many times ``size`` per edge and average down: smooth
        silhouettes at ``supersampling``² the cost.

    Returns
    -------
    np.ndarray of uint8, shape (size, size, 4)
        RGBA image, row 0 at the top.

    Raises
    ------
    MeshError
        For a mesh with no triangles or non-finite coordinates.
    ConfigError
        For a bad size, view, colour array or background.
    """
    clock = time.perf_counter()
    vertices, faces = _checked_mesh(mesh)
    vertex_colors = _checked_colors(colors, len(vertices))
    fill = _checked_background(background)
    full = _checked_size(size, supersampling)
    referenced = np.zeros(len(vertices), dtype=bool)
    referenced[faces.ravel()] = True
    camera = Camera.fit(vertices[referenced], _checked_view(view), full)
    fragments = rasterize(camera.project(vertices), faces, full)
    rgb = _shade(fragments, vertices, faces, vertex_colors, camera.toward_viewer)
    image = _downsample(_compose(fragments.pixel, rgb, full, fill), supersampling, fill)
    logger.debug(
        "rendered %d faces at %d² (×%d) in %.1f ms",
        len(faces),
        size,
        supersampling,
        1e3 * (time.perf_counter() - clock),
    )
    return np.rint(image * 255).astype(np.uint8)


def rasterize(screen: np.ndarray, faces: np.ndarray, size: int) -> Fragments:
    """Z-buffered coverage of pixel centres by triangles.

    Parameters
    ----------
    screen : np.ndarray, shape (V, 3)
        Vertex column, row (pixels) and depth (smaller nearer), from
        [`Camera.project`][vhks.render.Camera.project].
    faces : np.ndarray of int, shape (F, 3)
        Vertex indices of the triangles.
    size : int
        Image edge, pixels.

    Returns
    -------
    Fragments
        For each pixel whose centre some triangle covers, the nearest one.
    """
    setup = _TriangleSetup.build(screen[faces], size)
    depth = np.full(size * size, np.inf)
    owner = np.full(size * size, -1, dtype=np.int64)
    face = np.zeros(size * size, dtype=np.int64)
    weights = np.zeros((size * size, 2))
    for first_id, batch in _batches(setup.counts):
        pixel, triangle, lam1, lam2, z = setup.cover(batch)
        np.minimum.at(depth, pixel, z)
        nearest = np.flatnonzero(z == depth.take(pixel))
        # exact depth ties (shared edges) must leave one writer per pixel
        candidate = first_id + nearest
        np.maximum.at(owner, pixel.take(nearest), candidate)
        nearest = nearest[owner.take(pixel.take(nearest)) == candidate]
        target = pixel.take(nearest)
        face[target] = setup.face.take(triangle.take(nearest))
        weights[target, 0] = lam1.take(nearest)
        weights[target, 1] = lam2.take(nearest)
    covered = np.flatnonzero(owner >= 0)
    lam = weights[covered]
    barycentric = np.column_stack([1 - lam.sum(axis=1), lam])
    return Fragments(covered, face[covered], barycentric)


@dataclass(frozen=True)
class _TriangleSetup:
    """Per-triangle pixel boxes and affine maps, one contiguous array per quantity.

    ``start`` holds λ₁, λ₂ and depth at the box's first pixel centre, ``step_column``
    and ``step_row`` their change per pixel; 1-D arrays gather fastest with ``take``.
    """

    size: int
    face: np.ndarray
    column: np.ndarray
    row: np.ndarray
    width: np.ndarray
    counts: np.ndarray
    start: np.ndarray
    step_column: np.ndarray
    step_row: np.ndarray

    @classmethod
    def build(cls, corners: np.ndarray, size: int) -> _TriangleSetup:
        """Set up triangles of screen ``corners`` (F, 3, 3) for a ``size``² image."""
        a, b, c = corners[:, 0], corners[:, 1], corners[:, 2]
        e1, e2 = b[:, :2] - a[:, :2], c[:, :2] - a[:, :2]
        det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
        columns = _pixel_span(corners[:, :, 0], size)
        rows = _pixel_span(corners[:, :, 1], size)
        counts = (columns[1] - columns[0]) * (rows[1] - rows[0])
        # edge-on triangles cover no area; their neighbours fill the pixels
        kept = np.flatnonzero((np.abs(det) > 1e-12) & (counts > 0))
        a, b, c, e1, e2, det = a[kept], b[kept], c[kept], e1[kept], e2[kept], det[kept]
        column, row = columns[0][kept], rows[0][kept]
        # λ₁, λ₂ as functions of the pixel centre p: cross(p − a, e) / det
        dx, dy = column + 0.5 - a[:, 0], row + 0.5 - a[:, 1]
        lam1 = np.stack([dx * e2[:, 1] - dy * e2[:, 0], e2[:, 1], -e2[:, 0]]) / det
        lam2 = np.stack([dy * e1[:, 0] - dx * e1[:, 1], -e1[:, 1], e1[:, 0]]) / det
        depth = (b[:, 2] - a[:, 2]) * lam1 + (c[:, 2] - a[:, 2]) * lam2
        depth[0] += a[:, 2]
        maps = np.stack([lam1, lam2, depth], axis=1)  # (term, quantity, triangle)
        return cls(
            size=size,
            face=kept,
            column=column,
            row=row,
            width=columns[1][kept] - column,
            counts=counts[kept],
            start=np.ascontiguousarray(maps[0]),
            step_column=np.ascontiguousarray(maps[1]),
            step_row=np.ascontiguousarray(maps[2]),
        )

    def cover(self, batch: slice) -> tuple[np.ndarray, ...]:
        """Covered (triangle, pixel) pairs of a run of triangles.

        Returns the flat pixel index, triangle index (into this setup), λ₁, λ₂
        and depth of each pair whose pixel centre lies inside the triangle.
        """
        counts = self.counts[batch]
        triangle = np.repeat(np.arange(batch.start, batch.stop), counts)
        offset = np.arange(len(triangle)) - np.repeat(np.cumsum(counts) - counts, counts)
        down, across = np.divmod(offset, np.repeat(self.width[batch], counts))
        lam1 = self._over_boxes(0, batch, down, across)
        lam2 = self._over_boxes(1, batch, down, across)
        inside = np.flatnonzero(
            (lam1 >= -_INSIDE_TOL) & (lam2 >= -_INSIDE_TOL) & (lam1 + lam2 <= 1 + _INSIDE_TOL)
        )
        triangle, down, across = triangle.take(inside), down.take(inside), across.take(inside)
        depth = self._at(2, triangle, down, across)
        pixel = (self.row.take(triangle) + down) * self.size + self.column.take(triangle) + across
        return pixel, triangle, lam1.take(inside), lam2.take(inside), depth

    def _over_boxes(
        self, quantity: int, batch: slice, down: np.ndarray, across: np.ndarray
    ) -> np.ndarray:
        """λ₁, λ₂ or depth (0, 1, 2) at every pixel centre of a run of triangles' boxes."""
        counts = self.counts[batch]
        # a repeat is a sequential copy, several times faster than a gather of the same size
        return (
            np.repeat(self.start[quantity, batch], counts)
            + across * np.repeat(self.step_column[quantity, batch], counts)
            + down * np.repeat(self.step_row[quantity, batch], counts)
        )

    def _at(
        self, quantity: int, triangle: np.ndarray, down: np.ndarray, across: np.ndarray
    ) -> np.ndarray:
        """λ₁, λ₂ or depth (0, 1, 2) of triangles at pixel offsets into their boxes."""
        return (
            self.start[quantity].take(triangle)
            + across * self.step_column[quantity].take(triangle)
            + down * self.step_row[quantity].take(triangle)
        )


def _pixel_span(coordinate: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """First and one-past-last pixel whose centre lies in each triangle's extent, clipped."""
    first = np.ceil(coordinate.min(axis=1) - 0.5).clip(0, size).astype(np.int64)
    stop = (np.floor(coordinate.max(axis=1) - 0.5) + 1).clip(0, size).astype(np.int64)
    return first, np.maximum(stop, first)


def _batches(counts: np.ndarray) -> list[tuple[int, slice]]:
    """Runs of triangles of about `_BATCH_CANDIDATES` candidate pixels each.

    Each run comes with the id of its first candidate, so that ids are unique
    and ascending over the runs.
    """
    if len(counts) == 0:
        return []
    before = np.concatenate([[0], np.cumsum(counts)])
    marks = np.arange(_BATCH_CANDIDATES, before[-1], _BATCH_CANDIDATES)
    cuts = np.unique(np.concatenate([[0], np.searchsorted(before, marks), [len(counts)]]))
    return [(int(before[lo]), slice(int(lo), int(hi))) for lo, hi in itertools.pairwise(cuts)]


def _shade(
    fragments: Fragments,
    vertices: np.ndarray,
    faces: np.ndarray,
    vertex_colors: np.ndarray | None,
    light: np.ndarray,
) -> np.ndarray:
    """Headlit colour of each fragment, RGB in [0, 1], shape (P, 3)."""
    normal = _interpolate(corner_normals(vertices, faces), fragments)
    length = np.maximum(np.linalg.norm(normal, axis=1), np.float32(1e-30))
    brightness = np.abs(normal @ light.astype(np.float32)) / length
    intensity = (AMBIENT + (1 - AMBIENT) * brightness)[:, None]
    if vertex_colors is None:
        return np.repeat(DEFAULT_GREY * intensity, 3, axis=1)
    return np.clip(_interpolate(vertex_colors[faces], fragments) * intensity, 0.0, 1.0)


def _interpolate(corner_values: np.ndarray, fragments: Fragments) -> np.ndarray:
    """Barycentric blend of per-corner values (F, 3, 3) at the fragments: (P, 3), float32."""
    # float32 and a flat row gather: shading needs no more precision, and it halves the traffic
    rows = corner_values.astype(np.float32).reshape(-1, 9).take(fragments.face, axis=0)
    weights = fragments.barycentric.astype(np.float32)
    return np.einsum("pck,pc->pk", rows.reshape(-1, 3, 3), weights)


def corner_normals(
    vertices: np.ndarray, faces: np.ndarray, crease_deg: float = CREASE_DEG
) -> np.ndarray:
    """Shading normal at each triangle corner: smooth, except across creases.

    The smooth normal of a vertex averages the normals of its triangles
    weighted by their angle there, which does not depend on how a flat side
    is cut into triangles: at a box corner it lies 55° from every side.

    Parameters
    ----------
    vertices : np.ndarray, shape (V, 3)
        Mesh-unit coordinates.
    faces : np.ndarray of int, shape (F, 3)
        Triangles.
    crease_deg : float
        A corner whose smooth vertex normal is farther than this from its
        face normal takes the face normal.

    Returns
    -------
    np.ndarray, shape (F, 3, 3)
        Unit normals (zero for degenerate triangles), per face and corner.
    """
    corners = vertices[faces]
    edge01, edge02 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    edge12 = corners[:, 2] - corners[:, 1]
    area_normal = np.cross(edge01, edge02)
    face_normal = _unit(area_normal)
    # the angle at a corner, from the dot product of the two edges leaving it
    edge_dots = np.stack(
        [
            np.einsum("fk,fk->f", edge01, edge02),
            -np.einsum("fk,fk->f", edge01, edge12),
            np.einsum("fk,fk->f", edge02, edge12),
        ],
        axis=1,
    )
    angle = np.arctan2(np.linalg.norm(area_normal, axis=1)[:, None], edge_dots)
    weighted = angle[:, :, None] * face_normal[:, None, :]  # (face, corner, axis)
    summed = np.stack(
        [
            np.bincount(faces.ravel(), weighted[:, :, axis].ravel(), len(vertices))
            for axis in range(3)
        ],
        axis=1,
    )
    smooth = _unit(summed)[faces]
    agree = np.einsum("fck,fk->fc", smooth, face_normal) >= math.cos(math.radians(crease_deg))
    return np.where(agree[:, :, None], smooth, face_normal[:, None, :])


def _unit(vectors: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(vectors, axis=-1, keepdims=True)
    return np.divide(vectors, length, out=np.zeros_like(vectors), where=length > 0)


def _compose(pixel: np.ndarray, rgb: np.ndarray, size: int, fill: np.ndarray) -> np.ndarray:
    """Opaque fragments over the background: float RGBA image, shape (size, size, 4)."""
    image = np.empty((size * size, 4), dtype=np.float32)
    image[:] = fill
    image[pixel, :3] = rgb
    image[pixel, 3] = 1.0
    return image.reshape(size, size, 4)


def _downsample(image: np.ndarray, factor: int, fill: np.ndarray) -> np.ndarray:
    """Average ``factor``² blocks of an RGBA float image, weighting colour by alpha."""
    if factor == 1:
        return image
    image[..., :3] *= image[..., 3:]
    size = image.shape[0] // factor
    blocks = np.zeros((size, size, 4), dtype=image.dtype)
    # factor² strided sums beat a reshaped mean over two non-adjacent axes
    for down in range(factor):
        for across in range(factor):
            blocks += image[down::factor, across::factor]
    blocks /= factor * factor
    alpha = blocks[..., 3:]
    rgb = np.where(alpha > 0, blocks[..., :3] / np.maximum(alpha, 1e-12), fill[:3])
    return np.concatenate([rgb, alpha], axis=-1)


def _checked_mesh(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if len(faces) == 0 or len(vertices) == 0:
        raise MeshError("the mesh has no triangles to draw")
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise MeshError(f"faces must be triangles, shape (F, 3), got {faces.shape}")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise MeshError(f"face indices must lie in [0, {len(vertices)})")
    if not np.all(np.isfinite(vertices)):
        raise MeshError("the mesh has non-finite vertex coordinates (NaN or infinity)")
    return vertices, faces


def _checked_colors(colors: np.ndarray | None, n_vertices: int) -> np.ndarray | None:
    if colors is None:
        return None
    colors = np.asarray(colors, dtype=np.float64)
    if colors.shape != (n_vertices, 3):
        raise ConfigError(f"colors must have shape ({n_vertices}, 3), got {colors.shape}")
    if not np.all(np.isfinite(colors)):
        raise ConfigError("colors must be finite")
    return np.clip(colors, 0.0, 1.0)


def _checked_background(background: tuple[float, ...]) -> np.ndarray:
    fill = np.asarray(background, dtype=np.float64).ravel()
    if len(fill) == 3:
        fill = np.append(fill, 1.0)
    if len(fill) != 4 or not np.all((fill >= 0) & (fill <= 1)):
        raise ConfigError(f"background must be RGB or RGBA in [0, 1], got {background}")
    return fill


def _checked_size(size: int, supersampling: int) -> int:
    if not all(isinstance(n, int | np.integer) for n in (size, supersampling)):
        raise ConfigError(f"size and supersampling must be integers, got {size}, {supersampling}")
    if not 1 <= supersampling <= 8:
        raise ConfigError(f"supersampling must lie in [1, 8], got {supersampling}")
    if not 1 <= size * supersampling <= MAX_SIZE:
        raise ConfigError(
            f"size × supersampling must lie in [1, {MAX_SIZE}], got {size} × {supersampling}"
        )
    return int(size * supersampling)


def _checked_view(view: tuple[float, float]) -> tuple[float, float]:
    angles = np.asarray(view, dtype=np.float64).ravel()
    if len(angles) != 2 or not np.all(np.isfinite(angles)):
        raise ConfigError(f"view must be (elevation, azimuth) in degrees, got {view}")
    return float(angles[0]), float(angles[1])


def to_png(image: np.ndarray) -> bytes:
    """Encode an RGBA (or RGB) uint8 image as PNG bytes.

    A minimal encoder (8-bit colour, the "Up" filter on every row, zlib level
    6; a 192² thumbnail comes out smaller than Pillow's): loading an imaging
    library for this would dominate the cost of a worker's first thumbnail.

    Parameters
    ----------
    image : np.ndarray of uint8, shape (H, W, 4) or (H, W, 3)

    Returns
    -------
    bytes
        The PNG file.
    """
    pixels = np.asarray(image)
    if (
        pixels.dtype != np.uint8
        or pixels.ndim != 3
        or pixels.shape[2] not in (3, 4)
        or 0 in pixels.shape[:2]
    ):
        raise ConfigError(
            f"an image must be (H, W, 3 or 4) uint8, got {pixels.dtype} of shape {pixels.shape}"
        )
    height, width, channels = pixels.shape
    scanlines = pixels.reshape(height, -1)
    rows = np.empty((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 0] = _PNG_FILTER_UP
    rows[:, 1:] = np.diff(scanlines, axis=0, prepend=np.zeros_like(scanlines[:1]))  # mod 256
    header = struct.pack(">IIBBBBB", width, height, 8, _PNG_COLOR_TYPE[channels], 0, 0, 0)
    return b"".join(
        [
            b"\x89PNG\r\n\x1a\n",
            _png_chunk(b"IHDR", header),
            _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)),
            _png_chunk(b"IEND", b""),
        ]
    )


_PNG_COLOR_TYPE = {3: 2, 4: 6}
"""PNG colour type of RGB and RGBA."""
_PNG_FILTER_UP = 2
"""Each byte minus the one above it: smooth renders compress better than unfiltered."""


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    crc = zlib.crc32(data, zlib.crc32(kind))
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def save_png(image: np.ndarray, path: str | Path) -> None:
    """Write an image (see [`to_png`][vhks.render.to_png]) to a PNG file; OSError when it cannot."""
    Path(path).write_bytes(to_png(image))


def thumbnail_png(mesh: trimesh.Trimesh, size: int = 128) -> bytes:
    """A grey-blue, normal-shaded, antialiased PNG of a mesh, ``size`` pixels square."""
    colors = np.tile(THUMBNAIL_COLOR, (len(mesh.vertices), 1))
    return to_png(render(mesh, size, colors=colors, supersampling=2))


def _principal_components(values: np.ndarray, count: int = 3) -> np.ndarray:
    """Scores of (V, D) values on their first ``count`` principal axes, shape (V, min(count, D)).

    Each axis is oriented so that its scores grow with the row mean (a stable sign).
    """
    centred = values - values.mean(axis=0)
    if values.shape[1] == 1 or not np.any(centred):
        return centred[:, :1]
    _, _, axes = np.linalg.svd(centred, full_matrices=False)
    scores = centred @ axes[:count].T
    trend = centred.mean(axis=1)
    signs = np.sign(scores.T @ trend)
    return scores * np.where(signs == 0, 1.0, signs)


def descriptor_colors(mesh: trimesh.Trimesh, description: Description) -> np.ndarray:
    """Colour the boundary by its descriptor: the first three principal components as RGB.

    Each vertex takes the descriptor of the nearest occupied cell centre. The
    VHKS values at neighbouring time scales are strongly correlated, so their
    logs are projected on their principal axes (over the vertices; each axis
    oriented to grow with the mean log) and channel c shows component c,
    stretched so that its 2nd–98th percentile spans [0, 1]. A descriptor with
    fewer than three components repeats them.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The boundary that was described.
    description : Description
        Its cells (``voxels``, ``origin``, ``pitch``, mesh units) and positive
        ``descriptor`` of shape (N, D).

    Returns
    -------
    np.ndarray, shape (V, 3)
        Per-vertex RGB in [0, 1].
    """
    if description.n_voxels == 0 or description.descriptor.shape[1] == 0:
        raise ConfigError("the description has no cells or no descriptor components")
    centres = description.origin + description.voxels * description.pitch
    _, nearest = cKDTree(centres).query(np.asarray(mesh.vertices, dtype=np.float64))
    values = description.descriptor[nearest]
    logs = np.log(np.maximum(values, np.finfo(np.float64).tiny))
    components = _principal_components(logs)
    channels = [c % components.shape[1] for c in range(3)]
    components = components[:, channels]
    low, high = np.percentile(components, [2, 98], axis=0)
    span = high - low
    stretched = (components - low) / np.where(span > 0, span, 1.0)
    # a constant channel carries no contrast: mid-grey rather than black
    return np.clip(np.where(span > 0, stretched, 0.5), 0.0, 1.0)
