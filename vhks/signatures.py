"""Signatures: VHKS, its scale-invariant variant, and volumetric ShapeDNA.

Units
-----
The heat kernel diagonal K_t(x, x) = Σ_l exp(−λ_l t) φ_l(x)² is computed in
mesh units (t in mesh-unit², K in 1 / mesh-unit³). Descriptors are made
dimensionless by a [`TimeUnit`][vhks.signatures.TimeUnit]:

* volume-normalized (the default): t in units of ℓ², ℓ = (V / 1e5)^(1/3) — the
  voxel edge when the solid holds 1e5 voxels, about the paper's scale — and K in
  units of 1 / V. Neither the mesh's units nor the grid resolution change the
  descriptor; at t → ∞ it tends to 1 on a connected solid.
* pitch: t in voxel² (h²) and K in units of 1 / h³, as in the paper, whose
  eigenvectors are unit vectors on the voxel grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vhks.errors import ConfigError
from vhks.spectrum import Spectrum

REFERENCE_VOXELS = 1e5
"""ℓ is the voxel edge of a grid on which the solid holds this many voxels."""

PAPER_TIMES: tuple[float, ...] = (1024.0, 1351.0, 1783.0, 2353.0, 3104.0, 4096.0)
"""The paper's time scales (Raviv et al. 2010, section 6)."""

DEFAULT_TIMES: tuple[float, ...] = tuple(round(t / 16, 3) for t in PAPER_TIMES)
"""Default VHKS time scales, ℓ²: the paper's log-spaced set divided by 16,
64 … 256 ℓ².

Of the time sets compared on TOSCA isometry retrieval, this one retrieved best,
better than the paper's values read as ℓ² (the figures are in the benchmark
reports, ``docs/results/``)."""

DEFAULT_SI_TIMES: tuple[float, ...] = tuple(2.0 ** (i / 4) for i in range(-8, 65))
"""Default SI-VHKS sampling: t = 2^(τ/4), τ = −8 … 64 (1/4 … 65536, in ℓ² or voxel²).

The window must reach the flat ends of log K on both sides — below the
truncated spectrum's shortest time and past the slowest mode's — so that a
change of scale is a shift of a signal that vanishes at the window's ends, which
|FFT| ignores. A window that starts at t = 1 cuts the short-time end and makes
SI-VHKS of an exactly rescaled spectrum move several times more (the figures are
in the benchmark reports, ``docs/results/``)."""


@dataclass(frozen=True)
class TimeUnit:
    """Conversion of a signature's dimensionless units to mesh units.

    Attributes
    ----------
    length : float
        Length unit in mesh units: ℓ or the pitch h. Times are in length².
    volume : float
        Volume unit in mesh units³: V or h³. K is in 1 / volume.
    name : str
        ``"l^2"`` or ``"voxel^2"``.
    """

    length: float
    volume: float
    name: str

    @classmethod
    def volume_normalized(cls, volume: float) -> TimeUnit:
        """ℓ = (V / 1e5)^(1/3) and K · V, for a solid of volume V (mesh units³)."""
        return cls((volume / REFERENCE_VOXELS) ** (1 / 3), volume, "l^2")

    def stretched(self, factor: float) -> TimeUnit:
        """The same unit with times ``factor`` times longer (length × √factor), K's unchanged."""
        return TimeUnit(self.length * factor**0.5, self.volume, self.name)

    @classmethod
    def pitch(cls, pitch: float) -> TimeUnit:
        """t in voxel² and K · h³, for cells of edge h (mesh units)."""
        return cls(pitch, pitch**3, "voxel^2")

    def to_mesh_time(self, times: np.ndarray) -> np.ndarray:
        """Times in this unit → mesh-unit², shape preserved."""
        return np.asarray(times, dtype=np.float64) * self.length**2


def heat_kernel_diagonal(spectrum: Spectrum, times: np.ndarray) -> np.ndarray:
    """K_t(x, x) = Σ_l exp(−λ_l t) φ_l(x)² at each cell and time.

    Parameters
    ----------
    spectrum : Spectrum
        Mass-orthonormal eigenpairs.
    times : np.ndarray, shape (T,)
        Times in mesh-unit².

    Returns
    -------
    np.ndarray, shape (N, T)
        In 1 / mesh-unit³.
    """
    decay = np.exp(-np.outer(spectrum.eigenvalues, np.asarray(times, dtype=np.float64)))
    return np.square(spectrum.eigenvectors) @ decay


