"""The 8-bit codes' bounds hold for every vector, and the index's answers stay exact."""

from __future__ import annotations

import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from service.index import BagIndex, ShapeCard
from service.quantized import (
    GROUP,
    QUERY_FINE,
    RELATIVE_SLACK,
    QuantizedScan,
    _quantize,
    _quantize_query,
    in_pool,
    in_turn,
)


def _l1(vectors: np.ndarray, query: np.ndarray) -> np.ndarray:
    return np.abs(vectors.astype(np.float64) - query.astype(np.float64)).sum(axis=1)


def _vectors(rng: np.random.Generator, n: int, dim: int) -> np.ndarray:
    """Heavy-tailed histograms, a constant column and a few far outliers."""
    vectors = rng.dirichlet(np.full(dim, 0.3), size=n).astype(np.float32)
    vectors[:, 3] = 0.25
    far = min(5, n)
    vectors[rng.choice(n, far, replace=False), rng.choice(dim, far)] = 40.0
    return vectors


@pytest.mark.parametrize("dim", [5, 64, 91])
def test_bounds_hold_for_every_vector_and_query(dim: int) -> None:
    rng = np.random.default_rng(dim)
    vectors = _vectors(rng, 3000, dim)
    halves = [(np.arange(1000), vectors[:1000]), (np.arange(1000, 2000), vectors[1000:2000])]
    scan = QuantizedScan(dim, halves)
    scan.put(np.arange(2000, 3000), vectors[2000:])  # added after the fit, some off the grid
    queries = [*_vectors(rng, 4, dim), vectors[7], -vectors[8], np.full(dim, 1e3, np.float32)]
    for query in queries:
        ids, lower, upper = scan.bounds(query)
        exact = _l1(vectors[ids], query)
        tolerance = RELATIVE_SLACK * exact.max()
        assert np.all(lower <= exact + tolerance)
        assert np.all(exact <= upper + tolerance)


def test_bounds_are_tight_enough_to_leave_few_candidates() -> None:
    rng = np.random.default_rng(0)
    vectors = rng.dirichlet(np.full(328, 0.3), size=20_000).astype(np.float32)
    scan = QuantizedScan(328, [(np.arange(20_000), vectors)])
    query = rng.dirichlet(np.full(328, 0.3)).astype(np.float32)
    found = scan.candidates(query, 26)
    nearest = np.argsort(_l1(vectors, query))[:26]
    assert set(nearest) <= set(found.tolist())
    # the query's own residual is a sixteenth of a vector's: on the vectors' grid this
    # query left 1,415 candidates
    assert len(found) < 0.02 * len(vectors)


def test_candidates_follow_replacements_and_removals() -> None:
    rng = np.random.default_rng(1)
    vectors = _vectors(rng, 2000, 40)
    scan = QuantizedScan(40, [(np.arange(2000), vectors)])
    query = vectors[10].copy()
    scan.remove([10, 11, 999_999])  # an unknown id is ignored
    scan.put([12], query[None] + 1e-3)  # replaced: now the nearest
    scan.put([5000], query[None])  # new id, in a freed slot
    found = scan.candidates(query, 1)
    assert 10 not in found and 11 not in found
    assert 5000 in found and len(scan) == 1999
    assert scan.candidates(query, 0).size == 0


def test_threads_give_the_same_bounds() -> None:
    rng = np.random.default_rng(2)
    vectors = _vectors(rng, 5000, 64)
    scan = QuantizedScan(64, [(np.arange(5000), vectors)])
    query = vectors[0]
    with ThreadPoolExecutor(3) as pool:
        threaded = scan.bounds(query, in_pool(pool), parts=3)
    for alone, split in zip(scan.bounds(query), threaded, strict=True):
        np.testing.assert_array_equal(alone, split)


def _card() -> ShapeCard:
    return ShapeCard("s", None, {})


def _pair(dim: int, threads: int) -> tuple[BagIndex, BagIndex]:
    """An index that scans codes from its first vectors, and one that never does."""
    return BagIndex(dim, threads, codes_from=1), BagIndex(dim, threads, codes_from=2**62)


