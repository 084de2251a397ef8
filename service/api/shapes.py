"""Shapes: upload one mesh or an archive, list, show, download, delete."""

from __future__ import annotations

import base64
import binascii
import hashlib
from pathlib import PurePosixPath
from typing import Annotated
from urllib.parse import quote

import numpy as np
from fastapi import APIRouter, File, Form, Header, Query, Response, UploadFile
from fastapi import Path as FastApiPath
from fastapi.responses import JSONResponse
from sqlalchemy.orm import load_only

from service.api.handlers import error_response
from service.archives import Archive, ArchiveLimits, read_archive
from service.context import Services, ServicesDep, WriteAccess
from service.db.models import Feature, Picture, Shape
from service.errors import ServiceError, job_failure_status, not_indexed
from service.lifecycle import Accepted
from service.queries import (
    find_collection,
    find_shape,
    latest_job,
    shape_by_external_id,
    shapes_after,
)
from service.schemas import (
    MAX_ID,
    TEXT_PATTERN,
    ArchiveAccepted,
    ArchiveItem,
    ArchiveRejected,
    ErrorBody,
    ErrorDetail,
    FeaturesOut,
    JobOut,
    ShapeAccepted,
    ShapeOut,
    ShapePage,
    ShapePatch,
)
from service.states import JobState, ShapeState
from service.uploads import check_size, parse_metadata, read_upload

router = APIRouter(prefix="/v1/collections/{name}", tags=["shapes"])
ERRORS = {code: {"model": ErrorBody} for code in (400, 401, 404, 409, 413, 415, 422)}
ShapeId = Annotated[int, FastApiPath(ge=1, le=MAX_ID)]
MEDIA_TYPES = {
    "stl": "model/stl",
    "obj": "model/obj",
    "ply": "application/ply",
    "off": "application/octet-stream",
    "glb": "model/gltf-binary",
}
IMMUTABLE = {"Cache-Control": "public, max-age=86400"}
"""A shape's pictures never change, and a shape id is never given to another shape."""


def _accepted_body(accepted: Accepted, collection: str) -> dict:
    job = JobOut.build(accepted.job, collection) if accepted.job is not None else None
    shape = ShapeOut.build(accepted.shape, collection)
    body = ShapeAccepted(shape=shape, job=job, ignored=accepted.ignored)
    return body.model_dump(mode="json")


def _refresh(services: Services, shape_id: int) -> Accepted | None:
    with services.sessions() as session:
        shape = session.get(Shape, shape_id)
        if shape is None:
            return None
        return Accepted(shape, latest_job(session, shape_id), "existing")


@router.post(
    "/shapes",
    status_code=202,
    response_model=ShapeAccepted,
    responses={200: {"model": ShapeAccepted}, 201: {"model": ShapeAccepted}} | ERRORS,
)
def upload_shape(
    name: str,
    services: ServicesDep,
    file: Annotated[UploadFile, File(description="mesh file: off, obj, ply, stl or glb")],
    metadata: Annotated[str | None, Form(description="JSON object")] = None,
    external_id: Annotated[str | None, Form(max_length=255, pattern=TEXT_PATTERN)] = None,
    format: Annotated[str | None, Form(description="when the file name has no extension")] = None,
    wait: Annotated[bool, Query(description="block until the shape is indexed")] = False,
    _auth: None = WriteAccess,
) -> JSONResponse:
    """Upload a mesh; it is validated before the reply and indexed by a job.

    202 with the shape and its job (``Location``: the job); 200 with the
    existing shape when the collection already holds identical bytes; with
    ``wait=true``, 201 once indexed (or the job's error).
    """
    with services.sessions() as session:
        find_collection(session, name)
    limit = services.settings.max_upload_bytes
    data = file.file.read(limit + 1)
    upload = read_upload(data, file.filename, format, limit, external_id, parse_metadata(metadata))
    services.queue.validate(upload.data, upload.file_type)
    accepted = services.lifecycle.accept(name, upload)
    if wait and accepted.outcome != "existing" and accepted.job is not None:
        # a bounded number of request threads may block; beyond, answer 202 at once
        if services.waiting.acquire(blocking=False):
            try:
                if services.queue.wait(accepted.job.id, _wait_limit(services)):
                    # another replica may have run it: search here once its change is applied
                    services.follower.wait_applied(timeout=5.0)
            finally:
                services.waiting.release()
            accepted = _refresh(services, accepted.shape.id) or accepted
            return _waited(accepted, name)
    status = 200 if accepted.outcome == "existing" else 202
    headers = {"Location": f"/v1/jobs/{accepted.job.id}"} if accepted.job is not None else None
    return JSONResponse(_accepted_body(accepted, name), status_code=status, headers=headers)


