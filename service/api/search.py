"""Search: rank a collection's shapes by L1 distance to a query mesh, shape or bag."""

from __future__ import annotations

import time
from typing import Annotated
from urllib.parse import quote

import numpy as np
from fastapi import APIRouter, Query, Request
from fastapi.concurrency import run_in_threadpool
from pydantic import ValidationError
from starlette.datastructures import UploadFile

from service import json_input
from service.api.handlers import validation_problems
from service.catalog import CollectionInfo
from service.context import Services, ServicesDep, require_api_key
from service.db.models import Shape
from service.errors import ServiceError, not_found, not_indexed
from service.filters import parse_filter
from service.index import BagIndex
from service.schemas import (
    MAX_K,
    BatchSearchRequest,
    BatchSearchResponse,
    ErrorBody,
    SearchHit,
    SearchRequest,
    SearchResponse,
)
from service.states import CollectionState
from service.uploads import check_size, mesh_format

router = APIRouter(prefix="/v1/collections/{name}", tags=["search"])
DEFAULT_K = 10
FLOAT32_MAX = float(np.finfo(np.float32).max)

OPENAPI_BODY = {
    "requestBody": {
        "content": {
            "application/json": {"schema": SearchRequest.model_json_schema()},
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "properties": {
                        "file": {"type": "string", "format": "binary"},
                        "format": {"type": "string"},
                        "k": {"type": "integer"},
                        "filter": {"type": "string", "description": "JSON object"},
                    },
                    "required": ["file"],
                }
            },
        }
    }
}


@router.post(
    "/search",
    response_model=SearchResponse,
    openapi_extra=OPENAPI_BODY,
    responses={code: {"model": ErrorBody} for code in (400, 404, 409, 413, 415, 422, 503, 504)},
)
async def search(
    name: str,
    request: Request,
    services: ServicesDep,
    k: Annotated[int | None, Query(ge=1, le=MAX_K)] = None,
) -> SearchResponse:
    """Shapes nearest to a query, by L1 distance between bags, ties broken by id.

    The query is a mesh file (multipart ``file``; described in the worker pool,
    not stored), or JSON ``{"shape_id": ...}`` or ``{"vector": [...]}``. ``k``
    (default 10) is a query parameter or a body field; ``filter`` keeps the
    shapes whose metadata equals every given key.
    """
    started = time.perf_counter()
    content_type = request.headers.get("content-type", "")
    if content_type.startswith("multipart/form-data"):
        # worker compute: the key, when one is set (the middleware checked it already)
        require_api_key(
            services, request.headers.get("authorization"), request.headers.get("x-api-key")
        )
        form = await request.form()
        body, upload = _form_request(form)
        data = await upload.read()
        query = (data, upload.filename, _text_field(form, "format"))
    else:
        body, query = _json_request(await request.body()), None
    k = k or body.k or DEFAULT_K
    reply = await run_in_threadpool(_search, services, name, body, query, k)
    reply.timings["total_ms"] = (time.perf_counter() - started) * 1e3
    return reply


BATCH_BODY = {
    "requestBody": {
        "required": True,
        "content": {"application/json": {"schema": BatchSearchRequest.model_json_schema()}},
    }
}


@router.post(
    "/search/batch",
    response_model=BatchSearchResponse,
    openapi_extra=BATCH_BODY,
    responses={code: {"model": ErrorBody} for code in (400, 404, 409, 422)},
)
async def search_batch(name: str, request: Request, services: ServicesDep) -> BatchSearchResponse:
    """Many searches by stored shape or bag in one request, one result list each.

    Body ``{"searches": [{"shape_id" | "vector", "k", "filter", "offset",
    "max_distance", "exclude", "exclude_self", "with_features"}, ...]}`` (at most
    100); those without a filter are ranked in one faiss call.
    """
    started = time.perf_counter()
    fields = json_input.loads(
        await request.body() or b"{}", "the body", value_code="validation_error"
    )
    if not isinstance(fields, dict):
        raise ServiceError("bad_request", "the body must be a JSON object")
    try:
        batch = BatchSearchRequest.model_validate(fields)
    except ValidationError as exc:
        summary, problems = validation_problems(
            exc.errors(include_url=False, include_context=False)
        )
        raise ServiceError("validation_error", summary, problems) from None
    for position, body in enumerate(batch.searches):
        if (body.shape_id is None) == (body.vector is None):
            raise ServiceError(
                "validation_error", f"search {position}: give exactly one of 'shape_id' or 'vector'"
            )
    reply = await run_in_threadpool(_search_batch, services, name, batch)
    reply.timings["total_ms"] = (time.perf_counter() - started) * 1e3
    return reply


