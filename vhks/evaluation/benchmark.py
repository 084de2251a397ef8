"""SHREC'10-style robust retrieval benchmark: null database, transformed queries, mAP tables.

The database holds one null shape per class (a file named ``*reference*``, else
the lowest pose number); queries are the other poses of the class (isometry) and
every synthetic transformation of each null at strengths 1 … 5. A query's single
relevant shape is its class's null; the table gives, like the paper's Table 1,
the mAP over the queries of each transformation with strength ≤ n.

Isometry queries are not graded by the data: the other poses of a class, in
file order, are dealt to strengths 1, 2, …, 5, 1, 2, … so that each column
holds a growing share of them.

Descriptors are cached per method and query under ``out/cache``; a rerun only
computes what is missing.
"""

from __future__ import annotations

import hashlib
import json
import logging
import multiprocessing
import re
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vhks.bof import BAG_WEIGHTINGS, Vocabulary, bag_weights, l1_distances, sample_descriptors
from vhks.describe import DescribeConfig, describe, solid_of
from vhks.errors import ConfigError
from vhks.evaluation.metrics import mean_average_precision
from vhks.evaluation.transformations import DRAW_VERSIONS, STRENGTHS, TRANSFORMATIONS, transform
from vhks.mesh import load_mesh
from vhks.recipe import SHAPEDNA_LENGTH
from vhks.threads import limit_threads, single_threaded_children
from vhks.voxelize import Solid

logger = logging.getLogger(__name__)

METHODS: tuple[str, ...] = ("vhks", "si-vhks", "hks", "shapedna", "d2", "combined")
"""Descriptors the benchmark evaluates: volumetric (``vhks``, ``si-vhks``, ``shapedna``),
the surface HKS baseline (``hks``), the D2 shape distribution (``d2``) and the
default recipe (``combined``, [`vhks.recipe`][vhks.recipe]: whichever parts
[`DEFAULT_RECIPE`][vhks.recipe.DEFAULT_RECIPE] puts side by side; results recorded before
a change of the default were measured with the recipe of their day)."""
WEIGHTINGS: tuple[str, ...] = (*BAG_WEIGHTINGS, "both")
ISOMETRY_COLLECTIONS: tuple[str, ...] = ("tosca_5k", "sumner")


@dataclass(frozen=True)
class Query:
    """One shape of the benchmark: a null, another pose, or a transformed null.

    Attributes
    ----------
    label : str
        Class of the shape (its relevant null's class).
    path : Path
        Mesh file the shape comes from.
    transformation : str
        ``"null"``, ``"isometry"`` or a key of
        [`TRANSFORMATIONS`][vhks.evaluation.transformations.TRANSFORMATIONS].
    strength : int
        0 for nulls, 1 … 5 otherwise.
    """

    label: str
    path: Path
    transformation: str
    strength: int

    def key(self, method: str, seed: int) -> str:
        """Cache key of this shape's descriptors under a method.

        A transformation whose draw has a version in
        [`DRAW_VERSIONS`][vhks.evaluation.transformations.DRAW_VERSIONS] adds it to the key.
        """
        fields = [method, str(self.path), self.transformation, self.strength, seed]
        version = DRAW_VERSIONS.get(self.transformation, 0)
        text = json.dumps([*fields, version] if version else fields)  # version 0: keys as before
        return hashlib.sha1(text.encode()).hexdigest()[:16]


def _pose_number(path: Path) -> int:
    numbers = re.findall(r"(\d+)", path.stem)
    return int(numbers[-1]) if numbers else -1


def _is_null(path: Path) -> bool:
    return "reference" in path.stem or "null" in path.stem


