"""The viewer's core: which browser watches which run, and what each one is shown.

A browser joins with the token of its link; the run it sees is the one the token names.
Per run there is one `RunWatch`: the scene once it is known, the latest frame, the run's
events so far; each browser of the run has its own drawing (viser scenes are per client).
`Watchers.pump()` does all the work on one thread: it draws newly joined browsers, moves
every drawing to its run's latest frame, and writes the run's panel. The bus is reached
only through the `RunSource` given (services/viewer/service.py), so this is testable
without one.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from proto.messages import MAX_FRAME_BYTES, WorldFrame, read_frame
from proto.runs import RunEvent, RunHistory
from proto.scene import Scene
from services.common.view_tokens import ViewTokenError, verify
from services.view3d.drawing import SceneDrawing, Targets
from services.view3d.window import window_objects, window_targets

log = logging.getLogger("rhtamp.viewer")

VIEW_PATH = "/view/"
NOT_EXECUTING = "not executing here now (queued, or ended: its replay is on the console)"


class RunSource(Protocol):
    def scene(self, run_id: str) -> Scene | None:
        """The run's scene from the simulator holding it, None while none does."""

    def history(self, run_id: str, after: int) -> RunHistory | None:
        """The run's events after `after` from its executive, None while none holds it."""

    def follow(self, run_id: str, on_frame: Callable[[bytes], None]) -> Callable[[], None]:
        """Hear the run's world frames; returns the function that stops it."""


class Browser(Protocol):
    """What the core needs of a viser client handle."""

    client_id: int
    gui: Any
    scene: Any
    camera: Any


@dataclass(frozen=True)
class ViewerOptions:
    # Frames drawn per second of wall time at most: frames come at 10 per second of
    # robot time, which runs faster than the wall clock unless a run is paced.
    draw_hz: float = 20.0
    # How often a run's events are fetched from its executive.
    history_every_s: float = 1.0
    # Browsers per run, and in all: a viewer serves a cell's team, not the internet.
    max_per_run: int = 8
    max_browsers: int = 64


DEFAULT_VIEWER = ViewerOptions()


@dataclass
class _Seat:
    browser: Browser
    panel: Any
    drawing: SceneDrawing | None = None
    shown: str = ""


def _plain(text: str, limit: int = 200) -> str:
    """Text set inside the panel's code spans: no markup of its own."""
    return "".join(c for c in text[:limit] if c not in "`<>\\" and c.isprintable())


@dataclass
class RunWatch:
    run_id: str
    seats: dict[int, _Seat] = field(default_factory=dict)
    scene: Scene | None = None
    latest: bytes | None = None
    frame: WorldFrame | None = None
    after: int = 0
    last_history: float = 0.0
    status: str = NOT_EXECUTING
    lines: dict[str, str] = field(default_factory=dict)
    window: tuple[str, ...] = ()
    targets: Targets = field(default_factory=Targets)
    stop: Callable[[], None] | None = None


def token_of_path(path: str) -> str:
    """The token of a websocket path `/view/<token>` (query strings ignored)."""
    path = path.partition("?")[0]
    return path[len(VIEW_PATH):] if path.startswith(VIEW_PATH) else ""


