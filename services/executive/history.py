"""Every run's events as this executive emitted them: the record clients trust.

The gateway stores what `history` answers, never what merely arrived on the events
key (anyone reaching the bus can put there), and fetches the gaps it finds, after its
own restart too. Finished runs are kept for `retention_s` (or the `max_runs` newest),
so a client that was down when a run ended still reads its real end.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from proto.runs import RunEvent, RunHistory, RunHistoryRequest


@dataclass
class _Log:
    events: list[RunEvent] = field(default_factory=list)
    finished_at: float | None = None


class RunHistoryLog:
    def __init__(self, retention_s: float = 3600.0, max_runs: int = 1000) -> None:
        self._retention_s = retention_s
        self._max_runs = max_runs
        self._logs: dict[str, _Log] = {}
        self._lock = threading.Lock()

    def open(self, run_id: str) -> None:
        with self._lock:
            self._expire(time.monotonic())
            self._logs.setdefault(run_id, _Log())

    def append(self, ev: RunEvent) -> None:
        with self._lock:
            log = self._logs.setdefault(ev.run_id, _Log())
            log.events.append(ev)

    def finish(self, run_id: str) -> None:
        with self._lock:
            log = self._logs.get(run_id)
            if log is not None and log.finished_at is None:
                log.finished_at = time.monotonic()

    def query(self, req: RunHistoryRequest) -> RunHistory:
        with self._lock:
            log = self._logs.get(req.run_id)
            if log is None:
                return RunHistory(run_id=req.run_id, known=False)
            # Events are appended with seq 1, 2, ... so `after` indexes the list.
            tail = log.events[req.after : req.after + req.limit]
            more = len(log.events) > req.after + req.limit
            finished = log.finished_at is not None and not more
        return RunHistory(
            run_id=req.run_id, known=True, events=tail, finished=finished, more=more
        )

    def _expire(self, now: float) -> None:
        done = sorted(
            (log.finished_at, run_id)
            for run_id, log in self._logs.items()
            if log.finished_at is not None
        )
        for i, (finished_at, run_id) in enumerate(done):
            if now - finished_at > self._retention_s or len(done) - i > self._max_runs:
                del self._logs[run_id]