def collect_queries(
    data: Path, transformations: Sequence[str] | None = None, strengths: Sequence[int] = STRENGTHS
) -> list[Query]:
    """Nulls and queries of the isometry collections under a data folder.

    Parameters
    ----------
    data : Path
        Folder holding ``tosca_5k/`` and/or ``sumner/``, one subfolder per class.
    transformations : sequence of str, optional
        Synthetic transformations to include; all when omitted.
    strengths : sequence of int
        Strengths to include.

    Returns
    -------
    list of Query
        Nulls first, then the queries.
    """
    names = list(TRANSFORMATIONS) if transformations is None else list(transformations)
    unknown = [n for n in names if n not in TRANSFORMATIONS]
    if unknown:
        raise ConfigError(f"unknown transformations: {', '.join(unknown)}")
    nulls, queries = [], []
    for collection in ISOMETRY_COLLECTIONS:
        for folder in sorted(p for p in (data / collection).glob("*") if p.is_dir()):
            files = sorted(folder.glob("*.ply"), key=lambda p: (not _is_null(p), _pose_number(p)))
            if len(files) < 1:
                continue
            label = f"{collection}/{folder.name}"
            nulls.append(Query(label, files[0], "null", 0))
            for i, path in enumerate(files[1:]):
                strength = i % 5 + 1
                if strength in strengths:
                    queries.append(Query(label, path, "isometry", strength))
            for name in names:
                queries.extend(Query(label, files[0], name, s) for s in strengths)
    return nulls + queries


def _shape_mesh(query: Query, seed: int):
    mesh = load_mesh(query.path)
    if query.transformation in ("null", "isometry"):
        return mesh
    return transform(mesh, query.transformation, query.strength, seed)


SOLID_PARTS = ("surface_bag", "harmonics", "thickness", "d2_inout")
"""Word-free parts cached with each shape's VHKS features: those that need its solid."""

CELL_PARTS = ("harmonics_fine",)
"""Candidate parts cached apart, under the method ``"cells"``: those that need the solid's
cells alone, so that adding one voxelizes the cached shapes again without their spectra."""

CELLS = "cells"
"""The cached method of [`CELL_PARTS`][vhks.evaluation.benchmark.CELL_PARTS] (not evaluated
by itself: recipes read its parts)."""


def compute_features(method: str, query: Query, seed: int, config: DescribeConfig) -> dict:
    """Local descriptors (or a global vector) of one benchmark shape.

    Returns
    -------
    dict
        ``seconds`` (from the file's bytes on) and, by method: for ``cells`` only the
        parts of [`CELL_PARTS`][vhks.evaluation.benchmark.CELL_PARTS] and ``version``
        ([`CELLS_VERSION`][vhks.evaluation.benchmark.CELLS_VERSION]); for every other
        method ``descriptor`` (N × D) and ``weights`` (N), and for ``vhks`` also
        ``shapedna`` (L normalized eigenvalues of the same spectrum, NaN-padded),
        ``spatial_boundary`` and ``mode_rates`` (of ``_spatial_projections``),
        ``eigenpairs``, ``sheet_fraction``, ``version`` and the parts of
        [`SOLID_PARTS`][vhks.evaluation.benchmark.SOLID_PARTS]; for ``d2`` the histogram as a
        one-row descriptor.
    """
    import time

    from vhks.recipe import global_parts
    from vhks.shape_distribution import d1_histogram, d2_histogram
    from vhks.surface import surface_hks

    start = time.perf_counter()
    mesh = _shape_mesh(query, seed)
    if method == CELLS:
        out = _cell_parts(solid_of(mesh, config)) | {"version": CELLS_VERSION}
    elif method == "hks":
        surface = surface_hks(mesh)
        out = {"descriptor": surface.descriptor, "weights": surface.weights}
    elif method == "d2":  # D1 rides along for the recipes that use it
        out = {
            "descriptor": d2_histogram(mesh, seed=seed)[None],
            "weights": np.ones(1),
            "d1": d1_histogram(mesh, seed=seed),
        }
    else:
        signature_config = _si_config(config) if method == "si-vhks" else config
        description = describe(mesh, signature_config, keep_eigenvectors=method == "vhks")
        out = {"descriptor": description.descriptor, "weights": description.weights}
        if method == "vhks":  # ShapeDNA and the spatial bags come from the same spectrum
            out |= _spatial_projections(description)
            dna = description.shapedna[:SHAPEDNA_LENGTH]
            out["shapedna"] = np.pad(dna, (0, SHAPEDNA_LENGTH - len(dna)), constant_values=np.nan)
            out["eigenpairs"] = len(description.eigenvalues)
            out["sheet_fraction"] = description.solid["sheet_fraction"]
            out |= global_parts(mesh, description, SOLID_PARTS)
            out["version"] = FEATURE_VERSION
    out["seconds"] = time.perf_counter() - start
    return out


