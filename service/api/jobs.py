"""Jobs: the state of an upload's indexing."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query
from pydantic import BaseModel
from sqlalchemy import select

from service.context import ServicesDep
from service.db.models import Collection, Job
from service.errors import not_found
from service.schemas import MAX_ID, ErrorBody, JobOut
from service.states import JobState

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])


class JobList(BaseModel):
    """The newest jobs, newest first."""

    items: list[JobOut]


@router.get("/{job_id}", response_model=JobOut, responses={404: {"model": ErrorBody}})
def get_job(job_id: Annotated[int, Path(ge=1, le=MAX_ID)], services: ServicesDep) -> JobOut:
    """One job: state, attempts, error and the shape it indexes."""
    with services.sessions() as session:
        row = session.execute(
            select(Job, Collection.name)
            .join(Collection, Collection.id == Job.collection_id)
            .where(Job.id == job_id)
        ).first()
    if row is None:
        raise not_found("job", job_id)
    return JobOut.build(*row)


@router.get("", response_model=JobList)
def list_jobs(
    services: ServicesDep,
    state: JobState | None = None,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
) -> JobList:
    """The newest jobs, optionally of one state."""
    query = select(Job, Collection.name).join(Collection, Collection.id == Job.collection_id)
    if state is not None:
        query = query.where(Job.state == state)
    with services.sessions() as session:
        rows = session.execute(query.order_by(Job.id.desc()).limit(limit)).all()
    return JobList(items=[JobOut.build(job, name) for job, name in rows])
