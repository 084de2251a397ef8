"""Engine and sessions: SQLite in WAL mode with a busy timeout and foreign keys."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, case, create_engine, event, func, select, update
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

from service.db.models import IdSequence
from service.errors import ServiceError

BUSY_TIMEOUT_MS = 30_000


def make_engine(url: str) -> Engine:
    """Create an engine; SQLite files get WAL, a busy timeout and foreign keys.

    Parameters
    ----------
    url : str
        SQLAlchemy database URL.
    """
    parsed = make_url(url)
    if not parsed.get_backend_name() == "sqlite":
        return create_engine(url, pool_pre_ping=True)
    if parsed.database and parsed.database != ":memory:":
        Path(parsed.database).parent.mkdir(parents=True, exist_ok=True)
    engine = create_engine(
        url, connect_args={"check_same_thread": False, "timeout": BUSY_TIMEOUT_MS / 1000}
    )

    @event.listens_for(engine, "connect")
    def _configure(dbapi_connection, _record) -> None:
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute(f"PRAGMA busy_timeout={BUSY_TIMEOUT_MS}")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.close()

    return engine


def make_session_factory(engine: Engine) -> sessionmaker[Session]:
    """Sessions that keep loaded attributes after commit (replies are built after it)."""
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def transaction(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session whose work is committed on success and rolled back on error."""
    with factory() as session, session.begin():
        yield session


def database_error(exc: Exception) -> ServiceError:
    """The error of a database operation that failed for reasons of the store, not the request."""
    text = str(getattr(exc, "orig", exc)).lower()
    if "disk is full" in text or "no space" in text:
        return ServiceError("storage_full", "the service's disk is full; nothing was stored")
    if "locked" in text or "busy" in text:
        return ServiceError("unavailable", "the database is busy; retry")
    return ServiceError("storage_unavailable", "the service could not use its database; retry")


def database_writable(engine: Engine) -> bool:
    """Whether the database answers and would take a write (SQLite: its write lock)."""
    try:
        with engine.connect() as connection:
            if engine.dialect.name == "sqlite":
                connection.exec_driver_sql("BEGIN IMMEDIATE")
                connection.exec_driver_sql("ROLLBACK")
            else:
                connection.exec_driver_sql("SELECT 1")
    except Exception:
        return False
    return True


def next_id(session: Session, model: type) -> int:
    """A new id for a row of ``model``'s table, larger than any id it ever had.

    One ``UPDATE`` takes the table's write lock and moves the sequence past both
    its last value and the table's largest id (rows written before the sequence
    existed), so concurrent writers never get the same id.
    """
    return reserve_ids(session, model, 1)[0]


def reserve_ids(session: Session, model: type, count: int) -> range:
    """``count`` new consecutive ids for rows of ``model``'s table, in one ``UPDATE``.

    See [`next_id`][service.db.session.next_id]; many rows of one write cost one
    statement instead of one each.
    """
    table = model.__tablename__
    largest = select(func.coalesce(func.max(model.id), 0)).scalar_subquery()
    moved = case((IdSequence.last > largest, IdSequence.last), else_=largest) + count
    session.execute(update(IdSequence).where(IdSequence.name == table).values(last=moved))
    value = session.scalar(select(IdSequence.last).where(IdSequence.name == table))
    if value is None:  # a table the migration did not seed
        value = (session.scalar(select(func.max(model.id))) or 0) + count
        session.add(IdSequence(name=table, last=value))
        session.flush()
    return range(int(value) - count + 1, int(value) + 1)
