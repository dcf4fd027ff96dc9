"""What route handlers get injected with."""

from __future__ import annotations

from fastapi import Request

from services.gateway.backend import Backend
from services.gateway.frame_store import FrameStore
from services.gateway.frames import FrameRecorder
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore
from services.view3d.replay import ReplayBuilder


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


def get_frames(request: Request) -> FrameStore:
    frames: FrameStore = request.app.state.frames
    return frames


def get_recorder(request: Request) -> FrameRecorder | None:
    recorder: FrameRecorder | None = request.app.state.recorder
    return recorder


def get_view_secret(request: Request) -> bytes:
    secret: bytes = request.app.state.view_secret
    return secret


def get_replays(request: Request) -> ReplayBuilder:
    replays: ReplayBuilder = request.app.state.replays
    return replays
