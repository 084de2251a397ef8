"""Benchmark reports: the header of a run, and a benchmark run that writes its report."""

from __future__ import annotations

import os
import platform
import re
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from vhks.cli import main
from vhks.evaluation.report import (
    RESULTS_DIR,
    Report,
    RunInfo,
    command_line,
    default_report_path,
    git_commit,
    machine_description,
)

from conftest import make_blob


def test_header_names_date_machine_commit_and_command(tmp_path):
    report = Report("Tiny benchmark", tmp_path / "tiny.md", ["vhks", "benchmark", "--seed", "3"])
    report.add("| a | b |\n|---|---|\n| 1 | 2 |")
    report.write()
    text = (tmp_path / "tiny.md").read_text()
    assert text.startswith("# Tiny benchmark\n")
    fields = dict(re.findall(r"^\| (date|machine|commit|command) \| (.*) \|$", text, re.M))
    assert set(fields) == {"date", "machine", "commit", "command"}
    assert re.fullmatch(r"\d{4}-\d\d-\d\d \d\d:\d\d UTC", fields["date"])
    assert platform.machine() in fields["machine"] and f"{os.cpu_count()} CPUs" in fields["machine"]
    assert fields["command"] == "`vhks benchmark --seed 3`"
    assert fields["commit"] == git_commit()
    assert text.index("| command |") < text.index("| a | b |")  # header, then the body


def test_commit_is_the_checkout_head_or_unknown(tmp_path):
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
            cwd=os.path.dirname(__file__),
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    assert git_commit().split(" ")[0] == head
    assert git_commit(tmp_path) == "unknown"  # not inside a repository


def test_command_line_and_machine():
    assert command_line(["benchmarks/bench_core.py", "--limit", "2"]) == (
        "python benchmarks/bench_core.py --limit 2"
    )
    assert command_line(["/opt/env/bin/vhks", "benchmark", "--data", "my data"]) == (
        "vhks benchmark --data 'my data'"
    )
    assert command_line() == command_line(sys.argv)
    assert "CPUs" in machine_description()
    assert default_report_path("core") == RESULTS_DIR / "core.md"
    info = RunInfo("2026-01-01 00:00 UTC", "a | b", "abc1234", "vhks x")
    assert "| machine | a \\| b |" in info.markdown()  # a pipe does not split the cell


def test_pictures_are_written_next_to_the_report_and_linked(tmp_path):
    report = Report("Pictures", tmp_path / "sub" / "run.md", "vhks benchmark")
    target = report.picture("map", "mAP curves")
    assert target == tmp_path / "sub" / "run-map.png"
    path = report.write()
    assert "![mAP curves](run-map.png)" in path.read_text()


def test_benchmark_run_writes_its_report(tmp_path, capsys):
    # the smallest robust setup: one class of two poses, one transformation
    data = tmp_path / "data"
    for name, mesh in {"blob": make_blob(2)}.items():
        folder = data / "tosca_5k" / name
        folder.mkdir(parents=True)
        for pose in range(2):
            turned = mesh.copy().apply_transform(
                trimesh.transformations.rotation_matrix(0.3 * pose, (0.2, 1, 0.4))
            )
            (folder / f"{name}{pose}.ply").write_bytes(turned.export(file_type="ply"))
    report = tmp_path / "results" / "robust.md"
    argv = ["benchmark", "--data", str(data), "--out", str(tmp_path / "out")]
    argv += ["--transformations", "scale", "--target-voxels", "300", "--report", str(report)]
    assert main(argv) == 0
    assert f"report written to {report}" in capsys.readouterr().out
    text = report.read_text()
    assert text.startswith("# Retrieval benchmark: robust suite, vhks")
    assert "| command | `vhks " + " ".join(argv) + "` |" in text
    assert "| commit |" in text and "| machine |" in text and "| date |" in text
    assert "| vhks | ≤ 1 |" in text and "| scale |" in text
    for name in ("distances", "map"):
        assert f"](robust-{name}.png)" in text
        picture = report.parent / f"robust-{name}.png"
        assert picture.stat().st_size > 0
    from PIL import Image

    assert np.asarray(Image.open(report.parent / "robust-map.png").convert("L")).std() > 10


def test_publish_shows_the_page_writes_it_and_says_where(tmp_path):
    import io

    from vhks.evaluation.report import Report

    report = Report("A title", tmp_path / "deep" / "page.md", ["bench", "--flag"])
    report.add("| a | b |\n|---|---|")
    page, notice = io.StringIO(), io.StringIO()
    path = report.publish(page, notice)
    assert path == tmp_path / "deep" / "page.md"
    assert path.read_text() == page.getvalue() == report.markdown()
    assert notice.getvalue() == f"report written to {path}\n"
