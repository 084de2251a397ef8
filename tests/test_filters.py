"""Metadata filters in memory: the plain and the structured form, with known answers."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("fastapi")

from service.errors import ServiceError
from service.filters import parse_filter, payload_index

ROWS = [
    (1, {"year": 2001, "color": "red", "tags": ["chair", "oak"], "ok": True}),
    (2, {"year": 2007, "color": "blue", "tags": ["table"], "ok": False}),
    (3, {"year": 2007.0, "color": "red", "price": 9.5}),
    (4, {"year": "2007", "color": None}),
    (5, {}),
]


def _ids(raw: dict) -> list[int]:
    return sorted(payload_index(ROWS).matching(parse_filter(raw)).tolist())


def test_the_plain_form_is_equality_on_every_key() -> None:
    assert _ids({"year": 2007}) == [2, 3]  # a number equals its float, not its text
    assert _ids({"year": "2007"}) == [4]
    assert _ids({"color": "red", "year": 2001}) == [1]
    assert _ids({"ok": True}) == [1]
    assert _ids({"ok": 1}) == []  # booleans only match booleans
    assert _ids({"color": None}) == [4, 5]  # null or missing
    assert _ids({"tags": "oak"}) == [1]  # a list matches when an element does


def test_the_structured_form_combines_must_should_and_must_not() -> None:
    assert _ids({"must": [{"key": "year", "range": {"gte": 2001, "lt": 2007}}]}) == [1]
    assert _ids({"must": [{"key": "year", "range": {"gte": 2007}}]}) == [2, 3]
    assert _ids({"must": [{"key": "color", "match": {"any": ["red", "blue"]}}]}) == [1, 2, 3]
    assert _ids({"should": [{"key": "tags", "match": {"value": "table"}},
                            {"key": "price", "range": {"lt": 10}}]}) == [2, 3]  # fmt: skip
    assert _ids({"must_not": [{"key": "color", "match": {"value": "red"}}]}) == [2, 4, 5]
    combined = {
        "must": [{"key": "color", "match": {"value": "red"}}],
        "must_not": [{"key": "ok", "match": {"value": True}}],
    }
    assert _ids(combined) == [3]


@pytest.mark.parametrize(
    "raw",
    [
        {"must": [{"key": "a"}]},
        {"must": [{"key": "a", "match": {"value": 1}, "range": {"gt": 1}}]},
        {"must": [{"key": "a", "range": {"above": 1}}]},
        {"must": [{"key": "a", "range": {"gt": "x"}}]},
        {"must": [{"key": "bad key", "match": {"value": 1}}]},
        {"a": {"nested": 1}},
        {"a": 2**70},
        {"must": [{"key": "a", "match": {"any": list(range(2000))}}]},
    ],
)
def test_bad_filters_are_validation_errors(raw) -> None:
    with pytest.raises(ServiceError) as error:
        parse_filter(raw)
    assert error.value.code == "validation_error"


def test_a_filter_over_many_shapes_is_vectorized() -> None:
    rng = np.random.default_rng(0)
    rows = [(i, {"year": int(y), "color": ["red", "blue"][i % 2]}) for i, y in
            enumerate(rng.integers(1990, 2025, 20_000))]  # fmt: skip
    index = payload_index(rows)
    query = parse_filter({"must": [{"key": "year", "range": {"gte": 2000}},
                                   {"key": "color", "match": {"value": "red"}}]})  # fmt: skip
    expected = [i for i, m in rows if m["year"] >= 2000 and m["color"] == "red"]
    assert index.matching(query).tolist() == expected


def test_changes_are_applied_in_place_and_match_a_fresh_index() -> None:
    from service.filters import PayloadIndex

    rng = np.random.default_rng(1)
    live: dict[int, dict] = {}
    index = PayloadIndex()
    query = parse_filter({"must": [{"key": "n", "range": {"gte": 5}}],
                          "must_not": [{"key": "tag", "match": {"value": "x"}}]})  # fmt: skip
    index.matching(query)  # build the columns, then change everything many times
    for _ in range(3000):
        shape_id = int(rng.integers(0, 200))
        if rng.random() < 0.3:
            live.pop(shape_id, None)
            index.remove(shape_id)
        else:
            live[shape_id] = {"n": int(rng.integers(0, 10)), "tag": str(rng.choice(["x", "y"]))}
            index.put(shape_id, live[shape_id])
    expected = sorted(i for i, m in live.items() if m["n"] >= 5 and m["tag"] != "x")
    assert sorted(index.matching(query).tolist()) == expected
    assert len(index) == len(live)


def test_a_filtered_search_returns_only_allowed_ids_whatever_their_size() -> None:
    from service.index import BagIndex, ShapeCard

    index = BagIndex(4)
    ids = np.arange(1, 41)
    bags = np.random.default_rng(2).random((40, 4)).astype(np.float32)
    index.add(ids, bags, [ShapeCard(str(i), None, {"n": int(i)}) for i in ids])
    for allowed in ([6], [1, 2], [40], [3, 17, 33]):
        found, _ = index.search(bags[0], 10, np.array(allowed))
        assert sorted(found.tolist()) == sorted(allowed)
    small = index.matching(parse_filter({"must": [{"key": "n", "range": {"lt": 3}}]}))
    found, _ = index.search(bags[0], 10, small)
    assert sorted(found.tolist()) == [1, 2]


@pytest.mark.parametrize("parallel_from", [0, 2**62])
def test_a_sliced_index_answers_like_a_single_scan(monkeypatch, parallel_from) -> None:
    from service import index as index_module
    from service.index import BagIndex, ShapeCard

    monkeypatch.setattr(index_module, "PARALLEL_SCAN_VALUES", parallel_from)  # threads or not

    rng = np.random.default_rng(5)
    single, sliced = BagIndex(6, threads=1), BagIndex(6, threads=3)
    for step in range(6):
        ids = rng.choice(500, size=60, replace=False)
        bags = rng.random((60, 6)).astype(np.float32)
        cards = [ShapeCard(str(i), None, {"step": step}) for i in ids]
        dropped = rng.choice(500, size=10, replace=False) if step % 2 else []
        for index in (single, sliced):
            index.add(ids, bags, cards)
            index.remove(dropped)
    gone = rng.choice(500, size=25, replace=False)
    single.remove(gone)
    sliced.remove(gone)
    assert len(sliced) == len(single)
    queries = rng.random((8, 6)).astype(np.float32)
    allowed = np.sort(rng.choice(500, size=40, replace=False))
    for query in queries:
        for subset in (None, allowed):
            expected, expected_distances = single.search(query, 12, subset)
            found, distances = sliced.search(query, 12, subset)
            assert found.tolist() == expected.tolist()
            np.testing.assert_array_equal(distances, expected_distances)
    batches = single.search_many(queries, 12, allowed), sliced.search_many(queries, 12, allowed)
    for (expected, _), (found, _) in zip(*batches, strict=True):
        assert found.tolist() == expected.tolist()
    kept = int(expected[0])
    np.testing.assert_array_equal(sliced.vector(kept), single.vector(kept))
    assert sliced.vector(int(gone[0])) is None