def _wait_limit(services: Services) -> float:
    return services.settings.job_timeout_s * 2 + 30


def _waited(accepted: Accepted, collection: str) -> JSONResponse:
    body = _accepted_body(accepted, collection)
    job = accepted.job
    if job is not None and job.state == JobState.FAILED:
        error = job.error or {"code": "job_failed", "message": "the job failed"}
        code = error.get("code", "job_failed")
        return error_response(job_failure_status(code), code, error["message"], body)
    status = 201 if accepted.shape.state == ShapeState.INDEXED else 202
    headers = {"Location": f"/v1/jobs/{job.id}"} if job is not None else None
    return JSONResponse(body, status_code=status, headers=headers)


@router.post(
    "/archives",
    status_code=202,
    response_model=ArchiveAccepted,
    responses={400: {"model": ErrorBody}, 413: {"model": ErrorBody}, 415: {"model": ErrorBody}},
)
def upload_archive(
    name: str,
    services: ServicesDep,
    file: Annotated[UploadFile, File(description="zip or tar(.gz) of meshes + manifest.csv")],
    _auth: None = WriteAccess,
) -> JSONResponse:
    """Upload many meshes at once: one job per valid mesh, the others listed as rejected.

    An optional ``manifest.csv`` at the top level maps ``file`` to
    ``external_id`` and metadata columns.
    """
    settings = services.settings
    with services.sessions() as session:
        find_collection(session, name)
    data = file.file.read(settings.max_archive_bytes + 1)
    check_size(len(data), settings.max_archive_bytes, "the archive")
    limits = ArchiveLimits(
        settings.max_archive_entries,
        settings.max_archive_uncompressed_bytes,
        settings.max_upload_bytes,
    )
    archive = read_archive(data, limits)
    items, rejected = [], []
    entries = archive.entries()  # one entry in memory at a time
    while True:
        try:
            path, payload = next(entries)
        except StopIteration:
            break
        except ServiceError as exc:  # damaged past the headers: keep what was accepted
            detail = ErrorDetail(code=exc.code, message=exc.message, details=exc.details)
            rejected.append(ArchiveRejected(file="(the rest of the archive)", error=detail))
            break
        try:
            accepted = _accept_entry(services, name, archive, path, payload)
        except ServiceError as exc:
            detail = ErrorDetail(code=exc.code, message=exc.message, details=exc.details)
            rejected.append(ArchiveRejected(file=path, error=detail))
            continue
        body = _accepted_body(accepted, name)
        duplicate = accepted.outcome == "existing"
        items.append(
            ArchiveItem(file=path, shape=body["shape"], job=body["job"], duplicate=duplicate)
        )
    items.sort(key=lambda item: item.file)
    rejected.sort(key=lambda item: item.file)
    if not items and rejected:
        raise ServiceError(
            "no_valid_mesh",
            "the archive holds no mesh that could be accepted",
            [r.model_dump() for r in rejected],
        )
    if not items:
        raise ServiceError("empty_archive", "the archive holds no files")
    reply = ArchiveAccepted(items=items, rejected=rejected)
    return JSONResponse(reply.model_dump(mode="json"), status_code=202)


def _accept_entry(
    services: Services, collection: str, archive: Archive, path: str, payload: bytes | None
) -> Accepted:
    """Validate and accept one mesh file of an archive, with its manifest row."""
    settings = services.settings
    if payload is None:
        size, cap = archive.sizes[path], settings.max_upload_bytes
        raise ServiceError("payload_too_large", f"the file is {size} bytes; the cap is {cap}")
    row = archive.manifest.get(path) or archive.manifest.get(PurePosixPath(path).name) or {}
    metadata = {k: v for k, v in row.items() if k != "external_id"} if row else None
    upload = read_upload(
        payload, path, None, settings.max_upload_bytes, row.get("external_id"), metadata
    )
    services.queue.validate(upload.data, upload.file_type)
    return services.lifecycle.accept(collection, upload)


def _decode_cursor(cursor: str | None) -> int:
    if not cursor:
        return 0
    try:
        after = int(base64.urlsafe_b64decode(cursor.encode() + b"==").decode())
    except (ValueError, binascii.Error, UnicodeDecodeError):
        after = -1
    if not 0 <= after <= MAX_ID:
        raise ServiceError("invalid_cursor", "the cursor is not one this API returned")
    return after


