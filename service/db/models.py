"""SQLAlchemy 2 models: collections, shapes, features and jobs.

The database is the source of truth; the faiss indexes are rebuilt from the
``features`` table at start.
"""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy import (
    JSON,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship

from service.states import CollectionState, JobKind, JobState, ShapeState


def utcnow() -> datetime:
    """Timezone-aware current time (stored as UTC)."""
    return datetime.now(UTC)


def aware(moment: datetime) -> datetime:
    """A stored time as timezone-aware UTC (SQLite gives back naive values)."""
    return moment if moment.tzinfo is not None else moment.replace(tzinfo=UTC)


class Base(DeclarativeBase):
    """Declarative base; its metadata is what Alembic migrates."""


class Collection(Base):
    """A named set of shapes described with one fixed configuration."""

    __tablename__ = "collections"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    name: Mapped[str] = mapped_column(String(64), unique=True)
    config: Mapped[dict] = mapped_column(JSON)
    vocabulary: Mapped[bytes | None] = mapped_column(LargeBinary)
    vocabulary_info: Mapped[dict | None] = mapped_column(JSON)
    state: Mapped[str] = mapped_column(String(16), default=CollectionState.READY)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)

    shapes: Mapped[list[Shape]] = relationship(
        back_populates="collection", cascade="all, delete-orphan", passive_deletes=True
    )


class Shape(Base):
    """An uploaded mesh: its file, metadata, state and geometry summary."""

    __tablename__ = "shapes"
    __table_args__ = (
        UniqueConstraint("collection_id", "sha256", name="uq_shapes_collection_sha256"),
        Index("ix_shapes_collection_state", "collection_id", "state"),
        Index("ix_shapes_collection_external_id", "collection_id", "external_id"),
    )

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    collection_id: Mapped[int] = mapped_column(
        ForeignKey("collections.id", ondelete="CASCADE"), index=True
    )
    sha256: Mapped[str] = mapped_column(String(64))
    name: Mapped[str] = mapped_column(String(255))
    external_id: Mapped[str | None] = mapped_column(String(255))
    format: Mapped[str] = mapped_column(String(8))
    size_bytes: Mapped[int] = mapped_column(Integer)
    metadata_: Mapped[dict] = mapped_column("metadata", JSON, default=dict)
    state: Mapped[str] = mapped_column(String(16), default=ShapeState.PENDING)
    error: Mapped[str | None] = mapped_column(Text)
    geometry: Mapped[dict | None] = mapped_column(JSON)
    description: Mapped[dict | None] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    indexed_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))

    collection: Mapped[Collection] = relationship(back_populates="shapes")
    feature: Mapped[Feature | None] = relationship(
        cascade="all, delete-orphan", passive_deletes=True
    )


class Feature(Base):
    """A shape's vector (under its collection's recipe) and what re-encodes it.

    The boundary sample and the word-free parts are NULL for shapes described
    before recipes; a recipe that needs them describes those shapes again.
    """

    __tablename__ = "features"

    shape_id: Mapped[int] = mapped_column(
        ForeignKey("shapes.id", ondelete="CASCADE"), primary_key=True
    )
    collection_id: Mapped[int] = mapped_column(
        ForeignKey("collections.id", ondelete="CASCADE"), index=True
    )
    bag: Mapped[bytes] = mapped_column(LargeBinary)
    dim: Mapped[int] = mapped_column(Integer)
    sample_descriptors: Mapped[bytes] = mapped_column(LargeBinary)
    sample_weights: Mapped[bytes] = mapped_column(LargeBinary)
    sample_size: Mapped[int] = mapped_column(Integer)
    descriptor_dim: Mapped[int] = mapped_column(Integer)
    boundary_descriptors: Mapped[bytes | None] = mapped_column(LargeBinary)
    boundary_weights: Mapped[bytes | None] = mapped_column(LargeBinary)
    boundary_size: Mapped[int | None] = mapped_column(Integer)
    parts: Mapped[dict | None] = mapped_column(JSON)


class Picture(Base):
    """Pictures of a shape rendered at ingest: a thumbnail and a coloured 3D view."""

    __tablename__ = "pictures"

    shape_id: Mapped[int] = mapped_column(
        ForeignKey("shapes.id", ondelete="CASCADE"), primary_key=True
    )
    thumbnail: Mapped[bytes] = mapped_column(LargeBinary)
    view_mesh: Mapped[bytes] = mapped_column(LargeBinary)


class Job(Base):
    """Durable unit of work: recorded before the reply, run by a worker process."""

    __tablename__ = "jobs"
    __table_args__ = (Index("ix_jobs_state_id", "state", "id"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    kind: Mapped[str] = mapped_column(String(16), default=JobKind.INGEST)
    collection_id: Mapped[int] = mapped_column(
        ForeignKey("collections.id", ondelete="CASCADE"), index=True
    )
    shape_id: Mapped[int | None] = mapped_column(
        ForeignKey("shapes.id", ondelete="SET NULL"), index=True
    )
    state: Mapped[str] = mapped_column(String(16), default=JobState.QUEUED)
    claimed_by: Mapped[str | None] = mapped_column(String(36))
    """The replica whose dispatcher runs it (while ``running``)."""
    options: Mapped[dict | None] = mapped_column(JSON)
    """What the job was asked for beyond its kind (a re-index's ``recipe``)."""
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    error: Mapped[dict | None] = mapped_column(JSON)
    seconds: Mapped[float | None] = mapped_column(Float)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    started_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True))


class IdSequence(Base):
    """The largest id ever given in a table, so that no id is handed out twice."""

    __tablename__ = "id_sequences"

    name: Mapped[str] = mapped_column(String(32), primary_key=True)
    last: Mapped[int] = mapped_column(Integer)


class Change(Base):
    """One committed change of what searches see, for other replicas to follow.

    Ids come from :func:`~service.db.session.next_id`, whose row lock orders the
    writers: ids are gap-free and committed in their order, so a follower that
    has applied id n needs exactly the rows after n.
    """

    __tablename__ = "changes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    collection_id: Mapped[int] = mapped_column(Integer)
    shape_id: Mapped[int | None] = mapped_column(Integer)
    """The shape whose bag or card changed; None when the collection itself changed."""
    origin: Mapped[str] = mapped_column(String(36))
    """The replica that made the change (it applied it already)."""
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class Replica(Base):
    """A running ``vhks serve`` process: where it runs, and when it was last seen."""

    __tablename__ = "replicas"

    id: Mapped[str] = mapped_column(String(36), primary_key=True)
    host: Mapped[str] = mapped_column(String(255))
    pid: Mapped[int] = mapped_column(Integer)
    started_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    seen_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    applied: Mapped[int] = mapped_column(Integer, default=0)
    """The last change it has applied to its indexes."""
