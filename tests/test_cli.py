"""The describe call and the ``vhks describe`` command."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from vhks import DescribeConfig, describe
from vhks.cli import main
from vhks.errors import ConfigError

from conftest import make_blob


@pytest.fixture
def blob_file(tmp_path):
    path = tmp_path / "blob.ply"
    path.write_bytes(make_blob().export(file_type="ply"))
    return path


def test_describe_accepts_path_bytes_and_mesh(blob_file):
    config = DescribeConfig(target_voxels=1500, k_max=60)
    from_path = describe(blob_file, config)
    from_bytes = describe(blob_file.read_bytes(), config, file_type="ply")
    from_mesh = describe(make_blob(), config)
    np.testing.assert_allclose(from_bytes.descriptor, from_path.descriptor)
    np.testing.assert_allclose(from_mesh.descriptor, from_path.descriptor, rtol=1e-9)
    assert set(from_path.timings) == {"load", "voxelize", "operator", "spectrum", "signature"}


def test_config_is_frozen_and_validated():
    config = DescribeConfig()
    with pytest.raises(AttributeError):
        config.k_max = 3  # type: ignore[misc]
    for bad in (
        {"target_voxels": 0},
        {"pitch": -1.0},
        {"times": (5.0, 1.0)},
        {"times": ()},
        {"signature": "hks"},
        {"truncation_tol": 1.5},
        {"k": 0},
        {"signature": "si-vhks", "times": (1.0, 2.0)},
    ):
        with pytest.raises(ConfigError):
            DescribeConfig(**bad)
    assert DescribeConfig(times=[1, 2, 4]).times == (1.0, 2.0, 4.0)


def test_cli_writes_npz_and_prints_summary(blob_file, tmp_path, capsys):
    out = tmp_path / "d.npz"
    status = main(
        [
            "describe",
            str(blob_file),
            "--target-voxels",
            "1500",
            "--k",
            "24",
            "--times",
            "64",
            "128",
            "--out",
            str(out),
        ]
    )
    assert status == 0
    printed = capsys.readouterr().out
    assert "eigenpairs    24" in printed and "voxels" in printed
    with np.load(out) as data:
        n = data["voxels"].shape[0]
        assert data["voxels"].shape == (n, 3) and data["voxels"].dtype == np.int32
        assert data["descriptor"].shape == (n, 2)
        assert data["eigenvalues"].shape == (24,)
        np.testing.assert_array_equal(data["times"], [64.0, 128.0])
        assert data["origin"].shape == (3,) and float(data["pitch"]) > 0
        summary = json.loads(str(data["summary"]))
    assert summary["config"]["k"] == 24


def test_cli_json_and_pitch_mode(blob_file, capsys):
    assert main(["describe", str(blob_file), "--pitch", "0.2", "--json", "--k-max", "40"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["pitch"] == pytest.approx(0.2)
    assert summary["time_unit"] == "voxel^2"
    assert summary["eigenpairs"] <= 40


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["describe", "/nonexistent/shape.ply"], "no such file"),
        (["describe", "{blob}", "--target-voxels", "0"], "target_voxels"),
        (["describe", "{blob}", "--format", "step"], "unsupported mesh format"),
        (["describe", "{blob}", "--times", "4", "2"], "ascending"),
    ],
)
def test_cli_errors_are_one_line_and_non_zero(blob_file, capsys, args, message):
    args = [a.replace("{blob}", str(blob_file)) for a in args]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("vhks: error:") and message in err
    assert err.count("\n") == 1


def test_console_script_runs(blob_file):
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "vhks.cli",
            "describe",
            str(blob_file),
            "--target-voxels",
            "1000",
            "--k",
            "10",
            "--json",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["eigenpairs"] == 10


def test_library_imports_without_web_packages():
    code = (
        "import sys, vhks, vhks.cli; "
        "bad = [m for m in ('fastapi', 'starlette', 'uvicorn', 'sqlalchemy') if m in sys.modules]; "
        "sys.exit(1 if bad else 0)"
    )
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0
