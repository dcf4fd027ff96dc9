"""A bench's live progress: a line per finished trial and a heartbeat when quiet; on a
terminal, a bar (rich) with the counts and the time left stays below the lines."""

from __future__ import annotations

import threading
import time
from typing import TYPE_CHECKING, TextIO

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn
from rich.progress import Progress as Bar
from rich.text import Text

if TYPE_CHECKING:
    from clients.bench.runner import TrialRecord


def _hms(seconds: float) -> str:
    s = max(0, int(round(seconds)))
    return f"{s // 3600:d}:{s % 3600 // 60:02d}:{s % 60:02d}"


class Progress:
    """Live progress on a stream: a line per finished trial, and a heartbeat when quiet."""

    def __init__(self, total: int, stream: TextIO, heartbeat_s: float = 60.0) -> None:
        self.total, self.stream = total, stream
        self.done = self.ok = 0
        self.running: dict[str, float] = {}
        self._t0 = time.monotonic()
        self._last = self._t0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._heartbeat_s = heartbeat_s
        self._thread = threading.Thread(target=self._beat, daemon=True, name="bench-progress")
        self._bar: Bar | None = None
        console = Console(file=stream)
        if console.is_terminal:
            self._bar = Bar(
                TextColumn("bench"), BarColumn(), MofNCompleteColumn(),
                TextColumn("{task.fields[failed]} failed"), TimeRemainingColumn(),
                console=console,
            )
            self._task = self._bar.add_task("trials", total=total, failed=0)
            self._bar.start()
        if heartbeat_s > 0:
            self._thread.start()

    def _say(self, text: str) -> None:
        if self._bar is not None:
            self._bar.console.print(Text(text))
            self._bar.update(self._task, completed=self.done, failed=self.done - self.ok)
        else:
            print(text, file=self.stream, flush=True)
        self._last = time.monotonic()

    def _eta(self) -> str:
        elapsed = time.monotonic() - self._t0
        if self.done == 0:
            return "?"
        return _hms(elapsed / self.done * (self.total - self.done))

    def started(self, label: str) -> None:
        with self._lock:
            self.running[label] = time.monotonic()

    def finished(self, label: str, record: TrialRecord) -> None:
        with self._lock:
            self.running.pop(label, None)
            self.done += 1
            self.ok += record.succeeded
            width = len(str(self.total))
            detail = "" if record.succeeded else f" - {record.message}"
            self._say(
                f"[{self.done:{width}d}/{self.total}] ok {self.ok} failed {self.done - self.ok}"
                f" | {label}: {record.status} in {record.total_s:.1f} s "
                f"(wall {record.bench_s:.1f} s){detail}"
                f" | elapsed {_hms(time.monotonic() - self._t0)} ETA {self._eta()}"
            )

    def _beat(self) -> None:
        while not self._stop.wait(5.0):
            with self._lock:
                if time.monotonic() - self._last < self._heartbeat_s or not self.running:
                    continue
                now = time.monotonic()
                longest = max(self.running.items(), key=lambda kv: now - kv[1])
                self._say(
                    f"[{self.done}/{self.total}] {len(self.running)} running; longest "
                    f"{longest[0]} for {now - longest[1]:.0f} s"
                    f" | elapsed {_hms(now - self._t0)} ETA {self._eta()}"
                )

    def close(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=6.0)
        if self._bar is not None:
            self._bar.stop()
