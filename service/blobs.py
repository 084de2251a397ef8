"""Content-addressed storage of uploaded mesh files, in a folder that replicas may share."""

from __future__ import annotations

import errno
import hashlib
import logging
import os
import tempfile
import time
from pathlib import Path

from service.errors import ServiceError

logger = logging.getLogger(__name__)

TEMPORARY_PREFIX = ".partial-"
"""Name prefix of a file being written; a crash can leave one, removed at a later start."""
STALE_PARTIAL_S = 600.0
"""A partial file this old is left over (no upload writes for that long)."""
FULL_DISK = (errno.ENOSPC, errno.EDQUOT)


def sha256_hex(data: bytes) -> str:
    """Hex SHA-256 of bytes."""
    return hashlib.sha256(data).hexdigest()


def _fsync_directory(folder: Path) -> None:
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


class BlobStore:
    """Files named by their SHA-256, written atomically (temporary file, fsync, rename).

    Parameters
    ----------
    root : Path
        Folder of the blobs; created when missing.
    """

    def __init__(self, root: Path) -> None:
        self.root = Path(root)
        self.root.mkdir(parents=True, exist_ok=True)
        self._remove_partial_files()

    def _remove_partial_files(self) -> None:
        # replicas share the folder: a fresh partial file may be another one's write
        stale = time.time() - STALE_PARTIAL_S
        for partial in self.root.glob(f"*/{TEMPORARY_PREFIX}*"):
            try:
                if partial.stat().st_mtime > stale:
                    continue
                partial.unlink()
            except FileNotFoundError:
                continue
            logger.warning("removed %s, left by an interrupted write", partial.name)

    def path(self, digest: str) -> Path:
        """Where the blob of ``digest`` lives."""
        return self.root / digest[:2] / digest

    def put(self, data: bytes) -> str:
        """Store bytes (once per content) and return their digest.

        Raises
        ------
        ServiceError
            ``storage_full`` when the disk is full, ``storage_unavailable`` for
            another write error; no partial file is left behind.
        """
        digest = sha256_hex(data)
        target = self.path(digest)
        if target.exists():
            return digest
        partial = None
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(
                dir=target.parent, prefix=TEMPORARY_PREFIX, delete=False
            ) as handle:
                partial = Path(handle.name)
                handle.write(data)
                handle.flush()
                os.fsync(handle.fileno())
            os.replace(partial, target)
            _fsync_directory(target.parent)  # the rename itself survives a power cut
        except OSError as exc:
            if partial is not None:
                partial.unlink(missing_ok=True)
            raise storage_error(exc) from None
        return digest

    def probe(self) -> bool:
        """Whether a small file can be written, synced and removed (for readiness)."""
        try:
            with tempfile.NamedTemporaryFile(dir=self.root, prefix=TEMPORARY_PREFIX) as handle:
                handle.write(b"\0" * 4096)
                handle.flush()
                os.fsync(handle.fileno())
        except OSError:
            return False
        return True

    def exists(self, digest: str) -> bool:
        """Whether the blob of ``digest`` is stored."""
        return self.path(digest).is_file()

    def read(self, digest: str) -> bytes:
        """The stored bytes of ``digest``."""
        return self.path(digest).read_bytes()

    def delete(self, digest: str) -> None:
        """Remove a blob if it exists."""
        self.path(digest).unlink(missing_ok=True)


def storage_error(exc: OSError) -> ServiceError:
    """The error of a failed write to the service's storage (no path in the message)."""
    if exc.errno in FULL_DISK:
        return ServiceError("storage_full", "the service's disk is full; nothing was stored")
    reason = os.strerror(exc.errno) if exc.errno else type(exc).__name__
    return ServiceError("storage_unavailable", f"the service could not write its storage: {reason}")
