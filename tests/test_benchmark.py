"""The retrieval benchmark runner on a tiny data folder built in code."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vhks.cli import main
from vhks.describe import DescribeConfig
from vhks.evaluation import benchmark
from vhks.evaluation.benchmark import collect_queries, run_benchmark, run_class_benchmark

from conftest import make_blob

FAST = DescribeConfig(target_voxels=1200, k_max=50)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    root = tmp_path_factory.mktemp("data")
    shapes = {
        "blob": make_blob(3),
        "bar": trimesh.creation.box(extents=(3.0, 1.0, 0.8)).subdivide().subdivide(),
    }
    for name, mesh in shapes.items():
        folder = root / "tosca_5k" / name
        folder.mkdir(parents=True)
        for pose in range(3):
            # other "poses": small rotations, which change the grid but not the solid
            turned = mesh.copy().apply_transform(
                trimesh.transformations.rotation_matrix(0.3 * pose, (0.2, 1, 0.4))
            )
            (folder / f"{name}{pose}.ply").write_bytes(turned.export(file_type="ply"))
            classes = root / "shrec07_watertight" / name
            classes.mkdir(parents=True, exist_ok=True)
            (classes / f"{pose}.ply").write_bytes(turned.export(file_type="ply"))
    return root


def test_queries_have_one_null_per_class(data):
    queries = collect_queries(data, ["scale"], strengths=(1, 5))
    nulls = [q for q in queries if q.transformation == "null"]
    assert [q.path.name for q in nulls] == ["bar0.ply", "blob0.ply"]
    # the two other poses of a class are dealt to strengths 1 and 2: only 1 is asked for
    assert sum(q.transformation == "isometry" for q in queries) == 2
    assert sum(q.transformation == "scale" for q in queries) == 4


def test_run_writes_a_table_and_reuses_the_cache(data, tmp_path, monkeypatch):
    result = run_benchmark(data, "vhks", tmp_path, config=FAST, transformations=["noise"])
    assert set(result.table) == {"isometry", "noise"}
    values = np.array([v for row in result.table.values() for v in row if not np.isnan(v)])
    assert np.all((values >= 0.5) & (values <= 1.0))  # 2 nulls: a miss still scores 1/2
    assert (tmp_path / "vhks.md").read_text().startswith("| vhks | ≤ 1 |")
    from PIL import Image

    pictures = [Image.open(tmp_path / f"vhks-{n}.png") for n in ("distances", "map")]
    assert pictures[0].size == (600, 800) and pictures[1].size == (1200, 220)
    for picture in pictures:
        pixels = np.asarray(picture.convert("L"), dtype=float)
        assert pixels.std() > 10  # not blank
    assert result.distances.shape == (len(result.queries), 2)

    def fail(*args, **kwargs):
        raise AssertionError("cached features were recomputed")

    monkeypatch.setattr(benchmark, "compute_features", fail)
    again = run_benchmark(data, "vhks", tmp_path, config=FAST, transformations=["noise"])
    np.testing.assert_array_equal(again.distances, result.distances)


@pytest.mark.parametrize("method", ["hks", "shapedna"])
def test_baselines_run(data, tmp_path, method):
    result = run_benchmark(data, method, tmp_path, config=FAST, transformations=["scale"])
    assert result.table["scale"][4] > 0.5 - 1e-9


def test_cli_benchmark(data, tmp_path, capsys):
    status = main(
        [
            "benchmark",
            "--data",
            str(data),
            "--out",
            str(tmp_path),
            "--method",
            "vhks",
            "--transformations",
            "holes",
            "--target-voxels",
            "1200",
            "--report",
            str(tmp_path / "report.md"),
        ]
    )
    assert status == 0
    printed = capsys.readouterr().out
    assert "| holes |" in printed and "| isometry |" in printed
    assert main(["benchmark", "--data", str(tmp_path / "absent")]) == 2
    missing = str(tmp_path / "missing.npz")
    assert main(["benchmark", "--data", str(data), "--vocabulary", missing]) == 2
    assert "cannot read the vocabulary" in capsys.readouterr().err


def test_class_benchmark_separates_two_classes(data, tmp_path):
    result = run_class_benchmark(data, "vhks", tmp_path, config=FAST)
    assert set(result.by_class) == {"bar", "blob"}
    # a bar and a blob differ far more than rotated copies of each
    assert result.overall == (1.0, 1.0)
    assert (tmp_path / "vhks-classes.md").exists()


def test_shapedna_reuses_the_vhks_spectra(data, tmp_path, monkeypatch):
    run_benchmark(data, "vhks", tmp_path, config=FAST, transformations=["scale"])

    def fail(*args, **kwargs):
        raise AssertionError("ShapeDNA recomputed a spectrum VHKS had cached")

    monkeypatch.setattr(benchmark, "compute_features", fail)
    result = run_benchmark(data, "shapedna", tmp_path, config=FAST, transformations=["scale"])
    assert result.table["scale"][4] > 0.5 - 1e-9
    assert not (tmp_path / "cache" / "shapedna").exists()


def test_all_methods_in_one_run(data, tmp_path, capsys):
    status = main(
        [
            "benchmark",
            "--data",
            str(data),
            "--out",
            str(tmp_path),
            "--method",
            "all",
            "--transformations",
            "scale",
            "--target-voxels",
            "1200",
            "--report",
            str(tmp_path / "report.md"),
        ]
    )
    assert status == 0
    table = (tmp_path / "all.md").read_text()
    header = table.splitlines()[0]
    assert all(method in header for method in ("vhks", "si-vhks", "hks", "shapedna"))
    assert "| scale |" in table and "| seconds per shape |" in table
    assert (tmp_path / "all-map.png").stat().st_size > 0
    assert table.strip() in capsys.readouterr().out


def test_boundary_weighting_counts_cut_cells_only(data, tmp_path):
    from vhks.bof import bag_weights

    weights = np.array([1.0, 1.0, 0.4, 0.9, 1.0])
    np.testing.assert_array_equal(bag_weights(weights, "boundary"), [0, 0, 1, 1, 0])
    np.testing.assert_array_equal(bag_weights(weights, "volume"), weights)
    np.testing.assert_array_equal(bag_weights(np.ones(3), "boundary"), np.ones(3))
    volume = run_benchmark(data, "vhks", tmp_path, config=FAST, transformations=["scale"])
    both = run_benchmark(
        data, "vhks", tmp_path, config=FAST, transformations=["scale"], weighting="both"
    )
    assert both.method == "vhks+both" and (tmp_path / "vhks+both.md").exists()
    assert (tmp_path / "vhks.md").read_text().startswith("| vhks |")
    assert not np.allclose(both.distances, volume.distances)


def test_soups_suite_reports_every_method_and_the_cost(data, tmp_path, capsys):
    # a folder of class sub-folders, as a user's collection would be
    soups = tmp_path / "soups"
    for name in ("bar", "blob"):
        (soups / name).mkdir(parents=True)
        for path in sorted((data / "shrec07_watertight" / name).glob("*.ply")):
            mesh = trimesh.load(path, process=False)
            (soups / name / f"{path.stem}.obj").write_text(mesh.export(file_type="obj"))
    out = str(tmp_path / "out")
    arguments = ["--suite", "soups", "--data", str(soups), "--out", out, "--method", "all"]
    arguments += ["--report", str(tmp_path / "report.md")]
    status = main(["benchmark", *arguments, "--target-voxels", "1200"])
    assert status == 0
    report = (tmp_path / "out" / "soups.md").read_text()
    header = report.splitlines()[0]
    assert all(f"{m} mAP" in header for m in ("vhks", "hks", "shapedna", "d2"))
    assert "| bar |" in report and "| **all** |" in report
    assert "| vhks |" in report and "shapes at k_max" in report
    assert report.strip() in capsys.readouterr().out


def test_d2_is_a_scale_free_distribution_that_tells_shapes_apart():
    from vhks.shape_distribution import d2_histogram

    blob = make_blob(3)
    histogram = d2_histogram(blob)
    assert histogram.shape == (64,) and histogram.sum() == pytest.approx(1.0)
    np.testing.assert_array_equal(d2_histogram(blob), histogram)  # seeded
    scaled = d2_histogram(blob.copy().apply_scale(37.0))
    np.testing.assert_allclose(scaled, histogram, atol=1e-12)
    other_sample = d2_histogram(blob, seed=1)
    bar = d2_histogram(trimesh.creation.box(extents=(6.0, 1.0, 1.0)))
    assert np.abs(bar - histogram).sum() > 4 * np.abs(other_sample - histogram).sum()


def test_the_cells_cache_holds_the_fine_harmonics_of_the_described_cells(data, tmp_path):
    from vhks.describe import describe
    from vhks.evaluation.benchmark import CELLS, ensure_features, load_features
    from vhks.harmonics import FINE_DEGREES, FINE_HARMONICS_LENGTH, shell_harmonics

    nulls = [q for q in collect_queries(data, ["noise"]) if q.transformation == "null"]
    paths = ensure_features(CELLS, nulls, tmp_path, config=FAST)
    assert all(path.parent.name == CELLS for path in paths)
    for query, features in zip(nulls, load_features(paths), strict=True):
        description = describe(query.path, FAST)
        expected = shell_harmonics(description.voxels, description.weights, FINE_DEGREES)
        assert features["harmonics_fine"].shape == (FINE_HARMONICS_LENGTH,)
        np.testing.assert_allclose(features["harmonics_fine"], expected, atol=1e-14)


def test_cell_files_of_another_version_are_computed_again(data, tmp_path):
    from vhks.evaluation.benchmark import CELLS, CELLS_VERSION, ensure_features, load_features

    null = [q for q in collect_queries(data, ["noise"]) if q.transformation == "null"][:1]
    (path,) = ensure_features(CELLS, null, tmp_path, config=FAST)
    (computed,) = load_features([path])
    assert computed["version"] == CELLS_VERSION
    stale = np.zeros_like(computed["harmonics_fine"])
    for version in ({}, {"version": np.asarray(CELLS_VERSION - 1)}):
        np.savez(path, harmonics_fine=stale, seconds=np.asarray(0.0), **version)
        ensure_features(CELLS, null, tmp_path, config=FAST)
        (again,) = load_features([path])
        np.testing.assert_array_equal(again["harmonics_fine"], computed["harmonics_fine"])
    # a file of this version is kept as it is
    np.savez(path, harmonics_fine=stale, seconds=np.asarray(0.0), version=CELLS_VERSION)
    ensure_features(CELLS, null, tmp_path, config=FAST)
    np.testing.assert_array_equal(load_features([path])[0]["harmonics_fine"], stale)
