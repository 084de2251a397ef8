"""Durable jobs: recorded in the database, claimed by a dispatcher, run by an executor.

A job is a row of ``jobs`` written in the same transaction as the upload it
serves, so an accepted upload survives a crash. One dispatcher thread claims
queued jobs (``queued → running``), hands them to the :class:`Executor`, and
records the outcome (``succeeded`` or ``failed``) with the shape's features in
one transaction before it updates the in-memory index. At start, jobs left
``running`` by a crash go back to ``queued``.
"""

from __future__ import annotations

import logging
import threading
import time
from concurrent.futures import CancelledError, Future
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field

import numpy as np
from sqlalchemy import select, update
from sqlalchemy.orm import Session, sessionmaker

from service import worker
from service.blobs import BlobStore
from service.catalog import Catalog
from service.db.models import Collection, Feature, Job, Picture, Shape, utcnow
from service.db.session import transaction
from service.executor import Executor
from service.index import IndexRegistry, ShapeCard
from service.metrics import Metrics
from service.settings import Settings
from service.worker import JobError

logger = logging.getLogger(__name__)

FINISHED = ("succeeded", "failed")
VOCABULARY_TIMEOUT_FACTOR = 10
"""A vocabulary job (24 synthetic shapes) may run this many times the job timeout."""