def _cell_parts(solid: Solid) -> dict:
    """The parts of [`CELL_PARTS`][vhks.evaluation.benchmark.CELL_PARTS] of a solid."""
    from vhks.harmonics import FINE_DEGREES, shell_harmonics

    return {"harmonics_fine": shell_harmonics(solid.voxels, solid.mass, FINE_DEGREES)}


def _spatial_projections(description) -> dict:
    """The shipped words' boundary projections on the heat modes, for spatial bags.

    ``spatial_boundary`` (V × k, float32) and ``mode_rates`` (k) of
    [`boundary_projections`][vhks.spatial_bag.boundary_projections]: any time scale or
    word grouping of the spatial bag follows from them without describing again.
    """
    from vhks.spatial_bag import boundary_projections

    projections, rates = boundary_projections(description)
    return {"spatial_boundary": projections.astype(np.float32), "mode_rates": rates}


def _si_config(config: DescribeConfig) -> DescribeConfig:
    from dataclasses import replace

    return replace(config, signature="si-vhks", times=None)


def _task(args: tuple) -> tuple[str, float]:
    method, query, seed, config, path = args
    features = compute_features(method, query, seed, config)
    np.savez(path, **{k: np.asarray(v) for k, v in features.items()})
    return str(path), float(features["seconds"])


def ensure_features(
    method: str,
    queries: list[Query],
    cache: Path,
    seed: int = 0,
    config: DescribeConfig | None = None,
    workers: int = 1,
    progress: Callable | None = None,
) -> list[Path]:
    """Compute the missing cached features of the queries.

    Parameters
    ----------
    method : str
        One of [`METHODS`][vhks.evaluation.benchmark.METHODS] but ``combined``, or
        [`CELLS`][vhks.evaluation.benchmark.CELLS].
    queries : list of Query
        Shapes to describe.
    cache : Path
        Cache folder; one ``.npz`` per shape.
    seed : int
        Transformation seed.
    config : DescribeConfig, optional
        Settings of the volumetric methods.
    workers : int
        Processes; 1 computes in this process.
    progress : callable, optional
        Wraps an iterable with a progress bar, ``progress(iterable, total=n)``.

    Returns
    -------
    list of Path
        The cache file of each query, in order.
    """
    cached = (*(m for m in METHODS if m != "combined"), CELLS)
    if method not in cached:
        raise ConfigError(f"unknown cached method {method!r}; choose one of {', '.join(cached)}")
    config = config or DescribeConfig()
    computed = cached_method(method)
    folder = cache / computed
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{q.key(computed, seed)}.npz" for q in queries]
    missing = [
        (computed, q, seed, config, p)
        for q, p in zip(queries, paths, strict=True)
        if not _complete(p, computed)
    ]
    if missing:
        logger.info("computing %d of %d %s features", len(missing), len(queries), method)
        wrap = progress or (lambda it, total: it)
        if workers > 1:
            context = multiprocessing.get_context("spawn")  # no forked BLAS state
            single_threaded_children()
            with ProcessPoolExecutor(workers, context, initializer=limit_threads) as pool:
                for _ in wrap(pool.map(_task, missing), total=len(missing)):
                    pass
        else:
            for item in wrap(missing, total=len(missing)):
                _task(item)
    return paths


def cached_method(method: str) -> str:
    """The method whose cached features serve ``method`` (ShapeDNA reuses VHKS's spectra)."""
    return "vhks" if method == "shapedna" else method


def method_features(
    method: str, queries: list[Query], cache: Path, *options, **named
) -> list[dict]:
    """The cached features of a method, computing what is missing.

    ``combined`` joins each shape's VHKS features with its D2 and D1 ones (keys
    ``d2`` and ``d1``). The options are those of
    [`ensure_features`][vhks.evaluation.benchmark.ensure_features] after ``cache``.
    """
    if method != "combined":
        return load_features(ensure_features(method, queries, cache, *options, **named))
    volumetric = load_features(ensure_features("vhks", queries, cache, *options, **named))
    surface = load_features(ensure_features("d2", queries, cache, *options, **named))
    return [
        v | {"d2": s["descriptor"][0], "d1": s["d1"], "seconds": v["seconds"] + s["seconds"]}
        for v, s in zip(volumetric, surface, strict=True)
    ]


