"""The one call from a mesh to its descriptors: [`describe`][vhks.describe.describe].

The CLI and the service both go through [`describe`][vhks.describe.describe] with a frozen,
validated [`DescribeConfig`][vhks.describe.DescribeConfig], so a setting means the same everywhere.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Literal

import numpy as np
import trimesh

from vhks import mesh as mesh_io
from vhks.errors import ConfigError
from vhks.laplacian import neumann_laplacian
from vhks.signatures import (
    DEFAULT_SI_TIMES,
    DEFAULT_TIMES,
    TimeUnit,
    shapedna,
    si_vhks,
    vhks,
)
from vhks.spectrum import (
    SOLVERS,
    Spectrum,
    component_spectrum,
    relative_truncation_error,
    stretch_for_tolerance,
    truncated_spectrum,
)
from vhks.voxelize import MIN_COMPACTNESS, Solid, any_marked, voxelize

logger = logging.getLogger(__name__)

_CORNERS = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=np.int64)

SIGNATURES: tuple[str, ...] = ("vhks", "si-vhks")
NORMALIZATIONS: tuple[str, ...] = ("none", "trace")


@dataclass(frozen=True)
class DescribeConfig:
    """Settings of [`describe`][vhks.describe.describe]; validated on construction.

    Attributes
    ----------
    pitch : float, optional
        Fixed cell edge in mesh units (the paper's mode; times then in voxel²).
        When None (the default), volume normalization: the solid holds about
        ``target_voxels`` cells and times are in ℓ².
    target_voxels : int
        Solid volume in cells in volume-normalized mode.
    supersampling : int
        Fine voxels per cell edge for fill and conductance (1: binary voxels).
    times : tuple of float, optional
        Time scales; None gives [`DEFAULT_TIMES`][vhks.signatures.DEFAULT_TIMES] for
        ``vhks`` and [`DEFAULT_SI_TIMES`][vhks.signatures.DEFAULT_SI_TIMES] for ``si-vhks``.
    k : int, optional
        Compute exactly this many eigenpairs (no adaptive truncation). For
        ``si-vhks`` the default is ``k_max``: its window reaches below the
        truncated spectrum's shortest time by design (see
        [`DEFAULT_SI_TIMES`][vhks.signatures.DEFAULT_SI_TIMES]).
    k_max : int
        Cap on the adaptive eigenpair count.
    stretch_times : bool
        When the cap cuts the spectrum before the tolerance is met (thin shapes), stretch the time
        unit to the shortest time the kept pairs resolve (see
        [`vhks.spectrum.stretch_for_tolerance`][vhks.spectrum.stretch_for_tolerance]) rather than
        keep a larger truncation error; ``time_stretch`` in the summary says by how much.
    truncation_tol : float
        Largest estimated relative heat-trace truncation error at the smallest time.
    signature : {"vhks", "si-vhks"}
        Local descriptor.
    normalization : {"none", "trace"}
        For ``vhks``: ``"trace"`` divides K by its volume mean at each time.
    n_frequencies : int
        For ``si-vhks``: low frequencies kept.
    min_component_fraction : float
        Components below this fraction of the largest one's volume are dropped.
    min_compactness : float
        Floor κ of V / A^(3/2) for the grid (see
        [`vhks.voxelize.MIN_COMPACTNESS`][vhks.voxelize.MIN_COMPACTNESS]); 0 follows the volume
        alone.
    sheets : bool
        Give surfaces that enclose no volume a thin slab (see [`vhks.sheets`][vhks.sheets]).
    solver : str
        Eigen-solver back end (see [`vhks.spectrum.SOLVERS`][vhks.spectrum.SOLVERS]).
    limits : MeshLimits
        Caps on the input mesh.
    """

    pitch: float | None = None
    target_voxels: int = 10_000
    supersampling: int = 3
    times: tuple[float, ...] | None = None
    k: int | None = None
    k_max: int = 150
    stretch_times: bool = True
    truncation_tol: float = 0.01
    signature: Literal["vhks", "si-vhks"] = "vhks"
    normalization: Literal["none", "trace"] = "none"
    n_frequencies: int = 6
    min_component_fraction: float = 0.01
    min_compactness: float = MIN_COMPACTNESS
    sheets: bool = True
    solver: str = "auto"
    limits: mesh_io.MeshLimits = field(default_factory=mesh_io.MeshLimits)

    def __post_init__(self) -> None:
        if self.times is not None:
            object.__setattr__(self, "times", tuple(float(t) for t in self.times))
        _check(
            self.pitch is None or (math.isfinite(self.pitch) and self.pitch > 0),
            f"pitch must be a positive number, got {self.pitch}",
        )
        _check(
            1 <= self.target_voxels <= 5_000_000,
            f"target_voxels must lie in [1, 5e6], got {self.target_voxels}",
        )
        _check(
            1 <= self.supersampling <= 8,
            f"supersampling must lie in [1, 8], got {self.supersampling}",
        )
        _check(
            self.signature in SIGNATURES,
            f"unknown signature {self.signature!r}; choose one of {', '.join(SIGNATURES)}",
        )
        _check(
            self.normalization in NORMALIZATIONS,
            f"unknown normalization {self.normalization!r}; choose 'none' or 'trace'",
        )
        _check(
            self.solver in SOLVERS,
            f"unknown solver {self.solver!r}; choose one of {', '.join(SOLVERS)}",
        )
        _check(self.k is None or self.k >= 1, f"k must be at least 1, got {self.k}")
        _check(1 <= self.k_max <= 5000, f"k_max must lie in [1, 5000], got {self.k_max}")
        _check(
            0 < self.truncation_tol < 1,
            f"truncation_tol must lie in (0, 1), got {self.truncation_tol}",
        )
        _check(
            0 <= self.min_component_fraction <= 1,
            f"min_component_fraction must lie in [0, 1], got {self.min_component_fraction}",
        )
        _check(
            0 <= self.min_compactness <= 0.09,
            f"min_compactness must lie in [0, 0.09], got {self.min_compactness}",
        )

        times = self.time_scales
        _check(len(times) >= 1, "at least one time scale is needed")
        _check(
            all(math.isfinite(t) and t > 0 for t in times),
            f"time scales must be positive numbers, got {list(times)}",
        )
        _check(list(times) == sorted(set(times)), "time scales must be distinct and ascending")
        if self.signature == "si-vhks":
            _check(len(times) >= 3, "si-vhks needs at least 3 time scales")
            _check(
                1 <= self.n_frequencies <= len(times) // 2,
                f"n_frequencies must lie in [1, {len(times) // 2}], got {self.n_frequencies}",
            )

    @property
    def time_scales(self) -> tuple[float, ...]:
        """The time scales in use, in ℓ² (volume-normalized) or voxel² (pitch mode)."""
        if self.times is not None:
            return self.times
        return DEFAULT_SI_TIMES if self.signature == "si-vhks" else DEFAULT_TIMES

    @property
    def eigenpair_count(self) -> int | None:
        """Fixed eigenpair count, or None for adaptive truncation."""
        if self.k is None and self.signature == "si-vhks":
            return self.k_max
        return self.k

    def to_dict(self) -> dict:
        """JSON-ready settings, times resolved."""
        out = asdict(self)
        out["times"] = list(self.time_scales)
        return out


def _check(condition: bool, message: str) -> None:
    if not condition:
        raise ConfigError(message)


@dataclass(frozen=True)
class Description:
    """A described solid: its cells, local descriptors and spectrum.

    Attributes
    ----------
    voxels : np.ndarray of int32, shape (N, 3)
        Grid indices of the cells.
    origin : np.ndarray, shape (3,)
        Mesh-unit centre of cell (0, 0, 0).
    pitch : float
        Cell edge, mesh units.
    weights : np.ndarray, shape (N,)
        Volume of the solid in each cell, mesh-unit³ (fill · h³): the measure
        to integrate descriptors over.
    times : np.ndarray, shape (T,)
        Time scales in ``time_unit``.
    time_unit : str
        ``"l^2"`` (volume-normalized) or ``"voxel^2"`` (pitch mode).
    descriptor : np.ndarray, shape (N, D)
        Local descriptor per cell: D = T for vhks, n_frequencies for si-vhks.
    eigenvalues : np.ndarray, shape (k,)
        Eigenvalues used, 1 / mesh-unit².
    volume : float
        Solid volume, mesh-unit³.
    n_components : int
        Connected components of the solid.
    solid : dict
        What the solid is made of (see
        [`vhks.voxelize.Solid.summary`][vhks.voxelize.Solid.summary]).
    truncation_error : float
        Estimated relative heat-trace truncation error at the smallest time.
    time_stretch : float
        Factor by which the time unit was stretched (1: not at all).
    solver : str
        Eigen-solver back end used.
    timings : dict of str to float
        Seconds per stage: load, voxelize, operator, spectrum, signature.
    config : DescribeConfig
        Settings used.
    eigenvectors : np.ndarray, shape (N, k), or None
        Eigenvectors φ_l of ``eigenvalues``, mass-orthonormal (Σ_x φ_l(x) φ_m(x) m_x
        = δ_lm, m_x the cell weights), 1 / mesh-unit^(3/2); None unless ``describe`` was
        asked to keep them.
    """

    voxels: np.ndarray
    origin: np.ndarray
    pitch: float
    weights: np.ndarray
    times: np.ndarray
    time_unit: str
    descriptor: np.ndarray
    eigenvalues: np.ndarray
    volume: float
    n_components: int
    solid: dict
    truncation_error: float
    time_stretch: float
    solver: str
    timings: dict[str, float]
    config: DescribeConfig
    eigenvectors: np.ndarray | None = None

    @property
    def n_voxels(self) -> int:
        """Number of cells N."""
        return len(self.voxels)

    @property
    def unit(self) -> TimeUnit:
        """The unit of ``times``, stretched as the signature was."""
        if self.time_unit == "voxel^2":
            return TimeUnit.pitch(self.pitch).stretched(self.time_stretch)
        return TimeUnit.volume_normalized(self.volume).stretched(self.time_stretch)

    @property
    def shapedna(self) -> np.ndarray:
        """Volumetric ShapeDNA λ V^(2/3) of the non-zero eigenvalues, shape (k − c,)."""
        return shapedna(self.eigenvalues, self.volume, self.n_components)

    def contains(self, points: np.ndarray, near: bool = False) -> np.ndarray:
        """Whether points lie inside the solid: in a cell at least half full.

        Parameters
        ----------
        points : np.ndarray, shape (M, 3)
            Positions, mesh units.
        near : bool
            Count a point when any of the 8 cells whose centres surround it is at least
            half full (within half a cell of such a cell along each axis): a point on a
            face then counts wherever the face lies on the grid.

        Returns
        -------
        np.ndarray of bool, shape (M,)
        """
        position = (np.asarray(points, dtype=np.float64) - self.origin) / self.pitch
        finite = np.all(np.isfinite(position), axis=1)  # a non-finite point lies in no cell
        steps = _CORNERS if near else np.zeros((1, 3), dtype=np.int64)
        base = np.floor(position[finite]) if near else np.rint(position[finite])
        full = self.weights / self.pitch**3 >= 0.5
        inside = np.zeros(len(position), dtype=bool)
        inside[finite] = any_marked(self.voxels, full, base.astype(np.int64), steps)
        return inside

    def summary(self) -> dict:
        """JSON-ready figures: sizes, pitch, eigenpairs, truncation and timings."""
        return {
            "voxels": self.n_voxels,
            "volume": self.volume,
            "pitch": self.pitch,
            "components": self.n_components,
            "solid": dict(self.solid),
            "eigenpairs": len(self.eigenvalues),
            "truncation_error": self.truncation_error,
            "time_stretch": self.time_stretch,
            "solver": self.solver,
            "signature": self.config.signature,
            "times": self.times.tolist(),
            "time_unit": self.time_unit,
            "descriptor_dim": int(self.descriptor.shape[1]),
            "timings": dict(self.timings),
        }

    def save_npz(self, path: str | Path) -> None:
        """Write the arrays and a JSON summary to a compressed ``.npz`` file.

        Keys: ``voxels`` (N×3 int32), ``origin`` (3), ``pitch``, ``weights`` (N),
        ``times`` (T), ``descriptor`` (N×D), ``eigenvalues`` (k), ``shapedna``,
        ``volume`` and ``summary`` (JSON text, settings included).
        """
        summary = self.summary() | {"config": self.config.to_dict()}
        np.savez_compressed(
            path,
            voxels=self.voxels,
            origin=self.origin,
            pitch=np.float64(self.pitch),
            weights=self.weights,
            times=self.times,
            descriptor=self.descriptor,
            eigenvalues=self.eigenvalues,
            shapedna=self.shapedna,
            volume=np.float64(self.volume),
            summary=np.array(json.dumps(summary)),
        )


def describe(
    source: trimesh.Trimesh | str | Path | bytes,
    config: DescribeConfig | None = None,
    file_type: str | None = None,
    keep_eigenvectors: bool = False,
) -> Description:
    """Describe a mesh by its volumetric heat kernel signatures.

    Parameters
    ----------
    source : trimesh.Trimesh, str, Path or bytes
        A mesh, a mesh file path, or mesh file bytes (then ``file_type`` is needed).
    config : DescribeConfig, optional
        Settings; defaults when omitted.
    file_type : str, optional
        Format of ``source`` bytes or override of a path's extension.
    keep_eigenvectors : bool
        Keep the eigenvectors on the description (N × k floats; for descriptors
        built from the heat kernel between cells, such as
        [`vhks.spatial_bag`][vhks.spatial_bag]).

    Returns
    -------
    Description
        Cells, descriptors, eigenvalues and per-stage timings.

    Raises
    ------
    MeshError
        For an unusable mesh (see [`vhks.mesh.load_mesh`][vhks.mesh.load_mesh]).
    ConfigError
        For settings that cannot be applied to this mesh.
    """
    config = config or DescribeConfig()
    timings: dict[str, float] = {}
    clock = time.perf_counter()

    def lap(stage: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        timings[stage] = now - clock
        clock = now

    surface, scale, config = _unit_surface(source, file_type, config)
    lap("load")
    solid = _voxelize(surface, config)
    lap("voxelize")
    laplacian = neumann_laplacian(solid)
    lap("operator")
    unit = _time_unit(solid, config)
    times = np.asarray(config.time_scales, dtype=np.float64)
    t_min = float(unit.to_mesh_time(times[:1])[0])
    spectrum = _spectrum(solid, laplacian, t_min, config)
    stretch = 1.0
    capped = spectrum.truncation_error > config.truncation_tol
    if config.stretch_times and config.eigenpair_count is None and capped:
        stretch = stretch_for_tolerance(spectrum.eigenvalues, t_min, config.truncation_tol)
    if stretch > 1:
        unit = unit.stretched(stretch)
        error = relative_truncation_error(spectrum.eigenvalues, stretch * t_min)
        spectrum = replace(spectrum, truncation_error=error)
    lap("spectrum")
    if config.signature == "si-vhks":
        descriptor = si_vhks(spectrum, times, unit, config.n_frequencies)
    else:
        descriptor = vhks(spectrum, times, unit, config.normalization)
    lap("signature")
    logger.info(
        "described %d cells with %d eigenpairs (truncation %.2g) in %.2f s",
        solid.n_voxels,
        spectrum.k,
        spectrum.truncation_error,
        sum(timings.values()),
    )
    description = Description(
        voxels=solid.voxels,
        origin=solid.origin,
        pitch=solid.pitch,
        weights=solid.mass,
        times=times,
        time_unit=unit.name,
        descriptor=descriptor,
        eigenvalues=spectrum.eigenvalues,
        volume=solid.volume,
        n_components=solid.n_components,
        solid=solid.summary(),
        truncation_error=spectrum.truncation_error,
        time_stretch=stretch,
        solver=spectrum.solver,
        timings=timings,
        config=config,
        eigenvectors=spectrum.eigenvectors if keep_eigenvectors else None,
    )
    return description if scale == 1.0 else _in_mesh_units(description, scale)


def solid_of(
    source: str | Path | bytes | trimesh.Trimesh,
    config: DescribeConfig | None = None,
    file_type: str | None = None,
) -> Solid:
    """The solid [`describe`][vhks.describe.describe] voxelizes, without its spectrum.

    For parts of a shape that need its cells alone. The solid is voxelized from the mesh
    multiplied by s = [`unit_scale`][vhks.mesh.unit_scale] (a power of two, 1 for most
    meshes), as ``describe`` does: its cell indices are the description's, its origin and
    pitch s times the description's and its masses s³ times the description's weights.

    Parameters
    ----------
    source : trimesh.Trimesh, str, Path or bytes
        As for [`describe`][vhks.describe.describe].
    config : DescribeConfig, optional
        Settings; defaults when omitted.
    file_type : str, optional
        As for [`describe`][vhks.describe.describe].

    Returns
    -------
    Solid
        The cells (indices, masses in the scaled units³) and their summary.

    Raises
    ------
    MeshError
        For an unusable mesh (see [`vhks.mesh.load_mesh`][vhks.mesh.load_mesh]).
    ConfigError
        For settings that cannot be applied to this mesh.
    """
    surface, _, config = _unit_surface(source, file_type, config or DescribeConfig())
    return _voxelize(surface, config)


def _unit_surface(
    source: str | Path | bytes | trimesh.Trimesh, file_type: str | None, config: DescribeConfig
) -> tuple[trimesh.Trimesh, float, DescribeConfig]:
    """The checked surface in the units describe works in, the scale, and the config in them."""
    if isinstance(source, trimesh.Trimesh):
        mesh_io.validate_mesh(source, config.limits)
        surface = source
    else:
        surface = mesh_io.load_mesh(source, file_type, config.limits)
    scale = mesh_io.unit_scale(surface)
    if scale != 1.0:
        surface = trimesh.Trimesh(surface.vertices * scale, surface.faces, process=False)
        if config.pitch is not None:
            config = replace(config, pitch=config.pitch * scale)
    return surface, scale, config


def _voxelize(surface: trimesh.Trimesh, config: DescribeConfig) -> Solid:
    return voxelize(
        surface,
        pitch=config.pitch,
        target_voxels=config.target_voxels,
        supersampling=config.supersampling,
        min_component_fraction=config.min_component_fraction,
        min_compactness=config.min_compactness,
        sheets=config.sheets,
    )


def _in_mesh_units(description: Description, scale: float) -> Description:
    """A description computed on coordinates multiplied by ``scale``, in the mesh's units.

    The descriptor is scale-invariant (volume-normalized times); lengths, volumes
    and eigenvalues are not.
    """
    solid = dict(description.solid)
    solid["volume"] /= scale**3
    solid["dropped_volume"] /= scale**3
    solid["shell_thickness"] /= scale
    config = description.config
    if config.pitch is not None:
        config = replace(config, pitch=config.pitch / scale)
    vectors = description.eigenvectors  # mass-orthonormal: the masses shrink by scale³
    return replace(
        description,
        origin=description.origin / scale,
        pitch=description.pitch / scale,
        weights=description.weights / scale**3,
        eigenvalues=description.eigenvalues * scale**2,
        eigenvectors=None if vectors is None else vectors * scale**1.5,
        volume=description.volume / scale**3,
        solid=solid,
        config=config,
    )


def _spectrum(solid: Solid, laplacian, t_min: float, config: DescribeConfig) -> Spectrum:
    """Adaptive pairs per component when there are several, else one solve."""
    if config.eigenpair_count is None and solid.n_components > 1 and solid.component is not None:
        return component_spectrum(
            laplacian,
            solid.mass,
            solid.component,
            t_min,
            tol=config.truncation_tol,
            k_max=config.k_max,
            solver=config.solver,
        )
    return truncated_spectrum(
        laplacian,
        solid.mass,
        t_min=t_min,
        tol=config.truncation_tol,
        k_max=config.k_max,
        k=config.eigenpair_count,
        solver=config.solver,
        boundary_area=solid.boundary_area,
    )


def _time_unit(solid: Solid, config: DescribeConfig) -> TimeUnit:
    if config.pitch is not None:
        return TimeUnit.pitch(solid.pitch)
    return TimeUnit.volume_normalized(solid.volume)
