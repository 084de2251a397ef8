"""The documentation says what the code does: the error page lists the error table."""

from __future__ import annotations

import re
from pathlib import Path

from service.errors import ERRORS, markdown_table

DOCS = Path(__file__).resolve().parents[1] / "docs"


def test_the_error_page_lists_every_code_with_its_statuses() -> None:
    page = (DOCS / "service" / "errors.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| `([a-z_]+)` \| (\d{3}) \| (\d{3})? \|", page, flags=re.MULTILINE)
    listed = {code: (int(status), int(job) if job else None) for code, status, job in rows}
    expected = {code: (spec.status, spec.job_status) for code, spec in ERRORS.items()}
    assert listed == expected


def test_the_error_table_on_the_page_is_the_one_the_code_has() -> None:
    # regenerate: python -c "from service.errors import markdown_table; print(markdown_table())"
    page = (DOCS / "service" / "errors.md").read_text(encoding="utf-8")
    assert markdown_table() in page


def test_the_settings_page_lists_every_setting() -> None:
    from service.settings import Settings

    page = (DOCS / "service" / "settings.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"^\| `VHKS_([A-Z0-9_]+)` \|", page, flags=re.MULTILINE))
    assert listed == {name.upper() for name in Settings.model_fields}


def test_the_compose_files_set_only_real_settings_and_the_cluster_has_its_parts() -> None:
    import yaml

    from service.settings import Settings

    known = {f"VHKS_{name.upper()}" for name in Settings.model_fields}
    docker = Path(__file__).resolve().parents[1] / "docker"
    for compose in docker.glob("compose*.yaml"):
        text = compose.read_text(encoding="utf-8")
        assert set(re.findall(r"\b(VHKS_[A-Z0-9_]+):", text)) <= known, compose.name
    services = yaml.safe_load((docker / "compose.cluster.yaml").read_text())["services"]
    assert {"postgres", "dask-scheduler", "dask-worker", "proxy"} <= set(services)
    replicas = [name for name in services if name.startswith("api-")]
    assert len(replicas) == 2
    proxy = (docker / "nginx.cluster.conf").read_text(encoding="utf-8")
    assert all(f"server {name}:8000" in proxy for name in replicas)