REQUIRED_KEYS = {"vhks": "d2_inout", "d2": "d1", CELLS: CELL_PARTS[-1]}
"""A key each cached method's files must hold (older files lack it and are recomputed)."""

FEATURE_VERSION = 4
"""Version of the cached VHKS features' definitions: files of another are recomputed
(3: the thickness from depths continuous in the fills; 4: the words' heat-mode
projections of the spatially-sensitive bags)."""

CELLS_VERSION = 1
"""Version of the cached cell parts' definitions (raise it with the parts or the solid
they are computed from, as [`FEATURE_VERSION`][vhks.evaluation.benchmark.FEATURE_VERSION]
for a change of the solid): files of another are recomputed."""

_VERSIONS = {"vhks": FEATURE_VERSION, CELLS: CELLS_VERSION}


def _complete(path: Path, method: str) -> bool:
    if not path.exists():
        return False
    if method not in REQUIRED_KEYS:
        return True
    with np.load(path) as stored:
        if method in _VERSIONS and (
            "version" not in stored.files or stored["version"] != _VERSIONS[method]
        ):
            return False
        return REQUIRED_KEYS[method] in stored.files


def load_features(paths: list[Path]) -> list[dict]:
    """Read cached features, in order.

    The files are those written by
    [`ensure_features`][vhks.evaluation.benchmark.ensure_features].
    """
    features = []
    for path in paths:
        with np.load(path) as stored:
            features.append({k: stored[k] for k in stored.files})
    return features


def _distances(
    method: str,
    features: list[dict],
    nulls: list[int],
    seed: int,
    vocabulary: Vocabulary | None = None,
    weighting: str = "volume",
) -> np.ndarray:
    """Query-to-null distances, shape (n_shapes, n_nulls).

    Bags use ``vocabulary`` when given, else one trained on the nulls' samples;
    cells are weighted by [`bag_weights`][vhks.bof.bag_weights] (``"both"``: the volume bag and the
    boundary bag side by side, each half of the mass).
    """
    if method == "shapedna":
        vectors = np.array([f["shapedna"] for f in features])
        length = int(np.min(np.sum(np.isfinite(vectors), axis=1)))
        logs = np.log(vectors[:, :length])
        return np.array([np.abs(logs[nulls] - row).sum(axis=1) for row in logs])
    if method == "d2":
        vectors = np.concatenate([f["descriptor"] for f in features])
        return np.array([l1_distances(row, vectors[nulls]) for row in vectors])
    if method == "combined":
        vectors = _recipe_vectors(features, nulls, seed, vocabulary)
        return np.array([l1_distances(row, vectors[nulls]) for row in vectors])
    if method == "hks":  # surface bags weigh by vertex area; the options are for solids
        weighting = "volume"
    if weighting == "both":
        parts = [_bags(features, nulls, seed, vocabulary, w) for w in ("volume", "boundary")]
        bags = 0.5 * np.hstack(parts)
    else:
        bags = _bags(features, nulls, seed, vocabulary, weighting)
    return np.array([l1_distances(bag, bags[nulls]) for bag in bags])


def _recipe_vectors(
    features: list[dict], nulls: list[int], seed: int, vocabulary: Vocabulary | None
) -> np.ndarray:
    """Vectors of the default recipe, shape (n_shapes, dim); words as for the bags (the
    spatial bag's are the shipped ones, as a collection's)."""
    from vhks.recipe import DEFAULT_RECIPE, get_recipe, log_shapedna
    from vhks.spatial_bag import spatial_part

    recipe = get_recipe(DEFAULT_RECIPE)
    if vocabulary is None:
        volume = [f["weights"] for f in features]
        vocabulary = _fit_words(features, volume, nulls, seed)
    vectors = []
    for f in features:
        parts = {"shapedna": log_shapedna(f["shapedna"])}
        parts |= {name: f[name] for name in ("d2", "d1", *SOLID_PARTS)}
        if "spatial_bag" in recipe.global_parts:
            parts["spatial_bag"] = spatial_part(f["spatial_boundary"], f["mode_rates"])
        vectors.append(recipe.vector(*volume_and_boundary_bags(vocabulary, f), parts))
    return np.array(vectors)


