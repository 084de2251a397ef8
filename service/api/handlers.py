"""The error envelope of every HTTP reply: ``{"error": {"code", "message", "details"}}``."""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DataError, OperationalError
from starlette.exceptions import HTTPException as StarletteHTTPException

from service.db.session import database_error
from service.errors import GENERIC_CODES, ServiceError
from service.logs import REQUEST_ID

logger = logging.getLogger(__name__)


def error_response(
    status: int, code: str, message: str, details: Any = None, headers: dict | None = None
) -> JSONResponse:
    """A JSON reply in the error envelope, with the request's id."""
    error = {"code": code, "message": message, "details": details, "request_id": REQUEST_ID.get()}
    body = {"error": error}
    return JSONResponse(body, status_code=status, headers=headers)


def validation_problems(errors: list[dict]) -> tuple[str, list[dict]]:
    """A one-line summary and the list of problems of a pydantic validation."""
    problems = [
        {"location": list(e.get("loc", ())), "message": e.get("msg", ""), "type": e.get("type")}
        for e in errors
    ]
    summary = "; ".join(
        f"{'.'.join(str(p) for p in item['location'])}: {item['message']}" for item in problems
    )
    return summary or "invalid request", problems


def install_handlers(app: FastAPI) -> None:
    """Route every exception type to the envelope."""

    @app.exception_handler(ServiceError)
    async def _service_error(_request: Request, exc: ServiceError) -> JSONResponse:
        return error_response(exc.status, exc.code, exc.message, exc.details)

    @app.exception_handler(StarletteHTTPException)
    async def _http_error(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
        code = GENERIC_CODES.get(exc.status_code, "error")
        return error_response(exc.status_code, code, str(exc.detail), None, exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _validation_error(_request: Request, exc: RequestValidationError) -> JSONResponse:
        summary, problems = validation_problems(exc.errors())
        return error_response(422, "validation_error", summary, problems)

    @app.exception_handler(RecursionError)
    async def _too_deep(_request: Request, _exc: RecursionError) -> JSONResponse:
        return error_response(400, "bad_request", "the request nests too deeply")

    @app.exception_handler(DataError)
    async def _unstorable(_request: Request, exc: DataError) -> JSONResponse:
        logger.warning("the database refused a value: %s", exc.orig)
        message = "a value of this request cannot be stored (too long, or a character refused)"
        return error_response(422, "validation_error", message)

    @app.exception_handler(OperationalError)
    async def _database_error(_request: Request, exc: OperationalError) -> JSONResponse:
        logger.error("database error: %s", exc)
        error = database_error(exc)
        return error_response(error.status, error.code, error.message)

    @app.exception_handler(Exception)
    async def _unexpected(_request: Request, exc: Exception) -> JSONResponse:
        logger.exception("unhandled error", exc_info=exc)
        return error_response(500, "internal_error", "internal server error")
