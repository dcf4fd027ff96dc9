"""The gateway's keeper: queued runs started, events fetched, no run left stuck.

One thread, one tick a second (sooner when nudged):
- **sync**: a running run's new events are fetched from its executive's history and
  stored in order; the run's final state is the one its executive recorded, never
  what a bus message claimed. A nudge (a put on the run's events key) only makes the
  fetch come sooner, and every running run is fetched every `full_sync_s` anyway, so
  events missed while the gateway was down are fetched after its restart.
- **lost runs**: a run whose executive is gone for `lost_after_s`, or that its
  executive no longer knows (it restarted), is failed with that reason; so is a run
  past its deadline (its time limit plus slack), after a cancel to its executive.
- **dispatch**: queued runs start oldest first on the least loaded live executive;
  an executive at its limit says busy, and the run waits for the next tick.
See docs/decisions/0002-run-integrity.md.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable

from proto.runs import RunResult, StartRun
from services.common.bus import ServiceError
from services.common.scenarios import ScenarioError, scene_for
from services.gateway.backend import Backend
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore

log = logging.getLogger("rhtamp.gateway")


class RunKeeper:
    def __init__(
        self,
        store: RunStore,
        backend: Backend,
        settings: GatewaySettings,
        clock: Callable[[], float] = time.time,
        full_sync_s: float = 5.0,
        lost_after_s: float = 3.0,
    ) -> None:
        self._store, self._backend, self._settings = store, backend, settings
        self._clock = clock
        self._full_sync_s, self._lost_after_s = full_sync_s, lost_after_s
        self._news: set[str] = set()
        self._news_lock = threading.Lock()
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._missing_since: dict[str, float] = {}
        self._last_full = -1e9
        self._thread: threading.Thread | None = None

    # ------------------------------------------------------------ control

    def nudge(self, run_id: str) -> None:
        """Called from Zenoh's thread: record and wake, nothing more."""
        with self._news_lock:
            if len(self._news) < 10_000:  # a flood of forged keys cannot grow it
                self._news.add(run_id)
        self._wake.set()

    def wake(self) -> None:
        self._wake.set()

    def start(self) -> None:
        self._thread = threading.Thread(target=self._loop, name="run-keeper", daemon=True)
        self._thread.start()

    def close(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=10)

    def _loop(self) -> None:
        while not self._stop.is_set():
            try:
                self.tick()
            except Exception:  # the keeper must outlive any one bad tick
                log.exception("keeper tick failed")
            self._wake.wait(self._settings.keeper_interval_s)
            self._wake.clear()

    # ------------------------------------------------------------ one tick

    def tick(self) -> None:
        with self._news_lock:
            news, self._news = self._news, set()
        now = self._clock()
        full = now - self._last_full >= self._full_sync_s
        if full:
            self._last_full = now
        running = self._store.running()
        live = set(self._backend.executives()) if running or self._store.queued() else set()
        for run_id, executive, started_at in running:
            self._keep(run_id, executive, started_at, live, now, full or run_id in news)
        self._dispatch(live, now)

    def _keep(
        self,
        run_id: str,
        executive: str | None,
        started_at: float | None,
        live: set[str],
        now: float,
        fetch: bool,
    ) -> None:
        if executive is None:
            self._fail(run_id, "no executive recorded for a running run")
            return
        if executive not in live:
            since = self._missing_since.setdefault(run_id, now)
            if now - since >= self._lost_after_s:
                self._fail(run_id, f"executive {executive} is gone; the run was lost with it")
            return
        self._missing_since.pop(run_id, None)
        late = self._deadline_passed(run_id, started_at, now)
        if fetch or late:
            self.sync(run_id, executive)
        if late and self._store.status(run_id) == "running":
            try:
                self._backend.cancel(run_id, executive, self._settings.call_timeout_s)
            except ServiceError as exc:
                log.info("run %s: cancel at its deadline: %s", run_id, exc.message)
            self._fail(run_id, "the run passed its deadline (its wall time limit plus slack)")

    def _deadline_passed(self, run_id: str, started_at: float | None, now: float) -> bool:
        request = self._store.request_of(run_id)
        limit = request.wall_limit_s() if request is not None else 0.0
        start = started_at if started_at is not None else now
        return now > start + limit + self._settings.deadline_slack_s

    def sync(self, run_id: str, executive: str) -> None:
        """Fetch and store what the executive recorded after the last stored event."""
        for _ in range(100):  # at most 100 pages of events per sync
            after = self._store.last_seq(run_id)
            try:
                history = self._backend.history(
                    run_id, executive, after, self._settings.call_timeout_s
                )
            except ServiceError as exc:
                log.info("run %s: history from %s: %s", run_id, executive, exc.message)
                return
            if not history.known:
                self._fail(
                    run_id,
                    f"executive {executive} has no record of the run (it restarted); "
                    "the run was lost",
                )
                return
            self._store.append_events(run_id, history.events)
            for ev in history.events:
                if ev.kind == "run_finished" and self._store.last_seq(run_id) >= ev.seq:
                    result = ev.final_result()
                    self._store.finish(run_id, result.model_copy(update={"run_id": run_id}))
            if not history.more or not history.events:
                return

    def _fail(self, run_id: str, message: str) -> None:
        self._missing_since.pop(run_id, None)
        if self._store.finish(run_id, RunResult(run_id=run_id, status="failed", message=message)):
            log.warning("run %s failed: %s", run_id, message)

    # ------------------------------------------------------------ dispatch

    def _dispatch(self, live: set[str], now: float) -> None:
        queued = self._store.queued()
        if not queued:
            return
        load = {e: 0 for e in live}
        for _run_id, executive, _t in self._store.running():
            if executive in load:
                load[executive] += 1
        for run_id in queued:
            rec = self._store.get(run_id)
            if rec is None:
                continue
            if now - rec.created_at > self._settings.queue_timeout_s:
                self._fail(run_id, "no executive had room for the run within the queue timeout")
                continue
            try:
                scene = scene_for(rec.request)
            except ScenarioError as exc:
                self._fail(run_id, f"not started: {exc}")
                continue
            start = StartRun(run_id=run_id, request=rec.request, scene=scene)
            placed = False
            for executive in sorted(load, key=lambda e: (load[e], e)):
                if self._try_start(start, executive):
                    load[executive] += 1
                    placed = True
                    break
                if self._store.status(run_id) != "queued":
                    placed = True  # refused for good, and failed
                    break
            if not placed:
                return  # every executive is busy: the rest keep their places

    def _try_start(self, start: StartRun, executive: str) -> bool:
        run_id = start.run_id
        try:
            accepted = self._backend.start(start, executive, self._settings.call_timeout_s)
        except ServiceError as exc:
            if exc.code == "invalid_request" and "already known" in exc.message:
                return self._store.set_running(run_id, executive, self._clock())  # an earlier start
            if exc.code == "invalid_request":
                self._fail(run_id, f"not started: {exc.message}")
                return False
            if exc.code in ("timeout", "unavailable") and "busy" not in exc.message:
                # The start may have reached the executive: ask before trying elsewhere.
                try:
                    h = self._backend.history(run_id, executive, 0, self._settings.call_timeout_s)
                except ServiceError:
                    return False
                return h.known and self._store.set_running(run_id, executive, self._clock())
            return False
        # A run this gateway still shows running there, which the executive no longer
        # holds, has ended: its end is stored first, so the record never shows more
        # runs on an executive than it holds.
        for other, executive_of, _t in self._store.running():
            if executive_of == accepted.executive and other not in accepted.holding:
                self.sync(other, accepted.executive)
        return self._store.set_running(run_id, accepted.executive, self._clock())
