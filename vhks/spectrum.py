"""Spectrum: the smallest eigenpairs of the Neumann Laplacian, truncated adaptively.

At the time scales used, exp(−λ_l t) dies fast, so only the first few dozen eigenpairs matter.
[`truncated_spectrum`][vhks.spectrum.truncated_spectrum] computes eigenpairs until the estimated
truncation error of the heat trace at the smallest time is below a tolerance, and reports that
estimate.

The truncation estimate extrapolates the eigenvalue count beyond the last
computed eigenvalue λ_k by Weyl's law fitted through it, N(λ) = k (λ / λ_k)^(3/2),
which over-estimates the growth of a Neumann spectrum (its surface term grows
like λ, slower than λ^(3/2)); the tail of the heat trace is then

    Σ_{l>k} exp(−λ_l t) ≈ ∫_{λ_k}^∞ exp(−λ t) dN(λ)
                       = (3/2) k λ_k^(−3/2) Γ(3/2) t^(−3/2) Q(3/2, λ_k t),

with Q the regularized upper incomplete gamma function. The reported
``truncation_error`` is this tail divided by the kept heat trace
Σ_{l≤k} exp(−λ_l t): the relative error of the volume integral of K_t(x, x).
"""

from __future__ import annotations

import itertools
import logging
import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from scipy import special

from vhks.errors import ConfigError
from vhks.lanczos import (
    GROUP_GAP,
    LanczosError,
    factor_solve,
    lanczos_eigenpairs,
    shift_for,
)

logger = logging.getLogger(__name__)

SOLVERS: tuple[str, ...] = ("auto", "lanczos", "cholmod", "superlu", "dense")
"""Eigen-solver back ends: ``lanczos``, the shift-invert Lanczos of
[`vhks.lanczos`][vhks.lanczos] that grows until the truncation rule is met; ARPACK's
shift-invert Lanczos over CHOLMOD (cholespy) or SuperLU factors; or LAPACK on the dense
matrix. ``auto`` picks dense for small problems and ``lanczos`` otherwise."""

DENSE_MAX_SIZE = 1500
"""Problems up to this size are solved densely by ``auto``."""

_ARPACK_TOL = 1e-8  # eigenvalues agree with tol=0 far below any truncation tolerance, for less work


@dataclass(frozen=True)
class Spectrum:
    """Eigenpairs of L φ = λ φ, mass-orthonormal.

    Attributes
    ----------
    eigenvalues : np.ndarray, shape (k,)
        Ascending, in 1 / mesh-unit².
    eigenvectors : np.ndarray, shape (N, k)
        Columns φ_l with Σ_x φ_l(x) φ_m(x) m_x = δ_lm (m_x the cell mass), so
        φ² has units 1 / volume.
    truncation_error : float
        Estimated relative error of the heat trace at the smallest time scale
        from the modes left out (see the module notes); NaN when no time scale
        was given.
    solver : str
        Back end that computed the pairs.
    mass : np.ndarray, shape (N,)
        Cell masses m_x, mesh-unit³, of the inner product.
    """

    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    truncation_error: float
    solver: str
    mass: np.ndarray

    @property
    def volume(self) -> float:
        """Σ m_x, mesh-unit³."""
        return float(self.mass.sum())

    @property
    def k(self) -> int:
        """Number of eigenpairs."""
        return len(self.eigenvalues)