def _search_batch(services: Services, name: str, batch: BatchSearchRequest) -> BatchSearchResponse:
    collection = _ready(services, name)
    clock = time.perf_counter()
    searches = [
        (body, _query_bag(services, collection, body, None), body.k or DEFAULT_K)
        for body in batch.searches
    ]
    lookup = (time.perf_counter() - clock) * 1e3
    clock = time.perf_counter()
    ranked = _rank(services, collection, searches)
    timings = {"lookup_ms": lookup, "search_ms": (time.perf_counter() - clock) * 1e3}
    return BatchSearchResponse(
        results=[SearchResponse(results=hits, timings={}) for hits in ranked], timings=timings
    )


def _form_request(form) -> tuple[SearchRequest, UploadFile]:
    upload = form.get("file")
    if not isinstance(upload, UploadFile):
        raise ServiceError("bad_request", "a multipart search needs a 'file' field")
    fields = {}
    if _text_field(form, "k"):
        fields["k"] = _text_field(form, "k")
    if _text_field(form, "filter"):
        fields["filter"] = json_input.loads(
            _text_field(form, "filter"), "filter", value_code="validation_error"
        )
    return _validated(fields), upload


def _text_field(form, name: str) -> str | None:
    value = form.get(name)
    if value is not None and not isinstance(value, str):
        raise ServiceError("bad_request", f"the form field {name!r} must be text, not a file")
    return value


def _json_request(raw: bytes) -> SearchRequest:
    fields = json_input.loads(raw or b"{}", "the body", value_code="validation_error")
    if not isinstance(fields, dict):
        raise ServiceError("bad_request", "the body must be a JSON object")
    body = _validated(fields)
    if (body.shape_id is None) == (body.vector is None):
        raise ServiceError(
            "validation_error", "give exactly one of 'shape_id', 'vector' or a 'file' upload"
        )
    return body


def _validated(fields: dict) -> SearchRequest:
    try:
        return SearchRequest.model_validate(fields)
    except ValidationError as exc:
        errors = exc.errors(include_url=False, include_context=False)
        summary, problems = validation_problems(errors)
        raise ServiceError("validation_error", summary, problems) from None


def _search(
    services: Services,
    name: str,
    body: SearchRequest,
    query: tuple[bytes, str | None, str | None] | None,
    k: int,
) -> SearchResponse:
    timings: dict[str, float] = {}
    collection = _ready(services, name)
    clock = time.perf_counter()
    bag = _query_bag(services, collection, body, query)
    stage = "describe_ms" if query is not None else "lookup_ms"
    timings[stage] = (time.perf_counter() - clock) * 1e3
    clock = time.perf_counter()
    (hits,) = _rank(services, collection, [(body, bag, k)])
    timings["search_ms"] = (time.perf_counter() - clock) * 1e3
    return SearchResponse(results=hits, timings=timings)


def _ready(services: Services, name: str) -> CollectionInfo:
    collection = services.catalog.get(name)
    if collection.state != CollectionState.READY:
        raise ServiceError("collection_not_ready", f"collection {name!r} is {collection.state}")
    return collection


Search = tuple[SearchRequest, np.ndarray, int]
"""A search to rank: its request, its query bag (V,) and its k."""


