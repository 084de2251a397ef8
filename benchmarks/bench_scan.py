"""The 8-bit codes' scan in one thread, against reading its bytes and against faiss's flat scan.

Run ``python benchmarks/bench_scan.py [--size 100000] [--dims 64,304,440] [--report FILE]``.

For each vector length, ``--size`` random vectors (Dirichlet α = 0.3, as the service
benchmark's) are coded ([`QuantizedScan`][service.quantized.QuantizedScan]); then, in
rounds, so that every measurement shares the host's slow spells, one thread times:

- the scan of every code (coding the query, the compiled kernel over every block);
- a query's candidates (coding the query, the scan, the k-th bound and the selection);
- a read of the same bytes that does nothing with them (an XOR of every byte): the floor
  memory sets for any scan of them;
- faiss's flat L1 scan of the float32 vectors for k = 10 + 16, as an unfiltered search
  without codes does.

Prints a markdown table of medians (ms) and writes it as a report to ``--report``, by
default ``docs/results/scan.md``; asserts nothing.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
from collections.abc import Callable

import faiss
import numba
import numpy as np

from service.index import TIE_MARGIN
from service.quantized import QuantizedScan, in_turn
from vhks.evaluation.report import Report, add_report_option, script_argv

K = 10
"""Results a search asks for; it fetches ``K + TIE_MARGIN``."""


@numba.njit(nogil=True, cache=True)
def read_every_byte(codes: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """XOR of the codes over blocks and values, shape (BLOCK,): a pass that only reads."""
    blocks, length, block = codes.shape
    folded = np.zeros(block, np.uint8)
    for b in range(blocks):
        for j in range(length):
            column = codes[b, j]
            for i in range(block):
                folded[i] ^= column[i]
    return folded


def timings(size: int, dim: int, rounds: int, seed: int = 0) -> dict[str, Callable[[], object]]:
    """The measured calls for one vector length, each taking a fresh query."""
    rng = np.random.default_rng(seed)
    vectors = rng.dirichlet(np.full(dim, 0.3), size=size).astype(np.float32)
    queries = rng.dirichlet(np.full(dim, 0.3), size=rounds).astype(np.float32)
    scan = QuantizedScan(dim, [(np.arange(size, dtype=np.int64), vectors)])
    flat = faiss.IndexFlat(dim, faiss.METRIC_L1)
    flat.add(vectors)
    wanted = K + TIE_MARGIN
    fresh = itertools.cycle(queries)

    return {
        "scan": lambda: scan._scan(next(fresh), in_turn, 1, wanted),
        "candidates": lambda: scan.candidates(next(fresh), wanted, in_turn, 1),
        "read the codes": lambda: read_every_byte(scan._codes),
        "faiss flat scan": lambda: flat.search(next(fresh)[None], wanted),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=100_000, help="stored vectors")
    parser.add_argument("--dims", default="64,304,440", help="vector lengths")
    parser.add_argument("--rounds", type=int, default=40, help="measurements of each call")
    add_report_option(parser, "scan")
    args = parser.parse_args(argv)
    faiss.omp_set_num_threads(1)
    dims = [int(d) for d in args.dims.split(",")]
    calls = {dim: timings(args.size, dim, args.rounds) for dim in dims}
    seconds = {(dim, name): [] for dim in dims for name in calls[dim]}
    for _ in range(3):  # compile, fill the caches
        for dim in dims:
            for call in calls[dim].values():
                call()
    for _ in range(args.rounds):
        for dim in dims:
            for name, call in calls[dim].items():
                started = time.perf_counter()
                call()
                seconds[dim, name].append(time.perf_counter() - started)
    names = list(calls[dims[0]])
    lines = [
        f"{args.size:,} random vectors per length, one thread, median of {args.rounds} "
        "rounds (ms); the codes are a byte a value, the vectors four.",
        "",
        "| values | " + " | ".join(names) + " | scan ÷ read | candidates ÷ flat |",
        "|---:|" + "---:|" * (len(names) + 2),
    ]
    for dim in dims:
        median = {name: 1e3 * float(np.median(seconds[dim, name])) for name in names}
        cells = " | ".join(f"{median[name]:.2f}" for name in names)
        lines.append(
            f"| {dim} | {cells} | {median['scan'] / median['read the codes']:.2f} "
            f"| {median['candidates'] / median['faiss flat scan']:.2f} |"
        )
    report = Report("The codes' scan in one thread", args.report, script_argv(argv))
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
