"""GET /: the web console, plain HTML, CSS and JavaScript from services/gateway/console/
(no build step: the machines have no npm). The page holds the API key in the browser
tab only (sessionStorage) and calls the same REST API as every other client.

Its Content-Security-Policy lets it load scripts and styles from this gateway only and
frame nothing but the viewer, so a run's data can never pull in code from elsewhere.
"""

from __future__ import annotations

from pathlib import Path
from urllib.parse import urlsplit

from fastapi import FastAPI, Request
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

CONSOLE_DIR = Path(__file__).resolve().parents[1] / "console"
STATIC_URL = "/console"


def _origin(url: str) -> str:
    parts = urlsplit(url)
    return f"{parts.scheme}://{parts.netloc}" if parts.scheme and parts.netloc else ""


def security_policy(viewer_url: str) -> str:
    viewer = _origin(viewer_url)
    return "; ".join(
        [
            "default-src 'self'",
            f"frame-src {viewer}" if viewer else "frame-src 'none'",
            "img-src 'self' data:",
            "object-src 'none'",
            "base-uri 'none'",
            "frame-ancestors 'none'",
        ]
    )


def install(app: FastAPI) -> None:
    app.mount(STATIC_URL, StaticFiles(directory=CONSOLE_DIR), name="console-static")
    page = (CONSOLE_DIR / "index.html").read_text()

    @app.get("/", include_in_schema=False)
    def console(request: Request) -> HTMLResponse:
        settings = request.app.state.settings
        viewer = _origin(settings.viewer_url)
        return HTMLResponse(
            page.replace("{{VIEWER_ORIGIN}}", viewer),
            headers={"Content-Security-Policy": security_policy(settings.viewer_url)},
        )
