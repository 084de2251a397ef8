"""ASGI middleware: the API key and body caps (checked before a body is read), and metrics."""

from __future__ import annotations

import hmac
import json
import logging
import time

from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.errors import ERRORS
from service.logs import REQUEST_ID, request_id_from
from service.metrics import Metrics
from service.settings import Settings

MULTIPART_SLACK = 2**20
"""Bytes allowed above a file cap for the multipart framing and other fields."""


access = logging.getLogger("service.access")
logger = logging.getLogger(__name__)
WRITE_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})


def needs_key(method: str, path: str, content_type: str) -> bool:
    """Whether a request costs writes or worker time, or reads everything: writes, searches
    by file, and snapshots.

    A search by stored shape or vector is a read; a search by file is described
    by a worker, so it is guarded like a write.
    """
    if path.startswith("/v1/snapshots"):
        return True  # a snapshot holds everything: reading one is guarded too
    if method not in WRITE_METHODS or not path.startswith("/v1/"):
        return False
    if path.rstrip("/").endswith("/search"):
        return content_type.startswith("multipart/")
    return True


def presented_key(authorization: str | None, x_api_key: str | None) -> str | None:
    """The key a request presents: ``Authorization: Bearer KEY`` or ``X-API-Key: KEY``."""
    if authorization and authorization.lower().startswith("bearer "):
        return authorization[7:].strip()
    return x_api_key


def key_matches(given: str | None, expected: str) -> bool:
    """Constant-time comparison of a presented key with the configured one."""
    if given is None:
        return False
    return hmac.compare_digest(given.encode("utf-8", "replace"), expected.encode())


class ApiKeyGuard:
    """Answer 401 before the body is read when a guarded request lacks the key.

    Active only when ``VHKS_API_KEY`` is set; see :func:`needs_key` for what is guarded.
    """

    def __init__(self, app: ASGIApp, settings: Settings) -> None:
        self.app = app
        self.key = settings.api_key.get_secret_value() if settings.api_key else None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and self.key is not None:
            headers = Headers(scope=scope)  # the first of repeated headers, as the app reads
            guarded = needs_key(scope["method"], scope["path"], headers.get("content-type", ""))
            given = presented_key(headers.get("authorization"), headers.get("x-api-key"))
            if guarded and not key_matches(given, self.key):
                await _unauthorized(send)
                return
        await self.app(scope, receive, send)


class BodyLimit:
    """Answer 413 in the error envelope when a request body passes its cap.

    The cap is the archive cap for ``.../archives`` and the upload cap for
    everything else, plus :data:`MULTIPART_SLACK`. A declared
    ``Content-Length`` over the cap is refused before any byte is read; a
    streamed body is cut off as soon as it passes the cap.
    """

    def __init__(self, app: ASGIApp, settings: Settings) -> None:
        self.app = app
        self.settings = settings

    def _limit(self, path: str) -> int:
        if path.rstrip("/").endswith("/archives"):
            return self.settings.max_archive_bytes + MULTIPART_SLACK
        return self.settings.max_upload_bytes + MULTIPART_SLACK

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self._limit(scope["path"])
        declared = dict(scope["headers"]).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            await _too_large(send, limit)
            return
        state = {"received": 0, "over": False, "started": False}

        async def limited_receive() -> Message:
            message = await receive()
            if message["type"] == "http.request":
                state["received"] += len(message.get("body", b""))
                if state["received"] > limit:
                    state["over"] = True
                    raise _BodyTooLargeError
            return message

        async def guarded_send(message: Message) -> None:
            if state["over"]:
                return  # the 413 below replaces whatever the app answers
            state["started"] = state["started"] or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, limited_receive, guarded_send)
        except _BodyTooLargeError:
            pass
        if state["over"] and not state["started"]:
            await _too_large(send, limit)


class _BodyTooLargeError(Exception):
    pass


async def _too_large(send: Send, limit: int) -> None:
    message = f"the request body is over the cap of {limit} bytes"
    await _error(send, "payload_too_large", message, {"limit": limit})


async def _unauthorized(send: Send) -> None:
    message = "this request needs 'Authorization: Bearer <VHKS_API_KEY>'"
    extra = [(b"www-authenticate", b"Bearer")]
    await _error(send, "unauthorized", message, None, extra)


async def _error(
    send: Send,
    code: str,
    message: str,
    details: object,
    extra: list | None = None,
    status: int | None = None,
) -> None:
    """An error envelope sent straight from the middleware (the app never ran)."""
    error = {"code": code, "message": message, "details": details, "request_id": REQUEST_ID.get()}
    body = json.dumps({"error": error})
    headers = [
        (b"content-type", b"application/json"),
        (b"content-length", str(len(body.encode())).encode()),
        (b"connection", b"close"),  # the unread body must not be taken for the next request
        *(extra or []),
    ]
    status = status or ERRORS[code].status
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body.encode()})


class RequestContext:
    """Give each request its id (``X-Request-ID`` in and out) and log one line per request."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = dict(scope["headers"])
        given = headers.get(b"x-request-id")
        request_id = request_id_from(given.decode("latin-1") if given else None)
        token = REQUEST_ID.set(request_id)
        started = time.perf_counter()
        status = {"code": 500}

        async def tagged_send(message: Message) -> None:
            if message["type"] == "http.response.start":
                status["code"], status["started"] = message["status"], True
                message["headers"] = [
                    *message.get("headers", []),
                    (b"x-request-id", request_id.encode()),
                ]
            await send(message)

        try:
            await self.app(scope, receive, tagged_send)
        except Exception:  # a defect: answer here, where the request id is still known
            logger.exception("unhandled error")
            if status.get("started"):
                raise
            status["code"] = 500
            await _error(tagged_send, "internal_error", "internal server error", None, status=500)
        finally:
            access.info(
                "%s %s %d %.1f ms",
                scope["method"],
                scope["path"],
                status["code"],
                (time.perf_counter() - started) * 1e3,
            )
            REQUEST_ID.reset(token)


class RequestMetrics:
    """Count requests and time them by route template (not by raw path)."""

    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.perf_counter()
        status = {"code": 500}

        async def recording_send(message: Message) -> None:
            if message["type"] == "http.response.start":
                status["code"] = message["status"]
            await send(message)

        try:
            await self.app(scope, receive, recording_send)
        finally:
            route = getattr(scope.get("route"), "path", "unmatched")
            method = scope["method"]
            self.metrics.requests.labels(method, route, str(status["code"])).inc()
            self.metrics.request_seconds.labels(method, route).observe(
                time.perf_counter() - started
            )
