"""Meshes for the service tests: small closed shapes built in code, as file bytes."""

from __future__ import annotations

import io

import trimesh

from service.testing import LiveServer, free_port

from conftest import make_blob

__all__ = ["LiveServer", "free_port", "mesh_bytes", "sample_shapes"]


def mesh_bytes(mesh: trimesh.Trimesh, file_type: str = "stl") -> bytes:
    """A mesh file's content."""
    buffer = io.BytesIO()
    mesh.export(buffer, file_type=file_type)
    return buffer.getvalue()


def sample_shapes() -> dict[str, trimesh.Trimesh]:
    """Distinct small closed shapes built in code."""
    stretched = make_blob(2)
    stretched.apply_scale((1.0, 1.6, 0.7))
    return {
        "box": trimesh.creation.box((1.0, 2.0, 3.0)),
        "slab": trimesh.creation.box((3.0, 3.0, 0.6)),
        "ball": trimesh.creation.icosphere(3),
        "blob": make_blob(3),
        "stretched-blob": stretched,
        "capsule": trimesh.creation.capsule(height=3.0, radius=0.5, count=(24, 24)),
        "cylinder": trimesh.creation.cylinder(radius=1.0, height=0.8, sections=48),
        "torus": trimesh.creation.torus(2.0, 0.6, major_sections=48, minor_sections=24),
    }
