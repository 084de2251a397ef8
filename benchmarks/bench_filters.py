"""Filtered search at 100k stored bags: in memory (the payload index) against SQLite json_extract.

Run ``python benchmarks/bench_filters.py [--shapes 100000] [--report FILE]``.

Builds one collection's index in process (random 64-word bags; metadata with a
year, a colour, a list of tags) and, for comparison, the same metadata in a
SQLite table queried with ``json_extract`` as searches were filtered before.
Times (median of 200 runs, one thread) an unfiltered search, a plain equality
filter and a structured one (a range, a choice and an exclusion), the first
filtered search after a change (the payload index is updated in place) and the SQLite
query alone. Asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import sqlite3
import sys
import time

import numpy as np

from service.filters import parse_filter
from service.index import BagIndex, ShapeCard
from vhks.evaluation.report import Report, add_report_option, script_argv

WORDS = 64
RUNS = 200
COLORS = ("red", "green", "blue", "black", "white")


def _median_ms(call, runs: int = RUNS) -> float:
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        call()
        times.append(time.perf_counter() - started)
    return float(np.median(times) * 1e3)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shapes", type=int, default=100_000)
    add_report_option(parser, "filters")
    args = parser.parse_args(argv)
    report = Report("Filtered search", args.report, script_argv(argv))
    rng = np.random.default_rng(0)
    n = args.shapes
    bags = rng.random((n, WORDS)).astype(np.float32)
    bags /= bags.sum(axis=1, keepdims=True)
    ids = np.arange(1, n + 1)
    metadata = [
        {"year": int(y), "color": COLORS[c], "tags": [f"t{t}" for t in rng.integers(0, 50, 3)]}
        for y, c in zip(rng.integers(1990, 2025, n), rng.integers(0, len(COLORS), n), strict=True)
    ]
    index = BagIndex(WORDS, threads=1)
    index.add(ids, bags, [ShapeCard(f"s{i}", None, m) for i, m in zip(ids, metadata, strict=True)])
    query = bags[0]
    plain = parse_filter({"color": "red"})
    structured = parse_filter(
        {
            "must": [{"key": "year", "range": {"gte": 2000, "lt": 2010}}],
            "should": [{"key": "tags", "match": {"any": ["t1", "t2", "t3"]}}],
            "must_not": [{"key": "color", "match": {"value": "black"}}],
        }
    )

    def filtered(condition) -> None:
        index.search(query, 10, index.matching(condition))

    index.matching(plain)  # build the columns once
    unfiltered = _median_ms(lambda: index.search(query, 10))
    plain_ms = _median_ms(lambda: filtered(plain))
    structured_ms = _median_ms(lambda: filtered(structured))
    matching_ms = _median_ms(lambda: index.matching(structured))

    def after_change() -> None:
        index.set_card(1, ShapeCard("s1", None, metadata[0]))  # any change drops the columns
        filtered(structured)

    rebuilt_ms = _median_ms(after_change, runs=10)
    database = sqlite3.connect(":memory:")
    database.execute("CREATE TABLE shapes (id INTEGER PRIMARY KEY, metadata JSON)")
    database.executemany(
        "INSERT INTO shapes VALUES (?, ?)",
        ((int(i), json.dumps(m)) for i, m in zip(ids, metadata, strict=True)),
    )
    sql = "SELECT id FROM shapes WHERE json_extract(metadata, '$.\"color\"') = ?"
    sqlite_ms = _median_ms(lambda: database.execute(sql, ("red",)).fetchall(), runs=20)
    lines = [
        f"{n} shapes, {WORDS}-word bags, k = 10, one thread; medians of {RUNS} runs.",
        "",
        "| search | ms |",
        "|---|---|",
        f"| unfiltered | {unfiltered:.2f} |",
        f'| plain filter `{{"color": "red"}}` (1 in 5) | {plain_ms:.2f} |',
        f"| structured filter (range, any, must_not) | {structured_ms:.2f} |",
        f"| — of which evaluating the filter | {matching_ms:.2f} |",
        f"| structured, first after a change (updated in place) | {rebuilt_ms:.1f} |",
        f"| SQLite `json_extract` query alone (the former filter), in memory | {sqlite_ms:.1f} |",
    ]
    report.add("\n".join(lines))
    report.publish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
