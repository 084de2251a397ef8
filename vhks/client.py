"""A Python client of the vhks shape-search service (sync, on httpx).

```python
from vhks.client import Client

with Client("http://127.0.0.1:8000", api_key=None) as vhks:
    shape = vhks.upload("default", "chair.obj", metadata={"sku": "C-1"}, wait=True)
    hits = vhks.search("default", shape_id=shape["shape"]["id"], k=5, exclude_self=True)
```

Needs the ``client`` extra (``pip install 'vhks[client]'``). Every error reply
raises :class:`ApiError`, which carries the service's error envelope.
"""

from __future__ import annotations

import json
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any
from urllib.parse import quote

try:
    import httpx
except ImportError as error:  # pragma: no cover - the extra is missing
    raise ImportError("the vhks client needs httpx: pip install 'vhks[client]'") from error

KEEP = object()
"""Left out of a patch: the stored value stays."""
MeshSource = str | Path | bytes
"""A mesh to send: a file path, or the file's bytes (then give ``name`` or ``format``)."""


class ApiError(Exception):
    """An error reply of the service.

    Attributes
    ----------
    status : int
        HTTP status.
    code : str
        The error code (see the service's error table).
    message : str
        What went wrong.
    details : Any
        JSON context of the error.
    request_id : str or None
        The request's id, as in the server's logs.
    """

    def __init__(
        self,
        status: int,
        code: str,
        message: str,
        details: Any = None,
        request_id: str | None = None,
    ) -> None:
        super().__init__(f"{status} {code}: {message}")
        self.status, self.code, self.message = status, code, message
        self.details, self.request_id = details, request_id


