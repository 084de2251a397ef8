"""Where jobs run: a small executor interface and its process-pool implementation.

The job queue (:mod:`service.jobs`) only needs :class:`Executor`; a distributed
executor can replace :class:`ProcessExecutor` behind the same four methods.
"""

from __future__ import annotations

import logging
import multiprocessing
import threading
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from service import worker
from vhks.threads import single_threaded_children

logger = logging.getLogger(__name__)


class Executor(Protocol):
    """Runs picklable calls somewhere else and hands back futures."""

    capacity: int
    """How many calls run at once."""

    def submit(self, fn: Callable[..., Any], /, *args: Any) -> Future:
        """Schedule ``fn(*args)``."""

    def kill(self) -> None:
        """Stop every running call at once (their futures fail); later calls still run."""

    def shutdown(self) -> None:
        """Stop the workers for good."""


class ProcessExecutor:
    """A ``concurrent.futures`` process pool with the spawn start method.

    Spawned (not forked) children never inherit the parent's faiss/OpenMP or
    BLAS thread state. A pool whose worker died is replaced on the next call.

    Parameters
    ----------
    workers : int
        Worker processes.
    memory_mb : int
        Address-space cap of each worker in MiB (0: none).
    """

    def __init__(self, workers: int, memory_mb: int = 0) -> None:
        self.capacity = workers
        self._memory_mb = memory_mb
        self._lock = threading.Lock()
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        single_threaded_children()
        return ProcessPoolExecutor(
            self.capacity,
            multiprocessing.get_context("spawn"),
            initializer=worker.initialize,
            initargs=(self._memory_mb,),
        )

    def submit(self, fn: Callable[..., Any], /, *args: Any) -> Future:
        """Schedule ``fn(*args)`` in a worker process."""
        with self._lock:
            try:
                return self._pool.submit(fn, *args)
            except (BrokenProcessPool, RuntimeError):
                logger.warning("worker pool was broken; starting a new one")
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
                return self._pool.submit(fn, *args)

    def kill(self) -> None:
        """Kill the worker processes and start a fresh pool."""
        with self._lock:
            old, self._pool = self._pool, self._new_pool()
        _kill_workers(old)

    def shutdown(self) -> None:
        """Stop the workers, cancelling what has not started."""
        with self._lock:
            _kill_workers(self._pool)


def _kill_workers(pool: ProcessPoolExecutor) -> None:
    # Python < 3.14 has no public way to stop running calls of a pool
    kill = getattr(pool, "kill_workers", None)
    if kill is not None:
        kill()
    else:
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            process.kill()
    pool.shutdown(wait=False, cancel_futures=True)
