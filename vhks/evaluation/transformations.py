"""Query transformations in the spirit of SHREC'10 robust retrieval.

Each transformation takes a mesh and a strength 1 … 5 and returns a new mesh;
[`transform`][vhks.evaluation.transformations.transform] draws its randomness from a generator
seeded by (seed, transformation, strength), so a query set is reproducible; ``mixed`` draws its
three transformations per shape as well (see [`mixed`][vhks.evaluation.transformations.mixed]).
Isometry is not synthesized: other poses of the same shape come from the data.

Lengths are relative to the mesh's bounding-box diagonal d.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from vhks.errors import ConfigError

STRENGTHS: tuple[int, ...] = (1, 2, 3, 4, 5)


def _diagonal(mesh: trimesh.Trimesh) -> float:
    return float(np.linalg.norm(mesh.extents))


def _rebuild(vertices: np.ndarray, faces: np.ndarray) -> trimesh.Trimesh:
    return trimesh.Trimesh(np.asarray(vertices, dtype=np.float64), np.asarray(faces), process=False)


def scale(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Global scaling about the centroid by 2^(±strength/5): ×0.5 or ×2 at strength 5."""
    factor = 2.0 ** (rng.choice([-1, 1]) * strength / 5)
    centre = mesh.vertices.mean(axis=0)
    return _rebuild(centre + (mesh.vertices - centre) * factor, mesh.faces)