def eigenpairs(
    laplacian: sp.sparray,
    mass: np.ndarray,
    k: int,
    solver: str = "auto",
    guard: int | None = None,
) -> tuple[np.ndarray, np.ndarray, str]:
    """The ``k`` smallest eigenpairs of the symmetric Laplacian.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Symmetric form M^(−1/2) S M^(−1/2) (see
        [`vhks.laplacian.neumann_laplacian`][vhks.laplacian.neumann_laplacian]).
    mass : np.ndarray, shape (N,)
        Cell masses m_x.
    k : int
        Number of pairs, 1 ≤ k ≤ N.
    solver : str
        One of [`SOLVERS`][vhks.spectrum.SOLVERS].
    guard : int, optional
        Extra pairs computed by Lanczos and dropped, so that a repeated
        eigenvalue at the edge is complete (Lanczos finds its copies late);
        default 4 + k // 20.

    Returns
    -------
    eigenvalues : np.ndarray, shape (k,)
        Ascending.
    eigenvectors : np.ndarray, shape (N, k)
        Mass-orthonormal.
    solver : str
        The back end used.
    """
    n = laplacian.shape[0]
    if solver not in SOLVERS:
        raise ConfigError(f"unknown solver {solver!r}; choose one of {', '.join(SOLVERS)}")
    if not 1 <= k <= n:
        raise ConfigError(f"cannot compute {k} eigenpairs of a {n} x {n} operator")
    solver = _resolve(solver, n, k)
    if solver != "dense" and k >= n - 1:
        raise ConfigError(f"{solver} needs k < N - 1 (k={k}, N={n}); use the dense solver")
    extra = 4 + k // 20 if guard is None else guard
    if solver == "lanczos":
        wanted = min(n - 2, k + extra)

        def enough(values: np.ndarray, final: bool) -> int | None:
            return min(k, len(values)) if final or len(values) >= wanted else None

        try:
            values, vectors = lanczos_eigenpairs(laplacian, mass, enough, wanted)
        except LanczosError as error:
            solver = _fallback(n, k)
            logger.info("%s; %s instead", error, solver)
    if solver == "dense":
        values, vectors = scipy.linalg.eigh(laplacian.toarray(), subset_by_index=(0, k - 1))
    elif solver != "lanczos":
        values, vectors = _shift_invert(laplacian, min(n - 2, k + extra), solver)
    order = np.argsort(values)[:k]
    values = values[order]
    # The null space (one constant per component) is exact; round-off leaves
    # ~1e-15 ||L||, which exp(-λ t) would feel at very large t.
    values[values < 1e-10 * float(laplacian.diagonal().max())] = 0.0
    vectors = vectors[:, order] / np.sqrt(mass)[:, None]
    return values, vectors, solver


def _resolve(solver: str, n: int, k: int) -> str:
    """The back end ``auto`` stands for at this size."""
    if solver != "auto":
        return solver
    return "dense" if n <= DENSE_MAX_SIZE or k >= n - 1 else "lanczos"


def _fallback(n: int, k: int) -> str:
    """The back end that serves a problem the Lanczos run cannot."""
    return "dense" if n <= DENSE_MAX_SIZE or k >= n - 1 else "cholmod"


def _shift_invert(laplacian: sp.sparray, k: int, solver: str) -> tuple[np.ndarray, np.ndarray]:
    n = laplacian.shape[0]
    sigma = shift_for(laplacian)
    shifted = sp.csr_array(laplacian - sigma * sp.eye_array(n, format="csr"))
    inverse = _cholmod_inverse(shifted) if solver == "cholmod" else _superlu_inverse(shifted)
    start = np.random.default_rng(0).standard_normal(n)  # reproducible Lanczos start
    return sla.eigsh(
        laplacian, k=k, sigma=sigma, which="LM", OPinv=inverse, v0=start, tol=_ARPACK_TOL
    )


def _cholmod_inverse(matrix: sp.csr_array) -> sla.LinearOperator:
    solve = factor_solve(matrix)
    return sla.LinearOperator(matrix.shape, matvec=solve, matmat=solve, dtype=np.float64)


def _superlu_inverse(matrix: sp.csr_array) -> sla.LinearOperator:
    factor = sla.splu(sp.csc_matrix(matrix))
    return sla.LinearOperator(matrix.shape, matvec=factor.solve, dtype=np.float64)


def heat_trace_tail(eigenvalues: np.ndarray, t: float) -> float:
    """Weyl-extrapolated heat trace of the modes beyond the last eigenvalue.

    Parameters
    ----------
    eigenvalues : np.ndarray, shape (k,)
        The first k eigenvalues, ascending, 1 / mesh-unit².
    t : float
        Time, mesh-unit².

    Returns
    -------
    float
        Estimate of Σ_{l>k} exp(−λ_l t) (see the module notes).
    """
    k = len(eigenvalues)
    lam = float(eigenvalues[-1])
    if lam <= 0:
        return math.inf
    x = lam * t
    return 1.5 * k * math.gamma(1.5) * float(special.gammaincc(1.5, x)) / x**1.5


