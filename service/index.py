"""In-memory search indexes: exact L1 search over each collection's vectors with faiss.

A collection's vectors are dealt by shape id to slices, one faiss
``IndexIDMap2(IndexFlat(d, METRIC_L1))`` each. One query over a large collection
scans its slices in parallel threads (a pool shared by every collection) and
merges them: a single query's flat scan is bound by one core's memory bandwidth,
and faiss splits work over queries, not over the stored vectors. A batch of
queries scans the slices in turn, faiss spreading the queries over cores.

A large index also keeps 8-bit codes of its vectors
([`QuantizedScan`][service.quantized.QuantizedScan]): a single query without a
filter scans them first, and faiss computes exact distances only for the
candidates their bounds leave, so the answers stay those of the flat scan.

Rebuilt from the ``features`` table at start, updated when a job succeeds or a
shape is deleted. Searches take a shared lock and updates an exclusive one, so
concurrent searches run together and never see a half-applied update.
"""

from __future__ import annotations

import functools
import logging
import os
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass

import faiss
import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from service.db.models import Feature, Shape
from service.filters import Filter, PayloadIndex, payload_index
from service.quantized import QuantizedScan, in_pool, in_turn, warm_up

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class ShapeCard:
    """What a search result shows of a shape (fixed at upload)."""

    name: str
    external_id: str | None
    metadata: dict


TIE_MARGIN = 16
"""Extra neighbours fetched so that ties at the k-th distance are broken by id."""

TIE_GROWTH = 8
"""How many times more neighbours a query fetches again when ties at its k-th distance
fill every one it fetched."""


class ReadWriteLock:
    """Many readers or one writer; a waiting writer goes before readers that come after it.

    Without that preference, searches that overlap without pause would keep a finishing
    job from ever applying its shape to the index. Not reentrant: a reader that asked for
    the lock again while a writer waits would wait for itself.
    """

    def __init__(self) -> None:
        self._condition = threading.Condition()
        self._readers = 0
        self._writing = False
        self._writers_waiting = 0

    @contextmanager
    def reading(self) -> Iterator[None]:
        """Hold the lock shared."""
        with self._condition:
            self._condition.wait_for(lambda: not self._writing and not self._writers_waiting)
            self._readers += 1
        try:
            yield
        finally:
            with self._condition:
                self._readers -= 1
                self._condition.notify_all()

    @contextmanager
    def writing(self) -> Iterator[None]:
        """Hold the lock exclusively."""
        with self._condition:
            self._writers_waiting += 1
            try:
                self._condition.wait_for(lambda: not self._writing and self._readers == 0)
            finally:
                self._writers_waiting -= 1
            self._writing = True
        try:
            yield
        finally:
            with self._condition:
                self._writing = False
                self._condition.notify_all()


