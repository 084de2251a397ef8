"""Surface baseline: the heat kernel signature (HKS) of the boundary mesh (ShapeGoogle).

The Laplace–Beltrami operator of the triangle mesh is discretized by the
cotangent formula (linear finite elements) with a lumped (barycentric) mass,

    S_ij = −(cot α_ij + cot β_ij) / 2,   S_ii = −Σ_j S_ij,   M_ii = Σ_{T ∋ i} |T| / 3,

and HKS(x, t) = Σ_l exp(−λ_l t) φ_l(x)² with S φ = λ M φ, M-orthonormal φ.

Units: times are in units of the surface area A and the signature is K · A,
so the descriptor does not depend on the mesh's units. The default times,
1/625 … 1/156 of A on the paper's log spacing, give the same diffusion length as
the VHKS defaults (64 … 256 ℓ²) on a TOSCA human.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import trimesh

from vhks.errors import MeshError
from vhks.spectrum import eigenpairs

DEFAULT_SURFACE_TIMES: tuple[float, ...] = tuple(0.0016 * 2.0 ** (0.4 * i) for i in range(6))
"""Default HKS times in units of the surface area."""


@dataclass(frozen=True)
class SurfaceDescription:
    """Per-vertex HKS of a mesh.

    Attributes
    ----------
    descriptor : np.ndarray, shape (n, T)
        K_t(x, x) · A at each vertex and time.
    weights : np.ndarray, shape (n,)
        Lumped vertex areas, mesh-unit² (the integration measure).
    eigenvalues : np.ndarray, shape (k,)
        Ascending, 1 / mesh-unit².
    area : float
        Surface area A, mesh-unit².
    times : np.ndarray, shape (T,)
        Times in units of A.
    """

    descriptor: np.ndarray
    weights: np.ndarray
    eigenvalues: np.ndarray
    area: float
    times: np.ndarray


def cotangent_laplacian(mesh: trimesh.Trimesh) -> tuple[sp.csr_array, np.ndarray]:
    """Cotangent stiffness and lumped mass of a triangle mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface (unreferenced vertices are not allowed).

    Returns
    -------
    stiffness : scipy.sparse.csr_array, shape (n, n)
        Symmetric positive semi-definite, dimensionless.
    mass : np.ndarray, shape (n,)
        Lumped vertex areas, mesh-unit².
    """
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces)
    n = len(vertices)
    corners = vertices[faces]
    area2 = np.linalg.norm(
        np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1
    )
    usable = area2 > 1e-14 * max(float(area2.max()), 1e-300)
    rows, cols, weights = [], [], []
    for corner in range(3):
        a, b = (corner + 1) % 3, (corner + 2) % 3
        u = corners[:, a] - corners[:, corner]
        v = corners[:, b] - corners[:, corner]
        # cot of the angle at `corner`, opposite edge (a, b)
        cot = np.einsum("ij,ij->i", u, v) / np.where(usable, area2, 1.0)
        rows.append(faces[usable, a])
        cols.append(faces[usable, b])
        weights.append(cot[usable] / 2)
    i, j, w = np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)
    off = sp.coo_array((np.r_[-w, -w], (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    stiffness = off - sp.diags_array(np.asarray(off.sum(axis=1)).ravel())
    mass = np.bincount(faces[usable].ravel(), np.repeat(area2[usable] / 6, 3), minlength=n)
    return sp.csr_array(stiffness), mass


def surface_hks(
    mesh: trimesh.Trimesh, times: tuple[float, ...] = DEFAULT_SURFACE_TIMES, k: int = 100
) -> SurfaceDescription:
    """HKS of every vertex of a mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface; unreferenced vertices are dropped.
    times : tuple of float
        Times in units of the surface area.
    k : int
        Eigenpairs used.

    Returns
    -------
    SurfaceDescription
        The descriptors and their vertex areas.
    """
    mesh = mesh.copy()
    mesh.remove_unreferenced_vertices()
    stiffness, mass = cotangent_laplacian(mesh)
    if not np.all(mass > 0):
        # vertices touching only degenerate triangles: give them a sliver of area
        mass = np.maximum(mass, 1e-12 * mass.sum())
    if mass.sum() <= 0:
        raise MeshError("the mesh has no surface area")
    scale = sp.diags_array(1 / np.sqrt(mass))
    laplacian = sp.csr_array(scale @ stiffness @ scale)
    values, vectors, _ = eigenpairs(laplacian, mass, min(k, len(mass)))
    area = float(mass.sum())
    mesh_times = np.asarray(times, dtype=np.float64) * area
    descriptor = np.square(vectors) @ np.exp(-np.outer(values, mesh_times)) * area
    return SurfaceDescription(descriptor, mass, values, area, np.asarray(times, dtype=np.float64))
