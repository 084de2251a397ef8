"""Several ``vhks serve`` replicas over one database: each follows the others' changes.

Every replica holds its own in-memory indexes and catalog. A write that changes
what searches see commits a row of ``changes`` in its own transaction
(:func:`record_change`); the :class:`ChangeFollower` of every other replica polls
those rows and brings its indexes to the stored state of each shape or
collection they name. Following by state, not by replaying operations, makes
applying a change twice or late harmless.

The follower also keeps this replica's row of ``replicas`` fresh (its
heartbeat), so that the jobs of a replica that died go back to the queue
(:meth:`~service.lifecycle.Lifecycle.requeue_orphans`) and no live one's do.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
import uuid
from dataclasses import dataclass, field
from datetime import datetime, timedelta

import numpy as np
from sqlalchemy import Engine, delete, func, select, text
from sqlalchemy.orm import Session, sessionmaker

from service.catalog import Catalog
from service.db.models import Change, Collection, Feature, Replica, Shape, aware, utcnow
from service.db.session import next_id, transaction
from service.index import IndexRegistry, ShapeCard

logger = logging.getLogger(__name__)

BATCH = 1000
"""Changes read per poll."""
HEARTBEAT_S = 1.0
"""How often a replica writes that it is alive."""
PRUNE_EVERY_S = 60.0
"""How often old changes are deleted."""


@dataclass(frozen=True)
class ReplicaIdentity:
    """Who a replica is: a new id per process, its host and pid."""

    id: str = field(default_factory=lambda: str(uuid.uuid4()))
    host: str = field(default_factory=socket.gethostname)
    pid: int = field(default_factory=os.getpid)


def record_change(
    session: Session, origin: str, collection_id: int, shape_id: int | None = None
) -> int:
    """Log, in the caller's transaction, that a shape's bag or card (or a collection) changed.

    Call it last in the transaction: the id's row lock is held until the commit.
    Returns the change's id; once the replica has applied the change to its own
    indexes it says so (:meth:`~service.index.IndexRegistry.applied_here`), and
    its follower skips it. A change whose local apply failed is followed like any.
    """
    change_id = next_id(session, Change)
    session.add(
        Change(
            id=change_id,
            collection_id=collection_id,
            shape_id=shape_id,
            origin=origin,
            created_at=utcnow(),
        )
    )
    session.flush()
    return change_id


def pid_alive(pid: int) -> bool:
    """Whether a process of this host has this pid."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # it exists, as another user
        return True
    return True


def is_dead(replica: Replica, me: ReplicaIdentity, lease_s: float, now: datetime) -> bool:
    """Whether a replica stopped: not seen for ``lease_s``, or its process on this host is gone."""
    if replica.id == me.id:
        return False
    if aware(replica.seen_at) < now - timedelta(seconds=lease_s):
        return True
    # a restarted container often reuses the pid of the process that crashed
    return replica.host == me.host and (replica.pid == me.pid or not pid_alive(replica.pid))


class SharedLock:
    """A re-entrant lock that every replica of one database honours.

    On PostgreSQL the outermost acquisition also takes a session-level advisory
    lock on its own connection; on SQLite, whose file one machine serves, the
    process lock is all there is.

    Parameters
    ----------
    engine : Engine
        The shared database.
    key : int
        The advisory lock's number.
    """

    def __init__(self, engine: Engine | None, key: int) -> None:
        self._engine = engine
        self._key = key
        self._local = threading.RLock()
        self._depth = 0
        self._connection = None

    def __enter__(self) -> SharedLock:
        self._local.acquire()
        if self._depth == 0 and self._engine is not None:
            if self._engine.dialect.name == "postgresql":
                connection = None
                try:  # autocommit: no idle transaction that a server timeout would end
                    connection = self._engine.connect().execution_options(
                        isolation_level="AUTOCOMMIT"
                    )
                    connection.execute(text("SELECT pg_advisory_lock(:key)"), {"key": self._key})
                except Exception:
                    if connection is not None:
                        connection.close()
                    self._local.release()
                    raise
                self._connection = connection
        self._depth += 1
        return self

    def __exit__(self, *_exc) -> None:
        self._depth -= 1
        try:
            if self._depth == 0 and self._connection is not None:
                connection, self._connection = self._connection, None
                try:
                    connection.execute(text("SELECT pg_advisory_unlock(:key)"), {"key": self._key})
                finally:
                    connection.close()  # a broken connection's lock ends with its session
        finally:
            self._local.release()


