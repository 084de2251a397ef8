"""Eigenpairs against the closed-form Neumann spectrum of a box, and the truncation rule."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import scipy.sparse as sp
import trimesh

from vhks.errors import ConfigError
from vhks.lanczos import LanczosError, lanczos_eigenpairs
from vhks.laplacian import neumann_laplacian
from vhks.spectrum import (
    eigenpairs,
    heat_trace_tail,
    relative_truncation_error,
    truncated_spectrum,
)
from vhks.voxelize import voxelize


def box_spectrum(a: int, b: int, c: int, pitch: float) -> np.ndarray:
    """Eigenvalues of the discrete Neumann Laplacian on a x b x c voxels, ascending.

    λ = (4/h²)[sin²(πl/2a) + sin²(πm/2b) + sin²(πn/2c)], 0 ≤ l < a, 0 ≤ m < b, 0 ≤ n < c.
    """
    axes = [np.sin(np.pi * np.arange(n) / (2 * n)) ** 2 for n in (a, b, c)]
    total = axes[0][:, None, None] + axes[1][None, :, None] + axes[2][None, None, :]
    return np.sort(4 * total.ravel() / pitch**2)


def box_solid(a: int, b: int, c: int, pitch: float, supersampling: int = 1):
    mesh = trimesh.creation.box(extents=(a * pitch, b * pitch, c * pitch))
    mesh.apply_translation((0.123, -4.5, 7.0))
    solid = voxelize(mesh, pitch=pitch, supersampling=supersampling)
    assert solid.shape == (a, b, c)
    return solid


@pytest.mark.parametrize(
    ("dims", "pitch", "solver", "k", "supersampling"),
    [
        ((5, 4, 3), 0.5, "dense", 60, 1),
        ((12, 9, 7), 0.25, "cholmod", 40, 1),
        ((12, 9, 7), 0.25, "superlu", 40, 1),
        ((10, 8, 6), 2.0, "cholmod", 30, 3),
        ((12, 9, 7), 0.25, "lanczos", 40, 1),
        ((10, 8, 6), 2.0, "lanczos", 30, 3),
    ],
)
def test_box_spectrum_matches_closed_form(dims, pitch, solver, k, supersampling):
    solid = box_solid(*dims, pitch, supersampling)
    values, _, used = eigenpairs(neumann_laplacian(solid), solid.mass, k, solver)
    assert used == solver
    expected = box_spectrum(*dims, pitch)[:k]
    assert abs(values[0]) < 1e-10 / pitch**2
    np.testing.assert_allclose(values[1:], expected[1:], rtol=1e-8)


@pytest.mark.parametrize("solver", ["cholmod", "lanczos"])
def test_eigenvectors_are_mass_orthonormal(blob_mesh, solver):
    solid = voxelize(blob_mesh, pitch=0.12, supersampling=3)
    laplacian = neumann_laplacian(solid)
    values, vectors, _ = eigenpairs(laplacian, solid.mass, 20, solver)
    gram = vectors.T @ (solid.mass[:, None] * vectors)
    np.testing.assert_allclose(gram, np.eye(20), atol=1e-8)
    # the first is the constant 1 / sqrt(V)
    np.testing.assert_allclose(np.abs(vectors[:, 0]), 1 / np.sqrt(solid.volume), rtol=1e-6)
    # and they are eigenvectors: L psi = lambda psi for psi = sqrt(m) phi
    psi = np.sqrt(solid.mass)[:, None] * vectors
    residual = np.linalg.norm(laplacian @ psi - psi * values, axis=0)
    assert residual.max() < 1e-6 * values.max()


def test_solvers_agree_on_a_curved_solid(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.15, supersampling=3)
    laplacian = neumann_laplacian(solid)
    dense = eigenpairs(laplacian, solid.mass, 25, "dense")[0]
    for solver in ("lanczos", "cholmod", "superlu"):
        np.testing.assert_allclose(
            eigenpairs(laplacian, solid.mass, 25, solver)[0][1:], dense[1:], rtol=1e-8
        )


def test_adaptive_truncation_meets_tolerance_and_cuts_between_groups():
    # A cube has eigenvalue groups of multiplicity 3 and 6: the cut must not split one.
    solid = box_solid(8, 8, 8, 1.0)
    laplacian = neumann_laplacian(solid)
    t_min = 2.0
    spectrum = truncated_spectrum(laplacian, solid.mass, t_min=t_min, tol=0.01, k_max=150)
    exact = box_spectrum(8, 8, 8, 1.0)
    k = spectrum.k
    assert spectrum.truncation_error <= 0.01
    assert spectrum.truncation_error == pytest.approx(
        relative_truncation_error(spectrum.eigenvalues, t_min)
    )
    assert exact[k] - exact[k - 1] > 1e-6 * exact[k]
    # the smallest count meeting the rule at a group boundary
    kept = np.cumsum(np.exp(-exact * t_min))
    smaller = [
        c
        for c in range(1, k)
        if heat_trace_tail(exact[:c], t_min) <= 0.01 * kept[c - 1]
        and exact[c] - exact[c - 1] > 1e-6 * exact[c]
    ]
    assert smaller == []


def test_truncation_estimate_tracks_the_true_tail():
    # On a box the whole spectrum is known: compare the estimate to the exact tail.
    exact = box_spectrum(20, 16, 12, 1.0)
    t = 3.0
    for k in (40, 80, 160):
        true_tail = np.exp(-exact[k:] * t).sum()
        estimate = heat_trace_tail(exact[:k], t)
        assert true_tail <= estimate <= 4 * true_tail


def test_forced_k_is_exact_and_cap_is_respected(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.1, supersampling=1)
    laplacian = neumann_laplacian(solid)
    assert truncated_spectrum(laplacian, solid.mass, t_min=1e-4, k=17).k == 17
    capped = truncated_spectrum(laplacian, solid.mass, t_min=1e-4, k_max=30)
    assert capped.k <= 30
    assert capped.truncation_error > 0.01  # too few pairs for so small a time: reported


def test_bad_requests_are_config_errors(blob_mesh):
    solid = voxelize(blob_mesh, pitch=0.3, supersampling=1)
    laplacian = neumann_laplacian(solid)
    with pytest.raises(ConfigError):
        eigenpairs(laplacian, solid.mass, solid.n_voxels + 1)
    with pytest.raises(ConfigError):
        eigenpairs(laplacian, solid.mass, 5, "magic")
    with pytest.raises(ConfigError):
        truncated_spectrum(laplacian, solid.mass, t_min=1.0, tol=0)


def test_box_groups_are_what_the_closed_form_says():
    # sanity of the reference itself: multiplicities of a cube's first levels
    values = box_spectrum(6, 6, 6, 1.0)
    levels = [len(list(g)) for _, g in itertools.groupby(np.round(values[:10], 10))]
    assert levels[:3] == [1, 3, 3]


def test_stretch_meets_the_tolerance_at_the_shortest_time():
    from vhks.spectrum import relative_truncation_error, stretch_for_tolerance

    # the first 60 Neumann eigenvalues of a 1 x 1 x 8 box: a rod needs many pairs
    n = np.arange(12)
    values = np.sort(
        (np.pi * n[:, None, None]) ** 2
        + (np.pi * n[None, :, None]) ** 2
        + (np.pi * n[None, None, :] / 8) ** 2,
        axis=None,
    )[:60]
    t_min, tol = 1e-3, 0.01
    assert relative_truncation_error(values, t_min) > tol
    factor = stretch_for_tolerance(values, t_min, tol)
    assert factor > 1
    assert relative_truncation_error(values, factor * t_min) <= tol
    assert relative_truncation_error(values, factor / 1.01 * t_min) > tol
    assert stretch_for_tolerance(values, 10 * factor * t_min, tol) == 1.0


def test_a_capped_thin_plate_stretches_its_time_unit():
    import trimesh

    from vhks.describe import DescribeConfig, describe

    plate = trimesh.creation.box(extents=(4.0, 4.0, 0.1))
    capped = describe(plate, DescribeConfig(target_voxels=3000, k_max=30))
    assert len(capped.eigenvalues) <= 30
    assert capped.time_stretch > 1 and capped.truncation_error <= 0.01
    free = describe(plate, DescribeConfig(target_voxels=3000, k_max=30, stretch_times=False))
    assert free.time_stretch == 1 and free.truncation_error > 0.01


@pytest.mark.parametrize(("t_min", "capped"), [(8.0, False), (2.0, True)])
def test_lanczos_finds_every_copy_of_a_cube_s_repeated_eigenvalues(t_min, capped):
    # 16^3 cells: above the dense size, so auto runs the Lanczos of vhks.lanczos. A single
    # start vector sees one copy of each level of multiplicity 3 and 6; the check runs
    # must bring in the others, or the kept values would skip some.
    solid = box_solid(16, 16, 16, 1.0)
    spectrum = truncated_spectrum(neumann_laplacian(solid), solid.mass, t_min=t_min, k_max=150)
    exact = box_spectrum(16, 16, 16, 1.0)
    k = spectrum.k
    assert spectrum.solver == "lanczos"
    assert (spectrum.truncation_error > 0.01) == capped
    np.testing.assert_allclose(spectrum.eigenvalues[1:], exact[1:k], rtol=1e-9)
    assert exact[k] - exact[k - 1] > 1e-6 * exact[k]  # cut between groups
    if not capped:
        kept = np.cumsum(np.exp(-exact * t_min))
        assert heat_trace_tail(exact[:k], t_min) <= 0.01 * kept[k - 1]


def test_lanczos_sees_every_component_s_null_mode():
    # two boxes in one operator, not split: the second constant mode is an eigenvalue 0
    # that the deflation of the first leaves to the Krylov space
    first, second = box_solid(14, 12, 10, 1.0), box_solid(13, 11, 9, 1.0)
    laplacian = sp.block_diag([neumann_laplacian(first), neumann_laplacian(second)])
    mass = np.concatenate([first.mass, second.mass])
    values, _, used = eigenpairs(sp.csr_array(laplacian), mass, 30, "lanczos")
    exact = np.sort(np.concatenate([box_spectrum(14, 12, 10, 1.0), box_spectrum(13, 11, 9, 1.0)]))
    assert used == "lanczos"
    np.testing.assert_allclose(values[:2], 0.0, atol=1e-10)
    np.testing.assert_allclose(values[2:], exact[2:30], rtol=1e-9)


def test_lanczos_refuses_an_operator_whose_null_vector_is_not_root_mass():
    solid = box_solid(14, 12, 10, 1.0)
    laplacian = neumann_laplacian(solid) + sp.eye_array(solid.n_voxels) * 0.05
    with pytest.raises(LanczosError):
        lanczos_eigenpairs(laplacian, solid.mass, lambda values, final: 5, 8)
    # the back end named lanczos falls back to ARPACK for it, with the right answer
    values, _, used = eigenpairs(sp.csr_array(laplacian), solid.mass, 10, "lanczos")
    assert used == "cholmod"
    np.testing.assert_allclose(values, box_spectrum(14, 12, 10, 1.0)[:10] + 0.05, rtol=1e-9)


def _operator_with_spectrum(values: np.ndarray, seed: int) -> tuple[sp.csr_array, np.ndarray]:
    """A dense symmetric operator with these eigenvalues and the null vector sqrt(m)."""
    n = len(values)
    mass = np.random.default_rng(1).uniform(0.5, 2.0, n)
    basis = np.random.default_rng(seed).standard_normal((n, n))
    basis[:, 0] = np.sqrt(mass)
    q, _ = np.linalg.qr(basis)
    q[:, 0] *= np.sign(q[:, 0] @ np.sqrt(mass))
    values = np.array(values, dtype=float)
    values[0] = 0.0
    operator = (q * values) @ q.T
    operator = (operator + operator.T) / 2
    operator -= np.outer(q[:, 0], q[:, 0]) * (q[:, 0] @ operator @ q[:, 0])
    return sp.csr_array(operator), mass


def test_lanczos_separates_copies_from_a_near_coincident_cluster():
    # groups 1e-5 apart (past the group gap, far below one step of the spectrum): the check
    # run must not take a Ritz value that mixes a missed copy with its neighbours as settled
    values = np.r_[0.0, 1.0, 1.0, 1 + 2e-5, 1 + 4e-5, 1 + 4e-5, 1 + 6e-5, 1 + 6e-5]
    values = np.r_[values, np.linspace(1.05, 10.0, 400 - len(values))]
    for seed in range(30):
        operator, mass = _operator_with_spectrum(values, seed)
        for k in (3, 4, 6):
            found, _, used = eigenpairs(operator, mass, k, "lanczos")
            assert used == "lanczos"
            np.testing.assert_allclose(found, values[:k], atol=1e-9)


@pytest.mark.parametrize(("dims", "k"), [((6, 5, 4), 117), ((6, 6, 6), 108), ((4, 4, 4), 32)])
def test_lanczos_on_small_symmetric_boxes_is_exact_or_hands_over(dims, k):
    # small, highly symmetric problems: the Krylov space may fill the whole space (then a
    # dense solve serves it), and a restarted run must not reuse an earlier start
    solid = box_solid(*dims, 1.0)
    values, vectors, _ = eigenpairs(neumann_laplacian(solid), solid.mass, k, "lanczos")
    np.testing.assert_allclose(values[1:], box_spectrum(*dims, 1.0)[1:k], rtol=1e-9)
    gram = vectors.T @ (solid.mass[:, None] * vectors)
    np.testing.assert_allclose(gram, np.eye(k), atol=1e-8)