def volume_and_boundary_bags(vocabulary: Vocabulary, features: dict) -> list[np.ndarray]:
    """A shape's volume and boundary bags from one soft assignment, shape (V,) each."""
    weightings = [features["weights"], bag_weights(features["weights"], "boundary")]
    return vocabulary.encode_weighted(features["descriptor"], weightings)


def _bags(
    features: list[dict],
    nulls: list[int],
    seed: int,
    vocabulary: Vocabulary | None,
    weighting: str,
) -> np.ndarray:
    """Bags of all shapes, shape (n_shapes, V), with cells weighted by ``weighting``."""
    weights = [bag_weights(f["weights"], weighting) for f in features]
    return encode_bags(features, weights, nulls, seed, vocabulary)


def encode_bags(
    features: list[dict],
    weights: Sequence[np.ndarray],
    nulls: list[int],
    seed: int = 0,
    vocabulary: Vocabulary | None = None,
    n_words: int = 64,
) -> np.ndarray:
    """Bags of cached features with given cell weights.

    Parameters
    ----------
    features : list of dict
        Cached features (``descriptor``, N × D each).
    weights : sequence of np.ndarray
        Cell weights of each shape, shape (N,).
    nulls : list of int
        Shapes whose 2000-descriptor samples train the words when no
        ``vocabulary`` is given.
    seed : int
        Seed of the samples and of the vocabulary.
    vocabulary : Vocabulary, optional
        Fitted words to use instead.
    n_words : int
        Words of a trained vocabulary.

    Returns
    -------
    np.ndarray, shape (n_shapes, V)
    """
    if vocabulary is None:
        vocabulary = _fit_words(features, weights, nulls, seed, n_words)
    return np.array(
        [vocabulary.encode(f["descriptor"], w) for f, w in zip(features, weights, strict=True)]
    )


def _fit_words(
    features: list[dict],
    weights: Sequence[np.ndarray],
    nulls: list[int],
    seed: int,
    n_words: int = 64,
) -> Vocabulary:
    """Words trained on 2000-descriptor samples of the shapes ``nulls``."""
    training = np.concatenate(
        [
            sample_descriptors(features[i]["descriptor"], weights[i], 2000, seed).descriptors
            for i in nulls
        ]
    )
    return Vocabulary(n_words, seed=seed).fit(training)


def run_name(method: str, weighting: str) -> str:
    """Name of a run's tables: the method, suffixed by a weighting other than volume."""
    if weighting == "volume" or method in ("hks", "shapedna", "combined"):
        return method
    return f"{method}+{weighting}"


@dataclass(frozen=True)
class BenchmarkResult:
    """mAP by transformation and strength ≤ n, and the distance matrix.

    Attributes
    ----------
    method : str
    table : dict of str to list of float
        Per transformation, mAP for strength ≤ 1 … ≤ 5.
    distances : np.ndarray, shape (n_shapes, n_nulls)
    queries : list of Query
    seconds : float
        Mean feature time per shape (computed ones only).
    """

    method: str
    table: dict[str, list[float]]
    distances: np.ndarray
    queries: list[Query]
    seconds: float

    def markdown(self) -> str:
        """The table laid out like the paper's Table 1, in percent."""
        strengths = list(STRENGTHS)
        lines = [
            f"| {self.method} | " + " | ".join(f"≤ {s}" for s in strengths) + " |",
            "|---|" + "---|" * len(strengths),
        ]
        for name, values in self.table.items():
            cells = " | ".join("" if np.isnan(v) else f"{100 * v:.2f}" for v in values)
            lines.append(f"| {name} | {cells} |")
        return "\n".join(lines)


