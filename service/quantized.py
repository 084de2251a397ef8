"""8-bit codes of a collection's vectors, whose scan bounds every exact L1 distance.

A flat L1 scan of float32 vectors is bound by memory: a 440-value vector is
1,760 bytes a shape. The codes hold each value in one byte, on a grid with one
offset and step per group of [`GROUP`][service.quantized.GROUP] consecutive
values, and each vector's quantization residual r = Σ_d |x_d − x̂_d|. A query
is clipped to the grid's range and coded on a grid
[`QUERY_FINE`][service.quantized.QUERY_FINE] times finer (residual r_q, that much
smaller than a vector's; the clipped part adds the same exact amount to every
distance, since no x̂ lies outside the range), and the scan gives, for every stored
vector,

    S = Σ_d |q̂_d − x̂_d|  =  L1(q̂, x̂),

so by the triangle inequality the exact distance lies in [S − r − r_q, S + r + r_q].
Whichever vectors' lower bound does not exceed the k-th smallest upper bound
hold the k nearest: only those need their exact distance.

The scan reads the stored bytes only: with a stored value x̂ = low + s·a (a byte a)
and the query's q̂ = low + s·Q/F on the fine grid (F = QUERY_FINE, Q an integer),
|q̂ − x̂| = (s/F)·|F·a − Q|, an integer difference that the compiled loop takes in
16-bit lanes (a group's sum, at most GROUP·255·F, fits them), so the scan needs one
multiply by its step a group.

The grid clips each group at the 0.1 and 99.9 percentiles of (a sample of) the
finite values it was fitted on: a clipped value only widens its own vector's
residual, so the bounds hold for any vector, fitted on or added later, and a
vector with a non-finite value gets an infinite residual. The index fits the
grid again when it has doubled since the last fit.

The scan holds the codes of each block of [`BLOCK`][service.quantized.BLOCK]
vectors dimension by dimension, so the compiled kernel (numba) runs over
contiguous bytes, and splits the blocks over threads.
"""

from __future__ import annotations

import functools
import itertools
import logging
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, wait
from typing import TypeVar

import numba
import numpy as np

logger = logging.getLogger(__name__)

T = TypeVar("T")

GROUP = 8
"""Consecutive values that share one offset and step (8 sums of a byte fit 16 bits)."""

BLOCK = 1024
"""Vectors per block of codes, stored dimension by dimension."""

CLIP_PERCENT = 0.1
"""Percent of each group's values, at either end, the grid clips when fitted."""

FIT_SAMPLE = 65_536
"""Most vectors the grid is fitted on (evenly spaced among all)."""

PUT_CHUNK = BLOCK
"""Vectors coded at a time."""

QUERY_FINE = 16
"""How many times finer than the stored vectors' grid a query is coded (a power of 2, so
that the fine step is exact; at most 32, so that a group's sum of fine differences,
GROUP · 255 · QUERY_FINE, fits 16 bits)."""

RELATIVE_SLACK = 1e-4
"""Relative widening of the k-th upper bound that covers float32 rounding: of the scan's
sums (one term a group, 55 at d = 440) and of faiss's exact distances (at most d · 2⁻²⁴
relative, 2.6e-5 at d = 440), so it holds for vectors up to a few thousand values."""

MIN_STEP = 2.0**-100
"""Smallest step of the grid: a normal float32 far from the subnormals, so that the scan's
products keep float32's relative precision (a finer range is coded more coarsely, its
residuals wider)."""

ABSOLUTE_SLACK = 2.0**-149
"""Widening of the k-th upper bound per value for faiss's sums of subnormal float32 terms,
whose rounding is absolute (half the least subnormal each), not relative."""


