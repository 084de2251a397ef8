"""Descriptor recipes: one L1 vector of weighted parts, and the D1 shape distribution."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from vhks.errors import ConfigError
from vhks.harmonics import FINE_DEGREES, shell_harmonics
from vhks.recipe import (
    CANDIDATE_PARTS,
    DEFAULT_DIM,
    DEFAULT_RECIPE,
    FALLBACK_RECIPE,
    GLOBAL_PARTS,
    PARTS,
    RECIPES,
    Recipe,
    get_recipe,
    log_shapedna,
)
from vhks.shape_distribution import D1_BINS, D2_RANGE, d1_histogram


def _histogram(rng: np.random.Generator, n: int) -> np.ndarray:
    values = rng.random(n)
    return values / values.sum()


def _shape(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, dict]:
    parts = {name: _histogram(rng, size) for name, size in PARTS.items()}
    parts["shapedna"] = np.log(np.sort(rng.random(GLOBAL_PARTS["shapedna"]) * 100 + 1))
    return _histogram(rng, 64), _histogram(rng, 64), parts


def test_the_bag_recipe_is_the_volume_bag_itself() -> None:
    bag = _histogram(np.random.default_rng(0), 64)
    np.testing.assert_array_equal(RECIPES["bag"].vector(bag), bag.astype(np.float32))
    assert RECIPES["bag"].dim(64) == 64 and RECIPES["bag"].global_parts == ()


CANDIDATE = Recipe(
    "candidate",
    boundary_bag=0.2,
    surface_bag=1.8,
    harmonics=1.8,
    thickness=0.8,
    d2_inout=0.25,
    harmonics_fine=0.6,
)
"""A recipe with both candidate parts, as the benchmarks weigh them."""


@pytest.mark.parametrize(
    "recipe",
    [get_recipe(n) for n in ("combined_surface", "combined_rigid", "combined_robust")]
    + [get_recipe(n) for n in ("combined_inout", "combined_spatial", "combined_inout_spatial")]
    + [replace(CANDIDATE, power=0.5)],
    ids=lambda recipe: recipe.name,
)
def test_the_l1_of_two_vectors_is_the_weighted_sum_of_their_parts_l1(recipe: Recipe) -> None:
    rng = np.random.default_rng(1)
    (va, ba, pa), (vb, bb, pb) = _shape(rng), _shape(rng)
    a, b = recipe.vector(va, ba, pa), recipe.vector(vb, bb, pb)
    lengths = {"volume_bag": 64, "boundary_bag": 64, **PARTS}
    assert len(a) == recipe.dim(64) == sum(lengths[n] for n in lengths if getattr(recipe, n) > 0)

    def l1(x, y) -> float:
        return float(np.abs(np.asarray(x) - np.asarray(y)).sum())

    expected = (
        recipe.volume_bag * l1(np.sqrt(va), np.sqrt(vb))
        + recipe.boundary_bag * l1(np.sqrt(ba), np.sqrt(bb))
        + recipe.shapedna * l1(pa["shapedna"], pb["shapedna"])
        + recipe.d2 * l1(np.sqrt(pa["d2"]), np.sqrt(pb["d2"]))
        + recipe.d1 * l1(np.sqrt(pa["d1"]), np.sqrt(pb["d1"]))
        + recipe.surface_bag * l1(np.sqrt(pa["surface_bag"]), np.sqrt(pb["surface_bag"]))
        + recipe.harmonics * l1(np.sqrt(pa["harmonics"]), np.sqrt(pb["harmonics"]))
        + recipe.thickness * l1(np.sqrt(pa["thickness"]), np.sqrt(pb["thickness"]))
        + recipe.d2_inout * l1(np.sqrt(pa["d2_inout"]), np.sqrt(pb["d2_inout"]))
        + recipe.spatial_bag * l1(np.sqrt(pa["spatial_bag"]), np.sqrt(pb["spatial_bag"]))
        + recipe.harmonics_fine * l1(np.sqrt(pa["harmonics_fine"]), np.sqrt(pb["harmonics_fine"]))
    )
    assert l1(a, b) == pytest.approx(expected, rel=1e-5)


def test_the_default_recipe_is_both_bags_surface_bag_harmonics_inout_d2_and_spatial_bag() -> None:
    default = get_recipe(DEFAULT_RECIPE)
    assert default.needs_boundary
    assert default.global_parts == ("surface_bag", "harmonics", "d2_inout", "spatial_bag")
    assert DEFAULT_DIM == default.dim(64) == 64 + 64 + 64 + 64 + 48 + 136
    volume, boundary, parts = _shape(np.random.default_rng(5))
    vector = default.vector(volume, boundary, parts)
    np.testing.assert_allclose(vector[:64], np.sqrt(volume), rtol=1e-6)
    np.testing.assert_allclose(
        vector[-184:-136], default.d2_inout * np.sqrt(parts["d2_inout"]), rtol=1e-6
    )
    np.testing.assert_allclose(
        vector[-136:], default.spatial_bag * np.sqrt(parts["spatial_bag"]), rtol=1e-6
    )
    # the fallback for other descriptor settings is the same but the spatial bag
    fallback = get_recipe(FALLBACK_RECIPE)
    assert fallback.global_parts == ("surface_bag", "harmonics", "d2_inout")
    assert fallback.dim(64) == DEFAULT_DIM - 136


def test_the_robust_recipe_keeps_its_vectors_for_the_collections_made_with_it() -> None:
    robust = get_recipe("combined_robust")
    assert not robust.needs_boundary
    assert robust.global_parts == ("shapedna", "surface_bag", "harmonics")
    assert robust.dim(64) == 64 + 40 + 64 + 64
    volume, _, parts = _shape(np.random.default_rng(5))
    vector = robust.vector(volume, None, parts)  # no boundary sample needed
    np.testing.assert_allclose(vector[:64], np.sqrt(volume), rtol=1e-6)


def test_candidate_parts_are_weighed_after_the_stored_ones_and_used_by_no_named_recipe() -> None:
    assert not set(CANDIDATE_PARTS) & set(GLOBAL_PARTS)
    assert all(not set(r.global_parts) & set(CANDIDATE_PARTS) for r in RECIPES.values())
    assert CANDIDATE.global_parts == (
        "surface_bag", "harmonics", "d2_inout", "thickness", "harmonics_fine"
    )  # fmt: skip
    assert CANDIDATE.dim(64) == 2 * 64 + 64 + 64 + 48 + 32 + 96
    volume, boundary, parts = _shape(np.random.default_rng(5))
    vector = CANDIDATE.vector(volume, boundary, parts)
    np.testing.assert_allclose(
        vector[-128:-96], CANDIDATE.thickness * parts["thickness"], rtol=1e-6
    )
    np.testing.assert_allclose(
        vector[-96:], CANDIDATE.harmonics_fine * parts["harmonics_fine"], rtol=1e-6
    )


def test_a_recipe_refuses_missing_parts_and_bad_weights() -> None:
    recipe = get_recipe(DEFAULT_RECIPE)
    volume, boundary, parts = _shape(np.random.default_rng(2))
    with pytest.raises(ConfigError, match="boundary"):
        get_recipe("combined_surface").vector(volume, None, parts)
    with pytest.raises(ConfigError, match="harmonics"):
        recipe.vector(volume, boundary, {k: v for k, v in parts.items() if k != "harmonics"})
    with pytest.raises(ConfigError, match="unknown recipe"):
        get_recipe("nope")
    with pytest.raises(ConfigError):
        Recipe("negative", d2=-1.0)
    with pytest.raises(ConfigError):
        Recipe("no bag", volume_bag=0.0)
    with pytest.raises(ConfigError):
        Recipe("power", power=2.0)


def test_the_combined_recipe_keeps_its_vector_when_the_default_moves_on() -> None:
    # collections made with it keep comparing their stored vectors with new ones
    volume, boundary, parts = _shape(np.random.default_rng(3))
    combined = get_recipe("combined")
    assert combined.global_parts == ("shapedna", "d2", "d1") and combined.dim(64) == 264
    without_surface = {k: v for k, v in parts.items() if k != "surface_bag"}
    np.testing.assert_array_equal(
        combined.vector(volume, boundary, parts), combined.vector(volume, boundary, without_surface)
    )


def test_the_rigid_recipe_is_combined_surface_with_the_shell_harmonics_appended() -> None:
    volume, boundary, parts = _shape(np.random.default_rng(4))
    default, rigid = get_recipe("combined_surface"), get_recipe("combined_rigid")
    assert rigid.harmonics > 0 and default.harmonics == 0
    assert rigid.global_parts == (*default.global_parts, "harmonics")
    vector = rigid.vector(volume, boundary, parts)
    assert len(vector) == rigid.dim(64) == default.dim(64) + 64
    np.testing.assert_array_equal(
        vector[: default.dim(64)], default.vector(volume, boundary, parts)
    )
    expected = rigid.harmonics * np.sqrt(parts["harmonics"])
    np.testing.assert_allclose(vector[default.dim(64) :], expected, rtol=1e-6)
    without = {k: v for k, v in parts.items() if k != "harmonics"}
    np.testing.assert_array_equal(  # the default never reads the part
        default.vector(volume, boundary, parts), default.vector(volume, boundary, without)
    )
    with pytest.raises(ConfigError, match="harmonics"):
        rigid.vector(volume, boundary, without)


def test_the_surface_bag_is_a_bag_of_the_shipped_surface_words() -> None:
    from vhks.describe import describe
    from vhks.recipe import SURFACE_WORDS, global_parts

    sphere, box = trimesh.creation.icosphere(3), trimesh.creation.box((2.0, 1.0, 0.5))
    bags = [global_parts(m, describe(m), ("surface_bag",))["surface_bag"] for m in (sphere, box)]
    for bag in bags:
        assert bag.shape == (SURFACE_WORDS,) and bag.sum() == pytest.approx(1.0)
    assert np.abs(bags[0] - bags[1]).sum() > 0.1


def test_the_solid_parts_of_a_box_see_its_inside_and_its_depths() -> None:
    from vhks.describe import describe
    from vhks.recipe import global_parts

    box = trimesh.creation.box((2.0, 1.0, 1.0))
    description = describe(box)
    probes = np.array([[0.0, 0.0, 0.0], [0.9, 0.4, -0.4], [1.3, 0.0, 0.0], [0.0, 0.0, 0.7]])
    np.testing.assert_array_equal(description.contains(probes), [True, True, False, False])
    parts = global_parts(box, description, ("thickness", "d2_inout", "harmonics_fine"))
    assert set(parts) == {"thickness", "d2_inout", "harmonics_fine"}
    np.testing.assert_array_equal(
        parts["harmonics_fine"],
        shell_harmonics(description.voxels, description.weights, FINE_DEGREES),
    )
    assert parts["harmonics_fine"].shape == (CANDIDATE_PARTS["harmonics_fine"],)
    assert parts["harmonics_fine"].sum() == pytest.approx(1.0)
    assert parts["thickness"].shape == (CANDIDATE_PARTS["thickness"],)
    assert parts["thickness"].sum() == pytest.approx(1.0)
    inside, outside, mixed = parts["d2_inout"].reshape(3, -1).sum(axis=1)
    # a box is convex: only pairs on one face, whose segments run along the boundary
    # cells, can read as other than inside
    assert inside > 0.9 and inside + outside + mixed == pytest.approx(1.0)


def test_log_shapedna_keeps_forty_values_padding_short_spectra() -> None:
    np.testing.assert_allclose(log_shapedna(np.array([1.0, np.e, np.nan]))[:3], [0, 1, 1])
    assert log_shapedna(np.array([np.e**2])).tolist() == [2.0] * 40
    assert log_shapedna(np.array([])).tolist() == [0.0] * 40
    values = np.arange(1.0, 60.0)
    np.testing.assert_allclose(log_shapedna(values), np.log(values[:40]))


def test_d1_of_a_sphere_is_one_bin_at_its_radius_whatever_its_size() -> None:
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=3.0)
    histogram = d1_histogram(sphere)
    assert histogram.shape == (D1_BINS,) and histogram.sum() == pytest.approx(1.0)
    # every surface point lies within 0.3 % of the radius, which is the mean distance
    one = int(1.0 / (D2_RANGE / D1_BINS))
    assert histogram[one] > 0.99
    np.testing.assert_array_equal(d1_histogram(sphere.copy().apply_scale(0.01)), histogram)


def test_d1_of_a_long_bar_spreads_from_the_centre_to_its_ends() -> None:
    bar = trimesh.creation.box(extents=(20.0, 0.1, 0.1))
    histogram = d1_histogram(bar)
    width = D2_RANGE / D1_BINS
    below = int(2.0 / width)  # bins that end before 2
    # |x| uniform on [0, 10]: its mean is 5, so d / mean is uniform on [0, 2)
    assert histogram[:below].sum() == pytest.approx(below * width / 2, abs=0.01)
    assert histogram[:below].std() < 0.1 * histogram[:below].mean()
    assert histogram[below + 1 :].sum() == 0


def test_spatial_part_from_a_kept_spectrum_matches_the_cached_projections() -> None:
    from vhks.describe import describe
    from vhks.evaluation.benchmark import _spatial_projections
    from vhks.recipe import global_parts
    from vhks.spatial_bag import spatial_part

    box = trimesh.creation.box((1.0, 0.6, 0.4))
    description = describe(box, keep_eigenvectors=True)
    part = global_parts(box, description, ("spatial_bag",))["spatial_bag"]
    assert part.shape == (GLOBAL_PARTS["spatial_bag"],)
    assert part.min() >= 0 and part.sum() == pytest.approx(1.0, abs=1e-5)
    cached = _spatial_projections(description)
    np.testing.assert_allclose(
        spatial_part(cached["spatial_boundary"], cached["mode_rates"]), part, atol=1e-6
    )
    with pytest.raises(ConfigError, match="eigenvectors"):
        global_parts(box, describe(box), ("spatial_bag",))
