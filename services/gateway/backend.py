"""The gateway's link to the services: starting runs, recording their events, health."""

from __future__ import annotations

import logging
import queue
import threading
from typing import Protocol

import zenoh
from pydantic import ValidationError

from proto.keys import SERVICES, events_key
from proto.messages import RunAccepted, RunEvent, RunResult, StartRun
from services.common.bus import Client
from services.gateway.store import RunStore

log = logging.getLogger("rhtamp.gateway")


class Backend(Protocol):
    def start(self, req: StartRun, timeout_s: float) -> None: ...
    def alive(self) -> dict[str, list[str]]: ...


def record_event(store: RunStore, ev: RunEvent) -> None:
    """Store an event and move the run's status along."""
    store.add_event(ev)
    if ev.kind == "run_started":
        store.set_status(ev.run_id, "running")
    elif ev.kind == "run_finished":
        try:
            result = RunResult.model_validate(ev.data.get("result", {}))
        except ValidationError:
            result = RunResult(run_id=ev.run_id, status="failed", message=ev.message)
        store.set_status(ev.run_id, result.status, result)


class BusBackend:
    """Subscribes to every run's events; a writer thread stores them (Zenoh callbacks
    must not block), so records fill in even when nobody is streaming."""

    def __init__(self, session: zenoh.Session, namespace: str, store: RunStore) -> None:
        self._client = Client(session, namespace)
        self._store = store
        self._queue: queue.Queue[bytes | None] = queue.Queue()
        self._writer = threading.Thread(target=self._write, name="event-writer", daemon=True)
        self._writer.start()
        self._sub = session.declare_subscriber(
            events_key(namespace, "*"), lambda s: self._queue.put(s.payload.to_bytes())
        )

    def _write(self) -> None:
        while (raw := self._queue.get()) is not None:
            try:
                record_event(self._store, RunEvent.model_validate_json(raw))
            except ValidationError as exc:
                log.warning("dropped a malformed event: %s", exc.errors()[0]["msg"])

    def start(self, req: StartRun, timeout_s: float) -> None:
        self._client.call("executive", "start", req, RunAccepted, timeout_s=timeout_s)

    def alive(self) -> dict[str, list[str]]:
        found = self._client.alive()
        return {s: found.get(s, []) for s in SERVICES}

    def close(self) -> None:
        self._sub.undeclare()
        self._queue.put(None)
        self._writer.join(timeout=5)
