"""What route handlers get injected with."""

from __future__ import annotations

from fastapi import Request

from services.gateway.backend import Backend
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore


def get_store(request: Request) -> RunStore:
    store: RunStore = request.app.state.store
    return store


def get_backend(request: Request) -> Backend:
    backend: Backend = request.app.state.backend
    return backend


def get_keeper(request: Request) -> RunKeeper:
    keeper: RunKeeper = request.app.state.keeper
    return keeper


def get_settings(request: Request) -> GatewaySettings:
    settings: GatewaySettings = request.app.state.settings
    return settings
