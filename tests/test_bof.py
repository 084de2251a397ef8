"""Bags of features: vocabulary learning, soft bags, L1 ranking and re-encoding."""

from __future__ import annotations

import numpy as np
import pytest

from vhks import DescribeConfig, describe
from vhks.bof import Vocabulary, bag_weights, l1_distances, rank, sample_descriptors
from vhks.errors import ConfigError

from conftest import make_blob


def _clusters(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    centres = np.array([[1.0, 1.0], [10.0, 1.0], [1.0, 10.0]])
    points = np.concatenate([c * np.exp(rng.normal(0, 0.02, (200, 2))) for c in centres])
    return points, np.log(centres)


@pytest.fixture(scope="module")
def blob_description():
    return describe(make_blob(4), DescribeConfig(target_voxels=6000))


def test_kmeans_finds_separated_clusters():
    points, log_centres = _clusters()
    vocabulary = Vocabulary(n_words=3, sigma_scale=1.0).fit(points)
    found = vocabulary.words_[np.argsort(vocabulary.words_[:, 0] + 2 * vocabulary.words_[:, 1])]
    expected = log_centres[np.argsort(log_centres[:, 0] + 2 * log_centres[:, 1])]
    np.testing.assert_allclose(found, expected, atol=0.01)
    # σ is the median distance between nearest words, times sigma_scale
    assert vocabulary.sigma_ == pytest.approx(np.log(10.0), rel=0.01)


def test_weights_count_like_repeated_points():
    points, _ = _clusters()
    repeated = np.concatenate([points, points[:200]])
    weights = np.r_[np.full(200, 2.0), np.ones(400)]
    a = Vocabulary(n_words=3, n_init=1).fit(repeated)
    b = Vocabulary(n_words=3, n_init=1).fit(points, weights)
    np.testing.assert_allclose(np.sort(a.words_, axis=0), np.sort(b.words_, axis=0), atol=1e-9)
    np.testing.assert_allclose(a.inertia_, b.inertia_, rtol=1e-9)


def test_bag_is_a_distribution_and_l1_is_zero_on_itself(blob_description):
    d = blob_description
    vocabulary = Vocabulary(n_words=16).fit(d.descriptor, d.weights)
    theta = vocabulary.assign(d.descriptor)
    np.testing.assert_allclose(theta.sum(axis=1), 1.0, rtol=1e-12)
    bag = vocabulary.encode(d.descriptor, d.weights)
    assert bag.dtype == np.float32 and bag.shape == (16,)
    assert bag.min() >= 0 and bag.sum() == pytest.approx(1.0, rel=1e-6)
    assert l1_distances(bag, bag[None])[0] == 0.0


def test_small_sigma_is_hard_assignment(blob_description):
    d = blob_description
    soft = Vocabulary(n_words=8).fit(d.descriptor)
    hard = Vocabulary(n_words=8, sigma_scale=1e-3).fit(d.descriptor)
    theta = hard.assign(d.descriptor)
    nearest = np.argmin(((np.log(d.descriptor)[:, None] - hard.words_[None]) ** 2).sum(-1), 1)
    np.testing.assert_array_equal(theta.argmax(axis=1), nearest)
    assert np.mean(theta.max(axis=1) > 0.999) > 0.95
    assert np.mean(soft.assign(d.descriptor).max(axis=1) > 0.999) < 0.5


def test_bag_does_not_depend_on_resolution(blob_description):
    coarse = describe(make_blob(4), DescribeConfig(target_voxels=3000))
    d = blob_description
    vocabulary = Vocabulary(n_words=16).fit(d.descriptor, d.weights)
    difference = l1_distances(
        vocabulary.encode(coarse.descriptor, coarse.weights),
        vocabulary.encode(d.descriptor, d.weights)[None],
    )[0]
    # measured 0.04 between 4e3 and 1.2e4 cells with 64 words (L1 ranges over [0, 2])
    assert difference < 0.08


def test_rank_orders_by_l1_and_breaks_ties_by_index():
    bags = np.array([[0.5, 0.5], [0.9, 0.1], [0.5, 0.5], [0.0, 1.0]], dtype=np.float32)
    indices, distances = rank(np.array([0.5, 0.5]), bags)
    np.testing.assert_array_equal(indices, [0, 2, 1, 3])
    np.testing.assert_allclose(distances, [0.0, 0.0, 0.8, 1.0], atol=1e-7)
    assert rank(np.array([0.5, 0.5]), bags, k=2)[0].tolist() == [0, 2]


def test_save_and_load_reproduce_the_bags(tmp_path, blob_description):
    d = blob_description
    vocabulary = Vocabulary(n_words=12, sigma_scale=0.7).fit(d.descriptor, d.weights)
    vocabulary.save(tmp_path / "vocabulary.npz")
    loaded = Vocabulary.load(tmp_path / "vocabulary.npz")
    assert loaded.sigma_scale == 0.7 and loaded.n_words == 12
    np.testing.assert_array_equal(
        loaded.encode(d.descriptor, d.weights), vocabulary.encode(d.descriptor, d.weights)
    )


def test_re_encoding_a_sample_reproduces_the_bag(blob_description):
    d = blob_description
    vocabulary = Vocabulary(n_words=32).fit(d.descriptor, d.weights)
    full = vocabulary.encode(d.descriptor, d.weights)
    errors = {}
    for size in (512, 2048):
        sample = sample_descriptors(d.descriptor, d.weights, size=size, seed=1)
        assert len(sample.weights) == size
        assert sample.weights.sum() == pytest.approx(d.weights.sum(), rel=1e-5)
        errors[size] = l1_distances(
            vocabulary.encode(sample.descriptors, sample.weights), full[None]
        )[0]
    # measured on TOSCA at 1.2e4 cells with 64 words: L1 0.013 (2048), 0.033 (512)
    assert errors[2048] < 0.03
    assert errors[2048] < errors[512]
    whole = sample_descriptors(d.descriptor, d.weights, size=10**6)
    np.testing.assert_array_equal(whole.descriptors, d.descriptor.astype(np.float32))


def test_bad_inputs_are_config_errors(blob_description):
    with pytest.raises(ConfigError, match="not fitted"):
        Vocabulary().assign(np.ones((3, 2)))
    with pytest.raises(ConfigError, match="cannot make"):
        Vocabulary(n_words=10).fit(np.ones((5, 2)))
    with pytest.raises(ConfigError, match="positive"):
        Vocabulary(n_words=2).fit(np.array([[1.0, -1.0], [2.0, 2.0], [3.0, 1.0]]))
    fitted = Vocabulary(n_words=4).fit(blob_description.descriptor)
    with pytest.raises(ConfigError, match="values"):
        fitted.encode(np.ones((3, 2)))


def test_bags_under_several_weightings_equal_their_own_encodes() -> None:
    rng = np.random.default_rng(3)
    descriptors = rng.random((300, 6)) + 0.1
    volume = np.where(rng.random(300) < 0.3, rng.random(300), 1.0)
    words = Vocabulary(8, seed=0).fit(descriptors)
    boundary = bag_weights(volume, "boundary")
    bags = words.encode_weighted(descriptors, [volume, boundary, None])
    for bag, weights in zip(bags, [volume, boundary, None], strict=True):
        np.testing.assert_allclose(bag, words.encode(descriptors, weights), rtol=1e-6)
        assert bag.sum() == pytest.approx(1.0, rel=1e-5)
    assert np.abs(bags[0] - bags[1]).sum() > 1e-3  # the weightings differ
