"""Pictures of a benchmark run: the distance matrix (the paper's Figure 2) and mAP curves.

Rendered offscreen with matplotlib's Agg backend; no display is needed.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from vhks.evaluation.transformations import STRENGTHS


def _pyplot():
    try:
        import matplotlib
    except ImportError as error:
        raise ImportError("benchmark plots need matplotlib: pip install 'vhks[plots]'") from error

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(plt, figure, path: str | Path) -> Path:
    figure.tight_layout()
    path = Path(path)
    figure.savefig(path)
    plt.close(figure)
    return path


def distance_matrix_png(result, path: str | Path, dpi: int = 100) -> Path:
    """Query-to-null distances as an image, queries grouped by transformation.

    Parameters
    ----------
    result : BenchmarkResult
        A finished run.
    path : str or Path
        PNG file to write.
    dpi : int
        Resolution.

    Returns
    -------
    Path
        The file written.
    """
    plt = _pyplot()
    queries = result.queries
    order = sorted(
        range(len(queries)),
        key=lambda i: (
            queries[i].transformation != "null",
            queries[i].transformation,
            queries[i].strength,
            queries[i].label,
        ),
    )
    nulls = [q.label for q in queries if q.transformation == "null"]
    figure, axes = plt.subplots(figsize=(6, 8), dpi=dpi)
    image = axes.imshow(
        result.distances[order], aspect="auto", cmap="viridis", interpolation="nearest"
    )
    names = [n.replace("tosca_5k/", "").replace("sumner/", "sumner ") for n in nulls]
    axes.set_xticks(range(len(nulls)), names, rotation=90, fontsize=7)
    groups = [queries[i].transformation for i in order]
    starts = [i for i, g in enumerate(groups) if i == 0 or g != groups[i - 1]]
    axes.set_yticks(starts, [groups[i] for i in starts], fontsize=7)
    axes.set_title(f"{result.method}: L1 distance, queries × nulls", fontsize=9)
    figure.colorbar(image, ax=axes, fraction=0.05)
    return _save(plt, figure, path)


def map_curves_png(results: Sequence, path: str | Path, dpi: int = 100) -> Path:
    """mAP against strength ≤ n, one panel per transformation, one line per method.

    Parameters
    ----------
    results : sequence of BenchmarkResult
        Runs of one or more methods on the same queries.
    path : str or Path
        PNG file to write.
    dpi : int
        Resolution.

    Returns
    -------
    Path
        The file written.
    """
    plt = _pyplot()
    names = list(results[0].table)
    columns = 5
    rows = int(np.ceil(len(names) / columns))
    figure, grid = plt.subplots(
        rows,
        columns,
        figsize=(2.4 * columns, 2.2 * rows),
        dpi=dpi,
        sharex=True,
        sharey=True,
        squeeze=False,
    )
    for axes, name in zip(grid.ravel(), names, strict=False):
        for result in results:
            axes.plot(
                STRENGTHS,
                100 * np.asarray(result.table[name]),
                marker="o",
                markersize=3,
                label=result.method,
            )
        axes.set_title(name, fontsize=9)
        axes.set_ylim(0, 102)
        axes.grid(alpha=0.3)
    for axes in grid.ravel()[len(names) :]:
        axes.axis("off")
    grid[0, 0].legend(fontsize=7)
    figure.supxlabel("strength ≤ n", fontsize=9)
    figure.supylabel("mAP %", fontsize=9)
    return _save(plt, figure, path)
