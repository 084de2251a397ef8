"""Reads of collections, shapes and jobs that several routes and the lifecycle share."""

from __future__ import annotations

import re

import numpy as np
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from service.db.models import Collection, Job, Shape
from service.errors import ServiceError, not_found
from service.states import ShapeState

FILTER_KEY = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")
"""A metadata key a search filter may name."""
MAX_FILTER_INT = 2**63 - 1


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
    shape = session.scalars(
        select(Shape).where(Shape.collection_id == collection.id, Shape.external_id == external_id)
    ).first()
    if shape is None:
        raise ServiceError("shape_not_found", f"no shape with external_id {external_id!r}")
    return shape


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


def indexed_ids_matching(session: Session, collection_id: int, conditions: dict) -> np.ndarray:
    """Ids of the indexed shapes whose metadata equals every ``key: value`` of ``conditions``.

    Returns
    -------
    np.ndarray of int64, shape (n,)

    Raises
    ------
    ServiceError
        ``validation_error`` for a key that is not a plain name or an integer
        out of the 64-bit range.
    """
    query = select(Shape.id).where(
        Shape.collection_id == collection_id, Shape.state == ShapeState.INDEXED
    )
    for key, value in conditions.items():
        if not FILTER_KEY.match(key):
            raise ServiceError("validation_error", f"filter key {key!r} is not a plain name")
        path = f'$."{key}"'
        extracted = func.json_extract(Shape.metadata_, path)
        if isinstance(value, int) and not isinstance(value, bool) and abs(value) > MAX_FILTER_INT:
            raise ServiceError("validation_error", f"filter value of {key!r} is out of range")
        if value is None:
            query = query.where(extracted.is_(None))
        elif isinstance(value, bool):
            query = query.where(func.json_type(Shape.metadata_, path) == str(value).lower())
        else:
            query = query.where(extracted == value)
    return np.fromiter(session.scalars(query), dtype=np.int64)
