"""The states of collections, shapes and jobs, and the kinds of jobs.

Values are the strings stored in the database and shown by the API.
"""

from __future__ import annotations

from enum import StrEnum


class CollectionState(StrEnum):
    """Whether a collection can take uploads and answer searches."""

    PREPARING = "preparing"
    """Its vocabulary is being trained by a job."""
    READY = "ready"
    FAILED = "failed"
    """Its vocabulary could not be trained; it takes no uploads."""


class ShapeState(StrEnum):
    """Where an uploaded shape is on its way into the index."""

    PENDING = "pending"
    INDEXED = "indexed"
    FAILED = "failed"


class JobState(StrEnum):
    """A durable job: queued, claimed by the dispatcher, then finished one way or the other."""

    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"

    @property
    def finished(self) -> bool:
        """Whether the job will not run again."""
        return self in (JobState.SUCCEEDED, JobState.FAILED)


class JobKind(StrEnum):
    """What a job does."""

    INGEST = "ingest"
    """Describe an uploaded shape and put its bag into the index."""
    VOCABULARY = "vocabulary"
    """Train the words of a collection created with ``vocabulary: synthetic``."""
    REINDEX = "reindex"
    """Fit words to the collection's own descriptor samples and re-encode every shape."""
    REDESCRIBE = "redescribe"
    """Describe an indexed shape again from its stored file, ahead of a re-index whose
    recipe its samples cannot serve; the shape stays searchable meanwhile."""
