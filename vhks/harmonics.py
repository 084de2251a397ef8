"""Shell harmonics: the spherical-harmonic amplitudes of a solid's mass in radial shells.

Kazhdan, Funkhouser and Rusinkiewicz's rotation-invariant descriptor (2003),
taken over the described cells: the mass is centred on its centroid, radii are
measured in units of its RMS radius (so the descriptor ignores the scale), and
split into [`SHELLS`][vhks.harmonics.SHELLS] shells between the centre and
[`SHELL_REACH`][vhks.harmonics.SHELL_REACH] RMS radii, each cell shared
linearly between its two nearest shells. Within a shell, the mass on the sphere
of directions is expanded in spherical harmonics; the energy of each degree l,
Σ_m |a_lm|², does not change under a rotation or a reflection. The descriptor
holds the amplitudes √(Σ_m |a_lm|²) as fractions of their sum. A cell near the
centre has no stable direction: its weight in the degrees l > 0 fades in
linearly over the first half shell.

It sees the solid's extrinsic form (where its mass lies around the centre),
which separates rigid objects that the intrinsic signatures find alike, and it
changes when a shape bends: a recipe for collections of rigid objects uses it.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from vhks.errors import ConfigError, MeshError

SHELLS = 8
"""Radial shells."""

DEGREES = 8
"""Spherical-harmonic degrees per shell, l = 0 … DEGREES − 1."""

SHELL_REACH = 2.5
"""Outer radius of the last shell, in RMS radii of the mass (farther cells count in it)."""

CENTRE_RADIUS = SHELL_REACH / SHELLS / 2
"""Radius (RMS radii) within which a cell's direction counts in proportion to its radius:
the middle of the first shell."""

HARMONICS_LENGTH = SHELLS * DEGREES
"""Values of the descriptor."""

FINE_DEGREES = 12
"""Degrees per shell of the finer descriptor, the recipes' candidate part ``harmonics_fine``:
the same shells with four more degrees, which resolve finer detail in angle."""

FINE_HARMONICS_LENGTH = SHELLS * FINE_DEGREES
"""Values of the finer descriptor."""


def shell_harmonics(centers: np.ndarray, mass: np.ndarray, degrees: int = DEGREES) -> np.ndarray:
    """The shell-harmonic amplitudes of a solid, as fractions.

    Parameters
    ----------
    centers : np.ndarray, shape (N, 3)
        Cell centres (any length unit: the radii are normalized).
    mass : np.ndarray, shape (N,)
        Volume of the solid in each cell (any unit; non-negative, with a positive sum).
    degrees : int
        Degrees per shell, l = 0 … degrees − 1 (at least 1).

    Returns
    -------
    np.ndarray of float64, shape (SHELLS * degrees,)
        √(Σ_m |a_lm|²) per shell (outer index) and degree (inner index), divided by
        their sum: dimensionless, summing to 1.

    Raises
    ------
    MeshError
        If a mass is negative, their sum is not positive and finite, or a centre is not
        finite.
    ConfigError
        If ``degrees`` is below 1.
    """
    if degrees < 1:
        raise ConfigError(f"shell harmonics need at least one degree, got {degrees}")
    share = np.asarray(mass, dtype=np.float64)
    points = np.asarray(centers, dtype=np.float64)
    total = share.sum()
    usable = np.isfinite(total) and total > 0 and bool(np.all(share >= 0))
    if not (usable and np.isfinite(points).all()):
        raise MeshError(
            "shell harmonics need cells with non-negative masses of finite, positive sum"
        )
    share = share / total
    # in units of the cloud's own size, so that neither its place nor its scale rounds away
    points = points - points.mean(axis=0)
    extent = float(np.abs(points).max())
    offsets = points / extent if extent > 0 else points
    offsets = offsets - share @ offsets
    radii = np.linalg.norm(offsets, axis=1)
    rms = float(np.sqrt(share @ radii**2))
    point_like = rms <= 1e-9  # what is left is rounding: one point, no directions
    scaled = np.zeros_like(radii) if point_like else radii / rms
    # a cell's direction fades in linearly up to the first shell's middle: next to the
    # centroid a tiny shift turns it anywhere, and the result must move continuously
    directional = np.minimum(1.0, scaled / CENTRE_RADIUS)
    cosine = np.clip(offsets[:, 2] / np.maximum(radii, 1e-300), -1.0, 1.0)
    azimuth = np.arctan2(offsets[:, 1], offsets[:, 0])
    position = np.clip(scaled / SHELL_REACH * SHELLS - 0.5, 0.0, SHELLS - 1)
    shells = _shell_shares(position)
    energies = np.zeros((SHELLS, degrees))
    directed = share * directional
    for order, legendre in enumerate(associated_legendre(cosine, degrees)):
        weighted = legendre * directed[:, None]
        if order == 0:
            weighted[:, 0] = share * legendre[:, 0]
            energies += (shells @ weighted) ** 2
            continue
        # a real function's a_l,−m is the conjugate of a_l,m: count m > 0 twice
        real = shells @ (weighted * np.cos(order * azimuth)[:, None])
        imaginary = shells @ (weighted * np.sin(order * azimuth)[:, None])
        energies[:, order:] += 2 * (real**2 + imaginary**2)
    amplitudes = np.sqrt(energies).ravel()
    return amplitudes / amplitudes.sum()


def associated_legendre(cosine: np.ndarray, degrees: int) -> Iterator[np.ndarray]:
    """The orthonormal associated Legendre functions, order by order.

    P̄_l^m(cos θ) e^(imφ) is the spherical harmonic Y_l^m(θ, φ) (orthonormal on the
    sphere, with the Condon–Shortley phase, as ``scipy.special.sph_harm_y``), from the
    stable three-term recurrences in l at fixed m: every degree and order of a cell for
    a few vector operations, where evaluating each harmonic anew costs a special-function
    call per pair.

    Parameters
    ----------
    cosine : np.ndarray, shape (N,)
        cos θ of each point, in [−1, 1].
    degrees : int
        Degrees l = 0 … degrees − 1.

    Yields
    ------
    np.ndarray, shape (N, degrees − m)
        For m = 0 … degrees − 1 in turn, P̄_l^m for l = m … degrees − 1, one column per
        degree (one order at a time, so that a large solid never holds them all).
    """
    x = np.asarray(cosine, dtype=np.float64)
    sine = np.sqrt(np.maximum(0.0, 1.0 - x * x))
    diagonal = np.full_like(x, np.sqrt(1 / (4 * np.pi)))
    for m in range(degrees):
        if m > 0:
            diagonal = -np.sqrt((2 * m + 1) / (2 * m)) * sine * diagonal
        columns = [diagonal]
        if m + 1 < degrees:
            columns.append(np.sqrt(2 * m + 3) * x * diagonal)
        for degree in range(m + 2, degrees):
            raise_by = np.sqrt((4 * degree**2 - 1) / (degree**2 - m**2))
            lower = np.sqrt(((degree - 1) ** 2 - m**2) / (4 * (degree - 1) ** 2 - 1))
            columns.append(raise_by * (x * columns[-1] - lower * columns[-2]))
        yield np.stack(columns, axis=1)


def _shell_shares(position: np.ndarray) -> np.ndarray:
    """Each cell's share in each shell, shape (SHELLS, N): linear between its two nearest
    (``position`` in shell units, in [0, SHELLS − 1])."""
    inner = np.floor(position).astype(np.int64)
    outer = np.minimum(inner + 1, SHELLS - 1)
    to_outer = position - inner
    cells = np.arange(len(position))
    shares = np.zeros((SHELLS, len(position)))
    np.add.at(shares, (inner, cells), 1 - to_outer)
    np.add.at(shares, (outer, cells), to_outer)
    return shares
