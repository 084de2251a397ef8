"""What request handlers share: settings, database, blobs, indexes, jobs, metrics."""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Header, Request
from sqlalchemy import Engine
from sqlalchemy.orm import Session, sessionmaker

from service.blobs import BlobStore
from service.catalog import Catalog
from service.errors import ServiceError
from service.index import IndexRegistry
from service.jobs import JobQueue
from service.lifecycle import Lifecycle
from service.metrics import Metrics
from service.middleware import key_matches, presented_key
from service.replicas import ChangeFollower
from service.settings import Settings


@dataclass
class Services:
    """The long-lived objects of one app instance."""

    settings: Settings
    engine: Engine
    sessions: sessionmaker[Session]
    blobs: BlobStore
    indexes: IndexRegistry
    catalog: Catalog
    lifecycle: Lifecycle
    queue: JobQueue
    metrics: Metrics
    follower: ChangeFollower
    waiting: threading.BoundedSemaphore | None = None
    """Request threads allowed to block on a worker at once (``max_waiting``)."""

    def __post_init__(self) -> None:
        if self.waiting is None:
            self.waiting = threading.BoundedSemaphore(self.settings.max_waiting)


def get_services(request: Request) -> Services:
    """The app's :class:`Services` (set by the lifespan)."""
    return request.app.state.services


ServicesDep = Annotated[Services, Depends(get_services)]


def require_api_key(
    services: ServicesDep,
    authorization: Annotated[str | None, Header()] = None,
    x_api_key: Annotated[str | None, Header()] = None,
) -> None:
    """Reject a write without the configured key (when one is configured).

    :class:`~service.middleware.ApiKeyGuard` refuses such requests before their
    body is read; this dependency documents the headers and guards the route too.
    """
    expected = services.settings.api_key
    if expected is None:
        return
    if not key_matches(presented_key(authorization, x_api_key), expected.get_secret_value()):
        raise ServiceError(
            "unauthorized", "this request needs 'Authorization: Bearer <VHKS_API_KEY>'"
        )


WriteAccess = Depends(require_api_key)
