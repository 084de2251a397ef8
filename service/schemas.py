"""Request and response models of the HTTP API (pydantic)."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from service.config import CollectionConfig
from service.db.models import Collection, Job, Shape, aware
from service.describing import recipe_name
from service.states import CollectionState, JobKind, JobState, ShapeState

MAX_K = 1000
MAX_OFFSET = 10_000
MAX_EXCLUDE = 10_000
MAX_BATCH = 100
MAX_ID = 2**63 - 1
RowId = Annotated[int, Field(ge=1, le=MAX_ID)]
"""A database id (faiss ids are int64)."""
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$"
TEXT_PATTERN = r"^[^\x00]*$"
"""Text a database stores: no NUL character."""


def iso(moment: datetime | None) -> str | None:
    """ISO 8601 in UTC (SQLite hands back naive UTC datetimes)."""
    if moment is None:
        return None
    return aware(moment).astimezone(UTC).isoformat().replace("+00:00", "Z")


class ErrorDetail(BaseModel):
    """What went wrong: a code of the error table, a message for people, context."""

    code: str = Field(description="stable, for programs (see the error table)")
    message: str = Field(description="for people; may change")
    details: Any = None
    request_id: str | None = Field(None, description="the request's X-Request-ID")


class ErrorBody(BaseModel):
    """The envelope of every error reply."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "error": {
                        "code": "shape_not_indexed",
                        "message": "shape 12 is pending",
                        "details": None,
                        "request_id": "7f3c9a0e5d2b4c1e",
                    }
                }
            ]
        }
    )

    error: ErrorDetail


class CollectionCreate(BaseModel):
    """A new collection: its name and the descriptor settings its shapes are described with."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={"examples": [{"name": "chairs", "config": {"target_voxels": 10000}}]},
    )

    name: str = Field(pattern=NAME_PATTERN, description="letters, digits, '_', '.', '-'")
    config: CollectionConfig = Field(default_factory=CollectionConfig)


class CollectionOut(BaseModel):
    """A collection: its settings, state, shape counts by state and vocabulary."""

    name: str
    state: CollectionState
    config: dict
    counts: dict[str, int]
    vocabulary: dict | None
    created_at: str | None

    @classmethod
    def build(cls, collection: Collection, counts: dict[str, int]) -> CollectionOut:
        states = {state.value: 0 for state in ShapeState} | counts
        states["total"] = sum(counts.values())
        return cls(
            name=collection.name,
            state=collection.state,
            config={**collection.config, "recipe": recipe_name(collection.config)},
            counts=states,
            vocabulary=collection.vocabulary_info,
            created_at=iso(collection.created_at),
        )


class CollectionList(BaseModel):
    """Every collection, by name."""

    items: list[CollectionOut]


class JobOut(BaseModel):
    """A durable job: what it does, its state, attempts, error and timing."""

    id: int
    kind: JobKind
    state: JobState
    attempts: int
    error: dict | None
    shape_id: int | None
    collection: str
    seconds: float | None
    created_at: str | None
    started_at: str | None
    finished_at: str | None

    @classmethod
    def build(cls, job: Job, collection: str) -> JobOut:
        return cls(
            id=job.id,
            kind=job.kind,
            state=job.state,
            attempts=job.attempts,
            error=job.error,
            shape_id=job.shape_id,
            collection=collection,
            seconds=job.seconds,
            created_at=iso(job.created_at),
            started_at=iso(job.started_at),
            finished_at=iso(job.finished_at),
        )


class ShapeOut(BaseModel):
    """A stored shape: its file, metadata, state, solid and description summaries."""

    id: int
    collection: str
    name: str
    external_id: str | None
    format: str
    size_bytes: int
    sha256: str
    metadata: dict
    state: ShapeState
    error: str | None
    voxels: int | None
    pitch: float | None
    geometry: dict | None
    description: dict | None
    timings: dict | None
    created_at: str | None
    indexed_at: str | None

    @classmethod
    def build(cls, shape: Shape, collection: str) -> ShapeOut:
        description = shape.description or {}
        return cls(
            id=shape.id,
            collection=collection,
            name=shape.name,
            external_id=shape.external_id,
            format=shape.format,
            size_bytes=shape.size_bytes,
            sha256=shape.sha256,
            metadata=shape.metadata_ or {},
            state=shape.state,
            error=shape.error,
            voxels=description.get("voxels"),
            pitch=description.get("pitch"),
            geometry=shape.geometry,
            description=shape.description,
            timings=description.get("timings"),
            created_at=iso(shape.created_at),
            indexed_at=iso(shape.indexed_at),
        )


class FeaturesOut(BaseModel):
    """A shape's vector: what search by vector compares."""

    shape_id: int
    dim: int
    bag: list[float] = Field(
        description="the vector under the collection's recipe (for 'bag': the bag of "
        "features, summing to 1; for the 'combined' recipes: weighted square roots of the "
        "bags, shape distributions and (combined_rigid) shell harmonics, and log ShapeDNA)"
    )
    sample_size: int
    descriptor_dim: int


