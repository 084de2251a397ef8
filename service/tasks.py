"""What goes to a worker and what comes back: the job contract, as picklable dataclasses.

The dispatcher (:mod:`service.jobs`) builds a task from the database, an
:class:`~service.executor.Executor` runs :func:`service.worker.run` on it in
another process, and the result comes back whole or as a
:class:`~service.worker.JobError`. Nothing here touches the database.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vhks.bof import Vocabulary
from vhks.recipe import Recipe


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
    recipe: str = "bag"
    """The recipe ``bag`` follows (:mod:`vhks.recipe`)."""
    boundary_descriptors: bytes | None = None
    """float32, ``boundary_size`` × ``descriptor_dim`` descriptors of boundary cells."""
    boundary_weights: bytes | None = None
    """float32, ``boundary_size`` weights (each a share of the boundary cells)."""
    boundary_size: int = 0
    """Rows of the boundary sample."""
    parts: dict[str, list[float]] | None = None
    """The word-free parts (:data:`vhks.recipe.GLOBAL_PARTS`) by name."""

    def sample(self, shape_id: int) -> ShapeSample:
        """What a re-encoding needs of this result, for the shape ``shape_id``."""
        return ShapeSample(
            shape_id,
            self.sample_descriptors,
            self.sample_weights,
            self.sample_size,
            self.descriptor_dim,
            self.boundary_descriptors,
            self.boundary_weights,
            self.boundary_size,
            self.parts,
        )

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
    """What a stored shape keeps for re-encoding: its descriptor samples and word-free parts.

    The volume sample is float32 bytes of (size, dim) and (size,); the boundary
    sample (boundary_size, dim) and (boundary_size,), and the parts, are None for
    shapes described before recipes.
    """

    shape_id: int
    descriptors: bytes
    weights: bytes
    size: int
    dim: int
    boundary_descriptors: bytes | None = None
    boundary_weights: bytes | None = None
    boundary_size: int = 0
    parts: dict[str, list[float]] | None = None

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Descriptors, shape (size, dim), and weights, shape (size,)."""
        descriptors = np.frombuffer(self.descriptors, dtype=np.float32).reshape(self.size, self.dim)
        return descriptors, np.frombuffer(self.weights, dtype=np.float32)

    def boundary_arrays(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The boundary sample's descriptors and weights, or None when not stored."""
        if self.boundary_descriptors is None or self.boundary_weights is None:
            return None
        shape = (self.boundary_size, self.dim)
        descriptors = np.frombuffer(self.boundary_descriptors, dtype=np.float32).reshape(shape)
        return descriptors, np.frombuffer(self.boundary_weights, dtype=np.float32)

    def serves(self, recipe: Recipe) -> bool:
        """Whether this sample holds all a recipe's vector needs."""
        if recipe.needs_boundary and self.boundary_descriptors is None:
            return False
        return all(name in (self.parts or {}) for name in recipe.global_parts)

    def vector(self, recipe: Recipe, words: Vocabulary) -> np.ndarray:
        """The shape's vector under a recipe and words, shape (recipe.dim(V),), float32.

        Raises
        ------
        vhks.ConfigError
            If the sample lacks what the recipe needs.
        """
        descriptors, weights = self.arrays()
        volume_bag = words.encode(descriptors.astype(np.float64), weights.astype(np.float64))
        boundary_bag = None
        boundary = self.boundary_arrays() if recipe.needs_boundary else None
        if boundary is not None:
            boundary_bag = words.encode(*(a.astype(np.float64) for a in boundary))
        parts = {name: np.asarray(value) for name, value in (self.parts or {}).items()}
        return recipe.vector(volume_bag, boundary_bag, parts)


@dataclass(frozen=True)
class ReindexTask:
    """Fit words to a collection's descriptor samples and encode every shape's sample.

    Parameters
    ----------
    samples : tuple of ShapeSample
        The indexed shapes' samples (each serves ``recipe``).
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
    recipe: str = "bag"
    """The recipe of the new vectors."""


@dataclass(frozen=True)
class ReindexResult:
    """The new words (``.npz`` bytes) and each shape's new vector (float32 bytes)."""

    vocabulary: bytes
    bags: dict[int, bytes]


Task = IngestTask | VocabularyTask | QueryTask | ValidateTask | ReindexTask
"""Anything a worker runs."""
