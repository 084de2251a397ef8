"""Orientation: the parts of a polygon soup, with their faces made to agree, outward.

The solids of [`vhks.voxelize`][vhks.voxelize] take the union of the parts' ray parity
([`vhks.rays`][vhks.rays]), so they need the parts: the sets of faces joined through
manifold edges. The same graph orients each part, which the winding-number
rule of [`vhks.rays`][vhks.rays] (and any use of the normals) needs, since real models
have faces flipped at random and whole parts inside out.

[`orient_parts`][vhks.orientation.orient_parts] repairs this with graph connectivity alone, no
traversal in Python: two faces that share a manifold edge agree when they traverse it in opposite
directions. On the *double cover* of the face graph (each face once as given, once flipped), an
agreeing pair links the same copies and a disagreeing pair links opposite copies; the connected
components of the cover then split every orientable part into its two consistent orientations, and a
face is flipped when its flipped copy lies in the lower-numbered one. Finally a part whose signed
volume is negative is turned inside out as a whole, so that every closed part encloses its solid
with winding number +1.

A part is a set of faces connected through manifold edges (shared by exactly
two faces). Consequence: a sealed cavity (a closed inner surface facing
inwards) is oriented outwards like any other part, and so filled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph


@dataclass(frozen=True)
class OrientedFaces:
    """Faces of a soup with consistent, outward orientation per part.

    Attributes
    ----------
    faces : np.ndarray of int64, shape (M, 3)
        Vertex indices, reordered where a face was flipped.
    part : np.ndarray of int64, shape (M,)
        Part of each face, 0 … n_parts − 1.
    n_parts : int
        Number of parts (edge-connected face sets).
    closed : np.ndarray of bool, shape (n_parts,)
        True for parts without a boundary or non-manifold edge.
    """

    faces: np.ndarray
    part: np.ndarray
    n_parts: int
    closed: np.ndarray


def orient_parts(vertices: np.ndarray, faces: np.ndarray) -> OrientedFaces:
    """Orient every part of a soup consistently and with positive volume.

    Parameters
    ----------
    vertices : np.ndarray, shape (V, 3)
        Vertex coordinates, mesh units.
    faces : np.ndarray of int, shape (M, 3)
        Triangles as vertex indices; shared edges must share vertex indices
        (merge duplicate vertices first).

    Returns
    -------
    OrientedFaces
        The reoriented faces and their parts.
    """
    faces = np.asarray(faces, dtype=np.int64)
    m = len(faces)
    pairs, agree, edge_faces, edge_count = _manifold_pairs(faces)
    a, b = pairs[:, 0], pairs[:, 1]
    # double cover: face f as given is node f, flipped it is node f + m
    rows = np.concatenate([a, a + m, np.where(agree, a, a + m), np.where(agree, a + m, a)])
    cols = np.concatenate([np.where(agree, b, b + m), np.where(agree, b + m, b), b, b + m])
    graph = sp.coo_array((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(2 * m, 2 * m))
    _, cover = csgraph.connected_components(graph, directed=False)
    flip = cover[:m] > cover[m:]
    oriented = faces.copy()
    oriented[flip] = oriented[flip][:, ::-1]
    n_parts, part = csgraph.connected_components(
        sp.coo_array((np.ones(len(a), dtype=np.int8), (a, b)), shape=(m, m)), directed=False
    )
    inside_out = _signed_volumes(vertices, oriented, part, n_parts) < 0
    outward = inside_out[part]
    oriented[outward] = oriented[outward][:, ::-1]
    open_edge_faces = edge_faces[edge_count != 2]
    closed = np.ones(n_parts, dtype=bool)
    closed[part[open_edge_faces]] = False
    return OrientedFaces(
        faces=oriented,
        part=part,
        n_parts=int(n_parts),
        closed=closed,
    )


def _manifold_pairs(
    faces: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Face pairs across manifold edges, and every edge's use count.

    Returns
    -------
    pairs : np.ndarray of int64, shape (P, 2)
        The two faces of each edge used by exactly two faces.
    agree : np.ndarray of bool, shape (P,)
        True when the two traverse the edge in opposite directions.
    edge_faces : np.ndarray of int64, shape (3M,)
        Face of each directed edge, grouped by undirected edge.
    edge_count : np.ndarray of int64, shape (3M,)
        Number of faces using that directed edge's undirected edge.
    """
    m = len(faces)
    start = faces.reshape(-1)
    end = np.roll(faces, -1, axis=1).reshape(-1)
    face_of = np.repeat(np.arange(m), 3)
    proper = start != end  # a degenerate face's collapsed edge joins nothing
    start, end, face_of = start[proper], end[proper], face_of[proper]
    low, high = np.minimum(start, end), np.maximum(start, end)
    order = np.lexsort((high, low))
    low, high, face_of = low[order], high[order], face_of[order]
    forward = (start < end)[order]
    new_edge = np.r_[True, (low[1:] != low[:-1]) | (high[1:] != high[:-1])]
    edge_id = np.cumsum(new_edge) - 1
    counts = np.bincount(edge_id)
    edge_count = counts[edge_id]
    first = np.flatnonzero(new_edge & (edge_count == 2))
    pairs = np.stack([face_of[first], face_of[first + 1]], axis=1)
    agree = forward[first] != forward[first + 1]
    keep = pairs[:, 0] != pairs[:, 1]
    return pairs[keep], agree[keep], face_of, edge_count


def _signed_volumes(
    vertices: np.ndarray, faces: np.ndarray, part: np.ndarray, n_parts: int
) -> np.ndarray:
    """Signed volume of each part, about its own vertex mean (mesh units³)."""
    corners = np.asarray(vertices, dtype=np.float64)[faces]
    centre = np.zeros((n_parts, 3))
    np.add.at(centre, part, corners.mean(axis=1))
    centre /= np.bincount(part, minlength=n_parts)[:, None]
    local = corners - centre[part][:, None, :]
    det = np.einsum("ij,ij->i", local[:, 0], np.cross(local[:, 1], local[:, 2]))
    return np.bincount(part, weights=det / 6, minlength=n_parts)
