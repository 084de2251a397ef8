"""JSON from clients, read under bounds: depth, size, finite numbers, valid Unicode.

Anything stored or passed to the database goes through :func:`check_value` first,
so a stored value can always be serialized, listed and filtered on.
"""

from __future__ import annotations

import json
import math
from typing import Any

from service.errors import ServiceError

MAX_DEPTH = 32
"""Deepest nesting of arrays and objects in a request body."""
MAX_METADATA_DEPTH = 8
"""Deepest nesting inside a shape's metadata."""
MAX_METADATA_BYTES = 65_536
"""Largest metadata object, as compact UTF-8 JSON."""
INT64 = 2**63 - 1
"""Largest integer magnitude (SQLite and most clients hold 64-bit integers)."""


def loads(
    raw: bytes | str, what: str, code: str = "bad_request", value_code: str | None = None
) -> Any:
    """Parse JSON text; NaN and Infinity are not numbers here.

    Raises
    ------
    ServiceError
        ``code`` (``bad_request`` by default) for text that is not JSON or nests
        deeper than :data:`MAX_DEPTH`; ``value_code`` (default ``code``) for a
        number that is not finite, an integer beyond 64 bits or a lone surrogate.
    """
    try:
        value = json.loads(raw, parse_constant=_reject_constant)
    except RecursionError:
        raise ServiceError(code, f"{what} nests deeper than {MAX_DEPTH} levels") from None
    except (json.JSONDecodeError, UnicodeDecodeError, ValueError) as exc:
        raise ServiceError(code, f"{what} is not valid JSON: {exc}") from None
    check_value(value, what, MAX_DEPTH, value_code or code, depth_code=code)
    return value


def check_value(
    value: Any, what: str, max_depth: int, code: str, depth_code: str | None = None
) -> None:
    """Check a parsed JSON value: depth, finite numbers, 64-bit integers, valid Unicode.

    Raises
    ------
    ServiceError
        ``code`` naming the first problem found (``depth_code``, default ``code``,
        for nesting deeper than ``max_depth``).
    """
    if problem := _scalar_problem(value):
        raise ServiceError(code, f"{what} {problem}")
    # containers only: a long array of numbers formats no place name unless one is wrong
    stack: list[tuple[Any, int, str]] = [(value, 0, what)] if isinstance(value, dict | list) else []
    while stack:
        item, depth, where = stack.pop()
        if depth >= max_depth:
            raise ServiceError(depth_code or code, f"{where} nests deeper than {max_depth} levels")
        pairs = item.items() if isinstance(item, dict) else enumerate(item)
        for key, child in pairs:
            if isinstance(key, str) and (problem := _text_problem(key)):
                raise ServiceError(code, f"a key of {where} {problem}")
            if isinstance(child, dict | list):
                stack.append((child, depth + 1, f"{where}[{key!r}]"))
            elif problem := _scalar_problem(child):
                raise ServiceError(code, f"{where}[{key!r}] {problem}")


def check_metadata(metadata: Any) -> dict:
    """A shape's metadata: a JSON object within the depth and size caps.

    Raises
    ------
    ServiceError
        ``invalid_metadata``.
    """
    if not isinstance(metadata, dict):
        raise ServiceError("invalid_metadata", "metadata must be a JSON object")
    check_value(metadata, "metadata", MAX_METADATA_DEPTH, "invalid_metadata")
    size = len(json.dumps(metadata, separators=(",", ":"), ensure_ascii=False).encode())
    if size > MAX_METADATA_BYTES:
        raise ServiceError(
            "invalid_metadata", f"metadata is {size} bytes of JSON; the cap is {MAX_METADATA_BYTES}"
        )
    return metadata


def _scalar_problem(item: Any) -> str | None:
    """What is wrong with a JSON scalar, or None (containers are not checked here)."""
    if isinstance(item, float):
        return None if math.isfinite(item) else "is not a finite number"
    if isinstance(item, str):
        return _text_problem(item)
    if isinstance(item, int) and not isinstance(item, bool) and abs(item) > INT64:
        return "is an integer beyond 64 bits"
    return None


def _text_problem(text: str) -> str | None:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return "holds a lone surrogate (not valid Unicode)"
    if "\x00" in text:  # no database text type stores it (PostgreSQL refuses it)
        return "holds a NUL character"
    return None


def _reject_constant(name: str) -> None:
    raise ValueError(f"{name} is not a JSON number")
