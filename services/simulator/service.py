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


class RunPresence:
    """What this process declares on the bus per run it holds: the hold token, and the
    publisher of the run's world frames (both made on the session once it is bound)."""

    def __init__(self, namespace: str, instance: str) -> None:
        self._ns, self._instance = namespace, instance
        self._session: zenoh.Session | None = None
        self._tokens: dict[str, zenoh.LivelinessToken] = {}
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._lock = threading.Lock()

    def bind(self, session: zenoh.Session) -> None:
        self._session = session

    def hold(self, run_id: str) -> None:
        if self._session is not None:
            key = hold_key(self._ns, "simulator", self._instance, run_id)
            token = self._session.liveliness().declare_token(key)
            with self._lock:
                self._tokens[run_id] = token

    def sink(self, run_id: str) -> FrameSink | None:
        """The frame sink of a run's world; a world made again (a retried create) gets
        the run's publisher back."""
        if self._session is None:
            return None
        with self._lock:
            publisher = self._publishers.get(run_id)
            if publisher is None:
                publisher = self._session.declare_publisher(world_key(self._ns, run_id))
                self._publishers[run_id] = publisher
        return _Publisher(publisher)

    def release(self, run_id: str) -> None:
        with self._lock:
            token = self._tokens.pop(run_id, None)
            publisher = self._publishers.pop(run_id, None)
        # At shutdown the session may be closed already; these went with it.
        with contextlib.suppress(Exception):
            if token is not None:
                token.undeclare()
        with contextlib.suppress(Exception):
            if publisher is not None:
                publisher.undeclare()


def main(config: BusConfig, instance: str | None = None, workers: int = WORKERS) -> None:
    inst = instance or default_instance("simulator")
    presence = RunPresence(config.namespace, inst)
    sim = Simulator(on_hold=presence.hold, on_release=presence.release, frame_sink=presence.sink)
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
        "scene": sim.scene,
    }
    try:
        run_service(
            "simulator", config, handlers, inst, workers, on_session=presence.bind  # type: ignore[arg-type]
        )
    finally:
        stop.set()
        sim.close()
