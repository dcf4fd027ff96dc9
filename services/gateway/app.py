"""The FastAPI application, built around an injected backend, store and keeper."""

from __future__ import annotations

from fastapi import FastAPI

from services.gateway import errors
from services.gateway.auth import ApiKeys
from services.gateway.backend import Backend
from services.gateway.keeper import RunKeeper
from services.gateway.limits import BodyLimit
from services.gateway.routers import docs, health, runs
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore


def create_app(
    settings: GatewaySettings,
    backend: Backend,
    store: RunStore,
    keeper: RunKeeper,
    api_keys: ApiKeys,
) -> FastAPI:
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
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)
    errors.install(app)
    app.include_router(runs.router)
    app.include_router(health.router)
    docs.install(app)
    return app
