"""Work done in the worker processes: describe a mesh, encode its bag, train words.

Everything here runs in a spawned child (see :mod:`service.executor`): :func:`run`
takes a task of :mod:`service.tasks` and returns its result; errors come back as
:class:`JobError` so the parent can tell a bad mesh (final) from a crashed worker
(retried).
"""

from __future__ import annotations

import hashlib
import io
import logging
import os
import re
import signal
import threading
import time
from dataclasses import replace
from functools import singledispatch

import numpy as np
import trimesh

from service.describing import describe_config, recipe_name
from service.tasks import (
    IngestResult,
    IngestTask,
    QueryResult,
    QueryTask,
    ReindexResult,
    ReindexTask,
    Task,
    ValidateTask,
    VocabularyResult,
    VocabularyTask,
)
from vhks import DescribeConfig, describe
from vhks.bof import Vocabulary, bag_weights, sample_descriptors
from vhks.describe import Description
from vhks.errors import VhksError
from vhks.mesh import MeshLimits, load_mesh_bytes
from vhks.recipe import GLOBAL_PARTS, get_recipe, global_parts
from vhks.render import descriptor_colors, thumbnail_png
from vhks.spatial_bag import fits_shipped_words
from vhks.threads import limit_threads

logger = logging.getLogger(__name__)

THUMBNAIL_SIZE = 192
"""Edge of the thumbnail PNG in pixels."""


class JobError(Exception):
    """A job's final error, with a code of :data:`service.errors.ERRORS` (picklable)."""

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
    _exit_with_parent()
    _warm_up_native_libraries()
    limit_threads(1)  # several workers on few cores (see vhks.threads)
    if memory_mb > 0:
        import resource

        limit = memory_mb * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    signal.signal(signal.SIGALRM, _on_alarm)
    global _ALARM
    _ALARM = True


PARENT_POLL_S = 1.0
"""How often a worker checks that the service that started it is still alive."""


def _exit_with_parent() -> None:
    """Exit as soon as the parent is gone (killed with -9 it cannot stop its workers).

    A thread polls the parent's pid rather than asking for a parent-death signal,
    which Linux sends when the parent *thread* that started the worker ends.
    """
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name="vhks-parent-watch", daemon=True).start()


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
    for solver in ("lanczos", "dense"):
        eigenpairs(laplacian, solid.mass, 8, solver)
    np.ones((256, 256)) @ np.ones((256, 256))
    import skimage.measure  # noqa: F401  (the surface bag's marching cubes: its shared libraries)


def _on_alarm(_signum, _frame) -> None:
    raise _DeadlineError


_ALARM = False
"""Whether this process set up the job alarm (our pool's workers do; a Dask worker, whose
tasks run in threads, does not: the dispatcher's deadline restarts its workers instead)."""


def _guarded(timeout_s: float, work, *args):
    """Run ``work(*args)`` under a wall-clock limit, mapping errors to JobError."""
    alarm = _ALARM and threading.current_thread() is threading.main_thread()
    if alarm:
        signal.setitimer(signal.ITIMER_REAL, timeout_s)
    try:
        return work(*args)
    except _DeadlineError:
        raise JobError("timeout", f"the job ran past its limit of {timeout_s:g} s") from None
    except MemoryError:
        raise JobError("memory_exceeded", "the job ran out of its memory cap") from None
    except VhksError as exc:
        raise JobError("invalid_mesh", without_paths(str(exc))) from None
    except JobError:
        raise
    except Exception as exc:
        logger.exception("job failed")
        raise JobError("internal_error", without_paths(f"{type(exc).__name__}: {exc}")) from None
    finally:
        if alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)


ABSOLUTE_PATH = re.compile(r"(?<![\w.:/])/(?:[^\s/'\":]+/)+([^\s/'\":]*)")


def without_paths(message: str) -> str:
    """A message with absolute file paths cut to their last part (no server layout leaks)."""
    return ABSOLUTE_PATH.sub(lambda match: match.group(1) or "…", message)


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


def run(task: Task) -> IngestResult | VocabularyResult | QueryResult | None:
    """Run one task under its wall-clock limit.

    Raises
    ------
    JobError
        ``timeout``, ``memory_exceeded``, ``invalid_mesh`` or ``internal_error``.
    """
    return _guarded(task.timeout_s, _run, task)


@singledispatch
def _run(task: Task):
    raise TypeError(f"not a task: {type(task).__name__}")


