"""Snapshots: the database and the stored files in one tar file, taken while the service runs.

The database is copied with SQLite's online backup (a consistent copy while
others read and write); the mesh files it names are added after it. The upload
lock is held meanwhile, so no delete can remove a file the copy names. Restoring
unpacks a snapshot into an empty data folder; the service started on it applies
any newer migrations and rebuilds its indexes.
"""

from __future__ import annotations

import logging
import sqlite3
import tarfile
import tempfile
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


def take_snapshot(database: Path, blob_dir: Path, folder: Path) -> Path:
    """Write a snapshot of the database and the files it names into ``folder``.

    Returns
    -------
    Path
        The snapshot file.
    """
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / datetime.now(UTC).strftime(NAME_FORMAT)
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        copy = Path(scratch) / DATABASE
        _backup(database, copy)
        digests = _stored_digests(copy)
        partial = target.with_suffix(".partial")
        with tarfile.open(partial, "w") as archive:
            archive.add(copy, arcname=DATABASE)
            for digest in sorted(digests):
                blob = blob_dir / digest[:2] / digest
                if blob.is_file():
                    archive.add(blob, arcname=f"{BLOBS}/{digest[:2]}/{digest}")
                else:
                    logger.warning("snapshot: the file of %s is missing", digest[:12])
        partial.rename(target)
    logger.info("snapshot %s: %d files", target.name, len(digests))
    return target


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
