"""GET /docs and /redoc, served with their scripts and styles from this deployment.

FastAPI's default pages load Swagger UI and ReDoc from a CDN, so a robot cell with no
internet sees blank pages. The assets come from the `fastapi-offline` wheel's static
folder instead, mounted under `STATIC_URL`.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.openapi.docs import (
    get_redoc_html,
    get_swagger_ui_html,
    get_swagger_ui_oauth2_redirect_html,
)
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

STATIC_URL = "/static/api-docs"
ASSETS = Path(str(files("fastapi_offline") / "static"))


def install(app: FastAPI, docs_url: str = "/docs", redoc_url: str = "/redoc") -> None:
    """Serve the two API pages on `app`, which must be built with docs_url=None and
    redoc_url=None (so FastAPI's CDN pages are not registered first)."""
    app.mount(STATIC_URL, StaticFiles(directory=ASSETS), name="api-docs-static")
    openapi_url = app.openapi_url or "/openapi.json"
    oauth2_url = app.swagger_ui_oauth2_redirect_url or f"{docs_url}/oauth2-redirect"

    def root(request: Request) -> str:
        return str(request.scope.get("root_path", ""))

    @app.get(docs_url, include_in_schema=False)
    def swagger_ui(request: Request) -> HTMLResponse:
        r = root(request)
        return get_swagger_ui_html(
            openapi_url=r + openapi_url,
            title=f"{app.title} - Swagger UI",
            oauth2_redirect_url=r + oauth2_url,
            swagger_js_url=f"{r}{STATIC_URL}/swagger-ui-bundle.js",
            swagger_css_url=f"{r}{STATIC_URL}/swagger-ui.css",
            swagger_favicon_url=f"{r}{STATIC_URL}/favicon.png",
        )

    @app.get(oauth2_url, include_in_schema=False)
    def swagger_ui_redirect() -> HTMLResponse:
        return get_swagger_ui_oauth2_redirect_html()

    @app.get(redoc_url, include_in_schema=False)
    def redoc(request: Request) -> HTMLResponse:
        r = root(request)
        return get_redoc_html(
            openapi_url=r + openapi_url,
            title=f"{app.title} - ReDoc",
            redoc_js_url=f"{r}{STATIC_URL}/redoc.standalone.js",
            redoc_favicon_url=f"{r}{STATIC_URL}/favicon.png",
            with_google_fonts=False,
        )