class QuantizedScan:
    """The codes of a set of vectors by id, and the candidates a query's bounds leave.

    Parameters
    ----------
    dim : int
        Vector length d.
    parts : sequence of (ids, vectors)
        The vectors the grid is fitted on, stored under their ids: int64 ids, shape
        (n_i,), unique over all parts, and float32 vectors, shape (n_i, d).
    """

    def __init__(self, dim: int, parts: Sequence[tuple[np.ndarray, np.ndarray]]) -> None:
        self.dim = dim
        self._groups = -(-dim // GROUP)
        warm_up()
        self.refit(parts)

    def __len__(self) -> int:
        return len(self._slot_of)

    @property
    def fitted_size(self) -> int:
        """Vectors held when the grid was last fitted."""
        return self._fitted

    def refit(self, parts: Sequence[tuple[np.ndarray, np.ndarray]]) -> None:
        """Fit the grid on these vectors and code them; they replace every vector held.

        Parameters
        ----------
        parts : sequence of (ids, vectors)
            As at construction. The new codes are swapped in only once complete, so an
            error part-way leaves the previous ones as they were.
        """
        total = sum(len(ids) for ids, _ in parts)
        low, step = self._grid(parts, total)
        capacity = -(-(total + total // 4) // BLOCK) * BLOCK or BLOCK  # room to grow
        codes = np.zeros((capacity // BLOCK, self._groups * GROUP, BLOCK), dtype=np.uint8)
        residual = np.full(capacity, np.inf, dtype=np.float32)
        slot_ids = np.full(capacity, -1, dtype=np.int64)
        end = 0
        for ids, vectors in parts:
            for start in range(0, len(ids), PUT_CHUNK):
                chunk = slice(start, start + PUT_CHUNK)
                coded, rounded = _quantize(vectors[chunk], low, step, self._groups * GROUP)
                _write_run(codes, end, coded)
                residual[end : end + len(coded)] = rounded
                slot_ids[end : end + len(coded)] = ids[chunk]
                end += len(coded)
        self._low, self._step = low, step
        self._fine_step = (step[::GROUP] / QUERY_FINE).astype(np.float32)
        self._codes, self._residual, self._ids = codes, residual, slot_ids
        self._slot_of = dict(zip(slot_ids[:end].tolist(), range(end), strict=True))
        self._free: list[int] = []
        self._end = end
        self._fitted = total

    def _grid(
        self, parts: Sequence[tuple[np.ndarray, np.ndarray]], total: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """Offset and step per value, shape (groups·GROUP,) each, from a sample of the finite
        values of each group (at most FIT_SAMPLE vectors: a bounded memory)."""
        every = max(1, -(-total // FIT_SAMPLE))
        sample = [np.asarray(vectors[::every], np.float32) for _, vectors in parts]
        sample = np.concatenate(sample or [np.zeros((0, self.dim), np.float32)])
        low, high = np.zeros(self._groups), np.zeros(self._groups)
        for group in range(self._groups):
            values = sample[:, group * GROUP : (group + 1) * GROUP].ravel()
            values = values[np.isfinite(values)]
            if values.size:
                low[group], high[group] = np.percentile(values, [CLIP_PERCENT, 100 - CLIP_PERCENT])
        step = (high - low) / 255
        # a constant group still needs a positive step; its values are all at `low`
        step = np.where(step > 0, step, np.maximum(np.abs(low), 1.0) * 1e-6)
        step = np.maximum(step, MIN_STEP)
        return np.repeat(low, GROUP), np.repeat(step, GROUP)

    def put(self, ids: Sequence[int] | np.ndarray, vectors: np.ndarray) -> None:
        """Insert or replace vectors under their ids.

        Parameters
        ----------
        ids : sequence of int, shape (n,)
            Unique ids.
        vectors : np.ndarray, shape (n, d)
        """
        ids = np.asarray(ids, dtype=np.int64)
        if not len(ids):
            return
        coded, rounded = _quantize(vectors, self._low, self._step, self._groups * GROUP)
        slots = np.array([self._slot(int(i)) for i in ids], dtype=np.int64)
        self._codes[slots // BLOCK, :, slots % BLOCK] = coded
        self._residual[slots] = rounded
        self._ids[slots] = ids  # last: a slot without its id is never a candidate

    def _slot(self, shape_id: int) -> int:
        slot = self._slot_of.get(shape_id)
        if slot is not None:
            return slot
        if self._free:
            slot = self._free.pop()
        else:
            if self._end == len(self._ids):
                self._grow()
            slot = self._end
            self._end += 1
        self._slot_of[shape_id] = slot
        return slot

    def _grow(self) -> None:
        """Half as many blocks again (the copy briefly holds both)."""
        blocks = len(self._codes) + max(1, len(self._codes) // 2)
        codes = np.zeros((blocks, *self._codes.shape[1:]), dtype=np.uint8)
        codes[: len(self._codes)] = self._codes
        residual = np.full(blocks * BLOCK, np.inf, dtype=np.float32)
        residual[: len(self._residual)] = self._residual
        slot_ids = np.full(blocks * BLOCK, -1, dtype=np.int64)
        slot_ids[: len(self._ids)] = self._ids
        self._codes, self._residual, self._ids = codes, residual, slot_ids

    def remove(self, ids: Sequence[int] | np.ndarray) -> None:
        """Drop vectors by id (unknown ids are ignored)."""
        for shape_id in np.asarray(ids, dtype=np.int64).tolist():
            slot = self._slot_of.pop(shape_id, None)
            if slot is not None:
                self._ids[slot] = -1
                self._residual[slot] = np.inf
                self._free.append(slot)

    def bounds(
        self, query: np.ndarray, run: Callable[..., list] | None = None, parts: int = 1
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Bounds on the exact L1 distance of a query to every stored vector.

        Parameters
        ----------
        query : np.ndarray, shape (d,)
            The query vector.
        run : callable, optional
            ``run(tasks)`` calls each task (a no-argument callable) and returns when all
            have ended, in threads or in turn ([`in_pool`][service.quantized.in_pool],
            [`in_turn`][service.quantized.in_turn], the default).
        parts : int
            Tasks the scan is split into.

        Returns
        -------
        ids : np.ndarray of int64, shape (n,)
        lower, upper : np.ndarray of float32, shape (n,)
            lower ≤ L1(query, vector) ≤ upper, before the float32 rounding that
            [`RELATIVE_SLACK`][service.quantized.RELATIVE_SLACK] covers.
        """
        scanned, offset, residual, _ = self._scan(query, run or in_turn, parts, 1)
        with np.errstate(over="ignore"):  # past float32's range: inf, as it should be
            scanned += offset
            slack = self._residual + residual  # inf for empty slots and non-finite vectors
            held = self._ids >= 0
            return self._ids[held], (scanned - slack)[held], (scanned + slack)[held]

    def _scan(
        self, query: np.ndarray, run: Callable[..., list], parts: int, wanted: int
    ) -> tuple[np.ndarray, float, np.float32, np.ndarray]:
        """The scan of every slot.

        Returns
        -------
        scanned : np.ndarray of float32, shape (slots,)
            S − offset per slot, ≥ 0 (inf where the sum passes float32's range).
        offset : float
            The part of S common to every slot: how far the query lies outside the grid.
        residual : np.float32
            The query's residual r_q.
        smallest : np.ndarray of float64, shape (tasks·wanted,)
            The ``wanted`` smallest finite S − offset + r of each task's slots (inf where a
            task has fewer): the wanted-th smallest of them all plus offset + r_q bounds
            the wanted-th smallest distance.
        """
        fine, offset, residual = _quantize_query(query, self._low, self._step, self._groups * GROUP)
        scanned = np.zeros(len(self._residual), dtype=np.float32)
        used = -(-self._end // BLOCK)  # past the last used slot, the slack is inf
        cuts = np.linspace(0, used, min(parts, used) + 1).astype(int)
        smallest = np.full((max(len(cuts) - 1, 1), wanted), np.inf)
        tasks = [
            functools.partial(
                _scan_blocks,
                self._codes,
                fine,
                self._fine_step,
                self._residual,
                first,
                last,
                scanned,
                smallest[task],
            )
            for task, (first, last) in enumerate(itertools.pairwise(cuts.tolist()))
        ]
        run(tasks)
        return scanned, offset, residual, smallest.ravel()

    def candidates(
        self, query: np.ndarray, wanted: int, run: Callable[..., list] | None = None, parts: int = 1
    ) -> np.ndarray:
        """Ids of the stored vectors that may be among the ``wanted`` nearest of a query.

        Parameters
        ----------
        query : np.ndarray, shape (d,)
            The query vector.
        wanted : int
            How many nearest vectors the candidates must hold: every one of them, and
            every vector tied with the last.
        run, parts
            As for [`bounds`][service.quantized.QuantizedScan.bounds].

        Returns
        -------
        np.ndarray of int64, shape (m,)
            m ≥ min(wanted, len(self)), ids in no particular order.
        """
        wanted = min(wanted, len(self))
        if wanted == 0:
            return np.empty(0, dtype=np.int64)
        scanned, offset, residual, smallest = self._scan(query, run or in_turn, parts, wanted)
        upper = np.partition(smallest, wanted - 1)[wanted - 1] + offset + residual
        # the wanted-th distance is at most `upper`: so is the lower bound of each of the
        # wanted nearest, widened for the rounding of the scan and of the exact distances
        limit = upper * (1 + RELATIVE_SLACK) + self.dim * ABSOLUTE_SLACK - offset + residual
        with np.errstate(invalid="ignore", over="ignore"):  # past float32's range
            chosen = (scanned - self._residual <= limit) | ~np.isfinite(scanned)
        # a sum past float32's range (inf) bounds nothing: its vector is chosen
        chosen = self._ids[chosen]
        return chosen[chosen >= 0]


def _quantize(
    vectors: np.ndarray, low: np.ndarray, step: np.ndarray, length: int
) -> tuple[np.ndarray, np.ndarray]:
    """Codes and residuals of vectors on a grid.

    Parameters
    ----------
    vectors : np.ndarray, shape (n, d)
    low, step : np.ndarray, shape (length,)
        The grid; values past ``d`` (the padding to whole groups) are 0 in every vector
        and query alike, so they add to no distance and to no residual.
    length : int
        Padded length, groups·GROUP.

    Returns
    -------
    codes : np.ndarray of uint8, shape (n, length)
    residual : np.ndarray of float32, shape (n,)
        Σ_d |x_d − x̂_d|, rounded up to float32; inf for a vector with a non-finite value
        (its bounds then leave it to the exact distance, as the flat scan would).
    """
    vectors = np.asarray(vectors, dtype=np.float64).reshape(len(vectors), -1)
    dim = vectors.shape[1]
    padded = np.zeros((len(vectors), length))
    padded[:, :dim] = np.nan_to_num(vectors, nan=0.0, posinf=0.0, neginf=0.0)
    codes = np.clip(np.rint((padded - low) / step), 0, 255)
    residual = np.abs(padded - (low + step * codes))[:, :dim].sum(axis=1)
    residual[~np.isfinite(vectors).all(axis=1)] = np.inf
    # rounded up, so that the float32 residual never understates the float64 one
    with np.errstate(over="ignore"):  # past float32's range it is inf, as it should be
        rounded = np.nextafter(residual.astype(np.float32), np.float32(np.inf))
    return codes.astype(np.uint8), rounded


def _quantize_query(
    query: np.ndarray, low: np.ndarray, step: np.ndarray, length: int
) -> tuple[np.ndarray, float, np.float32]:
    """A query's code on the grid QUERY_FINE times finer than the stored vectors'.

    Parameters
    ----------
    query : np.ndarray, shape (d,)
    low, step : np.ndarray, shape (length,)
        The stored vectors' grid (see :func:`_quantize`).
    length : int
        Padded length, groups·GROUP.

    Returns
    -------
    fine : np.ndarray of uint16, shape (length,)
        The fine code Q of each value, 0 ≤ Q ≤ 255·QUERY_FINE, at low + step·Q/QUERY_FINE;
        a padded value takes the stored vectors' code of 0, so it adds nothing to S.
    offset : float
        The part of S that is the same for every vector: how far the query lies outside
        the grid (exact, since no x̂ does).
    residual : np.float32
        Σ_d |q_d − q̂_d|, rounded up; inf for a query with a non-finite value.
    """
    query = np.asarray(query, dtype=np.float64).reshape(-1)
    padded = np.zeros(length)
    padded[: len(query)] = np.nan_to_num(query, nan=0.0, posinf=0.0, neginf=0.0)
    # every stored x̂ lies in [low, top]: past them, |q − x̂| = |q − clipped| + |clipped − x̂|
    clipped = np.clip(padded, low, low + 255 * step)
    offset = float(np.abs(padded - clipped)[: len(query)].sum())
    codes = np.clip(np.rint((clipped - low) / step * QUERY_FINE), 0, 255 * QUERY_FINE)
    padding = np.clip(np.rint((0.0 - low[len(query) :]) / step[len(query) :]), 0, 255)
    codes[len(query) :] = padding * QUERY_FINE
    residual = np.abs(clipped - (low + step * codes / QUERY_FINE))[: len(query)].sum()
    if not (np.isfinite(query).all() and offset < float(np.finfo(np.float32).max)):
        offset, residual = 0.0, np.inf  # bounds that leave every vector to the exact scan
    with np.errstate(over="ignore"):
        rounded = np.nextafter(np.float32(residual), np.float32(np.inf))
    return codes.astype(np.uint16), offset, rounded


def _write_run(codes: np.ndarray, start: int, rows: np.ndarray) -> None:
    """Write the codes of consecutive slots start, start + 1, … (rows: shape (m, length))."""
    slot, done = start, 0
    while done < len(rows):
        block, offset = divmod(slot, BLOCK)
        count = min(BLOCK - offset, len(rows) - done)
        codes[block, :, offset : offset + count] = rows[done : done + count].T
        slot, done = slot + count, done + count


def in_turn(tasks: Sequence[Callable[[], T]]) -> list[T]:
    """Run tasks one after the other in this thread; their results in order."""
    return [task() for task in tasks]


def in_pool(pool: Executor) -> Callable[[Sequence[Callable[[], T]]], list[T]]:
    """Run tasks in a thread pool and in this thread; their results in order.

    The first task runs here (the scan kernel frees the GIL, as faiss does): one
    hand-off fewer, and a busy pool still leaves the caller a thread of its own. Every
    task has ended when it returns or raises, so the caller's lock covers them all.
    """

    def run(tasks: Sequence[Callable[[], T]]) -> list[T]:
        futures = [pool.submit(task) for task in tasks[1:]]
        try:
            first = [tasks[0]()] if tasks else []
        finally:
            wait(futures)
        return first + [future.result() for future in futures]

    return run


@numba.njit(nogil=True, cache=True)
def _scan_blocks(
    codes, fine, step, residual, first, last, out, smallest
):  # pragma: no cover - compiled
    """S − offset of every vector of blocks [first, last), and the smallest of S − offset + r.

    Parameters
    ----------
    codes : np.ndarray of uint8, shape (blocks, groups·GROUP, BLOCK)
    fine : np.ndarray of uint16, shape (groups·GROUP,)
        The query's fine code Q.
    step : np.ndarray of float32, shape (groups,)
        The fine grid's step of each group (the stored grid's over QUERY_FINE).
    residual : np.ndarray of float32, shape (blocks·BLOCK,)
        Each slot's r (inf for an empty slot).
    first, last : int
    out : np.ndarray of float32, shape (blocks·BLOCK,)
        Where S − offset is written.
    smallest : np.ndarray of float64, shape (wanted,)
        A max-heap, filled with inf, left holding the wanted smallest finite S − offset + r.
    """
    _, length, block = codes.shape
    sums = np.zeros(block, np.uint16)
    total = np.zeros(block, np.float32)
    scale = np.uint16(QUERY_FINE)
    for b in range(first, last):
        total[:] = 0
        for j in range(length):
            q = fine[j]
            column = codes[b, j]
            for i in range(block):
                # 16-bit arithmetic throughout (each result cast back), so that the loop
                # runs in 16-bit lanes; GROUP · 255 · QUERY_FINE fits them
                x = np.uint16(np.uint16(column[i]) * scale)
                sums[i] = np.uint16(sums[i] + np.uint16(max(x, q) - min(x, q)))
            if j % GROUP == GROUP - 1:
                s = step[j // GROUP]
                for i in range(block):
                    total[i] += s * np.float32(sums[i])
                    sums[i] = 0
        start = b * block
        out[start : start + block] = total
        for i in range(block):
            upper = np.float64(total[i]) + residual[start + i]
            if upper < smallest[0]:  # inf (a sum past float32's range) bounds nothing
                _replace_top(smallest, upper)


@numba.njit(nogil=True, cache=True)
def _replace_top(heap, value):  # pragma: no cover - compiled
    """Put ``value`` in place of a max-heap's largest value and sift it down."""
    i, size = 0, len(heap)
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        if child + 1 < size and heap[child + 1] > heap[child]:
            child += 1
        if heap[child] <= value:
            break
        heap[i] = heap[child]
        i = child
    heap[i] = value


def warm_up() -> None:
    """Compile the scan (or load it from numba's cache) before a search needs it."""
    codes = np.zeros((1, GROUP, BLOCK), dtype=np.uint8)
    query = np.zeros(GROUP, dtype=np.uint16)
    residual = np.ones(BLOCK, np.float32)
    scanned, smallest = np.empty(BLOCK, np.float32), np.full(1, np.inf)
    _scan_blocks(codes, query, residual[:1], residual, 0, 1, scanned, smallest)
