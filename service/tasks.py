"""What goes to a worker and what comes back: the job contract, as picklable dataclasses.

The dispatcher (:mod:`service.jobs`) builds a task from the database, an
:class:`~service.executor.Executor` runs :func:`service.worker.run` on it in
another process, and the result comes back whole or as a
:class:`~service.worker.JobError`. Nothing here touches the database.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class IngestTask:
    """Describe a stored mesh and encode its bag.

    The file's bytes travel with the task, so a worker needs no access to the
    service's disk.

    Parameters
    ----------
    mesh : bytes
        The stored mesh file.
    file_type : str
        Its format (``off``, ``obj``, ``ply``, ``stl``, ``glb``).
    config : dict
        The collection's settings (:class:`service.config.CollectionConfig` as a dict).
    vocabulary : bytes
        The collection's words as ``.npz`` bytes.
    sample_size : int
        Descriptors kept for re-encoding.
    timeout_s : float
        Wall-clock limit in seconds.
    """

    mesh: bytes
    file_type: str
    config: dict
    vocabulary: bytes
    sample_size: int
    timeout_s: float


@dataclass(frozen=True)
class IngestResult:
    """What an ingest task computed.

    Parameters
    ----------
    bag : bytes
        The bag, float32, ``dim`` values summing to 1.
    dim : int
        Bag length V.
    sample_descriptors : bytes
        float32, ``sample_size`` × ``descriptor_dim`` descriptors kept for re-encoding.
    sample_weights : bytes
        float32, ``sample_size`` volume weights.
    sample_size : int
        Rows of the sample.
    descriptor_dim : int
        Descriptor length D.
    thumbnail : bytes
        PNG picture.
    view_mesh : bytes
        The boundary as a binary PLY coloured by its VHKS (principal components as RGB).
    geometry : dict
        JSON-ready mesh figures (counts, bounding box, area, closedness).
    description : dict
        JSON-ready summary of the description (:meth:`vhks.Description.summary`
        plus ``seconds``).
    """

    bag: bytes
    dim: int
    sample_descriptors: bytes
    sample_weights: bytes
    sample_size: int
    descriptor_dim: int
    thumbnail: bytes
    view_mesh: bytes
    geometry: dict
    description: dict
    vocabulary_sha256: str = ""
    """Digest of the words the bag was encoded with."""

    @property
    def seconds(self) -> float:
        """Wall-clock time of the description, bytes to bag."""
        return float(self.description["seconds"])

    def bag_array(self) -> np.ndarray:
        """The bag as an array, shape (V,), float32."""
        return np.frombuffer(self.bag, dtype=np.float32)


@dataclass(frozen=True)
class VocabularyTask:
    """Train the words of a collection on synthetic shapes described with its settings.

    Parameters
    ----------
    config : dict
        The collection's settings.
    timeout_s : float
        Wall-clock limit in seconds.
    """

    config: dict
    timeout_s: float


@dataclass(frozen=True)
class VocabularyResult:
    """The trained words as ``.npz`` bytes."""

    vocabulary: bytes


@dataclass(frozen=True)
class QueryTask:
    """Describe a query mesh given as bytes and encode its bag; nothing is stored.

    Parameters
    ----------
    data : bytes
        The mesh file.
    file_type : str
        Its format.
    config : dict
        The collection's settings.
    vocabulary : bytes
        The collection's words as ``.npz`` bytes.
    timeout_s : float
        Wall-clock limit in seconds.
    """

    data: bytes
    file_type: str
    config: dict
    vocabulary: bytes
    timeout_s: float


@dataclass(frozen=True)
class QueryResult:
    """The query's bag: float32 bytes, V values."""

    bag: bytes

    def bag_array(self) -> np.ndarray:
        """The bag as an array, shape (V,), float32."""
        return np.frombuffer(self.bag, dtype=np.float32)


@dataclass(frozen=True)
class ValidateTask:
    """Parse an uploaded mesh as an ingest job will, to refuse a bad one before it is stored.

    Parameters
    ----------
    data : bytes
        The mesh file.
    file_type : str
        Its format.
    max_bytes : int
        The upload cap.
    timeout_s : float
        Wall-clock limit in seconds.
    """

    data: bytes
    file_type: str
    max_bytes: int
    timeout_s: float


@dataclass(frozen=True)
class ShapeSample:
    """A stored shape's descriptor sample: float32 bytes of (size, dim) and (size,)."""

    shape_id: int
    descriptors: bytes
    weights: bytes
    size: int
    dim: int

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Descriptors, shape (size, dim), and weights, shape (size,)."""
        descriptors = np.frombuffer(self.descriptors, dtype=np.float32).reshape(self.size, self.dim)
        return descriptors, np.frombuffer(self.weights, dtype=np.float32)


@dataclass(frozen=True)
class ReindexTask:
    """Fit words to a collection's descriptor samples and encode every shape's sample.

    Parameters
    ----------
    samples : tuple of ShapeSample
        The indexed shapes' samples.
    words : int
        Vocabulary size V.
    seed : int
        Seed of the fit.
    timeout_s : float
        Wall-clock limit in seconds.
    """

    samples: tuple[ShapeSample, ...]
    words: int
    seed: int
    timeout_s: float


@dataclass(frozen=True)
class ReindexResult:
    """The new words (``.npz`` bytes) and each shape's new bag (float32 bytes)."""

    vocabulary: bytes
    bags: dict[int, bytes]


Task = IngestTask | VocabularyTask | QueryTask | ValidateTask | ReindexTask
"""Anything a worker runs."""
