"""The gateway's link to the executives: start, cancel, a run's history, who is alive.

What arrives on a run's events key is only a nudge that the run has news: the events
themselves are fetched from the executive that holds the run (`history`), since anyone
who reaches the bus could put a forged event there (see services.gateway.keeper).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Protocol

import zenoh

from proto.keys import SERVICES, events_key, run_id_of_key
from proto.messages import Ack, RunRef
from proto.runs import RunAccepted, RunHistory, RunHistoryRequest, StartRun
from services.common.bus import Client

log = logging.getLogger("rhtamp.gateway")


class Backend(Protocol):
    def executives(self) -> list[str]: ...
    def start(self, req: StartRun, executive: str, timeout_s: float) -> RunAccepted: ...
    def cancel(self, run_id: str, executive: str, timeout_s: float) -> None: ...
    def history(
        self, run_id: str, executive: str, after: int, timeout_s: float
    ) -> RunHistory: ...
    def alive(self) -> dict[str, list[str]]: ...


class BusBackend:
    """Calls the executives over Zenoh; `on_news(run_id)` hears of new events."""

    def __init__(
        self, session: zenoh.Session, namespace: str, on_news: Callable[[str], None]
    ) -> None:
        self._session, self._ns = session, namespace
        self._client = Client(session, namespace)

        def nudge(sample: zenoh.Sample) -> None:
            # Only the key is read: the payload is not trusted, and parsing it here
            # would block Zenoh's thread.
            run_id = run_id_of_key(str(sample.key_expr), "events")
            if run_id is not None:
                on_news(run_id)

        self._sub = session.declare_subscriber(events_key(namespace, "*"), nudge)

    def executives(self) -> list[str]:
        return self._client.instances("executive")

    def start(self, req: StartRun, executive: str, timeout_s: float) -> RunAccepted:
        return self._client.call(
            "executive", "start", req, RunAccepted, timeout_s=timeout_s, instance=executive
        )

    def cancel(self, run_id: str, executive: str, timeout_s: float) -> None:
        self._client.call(
            "executive", "cancel", RunRef(run_id=run_id), Ack, timeout_s=timeout_s,
            instance=executive,
        )

    def history(self, run_id: str, executive: str, after: int, timeout_s: float) -> RunHistory:
        req = RunHistoryRequest(run_id=run_id, after=after)
        return self._client.call(
            "executive", "history", req, RunHistory, timeout_s=timeout_s, instance=executive
        )

    def alive(self) -> dict[str, list[str]]:
        found = self._client.alive()
        return {s: found.get(s, []) for s in SERVICES}

    def close(self) -> None:
        self._sub.undeclare()
