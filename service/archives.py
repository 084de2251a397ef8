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

from service.errors import ServiceError

MANIFEST = "manifest.csv"
COMPRESSED_MAGIC = (b"\x1f\x8b", b"BZh", b"\xfd7z")
"""Leading bytes of gzip, bzip2 and xz: such a file is a damaged archive, not another format."""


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
    ServiceError
        ``unsafe_archive``, ``invalid_archive``, ``invalid_manifest`` (400),
        ``archive_too_large`` (413) or ``unsupported_archive`` (415).
    """
    if zipfile.is_zipfile(io.BytesIO(data)):
        entries = _zip_entries(data, limits)
    else:
        entries = _tar_entries(data, limits)
    content = ArchiveContent()
    seen: set[str] = set()
    for name, payload in entries:
        if name in seen:
            raise ServiceError("invalid_archive", f"entry {name!r} appears twice")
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
        raise ServiceError("unsafe_archive", f"entry {name!r} points outside the archive")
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
            raise ServiceError("archive_too_large", f"more than {self.limits.max_entries} files")
        if self.total > self.limits.max_total_bytes:
            raise ServiceError(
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
                    raise ServiceError(
                        "unsafe_archive", f"entry {info.filename!r} is not a regular file"
                    )
                name = _safe_name(info.filename)
                if name is None:
                    continue
                with archive.open(info) as handle:
                    payload = handle.read(info.file_size + 1)
                if len(payload) != info.file_size:
                    raise ServiceError("invalid_archive", f"entry {name!r} has a wrong size")
                entries.append((name, payload))
    except (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError, EOFError) as exc:
        raise ServiceError("invalid_archive", f"cannot read the zip archive: {exc}") from exc
    except (zlib.error, RuntimeError, ValueError, OSError) as exc:  # corrupt or encrypted
        raise ServiceError("invalid_archive", f"cannot read the zip archive: {exc}") from exc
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
                    raise ServiceError(
                        "unsafe_archive", f"entry {member.name!r} is not a regular file"
                    )
                name = _safe_name(member.name)
                if name is None:
                    continue
                handle = archive.extractfile(member)
                entries.append((name, handle.read() if handle is not None else b""))
    except tarfile.ReadError as exc:
        if data[:3] in COMPRESSED_MAGIC or data[:2] in COMPRESSED_MAGIC:
            raise ServiceError("invalid_archive", f"cannot read the archive: {exc}") from exc
        raise ServiceError(
            "unsupported_archive", "the file is neither a zip nor a tar archive"
        ) from exc
    except (tarfile.TarError, EOFError, OSError, zlib.error, ValueError) as exc:
        raise ServiceError("invalid_archive", f"cannot read the tar archive: {exc}") from exc
    return entries


def _parse_manifest(payload: bytes) -> dict[str, dict[str, str]]:
    try:
        text = payload.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ServiceError("invalid_manifest", "manifest.csv is not UTF-8 text") from exc
    try:
        return _manifest_rows(csv.DictReader(io.StringIO(text)))
    except csv.Error as exc:
        raise ServiceError("invalid_manifest", f"manifest.csv: {exc}") from exc


def _manifest_rows(reader: csv.DictReader) -> dict[str, dict[str, str]]:
    if reader.fieldnames is None or "file" not in reader.fieldnames:
        raise ServiceError("invalid_manifest", "manifest.csv needs a 'file' column")
    rows: dict[str, dict[str, str]] = {}
    for line, row in enumerate(reader, start=2):
        name = (row.get("file") or "").strip()
        if not name:
            raise ServiceError("invalid_manifest", f"manifest.csv line {line} has no file")
        rows[PurePosixPath(name).as_posix()] = {
            key: value for key, value in row.items() if key and key != "file" and value
        }
    return rows
