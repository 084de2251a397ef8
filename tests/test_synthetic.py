"""Shapes built in code and the vocabulary shipped with the package."""

from __future__ import annotations

import numpy as np
import pytest

from vhks import DescribeConfig, describe
from vhks.bof import Vocabulary
from vhks.cli import main
from vhks.synthetic import blob, box_figure, synthetic_vocabulary
from vhks.voxelize import voxelize


def test_box_figure_is_an_exact_union_of_touching_boxes():
    rng = np.random.default_rng(5)
    figure = box_figure(rng)
    parts = figure.split(only_watertight=False)
    assert 6 <= len(parts) <= 7
    solid = voxelize(figure, target_voxels=20000, supersampling=3)
    # coincident faces cancel in the parity: one solid, volume = the boxes' sum
    assert solid.n_components == 1
    assert solid.volume == pytest.approx(sum(p.volume for p in parts), rel=0.02)


def test_blob_is_closed_and_reproducible():
    a, b = blob(np.random.default_rng(1), 3), blob(np.random.default_rng(1), 3)
    assert a.is_watertight
    np.testing.assert_array_equal(a.vertices, b.vertices)


def test_synthetic_vocabulary_is_reproducible():
    config = DescribeConfig(target_voxels=1200, k_max=60)
    first = synthetic_vocabulary(count=2, n_words=8, samples_per_shape=300, config=config)
    again = synthetic_vocabulary(count=2, n_words=8, samples_per_shape=300, config=config)
    np.testing.assert_array_equal(first.words_, again.words_)


def test_shipped_vocabulary_loads_and_encodes():
    vocabulary = Vocabulary.default()
    assert vocabulary.words_.shape == (64, 6) and vocabulary.log
    description = describe(blob(np.random.default_rng(2)), DescribeConfig(target_voxels=3000))
    bag = vocabulary.encode(description.descriptor, description.weights)
    assert bag.sum() == pytest.approx(1.0, rel=1e-6)
    # the shape's descriptors spread over several words, not one
    assert np.count_nonzero(bag > 0.01) >= 5


def test_surface_words_fit_the_boundary_hks_of_the_shipped_words_shapes():
    config = DescribeConfig(target_voxels=1200, k_max=60)
    words = synthetic_vocabulary(
        count=2, n_words=8, samples_per_shape=300, config=config, surface=True
    )
    assert words.words_.shape == (8, 6)  # six surface HKS times
    shipped = Vocabulary.surface()
    assert shipped.words_.shape == (64, 6) and shipped.log


def test_cli_vocabulary(tmp_path, capsys):
    out = tmp_path / "words.npz"
    assert main(["vocabulary", "--out", str(out), "--shapes", "2", "--words", "8"]) == 0
    assert "8 words from 2 synthetic shapes" in capsys.readouterr().out
    assert Vocabulary.load(out).words_.shape == (8, 6)