def strength_table(
    distances: np.ndarray, queries: list[Query], nulls: list[int], names: Sequence[str]
) -> dict[str, list[float]]:
    """mAP for strength ≤ 1 … ≤ 5 of each named transformation.

    Parameters
    ----------
    distances : np.ndarray, shape (n_shapes, n_nulls)
        Query-to-null distances of every benchmark shape.
    queries : list of Query
        The shapes, in the rows' order.
    nulls : list of int
        Indices of the null shapes (the columns).
    names : sequence of str
        Transformations, one row each (NaN where a strength has no query).

    Returns
    -------
    dict of str to list of float
    """
    null_labels = np.array([queries[i].label for i in nulls])
    table = {}
    for name in names:
        row = []
        for strength in STRENGTHS:
            chosen = [
                i
                for i, q in enumerate(queries)
                if q.transformation == name and q.strength <= strength
            ]
            labels = np.array([queries[i].label for i in chosen])
            row.append(
                mean_average_precision(distances[chosen], labels, null_labels)
                if chosen
                else float("nan")
            )
        table[name] = row
    return table


def run_benchmark(
    data: Path,
    method: str,
    out: Path,
    seed: int = 0,
    config: DescribeConfig | None = None,
    workers: int = 1,
    transformations: Sequence[str] | None = None,
    progress: Callable | None = None,
    vocabulary: Vocabulary | None = None,
    weighting: str = "volume",
) -> BenchmarkResult:
    """Describe, encode and rank the benchmark; write the table and the pictures.

    Writes ``out/{method}.md`` (the table), ``out/{method}-distances.png`` (the
    distance matrix, like the paper's Figure 2) and ``out/{method}-map.png``
    (mAP against strength per transformation).

    Parameters
    ----------
    data : Path
        Data folder (see [`collect_queries`][vhks.evaluation.benchmark.collect_queries]).
    method : str
        One of [`METHODS`][vhks.evaluation.benchmark.METHODS].
    out : Path
        Output folder (tables and the descriptor cache).
    seed : int
        Seed of the transformations and of the vocabulary.
    config : DescribeConfig, optional
        Settings of the volumetric methods.
    workers : int
        Processes computing features.
    transformations : sequence of str, optional
        Synthetic transformations (all when omitted).
    progress : callable, optional
        Progress-bar wrapper (see [`ensure_features`][vhks.evaluation.benchmark.ensure_features]).
    vocabulary : Vocabulary, optional
        Words for the bags; by default 64 words trained on the nulls.
    weighting : {"volume", "boundary", "both"}
        Cell weights of the bags (see [`bag_weights`][vhks.bof.bag_weights]).

    Returns
    -------
    BenchmarkResult
    """
    queries = collect_queries(data, transformations)
    if not queries:
        raise ConfigError(f"no benchmark shapes under {data} (expected tosca_5k/ or sumner/)")
    features = method_features(method, queries, out / "cache", seed, config, workers, progress)
    nulls = [i for i, q in enumerate(queries) if q.transformation == "null"]
    distances = _distances(method, features, nulls, seed, vocabulary, weighting)
    table = strength_table(
        distances, queries, nulls, ["isometry", *(transformations or TRANSFORMATIONS)]
    )
    seconds = float(np.mean([f["seconds"] for f in features]))
    name = run_name(method, weighting)
    result = BenchmarkResult(name, table, distances, queries, seconds)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{name}.md").write_text(result.markdown() + "\n")
    from vhks.evaluation.plots import distance_matrix_png, map_curves_png

    distance_matrix_png(result, out / f"{name}-distances.png")
    map_curves_png([result], out / f"{name}-map.png")
    return result


def side_by_side(results: Sequence[BenchmarkResult], strength: int = 5) -> str:
    """Markdown table of several methods' mAP at strength ≤ ``strength``, in percent.

    Rows: transformations; columns: methods; a last row gives the mean feature
    time per shape (as cached when it was computed).
    """
    column = list(STRENGTHS).index(strength)
    lines = [
        f"| ≤ {strength} | " + " | ".join(r.method for r in results) + " |",
        "|---|" + "---:|" * len(results),
    ]
    for name in results[0].table:
        cells = [r.table[name][column] for r in results]
        text = ["" if np.isnan(v) else f"{100 * v:.2f}" for v in cells]
        lines.append(f"| {name} | " + " | ".join(text) + " |")
    lines.append("| seconds per shape | " + " | ".join(f"{r.seconds:.2f}" for r in results) + " |")
    return "\n".join(lines)


