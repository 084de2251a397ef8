"""``vhks serve``: the service's sub-command, added to ``vhks`` through an entry point.

This module imports nothing of the service at import time, so ``vhks --help`` works
without the ``service`` extra; running the command without it says what to install.
"""

from __future__ import annotations

import argparse
import sys
import tarfile

from vhks.errors import VhksError


def add_serve_command(commands: argparse._SubParsersAction) -> None:
    """Add ``vhks serve`` to the sub-parsers of the ``vhks`` command."""
    sub = commands.add_parser(
        "serve",
        help="run the shape-search HTTP service",
        description="Apply the database migrations and serve the HTTP API with uvicorn. "
        "Settings come from VHKS_* environment variables; the options override them. "
        "Needs the 'service' extra (pip install 'vhks[service]').",
    )
    sub.add_argument("--host", default="127.0.0.1", help="interface to listen on")
    sub.add_argument("--port", type=int, default=8000, help="TCP port")
    sub.add_argument("--workers", type=int, help="worker processes (default VHKS_WORKERS or 2)")
    sub.add_argument("--data-dir", help="database and stored meshes (default VHKS_DATA_DIR or var)")
    sub.add_argument("--log-level", default="info", help="uvicorn log level")
    sub.set_defaults(run=run_serve)


def run_serve(args: argparse.Namespace) -> int:
    """Run ``vhks serve``: the HTTP service in this process, its workers beside it."""
    try:
        import uvicorn

        from service.app import create_app
        from service.logs import log_config
        from service.settings import Settings
    except ImportError as exc:
        hint = "pip install 'vhks[service]'"
        raise VhksError(f"the service needs its extra: {hint} ({exc})") from exc
    overrides = {"workers": args.workers, "data_dir": args.data_dir}
    settings = Settings(**{k: v for k, v in overrides.items() if v is not None})
    uvicorn.run(
        create_app(settings),
        host=args.host,
        port=args.port,
        log_level=args.log_level,
        http="h11",  # the parser that caps the size of a request's head
        h11_max_incomplete_event_size=settings.max_header_bytes,
        timeout_graceful_shutdown=settings.shutdown_timeout_s,
        log_config=log_config(settings.log_format, args.log_level),
    )
    return 0


def add_restore_command(commands: argparse._SubParsersAction) -> None:
    """Add ``vhks restore`` to the sub-parsers of the ``vhks`` command."""
    sub = commands.add_parser(
        "restore",
        help="restore a snapshot of the service into an empty data folder",
        description="Unpack a snapshot (POST /v1/snapshots) into an empty data folder; "
        "`vhks serve --data-dir DIR` then serves the same collections, ids and results.",
    )
    sub.add_argument("snapshot", help="the snapshot file (.tar)")
    sub.add_argument("--data-dir", default="var", help="an empty data folder (default var)")
    sub.set_defaults(run=run_restore)


def run_restore(args: argparse.Namespace) -> int:
    """Run ``vhks restore``."""
    from pathlib import Path

    from service.snapshots import restore_snapshot

    try:
        files = restore_snapshot(Path(args.snapshot), Path(args.data_dir))
    except (ValueError, OSError, tarfile.TarError) as exc:
        raise VhksError(f"cannot restore {args.snapshot}: {exc}") from exc
    sys.stdout.write(f"restored the database and {files} files into {args.data_dir}\n")
    return 0
