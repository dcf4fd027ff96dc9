"""The simulator on the bus: one PyBullet world per run, each announced by a hold
token `<ns>/hold/simulator/<instance>/<run_id>` while this process has it."""

from __future__ import annotations

import contextlib
import threading

import zenoh

from proto.keys import hold_key
from services.common.config import BusConfig
from services.common.runtime import default_instance, run_service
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


def main(config: BusConfig, instance: str | None = None, workers: int = WORKERS) -> None:
    inst = instance or default_instance("simulator")
    holds = HoldTokens(config.namespace, inst)
    sim = Simulator(on_hold=holds.hold, on_release=holds.release)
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
            "simulator", config, handlers, inst, workers, on_session=holds.bind  # type: ignore[arg-type]
        )
    finally:
        stop.set()
        sim.close()