class ShapeAccepted(BaseModel):
    """Reply to an upload: the shape and the job that indexes it."""

    shape: ShapeOut
    job: JobOut | None
    ignored: list[str] = Field(
        default_factory=list,
        description="fields of the upload not applied because the bytes were already stored "
        "with other values ('metadata', 'external_id'); PATCH the shape to change them",
    )


class ShapePatch(BaseModel):
    """A change of a shape's metadata or external id."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [{"metadata": {"color": "red"}, "mode": "merge", "external_id": "SKU-1"}]
        },
    )

    metadata: dict[str, Any] | None = Field(
        None, description="merged into the stored metadata, or replacing it (mode 'replace')"
    )
    mode: Literal["merge", "replace"] = "merge"
    external_id: str | None = Field(
        None,
        max_length=255,
        pattern=TEXT_PATTERN,
        description="set it; null removes it; absent keeps it",
    )


class ShapePage(BaseModel):
    """A page of shapes in upload order; pass ``next_cursor`` back as ``cursor``."""

    items: list[ShapeOut]
    next_cursor: str | None


class ArchiveItem(BaseModel):
    """A file of an archive that was accepted."""

    file: str
    shape: ShapeOut
    job: JobOut | None
    duplicate: bool


class ArchiveRejected(BaseModel):
    """A file of an archive that was refused, and why."""

    file: str
    error: ErrorDetail


class ArchiveAccepted(BaseModel):
    """Reply to an archive upload: the accepted files and the refused ones."""

    items: list[ArchiveItem]
    rejected: list[ArchiveRejected]


class SearchRequest(BaseModel):
    """JSON search: by a stored shape or by a bag."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "shape_id": 12,
                    "k": 5,
                    "exclude_self": True,
                    "filter": {"must": [{"key": "year", "range": {"gte": 2000}}]},
                }
            ]
        },
    )

    shape_id: RowId | None = None
    vector: list[float] | None = Field(None, max_length=65_536)
    k: int | None = Field(None, ge=1, le=MAX_K)
    filter: dict[str, Any] | None = Field(
        None,
        description="metadata filter: {key: value, ...} (every key equal), or "
        '{"must": [...], "should": [...], "must_not": [...]} of conditions '
        '{"key", "match": {"value" | "any"}} or {"key", "range": {"gt", "gte", "lt", "lte"}}',
    )
    offset: int = Field(0, ge=0, le=MAX_OFFSET, description="results to skip (paging with k)")
    max_distance: float | None = Field(
        None, ge=0, description="leave out results farther than this L1 distance"
    )
    exclude: list[RowId] = Field(
        default_factory=list, max_length=MAX_EXCLUDE, description="shape ids to leave out"
    )
    exclude_self: bool = Field(
        False, description="searching by shape_id: leave the query shape out"
    )
    with_features: bool = Field(False, description="add each result's bag")


class SearchHit(BaseModel):
    """One result: a stored shape, its L1 distance and what a results page shows of it."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "id": 7,
                    "external_id": "SKU-7",
                    "name": "chair.obj",
                    "distance": 0.0812,
                    "metadata": {"year": 2007},
                    "thumbnail_url": "/v1/collections/chairs/shapes/7/thumbnail",
                    "view_url": "/v1/collections/chairs/shapes/7/view",
                    "features": None,
                }
            ]
        }
    )

    id: int
    external_id: str | None
    name: str
    distance: float
    metadata: dict
    thumbnail_url: str = Field(description="the result's thumbnail (PNG)")
    view_url: str = Field(description="its boundary coloured by VHKS (PLY)")
    features: list[float] | None = Field(None, description="its bag, with with_features")


class SearchResponse(BaseModel):
    """The results of one search, nearest first, and its timings in milliseconds."""

    results: list[SearchHit]
    timings: dict[str, float]


class BatchSearchRequest(BaseModel):
    """Several searches by stored shape or bag, answered in one request."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "searches": [
                        {"shape_id": 12, "k": 3},
                        {"shape_id": 13, "k": 3, "filter": {"color": "red"}},
                    ]
                }
            ]
        },
    )

    searches: list[SearchRequest] = Field(min_length=1, max_length=MAX_BATCH)


class BatchSearchResponse(BaseModel):
    """One result list per search, in the order of the request."""

    results: list[SearchResponse]
    timings: dict[str, float]
