"""Content-addressed storage of uploaded mesh files under ``<data_dir>/blobs``."""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path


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

    def path(self, digest: str) -> Path:
        """Where the blob of ``digest`` lives."""
        return self.root / digest[:2] / digest

    def put(self, data: bytes) -> str:
        """Store bytes (once per content) and return their digest."""
        digest = sha256_hex(data)
        target = self.path(digest)
        if target.exists():
            return digest
        target.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=target.parent, delete=False) as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(handle.name, target)
        _fsync_directory(target.parent)  # the rename itself survives a power cut
        return digest

    def read(self, digest: str) -> bytes:
        """The stored bytes of ``digest``."""
        return self.path(digest).read_bytes()

    def delete(self, digest: str) -> None:
        """Remove a blob if it exists."""
        self.path(digest).unlink(missing_ok=True)
