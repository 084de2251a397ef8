"""Every error the service answers with: one table from error code to HTTP status.

The domain layer raises :class:`ServiceError` with a code of :data:`ERRORS`;
the HTTP layer (:mod:`service.api.handlers`) turns it into the envelope
``{"error": {"code", "message", "details"}}`` with the code's status. Nothing
here imports the web framework, so worker processes can use the codes too.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class ErrorSpec:
    """How one error code is answered.

    Parameters
    ----------
    status : int
        HTTP status of a request that fails with this code.
    meaning : str
        What the code says, for the documentation.
    job_status : int or None
        For the codes a job can end with: the status of an upload sent with
        ``?wait=true`` whose job failed so (the upload itself was accepted).
    """

    status: int
    meaning: str
    job_status: int | None = None


ERRORS: dict[str, ErrorSpec] = {
    # the request
    "bad_request": ErrorSpec(400, "the request cannot be read (not JSON, wrong field kind)"),
    "invalid_metadata": ErrorSpec(400, "the metadata field is not a JSON object"),
    "invalid_cursor": ErrorSpec(400, "the paging cursor is not one the API returned"),
    "invalid_archive": ErrorSpec(400, "the archive is damaged or cannot be read"),
    "unsafe_archive": ErrorSpec(400, "the archive holds links, devices or paths outside it"),
    "invalid_manifest": ErrorSpec(400, "manifest.csv cannot be read or lacks its file column"),
    "unauthorized": ErrorSpec(401, "a write without the configured API key"),
    "forbidden": ErrorSpec(403, "the request is not allowed"),
    "not_found": ErrorSpec(404, "no such path"),
    "collection_not_found": ErrorSpec(404, "no collection of that name"),
    "shape_not_found": ErrorSpec(404, "no shape of that id in the collection"),
    "job_not_found": ErrorSpec(404, "no job of that id"),
    "snapshot_not_found": ErrorSpec(404, "no snapshot of that name"),
    "method_not_allowed": ErrorSpec(405, "the path does not take this method"),
    "conflict": ErrorSpec(409, "the request conflicts with the stored state"),
    "collection_exists": ErrorSpec(409, "a collection of that name exists"),
    "collection_not_ready": ErrorSpec(409, "the collection's vocabulary is still being trained"),
    "collection_failed": ErrorSpec(
        409, "the collection has no vocabulary (its training failed)", job_status=422
    ),
    "external_id_exists": ErrorSpec(409, "another shape of the collection has this external_id"),
    "shape_not_indexed": ErrorSpec(409, "the shape has no bag yet (pending or failed)"),
    "payload_too_large": ErrorSpec(413, "the body or file is over its size cap"),
    "archive_too_large": ErrorSpec(413, "the archive has too many files or bytes inside"),
    "unsupported_format": ErrorSpec(415, "the mesh format is not one of off, obj, ply, stl, glb"),
    "unsupported_archive": ErrorSpec(415, "the file is neither a zip nor a tar archive"),
    "validation_error": ErrorSpec(422, "a field is missing, of the wrong type or out of range"),
    "invalid_mesh": ErrorSpec(422, "the mesh cannot be read or described", job_status=422),
    "no_valid_mesh": ErrorSpec(422, "no file of the archive could be accepted"),
    "empty_archive": ErrorSpec(422, "the archive holds no files"),
    "too_many_requests": ErrorSpec(429, "too many requests"),
    # the work (a search by file runs it in the request; an upload in its job)
    "timeout": ErrorSpec(504, "describing the mesh ran past its time limit", job_status=422),
    "memory_exceeded": ErrorSpec(
        422, "describing the mesh ran out of the worker's memory cap", job_status=422
    ),
    "worker_died": ErrorSpec(503, "the worker process stopped on every attempt", job_status=422),
    "deleted": ErrorSpec(409, "the shape was deleted before its job finished", job_status=422),
    "job_failed": ErrorSpec(422, "the job failed without a recorded reason", job_status=422),
    "internal_error": ErrorSpec(503, "the work failed inside the service; retry", job_status=503),
    "recipe_unserved": ErrorSpec(
        409,
        "shapes of the collection have no stored samples for the recipe and could not be "
        "described again",
        job_status=409,
    ),
    "mesh_missing": ErrorSpec(
        503, "the stored file of the shape is missing; upload it again", job_status=503
    ),
    "storage_full": ErrorSpec(507, "the service's disk is full; nothing was stored"),
    "storage_unavailable": ErrorSpec(503, "the service could not write its storage; retry"),
    "busy": ErrorSpec(503, "too many queries are being described; retry shortly"),
    "unavailable": ErrorSpec(503, "the service cannot answer now"),
}
"""Every error code, its HTTP status and meaning. A request that fails
unexpectedly (a defect) answers 500 with ``internal_error``."""

GENERIC_CODES: dict[int, str] = {
    400: "bad_request",
    401: "unauthorized",
    403: "forbidden",
    404: "not_found",
    405: "method_not_allowed",
    409: "conflict",
    413: "payload_too_large",
    415: "unsupported_format",
    422: "validation_error",
    429: "too_many_requests",
    503: "unavailable",
    504: "timeout",
}
"""The code of an error the web framework raises itself, by its status."""


class ServiceError(Exception):
    """A request that cannot be served, named by an error code of :data:`ERRORS`.

    Parameters
    ----------
    code : str
        A key of :data:`ERRORS`; it fixes the HTTP status.
    message : str
        What went wrong, for a person.
    details : Any, optional
        JSON-ready context.
    """

    def __init__(self, code: str, message: str, details: Any = None) -> None:
        if code not in ERRORS:
            raise KeyError(f"unknown error code {code!r}")
        super().__init__(message)
        self.code, self.message, self.details = code, message, details

    @property
    def status(self) -> int:
        """HTTP status of the reply."""
        return ERRORS[self.code].status


def markdown_table() -> str:
    """:data:`ERRORS` as the markdown table of the documentation's error page."""
    rows = ["| code | status | waited upload | meaning |", "|---|---|---|---|"]
    for code, spec in sorted(ERRORS.items(), key=lambda item: (item[1].status, item[0])):
        job = "" if spec.job_status is None else str(spec.job_status)
        rows.append(f"| `{code}` | {spec.status} | {job} | {spec.meaning} |")
    return "\n".join(rows) + "\n"


def job_failure_status(code: str | None) -> int:
    """HTTP status of a waited-for upload whose job failed with ``code``."""
    spec = ERRORS.get(code or "job_failed")
    return spec.job_status if spec is not None and spec.job_status is not None else 422


def not_found(kind: str, key: object) -> ServiceError:
    """A missing resource of ``kind`` (``collection``, ``shape``, ``job``)."""
    return ServiceError(f"{kind}_not_found", f"no {kind} {key!r}")


def not_indexed(shape_id: int, state: str) -> ServiceError:
    """A shape that has no bag or pictures yet."""
    return ServiceError("shape_not_indexed", f"shape {shape_id} is {state}")