def _rank(services: Services, collection: CollectionInfo, searches: list[Search]) -> list[list]:
    """Hits of each search; those without a filter share one faiss call."""
    for body, _, _ in searches:
        parse_filter(body.filter)  # a bad filter is refused even in an empty collection
    index = services.indexes.get(collection.id)
    if index is None:
        return [[] for _ in searches]
    for body, bag, _ in searches:
        if bag.shape[0] == index.dim:
            continue
        if body.vector is None:  # the service made it: a re-index changed the recipe meanwhile
            raise ServiceError(
                "unavailable", "the collection's vectors changed during this search; retry"
            )
        raise ServiceError(
            "validation_error",
            f"the vector has {bag.shape[0]} values; this collection's vectors have {index.dim}",
        )
    ranked: list = [None] * len(searches)
    plain = [i for i, (body, _, _) in enumerate(searches) if not body.filter]
    if plain:
        wanted = max(_wanted(*searches[i][::2]) for i in plain)
        bags = np.stack([searches[i][1] for i in plain])
        for i, raw in zip(plain, index.search_many(bags, wanted), strict=True):
            ranked[i] = raw
    for i, (body, bag, k) in enumerate(searches):
        if body.filter:
            allowed = index.matching(parse_filter(body.filter))
            empty = (np.empty(0, np.int64), np.empty(0, np.float32))
            ranked[i] = index.search(bag, _wanted(body, k), allowed) if len(allowed) else empty
    return [
        _hits(index, collection.name, body, *_page(body, k, *raw))
        for (body, _, k), raw in zip(searches, ranked, strict=True)
    ]


def _wanted(body: SearchRequest, k: int) -> int:
    """Neighbours to fetch so that paging and exclusions still leave k."""
    return k + body.offset + len(body.exclude) + int(body.exclude_self)


def _page(
    body: SearchRequest, k: int, ids: np.ndarray, distances: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Leave out excluded ids and far results, then skip ``offset`` and keep ``k``."""
    left_out = set(body.exclude)
    if body.exclude_self and body.shape_id is not None:
        left_out.add(body.shape_id)
    keep = np.array([shape_id not in left_out for shape_id in ids.tolist()], dtype=bool)
    if body.max_distance is not None:
        keep &= distances <= body.max_distance
    ids, distances = ids[keep], distances[keep]
    return ids[body.offset : body.offset + k], distances[body.offset : body.offset + k]


def _query_bag(
    services: Services,
    collection: CollectionInfo,
    body: SearchRequest,
    query: tuple[bytes, str | None, str | None] | None,
) -> np.ndarray:
    if query is not None:
        data, filename, explicit = query
        file_type = mesh_format(filename, explicit)
        check_size(len(data), services.settings.max_upload_bytes)
        if not data:
            raise ServiceError("invalid_mesh", "the mesh file is empty")
        if not services.waiting.acquire(blocking=False):
            raise ServiceError("busy", "too many queries are being described; try again shortly")
        try:
            return services.queue.query_bag(
                data, file_type, collection.config, collection.vocabulary
            )
        finally:
            services.waiting.release()
    if body.shape_id is not None:
        return _stored_bag(services, collection, body.shape_id)
    vector = np.asarray(body.vector, dtype=np.float64)
    if not np.all(np.abs(vector) <= FLOAT32_MAX):
        raise ServiceError(
            "validation_error", f"the vector holds values beyond float32 (±{FLOAT32_MAX:.3g})"
        )
    return vector.astype(np.float32)


def _stored_bag(services: Services, collection: CollectionInfo, shape_id: int) -> np.ndarray:
    index = services.indexes.get(collection.id)
    vector = index.vector(shape_id) if index is not None else None
    if vector is not None:
        return vector
    with services.sessions() as session:
        shape = session.get(Shape, shape_id)
        if shape is None or shape.collection_id != collection.id:
            raise not_found("shape", shape_id)
    raise not_indexed(shape_id, shape.state)


def _hits(
    index: BagIndex,
    collection: str,
    body: SearchRequest,
    ids: np.ndarray,
    distances: np.ndarray,
) -> list[SearchHit]:
    hits = []
    base = f"/v1/collections/{quote(collection, safe='')}/shapes"
    cards = index.cards(ids.tolist())
    for shape_id, distance, card in zip(ids.tolist(), distances.tolist(), cards, strict=True):
        if card is None:  # removed between the search and now
            continue
        features = None
        if body.with_features:
            vector = index.vector(shape_id)
            features = vector.tolist() if vector is not None else None
        hits.append(
            SearchHit(
                id=shape_id,
                external_id=card.external_id,
                name=card.name,
                distance=float(distance),
                metadata=card.metadata,
                thumbnail_url=f"{base}/{shape_id}/thumbnail",
                view_url=f"{base}/{shape_id}/view",
                features=features,
            )
        )
    return hits
