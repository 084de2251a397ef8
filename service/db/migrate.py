"""Apply the Alembic migrations from code (the app does this at start, like ``make serve``)."""

from __future__ import annotations

from pathlib import Path

from alembic.config import Config

from alembic import command
from vhks.errors import ConfigError

PROJECT_ROOT = Path(__file__).resolve().parents[2]


def alembic_config(url: str) -> Config:
    """Alembic configuration of this project for the database at ``url``."""
    ini = PROJECT_ROOT / "alembic.ini"
    scripts = PROJECT_ROOT / "alembic"
    if not scripts.is_dir():
        raise ConfigError(f"the migrations folder {scripts} is missing; run from a checkout")
    config = Config(str(ini)) if ini.exists() else Config()
    config.set_main_option("script_location", str(scripts))
    config.attributes["url"] = url
    config.attributes["configure_logging"] = False
    return config


def upgrade(url: str, revision: str = "head") -> None:
    """Bring the database at ``url`` to ``revision``."""
    command.upgrade(alembic_config(url), revision)
