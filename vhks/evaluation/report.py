"""Benchmark reports: a markdown page with the run's header, its tables and its pictures.

Every benchmark command writes one report, by default under
:data:`RESULTS_DIR` (the documentation's results folder), so that a figure
quoted anywhere can be traced to the run that measured it. The header says
when (date and time, UTC), where (the machine: platform, CPU count, memory),
what code (the git commit, and whether the working tree had uncommitted
changes) and how (the exact command line). Pictures are written next to the
page, named after it, and linked from it.

Examples
--------
>>> report = Report("Core benchmark", "docs/results/core.md", ["benchmarks/bench_core.py"])
>>> report.add("Per-stage times of the default setting.")
>>> curves = report.picture("map", "mAP against strength")  # write the PNG there
>>> report.write()  # doctest: +SKIP
"""

from __future__ import annotations

import argparse
import logging
import os
import platform
import shlex
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import TextIO

logger = logging.getLogger(__name__)

RESULTS_DIR = Path("docs/results")
"""Default folder of the reports, relative to the working directory."""

UNKNOWN = "unknown"
"""Header value of a field that could not be read."""


def default_report_path(name: str) -> Path:
    """The default report file of a benchmark: ``RESULTS_DIR / f"{name}.md"``.

    Parameters
    ----------
    name : str
        File stem, e.g. ``"core"`` or ``"robust-vhks"``.

    Returns
    -------
    Path
    """
    return RESULTS_DIR / f"{name}.md"


def add_report_option(parser: argparse.ArgumentParser, name: str) -> None:
    """Add ``--report PATH`` to a benchmark's parser, defaulting to :func:`default_report_path`."""
    parser.add_argument(
        "--report",
        default=str(default_report_path(name)),
        help="markdown report to write (default %(default)s)",
    )


def machine_description() -> str:
    """The machine in words: platform, processor architecture, CPU count and memory.

    Returns
    -------
    str
        E.g. ``"Linux-6.1-x86_64-with-glibc2.36, 2 CPUs, 23.4 GiB RAM"``; the
        memory is left out where the system does not report it.
    """
    parts = [platform.platform(), f"{os.cpu_count() or UNKNOWN} CPUs"]
    memory = _memory_bytes()
    if memory:
        parts.append(f"{memory / 2**30:.1f} GiB RAM")
    return ", ".join(parts)


def _memory_bytes() -> int | None:
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def git_commit(folder: str | Path | None = None) -> str:
    """Short hash of the checked-out commit, marked when the working tree differs from it.

    Parameters
    ----------
    folder : str or Path, optional
        A folder inside the repository; by default the folder of this package,
        so that the commit is that of the code that ran.

    Returns
    -------
    str
        ``git rev-parse --short HEAD``, followed by ``" (with uncommitted
        changes)"`` when tracked files differ from it; :data:`UNKNOWN` outside a
        git checkout or without git.
    """
    cwd = Path(folder) if folder is not None else Path(__file__).resolve().parent

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=cwd, capture_output=True, text=True, check=True, timeout=10
        ).stdout.strip()

    try:
        commit = git("rev-parse", "--short", "HEAD")
        changed = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return UNKNOWN
    return f"{commit} (with uncommitted changes)" if changed else commit


def command_line(argv: Sequence[str] | None = None) -> str:
    """The command as typed: the program and its arguments, shell-quoted.

    Parameters
    ----------
    argv : sequence of str, optional
        Program and arguments; ``sys.argv`` by default. A program that is a
        Python script is shown as ``python SCRIPT``, an installed command by its
        name alone (``vhks``, not the path of its launcher).

    Returns
    -------
    str
    """
    words = list(sys.argv if argv is None else argv)
    if not words:
        return ""
    program = words[0]
    if program.endswith(".py"):
        words = ["python", *words]
    elif os.sep in program:
        words[0] = Path(program).name
    return shlex.join(words)


def script_argv(arguments: Sequence[str] | None = None) -> list[str]:
    """The argv of a benchmark script whose ``main(argv)`` may be called with arguments.

    Parameters
    ----------
    arguments : sequence of str, optional
        The arguments ``main`` was called with; those of ``sys.argv`` when None.

    Returns
    -------
    list of str
        ``sys.argv[0]`` followed by the arguments.
    """
    return [sys.argv[0], *(sys.argv[1:] if arguments is None else arguments)]