@_run.register
def _ingest(task: IngestTask) -> IngestResult:
    describe_config = _describe_config(task.config)
    recipe = get_recipe(recipe_name(task.config))
    started = time.perf_counter()
    mesh = load_mesh_bytes(task.mesh, task.file_type)
    # the spatial bag costs an ingest about 4 %: only collections whose recipe weighs it pay
    spatial = "spatial_bag" in recipe.global_parts and fits_shipped_words(describe_config)
    description = describe(mesh, describe_config, keep_eigenvectors=spatial)
    words = _vocabulary(task.vocabulary)
    # every part but the spatial bag is kept, so that any recipe without it can later be
    # composed without describing again
    parts = _stored_parts(mesh, description)
    boundary_weights = bag_weights(description.weights, "boundary")
    bags = words.encode_weighted(description.descriptor, [description.weights, boundary_weights])
    bag = recipe.vector(*bags, parts)
    sample = sample_descriptors(description.descriptor, description.weights, task.sample_size)
    boundary = sample_descriptors(description.descriptor, boundary_weights, task.sample_size)
    thumbnail, view_mesh = _pictures(mesh, description)
    summary = description.summary()
    summary["seconds"] = time.perf_counter() - started
    return IngestResult(
        bag=bag.astype(np.float32).tobytes(),
        dim=int(bag.shape[0]),
        sample_descriptors=sample.descriptors.astype(np.float32).tobytes(),
        sample_weights=sample.weights.astype(np.float32).tobytes(),
        sample_size=len(sample.weights),
        descriptor_dim=int(sample.descriptors.shape[1]),
        thumbnail=thumbnail,
        view_mesh=view_mesh,
        geometry=geometry_summary(mesh),
        description=summary,
        vocabulary_sha256=hashlib.sha256(task.vocabulary).hexdigest(),
        recipe=recipe.name,
        boundary_descriptors=boundary.descriptors.astype(np.float32).tobytes(),
        boundary_weights=boundary.weights.astype(np.float32).tobytes(),
        boundary_size=len(boundary.weights),
        parts={name: value.astype(float).tolist() for name, value in parts.items()},
    )


def _stored_parts(mesh: trimesh.Trimesh, description: Description) -> dict[str, np.ndarray]:
    """Every word-free part, and the spatial bag if the description kept its eigenvectors.

    The spatial bag needs the eigenvectors (N × k), kept only for a recipe that weighs it
    (a re-index to one describes the shapes without it again); they are let go before
    the other parts.
    """
    parts = {}
    if description.eigenvectors is not None:
        parts = global_parts(mesh, description, ("spatial_bag",))
        description = replace(description, eigenvectors=None)
    rest = tuple(name for name in GLOBAL_PARTS if name != "spatial_bag")
    return global_parts(mesh, description, rest) | parts


def _pictures(mesh, description) -> tuple[bytes, bytes]:
    """A PNG thumbnail and the boundary coloured by its VHKS (PLY)."""
    colors = descriptor_colors(mesh, description)
    coloured = trimesh.Trimesh(
        mesh.vertices,
        mesh.faces,
        vertex_colors=np.round(colors * 255).astype(np.uint8),
        process=False,
    )
    return thumbnail_png(mesh, THUMBNAIL_SIZE), coloured.export(file_type="ply")


@_run.register
def _query(task: QueryTask) -> QueryResult:
    recipe = get_recipe(recipe_name(task.config))
    mesh = load_mesh_bytes(task.data, task.file_type)
    keep = "spatial_bag" in recipe.global_parts
    description = describe(mesh, _describe_config(task.config), keep_eigenvectors=keep)
    words = _vocabulary(task.vocabulary)
    weightings = [description.weights]
    if recipe.needs_boundary:
        weightings.append(bag_weights(description.weights, "boundary"))
    bags = words.encode_weighted(description.descriptor, weightings)
    parts = global_parts(mesh, description, recipe.global_parts)
    return QueryResult(recipe.vector(*bags, parts=parts).tobytes())


@_run.register
def _validate(task: ValidateTask) -> None:
    load_mesh_bytes(task.data, task.file_type, MeshLimits(max_bytes=task.max_bytes))


MAX_TRAINING = 200_000
"""Descriptors a re-index fits its words to, drawn from the pooled samples."""


@_run.register
def _reindex(task: ReindexTask) -> ReindexResult:
    arrays = [sample.arrays() for sample in task.samples]
    descriptors = np.concatenate([d for d, _ in arrays]).astype(np.float64)
    weights = np.concatenate([w for _, w in arrays]).astype(np.float64)
    if len(descriptors) > MAX_TRAINING:
        chosen = np.random.default_rng(task.seed).choice(len(descriptors), MAX_TRAINING, False)
        descriptors, weights = descriptors[chosen], weights[chosen]
    words = Vocabulary(task.words, seed=task.seed).fit(descriptors, weights)
    recipe = get_recipe(task.recipe)
    bags = {sample.shape_id: sample.vector(recipe, words).tobytes() for sample in task.samples}
    buffer = io.BytesIO()
    words.save(buffer)
    return ReindexResult(buffer.getvalue(), bags)


@_run.register
def _train(task: VocabularyTask) -> VocabularyResult:
    from vhks.synthetic import synthetic_vocabulary

    words = synthetic_vocabulary(config=_describe_config(task.config))
    buffer = io.BytesIO()
    words.save(buffer)
    return VocabularyResult(buffer.getvalue())


def _describe_config(config: dict) -> DescribeConfig:
    return describe_config(config)
