"""The lifecycle of collections, shapes and jobs: every write, and the locks that keep them whole.

Routes and the dispatcher change stored state only through :class:`Lifecycle`.
Two locks, always taken in this order, make its writes safe against each other:

``uploads``
    Serializes "look for these bytes, then insert them" (an upload is idempotent
    by content) with the deletes that may remove a mesh file two shapes share.
    It is a :class:`~service.replicas.SharedLock`: on PostgreSQL every replica
    of the database honours it.
``indexes.changes``
    Held across "commit a change of indexed shapes, then apply it to the
    in-memory index", so a delete and a finishing job cannot interleave and
    leave a deleted shape searchable.

Each such commit also logs a row of ``changes`` (:func:`~service.replicas.record_change`),
which the other replicas follow. A job is claimed by one replica (``claimed_by``)
and only that replica records its outcome.
"""

from __future__ import annotations

import hashlib
import io
import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

from sqlalchemy import Engine, String, case, cast, delete, insert, or_, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, aliased, load_only, sessionmaker

from service.blobs import BlobStore, sha256_hex
from service.catalog import Catalog
from service.config import CollectionConfig
from service.db.models import (
    Collection,
    Feature,
    Job,
    Picture,
    Replica,
    Shape,
    aware,
    utcnow,
)
from service.db.session import next_id, reserve_ids, transaction
from service.describing import recipe_fits, recipe_name
from service.errors import ServiceError, not_found
from service.index import IndexRegistry, ShapeCard
from service.json_input import check_metadata
from service.queries import find_collection, find_shape, latest_job, shape_counts, shape_with
from service.replicas import ReplicaIdentity, SharedLock, is_dead, record_change
from service.snapshots import take_snapshot
from service.states import CollectionState, JobKind, JobState, ShapeState
from service.tasks import (
    IngestResult,
    IngestTask,
    ReindexResult,
    ReindexTask,
    ShapeSample,
    Task,
    VocabularyResult,
    VocabularyTask,
)
from service.uploads import Upload
from service.vocabularies import install_default_vocabulary, install_vocabulary
from vhks.bof import Vocabulary
from vhks.errors import ConfigError
from vhks.recipe import Recipe, get_recipe

logger = logging.getLogger(__name__)

Outcome = Literal["created", "existing", "requeued", "updated", "replaced"]
DELETED = {"code": "deleted", "message": "the shape was deleted"}
"""The error of a job whose shape was deleted before it finished."""


@dataclass
class Accepted:
    """An accepted upload: the shape, its latest job and what happened.

    ``ignored`` names what the upload gave that was not applied: the bytes were
    already stored, with other metadata or external id (PATCH changes those).
    """

    shape: Shape
    job: Job | None
    outcome: Outcome
    ignored: list[str] = field(default_factory=list)


@dataclass
class CreatedCollection:
    """A new collection and its shape counts by state."""

    collection: Collection
    counts: dict[str, int]


@dataclass(frozen=True)
class StartedReindex:
    """A queued re-index and how many shapes are described again before it runs."""

    job: Job
    redescribe: int


@dataclass(frozen=True)
class ClaimedJob:
    """A job moved to ``running``, with the task a worker runs for it."""

    job_id: int
    kind: JobKind
    collection_id: int
    attempts: int
    task: Task