def run_all(
    data: Path,
    out: Path,
    methods: Sequence[str] = METHODS,
    **options,
) -> list[BenchmarkResult]:
    """Every method on the same queries in one run; writes ``out/all.md`` and ``out/all-map.png``.

    Parameters
    ----------
    data, out
        As for [`run_benchmark`][vhks.evaluation.benchmark.run_benchmark].
    methods : sequence of str
        Methods to run, in this order.
    **options
        Passed to [`run_benchmark`][vhks.evaluation.benchmark.run_benchmark] (seed, config, workers,
        transformations, progress, vocabulary).

    Returns
    -------
    list of BenchmarkResult
        One per method; each also wrote its own table and pictures.
    """
    results = [run_benchmark(data, method, out, **options) for method in methods]
    (out / "all.md").write_text(side_by_side(results) + "\n")
    from vhks.evaluation.plots import map_curves_png

    map_curves_png(results, out / "all-map.png")
    return results


CLASS_COLLECTION = "shrec07_watertight"
SOUP_COLLECTION = "psb_soups"


@dataclass(frozen=True)
class ClassResult:
    """Leave-one-out class retrieval: mAP and nearest-neighbour accuracy by class.

    Attributes
    ----------
    method : str
    by_class : dict of str to tuple of float
        Per class, (mAP, nearest-neighbour accuracy).
    overall : tuple of float
        Both figures over all shapes.
    seconds : np.ndarray, shape (n_shapes,)
        Feature time of each shape, from the file's bytes on (as cached).
    eigenpairs : np.ndarray of int, shape (n_shapes,), optional
        Eigenpairs kept per shape, for the volumetric methods.
    names : list of str
        The shapes, as paths relative to the data folder.
    """

    method: str
    by_class: dict[str, tuple[float, float]]
    overall: tuple[float, float]
    seconds: np.ndarray = field(default_factory=lambda: np.zeros(0))
    eigenpairs: np.ndarray | None = None
    names: list[str] = field(default_factory=list)

    def markdown(self) -> str:
        """A table with one row per class and the overall figures last."""
        lines = [f"| {self.method} class | mAP | NN |", "|---|---|---|"]
        for name, (precision, accuracy) in self.by_class.items():
            lines.append(f"| {name} | {100 * precision:.1f} | {100 * accuracy:.1f} |")
        lines.append(
            f"| **all** | **{100 * self.overall[0]:.1f}** | **{100 * self.overall[1]:.1f}** |"
        )
        return "\n".join(lines)


def class_shapes(folder: Path) -> list[Query]:
    """Every mesh file of a folder of class sub-folders, as one query each.

    Parameters
    ----------
    folder : Path
        ``folder/<class>/<mesh file>``; files of any supported format.

    Returns
    -------
    list of Query
        Sorted by path; the label is the sub-folder's name.
    """
    from vhks.mesh import SUPPORTED_FORMATS

    paths = sorted(
        p for p in folder.glob("*/*") if p.suffix.lower().lstrip(".") in SUPPORTED_FORMATS
    )
    return [Query(p.parent.name, p, "null", 0) for p in paths]


def run_class_benchmark(
    data: Path,
    method: str,
    out: Path,
    seed: int = 0,
    config: DescribeConfig | None = None,
    workers: int = 1,
    progress: Callable | None = None,
    vocabulary: Vocabulary | None = None,
    weighting: str = "volume",
    collection: str | None = CLASS_COLLECTION,
) -> ClassResult:
    """Leave-one-out retrieval over the classes of ``data/collection``.

    Each shape queries all the others; its relevant shapes are those of its
    class. The vocabulary is trained on samples of every shape (the benchmark
    measures the descriptor, not generalization of the vocabulary) unless one
    is given. Writes ``out/{method}-classes.md``.

    Parameters
    ----------
    data : Path
        Data folder.
    collection : str, optional
        Sub-folder of ``data`` holding one folder per class; None when ``data``
        itself does.
    """
    from vhks.evaluation.metrics import average_precision

    folder = data / collection if collection else data
    shapes = class_shapes(folder)
    if not shapes:
        raise ConfigError(f"no shapes under {folder}")
    features = method_features(method, shapes, out / "cache", seed, config, workers, progress)
    distances = _distances(method, features, list(range(len(shapes))), seed, vocabulary, weighting)
    labels = np.array([q.label for q in shapes])
    precision, accuracy = np.zeros(len(shapes)), np.zeros(len(shapes))
    for i in range(len(shapes)):
        order = np.argsort(distances[i], kind="stable")
        order = order[order != i]
        relevant = labels[order] == labels[i]
        precision[i] = average_precision(relevant)
        accuracy[i] = float(relevant[0])
    by_class = {
        name: (float(precision[labels == name].mean()), float(accuracy[labels == name].mean()))
        for name in dict.fromkeys(labels)
    }
    name = run_name(method, weighting)
    pairs = [f.get("eigenpairs") for f in features]
    result = ClassResult(
        name,
        by_class,
        (float(precision.mean()), float(accuracy.mean())),
        seconds=np.array([float(f["seconds"]) for f in features]),
        eigenpairs=None if any(p is None for p in pairs) else np.array(pairs, dtype=int),
        names=[str(q.path.relative_to(folder)) for q in shapes],
    )
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{name}-classes.md").write_text(result.markdown() + "\n")
    return result