def relative_truncation_error(eigenvalues: np.ndarray, t: float) -> float:
    """Estimated relative heat-trace error of keeping exactly these eigenvalues.

    Parameters
    ----------
    eigenvalues : np.ndarray, shape (k,)
        Ascending, 1 / mesh-unit².
    t : float
        Time, mesh-unit².

    Returns
    -------
    float
        Tail estimate divided by Σ_{l≤k} exp(−λ_l t).
    """
    kept = float(np.exp(-eigenvalues * t).sum())
    return heat_trace_tail(eigenvalues, t) / kept


def truncated_spectrum(
    laplacian: sp.sparray,
    mass: np.ndarray,
    t_min: float,
    tol: float = 0.01,
    k_max: int = 150,
    k: int | None = None,
    solver: str = "auto",
    boundary_area: float | None = None,
) -> Spectrum:
    """Eigenpairs up to an adaptive count, or exactly ``k`` of them.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Symmetric Laplacian, 1 / mesh-unit².
    mass : np.ndarray, shape (N,)
        Cell masses, mesh-unit³.
    t_min : float
        Smallest time scale of the signature, mesh-unit².
    tol : float
        Largest accepted estimated relative truncation error at ``t_min``.
    k_max : int
        Cap on the adaptive count.
    k : int, optional
        Compute exactly this many pairs (no adaptation).
    solver : str
        One of [`SOLVERS`][vhks.spectrum.SOLVERS].
    boundary_area : float, optional
        Area of the solid's boundary, mesh-unit²: sharpens the first guess of
        the count, which saves a second solve.

    Returns
    -------
    Spectrum
        The pairs and the truncation estimate. The adaptive cut never splits a
        group of repeated eigenvalues (symmetric shapes), since that would make
        the heat kernel depend on an arbitrary basis of the group.
    """
    n = laplacian.shape[0]
    if k is not None:
        values, vectors, used = eigenpairs(laplacian, mass, min(k, n), solver)
        return Spectrum(values, vectors, _error(values, t_min), used, mass)
    if not 0 < tol < 1:
        raise ConfigError(f"truncation tolerance must lie in (0, 1), got {tol}")
    if k_max < 1:
        raise ConfigError(f"k_max must be at least 1, got {k_max}")
    limit = min(k_max + 1, n)  # one guard pair beyond the cap to see the gap
    if _resolve(solver, n, limit) == "lanczos":
        spectrum = _lanczos_truncated(laplacian, mass, t_min, tol, k_max)
        if spectrum is not None:
            return spectrum
        solver = _fallback(n, limit)
    count = _near_limit(initial_count(float(mass.sum()), boundary_area, t_min, tol), limit)
    while True:
        # The cut lands on a gap of the computed pairs, so two guard pairs
        # suffice to see a repeated group at the edge.
        values, vectors, used = eigenpairs(laplacian, mass, count, solver, guard=2)
        keep = _adaptive_cut(values, t_min, tol, k_max)
        if keep is not None or count >= limit:
            break
        # grow at least a little: a count that meets the rule only inside a
        # repeated group must not be asked for again
        count = _near_limit(max(_grown_count(values, t_min, tol), count + 16), limit)
    if keep is None:
        keep = _last_gap(values, min(k_max, n))
    logger.debug("kept %d of %d computed eigenpairs", keep, count)
    values, vectors = values[:keep], vectors[:, :keep]
    return Spectrum(values, vectors, _error(values, t_min), used, mass)


def _lanczos_truncated(
    laplacian: sp.sparray, mass: np.ndarray, t_min: float, tol: float, k_max: int
) -> Spectrum | None:
    """The adaptive count from a Lanczos run that grows until the cut is found.

    The check runs of [`vhks.lanczos`][vhks.lanczos] then add any missed copy of a
    repeated eigenvalue below the cut, and the cut is settled again. Two converged pairs
    beyond those the rule looks at make a repeated group at the edge complete, as the
    guard pairs of the fixed-count solvers do. None when the Lanczos run cannot serve
    this operator.
    """
    guard = 2

    def cut(values: np.ndarray, final: bool) -> int | None:
        usable = values[: max(1, len(values) - guard)]
        keep = _adaptive_cut(usable, t_min, tol, k_max)
        if keep is None and final:
            keep = _last_gap(usable, min(k_max, len(usable)))
        return keep

    try:
        values, vectors = lanczos_eigenpairs(laplacian, mass, cut, k_max + 1 + guard)
    except LanczosError as error:
        logger.info("%s; another back end instead", error)
        return None
    vectors = vectors / np.sqrt(mass)[:, None]
    return Spectrum(values, vectors, _error(values, t_min), "lanczos", mass)


