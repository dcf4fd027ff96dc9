"""A run's live progress for `rhtamp solve`, `submit --watch` and `watch`.

On a terminal, a panel redrawn in place (rich) shows the iteration, the horizon
window, the current action and the time split so far, with the progress lines
scrolling above it. Anywhere else (a pipe, a file, CI) the same progress lines are
printed plainly, one per event, and nothing is redrawn.
"""

from __future__ import annotations

import sys
from types import TracebackType
from typing import Any, TextIO

from rich.console import Console, Group
from rich.live import Live
from rich.table import Table
from rich.text import Text

from clients.progress import progress_line
from proto.runs import SPLIT_FIELDS, RunEvent

# The time split's parts (task planning, reasoning, motion planning, robot time) in
# the order drawn, with their short names (an 80-column line) and colours.
SPLIT = tuple(
    zip(
        SPLIT_FIELDS,
        ("task", "reasoning", "motion", "robot"),
        ("magenta", "cyan", "yellow", "green"),
        strict=True,
    )
)
BAR_WIDTH = 40


class RunView:
    """What the events of one run have told so far."""

    def __init__(self) -> None:
        self.title = ""
        self.iteration = 0
        self.window: list[str] = []
        self.verdict = ""
        self.action = ""
        self.replans = 0
        self.spent: dict[str, float] = {}
        self.status = "running"

    def update(self, ev: RunEvent) -> None:
        d: dict[str, Any] = ev.data
        self.iteration = max(self.iteration, ev.iteration)
        spent = d.get("spent")
        if isinstance(spent, dict):
            self.spent = {k: float(v) for k, v in spent.items() if isinstance(v, int | float)}
        if ev.kind == "run_started":
            self.title = ev.message
        elif ev.kind == "horizon_check":
            self.window = [str(a) for a in d.get("window", [])]
            self.verdict = ev.message.split(": ", 1)[-1]
        elif ev.kind == "motion_plan":
            self.action = f"planned {d.get('action', '')}"
        elif ev.kind == "execution":
            self.action = f"done {d.get('action', '')}"
        elif ev.kind == "replan":
            self.replans += 1
        elif ev.kind == "run_finished":
            result = ev.final_result()
            self.status = result.status
            self.spent = result.timing.split()

    def render(self) -> Table:
        grid = Table.grid(padding=(0, 1))
        grid.add_column(style="bold", justify="right")
        grid.add_column()
        grid.add_row("run", Text(f"{self.title}  [{self.status}]"))
        grid.add_row("iteration", Text(f"{self.iteration}  (replans {self.replans})"))
        grid.add_row("window", Text(" ".join(self.window) or "-"))
        grid.add_row("check", Text(self.verdict or "-"))
        grid.add_row("action", Text(self.action or "-"))
        grid.add_row("time", self._split())
        return grid

    def _split(self) -> Group:
        total = sum(self.spent.get(k, 0.0) for k, _, _ in SPLIT)
        bar, legend = Text(), Text()
        for key, name, colour in SPLIT:
            v = self.spent.get(key, 0.0)
            cells = round(BAR_WIDTH * v / total) if total > 0 else 0
            bar.append("█" * cells, style=colour)
            legend.append(f"{name} {v:.1f} s  ", style=colour)
        return Group(bar, legend)


class RunDisplay:
    """Shows a run's events on `out`: live on a terminal, plain lines otherwise."""

    def __init__(self, out: TextIO | None = None, quiet: bool = False) -> None:
        self.out = sys.stdout if out is None else out
        self.quiet = quiet
        self.view = RunView()
        self.console = Console(file=self.out)
        self._live: Live | None = None

    @property
    def live(self) -> bool:
        return self._live is not None

    def __enter__(self) -> RunDisplay:
        if not self.quiet and self.console.is_terminal:
            self._live = Live(self.view.render(), console=self.console, auto_refresh=False)
            self._live.start()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._live is not None:
            self._live.stop()
            self._live = None

    def say(self, text: str) -> None:
        if self.quiet:
            return
        if self._live is not None:
            self._live.console.print(Text(text))
        else:
            print(text, file=self.out, flush=True)

    def show(self, ev: RunEvent) -> None:
        self.view.update(ev)
        line = progress_line(ev)
        if line:
            self.say(line)
        if self._live is not None:
            self._live.update(self.view.render(), refresh=True)
