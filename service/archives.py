"""Safe reading of zip and tar(.gz) archives of meshes, with an optional ``manifest.csv``.

Nothing is written to disk. A first pass reads the entries' headers (names,
kinds, declared sizes) and the manifest, under caps on their count and total
size; links, devices, absolute paths and ``..`` components make the whole
archive invalid. Then :meth:`Archive.entries` yields one file at a time, so
memory holds one entry, not the expanded archive.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
import tarfile
import zipfile
import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import PurePosixPath

from service.errors import ServiceError

MANIFEST = "manifest.csv"
NUMBER = re.compile(r"-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?")
"""A JSON number."""
COMPRESSED_MAGIC = (b"\x1f\x8b", b"BZh", b"\xfd7z")
"""Leading bytes of gzip, bzip2 and xz: such a file is a damaged archive, not another format."""
ZIP_ERRORS = (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError, EOFError)
CORRUPT = (zlib.error, RuntimeError, ValueError, OSError)
"""What a corrupt or encrypted entry raises while it is read."""


@dataclass(frozen=True)
class ArchiveLimits:
    """Caps on one archive: entries, total uncompressed bytes, bytes of one entry."""

    max_entries: int
    max_total_bytes: int
    max_entry_bytes: int = 2**62


@dataclass
class Archive:
    """An archive whose headers passed the checks.

    Attributes
    ----------
    data : bytes
        The archive.
    kind : {"zip", "tar"}
        How it is read.
    max_entry_bytes : int
        Entries larger than this are not read.
    sizes : dict of str to int
        Declared size of each mesh file, by its path in the archive.
    manifest : dict of str to dict
        Manifest rows keyed by file path.
    """

    data: bytes
    kind: str
    max_entry_bytes: int
    sizes: dict[str, int] = field(default_factory=dict)
    manifest: dict[str, dict[str, object]] = field(default_factory=dict)
    _names: dict[str, str] = field(default_factory=dict)

    def entries(self) -> Iterator[tuple[str, bytes | None]]:
        """Each mesh file with its bytes, one at a time; None for one over the entry cap.

        Raises
        ------
        ServiceError
            ``invalid_archive`` for an entry that cannot be read or has a wrong size.
        """
        reader = _zip_payloads if self.kind == "zip" else _tar_payloads
        yield from reader(self)


def read_archive(data: bytes, limits: ArchiveLimits) -> Archive:
    """Check a zip or tar(.gz, .bz2, .xz) archive's entries and read its manifest.

    Parameters
    ----------
    data : bytes
        The archive.
    limits : ArchiveLimits
        Caps.

    Returns
    -------
    Archive
        The mesh files' paths and sizes, and the parsed manifest.

    Raises
    ------
    ServiceError
        ``unsafe_archive``, ``invalid_archive``, ``invalid_manifest`` (400),
        ``archive_too_large`` (413) or ``unsupported_archive`` (415).
    """
    if zipfile.is_zipfile(io.BytesIO(data)):
        archive, headers, manifest = _zip_headers(data, limits)
    else:
        archive, headers, manifest = _tar_headers(data, limits)
    for original, name, size in headers:
        if name in archive.sizes:
            raise ServiceError("invalid_archive", f"entry {name!r} appears twice")
        archive.sizes[name], archive._names[name] = size, original
    if manifest is not None:
        archive.manifest = _parse_manifest(manifest)
    return archive


def _is_manifest(name: str) -> bool:
    return PurePosixPath(name).name.lower() == MANIFEST and "/" not in name.strip("/")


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


Headers = list[tuple[str, str, int]]
"""(name in the archive, normalized path, declared size) of each mesh file."""


def _zip_headers(data: bytes, limits: ArchiveLimits) -> tuple[Archive, Headers, bytes | None]:
    budget = _Budget(limits)
    headers: Headers = []
    manifest = None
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
                if _is_manifest(name):
                    manifest = _read_zip_entry(archive, info, name, limits.max_entry_bytes)
                else:
                    headers.append((info.filename, name, info.file_size))
    except ZIP_ERRORS as exc:
        raise ServiceError("invalid_archive", f"cannot read the zip archive: {exc}") from exc
    except CORRUPT as exc:
        raise ServiceError("invalid_archive", f"cannot read the zip archive: {exc}") from exc
    archive = Archive(data, "zip", limits.max_entry_bytes)
    return archive, sorted(headers, key=lambda h: h[1]), manifest


def _read_zip_entry(archive: zipfile.ZipFile, info, name: str, cap: int) -> bytes | None:
    if info.file_size > cap:
        return None
    with archive.open(info) as handle:
        payload = handle.read(info.file_size + 1)
    if len(payload) != info.file_size:
        raise ServiceError("invalid_archive", f"entry {name!r} has a wrong size")
    return payload


def _zip_payloads(archive: Archive) -> Iterator[tuple[str, bytes | None]]:
    cap = archive.max_entry_bytes
    try:
        with zipfile.ZipFile(io.BytesIO(archive.data)) as zipped:
            for name, original in sorted(archive._names.items()):
                yield name, _read_zip_entry(zipped, zipped.getinfo(original), name, cap)
    except ZIP_ERRORS + CORRUPT as exc:
        raise ServiceError("invalid_archive", f"cannot read the zip archive: {exc}") from exc


def _tar_headers(data: bytes, limits: ArchiveLimits) -> tuple[Archive, Headers, bytes | None]:
    budget = _Budget(limits)
    headers: Headers = []
    manifest = None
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
                if _is_manifest(name) and member.size <= limits.max_entry_bytes:
                    handle = archive.extractfile(member)
                    manifest = handle.read() if handle is not None else b""
                elif not _is_manifest(name):
                    headers.append((member.name, name, member.size))
    except tarfile.ReadError as exc:
        if data[:3] in COMPRESSED_MAGIC or data[:2] in COMPRESSED_MAGIC:
            raise ServiceError("invalid_archive", f"cannot read the archive: {exc}") from exc
        raise ServiceError(
            "unsupported_archive", "the file is neither a zip nor a tar archive"
        ) from exc
    except (tarfile.TarError, EOFError, OSError, zlib.error, ValueError) as exc:
        raise ServiceError("invalid_archive", f"cannot read the tar archive: {exc}") from exc
    return Archive(data, "tar", limits.max_entry_bytes), headers, manifest


def _tar_payloads(archive: Archive) -> Iterator[tuple[str, bytes | None]]:
    """The wanted members in archive order: one sequential pass, even when compressed."""
    cap = archive.max_entry_bytes
    wanted = {original: name for name, original in archive._names.items()}
    try:
        with tarfile.open(fileobj=io.BytesIO(archive.data), mode="r:*") as tarred:
            for member in tarred:
                name = wanted.get(member.name) if member.isfile() else None
                if name is None:
                    continue
                if member.size > cap:
                    yield name, None
                    continue
                handle = tarred.extractfile(member)
                yield name, handle.read() if handle is not None else b""
    except (tarfile.TarError, EOFError, OSError, zlib.error, ValueError) as exc:
        raise ServiceError("invalid_archive", f"cannot read the tar archive: {exc}") from exc


def _parse_manifest(payload: bytes) -> dict[str, dict[str, object]]:
    try:
        text = payload.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ServiceError("invalid_manifest", "manifest.csv is not UTF-8 text") from exc
    try:
        return _manifest_rows(csv.DictReader(io.StringIO(text)))
    except csv.Error as exc:
        raise ServiceError("invalid_manifest", f"manifest.csv: {exc}") from exc


def _manifest_rows(reader: csv.DictReader) -> dict[str, dict[str, object]]:
    if reader.fieldnames is None or "file" not in reader.fieldnames:
        raise ServiceError("invalid_manifest", "manifest.csv needs a 'file' column")
    rows: dict[str, dict[str, object]] = {}
    for line, row in enumerate(reader, start=2):
        name = (row.get("file") or "").strip()
        if not name:
            raise ServiceError("invalid_manifest", f"manifest.csv line {line} has no file")
        rows[PurePosixPath(name).as_posix()] = {
            key: value if key == "external_id" else typed_cell(value)
            for key, value in row.items()
            if key and key != "file" and value
        }
    return rows


def typed_cell(text: str) -> object:
    """A manifest cell as metadata: a JSON number, ``true``, ``false`` or ``null`` becomes that
    value; anything else stays text (``007``, ``1e400``, ``"x"`` and `` 5`` included)."""
    if text in ("true", "false", "null"):
        return json.loads(text)
    if text != text.strip() or not NUMBER.fullmatch(text):
        return text
    value = json.loads(text)
    if isinstance(value, float) and not math.isfinite(value):
        return text
    if isinstance(value, int) and abs(value) > 2**63 - 1:
        return text
    return value
