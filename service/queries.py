"""Reads of collections, shapes and jobs that several routes and the lifecycle share."""

from __future__ import annotations

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from service.db.models import Collection, Job, Shape
from service.errors import ServiceError, not_found
from service.states import ShapeState


def find_collection(session: Session, name: str) -> Collection:
    """The collection called ``name``.

    Raises
    ------
    ServiceError
        ``collection_not_found``.
    """
    collection = session.scalars(select(Collection).where(Collection.name == name)).first()
    if collection is None:
        raise not_found("collection", name)
    return collection


def find_shape(session: Session, collection_name: str, shape_id: int) -> Shape:
    """Shape ``shape_id`` of the collection called ``collection_name``.

    Raises
    ------
    ServiceError
        ``collection_not_found`` or ``shape_not_found``.
    """
    collection = find_collection(session, collection_name)
    shape = session.get(Shape, shape_id)
    if shape is None or shape.collection_id != collection.id:
        raise not_found("shape", shape_id)
    return shape


def latest_job(session: Session, shape_id: int) -> Job | None:
    """The newest job of a shape."""
    return session.scalars(
        select(Job).where(Job.shape_id == shape_id).order_by(Job.id.desc()).limit(1)
    ).first()


def shape_counts(session: Session, collection_ids: list[int]) -> dict[int, dict[str, int]]:
    """Shapes per state of each collection, by collection id."""
    rows = session.execute(
        select(Shape.collection_id, Shape.state, func.count())
        .where(Shape.collection_id.in_(collection_ids))
        .group_by(Shape.collection_id, Shape.state)
    ).all()
    counts: dict[int, dict[str, int]] = {cid: {} for cid in collection_ids}
    for collection_id, state, count in rows:
        counts[collection_id][state] = count
    return counts


def shape_by_external_id(session: Session, collection_name: str, external_id: str) -> Shape:
    """The shape of ``external_id`` in the collection called ``collection_name``.

    Raises
    ------
    ServiceError
        ``collection_not_found`` or ``shape_not_found``.
    """
    collection = find_collection(session, collection_name)
    shape = shape_with(session, collection.id, external_id=external_id)
    if shape is None:
        raise ServiceError("shape_not_found", f"no shape with external_id {external_id!r}")
    return shape


def shape_with(
    session: Session,
    collection_id: int,
    *,
    external_id: str | None = None,
    sha256: str | None = None,
) -> Shape | None:
    """The shape of a collection with this external id, or with these bytes (by digest)."""
    query = select(Shape).where(Shape.collection_id == collection_id)
    if external_id is not None:
        query = query.where(Shape.external_id == external_id)
    if sha256 is not None:
        query = query.where(Shape.sha256 == sha256)
    return session.scalars(query.limit(1)).first()


def shapes_after(
    session: Session,
    collection_id: int,
    after: int,
    state: ShapeState | None,
    limit: int,
    external_id: str | None = None,
) -> list[Shape]:
    """Up to ``limit`` shapes of a collection with ids above ``after``, by id."""
    query = select(Shape).where(Shape.collection_id == collection_id, Shape.id > after)
    if state is not None:
        query = query.where(Shape.state == state)
    if external_id is not None:
        query = query.where(Shape.external_id == external_id)
    return list(session.scalars(query.order_by(Shape.id).limit(limit)))