def heat_trace(spectrum: Spectrum, times: np.ndarray) -> np.ndarray:
    """Truncated heat trace Z(t) = Σ_l exp(−λ_l t), shape (T,); times in mesh-unit²."""
    return np.exp(-np.outer(np.asarray(times, dtype=np.float64), spectrum.eigenvalues)).sum(axis=1)


def vhks(
    spectrum: Spectrum, times: np.ndarray, unit: TimeUnit, normalization: str = "none"
) -> np.ndarray:
    """Volumetric heat kernel signature of every cell.

    Parameters
    ----------
    spectrum : Spectrum
        Mass-orthonormal eigenpairs.
    times : np.ndarray, shape (T,)
        Times in ``unit`` (ℓ² or voxel²).
    unit : TimeUnit
        Units of time and of K.
    normalization : {"none", "trace"}
        ``"trace"`` divides K_t(x, x) by its volume mean Z(t) / V (heat-trace
        normalization, as for surface HKS); the result has volume mean 1 and
        does not depend on ``unit.volume``.

    Returns
    -------
    np.ndarray, shape (N, T)
        Dimensionless: K · unit.volume, or K / (Z / V).
    """
    mesh_times = unit.to_mesh_time(times)
    kernel = heat_kernel_diagonal(spectrum, mesh_times)
    if normalization == "none":
        return kernel * unit.volume
    if normalization == "trace":
        return kernel * spectrum.volume / heat_trace(spectrum, mesh_times)
    raise ConfigError(f"unknown normalization {normalization!r}; choose 'none' or 'trace'")


def si_vhks(
    spectrum: Spectrum,
    times: np.ndarray,
    unit: TimeUnit,
    n_frequencies: int = 6,
) -> np.ndarray:
    """Scale-invariant VHKS (after SI-HKS, Bronstein & Kokkinos 2010).

    A global scaling by β multiplies K by β⁻³ and shifts log t by 2 log β. On
    log-sampled times the log of K turns the factor into an offset, which the
    derivative in log t removes, and the magnitude of the Fourier transform
    removes the shift.

    Parameters
    ----------
    spectrum : Spectrum
        Mass-orthonormal eigenpairs.
    times : np.ndarray, shape (T,)
        Geometrically spaced times in ``unit``.
    unit : TimeUnit
        Units of time and of K.
    n_frequencies : int
        Number of low frequencies kept, DC included.

    Returns
    -------
    np.ndarray, shape (N, n_frequencies)
        Dimensionless.
    """
    times = np.asarray(times, dtype=np.float64)
    if len(times) < 3:
        raise ConfigError("si-vhks needs at least 3 time samples")
    ratios = times[1:] / times[:-1]
    if not np.allclose(ratios, ratios[0], rtol=1e-6):
        raise ConfigError("si-vhks needs geometrically spaced times (constant ratio)")
    if not 1 <= n_frequencies <= len(times) // 2:
        raise ConfigError(
            f"si-vhks keeps 1 to {len(times) // 2} frequencies for {len(times)} times, "
            f"got {n_frequencies}"
        )
    kernel = vhks(spectrum, times, unit)
    derivative = np.diff(np.log(np.maximum(kernel, np.finfo(float).tiny)), axis=1)
    return np.abs(np.fft.fft(derivative, axis=1))[:, :n_frequencies]


def shapedna(eigenvalues: np.ndarray, volume: float, n_zero: int = 1) -> np.ndarray:
    """Volumetric ShapeDNA: eigenvalues made scale-free by V^(2/3).

    Parameters
    ----------
    eigenvalues : np.ndarray, shape (k,)
        Ascending, 1 / mesh-unit².
    volume : float
        Solid volume, mesh-unit³.
    n_zero : int
        Leading zero eigenvalues to drop (one per connected component).

    Returns
    -------
    np.ndarray, shape (k − n_zero,)
        λ_l V^(2/3), dimensionless.
    """
    return np.asarray(eigenvalues[n_zero:], dtype=np.float64) * volume ** (2 / 3)
