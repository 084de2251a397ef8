"""Safe reading of zip and tar(.gz) archives of meshes, with an optional ``manifest.csv``.

Nothing is written to disk: entries are read into memory under caps on their
count and total size. Links, devices, absolute paths and ``..`` components
make the whole archive invalid.
"""

from __future__ import annotations

import csv
import io
import tarfile
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import PurePosixPath

MANIFEST = "manifest.csv"
COMPRESSED_MAGIC = (b"\x1f\x8b", b"BZh", b"\xfd7z")
"""Leading bytes of gzip, bzip2 and xz: such a file is a damaged archive, not another format."""


class ArchiveError(Exception):
    """An archive that cannot be accepted.

    Parameters
    ----------
    status : int
        HTTP status (400 unsafe or unreadable, 413 over a cap, 415 not an archive).
    code : str
        Error code.
    message : str
        What is wrong.
    """

    def __init__(self, status: int, code: str, message: str) -> None:
        super().__init__(message)
        self.status, self.code, self.message = status, code, message


@dataclass(frozen=True)
class ArchiveLimits:
    """Caps on one archive: entries and total uncompressed bytes."""

    max_entries: int
    max_total_bytes: int


@dataclass
class ArchiveContent:
    """Mesh files of an archive and the manifest rows keyed by file path."""

    files: dict[str, bytes] = field(default_factory=dict)
    manifest: dict[str, dict[str, str]] = field(default_factory=dict)


def read_archive(data: bytes, limits: ArchiveLimits) -> ArchiveContent:
    """Read the regular files of a zip or tar(.gz, .bz2, .xz) archive.

    Parameters
    ----------
    data : bytes
        The archive.
    limits : ArchiveLimits
        Caps.

    Returns
    -------
    ArchiveContent
        Files by their path in the archive (``manifest.csv`` parsed apart).

    Raises
    ------
    ArchiveError
        For an unsafe, unreadable or oversized archive.
    """
    if zipfile.is_zipfile(io.BytesIO(data)):
        entries = _zip_entries(data, limits)
    else:
        entries = _tar_entries(data, limits)
    content = ArchiveContent()
    seen: set[str] = set()
    for name, payload in entries:
        if name in seen:
            raise ArchiveError(400, "invalid_archive", f"entry {name!r} appears twice")
        seen.add(name)
        if PurePosixPath(name).name.lower() == MANIFEST and "/" not in name.strip("/"):
            content.manifest = _parse_manifest(payload)
        else:
            content.files[name] = payload
    return content


def _safe_name(name: str) -> str | None:
    """Normalized relative path, None for entries to skip; raises for unsafe ones."""
    path = PurePosixPath(name.replace("\\", "/"))
    if not path.parts:
        return None
    if path.is_absolute() or ".." in path.parts or (path.parts and ":" in path.parts[0]):
        raise ArchiveError(400, "unsafe_archive", f"entry {name!r} points outside the archive")
    if any(part.startswith(".") or part == "__MACOSX" for part in path.parts):
        return None  # hidden files and macOS resource forks
    return path.as_posix()


class _Budget:
    def __init__(self, limits: ArchiveLimits) -> None:
        self.limits, self.entries, self.total = limits, 0, 0

    def take(self, size: int) -> None:
        self.entries += 1
        self.total += size
        if self.entries > self.limits.max_entries:
            raise ArchiveError(
                413, "archive_too_large", f"more than {self.limits.max_entries} files"
            )
        if self.total > self.limits.max_total_bytes:
            raise ArchiveError(
                413,
                "archive_too_large",
                f"more than {self.limits.max_total_bytes} uncompressed bytes",
            )


def _zip_entries(data: bytes, limits: ArchiveLimits) -> list[tuple[str, bytes]]:
    budget = _Budget(limits)
    entries = []
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            for info in archive.infolist():
                budget.take(info.file_size)  # every entry counts, skipped ones too
                if not info.filename or info.is_dir():
                    continue
                mode = (info.external_attr >> 16) & 0o170000
                if mode not in (0, 0o100000):  # symlinks and other non-regular entries
                    raise ArchiveError(
                        400, "unsafe_archive", f"entry {info.filename!r} is not a regular file"
                    )
                name = _safe_name(info.filename)
                if name is None:
                    continue
                with archive.open(info) as handle:
                    payload = handle.read(info.file_size + 1)
                if len(payload) != info.file_size:
                    raise ArchiveError(400, "invalid_archive", f"entry {name!r} has a wrong size")
                entries.append((name, payload))
    except (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError, EOFError) as exc:
        raise ArchiveError(400, "invalid_archive", f"cannot read the zip archive: {exc}") from exc
    except (zlib.error, RuntimeError, ValueError, OSError) as exc:  # corrupt or encrypted
        raise ArchiveError(400, "invalid_archive", f"cannot read the zip archive: {exc}") from exc
    return entries


def _tar_entries(data: bytes, limits: ArchiveLimits) -> list[tuple[str, bytes]]:
    budget = _Budget(limits)
    entries = []
    try:
        with tarfile.open(fileobj=io.BytesIO(data), mode="r:*") as archive:
            for member in archive:
                budget.take(member.size if member.isfile() else 0)  # skipped ones count too
                if member.isdir():
                    continue
                if not member.isfile():
                    raise ArchiveError(
                        400, "unsafe_archive", f"entry {member.name!r} is not a regular file"
                    )
                name = _safe_name(member.name)
                if name is None:
                    continue
                handle = archive.extractfile(member)
                entries.append((name, handle.read() if handle is not None else b""))
    except tarfile.ReadError as exc:
        if data[:3] in COMPRESSED_MAGIC or data[:2] in COMPRESSED_MAGIC:
            raise ArchiveError(400, "invalid_archive", f"cannot read the archive: {exc}") from exc
        raise ArchiveError(
            415, "unsupported_archive", "the file is neither a zip nor a tar archive"
        ) from exc
    except (tarfile.TarError, EOFError, OSError, zlib.error, ValueError) as exc:
        raise ArchiveError(400, "invalid_archive", f"cannot read the tar archive: {exc}") from exc
    return entries


def _parse_manifest(payload: bytes) -> dict[str, dict[str, str]]:
    try:
        text = payload.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ArchiveError(400, "invalid_manifest", "manifest.csv is not UTF-8 text") from exc
    try:
        return _manifest_rows(csv.DictReader(io.StringIO(text)))
    except csv.Error as exc:
        raise ArchiveError(400, "invalid_manifest", f"manifest.csv: {exc}") from exc


def _manifest_rows(reader: csv.DictReader) -> dict[str, dict[str, str]]:
    if reader.fieldnames is None or "file" not in reader.fieldnames:
        raise ArchiveError(400, "invalid_manifest", "manifest.csv needs a 'file' column")
    rows: dict[str, dict[str, str]] = {}
    for line, row in enumerate(reader, start=2):
        name = (row.get("file") or "").strip()
        if not name:
            raise ArchiveError(400, "invalid_manifest", f"manifest.csv line {line} has no file")
        rows[PurePosixPath(name).as_posix()] = {
            key: value for key, value in row.items() if key and key != "file" and value
        }
    return rows
