"""A collection's descriptor settings and how they map onto :class:`vhks.DescribeConfig`."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from service.describing import describe_config, recipe_fits
from vhks import DescribeConfig
from vhks.describe import NORMALIZATIONS, SIGNATURES
from vhks.errors import ConfigError
from vhks.recipe import DEFAULT_RECIPE, FALLBACK_RECIPE, RECIPES
from vhks.spatial_bag import fits_shipped_words

VocabularyKind = Literal["default", "synthetic"]
RecipeName = Literal[tuple(RECIPES)]
"""Names of the descriptor recipes (:data:`vhks.recipe.RECIPES`)."""
DEFAULTS = DescribeConfig()
"""The library's descriptor defaults: a collection's settings start from them."""


class CollectionConfig(BaseModel):
    """Descriptor settings fixed when a collection is created.

    ``vocabulary`` is ``"default"`` (the words shipped with vhks, which fit the
    default descriptor settings only) or ``"synthetic"`` (words trained at
    creation on shapes vhks builds itself, with this collection's settings).
    Omitted, it is ``"default"`` when the settings allow it, else ``"synthetic"``.
    ``recipe`` names how a shape's vector is made; a re-index may change it. Omitted, it
    is the default recipe when the settings fit the shipped words (its spatial bag is
    built on them), else [`FALLBACK_RECIPE`][vhks.recipe.FALLBACK_RECIPE].
    Collections stored before recipes name none and keep ``"bag"``.
    """

    model_config = ConfigDict(extra="forbid")

    signature: Literal[SIGNATURES] = DEFAULTS.signature
    times: list[float] | None = Field(
        None, min_length=1, max_length=128, description="time scales in ℓ² (volume-normalized)"
    )
    normalization: Literal[NORMALIZATIONS] = DEFAULTS.normalization
    target_voxels: int = Field(
        DEFAULTS.target_voxels, ge=500, le=200_000, description="cells per solid"
    )
    k_max: int = Field(DEFAULTS.k_max, ge=10, le=500, description="largest eigenpair count")
    truncation_tol: float = Field(DEFAULTS.truncation_tol, gt=0, lt=1)
    sample_size: int = Field(
        2048, ge=64, le=65_536, description="descriptors kept per shape for re-encoding"
    )
    vocabulary: VocabularyKind | None = None
    recipe: RecipeName = Field(
        DEFAULT_RECIPE,
        description="how a shape's parts make its one vector (vhks.recipe): "
        "'combined_inout_spatial' (the default: the volume and boundary bags, the solid's "
        "boundary HKS bag, its shell harmonics, the inside/outside D2 and the spatial bag, "
        "440 values, weighted to hold under the robust suite's transformations; default "
        "descriptor settings only, and the default of other settings is "
        "'combined_inout'), "
        "'combined_inout' (the same but the spatial bag, 304 values), "
        "'combined_robust' (the volume bag, ShapeDNA, the boundary HKS bag and the shell "
        "harmonics, 232 values), "
        "'combined_surface' (bags, ShapeDNA, D2, D1 and the solid's boundary HKS bag), "
        "'combined_rigid' (the same and the solid's shell harmonics, for rigid objects), "
        "'combined_spatial' (the default's parts with ShapeDNA, D2 and the spatial bag, 544 "
        "values, for collections where shapes of the same kind matter most; default "
        "descriptor settings only), "
        "'combined' (without the boundary HKS bag) or 'bag' (the volume bag alone)",
    )

    @model_validator(mode="after")
    def _resolve(self) -> CollectionConfig:
        try:
            describe_config = self.describe_config()
        except ConfigError as exc:
            raise ValueError(str(exc)) from exc
        self.times = list(describe_config.time_scales)
        fits_default = self.fits_default_vocabulary()
        if self.vocabulary is None:
            self.vocabulary = "default" if fits_default else "synthetic"
        elif self.vocabulary == "default" and not fits_default:
            raise ValueError(
                "the default vocabulary fits signature 'vhks' with the default times and "
                "normalization 'none' only; use vocabulary 'synthetic' for these settings"
            )
        if "recipe" not in self.model_fields_set and not fits_default:
            self.recipe = FALLBACK_RECIPE
        refused = recipe_fits(RECIPES[self.recipe], self)
        if refused is not None:
            raise ValueError(refused)
        return self

    def fits_default_vocabulary(self) -> bool:
        """Whether the shipped vocabulary was trained on descriptors like these."""
        return fits_shipped_words(self.describe_config())

    def describe_config(self) -> DescribeConfig:
        """The :class:`vhks.DescribeConfig` these settings stand for."""
        return describe_config(self)
