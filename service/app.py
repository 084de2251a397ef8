"""The ASGI app: :func:`create_app` wires settings, database, indexes and the job queue."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.staticfiles import StaticFiles

from service.api import collections, health, jobs, page, search, shapes, snapshots
from service.api.handlers import install_handlers
from service.api.openapi import install_openapi, operation_id
from service.blobs import BlobStore
from service.catalog import Catalog
from service.context import Services
from service.db import migrate
from service.db.session import make_engine, make_session_factory
from service.executor import DaskExecutor, ProcessExecutor
from service.index import IndexRegistry
from service.jobs import JobQueue
from service.lifecycle import Lifecycle
from service.metrics import Metrics
from service.middleware import ApiKeyGuard, BodyLimit, RequestContext, RequestMetrics
from service.replicas import ChangeFollower, ReplicaIdentity
from service.settings import Settings
from vhks import __version__
from vhks.errors import ConfigError

logger = logging.getLogger(__name__)


def _executors(settings: Settings) -> tuple:
    """Where jobs run, and where searches by file and upload checks run."""
    if settings.executor == "dask":
        if not settings.dask_scheduler:
            raise ConfigError("VHKS_EXECUTOR=dask needs VHKS_DASK_SCHEDULER (tcp://host:8786)")
        jobs = DaskExecutor(settings.dask_scheduler)
        queries = DaskExecutor(settings.dask_scheduler, settings.query_workers)
        return jobs, queries
    jobs = ProcessExecutor(settings.workers, settings.job_memory_mb)
    return jobs, ProcessExecutor(settings.query_workers, settings.job_memory_mb)


def _start(settings: Settings, metrics: Metrics) -> Services:
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    migrate.upgrade(settings.sqlalchemy_url)
    engine = make_engine(settings.sqlalchemy_url)
    sessions = make_session_factory(engine)
    blobs = BlobStore(settings.blob_dir)
    indexes = IndexRegistry(settings.search_threads, settings.search_codes_from)
    catalog = Catalog(sessions)
    me = ReplicaIdentity()
    lifecycle = Lifecycle(sessions, blobs, indexes, catalog, me, engine)
    follower = ChangeFollower(
        sessions,
        indexes,
        catalog,
        me,
        interval_s=settings.follow_interval_s,
        retention_s=settings.change_retention_s,
        on_orphans=lambda: lifecycle.requeue_orphans(settings.replica_lease_s),
        lease_s=settings.replica_lease_s,
    )
    executor, query_executor = _executors(settings)
    queue = JobQueue(sessions, executor, query_executor, lifecycle, settings, metrics)
    services = Services(
        settings, engine, sessions, blobs, indexes, catalog, lifecycle, queue, metrics, follower
    )
    follower.register()  # before the load: what commits during it is applied after
    lifecycle.install_missing_vocabularies()
    with sessions() as session:
        indexes.load(session)
    follower.start()
    queue.start()
    return services


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the service.

    Parameters
    ----------
    settings : Settings, optional
        Defaults to the ``VHKS_*`` environment.

    Returns
    -------
    FastAPI
        The app; its lifespan migrates the database, loads the indexes and
        starts the worker pool.
    """
    settings = settings or Settings()
    metrics = Metrics()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        services = _start(settings, metrics)
        app.state.services = services
        logger.info("vhks service ready: data in %s", settings.data_dir)
        try:
            yield
        finally:
            services.queue.stop()
            services.follower.stop()
            services.engine.dispose()

    app = FastAPI(
        title="vhks",
        version=__version__,
        summary="Shape search by volumetric heat kernel signatures",
        description="Upload meshes into collections, then find the stored shapes nearest "
        "to a mesh, a stored shape or a bag of features. Errors share one envelope "
        "(`ErrorBody`); writes and searches by file need the API key when one is set.",
        lifespan=lifespan,
        generate_unique_id_function=operation_id,
        docs_url=None,  # served by service.api.page from the package: no internet needed
    )
    install_handlers(app)
    install_openapi(app)
    app.include_router(page.router)
    app.mount("/static", StaticFiles(packages=[("service", "static")]), name="static")
    routers = (health, collections, shapes, search, jobs, snapshots)
    for module in routers:
        app.include_router(module.router)
    # outermost last: metrics see every reply; CORS headers go on the guards' replies too
    app.add_middleware(BodyLimit, settings=settings)
    app.add_middleware(ApiKeyGuard, settings=settings)
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_origins,
            allow_methods=["*"],
            allow_headers=["*"],
            expose_headers=["Location"],
        )
    app.add_middleware(RequestMetrics, metrics=metrics)
    app.add_middleware(RequestContext)
    return app