@pytest.mark.parametrize("threads", [1, 0])
def test_index_with_codes_answers_as_the_flat_scan(threads: int) -> None:
    rng = np.random.default_rng(3)
    dim = 70
    coded, flat = _pair(dim, threads)
    vectors = _vectors(rng, 6000, dim)
    vectors[100:110] = vectors[99]  # ties at one distance, broken by id
    for start in range(0, 6000, 700):  # grows past doubling: the grid is fitted again
        chunk = slice(start, min(start + 700, 6000))
        ids = np.arange(6000)[chunk]
        for index in (coded, flat):
            index.add(ids, vectors[chunk], [_card()] * len(ids))
    assert coded._codes is not None and coded._codes.fitted_size >= 3000
    for index in (coded, flat):
        index.remove(np.arange(200, 400))
        index.add([42], vectors[99][None] * 1.5, [_card()])
    queries = [vectors[99], vectors[300], *_vectors(rng, 5, dim)]
    for query in queries:
        for k in (1, 10, 30):
            got, want = coded.search(query, k), flat.search(query, k)
            np.testing.assert_array_equal(got[0], want[0])
            np.testing.assert_array_equal(got[1], want[1])
    assert not set(coded.search(vectors[300], 50)[0].tolist()) & set(range(200, 400))


def test_index_with_codes_keeps_filters_and_batches_on_the_flat_scan() -> None:
    rng = np.random.default_rng(4)
    coded, flat = _pair(16, 1)
    vectors = _vectors(rng, 500, 16)
    for index in (coded, flat):
        index.add(np.arange(500), vectors, [_card()] * 500)
    allowed = np.arange(0, 500, 7)
    got = coded.search(vectors[3], 5, allowed)
    np.testing.assert_array_equal(got[0], flat.search(vectors[3], 5, allowed)[0])
    many = coded.search_many(vectors[:4], 3)
    for (ids, _), query in zip(many, vectors[:4], strict=True):
        np.testing.assert_array_equal(ids, flat.search(query, 3)[0])


def test_index_with_codes_emptied_returns_nothing() -> None:
    coded, _ = _pair(8, 1)
    coded.add([1, 2], np.ones((2, 8), np.float32), [_card()] * 2)
    coded.remove([1, 2])
    ids, distances = coded.search(np.ones(8, np.float32), 5)
    assert ids.size == 0 and distances.size == 0


def test_padding_to_whole_groups_adds_to_no_residual() -> None:
    rng = np.random.default_rng(5)
    vectors = (100 + rng.random((3000, 70))).astype(np.float32)  # 70: two padded values
    scan = QuantizedScan(70, [(np.arange(3000), vectors)])
    found = scan.candidates(vectors[0], 10)
    assert len(found) < 300


def test_non_finite_values_are_left_to_the_exact_scan() -> None:
    rng = np.random.default_rng(6)
    coded, flat = _pair(24, 1)
    vectors = _vectors(rng, 400, 24)
    vectors[5, 2], vectors[6, 7] = np.nan, np.inf
    for index in (coded, flat):
        index.add(np.arange(400), vectors, [_card()] * 400)
    for query in (vectors[5], vectors[9], np.full(24, 3e38, np.float32)):
        for k in (5, 400):
            got, want = coded.search(query, k), flat.search(query, k)
            np.testing.assert_array_equal(got[0], want[0])
            np.testing.assert_array_equal(got[1], want[1])
    assert 5 not in coded.search(vectors[9], 400)[0]


def test_a_query_far_off_the_grid_scans_the_vectors(monkeypatch) -> None:
    rng = np.random.default_rng(7)
    coded, flat = _pair(32, 1)
    vectors = _vectors(rng, 2000, 32)
    for index in (coded, flat):
        index.add(np.arange(2000), vectors, [_card()] * 2000)
    exact_calls = []
    original = BagIndex._exact
    monkeypatch.setattr(
        BagIndex, "_exact", lambda self, *a: exact_calls.append(1) or original(self, *a)
    )
    far = np.zeros(32, np.float32)
    far[0] = 1e6
    got, want = coded.search(far, 10), flat.search(far, 10)
    np.testing.assert_array_equal(got[0], want[0])
    assert not exact_calls  # every vector was a candidate: the flat scan answered
    coded.search(vectors[3], 10)
    assert exact_calls


def test_codes_that_fail_to_build_leave_the_flat_scan(monkeypatch) -> None:
    rng = np.random.default_rng(8)
    coded, flat = _pair(16, 1)
    vectors = _vectors(rng, 3000, 16)
    for index in (coded, flat):
        index.add(np.arange(1000), vectors[:1000], [_card()] * 1000)

    def refit(self, parts):
        raise MemoryError

    monkeypatch.setattr("service.quantized.QuantizedScan.refit", refit)
    for index in (coded, flat):
        index.add(np.arange(1000, 3000), vectors[1000:], [_card()] * 2000)
    assert coded._codes is None
    np.testing.assert_array_equal(
        coded.search(vectors[2500], 7)[0], flat.search(vectors[2500], 7)[0]
    )


