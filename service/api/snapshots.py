"""Snapshots: a consistent backup of the database and its files, taken and fetched over HTTP."""

from __future__ import annotations

import re
from datetime import UTC, datetime

from fastapi import APIRouter
from fastapi.responses import FileResponse
from pydantic import BaseModel

from service.blobs import storage_error
from service.context import ServicesDep, WriteAccess
from service.errors import not_found
from service.schemas import ErrorBody
from service.snapshots import sqlite_path

router = APIRouter(prefix="/v1/snapshots", tags=["snapshots"])
SNAPSHOT_NAME = re.compile(r"^vhks-\d{8}T\d{12}Z\.tar$")
ERRORS = {code: {"model": ErrorBody} for code in (401, 404, 409, 503, 507)}


class SnapshotOut(BaseModel):
    """A snapshot file: restore it with ``vhks restore FILE --data-dir DIR``."""

    name: str
    bytes: int
    url: str
    created_at: str


class SnapshotList(BaseModel):
    """The snapshots taken, newest first."""

    items: list[SnapshotOut]


def _out(path) -> SnapshotOut:
    stat = path.stat()
    created = datetime.fromtimestamp(stat.st_mtime, UTC).isoformat().replace("+00:00", "Z")
    return SnapshotOut(
        name=path.name, bytes=stat.st_size, url=f"/v1/snapshots/{path.name}", created_at=created
    )


@router.post("", status_code=201, response_model=SnapshotOut, responses=ERRORS)
def create_snapshot(services: ServicesDep, _auth: None = WriteAccess) -> SnapshotOut:
    """Take a snapshot: the database (SQLite online backup) and the files it names.

    Uploads and deletes wait only while the database is copied and its files linked.
    """
    database = sqlite_path(services.settings.sqlalchemy_url)
    try:
        path = services.lifecycle.snapshot(database, services.settings.snapshot_dir)
    except OSError as exc:
        raise storage_error(exc) from None
    return _out(path)


@router.get("", response_model=SnapshotList, responses=ERRORS)
def list_snapshots(services: ServicesDep, _auth: None = WriteAccess) -> SnapshotList:
    """The snapshots taken, newest first."""
    folder = services.settings.snapshot_dir
    paths = sorted(folder.glob("vhks-*.tar"), reverse=True) if folder.is_dir() else []
    return SnapshotList(items=[_out(path) for path in paths])


@router.get(
    "/{name}",
    responses={200: {"content": {"application/x-tar": {}}}} | ERRORS,
    response_class=FileResponse,
)
def get_snapshot(name: str, services: ServicesDep, _auth: None = WriteAccess) -> FileResponse:
    """A snapshot file (a tar of ``vhks.db`` and ``blobs/``)."""
    path = services.settings.snapshot_dir / name
    if not SNAPSHOT_NAME.match(name) or not path.is_file():
        raise not_found("snapshot", name)
    return FileResponse(path, media_type="application/x-tar", filename=name)
