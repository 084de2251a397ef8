"""Request ids and the service's log lines, as text or as JSON.

Every request gets an id: the client's ``X-Request-ID`` when it is a plain token,
else a new one. It is returned in the ``X-Request-ID`` header and in error
bodies, and every log line written while the request is served carries it.
"""

from __future__ import annotations

import contextvars
import json
import logging
import re
import uuid
from datetime import UTC, datetime

REQUEST_ID = contextvars.ContextVar("request_id", default="-")
"""The id of the request being served (``-`` outside a request)."""
CLIENT_ID = re.compile(r"^[A-Za-z0-9._:-]{1,128}$")
"""A request id a client may choose."""


def request_id_from(header: str | None) -> str:
    """The client's id when it is a plain token of at most 128 characters, else a new one."""
    if header is not None and CLIENT_ID.match(header):
        return header
    return uuid.uuid4().hex


class RequestIdFilter(logging.Filter):
    """Put the current request id on every record (``record.request_id``)."""

    def filter(self, record: logging.LogRecord) -> bool:
        record.request_id = REQUEST_ID.get()
        return True


class JsonFormatter(logging.Formatter):
    """One JSON object per line: time, level, logger, request id, message, exception."""

    def format(self, record: logging.LogRecord) -> str:
        entry = {
            "time": datetime.fromtimestamp(record.created, UTC).isoformat(),
            "level": record.levelname.lower(),
            "logger": record.name,
            "request_id": getattr(record, "request_id", "-"),
            "message": record.getMessage(),
        }
        if record.exc_info:
            entry["exception"] = self.formatException(record.exc_info)
        return json.dumps(entry, ensure_ascii=False)


TEXT_FORMAT = "%(asctime)s %(levelname)s %(name)s [%(request_id)s] %(message)s"


def log_config(log_format: str, level: str) -> dict:
    """A :func:`logging.config.dictConfig` for the service and uvicorn.

    Parameters
    ----------
    log_format : {"text", "json"}
        Line format.
    level : str
        Level name of the service's and uvicorn's loggers (``"info"``, ...).
    """
    formatter = (
        {"()": "service.logs.JsonFormatter"} if log_format == "json" else {"format": TEXT_FORMAT}
    )
    handler = {
        "class": "logging.StreamHandler",
        "formatter": "main",
        "filters": ["request_id"],
        "stream": "ext://sys.stderr",
    }
    loggers = ("service", "vhks", "uvicorn", "uvicorn.error")
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "filters": {"request_id": {"()": "service.logs.RequestIdFilter"}},
        "formatters": {"main": formatter},
        "handlers": {"main": handler},
        "loggers": {
            **{name: {"handlers": ["main"], "level": level.upper(), "propagate": False}
               for name in loggers},
            "uvicorn.access": {"handlers": [], "propagate": False},
        },
    }  # fmt: skip
