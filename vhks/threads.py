"""Thread counts of the numeric libraries in worker processes.

Several worker processes on few cores must run one BLAS/OpenMP thread each;
otherwise every process starts a thread per core and they slow each other
down (concurrent describe() processes with a thread per core each take
several times longer per mesh than with one; the figures are in the
benchmark reports). The libraries read their thread count when they load, so
the count must be in the environment that a spawned child starts with.
"""

from __future__ import annotations

import os

THREAD_VARIABLES: tuple[str, ...] = (
    "OMP_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "BLIS_NUM_THREADS",
)
"""Environment variables through which BLAS and OpenMP libraries read their thread count."""


def single_threaded_children() -> None:
    """Make processes started from now on load their numeric libraries with one thread.

    Sets the thread variables of [`THREAD_VARIABLES`][vhks.threads.THREAD_VARIABLES] in this
    process's environment where they are unset (libraries already loaded here keep their own thread
    counts); a value the user set is kept.
    """
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, "1")


def limit_threads(count: int = 1) -> None:
    """Limit the thread pools of the numeric libraries loaded in this process."""
    from threadpoolctl import threadpool_limits

    threadpool_limits(count)
