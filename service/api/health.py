"""Liveness, readiness and Prometheus metrics."""

from __future__ import annotations

from fastapi import APIRouter, Response
from fastapi.responses import JSONResponse
from sqlalchemy import func, select

from service.context import ServicesDep
from service.db.models import Change, Collection, Job, Replica
from service.db.session import database_writable
from service.states import JobState

router = APIRouter(tags=["health"])


@router.get("/healthz")
def healthz() -> dict:
    """200 while the process serves requests."""
    return {"status": "ok"}


@router.get("/readyz")
def readyz(services: ServicesDep) -> JSONResponse:
    """200 once the indexes are loaded and follow the other replicas' changes, the dispatcher
    runs, and the database and file store take writes."""
    checks = {
        "indexes": services.indexes.loaded,
        "changes": services.follower.caught_up,
        "dispatcher": services.queue.alive and services.queue.healthy,
        "database": database_writable(services.engine),
        "storage": services.blobs.probe(),
    }
    ready = all(checks.values())
    body = {"status": "ready" if ready else "not_ready", "checks": checks}
    return JSONResponse(body, status_code=200 if ready else 503)


@router.get("/metrics", response_class=Response)
def metrics(services: ServicesDep) -> Response:
    """Prometheus text exposition: requests, latencies, jobs, index sizes, replica lag."""
    metrics = services.metrics
    with services.sessions() as session:
        jobs = dict(session.execute(select(Job.state, func.count()).group_by(Job.state)).all())
        names = dict(session.execute(select(Collection.id, Collection.name)).all())
        newest = session.scalar(select(func.coalesce(func.max(Change.id), 0)))
        replicas = session.scalar(select(func.count()).select_from(Replica))
    metrics.change_lag.set(max(newest - services.follower.applied, 0))
    metrics.replicas.set(replicas)
    for state in JobState:
        metrics.jobs.labels(state=state).set(jobs.get(state, 0))
    metrics.indexed.clear()  # collections deleted since the last scrape drop out
    for collection_id, size in services.indexes.sizes().items():
        if collection_id in names:
            metrics.indexed.labels(collection=names[collection_id]).set(size)
    return Response(metrics.render(), media_type="text/plain; version=0.0.4; charset=utf-8")