def _encode_cursor(last_id: int) -> str:
    return base64.urlsafe_b64encode(str(last_id).encode()).decode().rstrip("=")


@router.get("/shapes", response_model=ShapePage, responses=ERRORS)
def list_shapes(
    name: str,
    services: ServicesDep,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    cursor: str | None = None,
    state: ShapeState | None = None,
    external_id: Annotated[str | None, Query(max_length=255, pattern=TEXT_PATTERN)] = None,
) -> ShapePage:
    """Shapes in upload order, a page at a time (pass ``next_cursor`` back as ``cursor``);
    ``external_id`` keeps the shape of that external id."""
    after = _decode_cursor(cursor)
    with services.sessions() as session:
        collection = find_collection(session, name)
        shapes = shapes_after(session, collection.id, after, state, limit + 1, external_id)
    more = len(shapes) > limit
    shapes = shapes[:limit]
    return ShapePage(
        items=[ShapeOut.build(s, name) for s in shapes],
        next_cursor=_encode_cursor(shapes[-1].id) if more else None,
    )


def _attachment(filename: str) -> str:
    """A Content-Disposition header for any file name (RFC 6266: ASCII fallback + UTF-8)."""
    fallback = "".join(
        c if c.isascii() and c.isprintable() and c not in '"\\' else "_" for c in filename
    )
    return f"attachment; filename=\"{fallback}\"; filename*=UTF-8''{quote(filename, safe='')}"


def _find_shape(services: Services, name: str, shape_id: int) -> Shape:
    with services.sessions() as session:
        return find_shape(session, name, shape_id)


@router.get("/shapes/by-external-id/{external_id}", response_model=ShapeOut, responses=ERRORS)
def get_shape_by_external_id(
    name: str,
    external_id: Annotated[str, FastApiPath(max_length=255, pattern=TEXT_PATTERN)],
    services: ServicesDep,
) -> ShapeOut:
    """The shape a client keys by ``external_id`` (e.g. its SKU)."""
    with services.sessions() as session:
        return ShapeOut.build(shape_by_external_id(session, name, external_id), name)


@router.put(
    "/shapes/by-external-id/{external_id}",
    status_code=202,
    response_model=ShapeAccepted,
    responses={200: {"model": ShapeAccepted}} | ERRORS,
)
def upsert_shape(
    name: str,
    external_id: Annotated[str, FastApiPath(max_length=255, pattern=TEXT_PATTERN)],
    services: ServicesDep,
    file: Annotated[UploadFile, File(description="mesh file: off, obj, ply, stl or glb")],
    metadata: Annotated[
        str | None, Form(description="JSON object; replaces the stored one")
    ] = None,
    format: Annotated[str | None, Form(description="when the file name has no extension")] = None,
    _auth: None = WriteAccess,
) -> JSONResponse:
    """Create or replace the shape of an external id (a nightly sync keyed by SKU).

    202 with the new shape and its job when the external id is new or its bytes
    changed (the old shape is deleted: a new id); 200 when the bytes are already
    stored (its metadata is replaced when given); 409 ``conflict`` when the bytes
    are stored under another external id.
    """
    with services.sessions() as session:
        find_collection(session, name)
    limit = services.settings.max_upload_bytes
    data = file.file.read(limit + 1)
    upload = read_upload(data, file.filename, format, limit, external_id, parse_metadata(metadata))
    services.queue.validate(upload.data, upload.file_type)
    accepted = services.lifecycle.upsert(name, external_id, upload)
    status = 200 if accepted.outcome == "updated" else 202
    headers = {"Location": f"/v1/jobs/{accepted.job.id}"} if accepted.job is not None else None
    return JSONResponse(_accepted_body(accepted, name), status_code=status, headers=headers)


@router.patch("/shapes/{shape_id}", response_model=ShapeOut, responses=ERRORS)
def patch_shape(
    name: str,
    shape_id: ShapeId,
    body: ShapePatch,
    services: ServicesDep,
    _auth: None = WriteAccess,
) -> ShapeOut:
    """Change a shape's metadata (merged, or replaced with ``mode: replace``) or external id.

    Search results show the change at once; the bag is not recomputed.
    """
    given = body.model_fields_set
    shape = services.lifecycle.update_shape(
        name,
        shape_id,
        body.metadata if "metadata" in given else None,
        body.mode == "replace",
        body.external_id,
        "external_id" in given,
    )
    return ShapeOut.build(shape, name)


