"""The Neumann operator: symmetric, positive semi-definite, one zero mode per component."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import trimesh

from vhks.laplacian import neumann_laplacian, stiffness_matrix
from vhks.voxelize import voxelize


def voxel_adjacency(occupancy: np.ndarray) -> np.ndarray:
    """Pairs of face-adjacent occupied voxels of a boolean grid.

    Parameters
    ----------
    occupancy : np.ndarray of bool, shape (nx, ny, nz)
        The voxels.

    Returns
    -------
    np.ndarray of int64, shape (E, 2)
        Each 6-neighbour pair once, as indices into ``np.argwhere(occupancy)``
        (C order), lower index first.
    """
    index = np.full(occupancy.shape, -1, dtype=np.int64)
    index[occupancy] = np.arange(np.count_nonzero(occupancy))
    pairs = []
    for axis in range(occupancy.ndim):
        lower = [slice(None)] * occupancy.ndim
        upper = [slice(None)] * occupancy.ndim
        lower[axis] = slice(0, -1)
        upper[axis] = slice(1, None)
        both = occupancy[tuple(lower)] & occupancy[tuple(upper)]
        pairs.append(np.stack([index[tuple(lower)][both], index[tuple(upper)][both]], axis=1))
    return np.concatenate(pairs)


def test_binary_operator_is_graph_laplacian_over_h_squared(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.2, supersampling=1)
    occupancy = solid.occupancy
    pairs = voxel_adjacency(occupancy)
    n = solid.n_voxels
    adjacency = sp.coo_array((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    adjacency = adjacency + adjacency.T
    degree = sp.diags_array(np.asarray(adjacency.sum(axis=1)).ravel())
    expected = (degree - adjacency) / solid.pitch**2
    laplacian = neumann_laplacian(solid)
    assert abs(laplacian - expected).max() < 1e-9 / solid.pitch**2
    np.testing.assert_allclose(solid.mass, solid.pitch**3)


def test_neighbour_count_shadow_values(box_mesh):
    # Neumann by mirrored values: a corner voxel of a block has 3 neighbours, so
    # its diagonal is 3 / h², an interior one 6 / h².
    solid = voxelize(box_mesh, pitch=1.0, supersampling=1)
    diagonal = neumann_laplacian(solid).diagonal()
    assert sorted(set(diagonal.tolist())) == [3.0, 4.0, 5.0, 6.0]
    corner = np.flatnonzero((solid.voxels == 0).all(axis=1))[0]
    assert diagonal[corner] == 3.0


def test_cut_cell_operator_is_symmetric_psd_with_constant_kernel(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.15, supersampling=3)
    stiffness = stiffness_matrix(solid)
    laplacian = neumann_laplacian(solid)
    assert abs(stiffness - stiffness.T).max() == 0
    np.testing.assert_allclose(stiffness @ np.ones(solid.n_voxels), 0, atol=1e-12)
    # the constant function is the zero mode: L (sqrt(m)) = 0
    np.testing.assert_allclose(laplacian @ np.sqrt(solid.mass), 0, atol=1e-9)
    smallest = sp.linalg.eigsh(laplacian, k=3, sigma=-1e-3, which="LM")[0]
    assert smallest.min() > -1e-9


def test_each_component_gives_a_zero_eigenvalue():
    parts = [
        trimesh.creation.box(extents=(1, 1, 1)),
        trimesh.creation.box(extents=(1, 2, 1)).apply_translation((3, 0, 0)),
        trimesh.creation.box(extents=(2, 1, 1)).apply_translation((0, 4, 0)),
    ]
    solid = voxelize(trimesh.util.concatenate(parts), pitch=0.5, supersampling=1)
    assert solid.n_components == 3
    values = np.linalg.eigvalsh(neumann_laplacian(solid).toarray())
    assert np.sum(np.abs(values) < 1e-10) == 3
    assert values[3] > 0.1
