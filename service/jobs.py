"""Durable jobs: recorded in the database, claimed by a dispatcher, run by an executor.

A job is a row of ``jobs`` written in the same transaction as the upload it
serves, so an accepted upload survives a crash. One dispatcher thread claims
queued jobs (``queued → running``), hands their tasks to the :class:`Executor`,
and hands each outcome to the :class:`~service.lifecycle.Lifecycle`, which
records it. This module keeps dispatch, deadlines and retries only. At start,
jobs left ``running`` by a replica that crashed go back to ``queued``; at a
clean stop, this replica's running jobs do.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from concurrent.futures import CancelledError, Future, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from functools import partial

import numpy as np
from sqlalchemy.orm import Session, sessionmaker

from service import worker
from service.db.models import Job
from service.errors import ServiceError
from service.executor import Executor
from service.lifecycle import ClaimedJob, Lifecycle
from service.metrics import Metrics
from service.settings import Settings
from service.states import JobKind, JobState
from service.tasks import (
    IngestResult,
    QueryTask,
    ReindexResult,
    ValidateTask,
    VocabularyResult,
)
from service.worker import JobError

logger = logging.getLogger(__name__)

VOCABULARY_TIMEOUT_FACTOR = 10
"""A vocabulary job (24 synthetic shapes) may run this many times the job timeout."""


@dataclass
class _Running:
    claimed: ClaimedJob
    future: Future
    deadline: float

    @property
    def job_id(self) -> int:
        return self.claimed.job_id

    @property
    def kind(self) -> JobKind:
        return self.claimed.kind


def _broke(future: Future) -> bool:
    """Whether a finished call failed because its worker died (a cancelled one did not)."""
    return not future.cancelled() and isinstance(future.exception(), BrokenProcessPool)


class JobQueue:
    """Dispatches durable jobs to an executor and records their outcome.

    Parameters
    ----------
    sessions : sessionmaker
        Database sessions (read to learn when a job has finished).
    executor : Executor
        Where jobs run.
    query_executor : Executor
        Where searches by file and upload checks run: their own workers, so
        neither starves the other; while they are busy the dispatcher starts as
        many fewer jobs, so the machine is not oversubscribed.
    lifecycle : Lifecycle
        Records claims and outcomes.
    settings : Settings
        Timeouts and retry count.
    metrics : Metrics
        Counters and histograms.
    """

    def __init__(
        self,
        sessions: sessionmaker[Session],
        executor: Executor,
        query_executor: Executor,
        lifecycle: Lifecycle,
        settings: Settings,
        metrics: Metrics,
    ) -> None:
        self._sessions = sessions
        self._executor = executor
        self._query_executor = query_executor
        self._queries_busy = 0
        self._queries_lock = threading.Lock()
        self._lifecycle = lifecycle
        lifecycle.on_queued = self.wake
        self._settings = settings
        self._metrics = metrics
        self._running: dict[int, _Running] = {}
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._waiters: dict[int, tuple[threading.Event, int]] = {}
        """Per job: the event its waiters block on, and how many they are."""
        self._waiters_lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self.healthy = True
        """False while the dispatcher's last step failed (e.g. its storage is down)."""
        self._unwritten: list[Callable[[], object]] = []
        """Outcomes the database refused (e.g. a full disk), written again at every step."""
        self._suspects: set[int] = set()
        """Jobs in flight when a worker died beside them: they run alone until they end."""

    # -- life cycle -------------------------------------------------------

    def start(self) -> None:
        """Requeue the jobs of replicas that stopped (a crash), then start the dispatcher."""
        self._lifecycle.requeue_orphans(self._settings.replica_lease_s)
        self._thread = threading.Thread(target=self._loop, name="vhks-dispatcher", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop dispatching and give the running jobs back to the queue (not charged)."""
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=10)
        try:
            released = self._lifecycle.release()
        except Exception:  # the database is down: they are requeued when this replica is gone
            logger.exception("could not give back the running jobs")
        else:
            if released:
                logger.info("gave %d running jobs back to the queue", released)
        self._executor.shutdown()
        self._query_executor.shutdown()

    def wake(self) -> None:
        """Tell the dispatcher that new jobs are queued."""
        self._wake.set()

    @property
    def alive(self) -> bool:
        """Whether the dispatcher thread runs."""
        return self._thread is not None and self._thread.is_alive()

    def wait(self, job_id: int, timeout: float) -> bool:
        """Block until a job has finished; False when ``timeout`` seconds passed first."""
        with self._waiters_lock:
            event, count = self._waiters.get(job_id, (threading.Event(), 0))
            self._waiters[job_id] = (event, count + 1)
        deadline = time.monotonic() + timeout
        try:
            # the event is a fast path; a job can also end outside the dispatcher (a delete,
            # a failed vocabulary), so the database is looked at again every second
            while True:
                with self._sessions() as session:
                    job = session.get(Job, job_id)
                    if job is None or JobState(job.state).finished:
                        return True
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                event.wait(min(left, 1.0))
        finally:
            with self._waiters_lock:
                event, count = self._waiters[job_id]
                if count > 1:
                    self._waiters[job_id] = (event, count - 1)
                else:
                    del self._waiters[job_id]

    # -- queries (not stored) ---------------------------------------------

    def query_bag(self, data: bytes, file_type: str, config: dict, vocabulary: bytes) -> np.ndarray:
        """Describe a query mesh in a query worker and return its bag, shape (V,).

        Raises
        ------
        ServiceError
            ``invalid_mesh``, ``memory_exceeded`` or ``internal_error`` for a mesh
            that cannot be described; ``timeout`` when the workers take longer
            than the search timeout; ``worker_died``.
        """
        limit = self._settings.search_timeout_s
        result = self._run_query(QueryTask(data, file_type, config, vocabulary, limit), "query")
        return result.bag_array()

    def validate(self, data: bytes, file_type: str) -> None:
        """Parse an upload in a query worker (bounded time and memory) as its job will.

        Raises
        ------
        ServiceError
            ``invalid_mesh`` for a file that is not a usable mesh; ``timeout``,
            ``memory_exceeded`` or ``worker_died`` when checking it passed the
            workers' limits.
        """
        settings = self._settings
        task = ValidateTask(data, file_type, settings.max_upload_bytes, settings.validate_timeout_s)
        self._run_query(task, "upload check")

    def _run_query(self, task: QueryTask | ValidateTask, what: str):
        with self._queries_lock:
            self._queries_busy += 1
        try:
            future = self._query_executor.submit(worker.run, task)
            return future.result(timeout=task.timeout_s + 5)
        except JobError as exc:
            raise ServiceError(exc.code, exc.message) from None
        except TimeoutError:
            future.cancel()
            raise ServiceError(
                "timeout", f"the {what} took longer than {task.timeout_s:g} s"
            ) from None
        except (BrokenProcessPool, CancelledError):
            raise ServiceError("worker_died", f"the worker running the {what} stopped") from None
        finally:
            with self._queries_lock:
                self._queries_busy -= 1
            self._wake.set()

    # -- the dispatcher -----------------------------------------------------

    def _loop(self) -> None:
        while not self._stop.is_set():
            self._wake.wait(timeout=0.5)
            self._wake.clear()
            try:
                self._retry_writes()
                self._collect()
                self._enforce_deadlines()
                self._dispatch()
                self.healthy = not self._unwritten
            except Exception:  # the dispatcher must outlive any one bad job
                logger.exception("dispatcher step failed")
                self.healthy = False
                time.sleep(0.5)

    def _dispatch(self) -> None:
        with self._queries_lock:
            busy = min(self._queries_busy, self._query_executor.capacity)
        free = self._executor.capacity - len(self._running) - busy
        if free <= 0 or self._stop.is_set():
            return
        timeouts = {kind: self._timeout(kind) for kind in JobKind}
        only = None
        if self._suspects:  # run them one at a time, alone, to find the one that kills workers
            if self._running:
                return
            free, only = 1, [min(self._suspects)]
        claims = self._lifecycle.claim(free, list(self._running), timeouts, only)
        if only is not None and not claims:  # no longer queued (deleted, or finished)
            self._suspects.discard(only[0])
        for claimed in claims:
            try:
                future = self._executor.submit(worker.run, claimed.task)
            except Exception:
                logger.exception("could not start job %d; requeueing it", claimed.job_id)
                self._lifecycle.requeue(claimed.job_id)
                continue
            deadline = time.monotonic() + 2 * claimed.task.timeout_s + 30
            self._running[claimed.job_id] = _Running(claimed, future, deadline)
            future.add_done_callback(lambda _f: self._wake.set())

    def _timeout(self, kind: JobKind) -> float:
        long_jobs = (JobKind.VOCABULARY, JobKind.REINDEX)
        factor = VOCABULARY_TIMEOUT_FACTOR if kind in long_jobs else 1
        return self._settings.job_timeout_s * factor

    def _enforce_deadlines(self) -> None:
        now = time.monotonic()
        overdue = [r for r in self._running.values() if not r.future.done() and r.deadline < now]
        if not overdue:
            return
        logger.error(
            "killing workers: jobs %s are past their deadline", [r.job_id for r in overdue]
        )
        self._executor.kill()
        for entry in list(self._running.values()):
            del self._running[entry.job_id]
            if entry in overdue:
                limit = entry.claimed.task.timeout_s
                message = f"the job ran past its limit of {limit:g} s"
                self._write(partial(self._record_failure, entry, "timeout", message))
            else:  # killed for another job's sake: not charged
                self._write(partial(self._lifecycle.requeue, entry.job_id, charge=False))

    def _write(self, write: Callable[[], object]) -> None:
        """Record an outcome now, or keep it and try again at every step until it is stored."""
        try:
            write()
        except Exception:
            logger.exception("could not record a job's outcome; trying again")
            self._unwritten.append(write)

    def _retry_writes(self) -> None:
        pending, self._unwritten = self._unwritten, []
        for write in pending:
            self._write(write)

    def _collect(self) -> None:
        done = [r for r in self._running.values() if r.future.done()]
        broken = [r for r in done if _broke(r.future)]
        if broken:
            done = self._broken_pool(broken)
        for entry in done:
            try:
                self._record(entry)
            except Exception:  # e.g. the database busy past its timeout: try the job again
                logger.exception("could not record job %d; requeueing it", entry.job_id)
                try:
                    self._requeue(entry)
                except Exception:  # storage down: keep watching it, try again next step
                    logger.exception("could not requeue job %d either", entry.job_id)
                    continue
            del self._running[entry.job_id]

    def _broken_pool(self, broken: list[_Running]) -> list[_Running]:
        """A worker died: charge its job when it ran alone, else rerun every job alone.

        A pool cannot say which of its workers died, so jobs in flight together
        are requeued without charging them and run one at a time afterwards; a
        job that kills its worker while alone is the one charged.
        """
        others = [r.future for r in self._running.values() if not r.future.done()]
        wait(others, timeout=2)  # they break with the pool
        done = [r for r in self._running.values() if r.future.done()]
        broken = [r for r in done if _broke(r.future)]
        if len(broken) > 1:
            logger.warning(
                "a worker died with jobs %s in flight; each runs again alone",
                [r.job_id for r in broken],
            )
            for entry in broken:
                del self._running[entry.job_id]
                self._write(partial(self._lifecycle.requeue, entry.job_id, charge=False))
                self._suspects.add(entry.job_id)
            return [r for r in done if r not in broken]
        return done

    def _record(self, entry: _Running) -> None:
        try:
            result = entry.future.result()
        except JobError as exc:
            self._record_failure(entry, exc.code, exc.message)
        except CancelledError:
            self._requeue(entry)
        except BrokenProcessPool:
            self._on_worker_died(entry)
        else:
            self._record_success(entry, result)

    # -- outcomes ---------------------------------------------------------------

    def _on_worker_died(self, entry: _Running) -> None:
        attempts = entry.claimed.attempts
        if attempts >= self._settings.job_max_attempts:
            message = f"the worker process died on each of {attempts} attempts"
            if self._settings.job_memory_mb:
                message += (
                    f"; native code may have run out of the {self._settings.job_memory_mb} MiB "
                    "memory cap (VHKS_JOB_MEMORY_MB)"
                )
            self._record_failure(entry, "worker_died", message)
        else:
            logger.warning("worker died during job %d; retrying", entry.job_id)
            self._requeue(entry)

    def _requeue(self, entry: _Running) -> None:
        self._lifecycle.requeue(entry.job_id)

    def _record_failure(self, entry: _Running, code: str, message: str) -> None:
        state = self._lifecycle.record_failure(entry.job_id, code, message)
        if state is not None:
            self._notify(entry.job_id, state, entry.kind)

    def _record_success(self, entry: _Running, result: IngestResult | VocabularyResult) -> None:
        if isinstance(result, VocabularyResult):
            state = self._lifecycle.record_vocabulary(entry.job_id, result)
        elif isinstance(result, ReindexResult):
            state = self._lifecycle.record_reindex(entry.job_id, result)
        else:
            state = self._lifecycle.record_ingest(entry.job_id, result)
            if state == JobState.SUCCEEDED:
                self._metrics.job_seconds.observe(result.seconds)
        if state is not None:
            self._notify(entry.job_id, state, entry.kind)

    def _notify(self, job_id: int, state: JobState, kind: JobKind) -> None:
        self._suspects.discard(job_id)  # it ended
        self._metrics.jobs_finished.labels(kind=kind, state=state).inc()
        with self._waiters_lock:
            waiting = self._waiters.get(job_id)
        if waiting is not None:
            waiting[0].set()
