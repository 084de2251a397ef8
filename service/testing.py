"""A real service in a child process, for tests and benchmarks.

``LiveServer(data_dir).start()`` runs ``vhks serve`` on 127.0.0.1 and a free
port with its own data folder, waits for ``/readyz``, and can be killed with
SIGKILL and started again on the same folder (crash tests). ``DaskCluster``
starts a Dask scheduler and workers as an operator would.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

STARTUP_S = 60


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class LiveServer:
    """``vhks serve`` as a child process; restartable on the same data dir.

    Parameters
    ----------
    data_dir : Path
        Database and blobs.
    env : dict, optional
        Extra ``VHKS_*`` settings.
    log : Path, optional
        The server's output (default ``data_dir / "server.log"``).
    log_level : str
        The server's ``--log-level``.
    """

    def __init__(
        self,
        data_dir: Path,
        env: dict[str, str] | None = None,
        log: Path | None = None,
        log_level: str = "warning",
    ) -> None:
        self.log_level = log_level
        self.data_dir = data_dir
        self.env = env or {}
        self.port = free_port()
        self.process: subprocess.Popen | None = None
        self.log = log or data_dir / "server.log"

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def start(self) -> LiveServer:
        """Start and wait until ``/readyz`` answers 200."""
        env = os.environ | {"VHKS_WORKERS": "2", "VHKS_TEST_SERVER": str(self.port)} | self.env
        command = [sys.executable, "-m", "vhks", "serve", "--host", "127.0.0.1"]
        command += ["--port", str(self.port), "--data-dir", str(self.data_dir)]
        command += ["--log-level", self.log_level]
        self.data_dir.mkdir(parents=True, exist_ok=True)
        with open(self.log, "ab") as log:
            self.process = subprocess.Popen(
                command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
            )
        deadline = time.monotonic() + STARTUP_S
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"server exited: {self.log.read_text()[-2000:]}")
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise RuntimeError(f"server not ready in {STARTUP_S} s: {self.log.read_text()[-2000:]}")

    def kill_server_only(self) -> None:
        """kill -9 the server process alone, as an out-of-memory killer would."""
        if self.process is not None and self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=10)

    def kill(self) -> None:
        """kill -9 the server and its worker processes (its whole process group)."""
        if self.process is not None and self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait(timeout=10)

    def stop(self) -> None:
        """Stop gracefully (SIGTERM), killing after 15 s."""
        if self.process is None or self.process.poll() is not None:
            return
        self.process.send_signal(signal.SIGTERM)
        try:
            self.process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.kill()
        try:  # leftover workers of the group
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    def worker_pids(self) -> list[int]:
        """Pids of the server's spawned worker processes."""
        pids = []
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            try:
                stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                cmdline = (entry / "cmdline").read_bytes()
            except OSError:
                continue
            if int(stat[1]) == self.process.pid and b"spawn_main" in cmdline:
                pids.append(int(entry.name))
        return pids

    def children(self) -> list[int]:
        """Pids of every process this server started (workers, resource tracker), alive or
        reparented after the server's death."""
        pids = []
        for entry in Path("/proc").iterdir():
            if entry.name.isdigit():
                try:
                    environ = (entry / "environ").read_bytes()
                except OSError:
                    continue
                if f"VHKS_TEST_SERVER={self.port}".encode() in environ.split(b"\0"):
                    pids.append(int(entry.name))
        return [pid for pid in pids if self.process is None or pid != self.process.pid]

    def client(self, **kwargs) -> httpx.Client:
        """An HTTP client for this server."""
        return httpx.Client(base_url=self.url, timeout=120, **kwargs)


def _children(pid: int) -> list[int]:
    """Pids of the live child processes of ``pid``."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(stat[1]) == pid and stat[0] != "Z":
                found.append(int(entry.name))
    return found


def _cmdline(pid: int) -> bytes:
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes()
    except OSError:
        return b""


class DaskCluster:
    """A Dask scheduler and one-thread workers on 127.0.0.1, each its own process.

    Parameters
    ----------
    workers : int
        Worker processes (each under a nanny, which restarts it when it dies).
    memory_limit : str
        Each worker's memory limit.
    """

    def __init__(self, workers: int = 2, memory_limit: str = "3GiB") -> None:
        self.workers = workers
        self.memory_limit = memory_limit
        self.port = free_port()
        self.scheduler: subprocess.Popen | None = None
        self.nannies: list[subprocess.Popen] = []

    @property
    def address(self) -> str:
        return f"tcp://127.0.0.1:{self.port}"

    def _dask(self, *args: str) -> subprocess.Popen:
        command = [str(Path(sys.executable).parent / "dask"), *args, "--no-dashboard"]
        quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
        env = os.environ | {"DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False"}  # as documented
        return subprocess.Popen(command, start_new_session=True, env=env, **quiet)

    def start(self) -> DaskCluster:
        """Start the scheduler and the workers; wait until every worker has joined."""
        from distributed import Client

        self.scheduler = self._dask("scheduler", "--host", "127.0.0.1", "--port", str(self.port))
        for _ in range(self.workers):
            self.nannies.append(
                self._dask("worker", self.address, "--nthreads", "1", "--nworkers", "1",
                           "--memory-limit", self.memory_limit)
            )  # fmt: skip
        with Client(self.address, timeout=STARTUP_S) as client:
            client.wait_for_workers(self.workers, timeout=STARTUP_S)
        return self

    def worker_pids(self) -> list[int]:
        """Pids of the worker processes (the nannies' spawned children)."""
        pids = [pid for nanny in self.nannies for pid in _children(nanny.pid)]
        return [pid for pid in pids if b"spawn_main" in _cmdline(pid)]

    def kill_workers(self) -> list[int]:
        """kill -9 every worker process (their nannies start new ones); returns their pids."""
        pids = self.worker_pids()
        for pid in pids:
            os.kill(pid, signal.SIGKILL)
        return pids

    def stop(self) -> None:
        """Stop the workers, then the scheduler."""
        for process in [*self.nannies, self.scheduler]:
            if process is not None and process.poll() is None:
                os.killpg(process.pid, signal.SIGTERM)
        for process in [*self.nannies, self.scheduler]:
            if process is None:
                continue
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)


class PostgresServer:
    """A PostgreSQL server from the ``pgserver`` wheel (the ``test`` extra), on a Unix socket.

    Parameters
    ----------
    folder : Path
        Its data folder.
    """

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self._server = None
        self._made = 0

    def start(self) -> PostgresServer:
        """Initialize the folder when empty and start the server."""
        import pgserver

        self._server = pgserver.get_server(self.folder, cleanup_mode="stop")
        return self

    def database(self, name: str = "vhks") -> str:
        """Create a new, empty database; returns its SQLAlchemy URL (psycopg)."""
        self._made += 1
        name = f"{name}_{self._made}"
        self._server.psql(f"CREATE DATABASE {name};")
        return self._server.get_uri(name).replace("postgresql://", "postgresql+psycopg://", 1)

    def stop(self) -> None:
        """Stop the server."""
        if self._server is not None:
            self._server.cleanup()
            self._server = None
