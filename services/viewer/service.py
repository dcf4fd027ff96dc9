"""The viewer process: a viser server for browsers, a Zenoh session for the runs.

A browser opens `http://viewer:8080/?websocket=ws://viewer:8080/view/<token>` (the link
the gateway gives); the websocket's path carries the token, which viser does not pass to
its connect callback, so it is read off the connection (`_request_path`, viser pinned
in pyproject.toml). The scene of a run comes from the simulator holding it, its events
from the executive holding it (both found by their hold tokens), its frames from its
world key (docs/decisions/0034-viewer-console-replays.md).
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable

import zenoh

from proto.keys import hold_pattern, parse_hold_key, world_key
from proto.messages import RunRef, WorldScene
from proto.runs import RunHistory, RunHistoryRequest
from proto.scene import Scene
from services.common.bus import Client, ServiceError
from services.common.config import BusOpenError, open_session
from services.common.runtime import stop_signals
from services.common.view_tokens import load_secret
from services.viewer.settings import ViewerSettings
from services.viewer.watch import Watchers

log = logging.getLogger("rhtamp.viewer")


class BusRunSource:
    """A run's scene, events and frames over the bus (services.viewer.watch.RunSource)."""

    def __init__(self, session: zenoh.Session, namespace: str) -> None:
        self._session, self._ns = session, namespace
        self._client = Client(session, namespace)

    def _holder(self, service: str, run_id: str) -> str | None:
        replies = self._session.liveliness().get(
            hold_pattern(self._ns, service, "*", run_id), timeout=1.0
        )
        for reply in replies:
            if reply.ok is not None:
                return parse_hold_key(str(reply.ok.key_expr))[1]
        return None

    def scene(self, run_id: str) -> Scene | None:
        instance = self._holder("simulator", run_id)
        if instance is None:
            return None
        try:
            reply = self._client.call(
                "simulator", "scene", RunRef(run_id=run_id), WorldScene, instance=instance
            )
        except (ServiceError, TimeoutError):
            return None
        return reply.scene if reply.run_id == run_id else None

    def history(self, run_id: str, after: int) -> RunHistory | None:
        instance = self._holder("executive", run_id)
        if instance is None:
            return None
        req = RunHistoryRequest(run_id=run_id, after=after)
        try:
            reply = self._client.call(
                "executive", "history", req, RunHistory, instance=instance, timeout_s=3.0
            )
        except (ServiceError, TimeoutError):
            return None
        return reply if reply.run_id == run_id and reply.known else None

    def follow(self, run_id: str, on_frame: Callable[[bytes], None]) -> Callable[[], None]:
        sub = self._session.declare_subscriber(
            world_key(self._ns, run_id), lambda s: on_frame(s.payload.to_bytes())
        )
        return sub.undeclare


def _request_path(server: object, client_id: int) -> str:
    """The path the client's websocket asked for (viser keeps the connection privately)."""
    ws = server._websock_server  # type: ignore[attr-defined]
    connection = ws._live_connections.get(client_id)
    request = getattr(connection, "request", None)
    return str(getattr(request, "path", "") or "")


def main(settings: ViewerSettings) -> None:
    import viser

    if settings.view_secret_file is None:
        raise SystemExit("viewer: RHTAMP_VIEW_SECRET_FILE is not set (make secrets)")
    secret = load_secret(settings.view_secret_file)
    try:
        opened = open_session(settings.bus)
    except (BusOpenError, ValueError) as exc:
        log.error("viewer cannot join the bus: %s", exc)
        raise SystemExit(2) from None
    with stop_signals() as stop, opened as session:
        watchers = Watchers(BusRunSource(session, settings.bus.namespace), secret, settings.options)
        server = viser.ViserServer(host=settings.host, port=settings.port, verbose=False)
        server.gui.configure_theme(control_layout="collapsible", show_logo=False)
        joined: list[object] = []
        lock = threading.Lock()

        @server.on_client_connect
        def _connect(client: viser.ClientHandle) -> None:
            with lock:
                joined.append(client)

        @server.on_client_disconnect
        def _disconnect(client: viser.ClientHandle) -> None:
            watchers.leave(client.client_id)

        ns = settings.bus.namespace
        log.info("viewer serving on %s:%d (%s)", settings.host, settings.port, ns)
        period = 1.0 / settings.options.draw_hz
        try:
            while not stop.wait(period):
                with lock:
                    arrivals, joined[:] = list(joined), []
                for client in arrivals:
                    path = _request_path(server, client.client_id)  # type: ignore[attr-defined]
                    watchers.join(client, path)  # type: ignore[arg-type]
                watchers.pump()
        finally:
            server.stop()
