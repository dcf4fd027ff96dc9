"""The simulator on the bus: one PyBullet world per run, each announced by a hold
token `<ns>/hold/simulator/<instance>/<run_id>` while this process has it, and its
frames put on `<ns>/run/<run_id>/world` while anyone subscribes to them."""

from __future__ import annotations

import contextlib
import threading

import zenoh

from proto.keys import FRAME_TYPE, hold_key, world_key
from proto.messages import WorldFrame
from services.common.bus import encoding_for
from services.common.config import BusConfig
from services.common.runtime import default_instance, run_service
from services.simulator.frame_feed import FrameSink
from services.simulator.registry import RegistryLimits, Simulator

REAP_INTERVAL_S = 30.0
# A thread per world it may hold: calls on different worlds never queue behind each
# other, so a run's short observe never waits out another run's long execute
# (docs/decisions/0026-simulator-workers.md).
WORKERS = RegistryLimits().max_worlds


class HoldTokens:
    """Liveliness tokens of the runs this process holds (declared on a bus session)."""

    def __init__(self, namespace: str, instance: str) -> None:
        self._ns, self._instance = namespace, instance
        self._session: zenoh.Session | None = None
        self._tokens: dict[str, zenoh.LivelinessToken] = {}
        self._lock = threading.Lock()

    def bind(self, session: zenoh.Session) -> None:
        self._session = session

    def hold(self, run_id: str) -> None:
        if self._session is None:
            return
        token = self._session.liveliness().declare_token(
            hold_key(self._ns, "simulator", self._instance, run_id)
        )
        with self._lock:
            self._tokens[run_id] = token

    def release(self, run_id: str) -> None:
        with self._lock:
            token = self._tokens.pop(run_id, None)
        if token is not None:
            # At shutdown the session may be closed already; the token went with it.
            with contextlib.suppress(Exception):
                token.undeclare()


class _Publisher:
    """A run's frames on the bus, sent only while the key has a subscriber."""

    def __init__(self, publisher: zenoh.Publisher) -> None:
        self.publisher = publisher

    def wanted(self) -> bool:
        # zenoh 1.10 returns a MatchingStatus here, though its stubs say bool.
        status = self.publisher.matching_status
        return bool(getattr(status, "matching", status))

    def send(self, frame: WorldFrame) -> None:
        self.publisher.put(frame.model_dump_json(), encoding=encoding_for(FRAME_TYPE))


class FramePublishers:
    """A publisher of world frames per run this process holds (declared on a session)."""

    def __init__(self, namespace: str) -> None:
        self._ns = namespace
        self._session: zenoh.Session | None = None
        self._publishers: dict[str, _Publisher] = {}
        self._lock = threading.Lock()

    def bind(self, session: zenoh.Session) -> None:
        self._session = session

    def sink(self, run_id: str) -> FrameSink | None:
        if self._session is None:
            return None
        sink = _Publisher(self._session.declare_publisher(world_key(self._ns, run_id)))
        with self._lock:
            old = self._publishers.pop(run_id, None)
            self._publishers[run_id] = sink
        if old is not None:
            with contextlib.suppress(Exception):
                old.publisher.undeclare()
        return sink

    def release(self, run_id: str) -> None:
        with self._lock:
            sink = self._publishers.pop(run_id, None)
        if sink is not None:
            with contextlib.suppress(Exception):  # gone with a closed session
                sink.publisher.undeclare()


def main(config: BusConfig, instance: str | None = None, workers: int = WORKERS) -> None:
    inst = instance or default_instance("simulator")
    holds = HoldTokens(config.namespace, inst)
    frames = FramePublishers(config.namespace)

    def bind(session: zenoh.Session) -> None:
        holds.bind(session)
        frames.bind(session)

    def release(run_id: str) -> None:
        holds.release(run_id)
        frames.release(run_id)

    sim = Simulator(on_hold=holds.hold, on_release=release, frame_sink=frames.sink)
    stop = threading.Event()

    def reap() -> None:
        while not stop.wait(REAP_INTERVAL_S):
            sim.reap()

    reaper = threading.Thread(target=reap, name="world-reaper", daemon=True)
    reaper.start()
    handlers = {
        "create": sim.create,
        "execute": sim.execute,
        "observe": sim.observe,
        "destroy": sim.destroy,
    }
    try:
        run_service(
            "simulator", config, handlers, inst, workers, on_session=bind  # type: ignore[arg-type]
        )
    finally:
        stop.set()
        sim.close()
