"""The gateway process: a Zenoh session, the run store, its keeper, and uvicorn."""

from __future__ import annotations

import logging

import uvicorn

from services.common.config import open_session
from services.gateway.app import create_app
from services.gateway.auth import ApiKeys
from services.gateway.backend import BusBackend
from services.gateway.frame_store import FrameStore
from services.gateway.frames import BusFrames, FrameRecorder
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore
from services.view3d.replay import ReplayBuilder

log = logging.getLogger("rhtamp.gateway")


def main(settings: GatewaySettings) -> None:
    # Refuse to start without keys: an API open to anyone is not a default.
    api_keys = ApiKeys.load(settings.api_keys, settings.api_keys_file)
    store = RunStore(settings.database)
    frames = FrameStore(settings.database, settings.max_frames_per_run)
    recorder = FrameRecorder(frames, lambda run_id: store.status(run_id) == "running")
    replays = ReplayBuilder()
    with open_session(settings.bus) as session:
        holder: dict[str, RunKeeper] = {}
        backend = BusBackend(session, settings.bus.namespace, lambda r: holder["k"].nudge(r))
        keeper = RunKeeper(store, backend, settings)
        holder["k"] = keeper
        bus_frames = BusFrames(session, settings.bus.namespace, recorder)
        keeper.start()
        try:
            app = create_app(settings, backend, store, keeper, api_keys, frames, recorder, replays)
            # uvicorn handles SIGTERM/SIGINT itself and returns from run().
            uvicorn.run(app, host=settings.host, port=settings.port, log_level="info")
        finally:
            keeper.close()
            bus_frames.close()
            backend.close()
            recorder.close()
            replays.close()
            frames.close()
            store.close()
