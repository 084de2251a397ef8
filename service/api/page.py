"""The search page at ``/`` and the API docs at ``/docs`` (static files under ``/static``)."""

from __future__ import annotations

from importlib import resources

from fastapi import APIRouter
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import HTMLResponse

router = APIRouter(include_in_schema=False)


@router.get("/", response_class=HTMLResponse)
def index() -> HTMLResponse:
    """The page: search by file, result cards, 3D views, uploads with job progress."""
    page = resources.files("service") / "static" / "index.html"
    return HTMLResponse(page.read_text(encoding="utf-8"))


@router.get("/docs", include_in_schema=False)
def api_docs() -> HTMLResponse:
    """Swagger UI for the OpenAPI document, its script and styles served by this service."""
    return get_swagger_ui_html(
        openapi_url="/openapi.json",
        title="vhks — API",
        swagger_js_url="/static/swagger/swagger-ui-bundle.js",
        swagger_css_url="/static/swagger/swagger-ui.css",
        swagger_favicon_url="/static/swagger/favicon-32x32.png",
    )