def test_bulk_adds_code_once_at_the_end() -> None:
    rng = np.random.default_rng(9)
    coded, flat = _pair(16, 1)
    vectors = _vectors(rng, 2000, 16)
    for start in range(0, 2000, 500):
        for index in (coded, flat):
            part = slice(start, start + 500)
            index.add(np.arange(2000)[part], vectors[part], [_card()] * 500, code=False)
    assert coded._codes is None
    coded.code()
    assert coded._codes is not None and coded._codes.fitted_size == 2000
    np.testing.assert_array_equal(coded.search(vectors[7], 9)[0], flat.search(vectors[7], 9)[0])
    coded.add([7], vectors[8][None], [_card()], code=False)  # codes would go stale: dropped
    assert coded._codes is None


def test_scan_is_the_distance_of_the_coded_query_to_the_codes() -> None:
    rng = np.random.default_rng(10)
    dim = 45  # three padded values
    vectors = _vectors(rng, 1500, dim)
    scan = QuantizedScan(dim, [(np.arange(1500), vectors)])
    query = _vectors(rng, 1, dim)[0] * 3  # some values past the grid
    length = scan._groups * GROUP
    fine, _, residual = _quantize_query(query, scan._low, scan._step, length)
    codes, _ = _quantize(vectors, scan._low, scan._step, length)
    stored = (scan._low + scan._step * codes)[:, :dim]
    coded = (scan._low + scan._step * fine / QUERY_FINE)[:dim]
    clipped = np.clip(query, scan._low[:dim], (scan._low + 255 * scan._step)[:dim])
    want = _l1(stored, coded) + np.abs(query - clipped).sum()
    with ThreadPoolExecutor(1) as pool:
        scanned, offset, _, _ = scan._scan(query, in_pool(pool), 2, 1)
    slots = [scan._slot_of[shape_id] for shape_id in range(1500)]
    np.testing.assert_allclose(scanned[slots] + offset, want, rtol=1e-5)
    # a query's residual is its rounding to the fine grid: nothing for the clipped part
    assert residual <= (scan._step[:dim] / (2 * QUERY_FINE)).sum() * (1 + 1e-6)
    assert np.isclose(residual, np.abs(clipped - coded).sum(), rtol=1e-6)


def test_the_largest_group_sums_do_not_wrap() -> None:
    """Codes at either end of the grid against a query at the other: each group sums
    GROUP · 255 · QUERY_FINE fine steps, the most its 16-bit lanes hold."""
    dim = 440
    rng = np.random.default_rng(14)
    vectors = rng.uniform(0, 1, size=(2048, dim)).astype(np.float32)
    vectors[0], vectors[1] = 0.0, 1.0
    scan = QuantizedScan(dim, [(np.arange(2048), vectors)])
    low, step = scan._low[:dim], scan._step[:dim]
    bottom, top = low, low + 255 * step  # the codes 0 and 255 of every value
    scan.put([0, 1], np.stack([bottom, top]).astype(np.float32))
    for query, far in ((top, 0), (bottom, 1)):
        fine, offset, _ = _quantize_query(query, scan._low, scan._step, scan._groups * GROUP)
        assert offset < 1e-3 * step.sum()
        assert {int(fine[:dim].min()), int(fine[:dim].max())} <= {0, 255 * QUERY_FINE}
        scanned, _, _, _ = scan._scan(query.astype(np.float32), in_turn, 1, 1)
        np.testing.assert_allclose(scanned[scan._slot_of[far]], (255 * step).sum(), rtol=1e-5)
        assert scanned[scan._slot_of[1 - far]] <= 1e-5 * (255 * step).sum()


def test_a_query_with_values_beyond_float32_is_left_to_the_exact_scan() -> None:
    rng = np.random.default_rng(11)
    vectors = _vectors(rng, 500, 16)
    scan = QuantizedScan(16, [(np.arange(500), vectors)])
    query = np.full(16, 3e38, np.float32)
    query[0] = np.nan
    for bad in (query, np.full(16, 3e38, np.float32)):
        assert len(scan.candidates(bad, 3)) == 500


def _subnormal_step() -> list[tuple[np.ndarray, np.ndarray]]:
    """A grid whose step is a subnormal float32 (a float32 step would be 33 % off)."""
    tiny = np.float32(2.0**-149)
    first = np.array([[0]] * 10 + [[383 * tiny]] * 10, np.float32)
    return [(np.arange(20), first), (np.arange(100, 117), np.full((17, 1), -450 * tiny))]


