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
def server(tmp_path_factory):
    """A real service on 127.0.0.1 with a fresh data dir, shared by the API tests."""
    from live_server import LiveServer

    live = LiveServer(tmp_path_factory.mktemp("service"), {"VHKS_MAX_UPLOAD_BYTES": str(2**20)})
    live.start()
    yield live
    live.stop()
