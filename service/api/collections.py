"""Collections: create, list, show, delete."""

from __future__ import annotations

from fastapi import APIRouter, Response
from sqlalchemy import func, select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from service.context import ServicesDep, WriteAccess
from service.db.models import Collection, Job, Shape
from service.db.session import transaction
from service.errors import ApiError
from service.ingest import find_collection
from service.schemas import CollectionCreate, CollectionList, CollectionOut, ErrorBody
from service.vocabularies import install_default_vocabulary

router = APIRouter(prefix="/v1/collections", tags=["collections"])
ERRORS = {404: {"model": ErrorBody}, 409: {"model": ErrorBody}, 422: {"model": ErrorBody}}


def _counts(session: Session, collection_ids: list[int]) -> dict[int, dict[str, int]]:
    rows = session.execute(
        select(Shape.collection_id, Shape.state, func.count())
        .where(Shape.collection_id.in_(collection_ids))
        .group_by(Shape.collection_id, Shape.state)
    ).all()
    counts: dict[int, dict[str, int]] = {cid: {} for cid in collection_ids}
    for collection_id, state, count in rows:
        counts[collection_id][state] = count
    return counts


def _out(session: Session, collection: Collection) -> CollectionOut:
    return CollectionOut.build(collection, _counts(session, [collection.id])[collection.id])


@router.post("", status_code=201, response_model=CollectionOut, responses=ERRORS)
def create_collection(
    body: CollectionCreate, services: ServicesDep, _auth: None = WriteAccess
) -> CollectionOut:
    """Create a collection; its config fixes how its shapes are described.

    With the default vocabulary the collection is ready at once; a
    ``synthetic`` vocabulary is trained by a job first (state ``preparing``).
    """
    try:
        out = _create(services, body)
    except IntegrityError:  # created by a concurrent request
        raise ApiError(409, "collection_exists", f"collection {body.name!r} exists") from None
    services.catalog.invalidate()
    services.queue.wake()
    return out


def _create(services, body: CollectionCreate) -> CollectionOut:
    with transaction(services.sessions) as session:
        if session.scalars(select(Collection.id).where(Collection.name == body.name)).first():
            raise ApiError(409, "collection_exists", f"collection {body.name!r} exists")
        config = body.config.model_dump()
        collection = Collection(name=body.name, config=config, state="preparing")
        session.add(collection)
        session.flush()
        if body.config.vocabulary == "default":
            install_default_vocabulary(collection)
        else:
            session.add(Job(kind="vocabulary", collection_id=collection.id, state="queued"))
        return _out(session, collection)


@router.get("", response_model=CollectionList)
def list_collections(services: ServicesDep) -> CollectionList:
    """All collections, by name."""
    with services.sessions() as session:
        collections = session.scalars(select(Collection).order_by(Collection.name)).all()
        counts = _counts(session, [c.id for c in collections])
        return CollectionList(items=[CollectionOut.build(c, counts[c.id]) for c in collections])


@router.get("/{name}", response_model=CollectionOut, responses=ERRORS)
def get_collection(name: str, services: ServicesDep) -> CollectionOut:
    """A collection's config, shape counts by state and vocabulary."""
    with services.sessions() as session:
        return _out(session, find_collection(session, name))


@router.delete("/{name}", status_code=204, responses=ERRORS)
def delete_collection(name: str, services: ServicesDep, _auth: None = WriteAccess) -> Response:
    """Delete a collection with its shapes, features, jobs and unshared mesh files."""
    with services.uploads, services.indexes.changes:
        _delete_collection(services, name)
    return Response(status_code=204)


def _delete_collection(services, name: str) -> None:
    with transaction(services.sessions) as session:
        collection = find_collection(session, name)
        digests = set(
            session.scalars(select(Shape.sha256).where(Shape.collection_id == collection.id))
        )
        collection_id = collection.id
        session.delete(collection)
        session.flush()
        shared = set(session.scalars(select(Shape.sha256).where(Shape.sha256.in_(digests))))
    services.catalog.invalidate()
    services.indexes.drop(collection_id)
    for digest in digests - shared:
        services.blobs.delete(digest)
