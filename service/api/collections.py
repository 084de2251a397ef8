"""Collections: create, list, show, delete."""

from __future__ import annotations

from fastapi import APIRouter, Response
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy import select

from service.config import RecipeName
from service.context import ServicesDep, WriteAccess
from service.db.models import Collection
from service.queries import find_collection, shape_counts
from service.schemas import CollectionCreate, CollectionList, CollectionOut, ErrorBody, JobOut

router = APIRouter(prefix="/v1/collections", tags=["collections"])
ERRORS = {404: {"model": ErrorBody}, 409: {"model": ErrorBody}, 422: {"model": ErrorBody}}


@router.post("", status_code=201, response_model=CollectionOut, responses=ERRORS)
def create_collection(
    body: CollectionCreate, services: ServicesDep, _auth: None = WriteAccess
) -> CollectionOut:
    """Create a collection; its config fixes how its shapes are described.

    With the default vocabulary the collection is ready at once; a
    ``synthetic`` vocabulary is trained by a job first (state ``preparing``).
    """
    created = services.lifecycle.create_collection(body.name, body.config)
    return CollectionOut.build(created.collection, created.counts)


@router.get("", response_model=CollectionList)
def list_collections(services: ServicesDep) -> CollectionList:
    """All collections, by name."""
    with services.sessions() as session:
        collections = session.scalars(select(Collection).order_by(Collection.name)).all()
        counts = shape_counts(session, [c.id for c in collections])
        return CollectionList(items=[CollectionOut.build(c, counts[c.id]) for c in collections])


@router.get("/{name}", response_model=CollectionOut, responses=ERRORS)
def get_collection(name: str, services: ServicesDep) -> CollectionOut:
    """A collection's config, shape counts by state and vocabulary."""
    with services.sessions() as session:
        collection = find_collection(session, name)
        return CollectionOut.build(
            collection, shape_counts(session, [collection.id])[collection.id]
        )


class ReindexRequest(BaseModel):
    """What a re-index changes besides the words (all optional)."""

    model_config = ConfigDict(extra="forbid")

    recipe: RecipeName | None = Field(
        None,
        description="descriptor recipe of the new vectors (vhks.recipe); the collection "
        "keeps it. Omitted: the collection's own",
    )


class ReindexAccepted(BaseModel):
    """The job that re-indexes the collection (poll ``GET /v1/jobs/{id}``)."""

    job: JobOut
    redescribe: int = Field(
        0,
        description="shapes described again from their stored files before the re-index "
        "runs (their samples cannot serve the recipe); 0 when every sample can",
    )


@router.post(
    "/{name}/vocabulary", status_code=202, response_model=ReindexAccepted, responses=ERRORS
)
def reindex_collection(
    name: str,
    services: ServicesDep,
    body: ReindexRequest | None = None,
    _auth: None = WriteAccess,
) -> JSONResponse:
    """Fit words to the collection's own descriptor samples and re-encode every shape.

    Each shape's stored samples are encoded with the new words into a vector of
    the collection's recipe, or of the ``recipe`` the body names (the collection
    keeps it), and the index is swapped at once when the job ends (searches use
    the old vectors meanwhile). Shapes stored before recipes lack what a recipe
    other than ``bag`` needs: they are described again from their stored files
    first (``redescribe`` counts them). 409 while another re-index is queued or
    running.
    """
    started = services.lifecycle.start_reindex(name, body.recipe if body else None)
    job = started.job
    accepted = ReindexAccepted(job=JobOut.build(job, name), redescribe=started.redescribe)
    body = accepted.model_dump(mode="json")
    return JSONResponse(body, status_code=202, headers={"Location": f"/v1/jobs/{job.id}"})


@router.delete("/{name}", status_code=204, responses=ERRORS)
def delete_collection(name: str, services: ServicesDep, _auth: None = WriteAccess) -> Response:
    """Delete a collection with its shapes, features, jobs and unshared mesh files."""
    services.lifecycle.delete_collection(name)
    return Response(status_code=204)