class Watchers:
    def __init__(
        self, source: RunSource, secret: bytes, options: ViewerOptions = DEFAULT_VIEWER
    ) -> None:
        self.source, self.options = source, options
        self._secret = secret
        self._lock = threading.Lock()
        self._runs: dict[str, RunWatch] = {}
        self._of_browser: dict[int, str] = {}

    def runs(self) -> list[str]:
        with self._lock:
            return sorted(self._runs)

    def join(self, browser: Browser, path: str, now: float | None = None) -> str | None:
        """Seat a browser at the run its link names; None (and a notice shown) if not."""
        try:
            run_id = verify(self._secret, token_of_path(path), time.time() if now is None else now)
        except ViewTokenError as exc:
            browser.gui.add_markdown(f"**No view:** {exc}. Open the run from the console.")
            return None
        with self._lock:
            watch = self._runs.get(run_id)
            total = len(self._of_browser)
            full = total >= self.options.max_browsers or (
                watch is not None and len(watch.seats) >= self.options.max_per_run
            )
            if full:
                browser.gui.add_markdown("**No view:** this viewer has no room now; retry later.")
                return None
            if watch is None:
                watch = self._runs[run_id] = RunWatch(run_id)
            panel = browser.gui.add_markdown(f"**Run {run_id}**")
            watch.seats[browser.client_id] = _Seat(browser, panel)
            self._of_browser[browser.client_id] = run_id
            start = watch.stop is None
        if start:
            stop = self.source.follow(run_id, lambda payload: self._offer(run_id, payload))
            with self._lock:
                watch.stop = stop
                # Its browsers may have left while the subscription was being declared.
                orphaned = self._runs.get(run_id) is not watch
            if orphaned:
                stop()
        return run_id

    def leave(self, client_id: int) -> None:
        with self._lock:
            run_id = self._of_browser.pop(client_id, None)
            watch = self._runs.get(run_id) if run_id else None
            if watch is None:
                return
            watch.seats.pop(client_id, None)
            if watch.seats:
                return
            del self._runs[watch.run_id]
        if watch.stop is not None:
            watch.stop()

    def _offer(self, run_id: str, payload: bytes) -> None:
        # On Zenoh's thread: keep the newest payload only, parse nothing.
        if len(payload) > MAX_FRAME_BYTES:  # kept unparsed: only its size is checked here
            return
        with self._lock:
            watch = self._runs.get(run_id)
            if watch is not None:
                watch.latest = payload

    def pump(self, now: float | None = None) -> None:
        """One round: fetch what is due, draw what is new (on the viewer's own thread)."""
        now = time.monotonic() if now is None else now
        with self._lock:
            watches = list(self._runs.values())
        for watch in watches:
            try:
                self._pump_run(watch, now)
            except Exception:  # one run's trouble must not stop the others' views
                log.exception("view of run %s", watch.run_id)

    def _pump_run(self, watch: RunWatch, now: float) -> None:
        # The bus is asked at the history's pace, not the drawing's: a run that is not
        # executing (queued, or ended) must not slow the other runs' views.
        if now - watch.last_history >= self.options.history_every_s:
            watch.last_history = now
            if watch.scene is None:
                watch.scene = self.source.scene(watch.run_id)
            self._read_history(watch)
        with self._lock:
            payload, watch.latest = watch.latest, None
            seats = list(watch.seats.values())
        frame = read_frame(payload, watch.run_id) if payload is not None else None
        if frame is not None:
            watch.frame = frame
        elif payload is not None:
            log.warning("run %s: a payload on its world key that is not its frame", watch.run_id)
        content = self._panel(watch)
        for seat in seats:
            self._draw_seat(watch, seat, content, fresh=frame is not None)

    def _read_history(self, watch: RunWatch) -> None:
        history = self.source.history(watch.run_id, watch.after)
        if history is None:
            if watch.after == 0:
                watch.status = NOT_EXECUTING
            return
        for ev in history.events:
            watch.after = max(watch.after, ev.seq)
            self._note(watch, ev)
        if history.finished:
            watch.status = "ended: its replay is on the console"

    def _note(self, watch: RunWatch, ev: RunEvent) -> None:
        d = ev.data
        watch.lines["iteration"] = str(ev.iteration)
        if ev.kind == "run_started":
            watch.status = "running"
        elif ev.kind == "horizon_check" and isinstance(d.get("window"), list):
            names = [str(a) for a in d["window"]]
            watch.lines["window"] = ", ".join(names)
            if watch.scene is not None:
                watch.window = tuple(window_objects(names, watch.scene))
                watch.targets = window_targets(d, watch.scene)
        elif ev.kind == "execution":
            watch.lines["action"] = str(d.get("action", ""))
        elif ev.kind == "replan" and d.get("added"):
            watch.lines["learned"] = ", ".join(str(p) for p in d["added"])
        elif ev.kind in ("perturbation", "mismatch"):
            watch.lines[ev.kind] = ev.message[:200]
        elif ev.kind == "run_finished":
            watch.status = ev.message[:200]

    def _draw_seat(self, watch: RunWatch, seat: _Seat, content: str, fresh: bool) -> None:
        if watch.scene is not None and seat.drawing is None:
            seat.drawing = SceneDrawing(seat.browser, watch.scene)  # type: ignore[arg-type]
            camera = seat.browser.camera
            camera.position, camera.look_at = seat.drawing.camera, seat.drawing.look_at
            fresh = True
        if seat.drawing is not None:
            seat.drawing.mark_window(watch.window)
            seat.drawing.mark_targets(watch.targets)
            if fresh and watch.frame is not None:
                seat.drawing.apply(watch.frame)
        if content != seat.shown:
            seat.panel.content = seat.shown = content

    @staticmethod
    def _panel(watch: RunWatch) -> str:
        rows = [f"**Run {watch.run_id}**: {_plain(watch.status)}", ""]
        for name in ("iteration", "window", "action", "learned", "perturbation", "mismatch"):
            if name in watch.lines:
                rows.append(f"- {name}: `{_plain(watch.lines[name])}`")
        if watch.frame is not None:
            joints = " ".join(f"{v:.3f}" for v in watch.frame.q)
            rows.append(f"- joints: `{joints}`")
            rows.append(f"- robot time: `{watch.frame.sim_time_s:.1f} s`")
        return "\n".join(rows)