@router.get("/shapes/{shape_id}", response_model=ShapeOut, responses=ERRORS)
def get_shape(name: str, shape_id: ShapeId, services: ServicesDep) -> ShapeOut:
    """A shape's metadata, state, voxel count, pitch, geometry and timings."""
    return ShapeOut.build(_find_shape(services, name, shape_id), name)


@router.get(
    "/shapes/{shape_id}/mesh",
    responses={200: {"content": {t: {} for t in MEDIA_TYPES.values()}}} | ERRORS,
    response_class=Response,
)
def get_shape_mesh(name: str, shape_id: ShapeId, services: ServicesDep) -> Response:
    """The uploaded file, byte for byte."""
    shape = _find_shape(services, name, shape_id)
    try:
        data = services.blobs.read(shape.sha256)
    except FileNotFoundError:
        raise ServiceError(
            "mesh_missing", f"the stored file of shape {shape_id} is missing; upload it again"
        ) from None
    return Response(
        data,
        media_type=MEDIA_TYPES.get(shape.format, "application/octet-stream"),
        headers={"Content-Disposition": _attachment(shape.name)},
    )


@router.get("/shapes/{shape_id}/features", response_model=FeaturesOut, responses=ERRORS)
def get_shape_features(name: str, shape_id: ShapeId, services: ServicesDep) -> FeaturesOut:
    """A shape's vector under its collection's recipe (float32), for search by vector elsewhere."""
    shape = _find_shape(services, name, shape_id)
    with services.sessions() as session:
        columns = load_only(Feature.dim, Feature.bag, Feature.sample_size, Feature.descriptor_dim)
        feature = session.get(Feature, shape.id, options=[columns])
    if feature is None:
        raise not_indexed(shape_id, shape.state)
    return FeaturesOut(
        shape_id=shape.id,
        dim=feature.dim,
        bag=np.frombuffer(feature.bag, dtype=np.float32).tolist(),
        sample_size=feature.sample_size,
        descriptor_dim=feature.descriptor_dim,
    )


def _picture(services: Services, name: str, shape_id: int) -> Picture:
    shape = _find_shape(services, name, shape_id)
    with services.sessions() as session:
        picture = session.get(Picture, shape.id)
    if picture is None:
        raise not_indexed(shape_id, shape.state)
    return picture


@router.get(
    "/shapes/{shape_id}/thumbnail",
    responses={200: {"content": {"image/png": {}}}} | ERRORS,
    response_class=Response,
)
def get_shape_thumbnail(
    name: str,
    shape_id: ShapeId,
    services: ServicesDep,
    if_none_match: Annotated[str | None, Header()] = None,
) -> Response:
    """A PNG picture of the shape, shaded by its normals (rendered once, at ingest).

    Its ``ETag`` is a hash of the bytes; ``If-None-Match`` with it answers 304.
    """
    picture = _picture(services, name, shape_id)
    return _cached(picture.thumbnail, "image/png", if_none_match)


@router.get(
    "/shapes/{shape_id}/view",
    responses={200: {"content": {"application/octet-stream": {}}}} | ERRORS,
    response_class=Response,
)
def get_shape_view(
    name: str,
    shape_id: ShapeId,
    services: ServicesDep,
    if_none_match: Annotated[str | None, Header()] = None,
) -> Response:
    """The boundary as a binary PLY, vertices coloured by the principal components of its VHKS.

    Its ``ETag`` is a hash of the bytes; ``If-None-Match`` with it answers 304.
    """
    picture = _picture(services, name, shape_id)
    return _cached(picture.view_mesh, "application/octet-stream", if_none_match)


def _cached(content: bytes, media_type: str, if_none_match: str | None) -> Response:
    """A picture with its content hash as ETag: a cache can never show stale bytes."""
    etag = f'"{hashlib.sha256(content).hexdigest()[:32]}"'
    headers = IMMUTABLE | {"ETag": etag}
    if if_none_match is not None and etag in {t.strip() for t in if_none_match.split(",")}:
        return Response(status_code=304, headers=headers)
    return Response(content, media_type=media_type, headers=headers)


@router.delete("/shapes/{shape_id}", status_code=204, responses=ERRORS)
def delete_shape(
    name: str, shape_id: ShapeId, services: ServicesDep, _auth: None = WriteAccess
) -> Response:
    """Delete a shape; it leaves the search index at once."""
    services.lifecycle.delete_shape(name, shape_id)
    return Response(status_code=204)