def _near_limit(count: int, limit: int) -> int:
    """The count to compute, rounded up to the limit when close to it.

    A solve for 80 % of the limit followed by one for all of it costs more than
    the second alone.
    """
    return limit if count > 0.8 * limit else count


def _error(values: np.ndarray, t_min: float) -> float:
    return relative_truncation_error(values, t_min) if np.isfinite(t_min) else math.nan


def initial_count(volume: float, area: float | None, t_min: float, tol: float) -> int:
    """First guess of the eigenpair count, from Weyl's law for the Neumann problem.

    N(λ) ≈ V λ^(3/2) / (6π²) + A λ / (16π) at λ = Q⁻¹(3/2, tol) / t_min, where the fitted tail of
    [`heat_trace_tail`][vhks.spectrum.heat_trace_tail] is near ``tol``; scaled by 1.15, since the
    two-term law undercounts voxel spectra (the kept counts of benchmark solids are above the
    law's; the figures are in the benchmark reports), and a second, larger solve is the
    fallback when the guess falls short.

    Parameters
    ----------
    volume : float
        Solid volume, mesh-unit³.
    area : float, optional
        Boundary area, mesh-unit²; the surface term is left out when None.
    t_min : float
        Smallest time, mesh-unit².
    tol : float
        Truncation tolerance.

    Returns
    -------
    int
        Suggested number of eigenpairs to compute.
    """
    lam = float(special.gammainccinv(1.5, tol)) / t_min
    count = volume * lam**1.5 / (6 * math.pi**2) + (area or 0.0) * lam / (16 * math.pi)
    return int(1.15 * count) + 4


def _grown_count(values: np.ndarray, t_min: float, tol: float) -> int:
    """Count at which the fitted Weyl tail would meet the tolerance, plus a margin."""
    kept = float(np.exp(-values * t_min).sum())
    lam_k, k = float(values[-1]), len(values)
    lo, hi = lam_k, lam_k
    while _weyl_tail(k, lam_k, hi, t_min) > tol * kept:
        lo, hi = hi, 2 * hi
    for _ in range(40):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if _weyl_tail(k, lam_k, mid, t_min) > tol * kept else (lo, mid)
    return int(1.2 * k * (hi / lam_k) ** 1.5) + 8


def _weyl_tail(k: int, lam_k: float, lam: float, t: float) -> float:
    """Tail beyond ``lam`` of the Weyl count fitted through (lam_k, k)."""
    return 1.5 * k * math.gamma(1.5) * float(special.gammaincc(1.5, lam * t)) / (lam_k * t) ** 1.5


def _has_gap(values: np.ndarray, i: int) -> bool:
    """True when pairs [0, i) and [i, ...) are not in one repeated group."""
    return values[i] - values[i - 1] > GROUP_GAP * max(abs(values[i]), 1e-300)


def _adaptive_cut(values: np.ndarray, t_min: float, tol: float, k_max: int) -> int | None:
    """Smallest count ≤ k_max meeting the tolerance at a group boundary, else None."""
    kept = np.cumsum(np.exp(-values * t_min))
    for count in range(1, min(k_max, len(values) - 1) + 1):
        tail = heat_trace_tail(values[:count], t_min)
        if tail <= tol * kept[count - 1] and _has_gap(values, count):
            return count
    return None


def _last_gap(values: np.ndarray, k_max: int) -> int:
    """Largest count ≤ k_max at a group boundary (all computed pairs if none)."""
    for count in range(min(k_max, len(values) - 1), 0, -1):
        if _has_gap(values, count):
            return count
    return min(k_max, len(values))