@dataclass(frozen=True)
class RunInfo:
    """When, where, on what code and by which command a benchmark ran.

    Attributes
    ----------
    date : str
        Start of the run, ``YYYY-MM-DD HH:MM UTC``.
    machine : str
        See [`machine_description`][vhks.evaluation.report.machine_description].
    commit : str
        See [`git_commit`][vhks.evaluation.report.git_commit].
    command : str
        See [`command_line`][vhks.evaluation.report.command_line].
    """

    date: str
    machine: str
    commit: str
    command: str

    @classmethod
    def current(cls, command: Sequence[str] | str | None = None) -> RunInfo:
        """The header of a run starting now, on this machine, with this code.

        Parameters
        ----------
        command : sequence of str or str, optional
            The command's argv (quoted by
            [`command_line`][vhks.evaluation.report.command_line]) or its text;
            ``sys.argv`` by default.
        """
        text = command if isinstance(command, str) else command_line(command)
        return cls(
            date=datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC"),
            machine=machine_description(),
            commit=git_commit(),
            command=text,
        )

    def markdown(self) -> str:
        """The header as a two-column markdown table."""
        rows = [
            ("date", self.date),
            ("machine", self.machine),
            ("commit", self.commit),
            ("command", f"`{self.command}`"),
        ]
        lines = ["| run | |", "|---|---|"]
        lines += [f"| {name} | {_cell(value)} |" for name, value in rows]
        return "\n".join(lines)


def _cell(text: str) -> str:
    """Text for a markdown table cell: pipes escaped."""
    return text.replace("|", "\\|")


class Report:
    """A benchmark report under construction: header, then markdown blocks and pictures.

    The header is read when the report is created, i.e. when the run starts, so
    the commit is that of the code measured even if a commit is made meanwhile.

    Parameters
    ----------
    title : str
        Page title (the first heading).
    path : str or Path
        Markdown file the report is written to; its pictures go next to it.
    command : sequence of str or str, optional
        The command's argv or text; ``sys.argv`` by default.
    info : RunInfo, optional
        A header read elsewhere; by default ``RunInfo.current(command)``.
    """

    def __init__(
        self,
        title: str,
        path: str | Path,
        command: Sequence[str] | str | None = None,
        info: RunInfo | None = None,
    ) -> None:
        self.title = title
        self.path = Path(path)
        self.info = info or RunInfo.current(command)
        self._blocks: list[str] = []

    def add(self, markdown: str) -> None:
        """Append a block of markdown (a paragraph, a table, a heading)."""
        self._blocks.append(markdown.strip("\n"))

    def picture(self, name: str, caption: str) -> Path:
        """Link a picture at this point of the report; returns the file to write it to.

        Parameters
        ----------
        name : str
            Short name of the picture, e.g. ``"distances"``.
        caption : str
            Alternative text of the picture.

        Returns
        -------
        Path
            ``{stem}-{name}.png`` next to the report, ``stem`` the report's file
            stem; the caller writes the picture there.
        """
        self.path.parent.mkdir(parents=True, exist_ok=True)
        file = self.path.parent / f"{self.path.stem}-{name}.png"
        self._blocks.append(f"![{caption}]({file.name})")
        return file

    def markdown(self) -> str:
        """The page: title, header, then the blocks in order."""
        blocks = [f"# {self.title}", self.info.markdown(), *self._blocks]
        return "\n\n".join(blocks) + "\n"

    def write(self) -> Path:
        """Write the page, creating its folder; returns its path."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(self.markdown())
        logger.info("report written to %s", self.path)
        return self.path

    def publish(self, page: TextIO | None = None, notice: TextIO | None = None) -> Path:
        """Show the page, write it, and say where: what a benchmark script ends with.

        Parameters
        ----------
        page : text stream, optional
            Where the page goes; standard output by default.
        notice : text stream, optional
            Where the line naming the written file goes; standard error by default.

        Returns
        -------
        Path
            The written file.
        """
        (page or sys.stdout).write(self.markdown())
        path = self.write()
        (notice or sys.stderr).write(f"report written to {path}\n")
        return path
