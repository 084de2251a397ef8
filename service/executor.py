"""Where jobs run: a small executor interface, a local process pool, and a Dask cluster.

The job queue (:mod:`service.jobs`) only needs :class:`Executor`:
:class:`ProcessExecutor` (the default, ``VHKS_EXECUTOR=process``) or
:class:`DaskExecutor` (``VHKS_EXECUTOR=dask`` with ``VHKS_DASK_SCHEDULER``).
"""

from __future__ import annotations

import ctypes
import logging
import multiprocessing
import os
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


def _one_thread_plugin():
    """A Dask worker plugin: one BLAS/OpenMP thread per task thread (see vhks.threads), and
    the job code imported and its native libraries run once, as a local worker does at
    start, so that the first job a worker takes is not slowed by it."""
    from distributed import WorkerPlugin

    class OneThread(WorkerPlugin):
        name = "vhks-one-thread"

        def setup(self, worker) -> None:
            from vhks.threads import limit_threads

            limit_threads(1)
            restore_malloc_thresholds()
            warm_up()

    return OneThread()


DASK_TRIM_THRESHOLD = "65536"
"""The ``MALLOC_TRIM_THRESHOLD_`` a Dask nanny gives its worker unless told otherwise."""
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3


def restore_malloc_thresholds() -> None:
    """Give glibc's allocator large thresholds again in a Dask worker.

    A nanny starts its worker with ``MALLOC_TRIM_THRESHOLD_=65536``, which also fixes
    the mmap threshold: every array over 128 KiB is then mapped and unmapped anew,
    and a describe job runs markedly slower (the cluster report has the figures).
    A value the operator chose is kept.
    """
    if os.environ.get("MALLOC_TRIM_THRESHOLD_") != DASK_TRIM_THRESHOLD:
        return
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:  # not glibc
        return
    libc.mallopt(M_MMAP_THRESHOLD, 32 * 2**20)
    libc.mallopt(M_TRIM_THRESHOLD, 64 * 2**20)


def warm_up() -> None:
    """Import the job code and run the solver's native code once (see ``service.worker``)."""
    worker._warm_up_native_libraries()


class DaskExecutor:
    """Jobs on a Dask ``distributed`` cluster (workers started with ``--nthreads 1``).

    Tasks and their results travel by value (a task holds its mesh bytes), so
    workers need the ``vhks`` package but no access to the service's disk. A
    worker that dies is replaced by its nanny and its task rescheduled; when the
    scheduler gives up (``KilledWorker``) the job sees a dead worker, as with the
    process pool.

    Parameters
    ----------
    address : str
        The scheduler, e.g. ``tcp://scheduler:8786``.
    capacity : int, optional
        Calls that run at once; default the cluster's worker threads when it connects.
    """

    def __init__(self, address: str, capacity: int | None = None) -> None:
        from distributed import Client

        self._client = Client(address, set_as_default=False, timeout=30)
        self._client.register_plugin(_one_thread_plugin())
        self.capacity = capacity or max(1, sum(self._client.nthreads().values()))
        self._calls: set = set()
        """This client's calls not finished yet."""
        self._calls_lock = threading.Lock()

    def submit(self, fn: Callable[..., Any], /, *args: Any) -> Future:
        """Schedule ``fn(*args)`` on the cluster."""
        remote = self._client.submit(fn, *args, pure=False)
        with self._calls_lock:
            self._calls.add(remote)
        remote.add_done_callback(self._forget)
        return _translated(remote)

    def _forget(self, remote) -> None:
        with self._calls_lock:
            self._calls.discard(remote)

    def kill(self) -> None:
        """Stop this client's calls: cancel them and restart the workers running them.

        Other clients' calls (other replicas share the cluster) on other workers go
        on; those on a restarted worker are rescheduled by the scheduler.
        """
        with self._calls_lock:
            calls = list(self._calls)
        keys = {str(call.key) for call in calls}
        processing = self._client.processing()
        busy = [worker for worker, held in processing.items() if keys & {str(k) for k in held}]
        for call in calls:
            call.cancel()
        if busy:
            self._client.restart_workers(busy, raise_for_error=False)

    def shutdown(self) -> None:
        """Disconnect from the cluster (it keeps running)."""
        self._client.close()


def _translated(remote: Future) -> Future:
    """A future whose ``KilledWorker`` reads as a broken pool, as the dispatcher expects."""
    from distributed import KilledWorker

    local: Future = Future()

    def done(finished: Future) -> None:
        if finished.cancelled():
            local.cancel()
            local.set_running_or_notify_cancel()
            return
        error = finished.exception()
        if isinstance(error, KilledWorker):
            local.set_exception(BrokenProcessPool(f"the Dask worker died: {error}"))
        elif error is not None:
            local.set_exception(error)
        else:
            local.set_result(finished.result())

    remote.add_done_callback(done)
    return local
