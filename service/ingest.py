"""Accepting a mesh into a collection: format, validation, idempotency, the durable job."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import PurePosixPath
from typing import Literal

from sqlalchemy import select
from sqlalchemy.orm import Session

from service.blobs import sha256_hex
from service.context import Services
from service.db.models import Collection, Job, Shape
from service.db.session import transaction
from service.errors import ApiError, not_found
from vhks.errors import MeshError
from vhks.mesh import SUPPORTED_FORMATS, MeshLimits, load_mesh_bytes, normalize_format

Outcome = Literal["created", "existing", "requeued"]


@dataclass
class Accepted:
    """An accepted upload: the shape, its latest job and what happened."""

    shape: Shape
    job: Job | None
    outcome: Outcome


def find_collection(session: Session, name: str) -> Collection:
    """The collection called ``name``, or a 404."""
    collection = session.scalars(select(Collection).where(Collection.name == name)).first()
    if collection is None:
        raise not_found("collection", name)
    return collection


def mesh_format(filename: str | None, explicit: str | None) -> str:
    """The format of an upload from ``format`` or the file name's extension (415 if neither)."""
    candidate = explicit or PurePosixPath(filename or "").suffix
    if not candidate:
        raise ApiError(
            415,
            "unsupported_format",
            "the file name has no extension; give the 'format' field "
            f"({', '.join(SUPPORTED_FORMATS)})",
        )
    try:
        return normalize_format(candidate)
    except MeshError as exc:
        raise ApiError(
            415, "unsupported_format", str(exc), {"supported": SUPPORTED_FORMATS}
        ) from None


def validate_mesh(data: bytes, file_type: str, max_bytes: int) -> None:
    """Parse the bytes as the worker will; 413 over the cap, 422 for a bad mesh."""
    if len(data) > max_bytes:
        raise ApiError(
            413, "payload_too_large", f"the file is {len(data)} bytes; the cap is {max_bytes}"
        )
    try:
        load_mesh_bytes(data, file_type, MeshLimits(max_bytes=max_bytes))
    except MeshError as exc:
        raise ApiError(422, "invalid_mesh", str(exc)) from None


def parse_metadata(text: str | None) -> dict:
    """The ``metadata`` form field: a JSON object (400 otherwise)."""
    if text is None or text.strip() == "":
        return {}
    try:
        value = json.loads(text, parse_constant=_reject_constant)
    except (json.JSONDecodeError, ValueError) as exc:
        raise ApiError(400, "invalid_metadata", f"metadata is not valid JSON: {exc}") from None
    if not isinstance(value, dict):
        raise ApiError(400, "invalid_metadata", "metadata must be a JSON object")
    return value


def _reject_constant(name: str) -> None:
    raise ValueError(f"{name} is not a JSON number")


def accept_mesh(
    services: Services,
    collection_name: str,
    data: bytes,
    name: str,
    file_type: str,
    external_id: str | None,
    metadata: dict,
) -> Accepted:
    """Store validated mesh bytes and queue their job, unless the collection has them.

    Identical bytes already in the collection give back the existing shape
    (its failed job, if any, is queued again). The blob is written before the
    database commit, so a recorded shape always has its file.
    """
    with services.uploads, transaction(services.sessions) as session:
        collection = find_collection(session, collection_name)
        if collection.state == "failed":
            raise ApiError(
                409, "collection_failed", f"collection {collection_name!r} has no vocabulary"
            )
        digest = sha256_hex(data)
        existing = session.scalars(
            select(Shape).where(Shape.collection_id == collection.id, Shape.sha256 == digest)
        ).first()
        if existing is not None:
            return _existing(session, existing)
        if external_id is not None:
            _check_external_id(session, collection, external_id)
        services.blobs.put(data)
        shape = Shape(
            collection_id=collection.id,
            sha256=digest,
            name=name,
            external_id=external_id,
            format=file_type,
            size_bytes=len(data),
            metadata_=metadata,
            state="pending",
        )
        session.add(shape)
        session.flush()
        job = Job(kind="ingest", collection_id=collection.id, shape_id=shape.id, state="queued")
        session.add(job)
        session.flush()
    services.queue.wake()
    return Accepted(shape, job, "created")


def _existing(session: Session, shape: Shape) -> Accepted:
    job = latest_job(session, shape.id)
    if shape.state != "failed":
        return Accepted(shape, job, "existing")
    shape.state, shape.error = "pending", None
    job = Job(kind="ingest", collection_id=shape.collection_id, shape_id=shape.id, state="queued")
    session.add(job)
    session.flush()
    return Accepted(shape, job, "requeued")


def _check_external_id(session: Session, collection: Collection, external_id: str) -> None:
    clash = session.scalars(
        select(Shape.id).where(
            Shape.collection_id == collection.id, Shape.external_id == external_id
        )
    ).first()
    if clash is not None:
        raise ApiError(
            409,
            "external_id_exists",
            f"shape {clash} of collection {collection.name!r} has external_id {external_id!r}",
            {"shape_id": clash},
        )


def latest_job(session: Session, shape_id: int) -> Job | None:
    """The newest job of a shape."""
    return session.scalars(
        select(Job).where(Job.shape_id == shape_id).order_by(Job.id.desc()).limit(1)
    ).first()
