"""The OpenAPI document: operation ids named after the routes, the API key as a security scheme."""

from __future__ import annotations

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from fastapi.routing import APIRoute

KEY_HEADERS = {"authorization", "x-api-key"}
"""Header parameters of the key dependency; the document states them as security instead."""
SECURITY_SCHEMES = {
    "bearer": {"type": "http", "scheme": "bearer", "description": "VHKS_API_KEY"},
    "apiKey": {"type": "apiKey", "in": "header", "name": "X-API-Key"},
}


def operation_id(route: APIRoute) -> str:
    """A route's operation id: its function's name (``search``, ``upload_shape``, ...)."""
    return route.name


def install_openapi(app: FastAPI) -> None:
    """Build the document once: security schemes, and each guarded operation says so."""

    def openapi() -> dict:
        if app.openapi_schema is not None:
            return app.openapi_schema
        document = get_openapi(
            title=app.title,
            version=app.version,
            summary=app.summary,
            description=app.description,
            routes=app.routes,
        )
        components = document.setdefault("components", {})
        components["securitySchemes"] = SECURITY_SCHEMES
        _errors_are_envelopes(document)
        for name, schema in components.get("schemas", {}).items():
            if name.startswith("Body_"):
                schema.setdefault("description", "multipart form of " + name[len("Body_") :])
        for methods in document.get("paths", {}).values():
            for operation in methods.values():
                _state_security(operation)
                if operation.get("operationId") == "search":  # by file only: worker compute
                    operation["security"] = [{}, {"bearer": []}, {"apiKey": []}]
        app.openapi_schema = document
        return document

    app.openapi = openapi


def _state_security(operation: dict) -> None:
    parameters = operation.get("parameters", [])
    guarded = [
        p for p in parameters if p.get("in") == "header" and p["name"].lower() in KEY_HEADERS
    ]
    if guarded:
        operation["parameters"] = [p for p in parameters if p not in guarded]
        operation["security"] = [{"bearer": []}, {"apiKey": []}]
        operation.setdefault("responses", {}).setdefault(
            "401",
            {
                "description": "the API key is missing or wrong",
                "content": {
                    "application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}
                },
            },
        )


def _errors_are_envelopes(document: dict) -> None:
    """Every 422 of this service is the error envelope, not the framework's own schema."""
    envelope = "#/components/schemas/ErrorBody"
    for methods in document.get("paths", {}).values():
        for operation in methods.values():
            reply = operation.get("responses", {}).get("422")
            if reply is not None:
                reply["description"] = "a field is missing, of the wrong type or out of range"
                reply["content"] = {"application/json": {"schema": {"$ref": envelope}}}
    schemas = document.get("components", {}).get("schemas", {})
    for name in ("HTTPValidationError", "ValidationError"):
        schemas.pop(name, None)
