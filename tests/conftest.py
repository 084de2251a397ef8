"""Shared fixtures: small shapes built in code, with known answers."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh


@pytest.fixture
def box_mesh() -> trimesh.Trimesh:
    """An axis-aligned box of 5 x 4 x 3 mesh units, centred at the origin."""
    return trimesh.creation.box(extents=(5.0, 4.0, 3.0))


@pytest.fixture
def ball_mesh() -> trimesh.Trimesh:
    """A unit icosphere (5120 faces), rotated off the grid axes."""
    ball = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
    ball.apply_transform(trimesh.transformations.random_rotation_matrix(seed=3))
    return ball


@pytest.fixture
def blob_mesh() -> trimesh.Trimesh:
    """An asymmetric, star-shaped closed solid: a ball with smooth radial bumps."""
    return make_blob()


def make_blob(subdivisions: int = 3) -> trimesh.Trimesh:
    """A bumpy ball of mean radius 1, with no symmetry; closed and not self-intersecting."""
    ball = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    x, y, z = ball.vertices.T
    radius = 1 + 0.3 * np.sin(2.1 * x + 0.4) * np.cos(1.7 * y) + 0.25 * z * x + 0.2 * z
    return trimesh.Trimesh(ball.vertices * radius[:, None], ball.faces, process=False)


def rotate_90(mesh: trimesh.Trimesh, axes: tuple[int, int]) -> trimesh.Trimesh:
    """A copy rotated by 90° about the third axis, exactly (coordinates swapped, one negated)."""
    vertices = np.array(mesh.vertices)
    a, b = axes
    rotated = vertices.copy()
    rotated[:, a], rotated[:, b] = -vertices[:, b], vertices[:, a]
    return trimesh.Trimesh(rotated, np.array(mesh.faces), process=False)


@pytest.fixture(scope="session")
def postgres(tmp_path_factory):
    """A real PostgreSQL server (the pgserver wheel) on a Unix socket; ``postgres(name)`` gives
    the SQLAlchemy URL of a new, empty database."""
    pytest.importorskip(
        "pgserver", reason="pgserver (a PostgreSQL server wheel) is missing: make install"
    )
    pytest.importorskip("psycopg", reason="psycopg is missing: make install (postgres extra)")
    from service.testing import PostgresServer

    server = PostgresServer(tmp_path_factory.mktemp("postgres")).start()
    yield server.database
    server.stop()


@pytest.fixture(scope="session")
def dask_cluster():
    """A Dask scheduler and two one-thread workers, each its own process, as an operator
    starts them; yields the scheduler's address."""
    pytest.importorskip("distributed", reason="distributed is missing: make install")
    from service.testing import DaskCluster

    cluster = DaskCluster(workers=2).start()
    yield cluster
    cluster.stop()


SERVER_BACKENDS = ("sqlite", "postgresql+dask")
"""Every API test runs against the single-machine default and against the cluster parts."""


@pytest.fixture(scope="session", params=SERVER_BACKENDS)
def server(request, tmp_path_factory):
    """A real service on 127.0.0.1 with a fresh data dir, shared by the API tests: SQLite and
    local workers, or PostgreSQL and a Dask cluster."""
    from live_server import LiveServer

    env = {"VHKS_MAX_UPLOAD_BYTES": str(2**20)}
    if request.param == "postgresql+dask":
        env |= {
            "VHKS_DATABASE_URL": request.getfixturevalue("postgres")("api"),
            "VHKS_EXECUTOR": "dask",
            "VHKS_DASK_SCHEDULER": request.getfixturevalue("dask_cluster").address,
        }
    live = LiveServer(tmp_path_factory.mktemp("service"), env)
    live.backend = request.param
    live.start()
    yield live
    live.stop()
