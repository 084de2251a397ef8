"""Retrieval metrics against hand computations; transformations are reproducible and usable."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest
import trimesh

from vhks import DescribeConfig, describe, load_mesh
from vhks.errors import ConfigError
from vhks.evaluation import (
    TRANSFORMATIONS,
    average_precision,
    average_precisions,
    mean_average_precision,
    nearest_neighbour_accuracy,
    transform,
)
from vhks.voxelize import voxelize

from conftest import make_blob


def test_average_precision_by_hand():
    assert average_precision(np.array([False, True, False, True])) == pytest.approx(0.5)
    assert average_precision(np.array([False, False, True])) == pytest.approx(1 / 3)
    assert average_precision(np.array([True, True, False])) == 1.0
    assert average_precision(np.array([False, False])) == 0.0


def test_mean_average_precision_by_hand():
    # three queries, database labels a b c; correct nulls ranked 1st, 2nd and 3rd
    distances = np.array(
        [
            [0.1, 0.5, 0.9],  # query a: a first -> 1
            [0.2, 0.3, 0.1],  # query b: c, a, b -> b at rank 3 -> 1/3
            [0.4, 0.4, 0.4],  # query c: tie, broken by database order -> c at rank 3 -> 1/3
        ]
    )
    queries = np.array(["a", "b", "c"])
    database = np.array(["a", "b", "c"])
    assert mean_average_precision(distances, queries, database) == pytest.approx(
        (1 + 1 / 3 + 1 / 3) / 3
    )
    np.testing.assert_allclose(average_precisions(distances, queries, database), [1, 1 / 3, 1 / 3])
    assert nearest_neighbour_accuracy(distances, queries, database) == pytest.approx(1 / 3)
    with pytest.raises(ConfigError):
        mean_average_precision(distances[:, :2], queries, database)


@pytest.fixture(scope="module")
def blob():
    return make_blob(4)


@pytest.mark.parametrize("name", list(TRANSFORMATIONS))
def test_each_transformation_is_reproducible_and_usable(blob, name, tmp_path):
    first = transform(blob, name, 5, seed=3)
    again = transform(blob, name, 5, seed=3)
    np.testing.assert_array_equal(first.vertices, again.vertices)
    np.testing.assert_array_equal(first.faces, again.faces)
    assert np.array_equal(blob.vertices, make_blob(4).vertices)  # input untouched
    path = tmp_path / "query.ply"
    path.write_bytes(first.export(file_type="ply"))
    loaded = load_mesh(path)
    description = describe(loaded, DescribeConfig(target_voxels=1500, k_max=60))
    assert np.all(np.isfinite(description.descriptor)) and description.n_voxels > 500


@pytest.mark.parametrize(
    "name",
    ["scale", "local scale", "noise", "shot noise", "holes", "micro holes", "mixed", "rotation"],
)
def test_random_transformations_depend_on_the_seed(blob, name):
    a, b = transform(blob, name, 3, seed=1), transform(blob, name, 3, seed=2)
    assert not (np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces))


def test_scale_strength_five_halves_or_doubles(blob):
    ratio = transform(blob, "scale", 5).extents / blob.extents
    assert np.allclose(ratio, 2.0) or np.allclose(ratio, 0.5)


def test_a_rotation_is_rigid_about_the_centroid(blob):
    turned = transform(blob, "rotation", 5)
    centre = blob.vertices.mean(axis=0)
    np.testing.assert_allclose(turned.vertices.mean(axis=0), centre, atol=1e-9)
    np.testing.assert_allclose(
        np.linalg.norm(turned.vertices - centre, axis=1),
        np.linalg.norm(blob.vertices - centre, axis=1),
    )
    # strength s turns by 18° s: the best rotation taking the points to their turned
    # places (Kabsch) has the angle 90° at strength 5, 36° at strength 2
    for strength, degrees in ((5, 90.0), (2, 36.0)):
        moved = transform(blob, "rotation", strength)
        a, b = blob.vertices - centre, moved.vertices - centre
        u, _, vt = np.linalg.svd(a.T @ b)
        turn = (u @ vt).T
        angle = np.degrees(np.arccos(np.clip((np.trace(turn) - 1) / 2, -1, 1)))
        assert angle == pytest.approx(degrees, abs=1e-6)
    np.testing.assert_array_equal(turned.faces, blob.faces)


def test_holes_open_the_surface_and_sampling_remeshes(blob):
    assert blob.is_watertight
    assert not transform(blob, "holes", 1).is_watertight
    assert len(transform(blob, "micro holes", 2).faces) == len(blob.faces) - 40
    assert len(transform(blob, "sampling", 1).faces) == 4 * len(blob.faces)
    assert len(transform(blob, "sampling", 5).faces) < len(blob.faces)


def test_topology_glues_parts_across_a_narrow_gap():
    left = trimesh.creation.box(extents=(1, 1, 1)).subdivide().subdivide()
    right = left.copy().apply_translation((1.06, 0, 0))
    pair = trimesh.util.concatenate([left, right])
    assert voxelize(pair, pitch=0.05, supersampling=1).n_components == 2
    glued = transform(pair, "topology", 5)  # weld distance 5 % of the diagonal ≈ 0.11
    assert voxelize(glued, pitch=0.05, supersampling=1).n_components == 1
    # a single convex part has no gap to close
    box = trimesh.creation.box(extents=(1, 1, 1)).subdivide().subdivide()
    np.testing.assert_array_equal(transform(box, "topology", 5).vertices, box.vertices)


def test_unknown_transformation_or_strength():
    with pytest.raises(ConfigError):
        transform(make_blob(2), "melt", 1)
    with pytest.raises(ConfigError):
        transform(make_blob(2), "noise", 6)


def test_mixed_draws_its_three_transformations_per_shape(monkeypatch):
    """Shapes of one query set get different triples at one strength and seed."""
    from vhks.evaluation import transformations

    applied = []

    def recorder(name):
        return lambda mesh, strength, rng: applied.append(name) or mesh

    for name in TRANSFORMATIONS:
        if name not in ("mixed", "rotation"):
            monkeypatch.setitem(transformations.TRANSFORMATIONS, name, recorder(name))
    triples = set()
    for shape in range(6):
        transformations.transform(make_blob(shape + 2), "mixed", 5, seed=0)
        triples.add(frozenset(applied[-3:]))
        again = len(applied)
        transformations.transform(make_blob(shape + 2), "mixed", 5, seed=0)
        assert applied[again:] == applied[again - 3 : again]  # the same shape, the same triple
    assert len(applied) == 36 and len(triples) > 1
    for seed in range(1, 4):  # the draw's generator takes part too
        transformations.transform(make_blob(2), "mixed", 5, seed=seed)
    assert len({frozenset(applied[i : i + 3]) for i in (0, 36, 39, 42)}) > 1
    assert transformations.mixed_draw(make_blob(2), 5, seed=3) == tuple(applied[-3:])


def test_the_mesh_digest_is_pinned():
    """The digest behind the benchmark cache's mixed queries; a change needs a new draw version."""
    from vhks.evaluation.transformations import mesh_digest

    box = trimesh.creation.box()
    assert mesh_digest(box) == 7675785017327825989
    assert mesh_digest(box.copy()) == mesh_digest(box)
    moved = box.copy()
    moved.vertices[0] += 1e-12
    assert mesh_digest(moved) != mesh_digest(box)


def test_a_new_draw_version_changes_only_its_transformations_cache_keys(tmp_path):
    from vhks.evaluation.benchmark import Query
    from vhks.evaluation.transformations import DRAW_VERSIONS

    assert DRAW_VERSIONS["mixed"] >= 1
    noise = Query("a", tmp_path / "a.ply", "noise", 3)
    old = hashlib.sha1(json.dumps(["vhks", str(noise.path), "noise", 3, 0]).encode())
    assert noise.key("vhks", 0) == old.hexdigest()[:16]  # unversioned keys stay as they were
    mixed = Query("a", tmp_path / "a.ply", "mixed", 3)
    stale = hashlib.sha1(json.dumps(["vhks", str(mixed.path), "mixed", 3, 0]).encode())
    assert mixed.key("vhks", 0) != stale.hexdigest()[:16]