def local_scale(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Inflate a ball of radius 0.2 d around a random vertex by up to 1 + 0.15·strength.

    The factor falls off as (1 − ρ²)², which keeps the map monotone along rays
    from the centre (no folds) up to strength 5.
    """
    vertices = np.array(mesh.vertices)
    centre = vertices[rng.integers(len(vertices))]
    radius = 0.2 * _diagonal(mesh)
    rho = np.linalg.norm(vertices - centre, axis=1) / radius
    weight = np.where(rho < 1, (1 - rho**2) ** 2, 0.0)
    grow = 1 + 0.15 * strength * weight
    return _rebuild(centre + (vertices - centre) * grow[:, None], mesh.faces)


def noise(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Gaussian displacement of every vertex along its normal, σ = 0.002·strength·d."""
    sigma = 0.002 * strength * _diagonal(mesh)
    offset = rng.normal(0.0, sigma, len(mesh.vertices))
    return _rebuild(mesh.vertices + mesh.vertex_normals * offset[:, None], mesh.faces)


def shot_noise(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Spikes: 0.2·strength % of the vertices pushed out or in along the normal by 0.05 d."""
    vertices = np.array(mesh.vertices)
    count = max(1, round(0.002 * strength * len(vertices)))
    chosen = rng.choice(len(vertices), size=count, replace=False)
    sign = rng.choice([-1.0, 1.0], size=count)
    vertices[chosen] += mesh.vertex_normals[chosen] * (0.05 * _diagonal(mesh) * sign)[:, None]
    return _rebuild(vertices, mesh.faces)


def holes(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """``strength`` holes: the faces within 0.03 d of random vertices are removed."""
    centres = mesh.vertices[rng.choice(len(mesh.vertices), size=strength, replace=False)]
    distance, _ = cKDTree(centres).query(mesh.triangles_center)
    return _rebuild(mesh.vertices, mesh.faces[distance > 0.03 * _diagonal(mesh)])


def micro_holes(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """20·strength single-face holes at random."""
    count = min(len(mesh.faces) - 4, 20 * strength)
    removed = rng.choice(len(mesh.faces), size=count, replace=False)
    keep = np.ones(len(mesh.faces), dtype=bool)
    keep[removed] = False
    return _rebuild(mesh.vertices, mesh.faces[keep])


def sampling(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Re-meshing: midpoint subdivision at strengths 1–2, vertex clustering at 3–5.

    The clustering cell is 0.005·(strength − 2)·d: 0.5 %, 1 % and 1.5 % of the
    diagonal. The grid's offset is random.
    """
    if strength <= 2:
        vertices, faces = np.array(mesh.vertices), np.array(mesh.faces)
        for _ in range(strength):
            vertices, faces = trimesh.remesh.subdivide(vertices, faces)
        return _rebuild(vertices, faces)
    cell = 0.005 * (strength - 2) * _diagonal(mesh)
    key = np.floor((mesh.vertices - mesh.bounds[0]) / cell + rng.random(3)).astype(np.int64)
    _, cluster, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    cluster = cluster.ravel()
    merged = np.zeros((len(counts), 3))
    np.add.at(merged, cluster, mesh.vertices)
    merged /= counts[:, None]
    faces = cluster[mesh.faces]
    proper = (
        (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    )
    faces = faces[proper]
    _, first = np.unique(np.sort(faces, axis=1), axis=0, return_index=True)
    return _rebuild(merged, faces[np.sort(first)])


def topology(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Glue parts across narrow gaps: facing vertex pairs closer than 0.01·strength·d weld.

    A pair is a gap, not a part's thickness, when the segment between the two
    vertices leaves the surface on the outside at both ends (within 60° of
    either normal). Both vertices move to their midpoint. ``rng`` is unused: the
    welds are a deterministic function of the shape.
    """
    del rng
    vertices = np.array(mesh.vertices)
    normals = mesh.vertex_normals
    pairs = cKDTree(vertices).query_pairs(0.01 * strength * _diagonal(mesh), output_type="ndarray")
    if len(pairs) == 0:
        return _rebuild(vertices, mesh.faces)
    i, j = pairs[:, 0], pairs[:, 1]
    gap = vertices[j] - vertices[i]
    length = np.linalg.norm(gap, axis=1)
    facing = (np.einsum("ij,ij->i", gap, normals[i]) > 0.5 * length) & (
        np.einsum("ij,ij->i", -gap, normals[j]) > 0.5 * length
    )
    i, j = i[facing], j[facing]
    midpoint = (vertices[i] + vertices[j]) / 2
    vertices[i] = midpoint
    vertices[j] = midpoint
    return _rebuild(vertices, mesh.faces)


def rotation(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Turn about the centroid by 18°·strength about a uniformly random axis.

    A rigid motion every part ignores in the continuum: what moves is where the grid's
    cells fall on the solid, the floor of every voxel descriptor's noise.
    """
    axis = rng.normal(size=3)
    turn = trimesh.transformations.rotation_matrix(
        np.pi / 10 * strength, axis / np.linalg.norm(axis), mesh.vertices.mean(axis=0)
    )
    return _rebuild(trimesh.transform_points(mesh.vertices, turn), mesh.faces)


def mesh_digest(mesh: trimesh.Trimesh) -> int:
    """A digest of a mesh's vertices and faces, the same on every platform.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        V vertices (V × 3) and F faces (F × 3).

    Returns
    -------
    int
        64 bits of BLAKE2b over the vertices as little-endian float64, then the faces
        as little-endian int64.
    """
    vertices = np.ascontiguousarray(mesh.vertices, dtype="<f8")
    faces = np.ascontiguousarray(mesh.faces, dtype="<i8")
    digest = hashlib.blake2b(vertices.tobytes() + faces.tobytes(), digest_size=8).digest()
    return int.from_bytes(digest, "little")


def mixed(mesh: trimesh.Trimesh, strength: int, rng: np.random.Generator) -> trimesh.Trimesh:
    """Three different transformations of the others, in random order, at this strength.

    Rotation, a rigid motion, is left out of the draw: its row measures it alone. Which
    three is drawn from ``rng`` together with the mesh's digest: with ``rng`` alone, every
    shape of a query set would get the same three at a strength, and a set's mixed row
    would measure one triple per strength whatever its number of shapes.
    """
    for name in _mixed_names(mesh, rng):
        mesh = TRANSFORMATIONS[name](mesh, strength, rng)
    return mesh


def _mixed_names(mesh: trimesh.Trimesh, rng: np.random.Generator) -> tuple[str, ...]:
    names = [name for name in TRANSFORMATIONS if name not in ("mixed", "rotation")]
    choice = np.random.default_rng([int(rng.integers(2**32)), mesh_digest(mesh)])
    return tuple(str(name) for name in choice.choice(names, size=3, replace=False))


def mixed_draw(mesh: trimesh.Trimesh, strength: int, seed: int = 0) -> tuple[str, ...]:
    """The three transformations ``transform(mesh, "mixed", strength, seed)`` applies.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The null shape.
    strength : int
        1 (mild) … 5 (strong).
    seed : int
        The query set's seed.

    Returns
    -------
    tuple of str
        Three keys of [`TRANSFORMATIONS`][vhks.evaluation.transformations.TRANSFORMATIONS],
        in the order they are applied.
    """
    return _mixed_names(mesh, _generator("mixed", strength, seed))


def _generator(name: str, strength: int, seed: int) -> np.random.Generator:
    return np.random.default_rng([seed, list(TRANSFORMATIONS).index(name), strength])


TRANSFORMATIONS: dict[str, Callable[[trimesh.Trimesh, int, np.random.Generator], trimesh.Trimesh]]
TRANSFORMATIONS = {
    "topology": topology,
    "holes": holes,
    "micro holes": micro_holes,
    "scale": scale,
    "local scale": local_scale,
    "sampling": sampling,
    "noise": noise,
    "shot noise": shot_noise,
    "mixed": mixed,
    "rotation": rotation,
}
"""The synthetic transformations by name: the paper's Table 1 rows but isometry, and a
rotation (added last, so that the seeds of the others are as they were)."""

DRAW_VERSIONS: dict[str, int] = {"mixed": 1}
"""Version of each transformation's draw, 0 when absent; raised when the same (mesh, strength,
seed) starts giving another query, so that caches keyed by it are recomputed (mixed, 1: its
triple drawn per shape)."""


def transform(mesh: trimesh.Trimesh, name: str, strength: int, seed: int = 0) -> trimesh.Trimesh:
    """Apply a named transformation at a strength, reproducibly.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The null shape.
    name : str
        A key of [`TRANSFORMATIONS`][vhks.evaluation.transformations.TRANSFORMATIONS].
    strength : int
        1 (mild) … 5 (strong).
    seed : int
        Together with ``name`` and ``strength``, seeds the randomness (``mixed`` draws
        which three transformations it applies with the mesh's digest as well).

    Returns
    -------
    trimesh.Trimesh
        The transformed copy; ``mesh`` is not modified.
    """
    if name not in TRANSFORMATIONS:
        known = ", ".join(TRANSFORMATIONS)
        raise ConfigError(f"unknown transformation {name!r}; choose one of {known}")
    if strength not in STRENGTHS:
        raise ConfigError(f"strength must be one of 1-5, got {strength}")
    return TRANSFORMATIONS[name](mesh.copy(), strength, _generator(name, strength, seed))