class BagIndex:
    """Exact L1 search over the bags of one collection.

    Parameters
    ----------
    dim : int
        Bag length V.
    threads : int
        Threads of one search, each scanning one slice of the vectors; 0: one per core.
    codes_from : int, optional
        Stored values (vectors × length) from which a single unfiltered query first
        scans 8-bit codes of the vectors ([`QuantizedScan`][service.quantized.QuantizedScan])
        and computes exact distances only for the candidates their bounds leave
        (default [`CODES_FROM`][service.index.CODES_FROM]; 0: never).
    """

    def __init__(self, dim: int, threads: int = 0, codes_from: int | None = None) -> None:
        self.dim = dim
        self.threads = threads
        self.codes_from = CODES_FROM if codes_from is None else codes_from
        self._codes: QuantizedScan | None = None
        count = threads or os.cpu_count() or 1
        self._slices = [
            faiss.IndexIDMap2(faiss.IndexFlat(dim, faiss.METRIC_L1)) for _ in range(count)
        ]
        self._cards: dict[int, ShapeCard] = {}
        self._payload: PayloadIndex | None = None
        """The cards' metadata for filters: built by the first filter, then kept up to date."""
        self._lock = ReadWriteLock()
        self._payload_lock = threading.Lock()

    def __len__(self) -> int:
        return sum(int(part.ntotal) for part in self._slices)

    def _dealt(self, ids: np.ndarray) -> Iterator[tuple[faiss.Index, np.ndarray]]:
        """Each slice holding some of ``ids``, with the mask of those ids."""
        slots = ids % len(self._slices)
        for slot, part in enumerate(self._slices):
            mask = slots == slot
            if mask.any():
                yield part, mask

    def add(
        self,
        ids: Sequence[int] | np.ndarray,
        bags: np.ndarray,
        cards: Sequence[ShapeCard],
        code: bool = True,
    ) -> None:
        """Insert or replace bags, shape (n, V), and their cards under their shape ids.

        ``code=False`` leaves the codes to a later [`code`][service.index.BagIndex.code]
        (a bulk load codes once at its end, not at each doubling); codes held meanwhile
        are dropped.

        Raises
        ------
        ValueError
            When an id is given twice (the flat slices would keep both, the codes one).
        """
        ids = np.asarray(ids, dtype=np.int64)
        if len(np.unique(ids)) != len(ids):
            raise ValueError("the ids of one add must be unique")
        bags = np.ascontiguousarray(bags, dtype=np.float32).reshape(len(ids), self.dim)
        if code and self._wants_codes(len(self) + len(ids)):
            warm_up()  # compiled (once per process) before searches have to wait for it
        with self._lock.writing():
            for part, mask in self._dealt(ids):
                part.remove_ids(ids[mask])
                part.add_with_ids(np.ascontiguousarray(bags[mask]), ids[mask])
            self._cards.update(zip(ids.tolist(), cards, strict=True))
            if code:
                self._code(ids, bags)
            else:
                self._codes = None
            if self._payload is not None:
                for shape_id, card in zip(ids.tolist(), cards, strict=True):
                    self._payload.put(shape_id, card.metadata)

    def remove(self, ids: Sequence[int] | np.ndarray) -> None:
        """Drop bags by shape id (unknown ids are ignored)."""
        ids = np.asarray(ids, dtype=np.int64)
        with self._lock.writing():
            for part, mask in self._dealt(ids):
                part.remove_ids(ids[mask])
            if self._codes is not None:
                self._codes.remove(ids)
            for shape_id in ids.tolist():
                self._cards.pop(shape_id, None)
                if self._payload is not None:
                    self._payload.remove(shape_id)

    def code(self) -> None:
        """Make the codes if the index is large enough and holds none (after bulk adds)."""
        if self._wants_codes(len(self)):
            warm_up()
        with self._lock.writing():
            if self._codes is None:
                self._code(np.empty(0, np.int64), np.empty((0, self.dim), np.float32))

    def _wants_codes(self, count: int) -> bool:
        """Whether an index of ``count`` vectors keeps codes."""
        return 0 < self.codes_from <= count * self.dim

    def _code(self, ids: np.ndarray, bags: np.ndarray) -> None:
        """Keep the codes up to date with added bags (under the write lock).

        The codes are made once the index holds ``codes_from`` values and fitted again
        each time it has doubled since the last fit. Should coding fail (memory), the
        index drops its codes and searches scan the vectors: slower, never wrong.
        """
        try:
            if self._codes is None:
                if self._wants_codes(len(self)):
                    self._codes = QuantizedScan(self.dim, self._everything())
            elif len(self) >= 2 * self._codes.fitted_size:
                self._codes.refit(self._everything())
            else:
                self._codes.put(ids, bags)
        except Exception:
            logger.exception("8-bit codes of a %d-vector index dropped", len(self))
            self._codes = None

    def _everything(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Every stored bag by slice: (ids, shape (n,); bags, shape (n, V)).

        The bags are views of faiss's storage, valid while the index does not change
        (under the write lock).
        """
        parts = []
        for part in self._slices:
            flat = faiss.downcast_index(part.index)
            count = int(flat.ntotal)
            bags = faiss.rev_swig_ptr(flat.get_xb(), count * self.dim).reshape(count, self.dim)
            parts.append((faiss.vector_to_array(part.id_map), bags))
        return parts

    def set_card(self, shape_id: int, card: ShapeCard) -> None:
        """Replace the card of a shape in the index (unknown ids are ignored)."""
        with self._lock.writing():
            if shape_id in self._cards:
                self._cards[shape_id] = card
                if self._payload is not None:
                    self._payload.put(shape_id, card.metadata)

    def matching(self, query: Filter) -> np.ndarray:
        """Ids of the shapes whose metadata passes a filter, shape (m,), int64."""
        # readers exclude changes; the payload's own lock orders filters building columns
        with self._lock.reading(), self._payload_lock:
            if self._payload is None:  # built once, by the first filtered search
                items = [(shape_id, card.metadata) for shape_id, card in self._cards.items()]
                self._payload = payload_index(items)
            return self._payload.matching(query)

    def cards(self, ids: Sequence[int]) -> list[ShapeCard | None]:
        """The cards of shapes by id (None for shapes not in the index)."""
        with self._lock.reading():
            return [self._cards.get(int(i)) for i in ids]

    def vector(self, shape_id: int) -> np.ndarray | None:
        """The stored bag of a shape, shape (V,), or None."""
        with self._lock.reading():
            try:
                return self._slices[int(shape_id) % len(self._slices)].reconstruct(int(shape_id))
            except RuntimeError:
                return None

    def search_many(
        self, bags: np.ndarray, k: int, allowed: np.ndarray | None = None
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """The k nearest bags of each query, ties broken by id.

        Parameters
        ----------
        bags : np.ndarray, shape (n, V)
            Query bags.
        k : int
            Results per query.
        allowed : np.ndarray of int64, optional
            Restrict every query to these shape ids.

        Returns
        -------
        list of (ids, distances)
            Per query: int64 ids and float32 distances, shape (m,) each.
        """
        queries = np.ascontiguousarray(bags, dtype=np.float32).reshape(-1, self.dim)
        if self.threads:  # OpenMP thread counts belong to the calling (request) thread
            faiss.omp_set_num_threads(self.threads)
        with self._lock.reading():
            wanted = min(k + TIE_MARGIN, len(self))
            if wanted == 0:
                return [(np.empty(0, np.int64), np.empty(0, np.float32))] * len(queries)
            distances, ids = self._scan(queries, wanted, allowed)
            rows = [
                self._past_ties(query, row_distances, row_ids, k, wanted, allowed)
                for query, row_distances, row_ids in zip(queries, distances, ids, strict=True)
            ]
        ranked = []
        for row_distances, row_ids in rows:
            keep = row_ids >= 0
            row_ids, row_distances = row_ids[keep], row_distances[keep]
            order = np.lexsort((row_ids, row_distances))[:k]
            ranked.append((row_ids[order], row_distances[order]))
        return ranked

    def _scan(
        self, queries: np.ndarray, wanted: int, allowed: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The ``wanted`` nearest (allowed) vectors of each query, shape (n, wanted) each."""
        if len(queries) == 1 and allowed is None and self._codes is not None:
            count = len(self._slices)
            run = in_turn if count == 1 else in_pool(_slice_pool())
            candidates = self._codes.candidates(queries[0], wanted, run, count)
            # a query the codes bound poorly (far off their grid) is scanned as before
            if len(candidates) <= max(wanted, len(self) // CANDIDATE_SHARE):
                return self._exact(queries[0], candidates)
        # the selector and its bitmap must outlive the search (SWIG keeps no reference)
        selector, bits = None, None
        if allowed is not None:
            selector, bits = _selector(np.asarray(allowed, dtype=np.int64))

        def scan(part: faiss.Index) -> tuple[np.ndarray, np.ndarray]:
            params = None
            if selector is not None:  # one object per slice: IndexIDMap2 writes into it
                params = faiss.SearchParameters()
                params.sel = selector
            return part.search(queries, wanted, params=params)

        parallel = len(queries) == 1 and len(self) * self.dim >= PARALLEL_SCAN_VALUES
        run = in_pool(_slice_pool()) if parallel and len(self._slices) > 1 else in_turn
        found = _nearest(
            iter(run([functools.partial(scan, part) for part in self._slices])), wanted
        )
        del bits
        return found

    def _past_ties(
        self,
        query: np.ndarray,
        distances: np.ndarray,
        ids: np.ndarray,
        k: int,
        wanted: int,
        allowed: np.ndarray | None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """A query's row, scanned again with more neighbours while vectors tied at its k-th
        distance may lie past its end (the flat scan keeps ``wanted`` of any ties, not the
        lowest ids); shapes (m,) each."""
        while wanted < len(self) and _cut_in_a_tie(distances, ids, k, wanted):
            wanted = min(wanted * TIE_GROWTH, len(self))
            distances, ids = (row[0] for row in self._scan(query[None], wanted, allowed))
        return distances, ids

    def _exact(self, query: np.ndarray, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Exact distances of a query to the stored bags of ``ids``, shape (1, m) each.

        faiss computes them as its flat scan does (the same L1 kernel), from the bags
        looked up by id.
        """
        distances, found = [np.empty(0, np.float32)], [np.empty(0, np.int64)]
        for part, mask in self._dealt(ids):
            bags = part.reconstruct_batch(ids[mask])
            distances.append(faiss.pairwise_distances(query[None], bags, faiss.METRIC_L1)[0])
            found.append(ids[mask])
        distances, found = np.concatenate(distances), np.concatenate(found)
        # as the flat scan, whose heap starts at float32's largest value: no distance of it,
        # nor an inf or NaN one
        kept = distances < np.finfo(np.float32).max
        return distances[kept][None], found[kept][None]

    def search(
        self, bag: np.ndarray, k: int, allowed: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The k nearest bags by L1 distance, ties broken by id.

        Parameters
        ----------
        bag : np.ndarray, shape (V,)
            Query bag.
        k : int
            Number of results.
        allowed : np.ndarray of int64, optional
            Restrict the search to these shape ids.

        Returns
        -------
        ids : np.ndarray of int64, shape (m,)
        distances : np.ndarray of float32, shape (m,)
            m = min(k, number of candidates).
        """
        return self.search_many(np.asarray(bag)[None, :], k, allowed)[0]


PARALLEL_SCAN_VALUES = 2**23
"""Stored values (vectors × length) from which one query scans the slices in parallel:
below, handing them to threads costs more than it saves."""

CODES_FROM = 2**23
"""Stored values from which a single query scans the 8-bit codes first (see
[`BagIndex`][service.index.BagIndex])."""

CANDIDATE_SHARE = 8
"""A query whose codes leave more than one vector in this many as candidates scans the
vectors instead."""


@functools.cache
def _slice_pool() -> ThreadPoolExecutor:
    """The threads that scan slices, shared by every index."""
    return ThreadPoolExecutor(os.cpu_count() or 1, thread_name_prefix="slice-scan")


def _cut_in_a_tie(distances: np.ndarray, ids: np.ndarray, k: int, wanted: int) -> bool:
    """Whether a row of ``wanted`` neighbours ends at its k-th distance, so that more vectors
    at that distance may have been left out (rows of shape (m,), in any order)."""
    if len(ids) != wanted or len(ids) < k or (ids < 0).any():
        return False
    return bool(distances.max() <= np.partition(distances, k - 1)[k - 1])


def _nearest(
    found: Iterator[tuple[np.ndarray, np.ndarray]], wanted: int
) -> tuple[np.ndarray, np.ndarray]:
    """The ``wanted`` smallest (distance, id) per row of the slices' results, merged in turn.

    Parameters
    ----------
    found : iterator of (distances, ids)
        Per slice, shape (n, wanted) each; ids -1 (distance +max) pad a short slice.

    Returns
    -------
    distances, ids : np.ndarray, shape (n, wanted)
    """
    distances, ids = next(found)
    for more_distances, more_ids in found:
        distances = np.hstack([distances, more_distances])
        ids = np.hstack([ids, more_ids])
        order = np.lexsort((ids, distances), axis=1)[:, :wanted]
        distances = np.take_along_axis(distances, order, axis=1)
        ids = np.take_along_axis(ids, order, axis=1)
    return distances, ids


BITMAP_IDS = 2**24
"""Largest id for which a filter is a bitmap (2 MiB, from a 16 MiB mask) rather than a hash set."""


def _selector(allowed: np.ndarray):
    """A faiss id selector and the buffer it reads (keep it alive during the search).

    ``IDSelectorBitmap`` takes the bitmap's length in bytes and treats ids past it
    as not members.
    """
    top = int(allowed.max()) + 1 if len(allowed) else 1
    if top > BITMAP_IDS or (allowed < 0).any():
        return faiss.IDSelectorBatch(allowed), None
    mask = np.zeros(top, dtype=bool)
    mask[allowed] = True
    bits = np.packbits(mask, bitorder="little")
    return faiss.IDSelectorBitmap(len(bits), faiss.swig_ptr(bits)), bits


class IndexRegistry:
    """The bag index of every collection, by collection id.

    Parameters
    ----------
    threads : int
        Threads of one search (see :class:`BagIndex`).
    codes_from : int, optional
        Stored values from which an index keeps 8-bit codes (see :class:`BagIndex`).
    """

    def __init__(self, threads: int = 0, codes_from: int | None = None) -> None:
        self.threads = threads
        self.codes_from = codes_from
        self.changes = threading.RLock()
        """Held across "commit a change of indexed shapes + apply it to the index", so a
        delete and a finishing job cannot interleave (a deleted shape left in the index)."""
        self._indexes: dict[int, BagIndex] = {}
        self._lock = threading.Lock()
        self.loaded = False
        self._applied_here: set[int] = set()

    def applied_here(self, change_id: int) -> None:
        """Note that a logged change was applied to these indexes by the replica that made it."""
        with self._lock:
            self._applied_here.add(change_id)

    def take_applied_here(self, change_id: int) -> bool:
        """Whether a logged change was applied here already (forgotten once asked)."""
        with self._lock:
            if change_id in self._applied_here:
                self._applied_here.discard(change_id)
                return True
            return False

    def load(self, session: Session, batch: int = 10_000) -> int:
        """Rebuild every index from the database; returns the number of bags."""
        with self._lock:
            self._indexes.clear()
        total = 0
        rows = session.execute(
            select(
                Feature.collection_id,
                Feature.shape_id,
                Feature.dim,
                Feature.bag,
                Shape.name,
                Shape.external_id,
                Shape.metadata_,
            ).join(Shape, Shape.id == Feature.shape_id)
        ).yield_per(batch)
        pending: dict[int, tuple[list[int], list[bytes], list[ShapeCard], int]] = {}
        for collection_id, shape_id, dim, bag, name, external_id, metadata in rows:
            ids, bags, cards, _ = pending.setdefault(collection_id, ([], [], [], dim))
            ids.append(shape_id)
            bags.append(bag)
            cards.append(ShapeCard(name, external_id, metadata or {}))
            if len(ids) >= batch:
                total += self._flush(collection_id, pending.pop(collection_id))
        for collection_id, chunk in pending.items():
            total += self._flush(collection_id, chunk)
        with self._lock:
            loaded = list(self._indexes.values())
        for index in loaded:
            index.code()
        self.loaded = True
        logger.info("loaded %d bags into %d indexes", total, len(self._indexes))
        return total

    def _flush(self, collection_id: int, chunk: tuple) -> int:
        ids, bags, cards, dim = chunk
        matrix = np.frombuffer(b"".join(bags), dtype=np.float32).reshape(len(ids), dim)
        self.get(collection_id, dim).add(ids, matrix, cards, code=False)
        return len(ids)

    def reload(self, session: Session, collection_id: int) -> None:
        """Rebuild one collection's index from the database and swap it in at once.

        Searches keep using the old index until the new one is complete.
        """
        rows = session.execute(
            select(Feature.shape_id, Feature.dim, Feature.bag, Shape.name, Shape.external_id,
                   Shape.metadata_)
            .join(Shape, Shape.id == Feature.shape_id)
            .where(Feature.collection_id == collection_id)
        ).all()  # fmt: skip
        if not rows:
            self.drop(collection_id)
            return
        dim = rows[0][1]
        fresh = BagIndex(dim, self.threads, self.codes_from)
        bags = np.frombuffer(b"".join(row[2] for row in rows), dtype=np.float32).reshape(-1, dim)
        cards = [
            ShapeCard(name, external_id, metadata or {}) for *_, name, external_id, metadata in rows
        ]
        fresh.add([row[0] for row in rows], bags, cards, code=False)
        fresh.code()
        with self._lock:
            self._indexes[collection_id] = fresh

    def get(self, collection_id: int, dim: int | None = None) -> BagIndex | None:
        """The index of a collection; created when ``dim`` is given and it is missing."""
        with self._lock:
            index = self._indexes.get(collection_id)
            if index is None and dim is not None:
                index = self._indexes[collection_id] = BagIndex(dim, self.threads, self.codes_from)
            return index

    def fits(self, collection_id: int, dim: int) -> bool:
        """Whether a vector of length ``dim`` can join the collection's index (or it has none)."""
        index = self.get(collection_id)
        return index is None or index.dim == dim

    def add(self, collection_id: int, shape_id: int, bag: np.ndarray, card: ShapeCard) -> None:
        """Insert one shape's bag and card."""
        self.get(collection_id, int(bag.shape[0])).add([shape_id], bag[None, :], [card])

    def set_card(self, collection_id: int, shape_id: int, card: ShapeCard) -> None:
        """Show a shape's new name, external id or metadata in search results."""
        index = self.get(collection_id)
        if index is not None:
            index.set_card(shape_id, card)

    def remove(self, collection_id: int, shape_ids: Sequence[int]) -> None:
        """Drop shapes from a collection's index."""
        index = self.get(collection_id)
        if index is not None:
            index.remove(shape_ids)

    def drop(self, collection_id: int) -> None:
        """Forget a collection's index."""
        with self._lock:
            self._indexes.pop(collection_id, None)

    def sizes(self) -> dict[int, int]:
        """Bags per collection id."""
        with self._lock:
            return {cid: len(index) for cid, index in self._indexes.items()}
