"""A collection's stored settings as :class:`vhks.DescribeConfig` (no web imports).

Worker processes, local or on a Dask cluster, import this and not the pydantic
models of :mod:`service.config`, so a worker needs only the ``vhks`` package.
"""

from __future__ import annotations

from collections.abc import Mapping

from vhks import DescribeConfig
from vhks.recipe import Recipe
from vhks.spatial_bag import fits_shipped_words


def describe_config(settings: Mapping) -> DescribeConfig:
    """The descriptor settings a collection's config (a validated ``CollectionConfig``
    as a dict, or the model itself) stands for."""
    get = settings.get if isinstance(settings, Mapping) else lambda key: getattr(settings, key)
    times = get("times")
    return DescribeConfig(
        target_voxels=get("target_voxels"),
        times=tuple(times) if times is not None else None,
        k_max=get("k_max"),
        truncation_tol=get("truncation_tol"),
        signature=get("signature"),
        normalization=get("normalization"),
    )


LEGACY_RECIPE = "bag"
"""The recipe of collections whose stored config names none (made before recipes)."""


def recipe_name(settings: Mapping) -> str:
    """The recipe a collection's stored config names (``bag`` when it names none)."""
    return settings.get("recipe") or LEGACY_RECIPE


def recipe_fits(recipe: Recipe, settings: Mapping) -> str | None:
    """Why a collection of these settings cannot hold a recipe's vectors, or None if it can.

    The spatial bag is built on the shipped words, so only descriptors like theirs get it.
    """
    if "spatial_bag" in recipe.global_parts and not fits_shipped_words(describe_config(settings)):
        return (
            f"recipe {recipe.name!r} holds the spatial bag, which needs signature 'vhks', the "
            "default times and normalization 'none'"
        )
    return None