def _largest_distance() -> list[tuple[np.ndarray, np.ndarray]]:
    """A distance of exactly float32's largest value, which the flat scan never returns."""
    return [(np.arange(2), np.array([[0], [np.finfo(np.float32).max]], np.float32))]


def _sums_past_float32() -> list[tuple[np.ndarray, np.ndarray]]:
    """Codes whose distance sums pass float32's range while exact distances do not."""
    big = 1e38
    near = ((np.array([108] * 4 + [109] * 4) - 0.49) * big / 255)[None]
    far = np.zeros((17, 8))
    far[:, 0], far[:, 1:] = 3e38, 0.06e38
    return [
        (np.arange(20), np.array([[0.0] * 8] * 10 + [[big] * 8] * 10)),
        (np.array([100]), near),
        (np.arange(200, 217), far),
    ]


@pytest.mark.parametrize("adds", [_subnormal_step, _largest_distance, _sums_past_float32])
def test_extreme_magnitudes_answer_as_the_flat_scan(adds) -> None:
    parts = adds()
    dim = parts[0][1].shape[1]
    coded, flat = _pair(dim, 1)
    for index in (coded, flat):
        for ids, vectors in parts:
            index.add(ids, np.asarray(vectors, np.float32), [_card()] * len(ids))
        if adds is _subnormal_step:
            index.remove(np.arange(10))  # the grid stays fitted on the vectors removed
    query = np.zeros(dim, np.float32)
    for k in (1, 2, 11):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            got = coded.search(query, k)
        want = flat.search(query, k)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])


def test_an_add_with_an_id_twice_is_refused() -> None:
    index = BagIndex(4, 1, codes_from=1)
    with pytest.raises(ValueError, match="unique"):
        index.add([1, 2, 1], np.ones((3, 4), np.float32), [_card()] * 3)
    assert len(index) == 0


@pytest.mark.parametrize("threads", [1, 0])
def test_more_ties_than_the_margin_are_broken_by_id(threads: int) -> None:
    rng = np.random.default_rng(12)
    coded, flat = _pair(16, threads)
    vectors = rng.random((400, 16)).astype(np.float32)
    vectors[:60] = vectors[0]  # 60 ties, stored with the highest ids first
    ids = np.arange(400)[::-1].copy()
    for index in (coded, flat):
        index.add(ids, vectors, [_card()] * 400)
    tied = np.sort(ids[:60])
    for index in (coded, flat):
        for k in (1, 10, 50):
            found, distances = index.search(vectors[0], k)
            np.testing.assert_array_equal(found, tied[:k])
            assert np.all(distances == 0)
        allowed = ids[::2]  # a filter leaves 30 of the ties
        found, _ = index.search(vectors[0], 5, allowed)
        np.testing.assert_array_equal(found, np.sort(np.intersect1d(allowed, tied))[:5])
        (batch, _), _ = index.search_many(vectors[[0, 100]], 3)
        np.testing.assert_array_equal(batch, tied[:3])


def test_a_query_just_below_huge_codes_ranks_as_the_flat_scan() -> None:
    """Vectors a fine step above the query's fine code, near float32's largest values: the
    scan's part of S stays finite and ≥ 0 (an earlier scan subtracted the fine remainders
    and came to −inf here), and the nearer vector is found."""
    rng = np.random.default_rng(13)
    dim = 440
    vectors = rng.uniform(-1.7e38, 1.7e38, size=(300, dim)).astype(np.float32)
    coded, flat = _pair(dim, 1)
    for index in (coded, flat):
        index.add(np.arange(300), vectors, [_card()] * 300)
    scan = coded._codes
    low, step = scan._low[:dim], scan._step[:dim]
    codes = rng.integers(10, 200, size=dim)
    query = (low + step * (codes + 15 / 16)).astype(np.float32)  # fine code 16c + 15
    # 30 vectors coded c + 1 everywhere, and a nearer one coded c
    above = (low + step * (codes + 1.49)).astype(np.float32)
    below = (low + step * (codes + 0.49)).astype(np.float32)
    for index in (coded, flat):
        index.add(np.arange(1000, 1030), np.repeat(above[None], 30, axis=0), [_card()] * 30)
        index.add([2000], below[None], [_card()])
    scanned, _, _, _ = scan._scan(query, in_turn, 1, 1)
    assert 0 <= scanned[scan._slot_of[1000]] < np.inf
    for k in (1, 5):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            got = coded.search(query, k)
        want = flat.search(query, k)
        assert want[0][0] == 2000
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])
