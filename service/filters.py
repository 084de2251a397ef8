"""Metadata filters of a search, evaluated in memory over a collection's result cards.

Two forms are accepted. The plain one, ``{"key": value, ...}``, keeps the shapes
whose metadata equals every value (``null`` matches a missing key too). The
structured one, in the style of Qdrant, combines conditions::

    {"must": [...], "should": [...], "must_not": [...]}

where a condition is ``{"key": K, "match": {"value": V}}``, ``{"key": K, "match":
{"any": [V, ...]}}`` or ``{"key": K, "range": {"gt" | "gte" | "lt" | "lte": number}}``.
Every ``must`` holds, at least one ``should`` (when given), no ``must_not``. A list in
the metadata matches a ``match`` when one of its elements does; a ``range`` tests single
numbers only. Numbers compare as numbers
(``1 == 1.0``), booleans only with booleans.

:class:`PayloadIndex` answers a filter with vectorized numpy over an inverted
index (value → rows) and a numeric column per key; each change of the collection
updates it in place.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from service.errors import ServiceError

KEY = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")
"""A metadata key a filter may name."""
CLAUSES = ("must", "should", "must_not")
RANGE_BOUNDS = ("gt", "gte", "lt", "lte")
MAX_CONDITIONS = 64
MAX_ANY = 1024
Scalar = str | int | float | bool | None


@dataclass(frozen=True)
class Condition:
    """One test of one metadata key."""

    key: str
    values: tuple[Scalar, ...] = ()
    """``match``: the key equals one of these."""
    bounds: tuple[tuple[str, float], ...] = ()
    """``range``: (bound, number) pairs that all hold."""


@dataclass(frozen=True)
class Filter:
    """Conditions that must, should and must not hold."""

    must: tuple[Condition, ...] = ()
    should: tuple[Condition, ...] = ()
    must_not: tuple[Condition, ...] = ()


def parse_filter(value: Mapping | None) -> Filter | None:
    """A search's ``filter`` field, checked.

    Raises
    ------
    ServiceError
        ``validation_error`` naming the problem.
    """
    if not value:
        return None
    if not isinstance(value, Mapping):
        raise _invalid("filter must be a JSON object")
    if set(value) <= set(CLAUSES) and all(isinstance(v, list) for v in value.values()):
        clauses = {name: tuple(_condition(c) for c in value.get(name, [])) for name in CLAUSES}
        if sum(len(c) for c in clauses.values()) > MAX_CONDITIONS:
            raise _invalid(f"a filter holds at most {MAX_CONDITIONS} conditions")
        return Filter(**clauses)
    return Filter(must=tuple(Condition(_key(k), (_scalar(k, v),)) for k, v in value.items()))


def _condition(raw: object) -> Condition:
    if not isinstance(raw, Mapping) or "key" not in raw:
        raise _invalid("a filter condition is an object with 'key' and 'match' or 'range'")
    key = _key(raw["key"])
    if set(raw) == {"key", "match"} and isinstance(raw["match"], Mapping):
        match = raw["match"]
        if set(match) == {"value"}:
            return Condition(key, (_scalar(key, match["value"]),))
        if (
            set(match) == {"any"}
            and isinstance(match["any"], list)
            and len(match["any"]) <= MAX_ANY
        ):
            return Condition(key, tuple(_scalar(key, v) for v in match["any"]))
        raise _invalid(f"match of {key!r} takes 'value' or 'any' (a list of at most {MAX_ANY})")
    if set(raw) == {"key", "range"} and isinstance(raw["range"], Mapping):
        bounds = raw["range"]
        if not bounds or not set(bounds) <= set(RANGE_BOUNDS):
            raise _invalid(f"range of {key!r} takes {', '.join(RANGE_BOUNDS)}")
        return Condition(key, bounds=tuple((b, _number(key, v)) for b, v in bounds.items()))
    raise _invalid(f"condition on {key!r} needs exactly one of 'match' or 'range'")


def _key(key: object) -> str:
    if not isinstance(key, str) or not KEY.match(key):
        raise _invalid(f"filter key {key!r} is not a plain name")
    return key


def _scalar(key: str, value: object) -> Scalar:
    if value is None or isinstance(value, str | bool):
        return value
    if isinstance(value, int | float) and math.isfinite(value) and abs(value) <= 2**63 - 1:
        return value
    raise _invalid(f"filter value of {key!r} must be a string, finite number, boolean or null")


def _number(key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _invalid(f"range bound of {key!r} must be a finite number")
    return float(value)


def _invalid(message: str) -> ServiceError:
    return ServiceError("validation_error", message)


def _term(value: Scalar) -> tuple:
    """A value as a key of the inverted index: numbers by value, booleans apart.

    Integers beyond 2^53 keep their exact value (a float would merge neighbours).
    """
    if isinstance(value, bool):
        return ("bool", value)
    if isinstance(value, int) and abs(value) > 2**53:
        return ("number", value)
    if isinstance(value, int | float):
        return ("number", float(value))
    if value is None:
        return ("null",)
    return ("text", value)


class _Growing:
    """A numpy array that grows by doubling: appends are amortized O(1)."""

    def __init__(self, dtype, fill) -> None:
        self._data = np.full(16, fill, dtype=dtype)
        self._fill = fill
        self.size = 0

    def append(self, value) -> None:
        if self.size == len(self._data):
            grown = np.full(2 * len(self._data), self._fill, dtype=self._data.dtype)
            grown[: self.size] = self._data
            self._data = grown
        self._data[self.size] = value
        self.size += 1

    def view(self) -> np.ndarray:
        return self._data[: self.size]

    def __setitem__(self, index, value) -> None:
        self._data[index] = value


class _Column:
    """One metadata key over every row: an inverted index and its numbers."""

    def __init__(self, key: str) -> None:
        self.key = key
        self.rows: dict[tuple, list[int]] = {}
        self._arrays: dict[tuple, np.ndarray] = {}
        self.numbers = _Growing(np.float64, np.nan)
        """The number stored under the key per row (NaN for none)."""
        self.present = _Growing(bool, False)
        """Whether the key is in the row's metadata."""

    def append(self, row: int, entry: Mapping) -> None:
        value = entry.get(self.key, _MISSING)
        self.present.append(value is not _MISSING)
        single = value is not _MISSING and not isinstance(value, list | dict | bool)
        number = float(value) if single and isinstance(value, int | float) else np.nan
        self.numbers.append(number)
        if value is _MISSING:
            return
        for element in value if isinstance(value, list) else (value,):
            if isinstance(element, dict | list):
                continue  # nested values are not filtered on
            term = _term(element)
            self.rows.setdefault(term, []).append(row)
            self._arrays.pop(term, None)

    def rows_of(self, term: tuple) -> np.ndarray | None:
        rows = self.rows.get(term)
        if rows is None:
            return None
        array = self._arrays.get(term)
        if array is None or len(array) != len(rows):
            array = self._arrays[term] = np.asarray(rows, dtype=np.int64)
        return array


