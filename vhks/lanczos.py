"""Shift-invert Lanczos with partial reorthogonalization, stopped by the caller's rule.

The smallest eigenpairs of a Laplacian L are the largest of W = (L − σI)⁻¹ for a small
negative shift σ. ARPACK's implicitly restarted Lanczos orthogonalizes every new vector
against the whole basis, one matrix-vector product over the basis per step; on the
Laplacians of a few ten thousand cells that costs more than the sparse solves. Here:

- the null vector, known in closed form (√m for the symmetric form M^(−1/2) S M^(−1/2)
  of a Laplacian whose rows sum to zero), is projected out of every vector, so the
  Krylov space holds the wanted non-null modes only;
- the basis is kept semi-orthogonal (|q_iᵀ q_j| ≤ √ε) rather than orthogonal to
  round-off: Simon's ω-recurrence estimates the loss of orthogonality, and a vector is
  orthogonalized against the basis only when the estimate crosses √ε (always in pairs,
  so that the three-term recurrence does not carry the loss on). A semi-orthogonal
  basis gives Ritz values accurate to round-off (Simon 1984, "The Lanczos algorithm with
  partial reorthogonalization", Math. Comp. 42);
- the Krylov space grows until the caller's rule, given the converged eigenvalues,
  says how many to keep. The adaptive truncation of [`vhks.spectrum`][vhks.spectrum]
  thus needs neither a guessed count nor a second, larger solve.

A single start vector sees one copy of each repeated eigenvalue (the others come in
late, through round-off). So once the rule has settled a count, check runs start afresh
from random vectors orthogonal to every pair found and look for eigenvalues below the
cut: the extreme one of the deflated operator converges first. Each copy found is added
and the count settled again, until a check run finds none. On a cube, whose levels have
multiplicity 3 and 6, the kept spectrum then equals the closed form.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterator

import numpy as np
import scipy.linalg
import scipy.sparse as sp

logger = logging.getLogger(__name__)

LANCZOS_TOL = 1e-8
"""Relative residual ‖W y − θ y‖ ≤ tol · θ at which a Ritz pair counts as converged."""

CERTIFY_TOL = 1e-6
"""Relative residual at which the extreme Ritz value of a check run is trusted to say
whether a copy of a repeated eigenvalue was missed."""

CHECK_STEPS = 16
"""Lanczos steps of a check run before its first look at the Ritz values."""

_EPS = float(np.finfo(np.float64).eps)
GROUP_GAP = 1e-6
"""Relative gap below which two eigenvalues form one group (a repeated eigenvalue)."""

_SEMI_ORTHOGONAL = math.sqrt(_EPS)

Chooser = Callable[[np.ndarray, bool], "int | None"]
"""``choose(values, final)``: how many of the converged eigenvalues (ascending) to keep, or
None to grow the Krylov space further; when ``final`` is true (no more can be computed)
it must return a count."""


class LanczosError(RuntimeError):
    """The operator or its size does not suit this Lanczos: another back end must serve it."""


def null_vector(laplacian: sp.sparray, mass: np.ndarray) -> np.ndarray | None:
    """√m normalized, when it is the null vector of the symmetric form; else None.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Symmetric Laplacian.
    mass : np.ndarray, shape (N,)
        Masses of its inner product.

    Returns
    -------
    np.ndarray, shape (N,), or None
        Unit vector, or None when ‖L √m‖ is not at round-off level.
    """
    root = np.sqrt(mass)
    vector = root / np.linalg.norm(root)
    scale = float(np.abs(laplacian.diagonal()).max())
    if not np.linalg.norm(laplacian @ vector) <= 1e-10 * scale:
        return None
    return vector


def shift_for(laplacian: sp.sparray) -> float:
    """A small negative shift σ that keeps L − σI positive definite.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Positive semi-definite Laplacian, 1 / length².

    Returns
    -------
    float
        σ < 0, 1 / length²: σ = 0 would factor a singular matrix (the null mode).
    """
    diagonal = laplacian.diagonal()
    # isolated cells have an empty row: the median of those would be no scale
    positive = diagonal[diagonal > 0]
    return -1e-3 * float(np.median(positive) if len(positive) else 1.0) / 6


def factor_solve(matrix: sp.sparray) -> Callable[[np.ndarray], np.ndarray]:
    """A sparse Cholesky factor (CHOLMOD through cholespy) as a solve function.

    Parameters
    ----------
    matrix : scipy.sparse array, shape (N, N)
        Symmetric positive definite.

    Returns
    -------
    callable
        ``solve(rhs)`` for rhs of shape (N,) or (N, B), returning A⁻¹ rhs.
    """
    import cholespy

    matrix = sp.csr_array(matrix)
    factor = cholespy.CholeskySolverD(
        matrix.shape[0],
        matrix.indptr.astype(np.int32),
        matrix.indices.astype(np.int32),
        matrix.data.astype(np.float64),
        cholespy.MatrixType.CSR,
    )

    def solve(rhs: np.ndarray) -> np.ndarray:
        rhs = np.ascontiguousarray(rhs, dtype=np.float64)
        out = np.empty_like(rhs)
        factor.solve(rhs, out)
        return out

    return solve


class _Recurrence:
    """The Lanczos vectors, the tridiagonal T and the orthogonality estimates."""

    def __init__(
        self, solve, deflated: np.ndarray, capacity: int, rng: np.random.Generator
    ) -> None:
        n = deflated.shape[1]
        self.solve, self.deflated, self.n = solve, deflated, n
        self.basis = np.empty((capacity + 1, n))
        self.alpha = np.zeros(capacity)
        self.beta = np.zeros(capacity + 1)  # beta[j] couples q_{j-1} and q_j
        self.size = 0
        self.reorthogonalized = 0
        self._omega_prev = np.zeros(capacity + 1)
        self._omega = np.zeros(capacity + 1)
        self._omega[0] = 1.0
        self._force = False
        self._norm = 0.0
        self._noise = math.sqrt(n) * _EPS / 2
        self._rng = rng
        self.basis[0] = self._random_unit(0)

    @property
    def capacity(self) -> int:
        return len(self.alpha)

    def _random_unit(self, size: int) -> np.ndarray:
        """A random unit vector orthogonal to the deflated vectors and the first ``size``."""
        vector = self._rng.standard_normal(self.n)
        start = float(np.linalg.norm(vector))
        for _ in range(2):  # each projection leaves round-off along the other's vectors
            vector -= (self.deflated @ vector) @ self.deflated
            norm = self._orthogonalize(vector, size, float(np.linalg.norm(vector)))
        if norm <= 1e-8 * start:
            raise LanczosError("no direction is left outside the known pairs")
        return vector / norm

    def _grow(self) -> None:
        capacity = 2 * self.capacity
        for name in ("basis", "_omega_prev", "_omega"):
            old = getattr(self, name)
            new = np.zeros((capacity + 1, *old.shape[1:]))
            new[: len(old)] = old
            setattr(self, name, new)
        self.alpha = np.concatenate([self.alpha, np.zeros(capacity - len(self.alpha))])
        self.beta = np.concatenate([self.beta, np.zeros(capacity + 1 - len(self.beta))])

    def step(self) -> None:
        """Add q_{j+1}, orthogonalizing it when the estimated loss calls for it."""
        j = self.size
        if j + 1 >= self.capacity:
            self._grow()
        q = self.basis[j]
        r = self.solve(q)
        if j > 0:
            r -= self.beta[j] * self.basis[j - 1]
        alpha = float(q @ r)
        r -= alpha * q
        # last, so that the recurrence cannot carry the round-off of q_j and q_{j-1}
        # along the deflated vectors on (it would grow it by about α / β a step)
        r -= (self.deflated @ r) @ self.deflated
        beta = float(np.linalg.norm(r))
        self.alpha[j] = alpha
        self._norm = max(self._norm, abs(alpha) + beta + self.beta[j])
        omega = self._next_omega(j, alpha, beta)
        if self._force or (j > 0 and np.abs(omega[:j]).max() > _SEMI_ORTHOGONAL):
            beta = self._orthogonalize(r, j + 1, beta)
            omega[: j + 1] = self._noise
            self._force = not self._force
            self.reorthogonalized += 1
        if beta <= _EPS * self._norm * self.n:
            # an invariant subspace: go on from a fresh direction, T decouples
            self.basis[j + 1] = self._random_unit(j + 1)
            beta = 0.0
            omega[: j + 1] = self._noise
        else:
            self.basis[j + 1] = r / beta
        self.beta[j + 1] = beta
        self._omega_prev, self._omega = self._omega, omega
        self.size = j + 1

    def _orthogonalize(self, r: np.ndarray, size: int, norm: float) -> float:
        """Remove from r, in place, its components along the first ``size`` vectors.

        Under semi-orthogonality those components are about √ε of ‖r‖, so one pass of
        classical Gram-Schmidt leaves round-off; a second runs only when the first
        removed much of r (Kahan-Parlett's "twice is enough").
        """
        basis = self.basis[:size]
        for _ in range(2):
            r -= (basis @ r) @ basis
            after = float(np.linalg.norm(r))
            if after > 0.5 * norm:
                return after
            norm = after
        return norm

    def _next_omega(self, j: int, alpha: float, beta: float) -> np.ndarray:
        """Simon's estimate of q_{j+1}ᵀ q_k, k ≤ j, with a round-off term of fixed sign."""
        omega = np.zeros(len(self._omega))
        if beta == 0.0:
            return omega
        cur, prev, a, b = self._omega, self._omega_prev, self.alpha, self.beta
        if j > 0:
            k = np.arange(j)
            term = b[k + 1] * cur[k + 1] + (a[k] - alpha) * cur[k] - b[j] * prev[k]
            term[1:] += b[k[1:]] * cur[k[1:] - 1]
            omega[:j] = (term + np.sign(term) * 2 * self._noise * self._norm) / beta
        omega[j] = self._noise * self._norm / beta
        omega[j + 1] = 1.0
        return omega

    def residual(self, theta: np.ndarray, vectors: np.ndarray, index: int) -> float:
        """Residual norm ‖W y − θ y‖ of one Ritz pair, from T alone."""
        return abs(self.beta[self.size] * vectors[-1, index])

    def ritz(self, tol: float) -> tuple[np.ndarray, np.ndarray, int]:
        """Ritz values of W (descending), their T-eigenvectors and the converged count.

        The count is that of the leading pairs that all meet the residual bound
        β_{m+1} |s_m| ≤ tol · θ.
        """
        m = self.size
        theta, vectors = scipy.linalg.eigh_tridiagonal(self.alpha[:m], self.beta[1:m])
        theta, vectors = theta[::-1], vectors[:, ::-1]
        residual = np.abs(self.beta[m] * vectors[-1])
        converged = residual <= tol * np.abs(theta)
        count = m if converged.all() else int(np.argmin(converged))
        return theta, vectors, count


def lanczos_eigenpairs(
    laplacian: sp.sparray,
    mass: np.ndarray,
    choose: Chooser,
    max_pairs: int,
    tol: float = LANCZOS_TOL,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """Smallest eigenpairs of a connected Laplacian, as many as ``choose`` keeps.

    Parameters
    ----------
    laplacian : scipy.sparse array, shape (N, N)
        Symmetric form M^(−1/2) S M^(−1/2) of a Laplacian whose rows of S sum to zero,
        1 / length²; its null vector is √m.
    mass : np.ndarray, shape (N,)
        Masses m_x of the inner product, length³ (or length² on a surface).
    choose : callable
        ``choose(values, final) -> int | None`` (see [`Chooser`][vhks.lanczos.Chooser]),
        called with the converged eigenvalues, ascending, the null eigenvalue 0 first.
    max_pairs : int
        Once this many pairs have converged, ``choose`` is called with ``final=True``.
    tol : float
        Residual tolerance relative to the Ritz value of W.
    seed : int
        Seed of the random start vector (results are reproducible).

    Returns
    -------
    eigenvalues : np.ndarray, shape (k,)
        Ascending, 1 / length²; the first is 0.
    eigenvectors : np.ndarray, shape (N, k)
        Orthonormal eigenvectors ψ of the symmetric form (ψ = √m φ).

    Raises
    ------
    LanczosError
        When √m is not the null vector, or the Krylov space would fill the whole space
        before ``choose`` settles (small problems: a dense solver serves them).
    """
    n = laplacian.shape[0]
    null = null_vector(laplacian, mass)
    if null is None:
        raise LanczosError("the square root of the mass is not the null vector")
    sigma = shift_for(laplacian)
    solve = factor_solve(laplacian - sigma * sp.eye_array(n, format="csr"))
    known = _Pairs(np.zeros(1), null[None, :])
    runs = 0
    while True:
        # one random stream per run: no run may start where an earlier one went
        rng = np.random.default_rng(np.random.SeedSequence([seed, runs]))
        final = len(known.values) >= min(max_pairs, n - 2)
        keep = choose(known.values, final)
        if keep is None:
            # grow: a run orthogonal to the known pairs, until the rule settles a count
            found = _counting_run(solve, sigma, known, choose, max_pairs, tol, rng)
        else:
            # check: a fresh start finds the copies of repeated eigenvalues that the
            # earlier runs missed (a single start vector sees one copy of each)
            boundary = known.values[min(keep, len(known.values) - 1)]
            found = _missed_pairs(solve, sigma, known, boundary, tol, rng)
            if found is None:
                break
        runs += 1
        if len(found.values) == 0:
            raise LanczosError("a Lanczos run converged no new pair")
        known = known.merged(found)
    logger.debug("Lanczos: %d runs, kept %d of %d pairs", runs, keep, len(known.values))
    values = known.values[:keep].copy()
    # round-off leaves ~1e-16 ||L|| where other components' constants are exact zeros
    values[values < 1e-10 * float(laplacian.diagonal().max())] = 0.0
    return values, known.vectors[:keep].T


class _Pairs:
    """Eigenvalues, ascending, and their orthonormal eigenvectors as rows."""

    def __init__(self, values: np.ndarray, vectors: np.ndarray) -> None:
        self.values, self.vectors = values, vectors

    def merged(self, other: _Pairs) -> _Pairs:
        values = np.concatenate([self.values, other.values])
        order = np.argsort(values, kind="stable")
        return _Pairs(values[order], np.vstack([self.vectors, other.vectors])[order])


def _start(
    solve, known: _Pairs, max_pairs: int, rng: np.random.Generator
) -> tuple[_Recurrence, int]:
    """A recurrence orthogonal to the known pairs, and the room left for it."""
    n = known.vectors.shape[1]
    room = n - len(known.values) - 1
    if room < 1:
        raise LanczosError("no room is left for a Lanczos run outside the known pairs")
    run = _Recurrence(solve, known.vectors, min(room + 1, 2 * max_pairs + 32), rng)
    return run, room


def _converged_pairs(run: _Recurrence, sigma: float, theta, ritz, count: int) -> _Pairs:
    values = sigma + 1.0 / theta[:count]
    logger.debug(
        "Lanczos run: %d vectors, %d orthogonalized, %d converged",
        run.size,
        run.reorthogonalized,
        count,
    )
    return _Pairs(values, ritz[:, :count].T @ run.basis[: run.size])


def _counting_run(
    solve,
    sigma: float,
    known: _Pairs,
    choose: Chooser,
    max_pairs: int,
    tol: float,
    rng: np.random.Generator,
) -> _Pairs:
    """Grow a run until ``choose``, given its converged pairs with the known ones, settles."""
    run, room = _start(solve, known, max_pairs, rng)
    for _ in _looks(run, room, min(2 * max_pairs, 24), lambda size: max(8, size // 12)):
        theta, ritz, converged = run.ritz(tol)
        values = np.concatenate([known.values, sigma + 1.0 / theta[:converged]])
        final = len(values) >= max_pairs
        if converged and choose(np.sort(values), final) is not None:
            return _converged_pairs(run, sigma, theta, ritz, converged)
    raise AssertionError("unreachable: _looks ends by raising")


def _missed_pairs(
    solve, sigma: float, known: _Pairs, boundary: float, tol: float, rng: np.random.Generator
) -> _Pairs | None:
    """Eigenpairs below ``boundary`` orthogonal to the known ones, or None if there are none.

    Lanczos finds the extreme eigenvalue of W on the deflated space first; a missed
    eigenvalue below the boundary would be that extreme (the largest θ = 1 / (λ − σ)). The
    top Ritz value θ with residual ρ has an eigenvalue of W within ρ. Once ρ ≤
    ``CERTIFY_TOL`` θ and θ + ρ is below the boundary's θ, nothing was missed. A Ritz value
    that mixes a missed copy with eigenvalues just past the boundary straddles it, and the
    run goes on until they separate. Otherwise the run goes on until every Ritz value at
    or below the boundary has converged to ``tol``, and returns the converged pairs.
    """
    run, room = _start(solve, known, CHECK_STEPS, rng)
    for _ in _looks(run, room, CHECK_STEPS, lambda size: max(4, size // 8)):
        theta, ritz, converged = run.ritz(tol)
        residual = run.residual(theta, ritz, 0)
        edge = 1.0 / (boundary - sigma)  # the boundary as an eigenvalue of W
        if residual <= CERTIFY_TOL * theta[0] and theta[0] + residual < edge:
            logger.debug("Lanczos check: %d vectors, nothing missed", run.size)
            return None
        # Ritz values at or beyond the boundary (a copy of the boundary's own group
        # included): return them once they have all converged
        beyond = int(np.sum(theta >= edge * (1 - GROUP_GAP)))
        if converged >= max(beyond, 1):
            return _converged_pairs(run, sigma, theta, ritz, converged)
    raise AssertionError("unreachable: _looks ends by raising")


def _looks(
    run: _Recurrence, room: int, first: int, spacing: Callable[[int], int]
) -> Iterator[None]:
    """Grow a run, pausing for a look at its Ritz values now and then.

    The first look comes after ``first`` steps, each next one ``spacing(size)`` steps
    later (an eigendecomposition of T at every step would cost more than the steps).

    Raises
    ------
    LanczosError
        When the run reaches ``room`` vectors: the space is then too small for Lanczos.
    """
    look_at = first
    while True:
        run.step()
        if run.size >= room:
            raise LanczosError(f"{run.size} Lanczos vectors exhaust the space: a dense problem")
        if run.size >= look_at:
            yield
            look_at = run.size + spacing(run.size)
