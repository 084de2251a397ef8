"""Service settings, read from ``VHKS_*`` environment variables (pydantic-settings)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, SecretStr, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

MiB = 2**20


class Settings(BaseSettings):
    """Settings of one service instance.

    Every field is read from the environment variable ``VHKS_<FIELD>`` (e.g.
    ``VHKS_DATA_DIR``, ``VHKS_WORKERS``) or from a ``.env`` file.
    """

    model_config = SettingsConfigDict(env_prefix="VHKS_", env_file=".env", extra="ignore")

    data_dir: Path = Field(Path("var"), description="folder of the database and stored meshes")
    database_url: str | None = Field(
        None, description="SQLAlchemy URL; default sqlite:///<data_dir>/vhks.db"
    )
    blob_store: Path | None = Field(
        None,
        description="folder of the stored meshes; default <data_dir>/blobs (replicas share one)",
    )
    follow_interval_s: float = Field(
        0.25,
        gt=0,
        le=10,
        description="seconds between polls of the changes other replicas commit",
    )
    replica_lease_s: float = Field(
        10.0,
        ge=3,
        description="seconds without a heartbeat after which a replica's running jobs are "
        "queued again",
    )
    change_retention_s: float = Field(
        3600.0,
        ge=60,
        description="age after which logged changes are deleted (a replica further behind "
        "rebuilds its indexes)",
    )
    workers: int = Field(2, ge=1, le=64, description="worker processes that describe meshes")
    query_workers: int = Field(
        1,
        ge=1,
        le=64,
        description="worker processes for searches by file and upload checks; while they are "
        "busy the dispatcher runs as many fewer jobs",
    )
    validate_timeout_s: float = Field(
        30.0, gt=0, description="limit of checking that an upload is a readable mesh"
    )
    executor: Literal["process", "dask"] = Field(
        "process", description="where jobs run: local worker processes, or a Dask cluster"
    )
    dask_scheduler: str | None = Field(
        None, description="the Dask scheduler's address (with executor 'dask')"
    )
    job_timeout_s: float = Field(300.0, gt=0, description="wall-clock limit of one job")
    job_memory_mb: int = Field(
        4096, ge=0, description="address-space cap of a worker process in MiB (0: none)"
    )
    job_max_attempts: int = Field(3, ge=1, le=10, description="tries of a job whose worker died")
    search_threads: int = Field(
        0,
        ge=0,
        le=256,
        description="threads of one index search, each scanning a slice of the "
        "collection (0: one per core)",
    )
    search_codes_from: int = Field(
        2**23,  # service.index.CODES_FROM
        ge=0,
        description="stored values (shapes × vector length) from which a collection's index "
        "keeps 8-bit codes of its vectors and a single search scans them first (0: never)",
    )
    max_waiting: int = Field(
        16,
        ge=1,
        le=1000,
        description="requests that may wait on a worker at once (?wait=true uploads and "
        "searches by file); beyond, an upload answers 202 at once and a search 503",
    )
    search_timeout_s: float = Field(60.0, gt=0, description="limit of describing a query mesh")
    max_upload_bytes: int = Field(64 * MiB, ge=1, description="largest mesh upload")
    max_archive_bytes: int = Field(512 * MiB, ge=1, description="largest archive upload")
    max_archive_entries: int = Field(2000, ge=1, description="most files in one archive")
    max_archive_uncompressed_bytes: int = Field(
        2048 * MiB, ge=1, description="largest total size of an archive's files"
    )
    shutdown_timeout_s: float = Field(
        10.0, gt=0, description="longest wait for open requests when the service is stopped"
    )
    max_header_bytes: int = Field(
        65_536, ge=4096, description="largest request line plus headers of one request"
    )
    log_format: Literal["text", "json"] = Field(
        "text", description="log lines as text or as one JSON object each"
    )
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="origins allowed by CORS, comma-separated"
    )
    api_key: SecretStr | None = Field(
        None, description="when set, write endpoints need 'Authorization: Bearer <key>'"
    )

    @model_validator(mode="after")
    def _lease_outlasts_beats(self) -> Settings:
        # heartbeats come every second: a lease of a few beats survives a slow one
        if self.replica_lease_s < 3 * max(self.follow_interval_s, 1.0):
            raise ValueError(
                "VHKS_REPLICA_LEASE_S must be at least 3 × max(VHKS_FOLLOW_INTERVAL_S, 1 s)"
            )
        return self

    @field_validator("cors_origins", mode="before")
    @classmethod
    def _split_origins(cls, value: object) -> object:
        if isinstance(value, str):
            return [origin.strip() for origin in value.split(",") if origin.strip()]
        return value

    @property
    def sqlalchemy_url(self) -> str:
        """The database URL in use."""
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'vhks.db').as_posix()}"

    @property
    def snapshot_dir(self) -> Path:
        """Folder of the snapshots the API takes."""
        return self.data_dir / "snapshots"

    @property
    def blob_dir(self) -> Path:
        """Folder of the stored mesh files."""
        return self.blob_store or self.data_dir / "blobs"