_MISSING = object()


class PayloadIndex:
    """The metadata of a collection's indexed shapes, kept up to date change by change.

    Rows are appended as shapes arrive or change; a removed or replaced shape's
    row is marked dead, and the whole is compacted when dead rows outnumber the
    live ones. Columns are built for a key the first time a filter names it.
    """

    def __init__(self, cards: Iterable[tuple[int, Mapping]] = ()) -> None:
        self._ids = _Growing(np.int64, -1)
        self._alive = _Growing(bool, False)
        self._row: dict[int, int] = {}
        self._metadata: list[Mapping] = []
        self._columns: dict[str, _Column] = {}
        for shape_id, metadata in cards:
            self.put(shape_id, metadata)

    def __len__(self) -> int:
        return len(self._row)

    def put(self, shape_id: int, metadata: Mapping) -> None:
        """Add a shape, or replace its metadata."""
        self.remove(shape_id)
        row = self._ids.size
        self._ids.append(shape_id)
        self._alive.append(True)
        self._row[shape_id] = row
        self._metadata.append(metadata)
        for column in self._columns.values():
            column.append(row, metadata)

    def remove(self, shape_id: int) -> None:
        """Forget a shape (unknown ids are ignored)."""
        row = self._row.pop(shape_id, None)
        if row is None:
            return
        self._alive[row] = False
        self._metadata[row] = {}
        if self._ids.size > 64 and len(self._row) < self._ids.size // 2:
            self._compact()

    def _compact(self) -> None:
        live = [(i, self._metadata[row]) for i, row in self._row.items()]
        self.__init__(live)

    def matching(self, query: Filter) -> np.ndarray:
        """Ids of the shapes that pass the filter, shape (m,), int64."""
        keep = self._alive.view().copy()
        for condition in query.must:
            keep &= self._mask(condition)
        if query.should:
            keep &= np.logical_or.reduce([self._mask(c) for c in query.should])
        for condition in query.must_not:
            keep &= ~self._mask(condition)
        return self._ids.view()[keep]

    def _mask(self, condition: Condition) -> np.ndarray:
        column = self._column(condition.key)
        if condition.bounds:
            numbers = column.numbers.view()
            mask = np.isfinite(numbers)
            for bound, limit in condition.bounds:
                with np.errstate(invalid="ignore"):
                    mask &= _COMPARE[bound](numbers, limit)
            return mask
        mask = np.zeros(self._ids.size, dtype=bool)
        for value in condition.values:
            rows = column.rows_of(_term(value))
            if rows is not None:
                mask[rows] = True
            if value is None:
                mask |= ~column.present.view()
        return mask

    def _column(self, key: str) -> _Column:
        column = self._columns.get(key)
        if column is None:
            column = _Column(key)
            for row, entry in enumerate(self._metadata):
                column.append(row, entry)
            self._columns[key] = column
        return column


_COMPARE = {
    "gt": np.greater,
    "gte": np.greater_equal,
    "lt": np.less,
    "lte": np.less_equal,
}


def payload_index(cards: Iterable[tuple[int, Mapping]]) -> PayloadIndex:
    """A payload index of ``(shape id, metadata)`` pairs."""
    return PayloadIndex(cards)