class ChangeFollower:
    """Applies the changes other replicas commit, and keeps this replica's heartbeat.

    Parameters
    ----------
    sessions : sessionmaker
        The shared database.
    indexes : IndexRegistry
        This replica's indexes.
    catalog : Catalog
        This replica's view of the collections.
    me : ReplicaIdentity
        This replica.
    interval_s : float
        Seconds between polls.
    retention_s : float
        Age after which changes are deleted; a replica further behind rebuilds its indexes.
    on_orphans : callable, optional
        Called every ``lease_s / 2`` to requeue the jobs of dead replicas.
    lease_s : float
        Seconds without a heartbeat after which a replica counts as dead.
    """

    def __init__(
        self,
        sessions: sessionmaker[Session],
        indexes: IndexRegistry,
        catalog: Catalog,
        me: ReplicaIdentity,
        interval_s: float = 0.25,
        retention_s: float = 3600.0,
        on_orphans=None,
        lease_s: float = 10.0,
    ) -> None:
        self._sessions = sessions
        self._indexes = indexes
        self._catalog = catalog
        self.me = me
        self.interval_s = interval_s
        self.retention_s = retention_s
        self.lease_s = lease_s
        self._on_orphans = on_orphans
        self.applied = 0
        """The last change id this replica's indexes include."""
        self._last_ok = 0.0
        self._last_prune = time.monotonic()
        self._last_orphans = 0.0
        self._stop = threading.Event()
        self._applied = threading.Condition()
        self._thread: threading.Thread | None = None
        self._heart: threading.Thread | None = None

    # -- life cycle -------------------------------------------------------------

    def register(self) -> None:
        """Record this replica and start from the newest change (call before loading)."""
        with transaction(self._sessions) as session:
            self.applied = session.scalar(select(func.coalesce(func.max(Change.id), 0)))
            session.add(Replica(id=self.me.id, host=self.me.host, pid=self.me.pid,
                                applied=self.applied))  # fmt: skip

    def start(self) -> None:
        """Catch up once, then follow in one thread and beat in another.

        The heartbeat has a thread of its own: a long apply (a large collection
        reloaded) must not make the other replicas count this one dead.
        """
        self.step()
        self.beat()
        self._thread = threading.Thread(target=self._loop, name="vhks-follower", daemon=True)
        self._thread.start()
        self._heart = threading.Thread(target=self._beating, name="vhks-heartbeat", daemon=True)
        self._heart.start()

    def stop(self) -> None:
        """Stop following and remove this replica's row (its jobs are free to others)."""
        self._stop.set()
        for thread in (self._thread, self._heart):
            if thread is not None:
                thread.join(timeout=10)
        try:
            with transaction(self._sessions) as session:
                session.execute(delete(Replica).where(Replica.id == self.me.id))
        except Exception:  # the database is down: the row expires with its lease
            logger.exception("could not remove replica %s", self.me.id)

    def wait_applied(self, timeout: float) -> bool:
        """Block until this replica's indexes include every change committed so far.

        Returns False when ``timeout`` seconds passed first.
        """
        with self._sessions() as session:
            newest = session.scalar(select(func.coalesce(func.max(Change.id), 0)))
        deadline = time.monotonic() + timeout
        with self._applied:
            while self.applied < newest:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._applied.wait(left)
        return True

    @property
    def caught_up(self) -> bool:
        """Whether the last poll succeeded recently and found nothing left to read."""
        return time.monotonic() - self._last_ok < max(2.0, 4 * self.interval_s)

    def _loop(self) -> None:
        while not self._stop.wait(self.interval_s):
            try:
                self.step()
            except Exception:  # keep following once the database is back
                logger.exception("following the other replicas' changes failed")

    def _beating(self) -> None:
        while not self._stop.wait(HEARTBEAT_S):
            try:
                self.beat()
            except Exception:  # the database is down: beat again once it is back
                logger.exception("could not write this replica's heartbeat")

    def beat(self) -> None:
        """Write this replica's heartbeat; every ``lease_s / 2`` requeue dead replicas' jobs."""
        with transaction(self._sessions) as session:
            session.merge(Replica(id=self.me.id, host=self.me.host, pid=self.me.pid,
                                  seen_at=utcnow(), applied=self.applied))  # fmt: skip
        now = time.monotonic()
        if self._on_orphans is not None and now - self._last_orphans >= self.lease_s / 2:
            self._on_orphans()
            self._last_orphans = now

    # -- one poll ---------------------------------------------------------------

    def step(self) -> int:
        """Apply every change committed since the last one applied; returns how many."""
        now = time.monotonic()
        applied = 0
        while True:
            with self._sessions() as session:
                rows = session.execute(
                    select(Change.id, Change.collection_id, Change.shape_id, Change.origin)
                    .where(Change.id > self.applied)
                    .order_by(Change.id)
                    .limit(BATCH)
                ).all()
                expected = list(range(self.applied + 1, self.applied + 1 + len(rows)))
                if [row.id for row in rows] != expected:  # some were pruned before we read them
                    logger.warning("replica fell behind the change log; rebuilding its indexes")
                    self._rebuild(session)
                elif rows:
                    self._apply(session, rows)
            if rows:
                with self._applied:
                    self.applied = rows[-1].id
                    self._applied.notify_all()
                applied += len(rows)
            if len(rows) < BATCH:
                break
        self._prune(now)
        self._last_ok = time.monotonic()
        return applied

    def _apply(self, session: Session, rows) -> None:
        # under the lock: a local write applies its own change before it lets go of it
        with self._indexes.changes:
            theirs = [r for r in rows if not self._indexes.take_applied_here(r.id)]
            collections = {r.collection_id for r in theirs if r.shape_id is None}
            shapes = {
                (r.collection_id, r.shape_id)
                for r in theirs
                if r.shape_id is not None and r.collection_id not in collections
            }
            for collection_id in sorted(collections):
                self._indexes.reload(session, collection_id)
            for collection_id, shape_id in sorted(shapes):
                self._follow_shape(session, collection_id, shape_id)
        if collections:
            self._catalog.invalidate()

    def _follow_shape(self, session: Session, collection_id: int, shape_id: int) -> None:
        row = session.execute(
            select(Feature.dim, Feature.bag, Shape.name, Shape.external_id, Shape.metadata_)
            .join(Shape, Shape.id == Feature.shape_id)
            .where(Feature.shape_id == shape_id)
        ).first()
        if row is None:
            self._indexes.remove(collection_id, [shape_id])
            return
        card = ShapeCard(row.name, row.external_id, row.metadata_ or {})
        bag = np.frombuffer(row.bag, dtype=np.float32)
        index = self._indexes.get(collection_id)
        held = index.vector(shape_id) if index is not None else None
        if held is not None and np.array_equal(held, bag):
            self._indexes.set_card(collection_id, shape_id, card)
        else:
            self._indexes.add(collection_id, shape_id, bag, card)

    def _rebuild(self, session: Session) -> None:
        with self._indexes.changes:
            known = set(self._indexes.sizes()) | set(session.scalars(select(Collection.id)))
            for collection_id in sorted(known):
                self._indexes.reload(session, collection_id)
        self._catalog.invalidate()

    def _prune(self, now: float) -> None:
        if now - self._last_prune >= PRUNE_EVERY_S:
            cutoff = utcnow() - timedelta(seconds=self.retention_s)
            with transaction(self._sessions) as session:
                newest = session.scalar(select(func.max(Change.id)))
                # the newest row stays: next_id continues from it
                old = delete(Change).where(Change.created_at < cutoff, Change.id != newest)
                session.execute(old)
            self._last_prune = now
