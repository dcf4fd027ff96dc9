"""Start a run on an executive and follow it to its end: one client for `rhtamp solve`
and `rhtamp bench`.

Like the gateway (docs/decisions/0002-run-integrity.md), a run is followed through
its executive's own history: a put on the run's events key only wakes the follower
sooner, so a forged event on an open bus is never taken for the run's, and nothing
is missed if a put is lost.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable

import zenoh

from proto.keys import events_key
from proto.messages import Ack, RunRef
from proto.runs import RunAccepted, RunEvent, RunHistory, RunHistoryRequest, RunResult, StartRun
from services.common.bus import Client, ServiceError

# How often a follower asks for news without a nudge, and its patience per call.
POLL_S = 1.0
CALL_TIMEOUT_S = 5.0
# A run's final event may come this long after its time limit (world setup, the last
# action's execution, the reply).
FINAL_EVENT_SLACK_S = 120.0


class RunClient:
    def __init__(self, session: zenoh.Session, namespace: str) -> None:
        self.client = Client(session, namespace)
        self._news: dict[str, threading.Event] = {}
        self._lock = threading.Lock()

        def nudge(sample: zenoh.Sample) -> None:
            run_id = str(sample.key_expr).split("/")[-2]
            with self._lock:
                ev = self._news.get(run_id)
            if ev is not None:
                ev.set()

        self._sub = session.declare_subscriber(events_key(namespace, "*"), nudge)

    def close(self) -> None:
        self._sub.undeclare()

    def start(self, start: StartRun, patience_s: float = 60.0) -> str:
        """Start the run; the executive instance that holds it. An executive at its
        limit says busy: another one, or the same one later, is tried until
        `patience_s` has passed."""
        with self._lock:
            self._news.setdefault(start.run_id, threading.Event())
        deadline = time.monotonic() + patience_s
        while True:
            try:
                return self.client.call("executive", "start", start, RunAccepted).executive
            except ServiceError as exc:
                if exc.code != "unavailable" or time.monotonic() > deadline:
                    self._forget(start.run_id)
                    raise
                time.sleep(0.5)

    def follow(
        self,
        run_id: str,
        executive: str,
        patience_s: float,
        on_event: Callable[[RunEvent], None] | None = None,
        check: Callable[[], None] | None = None,
    ) -> RunResult:
        """Every event of the run in order (to `on_event`) up to its end; its result.
        A run whose executive is gone, forgets it, or that outlives `patience_s` is
        failed here with the reason (the last one cancelled first). `check` is called
        about every second and may raise to stop following."""
        with self._lock:
            news = self._news.setdefault(run_id, threading.Event())
        deadline = time.monotonic() + patience_s
        after = 0
        try:
            while True:
                news.clear()
                try:
                    history = self._history(run_id, executive, after)
                except ServiceError as exc:
                    if executive not in self.client.instances("executive"):
                        return self._failed(run_id, f"executive {executive} is gone")
                    history = RunHistory(run_id=run_id, known=True)
                    if exc.code not in ("unavailable", "timeout"):
                        raise
                if not history.known:
                    return self._failed(run_id, f"executive {executive} has no record of it")
                for ev in history.events:
                    if ev.seq != after + 1:
                        continue  # never skip ahead: the next page starts at `after`
                    after = ev.seq
                    if on_event is not None:
                        on_event(ev)
                    if ev.kind == "run_finished":
                        return ev.final_result()
                if history.more:
                    continue
                if check is not None:
                    check()
                if time.monotonic() > deadline:
                    self.cancel(run_id, executive)
                    return self._failed(
                        run_id, f"no run_finished event within {patience_s:.0f} s (cancelled)"
                    )
                news.wait(POLL_S)
        finally:
            self._forget(run_id)

    def cancel(self, run_id: str, executive: str) -> None:
        # Ended meanwhile, or its executive is gone: nothing is left to cancel.
        with contextlib.suppress(ServiceError):
            self.client.call(
                "executive", "cancel", RunRef(run_id=run_id), Ack,
                timeout_s=CALL_TIMEOUT_S, instance=executive,
            )

    def _history(self, run_id: str, executive: str, after: int) -> RunHistory:
        return self.client.call(
            "executive", "history", RunHistoryRequest(run_id=run_id, after=after), RunHistory,
            timeout_s=CALL_TIMEOUT_S, instance=executive,
        )

    def _failed(self, run_id: str, message: str) -> RunResult:
        return RunResult(run_id=run_id, status="failed", message=message)

    def _forget(self, run_id: str) -> None:
        with self._lock:
            self._news.pop(run_id, None)