class Lifecycle:
    """Creates and deletes collections, accepts and deletes shapes, records job outcomes.

    Parameters
    ----------
    sessions : sessionmaker
        Database sessions.
    blobs : BlobStore
        Stored mesh files.
    indexes : IndexRegistry
        Search indexes, kept equal to the indexed shapes.
    catalog : Catalog
        Cached collections, invalidated on every change of one.
    me : ReplicaIdentity, optional
        This replica (a new identity when not given).
    engine : Engine, optional
        The database, for the upload lock the replicas share (PostgreSQL).
    """

    def __init__(
        self,
        sessions: sessionmaker[Session],
        blobs: BlobStore,
        indexes: IndexRegistry,
        catalog: Catalog,
        me: ReplicaIdentity | None = None,
        engine: Engine | None = None,
    ) -> None:
        self._sessions = sessions
        self._blobs = blobs
        self._indexes = indexes
        self._catalog = catalog
        self.me = me or ReplicaIdentity()
        self._uploads = SharedLock(engine, UPLOADS_LOCK)  # re-entered by an upsert's steps
        self.on_queued: Callable[[], None] = lambda: None
        """Called after a commit that queued jobs (the dispatcher sets it to its wake-up)."""

    # -- collections ----------------------------------------------------------

    def create_collection(self, name: str, config: CollectionConfig) -> CreatedCollection:
        """Create a collection: ready at once with the default words, else preparing.

        Raises
        ------
        ServiceError
            ``collection_exists``.
        """
        exists = ServiceError("collection_exists", f"collection {name!r} exists")
        try:
            with transaction(self._sessions) as session:
                if session.scalars(select(Collection.id).where(Collection.name == name)).first():
                    raise exists
                collection = Collection(
                    id=next_id(session, Collection),
                    name=name,
                    config=config.model_dump(),
                    state=CollectionState.PREPARING,
                )
                session.add(collection)
                session.flush()
                if config.vocabulary == "default":
                    install_default_vocabulary(collection)
                else:
                    session.add(
                        Job(
                            id=next_id(session, Job),
                            kind=JobKind.VOCABULARY,
                            collection_id=collection.id,
                            state=JobState.QUEUED,
                        )
                    )
                counts = shape_counts(session, [collection.id])[collection.id]
                record_change(session, self.me.id, collection.id)
        except IntegrityError:  # created by a concurrent request
            raise exists from None
        self._catalog.invalidate()
        self.on_queued()
        return CreatedCollection(collection, counts)

    def install_missing_vocabularies(self) -> None:
        """Give collections created by a migration (``default``) the shipped words."""
        with transaction(self._sessions) as session:
            for collection in session.scalars(
                select(Collection).where(Collection.vocabulary.is_(None))
            ):
                if collection.config.get("vocabulary") == "default":
                    install_default_vocabulary(collection)
        self._catalog.invalidate()

    def delete_collection(self, name: str) -> None:
        """Delete a collection with its shapes, features, jobs and unshared mesh files.

        Raises
        ------
        ServiceError
            ``collection_not_found``.
        """
        with self._uploads, self._indexes.changes:
            with transaction(self._sessions) as session:
                collection = find_collection(session, name)
                # jobs before their collection, as the outcomes lock them (no deadlock)
                session.execute(
                    select(Job.id).where(Job.collection_id == collection.id).with_for_update()
                ).all()
                digests = set(
                    session.scalars(
                        select(Shape.sha256).where(Shape.collection_id == collection.id)
                    )
                )
                collection_id = collection.id
                session.delete(collection)
                session.flush()
                shared = set(session.scalars(select(Shape.sha256).where(Shape.sha256.in_(digests))))
                change = record_change(session, self.me.id, collection_id)
            self._catalog.invalidate()
            self._indexes.drop(collection_id)
            self._indexes.applied_here(change)
            for digest in digests - shared:
                self._blobs.delete(digest)

    # -- shapes -----------------------------------------------------------------

    def accept(self, collection_name: str, upload: Upload) -> Accepted:
        """Store a validated upload and queue its job, unless the collection has the bytes.

        Identical bytes already in the collection give back the existing shape
        (its failed job, if any, is queued again). The file is written before
        the database commit, so a recorded shape always has its file.

        Raises
        ------
        ServiceError
            ``collection_not_found``, ``collection_failed`` or ``external_id_exists``.
        """
        with self._uploads, transaction(self._sessions) as session:
            collection = find_collection(session, collection_name)
            if collection.state == CollectionState.FAILED:
                raise ServiceError(
                    "collection_failed", f"collection {collection_name!r} has no vocabulary"
                )
            digest = sha256_hex(upload.data)
            existing = shape_with(session, collection.id, sha256=digest)
            if existing is not None:
                if not self._blobs.exists(digest):  # lost from the store: this upload restores it
                    logger.warning("restoring the missing file of shape %d", existing.id)
                    self._blobs.put(upload.data)
                accepted = _existing(session, existing)
                accepted.ignored = _ignored(existing, upload)
            else:
                if upload.external_id is not None:
                    _check_external_id(session, collection, upload.external_id)
                self._blobs.put(upload.data)
                accepted = _insert(session, collection, digest, upload)
        if accepted.outcome != "existing":
            self.on_queued()
        return accepted

    def update_shape(
        self,
        collection_name: str,
        shape_id: int,
        metadata: dict | None = None,
        replace_metadata: bool = False,
        external_id: str | None = None,
        set_external_id: bool = False,
    ) -> Shape:
        """Change a shape's metadata (merged into what is stored, or replacing it) or
        external id; search results show the change at once.

        Raises
        ------
        ServiceError
            ``collection_not_found``, ``shape_not_found``, ``invalid_metadata`` or
            ``external_id_exists``.
        """
        with self._uploads, self._indexes.changes:
            with transaction(self._sessions) as session:
                shape = find_shape(session, collection_name, shape_id)
                if metadata is not None:
                    merged = metadata if replace_metadata else (shape.metadata_ or {}) | metadata
                    shape.metadata_ = check_metadata(merged)
                if set_external_id and external_id != shape.external_id:
                    if external_id is not None:
                        _check_external_id(session, shape.collection, external_id)
                    shape.external_id = external_id
                card = ShapeCard(shape.name, shape.external_id, shape.metadata_ or {})
                change = record_change(session, self.me.id, shape.collection_id, shape.id)
            self._indexes.set_card(shape.collection_id, shape.id, card)
            self._indexes.applied_here(change)
        return shape

    def upsert(self, collection_name: str, external_id: str, upload: Upload) -> Accepted:
        """Make the shape of ``external_id`` hold these bytes and this metadata.

        New external id: the upload is accepted under it (``created``). Same bytes
        as the shape of this external id, or as a shape without one: its metadata
        is replaced by the upload's when given and the external id is set
        (``updated``). Other bytes: the old shape is deleted and the new one takes
        the external id (``replaced``; its id is new).

        Raises
        ------
        ServiceError
            ``conflict`` when the bytes are stored as a shape with another external id.
        """
        with self._uploads:  # its steps are one change for every other upload
            return self._upsert(collection_name, external_id, upload)

    def _upsert(self, collection_name: str, external_id: str, upload: Upload) -> Accepted:
        upload = replace(upload, external_id=external_id)
        digest = sha256_hex(upload.data)
        with self._sessions() as session:
            collection = find_collection(session, collection_name)
            current = shape_with(session, collection.id, external_id=external_id)
            same_bytes = shape_with(session, collection.id, sha256=digest)
        if same_bytes is not None and same_bytes.external_id not in (None, external_id):
            raise ServiceError(
                "conflict",
                f"these bytes are shape {same_bytes.id}, whose external_id is "
                f"{same_bytes.external_id!r}",
                {"shape_id": same_bytes.id},
            )
        if same_bytes is not None:
            if current is not None and current.id != same_bytes.id:  # frees the external id
                self.delete_shape(collection_name, current.id)
            metadata = upload.metadata if upload.metadata_given else None
            shape = self.update_shape(
                collection_name, same_bytes.id, metadata, True, external_id, True
            )
            accepted = self.accept(collection_name, upload)  # restores a lost file, requeues
            return Accepted(shape, accepted.job, "updated")
        if current is not None:
            self.delete_shape(collection_name, current.id)
        accepted = self.accept(collection_name, upload)
        return replace(accepted, outcome="replaced" if current is not None else "created")

    def delete_shape(self, collection_name: str, shape_id: int) -> None:
        """Delete a shape; it leaves the index at once and its jobs fail as ``deleted``.

        Raises
        ------
        ServiceError
            ``collection_not_found`` or ``shape_not_found``.
        """
        with self._uploads, self._indexes.changes:
            with transaction(self._sessions) as session:
                collection = find_collection(session, collection_name)
                shape = session.get(Shape, shape_id)
                if shape is None or shape.collection_id != collection.id:
                    raise not_found("shape", shape_id)
                session.execute(
                    update(Job)
                    .where(
                        Job.shape_id == shape.id,
                        Job.state.in_((JobState.QUEUED, JobState.RUNNING)),
                    )
                    .values(state=JobState.FAILED, finished_at=utcnow(), error=DELETED)
                )
                _lock_collection(session, collection.id, exclusive=False)  # not mid re-index
                digest, collection_id = shape.sha256, shape.collection_id
                session.delete(shape)
                session.flush()
                shared = session.scalars(select(Shape.id).where(Shape.sha256 == digest)).first()
                change = record_change(session, self.me.id, collection_id, shape_id)
            self._indexes.remove(collection_id, [shape_id])
            self._indexes.applied_here(change)
            if shared is None:
                self._blobs.delete(digest)

    # -- re-indexing ----------------------------------------------------------------

    def start_reindex(self, collection_name: str, recipe: str | None = None) -> StartedReindex:
        """Queue a job that fits words to the collection's samples and re-encodes its shapes.

        With ``recipe``, the new vectors follow that recipe and the collection
        keeps it. Shapes whose stored samples cannot serve it (described before
        recipes) are described again from their stored files first: one ingest job
        each, ahead of the re-index, while their old vectors stay searchable.

        Raises
        ------
        ServiceError
            ``collection_not_found``, ``collection_not_ready``, ``validation_error``
            for an unknown recipe, or ``conflict`` when a re-index is already queued
            or running, or no shape is indexed yet.
        """
        target = _known_recipe(recipe) if recipe is not None else None
        with self._uploads, transaction(self._sessions) as session:  # check, then insert
            collection = find_collection(session, collection_name)
            if collection.state != CollectionState.READY:
                raise ServiceError(
                    "collection_not_ready", f"collection {collection_name!r} is {collection.state}"
                )
            busy = session.scalars(
                select(Job.id).where(
                    Job.collection_id == collection.id,
                    Job.kind == JobKind.REINDEX,
                    Job.state.in_((JobState.QUEUED, JobState.RUNNING)),
                )
            ).first()
            if busy is not None:
                raise ServiceError(
                    "conflict", f"job {busy} re-indexes it already", {"job_id": busy}
                )
            indexed = session.scalars(
                select(Feature.shape_id).where(Feature.collection_id == collection.id).limit(1)
            ).first()
            if indexed is None:
                raise ServiceError("conflict", "no shape is indexed yet: nothing to fit words to")
            target = target or _known_recipe(recipe_name(collection.config))
            refused = recipe_fits(target, collection.config)
            if refused is not None:
                raise ServiceError("validation_error", refused, {"field": "recipe"})
            redescribe = _unserved(session, collection.id, target)
            ids = reserve_ids(session, Job, len(redescribe) + 1)
            if redescribe:  # described again before the re-index runs (its id is the largest)
                rows = [
                    {
                        "id": job_id,
                        "kind": JobKind.REDESCRIBE,
                        "collection_id": collection.id,
                        "shape_id": shape_id,
                        "state": JobState.QUEUED,
                        "attempts": 0,
                        "created_at": utcnow(),
                        "options": {"recipe": target.name},
                    }
                    for job_id, shape_id in zip(ids, redescribe, strict=False)
                ]
                session.execute(insert(Job), rows)
            job = Job(
                id=ids[-1],
                kind=JobKind.REINDEX,
                collection_id=collection.id,
                state=JobState.QUEUED,
                options={"recipe": target.name},
            )
            session.add(job)
            session.flush()
        self.on_queued()
        return StartedReindex(job, len(redescribe))

    def record_reindex(self, job_id: int, result: ReindexResult) -> JobState | None:
        """Store the new words and bags and swap the collection's index in one step.

        Shapes indexed while the job ran are encoded here with the new words, from
        their samples; searches use the old index until the new one replaces it.
        """
        with self._indexes.changes:
            with transaction(self._sessions) as session:
                job = self._claimed(session, job_id)
                if job is None:
                    return None
                # ingests and deletes of any replica wait until the new words are in
                _lock_collection(session, job.collection_id, exclusive=True)
                collection = session.get(Collection, job.collection_id, populate_existing=True)
                if collection is None:
                    return None
                install_vocabulary(collection, result.vocabulary, "collection")
                collection.state = CollectionState.READY
                recipe = get_recipe(_job_recipe(job, collection))
                collection.config = {**collection.config, "recipe": recipe.name}
                words = Vocabulary.load(io.BytesIO(result.vocabulary))
                # samples are read only for the shapes indexed while the job ran
                only_vectors = load_only(Feature.shape_id, Feature.bag, Feature.dim)
                features = session.scalars(
                    select(Feature)
                    .options(only_vectors)
                    .where(Feature.collection_id == collection.id)
                ).all()
                for feature in features:
                    vector = result.bags.get(feature.shape_id)
                    if vector is None:  # indexed while the job ran
                        vector = _sample_of(feature).vector(recipe, words).tobytes()
                    feature.bag, feature.dim = vector, len(vector) // 4
                _finish(job, JobState.SUCCEEDED, None)
                collection_id = collection.id
                change = record_change(session, self.me.id, collection_id)
            with self._sessions() as session:
                self._indexes.reload(session, collection_id)
            self._indexes.applied_here(change)
        self._catalog.invalidate()
        return JobState.SUCCEEDED

    # -- snapshots ------------------------------------------------------------------

    def snapshot(self, database: Path, folder: Path) -> Path:
        """Write a snapshot of the database and its files into ``folder``.

        The upload lock is held while the database is copied and its files are
        linked, so no delete removes a file the copy names; not while it is packed.
        """
        return take_snapshot(database, self._blobs.root, folder, hold=self._uploads)

    # -- jobs ---------------------------------------------------------------------

    def requeue_orphans(self, lease_s: float = 10.0) -> int:
        """Put the jobs of replicas that stopped back in the queue; returns how many.

        A replica is gone when its heartbeat is older than ``lease_s``, when its
        process on this host has exited (a restart after a crash finds its jobs at
        once), or when it left no row (it stopped, or predates replicas).
        """
        now = utcnow()
        with transaction(self._sessions) as session:
            replicas = session.scalars(select(Replica)).all()
            dead = [r.id for r in replicas if is_dead(r, self.me, lease_s, now)]
            if dead:
                session.execute(delete(Replica).where(Replica.id.in_(dead)))
            # a replica that registered since the read above keeps its claims
            live = select(Replica.id).where(Replica.id.not_in(dead))
            requeued = session.execute(
                update(Job)
                .where(Job.state == JobState.RUNNING, Job.claimed_by.is_distinct_from(self.me.id))
                .where(or_(Job.claimed_by.is_(None), Job.claimed_by.not_in(live)))
                .values(state=JobState.QUEUED, started_at=None, claimed_by=None)
            ).rowcount
        if requeued:
            logger.warning("requeued %d jobs of replicas that stopped", requeued)
            self.on_queued()
        return requeued

    def release(self) -> int:
        """Give back every job this replica runs (it is stopping): queued again, not charged."""
        with transaction(self._sessions) as session:
            return session.execute(
                update(Job)
                .where(Job.state == JobState.RUNNING, Job.claimed_by == self.me.id)
                .values(
                    state=JobState.QUEUED,
                    started_at=None,
                    claimed_by=None,
                    attempts=case((Job.attempts > 0, Job.attempts - 1), else_=0),
                )
            ).rowcount

    def _claimed(self, session: Session, job_id: int) -> Job | None:
        """The job, locked, when it runs under this replica's claim; else None."""
        job = session.get(Job, job_id, with_for_update=True)
        if job is None or job.state != JobState.RUNNING or job.claimed_by != self.me.id:
            return None
        return job

    def claim(
        self,
        limit: int,
        running: list[int],
        timeouts: Mapping[JobKind, float],
        only: list[int] | None = None,
    ) -> list[ClaimedJob]:
        """Move up to ``limit`` queued jobs (of ``only``, when given) to ``running``.

        Uploads wait while their collection is preparing; a job whose shape is
        gone fails as ``deleted``, one whose stored file is gone as ``mesh_missing``.
        """
        pending: list[tuple[ClaimedJob, str | None]] = []
        query = (
            select(Job)
            .join(Collection, Collection.id == Job.collection_id)
            .where(Job.state == JobState.QUEUED, Job.id.not_in(running))
            .where((Job.kind == JobKind.VOCABULARY) | (Collection.state == CollectionState.READY))
            .where((Job.kind != JobKind.REINDEX) | ~_earlier_redescribes().exists())
        )
        if only is not None:
            query = query.where(Job.id.in_(only))
        # several dispatchers: each takes rows no other one holds
        query = query.order_by(Job.id).limit(limit).with_for_update(skip_locked=True, of=Job)
        with transaction(self._sessions) as session:
            jobs = session.scalars(query).all()
            for job in jobs:
                kind = JobKind(job.kind)
                task, digest = self._task(session, job, kind, timeouts[kind])
                if task is None:
                    _finish(job, JobState.FAILED, DELETED)
                    continue
                if isinstance(task, ReindexTask) and (error := _unservable(task)) is not None:
                    _finish(job, JobState.FAILED, error)
                    continue
                job.state, job.started_at = JobState.RUNNING, utcnow()
                job.claimed_by = self.me.id
                job.attempts += 1
                claimed = ClaimedJob(job.id, kind, job.collection_id, job.attempts, task)
                pending.append((claimed, digest))
        # the files are read outside the transaction, which holds the database's write lock
        return [ready for ready in map(self._with_mesh, pending) if ready is not None]

    def _with_mesh(self, pending: tuple[ClaimedJob, str | None]) -> ClaimedJob | None:
        claimed, digest = pending
        if digest is None:
            return claimed
        try:
            data = self._blobs.read(digest)
        except FileNotFoundError:
            message = "the stored file of this shape is missing; upload the same file again"
            self.record_failure(claimed.job_id, "mesh_missing", message)
            return None
        return replace(claimed, task=replace(claimed.task, mesh=data))

    def _task(
        self, session: Session, job: Job, kind: JobKind, timeout_s: float
    ) -> tuple[Task | None, str | None]:
        """The job's task (None when its shape is gone) and the digest of its mesh file."""
        collection = session.get(Collection, job.collection_id)
        if kind == JobKind.VOCABULARY:
            return VocabularyTask(collection.config, timeout_s), None
        if kind == JobKind.REINDEX:
            words = (collection.vocabulary_info or {}).get("words", 64)
            samples = tuple(_samples(session, collection.id))
            recipe = _job_recipe(job, collection)
            return ReindexTask(samples, words, REINDEX_SEED, timeout_s, recipe), None
        shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
        if shape is None:
            return None, None
        config = collection.config
        if kind == JobKind.REDESCRIBE and (job.options or {}).get("recipe"):
            # the parts of the recipe the waiting re-index switches to
            config = {**config, "recipe": job.options["recipe"]}
        task = IngestTask(
            mesh=b"",  # read after the claim commits
            file_type=shape.format,
            config=config,
            vocabulary=collection.vocabulary,
            sample_size=collection.config["sample_size"],
            timeout_s=timeout_s,
        )
        return task, shape.sha256

    def requeue(self, job_id: int, charge: bool = True) -> None:
        """Put a running job back in the queue (its worker died or it was interrupted).

        ``charge=False`` gives the attempt back: the job was stopped for another's sake.
        """
        with transaction(self._sessions) as session:
            job = self._claimed(session, job_id)
            if job is not None:
                job.state, job.started_at, job.claimed_by = JobState.QUEUED, None, None
                if not charge:
                    job.attempts = max(job.attempts - 1, 0)
        self.on_queued()

    def record_ingest(self, job_id: int, result: IngestResult) -> JobState | None:
        """Store a shape's bag, sample and pictures, mark it indexed and add it to the index.

        Returns
        -------
        JobState or None
            How the job ended; None when it had already ended (deleted meanwhile).
        """
        with self._indexes.changes:
            with transaction(self._sessions) as session:
                job = self._claimed(session, job_id)
                if job is None:
                    return None
                # NULL once the shape is deleted
                shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
                if shape is None:
                    _finish(job, JobState.FAILED, DELETED)
                    return JobState.FAILED
                _lock_collection(session, shape.collection_id, exclusive=False)
                collection = session.get(Collection, shape.collection_id, populate_existing=True)
                recipe = recipe_name(collection.config)
                words_changed = (
                    result.vocabulary_sha256 != hashlib.sha256(collection.vocabulary).hexdigest()
                )
                if words_changed or result.recipe != recipe:
                    # a re-index changed the words or the recipe while the job ran
                    words = Vocabulary.load(io.BytesIO(collection.vocabulary))
                    vector = result.sample(shape.id).vector(get_recipe(recipe), words).tobytes()
                    result = replace(result, bag=vector, dim=len(vector) // 4, recipe=recipe)
                _store_result(session, shape, result)
                _finish(job, JobState.SUCCEEDED, None)
                job.seconds = result.seconds
                card = ShapeCard(shape.name, shape.external_id, shape.metadata_ or {})
                collection_id, shape_id = shape.collection_id, shape.id
                change = record_change(session, self.me.id, collection_id, shape_id)
            bag = result.bag_array()
            if self._indexes.fits(collection_id, len(bag)):
                self._indexes.add(collection_id, shape_id, bag, card)
            else:  # another replica changed the recipe; this index has not followed yet
                with self._sessions() as session:
                    self._indexes.reload(session, collection_id)
            self._indexes.applied_here(change)
        return JobState.SUCCEEDED

    def record_vocabulary(self, job_id: int, result: VocabularyResult) -> JobState | None:
        """Store a collection's trained words and mark it ready (its uploads can run)."""
        with transaction(self._sessions) as session:
            job = self._claimed(session, job_id)
            collection = session.get(Collection, job.collection_id) if job is not None else None
            if collection is None:
                return None
            install_vocabulary(collection, result.vocabulary, "synthetic")
            _finish(job, JobState.SUCCEEDED, None)
            record_change(session, self.me.id, collection.id)
        self._catalog.invalidate()
        self.on_queued()
        return JobState.SUCCEEDED

    def record_failure(self, job_id: int, code: str, message: str) -> JobState | None:
        """Mark a running job failed with an error code; its shape or collection fails too.

        A collection whose words could not be trained fails, and so do the
        uploads waiting for it (they could never run).
        """
        with transaction(self._sessions) as session:
            job = self._claimed(session, job_id)
            if job is None:
                return None
            _finish(job, JobState.FAILED, {"code": code, "message": message})
            if job.kind == JobKind.VOCABULARY:
                _fail_collection(session, job.collection_id, message)
                record_change(session, self.me.id, job.collection_id)
            elif job.shape_id is not None and job.kind != JobKind.REDESCRIBE:  # keeps its vector
                shape = session.get(Shape, job.shape_id)
                if shape is not None:
                    shape.state, shape.error = ShapeState.FAILED, message
            vocabulary = job.kind == JobKind.VOCABULARY
        if vocabulary:
            self._catalog.invalidate()
        return JobState.FAILED


UPLOADS_LOCK = 0x76686B73
"""Number of the PostgreSQL advisory lock that stands for the upload lock ("vhks")."""

REINDEX_SEED = 0
"""Seed of a re-index's fit (the same samples give the same words)."""


SAMPLE_COLUMNS = (
    Feature.shape_id,
    Feature.sample_descriptors,
    Feature.sample_weights,
    Feature.sample_size,
    Feature.descriptor_dim,
    Feature.boundary_descriptors,
    Feature.boundary_weights,
    Feature.boundary_size,
    Feature.parts,
)
"""The columns of a :class:`ShapeSample`, in its field order."""


def _samples(session: Session, collection_id: int):
    rows = session.execute(select(*SAMPLE_COLUMNS).where(Feature.collection_id == collection_id))
    for row in rows:
        yield _with_boundary_size(ShapeSample(*row))


def _sample_of(feature: Feature) -> ShapeSample:
    return _with_boundary_size(
        ShapeSample(*(getattr(feature, column.key) for column in SAMPLE_COLUMNS))
    )


def _with_boundary_size(sample: ShapeSample) -> ShapeSample:
    return replace(sample, boundary_size=sample.boundary_size or 0)


def _known_recipe(name: str) -> Recipe:
    try:
        return get_recipe(name)
    except ConfigError as exc:
        raise ServiceError("validation_error", str(exc), {"field": "recipe"}) from None


def _job_recipe(job: Job, collection: Collection) -> str:
    """The recipe a re-index job switches to (the collection's own when it names none)."""
    return (job.options or {}).get("recipe") or recipe_name(collection.config)


def _unserved(session: Session, collection_id: int, recipe: Recipe) -> list[int]:
    """Indexed shapes whose stored samples lack what ``recipe`` needs, by id.

    An ingest stores the boundary sample and the parts together, so a shape
    without a boundary sample was described before recipes, and one whose parts
    do not name a part was described before that part existed. Only ids are read:
    a part's name is looked for in the parts' JSON text, where only keys are strings.
    """
    if not recipe.needs_boundary and not recipe.global_parts:
        return []
    parts_text = cast(Feature.parts, String)
    lacking = [
        Feature.boundary_descriptors.is_(None),
        Feature.parts.is_(None),
        *(~parts_text.like(f'%"{name}"%') for name in recipe.global_parts),
    ]
    query = select(Feature.shape_id).where(Feature.collection_id == collection_id, or_(*lacking))
    return list(session.scalars(query.order_by(Feature.shape_id)))


def _unservable(task: ReindexTask) -> dict | None:
    """The error of a re-index some of whose shapes still cannot serve its recipe."""
    recipe = get_recipe(task.recipe)
    missing = [sample.shape_id for sample in task.samples if not sample.serves(recipe)]
    if not missing:
        return None
    message = (
        f"{len(missing)} shape(s) have no stored samples for recipe {recipe.name!r} and could "
        "not be described again from their files; the collection keeps its vectors"
    )
    return {"code": "recipe_unserved", "message": message, "shape_ids": missing[:100]}


def _earlier_redescribes():
    """Redescribe jobs of the same collection queued or running before a job (a re-index)."""
    earlier = aliased(Job)
    return select(earlier.id).where(
        earlier.collection_id == Job.collection_id,
        earlier.kind == JobKind.REDESCRIBE,
        earlier.state.in_((JobState.QUEUED, JobState.RUNNING)),
        earlier.id < Job.id,
    )


def _insert(session: Session, collection: Collection, digest: str, upload: Upload) -> Accepted:
    shape = Shape(
        id=next_id(session, Shape),
        collection_id=collection.id,
        sha256=digest,
        name=upload.name,
        external_id=upload.external_id,
        format=upload.file_type,
        size_bytes=len(upload.data),
        metadata_=upload.metadata,
        state=ShapeState.PENDING,
    )
    session.add(shape)
    session.flush()
    return Accepted(shape, _queue_ingest(session, shape), "created")


def _queue_ingest(session: Session, shape: Shape) -> Job:
    job = Job(
        id=next_id(session, Job),
        kind=JobKind.INGEST,
        collection_id=shape.collection_id,
        shape_id=shape.id,
        state=JobState.QUEUED,
    )
    session.add(job)
    session.flush()
    return job


def _existing(session: Session, shape: Shape) -> Accepted:
    if shape.state != ShapeState.FAILED:
        return Accepted(shape, latest_job(session, shape.id), "existing")
    shape.state, shape.error = ShapeState.PENDING, None
    return Accepted(shape, _queue_ingest(session, shape), "requeued")


def _ignored(shape: Shape, upload: Upload) -> list[str]:
    """What an upload of bytes already stored gave differently from the stored shape."""
    ignored = []
    if upload.metadata_given and upload.metadata != (shape.metadata_ or {}):
        ignored.append("metadata")
    if upload.external_id is not None and upload.external_id != shape.external_id:
        ignored.append("external_id")
    return ignored


def _check_external_id(session: Session, collection: Collection, external_id: str) -> None:
    clash = shape_with(session, collection.id, external_id=external_id)
    if clash is not None:
        raise ServiceError(
            "external_id_exists",
            f"shape {clash.id} of collection {collection.name!r} has external_id {external_id!r}",
            {"shape_id": clash.id},
        )


def _store_result(session: Session, shape: Shape, result: IngestResult) -> None:
    session.merge(
        Feature(
            shape_id=shape.id,
            collection_id=shape.collection_id,
            bag=result.bag,
            dim=result.dim,
            sample_descriptors=result.sample_descriptors,
            sample_weights=result.sample_weights,
            sample_size=result.sample_size,
            descriptor_dim=result.descriptor_dim,
            boundary_descriptors=result.boundary_descriptors,
            boundary_weights=result.boundary_weights,
            boundary_size=result.boundary_size if result.boundary_descriptors else None,
            parts=result.parts,
        )
    )
    session.merge(
        Picture(shape_id=shape.id, thumbnail=result.thumbnail, view_mesh=result.view_mesh)
    )
    shape.state, shape.error, shape.indexed_at = ShapeState.INDEXED, None, utcnow()
    shape.geometry, shape.description = result.geometry, result.description


def _lock_collection(session: Session, collection_id: int, exclusive: bool) -> None:
    """Lock a collection's row (PostgreSQL; SQLite serializes writers anyway).

    ``exclusive`` (a re-index storing its words) takes ``FOR NO KEY UPDATE``; a
    write that must not interleave with it (an ingest, a delete) takes ``FOR SHARE``.
    Neither blocks the inserts whose foreign keys name the collection.
    """
    lock = {"key_share": True} if exclusive else {"read": True}
    session.execute(
        select(Collection.id).where(Collection.id == collection_id).with_for_update(**lock)
    ).all()


def _fail_collection(session: Session, collection_id: int, reason: str) -> None:
    collection = session.get(Collection, collection_id)
    if collection is None:
        return
    collection.state = CollectionState.FAILED
    error = {
        "code": "collection_failed",
        "message": f"the collection's vocabulary could not be trained: {reason}",
    }
    waiting = session.scalars(
        select(Job).where(Job.collection_id == collection_id, Job.state == JobState.QUEUED)
    )
    for job in waiting:
        _finish(job, JobState.FAILED, error)
        shape = session.get(Shape, job.shape_id) if job.shape_id is not None else None
        if shape is not None:
            shape.state, shape.error = ShapeState.FAILED, error["message"]


def _finish(job: Job, state: JobState, error: dict | None) -> None:
    job.state, job.error, job.finished_at = state, error, utcnow()
    if job.started_at is not None and job.seconds is None:
        job.seconds = (job.finished_at - aware(job.started_at)).total_seconds()