def component_spectrum(
    laplacian: sp.sparray,
    mass: np.ndarray,
    component: np.ndarray,
    t_min: float,
    tol: float = 0.01,
    k_max: int = 150,
    solver: str = "auto",
) -> Spectrum:
    """Adaptive eigenpairs of a solid in several components, one component at a time.

    The Laplacian of a solid in C components is block diagonal, so its
    spectrum is the union of the components' spectra, each eigenvector
    vanishing outside its own component. Solving the blocks apart costs about
    what one component of the same total size costs, however many components
    there are; solving them together would need every component's modes below
    the cut from one Lanczos run, and at least C eigenpairs.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Symmetric Laplacian, 1 / mesh-unit², with no link between components.
    mass : np.ndarray, shape (N,)
        Cell masses, mesh-unit³.
    component : np.ndarray of int, shape (N,)
        Component of each cell, 0 … C − 1.
    t_min, tol, k_max, solver
        As for [`truncated_spectrum`][vhks.spectrum.truncated_spectrum], applied to each component
        (``k_max`` caps each component's count).

    Returns
    -------
    Spectrum
        All components' pairs in ascending order; ``truncation_error`` is the
        summed tail estimate over the summed kept heat trace.
    """
    laplacian = sp.csr_array(laplacian)
    n = laplacian.shape[0]
    order = np.argsort(component, kind="stable")
    starts = np.searchsorted(component[order], np.arange(component.max() + 2))
    # one permutation makes every component a contiguous diagonal block, so
    # slicing a block costs its own entries, not the whole matrix's
    permuted = sp.csr_array(laplacian[order][:, order])
    values, blocks, tails, kept, used = [], [], [], 0.0, set()
    for start, stop in itertools.pairwise(starts):
        cells = order[start:stop]
        if len(cells) == 0:
            continue
        block = permuted[start:stop, start:stop]
        part = truncated_spectrum(block, mass[cells], t_min, tol, k_max, solver=solver)
        values.append(part.eigenvalues)
        blocks.append((cells, part.eigenvectors))
        used.add(part.solver)
        if np.isfinite(t_min):
            tails.append(heat_trace_tail(part.eigenvalues, t_min))
            kept += float(np.exp(-part.eigenvalues * t_min).sum())
    eigenvalues = np.concatenate(values)
    vectors = np.zeros((n, len(eigenvalues)))
    column = 0
    for cells, part_vectors in blocks:
        vectors[cells, column : column + part_vectors.shape[1]] = part_vectors
        column += part_vectors.shape[1]
    ascending = np.argsort(eigenvalues, kind="stable")
    error = sum(tails) / kept if tails else math.nan
    return Spectrum(
        eigenvalues[ascending], vectors[:, ascending], error, "+".join(sorted(used)), mass
    )


def stretch_for_tolerance(eigenvalues: np.ndarray, t_min: float, tol: float) -> float:
    """Smallest factor f ≥ 1 at which these eigenpairs meet the tolerance at f · t_min.

    When the adaptive count is cut by ``k_max`` before the truncation error at
    ``t_min`` falls below ``tol`` — thin shapes, whose eigenvalues crowd — the
    time unit can be stretched instead, to the shortest time the computed
    pairs still resolve: the descriptor then keeps its stated accuracy and the
    cost stays bounded by ``k_max``.

    Parameters
    ----------
    eigenvalues : np.ndarray, shape (k,)
        Ascending, 1 / mesh-unit².
    t_min : float
        Smallest time asked for, mesh-unit².
    tol : float
        Relative heat-trace truncation tolerance.

    Returns
    -------
    float
        1 when the pairs already meet ``tol`` at ``t_min``; found to 0.1 %.
    """
    if relative_truncation_error(eigenvalues, t_min) <= tol:
        return 1.0
    lo, hi = 1.0, 2.0
    while relative_truncation_error(eigenvalues, hi * t_min) > tol:
        lo, hi = hi, 2 * hi
        if hi > 1e12:
            raise ConfigError("the spectrum cannot meet the truncation tolerance at any time")
    while hi / lo > 1.001:
        mid = math.sqrt(lo * hi)
        lo, hi = (
            (mid, hi) if relative_truncation_error(eigenvalues, mid * t_min) > tol else (lo, mid)
        )
    return hi
