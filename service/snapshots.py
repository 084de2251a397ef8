"""Snapshots: the database and the stored files in one tar file, taken while the service runs.

The database is copied with SQLite's online backup (a consistent copy while
others read and write) and the mesh files it names are hard-linked beside it,
under the upload lock, so no delete can remove a file the copy names; the tar is
then written without the lock. Restoring
unpacks a snapshot into an empty data folder; the service started on it applies
any newer migrations and rebuilds its indexes.
"""

from __future__ import annotations

import logging
import os
import shutil
import sqlite3
import tarfile
import tempfile
from contextlib import AbstractContextManager, nullcontext
from datetime import UTC, datetime
from pathlib import Path, PurePosixPath

from sqlalchemy.engine import make_url

from service.errors import ServiceError

logger = logging.getLogger(__name__)

DATABASE = "vhks.db"
"""The database's name inside a snapshot (and in a restored data folder)."""
BLOBS = "blobs"
NAME_FORMAT = "vhks-%Y%m%dT%H%M%S%fZ.tar"


def sqlite_path(url: str) -> Path:
    """The file of a SQLite database URL.

    Raises
    ------
    ServiceError
        ``conflict`` for another database (back it up with its own tools).
    """
    parsed = make_url(url)
    if parsed.get_backend_name() != "sqlite" or not parsed.database:
        raise ServiceError(
            "conflict", "snapshots cover the embedded SQLite database; back up this one with "
            "its own tools (e.g. pg_dump) and copy the blob folder"
        )  # fmt: skip
    return Path(parsed.database)


def take_snapshot(
    database: Path, blob_dir: Path, folder: Path, hold: AbstractContextManager | None = None
) -> Path:
    """Write a snapshot of the database and the files it names into ``folder``.

    Parameters
    ----------
    database, blob_dir : Path
        The live database file and blob folder.
    folder : Path
        Where the snapshot goes.
    hold : context manager, optional
        Held only while the database is copied and its files are linked (a few
        milliseconds per thousand files), not while the tar is written.

    Returns
    -------
    Path
        The snapshot file.
    """
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / datetime.now(UTC).strftime(NAME_FORMAT)
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        frozen = Path(scratch)
        with hold or nullcontext():
            _backup(database, frozen / DATABASE)
            digests = _stored_digests(frozen / DATABASE)
            for digest in sorted(digests):
                _link(blob_dir / digest[:2] / digest, frozen / BLOBS / digest[:2] / digest)
        partial = target.with_suffix(".partial")
        with tarfile.open(partial, "w") as archive:
            archive.add(frozen / DATABASE, arcname=DATABASE)
            for blob in sorted((frozen / BLOBS).glob("*/*")):
                archive.add(blob, arcname=f"{BLOBS}/{blob.parent.name}/{blob.name}")
        partial.rename(target)
    logger.info("snapshot %s: %d files", target.name, len(digests))
    return target


def _link(blob: Path, frozen: Path) -> None:
    """Keep a stored file for the snapshot: a hard link (instant), else a copy."""
    if not blob.is_file():
        logger.warning("snapshot: the file of %s is missing", blob.name[:12])
        return
    frozen.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.link(blob, frozen)
    except OSError:  # another file system
        shutil.copy2(blob, frozen)


def _backup(source: Path, target: Path) -> None:
    with sqlite3.connect(source) as live, sqlite3.connect(target) as copy:
        live.backup(copy)
    copy.close()


def _stored_digests(database: Path) -> set[str]:
    with sqlite3.connect(database) as connection:
        rows = connection.execute("SELECT DISTINCT sha256 FROM shapes").fetchall()
    connection.close()
    return {row[0] for row in rows}


def restore_snapshot(snapshot: Path, data_dir: Path) -> int:
    """Unpack a snapshot into an empty data folder; returns the number of files restored.

    Raises
    ------
    ValueError
        For a folder that holds a database already, or a file that is not a snapshot.
    """
    data_dir.mkdir(parents=True, exist_ok=True)
    if (data_dir / DATABASE).exists() or any((data_dir / BLOBS).glob("*/*")):
        raise ValueError(f"{data_dir} holds a database or files already: restore into an empty one")
    count = 0
    with tarfile.open(snapshot, "r") as archive:
        names = archive.getnames()
        if DATABASE not in names:
            raise ValueError(f"{snapshot} is not a vhks snapshot (no {DATABASE})")
        for member in archive.getmembers():
            if not _expected(member):
                raise ValueError(f"{snapshot} holds an unexpected entry {member.name!r}")
        archive.extractall(data_dir, filter="data")
        count = sum(1 for name in names if name.startswith(f"{BLOBS}/"))
    return count


def _expected(member: tarfile.TarInfo) -> bool:
    parts = PurePosixPath(member.name).parts
    if member.name == DATABASE:
        return member.isfile()
    return (
        member.isfile()
        and len(parts) == 3
        and parts[0] == BLOBS
        and parts[2][:2] == parts[1]
        and all(c in "0123456789abcdef" for c in parts[2])
    )