class Client:
    """Calls of the HTTP API, one method each.

    Parameters
    ----------
    base_url : str
        Where the service answers.
    api_key : str, optional
        Sent as ``Authorization: Bearer`` with every request.
    timeout : float
        Seconds of one request (uploads with ``wait`` block until indexed).
    transport : httpx.BaseTransport, optional
        For tests (e.g. a mock transport).
    """

    def __init__(
        self,
        base_url: str = "http://127.0.0.1:8000",
        api_key: str | None = None,
        timeout: float = 300.0,
        transport: httpx.BaseTransport | None = None,
    ) -> None:
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self._http = httpx.Client(
            base_url=base_url.rstrip("/"), headers=headers, timeout=timeout, transport=transport
        )

    def close(self) -> None:
        """Close the connection pool."""
        self._http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # -- collections --------------------------------------------------------

    def create_collection(self, name: str, config: Mapping[str, Any] | None = None) -> dict:
        """Create a collection; ``config`` fixes how its shapes are described."""
        return self._json("POST", "/v1/collections", json={"name": name, "config": config or {}})

    def collections(self) -> list[dict]:
        """All collections."""
        return self._json("GET", "/v1/collections")["items"]

    def collection(self, name: str) -> dict:
        """A collection's config, state, counts and vocabulary."""
        return self._json("GET", f"/v1/collections/{_segment(name)}")

    def reindex(self, name: str, recipe: str | None = None) -> dict:
        """Start re-indexing a collection with words fitted to its own shapes: the job.

        ``recipe`` switches the collection's descriptor recipe
        (``combined_inout_spatial``, ``combined_inout``, ``combined_spatial``,
        ``combined_robust``, ``combined_surface``, ``combined_rigid``, ``combined`` or
        ``bag``); shapes whose stored parts cannot serve it are described
        again first (the job then waits for them).
        """
        body = {"recipe": recipe} if recipe is not None else None
        path = f"/v1/collections/{_segment(name)}/vocabulary"
        return self._json("POST", path, json=body)["job"]

    def delete_collection(self, name: str) -> None:
        """Delete a collection with everything in it."""
        self._json("DELETE", f"/v1/collections/{_segment(name)}")

    # -- shapes -------------------------------------------------------------

    def upload(
        self,
        collection: str,
        mesh: MeshSource,
        *,
        name: str | None = None,
        metadata: Mapping[str, Any] | None = None,
        external_id: str | None = None,
        format: str | None = None,
        wait: bool = False,
    ) -> dict:
        """Upload a mesh: ``{"shape", "job", "ignored"}`` (with ``wait``, once indexed)."""
        fields = _fields(metadata=metadata, external_id=external_id, format=format)
        return self._json(
            "POST",
            f"{_shapes(collection)}",
            params={"wait": "true"} if wait else None,
            files={"file": _file(mesh, name, format)},
            data=fields,
        )

    def upload_archive(self, collection: str, archive: MeshSource, name: str = "a.zip") -> dict:
        """Upload a zip or tar(.gz) of meshes (+ manifest.csv): ``{"items", "rejected"}``."""
        path = f"/v1/collections/{_segment(collection)}/archives"
        return self._json("POST", path, files={"file": _file(archive, name, None)})

    def upsert(
        self,
        collection: str,
        external_id: str,
        mesh: MeshSource,
        *,
        name: str | None = None,
        metadata: Mapping[str, Any] | None = None,
        format: str | None = None,
    ) -> dict:
        """Create or replace the shape of an external id."""
        return self._json(
            "PUT",
            f"{_shapes(collection)}/by-external-id/{_segment(external_id)}",
            files={"file": _file(mesh, name, format)},
            data=_fields(metadata=metadata, format=format),
        )

    def shapes(
        self,
        collection: str,
        *,
        state: str | None = None,
        external_id: str | None = None,
        page_size: int = 100,
    ) -> Iterator[dict]:
        """Every shape of a collection in upload order, fetched a page at a time."""
        cursor = None
        while True:
            params = {"limit": page_size, "state": state, "external_id": external_id}
            params["cursor"] = cursor
            page = self._json("GET", _shapes(collection), params=_present(params))
            yield from page["items"]
            cursor = page["next_cursor"]
            if cursor is None:
                return

    def shape(self, collection: str, shape_id: int) -> dict:
        """One shape."""
        return self._json("GET", f"{_shapes(collection)}/{int(shape_id)}")

    def shape_by_external_id(self, collection: str, external_id: str) -> dict:
        """The shape of an external id."""
        return self._json("GET", f"{_shapes(collection)}/by-external-id/{_segment(external_id)}")

    def patch_shape(
        self,
        collection: str,
        shape_id: int,
        *,
        metadata: Mapping[str, Any] | None = None,
        replace: bool = False,
        external_id: str | object | None = KEEP,
    ) -> dict:
        """Merge (or, with ``replace``, replace) a shape's metadata, and set its external id
        (``None`` removes it; left out, it is kept)."""
        body: dict[str, Any] = {"mode": "replace" if replace else "merge"}
        if metadata is not None:
            body["metadata"] = dict(metadata)
        if external_id is not KEEP:
            body["external_id"] = external_id
        return self._json("PATCH", f"{_shapes(collection)}/{int(shape_id)}", json=body)

    def delete_shape(self, collection: str, shape_id: int) -> None:
        """Delete a shape; it leaves the index at once."""
        self._json("DELETE", f"{_shapes(collection)}/{int(shape_id)}")

    def mesh(self, collection: str, shape_id: int) -> bytes:
        """The uploaded file, byte for byte."""
        return self._bytes(f"{_shapes(collection)}/{int(shape_id)}/mesh")

    def thumbnail(self, collection: str, shape_id: int) -> bytes:
        """The shape's PNG thumbnail."""
        return self._bytes(f"{_shapes(collection)}/{int(shape_id)}/thumbnail")

    def features(self, collection: str, shape_id: int) -> list[float]:
        """The shape's bag of features."""
        return self._json("GET", f"{_shapes(collection)}/{int(shape_id)}/features")["bag"]

    # -- jobs ---------------------------------------------------------------

    def job(self, job_id: int) -> dict:
        """One job."""
        return self._json("GET", f"/v1/jobs/{int(job_id)}")

    def wait_job(self, job_id: int, timeout: float = 600.0, poll: float = 0.2) -> dict:
        """Poll a job until it has succeeded or failed.

        Raises
        ------
        TimeoutError
            When it is still queued or running after ``timeout`` seconds.
        """
        deadline = time.monotonic() + timeout
        while True:
            job = self.job(job_id)
            if job["state"] in ("succeeded", "failed"):
                return job
            if time.monotonic() > deadline:
                raise TimeoutError(f"job {job_id} is still {job['state']} after {timeout:g} s")
            time.sleep(poll)

    # -- search -------------------------------------------------------------

    def search(
        self,
        collection: str,
        *,
        mesh: MeshSource | None = None,
        shape_id: int | None = None,
        vector: Sequence[float] | None = None,
        k: int = 10,
        filter: Mapping[str, Any] | None = None,
        format: str | None = None,
        name: str | None = None,
        **options: Any,
    ) -> list[dict]:
        """The nearest shapes to a mesh, a stored shape or a bag.

        ``options`` are the JSON search's other fields (``offset``, ``max_distance``,
        ``exclude``, ``exclude_self``, ``with_features``); a search by mesh takes
        ``k`` and ``filter`` only.
        """
        path = f"/v1/collections/{_segment(collection)}/search"
        if mesh is not None:
            if options:
                raise TypeError(f"a search by mesh takes k and filter only, not {sorted(options)}")
            fields = _fields(filter=filter, format=format) | {"k": str(k)}
            reply = self._json("POST", path, files={"file": _file(mesh, name, format)}, data=fields)
        else:
            body = _search_body(shape_id, vector, k, filter, options)
            reply = self._json("POST", path, json=body)
        return reply["results"]

    def search_batch(self, collection: str, searches: Sequence[Mapping[str, Any]]) -> list[list]:
        """Several searches by ``shape_id`` or ``vector`` in one request; results in order."""
        path = f"/v1/collections/{_segment(collection)}/search/batch"
        reply = self._json("POST", path, json={"searches": [dict(s) for s in searches]})
        return [entry["results"] for entry in reply["results"]]

    # -- plumbing -------------------------------------------------------------

    def _request(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        reply = self._http.request(method, path, **kwargs)
        if reply.status_code >= 400:
            raise _error(reply)
        return reply

    def _json(self, method: str, path: str, **kwargs: Any) -> Any:
        reply = self._request(method, path, **kwargs)
        return reply.json() if reply.content else None

    def _bytes(self, path: str) -> bytes:
        return self._request("GET", path).content


def _error(reply: httpx.Response) -> ApiError:
    try:
        error = reply.json()["error"]
    except (ValueError, KeyError, TypeError):
        text = reply.text[:200] or reply.reason_phrase
        return ApiError(reply.status_code, "http_error", text, None, None)
    return ApiError(
        reply.status_code,
        error.get("code", "error"),
        error.get("message", ""),
        error.get("details"),
        error.get("request_id") or reply.headers.get("x-request-id"),
    )


def _search_body(shape_id, vector, k, filter, options) -> dict:
    if (shape_id is None) == (vector is None):
        raise TypeError("give exactly one of mesh, shape_id or vector")
    body: dict[str, Any] = {"k": k, **options}
    if shape_id is not None:
        body["shape_id"] = int(shape_id)
    else:
        body["vector"] = [float(v) for v in vector]
    if filter:
        body["filter"] = dict(filter)
    return body


def _file(source: MeshSource, name: str | None, format: str | None) -> tuple[str, bytes]:
    if isinstance(source, bytes):
        if name is None and format is None:
            raise TypeError("bytes need a name= with an extension, or a format=")
        return name or f"mesh.{format}", source
    path = Path(source)
    return name or path.name, path.read_bytes()


def _fields(**values: Any) -> dict[str, str]:
    """Form fields: JSON for mappings, text otherwise; absent ones left out."""
    fields = {}
    for key, value in values.items():
        if value is not None:
            fields[key] = json.dumps(value) if isinstance(value, Mapping) else str(value)
    return fields


def _present(params: dict) -> dict:
    return {key: value for key, value in params.items() if value is not None}


def _segment(text: str) -> str:
    return quote(str(text), safe="")


def _shapes(collection: str) -> str:
    return f"/v1/collections/{_segment(collection)}/shapes"