class QueryError(Exception):
    """A query mesh could not be described (bad mesh, timeout, busy workers)."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code


@dataclass
class _Running:
    job_id: int
    kind: str
    collection_id: int
    shape_id: int | None
    future: Future
    deadline: float
    attempts: int


@dataclass
class _Claimed:
    job: Job
    args: tuple = field(default_factory=tuple)


class JobQueue:
    """Dispatches durable jobs to an executor and records their outcome.

    Parameters
    ----------
    sessions : sessionmaker
        Database sessions.
    executor : Executor
        Where the work runs.
    blobs : BlobStore
        Stored mesh files.
    indexes : IndexRegistry
        Search indexes, updated when a job succeeds.
    catalog : Catalog
        Cached collections, invalidated when a vocabulary job ends.
    settings : Settings
        Timeouts and retry count.
    metrics : Metrics
        Counters and histograms.
    """

    def __init__(
        self,
        sessions: sessionmaker[Session],
        executor: Executor,
        blobs: BlobStore,
        indexes: IndexRegistry,
        catalog: Catalog,
        settings: Settings,
        metrics: Metrics,
    ) -> None:
        self._sessions = sessions
        self._executor = executor
        self._blobs = blobs
        self._indexes = indexes
        self._catalog = catalog
        self._settings = settings
        self._metrics = metrics
        self._running: dict[int, _Running] = {}
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._waiters: dict[int, threading.Event] = {}
        self._waiters_lock = threading.Lock()
        self._thread: threading.Thread | None = None

    # -- life cycle -------------------------------------------------------

    def start(self) -> None:
        """Requeue jobs a crash left running, then start the dispatcher thread."""
        with transaction(self._sessions) as session:
            requeued = session.execute(
                update(Job).where(Job.state == "running").values(state="queued", started_at=None)
            ).rowcount
        if requeued:
            logger.warning("requeued %d jobs left running by an earlier process", requeued)
        self._thread = threading.Thread(target=self._loop, name="vhks-dispatcher", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop dispatching; running jobs stay ``running`` and are requeued at next start."""
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=10)
        self._executor.shutdown()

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
            event = self._waiters.setdefault(job_id, threading.Event())
        try:
            with self._sessions() as session:
                job = session.get(Job, job_id)
                if job is None or job.state in FINISHED:
                    return True
            return event.wait(timeout)
        finally:
            with self._waiters_lock:
                self._waiters.pop(job_id, None)

    # -- queries (not stored) ---------------------------------------------

    def query_bag(self, data: bytes, file_type: str, config: dict, vocabulary: bytes) -> np.ndarray:
        """Describe a query mesh in the worker pool and return its bag, shape (V,).

        Raises
        ------
        QueryError
            For a mesh that cannot be described, or when the workers take longer
            than the search timeout.
        """
        limit = self._settings.search_timeout_s
        future = self._executor.submit(worker.query_bag, data, file_type, config, vocabulary, limit)
        try:
            blob = future.result(timeout=limit + 5)
        except JobError as exc:
            raise QueryError(exc.code, exc.message) from None
        except TimeoutError:
            future.cancel()
            raise QueryError(
                "timeout", f"describing the query took longer than {limit:g} s"
            ) from None
        except (BrokenProcessPool, CancelledError):
            raise QueryError("worker_died", "the worker describing the query stopped") from None
        return np.frombuffer(blob, dtype=np.float32)

    # -- the dispatcher -----------------------------------------------------

    def _loop(self) -> None:
        while not self._stop.is_set():
            self._wake.wait(timeout=0.5)
            self._wake.clear()
            try:
                self._collect()
                self._enforce_deadlines()
                self._dispatch()
            except Exception:  # the dispatcher must outlive any one bad job
                logger.exception("dispatcher step failed")
                time.sleep(0.5)

    def _dispatch(self) -> None:
        free = self._executor.capacity - len(self._running)
        if free <= 0 or self._stop.is_set():
            return
        for claimed in self._claim(free):
            job = claimed.job
            function = worker.train_vocabulary if job.kind == "vocabulary" else worker.ingest
            timeout = self._timeout(job.kind)
            try:
                future = self._executor.submit(function, *claimed.args, timeout)
            except Exception:
                logger.exception("could not start job %d; requeueing it", job.id)
                self._requeue_id(job.id)
                continue
            self._running[job.id] = _Running(
                job.id,
                job.kind,
                job.collection_id,
                job.shape_id,
                future,
                time.monotonic() + 2 * timeout + 30,
                job.attempts,
            )
            future.add_done_callback(lambda _f: self._wake.set())

    def _timeout(self, kind: str) -> float:
        factor = VOCABULARY_TIMEOUT_FACTOR if kind == "vocabulary" else 1
        return self._settings.job_timeout_s * factor

    def _claim(self, limit: int) -> list[_Claimed]:
        claimed: list[_Claimed] = []
        with transaction(self._sessions) as session:
            jobs = session.scalars(
                select(Job)
                .join(Collection, Collection.id == Job.collection_id)
                .where(Job.state == "queued", Job.id.not_in(list(self._running)))
                .where((Job.kind == "vocabulary") | (Collection.state == "ready"))
                .order_by(Job.id)
                .limit(limit)
            ).all()
            for job in jobs:
                args = self._job_args(session, job)
                if args is None:
                    continue
                job.state, job.attempts, job.started_at = "running", job.attempts + 1, utcnow()
                claimed.append(_Claimed(job, args))
        return claimed

    def _job_args(self, session: Session, job: Job) -> tuple | None:
        collection = session.get(Collection, job.collection_id)
        if job.kind == "vocabulary":
            return (collection.config,)
        shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
        if shape is None:
            self._finish_job(job, "failed", {"code": "deleted", "message": "the shape was deleted"})
            return None
        path = str(self._blobs.path(shape.sha256))
        config = collection.config
        return (path, shape.format, config, collection.vocabulary, config["sample_size"])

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
                limit = self._timeout(entry.kind)
                self._record_failure(entry, "timeout", f"the job ran past its limit of {limit:g} s")
            else:
                self._requeue(entry)

    def _collect(self) -> None:
        for entry in [r for r in self._running.values() if r.future.done()]:
            del self._running[entry.job_id]
            try:
                self._record(entry)
            except Exception:  # e.g. the database busy past its timeout: try the job again
                logger.exception("could not record job %d; requeueing it", entry.job_id)
                self._requeue(entry)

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
            if entry.kind == "vocabulary":
                self._record_vocabulary(entry, result)
            else:
                self._record_ingest(entry, result)

    # -- outcomes ---------------------------------------------------------------

    def _on_worker_died(self, entry: _Running) -> None:
        if entry.attempts >= self._settings.job_max_attempts:
            message = f"the worker process died on each of {entry.attempts} attempts"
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
        self._requeue_id(entry.job_id)

    def _requeue_id(self, job_id: int) -> None:
        with transaction(self._sessions) as session:
            job = session.get(Job, job_id)
            if job is not None and job.state == "running":
                job.state, job.started_at = "queued", None
        self._wake.set()

    def _record_failure(self, entry: _Running, code: str, message: str) -> None:
        with transaction(self._sessions) as session:
            job = session.get(Job, entry.job_id)
            if job is None or job.state != "running":
                return
            self._finish_job(job, "failed", {"code": code, "message": message})
            if entry.kind == "vocabulary":
                self._fail_collection(session, entry.collection_id, message)
            elif job.shape_id is not None:
                shape = session.get(Shape, job.shape_id)
                if shape is not None:
                    shape.state, shape.error = "failed", message
        if entry.kind == "vocabulary":
            self._catalog.invalidate()
        self._notify(entry.job_id, "failed", entry.kind)

    def _fail_collection(self, session: Session, collection_id: int, reason: str) -> None:
        """A collection without words: its waiting uploads fail too (they could never run)."""
        collection = session.get(Collection, collection_id)
        if collection is None:
            return
        collection.state = "failed"
        message = f"the collection's vocabulary could not be trained: {reason}"
        waiting = session.scalars(
            select(Job).where(Job.collection_id == collection_id, Job.state == "queued")
        )
        for job in waiting:
            self._finish_job(job, "failed", {"code": "collection_failed", "message": message})
            shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
            if shape is not None:
                shape.state, shape.error = "failed", message

    def _record_ingest(self, entry: _Running, result: dict) -> None:
        bag = np.frombuffer(result["bag"], dtype=np.float32)
        # one lock over "commit, then update the index", shared with the deletes, so a
        # delete cannot fall between the two and leave a deleted shape in the index
        with self._indexes.changes:
            outcome = self._commit_ingest(entry, result)
            if outcome is None:
                return
            state, shape_id, card, seconds = outcome
            if state == "succeeded":
                self._indexes.add(entry.collection_id, shape_id, bag, card)
                self._metrics.job_seconds.observe(seconds)
        self._notify(entry.job_id, state, entry.kind)

    def _commit_ingest(self, entry: _Running, result: dict) -> tuple | None:
        with transaction(self._sessions) as session:
            job = session.get(Job, entry.job_id)
            if job is None or job.state != "running":  # deleted meanwhile: drop the result
                return None
            # job.shape_id is NULL once the shape is deleted (ids of deleted rows are reused)
            shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
            if shape is None:
                deleted = {"code": "deleted", "message": "the shape was deleted"}
                self._finish_job(job, "failed", deleted)
                return "failed", None, None, None
            session.merge(_feature(shape, result))
            picture = Picture(
                shape_id=shape.id, thumbnail=result["thumbnail"], view_mesh=result["view_mesh"]
            )
            session.merge(picture)
            shape.state, shape.error, shape.indexed_at = "indexed", None, utcnow()
            shape.geometry, shape.description = result["geometry"], result["description"]
            self._finish_job(job, "succeeded", None)
            job.seconds = float(result["description"]["seconds"])
            card = ShapeCard(shape.name, shape.external_id, shape.metadata_ or {})
            return "succeeded", shape.id, card, job.seconds

    def _record_vocabulary(self, entry: _Running, blob: bytes) -> None:
        with transaction(self._sessions) as session:
            job = session.get(Job, entry.job_id)
            collection = session.get(Collection, entry.collection_id)
            if job is None or collection is None:
                return
            if job.state != "running":
                return
            collection.vocabulary = blob
            collection.vocabulary_info = vocabulary_info(blob, "synthetic")
            collection.state = "ready"
            self._finish_job(job, "succeeded", None)
        self._catalog.invalidate()
        self._notify(entry.job_id, "succeeded", entry.kind)
        self._wake.set()  # the collection's uploads can run now

    @staticmethod
    def _finish_job(job: Job, state: str, error: dict | None) -> None:
        job.state, job.error, job.finished_at = state, error, utcnow()
        if job.started_at is not None and job.seconds is None:
            started = job.started_at
            if started.tzinfo is None:  # SQLite hands back naive UTC
                started = started.replace(tzinfo=job.finished_at.tzinfo)
            job.seconds = (job.finished_at - started).total_seconds()

    def _notify(self, job_id: int, state: str, kind: str) -> None:
        self._metrics.jobs_finished.labels(kind=kind, state=state).inc()
        with self._waiters_lock:
            event = self._waiters.get(job_id)
        if event is not None:
            event.set()


def _feature(shape: Shape, result: dict) -> Feature:
    return Feature(
        shape_id=shape.id,
        collection_id=shape.collection_id,
        bag=result["bag"],
        dim=result["dim"],
        sample_descriptors=result["sample_descriptors"],
        sample_weights=result["sample_weights"],
        sample_size=result["sample_size"],
        descriptor_dim=result["descriptor_dim"],
    )


def vocabulary_info(blob: bytes, source: str) -> dict:
    """JSON-ready description of a vocabulary's ``.npz`` bytes."""
    import io

    from vhks.bof import Vocabulary

    words = Vocabulary.load(io.BytesIO(blob))
    return {
        "source": source,
        "words": int(words.words_.shape[0]),
        "descriptor_dim": int(words.words_.shape[1]),
        "sigma": float(words.sigma_),
        "log": bool(words.log),
    }
