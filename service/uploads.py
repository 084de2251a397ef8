"""Reading an upload before anything is stored: its format, its mesh, its metadata."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import PurePosixPath

from service.errors import ServiceError
from service.json_input import check_metadata, check_value, loads
from vhks.errors import MeshError
from vhks.mesh import SUPPORTED_FORMATS, normalize_format


@dataclass(frozen=True)
class Upload:
    """A mesh file that passed validation, with what the client said about it.

    Parameters
    ----------
    data : bytes
        The file.
    name : str
        Its file name (no folders).
    file_type : str
        Its format.
    external_id : str or None
        The client's key for it.
    metadata : dict
        JSON object stored with the shape.
    metadata_given : bool
        Whether the client sent metadata.
    """

    data: bytes
    name: str
    file_type: str
    external_id: str | None = None
    metadata: dict = field(default_factory=dict)
    metadata_given: bool = False
    """Whether the client sent metadata (an upload without it keeps what is stored)."""


def read_upload(
    data: bytes,
    filename: str | None,
    explicit_format: str | None,
    max_bytes: int,
    external_id: str | None = None,
    metadata: dict | None = None,
) -> Upload:
    """Check what an upload says about itself: format, size, names and metadata.

    Whether the bytes are a usable mesh is checked by a worker
    (:meth:`service.jobs.JobQueue.validate`): parsing costs time and memory the
    HTTP process must not spend.

    Raises
    ------
    ServiceError
        ``unsupported_format``, ``payload_too_large``, ``invalid_mesh`` (empty),
        ``invalid_metadata`` or ``validation_error``.
    """
    file_type = mesh_format(filename, explicit_format)
    check_size(len(data), max_bytes)
    if not data:
        raise ServiceError("invalid_mesh", "the mesh file is empty")
    name = PurePosixPath(filename or f"upload.{file_type}").name[-MAX_NAME_CHARS:]
    _check_text(name, "the file name")
    if external_id is not None:
        _check_text(external_id, "external_id")
    return Upload(
        data, name, file_type, external_id, check_metadata(metadata or {}), metadata is not None
    )


MAX_NAME_CHARS = 255
"""A file name is kept to its last 255 characters (the extension stays)."""


def _check_text(text: str, what: str) -> None:
    check_value(text, what, 1, "validation_error")


def mesh_format(filename: str | None, explicit: str | None) -> str:
    """The format of an upload from ``format`` or the file name's extension."""
    candidate = explicit or PurePosixPath(filename or "").suffix
    if not candidate:
        raise ServiceError(
            "unsupported_format",
            "the file name has no extension; give the 'format' field "
            f"({', '.join(SUPPORTED_FORMATS)})",
        )
    try:
        return normalize_format(candidate)
    except MeshError as exc:
        raise ServiceError(
            "unsupported_format", str(exc), {"supported": SUPPORTED_FORMATS}
        ) from None


def check_size(size: int, max_bytes: int, what: str = "the file") -> None:
    """``payload_too_large`` for a body over its cap."""
    if size > max_bytes:
        raise ServiceError("payload_too_large", f"{what} is {size} bytes; the cap is {max_bytes}")


def parse_metadata(text: str | None) -> dict | None:
    """The ``metadata`` form field: a JSON object within the caps (``invalid_metadata``).

    None when the field is absent or blank.
    """
    if text is None or text.strip() == "":
        return None
    return check_metadata(loads(text, "metadata", code="invalid_metadata"))
