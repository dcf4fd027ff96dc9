"""The FastAPI application, built around an injected backend, store and keeper."""

from __future__ import annotations

import secrets

from fastapi import FastAPI

from services.common.view_tokens import load_secret
from services.gateway import errors
from services.gateway.auth import ApiKeys
from services.gateway.backend import Backend
from services.gateway.frame_store import FrameStore
from services.gateway.frames import FrameRecorder
from services.gateway.keeper import RunKeeper
from services.gateway.limits import BodyLimit
from services.gateway.routers import console, docs, health, runs, scenarios, scenes, views
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore
from services.view3d.replay import ReplayBuilder


def view_secret(settings: GatewaySettings) -> bytes:
    """The secret shared with the viewer; a process's own when none is configured (its
    links then open nothing, as there is no viewer to check them)."""
    if settings.view_secret_file:
        return load_secret(settings.view_secret_file)
    return secrets.token_urlsafe(48).encode()


def create_app(
    settings: GatewaySettings,
    backend: Backend,
    store: RunStore,
    keeper: RunKeeper,
    api_keys: ApiKeys,
    frames: FrameStore | None = None,
    recorder: FrameRecorder | None = None,
    replays: ReplayBuilder | None = None,
) -> FastAPI:
    """The app; without `frames` (and a `recorder` filling it) runs have no replays."""
    app = FastAPI(
        title="rhtamp",
        version="0.1.0",
        description="Receding Horizon Task and Motion Planning: submit problems, follow runs.",
        # Served by routers/docs.py from local assets, not FastAPI's CDN pages.
        docs_url=None,
        redoc_url=None,
    )
    app.state.settings, app.state.backend, app.state.store = settings, backend, store
    app.state.keeper, app.state.api_keys = keeper, api_keys
    app.state.frames = frames or FrameStore(":memory:", settings.max_frames_per_run)
    app.state.recorder, app.state.replays = recorder, replays or ReplayBuilder()
    app.state.view_secret = view_secret(settings)
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)
    errors.install(app)
    app.include_router(runs.router)
    app.include_router(views.router)
    app.include_router(scenarios.router)
    app.include_router(scenes.router)
    app.include_router(health.router)
    docs.install(app)
    console.install(app)
    return app