SOUP_METHODS: tuple[str, ...] = ("vhks", "hks", "shapedna", "d2", "combined")
"""Methods of the soups suite: the volumetric bag, its surface and spectral baselines, D2,
and the default recipe."""


def run_soups_benchmark(
    data: Path,
    out: Path,
    methods: Sequence[str] = SOUP_METHODS,
    k_max: int | None = None,
    **options,
) -> list[ClassResult]:
    """Leave-one-out class retrieval on real-world models, every method in one run.

    Writes ``out/soups.md``: mAP and nearest-neighbour accuracy per class and
    method, the time per shape (median, p95, max) and how many shapes kept
    ``k_max`` eigenpairs (their spectrum was cut by the cap, not by the
    tolerance).

    Parameters
    ----------
    data : Path
        A folder of class sub-folders, or a data folder holding ``psb_soups/``.
    out : Path
        Output folder (report and descriptor cache).
    methods : sequence of str
        Methods to run, in this order.
    k_max : int, optional
        The cap to count against; the configuration's when omitted.
    **options
        Passed to [`run_class_benchmark`][vhks.evaluation.benchmark.run_class_benchmark] (seed,
        config, workers, progress, vocabulary, weighting).

    Returns
    -------
    list of ClassResult
    """
    collection = SOUP_COLLECTION if (data / SOUP_COLLECTION).is_dir() else None
    results = [
        run_class_benchmark(data, method, out, collection=collection, **options)
        for method in methods
    ]
    config = options.get("config") or DescribeConfig()
    cap = config.k_max if k_max is None else k_max
    report = soups_report(results, cap)
    out.mkdir(parents=True, exist_ok=True)
    (out / "soups.md").write_text(report + "\n")
    return results


def soups_report(results: Sequence[ClassResult], k_max: int) -> str:
    """Markdown tables: retrieval per class and method, then cost per method.

    Parameters
    ----------
    results : sequence of ClassResult
        One per method, over the same shapes.
    k_max : int
        Eigenpair cap the volumetric runs were made with.

    Returns
    -------
    str
    """
    head = "| class | " + " | ".join(f"{r.method} mAP | {r.method} NN" for r in results) + " |"
    lines = [head, "|---|" + "---:|---:|" * len(results)]
    for name in results[0].by_class:
        cells = " | ".join(
            f"{100 * r.by_class[name][0]:.1f} | {100 * r.by_class[name][1]:.1f}" for r in results
        )
        lines.append(f"| {name} | {cells} |")
    overall = " | ".join(
        f"**{100 * r.overall[0]:.1f}** | **{100 * r.overall[1]:.1f}**" for r in results
    )
    lines += [f"| **all** | {overall} |", ""]
    lines += [
        "| method | median s | p95 s | max s | shapes at k_max |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in results:
        median, p95, top = np.percentile(r.seconds, [50, 95, 100])
        capped = "" if r.eigenpairs is None else str(int(np.sum(r.eigenpairs >= k_max)))
        lines.append(f"| {r.method} | {median:.2f} | {p95:.2f} | {top:.2f} | {capped} |")
    return "\n".join(lines)
