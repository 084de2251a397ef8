"""Descriptor recipes: how a shape's parts make the one vector a collection compares by L1.

A recipe puts weighted parts side by side. The L1 distance of two such vectors
is the weighted sum of the parts' L1 distances, so a recipe stays one vector in
a flat L1 index. Parts:

- ``volume_bag``: the paper's bag of VHKS words, integrated over the volume;
- ``boundary_bag``: the same words integrated over the cut cells only (an
  area-like weighting of the volumetric descriptor);
- ``shapedna``: the log of the first [`SHAPEDNA_LENGTH`][vhks.recipe.SHAPEDNA_LENGTH]
  volume-normalized non-zero eigenvalues λ V^(2/3) (volumetric ShapeDNA);
- ``d2`` and ``d1``: the shape distributions of the surface
  ([`vhks.shape_distribution`][vhks.shape_distribution]);
- ``surface_bag``: the bag of the surface HKS of the solid's boundary
  ([`vhks.solid_surface`][vhks.solid_surface]) over the shipped surface words
  ([`Vocabulary.surface`][vhks.bof.Vocabulary.surface]), the same for every collection;
- ``harmonics``: the spherical-harmonic amplitudes of the solid's mass in radial
  shells ([`vhks.harmonics`][vhks.harmonics]): its extrinsic form, which changes
  when a shape bends;
- ``d2_inout``: D2 split by whether each pair's segment runs inside the solid,
  outside it or both ([`d2_inside_outside`][vhks.shape_distribution.d2_inside_outside]);
- ``spatial_bag``: which groups of the shipped words lie near which, by heat
  diffusion between the boundary cells ([`vhks.spatial_bag`][vhks.spatial_bag]; the
  same words for every collection, like the surface bag's);
- candidate parts ([`CANDIDATE_PARTS`][vhks.recipe.CANDIDATE_PARTS]), which the
  benchmarks measure but no collection stores: ``thickness``, how deep inside the
  solid its volume lies ([`vhks.thickness`][vhks.thickness]), and ``harmonics_fine``,
  the shell harmonics with more degrees
  ([`FINE_DEGREES`][vhks.harmonics.FINE_DEGREES]).

Histogram parts (every part but ShapeDNA) enter as
square roots when ``power`` is ½: L1 between square roots weighs a change in a
rare bin as much as one in a common bin (a Hellinger-like distance), which
ranked classes better than the raw fractions. The weights fold in the typical
L1 of each part, so each weight says how much that part counts. How they were
chosen, and on which shapes, is in the benchmark reports.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass, replace

import numpy as np
import trimesh

from vhks.bof import Vocabulary
from vhks.describe import Description
from vhks.errors import ConfigError, MeshError
from vhks.harmonics import (
    FINE_DEGREES,
    FINE_HARMONICS_LENGTH,
    HARMONICS_LENGTH,
    shell_harmonics,
)
from vhks.shape_distribution import (
    D1_BINS,
    D2_BINS,
    INOUT_BINS,
    d1_histogram,
    d2_histogram,
    d2_inside_outside,
)
from vhks.solid_surface import boundary_hks
from vhks.spatial_bag import SPATIAL_GROUPS, boundary_projections, spatial_part
from vhks.thickness import THICKNESS_BINS, thickness_histogram

logger = logging.getLogger(__name__)

SHAPEDNA_LENGTH = 40
"""Normalized eigenvalues in the ShapeDNA part."""

SURFACE_WORDS = 64
"""Words of the shipped surface vocabulary: the length of the surface bag."""

GLOBAL_PARTS: dict[str, int] = {
    "shapedna": SHAPEDNA_LENGTH,
    "d2": D2_BINS,
    "d1": D1_BINS,
    "surface_bag": SURFACE_WORDS,
    "harmonics": HARMONICS_LENGTH,
    "d2_inout": 3 * INOUT_BINS,
    "spatial_bag": SPATIAL_GROUPS * (SPATIAL_GROUPS + 1) // 2,
}
"""Parts that need no words, with their lengths: computed once per shape and stored."""

CANDIDATE_PARTS: dict[str, int] = {
    "thickness": THICKNESS_BINS,
    "harmonics_fine": FINE_HARMONICS_LENGTH,
}
"""Word-free parts the benchmarks measure, with their lengths. An ingest does not compute
them and no recipe a collection can name uses them until a choice made with them holds
on data it was not made on (see the recipes benchmark)."""

PARTS: dict[str, int] = GLOBAL_PARTS | CANDIDATE_PARTS
"""Every word-free part a recipe can weigh, in vector order."""


@dataclass(frozen=True)
class Recipe:
    """Weights of the parts of a shape's vector (0 leaves a part out).

    Parameters
    ----------
    name : str
        The name collections refer to it by.
    volume_bag, boundary_bag, shapedna, d2, d1, surface_bag, harmonics : float
        Weight of each part; a part's contribution to the L1 distance is
        multiplied by it.
    thickness, d2_inout, spatial_bag, harmonics_fine : float
        The same, for these parts.
    power : float
        Power applied to the histogram parts (every part but ShapeDNA) before
        weighting: 1 keeps the fractions, ½ takes square roots.
    """

    name: str
    volume_bag: float = 1.0
    boundary_bag: float = 0.0
    shapedna: float = 0.0
    d2: float = 0.0
    d1: float = 0.0
    surface_bag: float = 0.0
    harmonics: float = 0.0
    thickness: float = 0.0
    d2_inout: float = 0.0
    spatial_bag: float = 0.0
    harmonics_fine: float = 0.0
    power: float = 1.0

    def __post_init__(self) -> None:
        weights = [self.volume_bag, self.boundary_bag, self.shapedna, self.d2, self.d1]
        weights += [self.surface_bag, self.harmonics, self.thickness, self.d2_inout]
        weights += [self.spatial_bag, self.harmonics_fine]
        if min(weights) < 0 or self.volume_bag <= 0:
            raise ConfigError("recipe weights must be ≥ 0, with a positive volume bag")
        if not 0 < self.power <= 1:
            raise ConfigError(f"recipe power must be in (0, 1], got {self.power}")

    @property
    def needs_boundary(self) -> bool:
        """Whether the vector holds the boundary bag (it needs a boundary sample)."""
        return self.boundary_bag > 0

    @property
    def global_parts(self) -> tuple[str, ...]:
        """The word-free parts the vector holds, in vector order."""
        return tuple(name for name in PARTS if getattr(self, name) > 0)

    def dim(self, n_words: int) -> int:
        """Length of the vector for a vocabulary of ``n_words`` words."""
        bags = n_words * (1 + self.needs_boundary)
        return bags + sum(PARTS[name] for name in self.global_parts)

    def vector(
        self,
        volume_bag: np.ndarray,
        boundary_bag: np.ndarray | None = None,
        parts: dict[str, np.ndarray] | None = None,
    ) -> np.ndarray:
        """The shape's vector: the weighted parts side by side.

        Parameters
        ----------
        volume_bag : np.ndarray, shape (V,)
            The volume bag (sums to 1).
        boundary_bag : np.ndarray, shape (V,), optional
            The boundary bag with the same words; required when the recipe uses it.
        parts : dict of str to np.ndarray, optional
            The word-free parts ([`global_parts`][vhks.recipe.global_parts]); those
            the recipe uses are required.

        Returns
        -------
        np.ndarray of float32, shape (dim(V),)
        """
        pieces = [self.volume_bag * self._histogram(volume_bag)]
        if self.needs_boundary:
            if boundary_bag is None:
                raise ConfigError(f"recipe {self.name!r} needs the boundary bag")
            pieces.append(self.boundary_bag * self._histogram(boundary_bag))
        parts = parts or {}
        for name in self.global_parts:
            if name not in parts:
                raise ConfigError(f"recipe {self.name!r} needs the part {name!r}")
            value = np.asarray(parts[name], dtype=np.float64)
            shaped = value if name == "shapedna" else self._histogram(value)
            pieces.append(getattr(self, name) * shaped)
        return np.concatenate(pieces).astype(np.float32)

    def _histogram(self, fractions: np.ndarray) -> np.ndarray:
        values = np.maximum(np.asarray(fractions, dtype=np.float64), 0.0)
        return values if self.power == 1 else values**self.power


_COMBINED = Recipe(
    "combined", volume_bag=1.0, boundary_bag=0.94, shapedna=0.068, d2=0.16, d1=0.47, power=0.5
)

_COMBINED_SURFACE = replace(_COMBINED, name="combined_surface", surface_bag=0.605)

RIGID_HARMONICS = 4.84
"""Weight of the shell harmonics in ``combined_rigid``."""

_COMBINED_ROBUST = Recipe(
    "combined_robust",
    volume_bag=1.0,
    shapedna=0.01642,
    surface_bag=1.815,
    harmonics=1.211,
    power=0.5,
)

_COMBINED_INOUT = Recipe(
    "combined_inout",
    volume_bag=1.0,
    boundary_bag=0.46966,
    surface_bag=2.41983,
    harmonics=2.42178,
    d2_inout=0.24897,
    power=0.5,
)

_COMBINED_SPATIAL = Recipe(
    "combined_spatial",
    volume_bag=1.0,
    boundary_bag=0.46966,
    shapedna=0.01642,
    d2=0.0805,
    surface_bag=2.11735,
    harmonics=1.81633,
    d2_inout=0.33195,
    spatial_bag=0.57028,
    power=0.5,
)

_COMBINED_INOUT_SPATIAL = Recipe(
    "combined_inout_spatial",
    volume_bag=1.0,
    boundary_bag=0.58707,
    surface_bag=2.41983,
    harmonics=2.42178,
    d2_inout=0.41494,
    spatial_bag=0.28514,
    power=0.5,
)

RECIPES: dict[str, Recipe] = {
    "bag": Recipe("bag"),
    "combined": _COMBINED,
    "combined_surface": _COMBINED_SURFACE,
    "combined_rigid": replace(_COMBINED_SURFACE, name="combined_rigid", harmonics=RIGID_HARMONICS),
    "combined_robust": _COMBINED_ROBUST,
    "combined_inout": _COMBINED_INOUT,
    "combined_spatial": _COMBINED_SPATIAL,
    "combined_inout_spatial": _COMBINED_INOUT_SPATIAL,
}
"""The recipes a collection can name. ``bag`` is the paper's volume bag alone (the
vectors of collections made before recipes); ``combined`` adds the boundary bag,
ShapeDNA, D2 and D1 (the default of collections made before the surface bag);
``combined_surface`` adds the surface bag to it (the default of collections made
before ``combined_robust``); ``combined_rigid`` adds the shell harmonics to that, for
collections of rigid objects (parts, products, assets), where a bent shape is another
shape; ``combined_robust`` holds the volume bag, ShapeDNA, the surface bag and the shell
harmonics (the default of collections made before ``combined_inout``).
``combined_inout`` holds the volume and boundary bags, the surface bag, the shell
harmonics and the inside/outside D2, the surface bag and the harmonics weighted most: the
default of collections made before ``combined_inout_spatial``, and of those whose
descriptor settings the spatial bag's words do not fit
([`FALLBACK_RECIPE`][vhks.recipe.FALLBACK_RECIPE]).
``combined_inout_spatial`` is the default: the same parts and the spatial bag, at weights
that meet the isometry and local-scale targets over seven draws of the robust suite's
transformations, fall on none of ``combined_inout``'s rows there and score level with the
best of such weights, the shortest vector of those; it scored no lower than
``combined_inout`` on any held-out set or fresh draw.
``combined_spatial`` adds ShapeDNA, D2 and the spatial bag to ``combined_inout``'s parts, for
collections where shapes of the same kind matter most: the grid's best score over
seven draws, which no grid point met every robust target on; it needs the default
descriptor settings (the spatial bag's words are the shipped ones)."""

DEFAULT_RECIPE = "combined_inout_spatial"
"""The recipe of new collections and of the library's default vectors."""

FALLBACK_RECIPE = "combined_inout"
"""The default recipe for descriptor settings the spatial bag's (shipped) words do not fit
(another signature, times or normalization): the default's parts but the spatial bag."""


def get_recipe(name: str) -> Recipe:
    """The recipe of a name.

    Raises
    ------
    ConfigError
        If no recipe has that name.
    """
    try:
        return RECIPES[name]
    except KeyError:
        raise ConfigError(f"unknown recipe {name!r}; choose one of {', '.join(RECIPES)}") from None


def global_parts(
    mesh: trimesh.Trimesh, description: Description, names: tuple[str, ...] = tuple(GLOBAL_PARTS)
) -> dict[str, np.ndarray]:
    """The word-free parts of a shape.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The shape's surface as loaded (D2, D1 and the inside/outside D2 are drawn on it).
    description : Description
        Its description (ShapeDNA comes from its spectrum).
    names : tuple of str
        Parts to compute, of [`PARTS`][vhks.recipe.PARTS]; an ingest computes those of
        [`GLOBAL_PARTS`][vhks.recipe.GLOBAL_PARTS].

    Returns
    -------
    dict of str to np.ndarray
        ``shapedna``: log λ V^(2/3), shape (40,), dimensionless, padded with its last
        value when the spectrum holds fewer; ``d2`` (64,), ``d1`` (32,), ``surface_bag``
        (64,), ``harmonics`` (64,), ``harmonics_fine`` (96,), ``thickness`` (32,),
        ``d2_inout`` (48,) and
        ``spatial_bag`` (136; the description must have kept its eigenvectors): fractions
        summing to 1.
    """
    parts: dict[str, np.ndarray] = {}
    if "shapedna" in names:
        parts["shapedna"] = log_shapedna(description.shapedna)
    if "d2" in names:
        parts["d2"] = d2_histogram(mesh)
    if "d1" in names:
        parts["d1"] = d1_histogram(mesh)
    if "surface_bag" in names:
        parts["surface_bag"] = surface_bag(description)
    if "harmonics" in names:
        parts["harmonics"] = shell_harmonics(description.voxels, description.weights)
    if "harmonics_fine" in names:
        parts["harmonics_fine"] = shell_harmonics(
            description.voxels, description.weights, FINE_DEGREES
        )
    if "thickness" in names:
        parts["thickness"] = thickness_histogram(
            description.voxels, description.weights, description.pitch
        )
    if "d2_inout" in names:
        parts["d2_inout"] = d2_inside_outside(
            mesh, functools.partial(description.contains, near=True)
        )
    if "spatial_bag" in names:
        parts["spatial_bag"] = spatial_part(*boundary_projections(description))
    return parts


def surface_bag(description: Description) -> np.ndarray:
    """The bag of the solid's boundary HKS over the shipped surface words, shape (64,).

    A solid whose boundary has no usable surface gets the uniform bag (logged), so
    that a shape the volumetric part describes is never refused for its surface.
    """
    try:
        surface = boundary_hks(description)
    except MeshError as exc:
        logger.warning("no boundary surface HKS (%s): uniform surface bag", exc)
        return np.full(SURFACE_WORDS, 1.0 / SURFACE_WORDS)
    return _surface_words().encode(surface.descriptor, surface.weights)


@functools.cache
def _surface_words() -> Vocabulary:
    """The shipped surface words, read once per process (every ingest encodes with them)."""
    return Vocabulary.surface()


def log_shapedna(shapedna: np.ndarray, length: int = SHAPEDNA_LENGTH) -> np.ndarray:
    """The log of the first ``length`` ShapeDNA values, padded with the last one.

    Parameters
    ----------
    shapedna : np.ndarray, shape (m,)
        λ V^(2/3) of the non-zero eigenvalues, ascending (NaN entries are padding).

    Returns
    -------
    np.ndarray, shape (length,)
        Zeros when there is no usable value.
    """
    values = np.asarray(shapedna, dtype=np.float64)
    values = values[np.isfinite(values) & (values > 0)][:length]
    if len(values) == 0:
        return np.zeros(length)
    logs = np.log(values)
    return np.pad(logs, (0, length - len(logs)), mode="edge")


DEFAULT_WORDS = 64
"""Words of the shipped vocabulary."""

DEFAULT_DIM = RECIPES[DEFAULT_RECIPE].dim(DEFAULT_WORDS)
"""Length of a new collection's vectors: the default recipe with the shipped words."""
