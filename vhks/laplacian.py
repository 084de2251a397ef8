"""Operator: the 7-point Neumann Laplacian on the cells of a solid.

Neumann boundary conditions are imposed by shadow (ghost) values: the value
mirrored across the boundary equals the boundary cell's own, so a missing
neighbour contributes nothing to the second difference. On binary voxels the
operator is the graph Laplacian of the 6-connected voxels scaled by 1/h²,

    L = (D − A) / h²,

with mass h³ per voxel. On cut cells (see [`vhks.voxelize`][vhks.voxelize]) the same
finite-volume scheme weighs each face by its open fraction c_ij and each cell by
its fill f_i: the stiffness S = h Σ_ij c_ij (e_i − e_j)(e_i − e_j)ᵀ and the mass
M = diag(f h³) define S φ = λ M φ. For binary voxels M⁻¹S is exactly (D − A)/h².

Both forms are symmetric positive semi-definite, with one zero eigenvalue (the
constant) per connected component. Eigenvectors normalized in the mass inner
product satisfy Σ_x φ(x)² m_x = 1, so the heat kernel K_t(x, x) has units
1 / volume.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from vhks.voxelize import Solid


def stiffness_matrix(solid: Solid) -> sp.csr_array:
    """Finite-volume stiffness S, S_ij = −c_ij h, rows summing to zero.

    Parameters
    ----------
    solid : Solid
        Cells, links and conductances.

    Returns
    -------
    scipy.sparse.csr_array, shape (N, N), float64
        Symmetric positive semi-definite, in mesh units.
    """
    n = solid.n_voxels
    i, j = solid.links[:, 0], solid.links[:, 1]
    weight = solid.conductance * solid.pitch
    diagonal = np.bincount(i, weight, minlength=n) + np.bincount(j, weight, minlength=n)
    rows = np.concatenate([i, j, np.arange(n)])
    cols = np.concatenate([j, i, np.arange(n)])
    values = np.concatenate([-weight, -weight, diagonal])
    return sp.csr_array(sp.coo_array((values, (rows, cols)), shape=(n, n)))


def neumann_laplacian(solid: Solid) -> sp.csr_array:
    """The symmetric Neumann Laplacian M^(−1/2) S M^(−1/2).

    Parameters
    ----------
    solid : Solid
        Cells and pitch h (mesh units).

    Returns
    -------
    scipy.sparse.csr_array, shape (N, N), float64
        Positive semi-definite, in 1 / mesh-unit², rows in the order of
        ``solid.voxels``. On binary voxels this is (D − A) / h². Its eigenvectors
        ψ give the mass-orthonormal eigenfunctions φ = M^(−1/2) ψ, with the mass
        ``solid.mass`` (fill · h³ per cell).
    """
    scale = sp.diags_array(1 / np.sqrt(solid.mass))
    return sp.csr_array(scale @ stiffness_matrix(solid) @ scale)
