"""An in-memory view of the collections, so that a search reads no database row.

Every change of a collection (create, delete, vocabulary trained) happens in
this process and calls :meth:`Catalog.invalidate`.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.orm import Session, sessionmaker

from service.db.models import Collection
from service.errors import not_found


@dataclass(frozen=True)
class CollectionInfo:
    """What a search needs of a collection."""

    id: int
    name: str
    state: str
    config: dict
    vocabulary: bytes | None


class Catalog:
    """Collections by name, read once from the database until invalidated."""

    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self._sessions = sessions
        self._lock = threading.Lock()
        self._by_name: dict[str, CollectionInfo] | None = None

    def get(self, name: str) -> CollectionInfo:
        """The collection called ``name``, or a 404 :class:`~service.errors.ServiceError`."""
        with self._lock:
            if self._by_name is None:
                self._by_name = self._read()
            info = self._by_name.get(name)
        if info is None:
            raise not_found("collection", name)
        return info

    def invalidate(self) -> None:
        """Forget the cached view (after any change of a collection)."""
        with self._lock:
            self._by_name = None

    def _read(self) -> dict[str, CollectionInfo]:
        with self._sessions() as session:
            rows = session.scalars(select(Collection)).all()
            return {
                c.name: CollectionInfo(c.id, c.name, c.state, c.config, c.vocabulary) for c in rows
            }
