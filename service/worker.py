"""Work done in the worker processes: describe a mesh, encode its bag, train words.

Everything here runs in a spawned child (see :mod:`service.jobs`) and returns
plain picklable values; errors come back as :class:`JobError` so the parent
can tell a bad mesh (final) from a crashed worker (retried).
"""

from __future__ import annotations

import io
import logging
import os
import signal
import time
from pathlib import Path

import numpy as np
import trimesh

from service.config import CollectionConfig
from vhks import DescribeConfig, describe, load_mesh
from vhks.bof import Vocabulary, sample_descriptors
from vhks.errors import VhksError
from vhks.render import descriptor_colors, thumbnail_png
from vhks.threads import limit_threads

logger = logging.getLogger(__name__)

THUMBNAIL_SIZE = 192
"""Edge of the thumbnail PNG in pixels."""


class JobError(Exception):
    """A job's final error, with a machine-readable code (picklable across processes)."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(code, message)
        self.code, self.message = code, message

    def __str__(self) -> str:
        return self.message


class _DeadlineError(Exception):
    """Raised in the worker when a job's wall-clock limit passes."""


def initialize(memory_mb: int) -> None:
    """Set up a worker process: one BLAS thread, an address-space cap.

    Parameters
    ----------
    memory_mb : int
        Cap on the process's virtual memory in MiB; 0 leaves it unlimited.
    """
    _warm_up_native_libraries()
    limit_threads(1)  # several workers on few cores (see vhks.threads)
    if memory_mb > 0:
        import resource

        limit = memory_mb * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    signal.signal(signal.SIGALRM, _on_alarm)


def _warm_up_native_libraries() -> None:
    """Run the solver's native code once before the memory cap is set.

    OpenBLAS sets up its work buffers on first use and aborts the process when
    that allocation fails; doing it under no cap lets a job over the cap fail
    with ``MemoryError`` (a clear job error) instead of killing the worker.
    """
    import trimesh

    from vhks.laplacian import neumann_laplacian
    from vhks.spectrum import eigenpairs
    from vhks.voxelize import voxelize

    solid = voxelize(trimesh.creation.box((1.0, 2.0, 3.0)), target_voxels=300)
    laplacian = neumann_laplacian(solid)
    for solver in ("cholmod", "dense"):
        eigenpairs(laplacian, solid.mass, 8, solver)
    np.ones((256, 256)) @ np.ones((256, 256))


def _on_alarm(_signum, _frame) -> None:
    raise _DeadlineError


def _guarded(timeout_s: float, work, *args):
    """Run ``work(*args)`` under a wall-clock limit, mapping errors to JobError."""
    signal.setitimer(signal.ITIMER_REAL, timeout_s)
    try:
        return work(*args)
    except _DeadlineError:
        raise JobError("timeout", f"the job ran past its limit of {timeout_s:g} s") from None
    except MemoryError:
        raise JobError("memory_exceeded", "the job ran out of its memory cap") from None
    except VhksError as exc:
        raise JobError("invalid_mesh", str(exc)) from None
    except JobError:
        raise
    except Exception as exc:
        logger.exception("job failed")
        raise JobError("internal_error", f"{type(exc).__name__}: {exc}") from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _vocabulary(blob: bytes) -> Vocabulary:
    path = io.BytesIO(blob)
    return Vocabulary.load(path)


def geometry_summary(mesh) -> dict:
    """JSON-ready figures of a loaded mesh: counts, bounding box, area, closedness."""
    bounds = np.asarray(mesh.bounds, dtype=float)
    return {
        "vertices": len(mesh.vertices),
        "faces": len(mesh.faces),
        "bbox_min": bounds[0].tolist(),
        "bbox_max": bounds[1].tolist(),
        "area": float(mesh.area),
        "watertight": bool(mesh.is_watertight),
    }


def _ingest(path: str, file_type: str, config: dict, vocabulary: bytes, sample_size: int) -> dict:
    describe_config = _describe_config(config)
    started = time.perf_counter()
    mesh = load_mesh(Path(path), file_type)
    description = describe(mesh, describe_config)
    words = _vocabulary(vocabulary)
    bag = words.encode(description.descriptor, description.weights)
    sample = sample_descriptors(description.descriptor, description.weights, sample_size)
    thumbnail, view_mesh = _pictures(mesh, description)
    summary = description.summary()
    summary["seconds"] = time.perf_counter() - started
    return {
        "thumbnail": thumbnail,
        "view_mesh": view_mesh,
        "bag": bag.astype(np.float32).tobytes(),
        "dim": int(bag.shape[0]),
        "sample_descriptors": sample.descriptors.astype(np.float32).tobytes(),
        "sample_weights": sample.weights.astype(np.float32).tobytes(),
        "sample_size": len(sample.weights),
        "descriptor_dim": int(sample.descriptors.shape[1]),
        "geometry": geometry_summary(mesh),
        "description": summary,
        "pid": os.getpid(),
    }


def _pictures(mesh, description) -> tuple[bytes, bytes]:
    """A PNG thumbnail and the boundary coloured by its first three VHKS values (PLY)."""
    colors = descriptor_colors(mesh, description)
    coloured = trimesh.Trimesh(
        mesh.vertices,
        mesh.faces,
        vertex_colors=np.round(colors * 255).astype(np.uint8),
        process=False,
    )
    return thumbnail_png(mesh, THUMBNAIL_SIZE), coloured.export(file_type="ply")


def ingest(
    path: str,
    file_type: str,
    config: dict,
    vocabulary: bytes,
    sample_size: int,
    timeout_s: float,
) -> dict:
    """Describe a stored mesh file and encode its bag.

    Parameters
    ----------
    path : str
        The stored mesh file.
    file_type : str
        Its format.
    config : dict
        Collection settings (:class:`service.config.CollectionConfig` as a dict).
    vocabulary : bytes
        The collection's vocabulary as ``.npz`` bytes.
    sample_size : int
        Descriptors kept for re-encoding.
    timeout_s : float
        Wall-clock limit.

    Returns
    -------
    dict
        ``bag`` (float32 bytes, V values), ``sample_descriptors`` (float32 bytes,
        n × D), ``sample_weights`` (float32 bytes, n), sizes, ``geometry`` and
        ``description`` summaries.
    """
    return _guarded(timeout_s, _ingest, path, file_type, config, vocabulary, sample_size)


def _query_bag(data: bytes, file_type: str, config: dict, vocabulary: bytes) -> bytes:
    description = describe(data, _describe_config(config), file_type)
    return _vocabulary(vocabulary).encode(description.descriptor, description.weights).tobytes()


def query_bag(
    data: bytes, file_type: str, config: dict, vocabulary: bytes, timeout_s: float
) -> bytes:
    """The bag (float32 bytes) of a query mesh given as bytes; nothing is stored."""
    return _guarded(timeout_s, _query_bag, data, file_type, config, vocabulary)


def _train(config: dict) -> bytes:
    from vhks.synthetic import synthetic_vocabulary

    words = synthetic_vocabulary(config=_describe_config(config))
    buffer = io.BytesIO()
    words.save(buffer)
    return buffer.getvalue()


def train_vocabulary(config: dict, timeout_s: float) -> bytes:
    """Words for a collection's settings, trained on synthetic shapes (``.npz`` bytes)."""
    return _guarded(timeout_s, _train, config)


def _describe_config(config: dict) -> DescribeConfig:
    return CollectionConfig.model_validate(config).describe_config()
