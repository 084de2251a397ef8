"""The search page at ``/`` (static files under ``/static``, built from ``web/``)."""

from __future__ import annotations

from importlib import resources

from fastapi import APIRouter
from fastapi.responses import HTMLResponse

router = APIRouter(include_in_schema=False)


@router.get("/", response_class=HTMLResponse)
def index() -> HTMLResponse:
    """The page: search by file, result cards, 3D views, uploads with job progress."""
    page = resources.files("service") / "static" / "index.html"
    return HTMLResponse(page.read_text(encoding="utf-8"))
