"""A bench's progress: plain lines in a log, a bar below the lines on a terminal."""

from __future__ import annotations

import io
import re

from clients.bench.grid import Trial
from clients.bench.progress import Progress
from clients.bench.runner import record_for
from proto.runs import RunResult

TRIAL = Trial("clutter_table/15/problem_0", "clutter_table", 15, True, "panda", "h=4", 0, 0)


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _finish(progress: Progress, status: str) -> None:
    result = RunResult(run_id="r", status=status, message="goal reached")  # type: ignore[arg-type]
    progress.started("a")
    progress.finished("a", record_for(TRIAL, result, 0.0, 1.0, 1.0))


def test_a_log_gets_one_plain_line_per_trial() -> None:
    out = io.StringIO()
    p = Progress(2, out, heartbeat_s=0)
    _finish(p, "succeeded")
    _finish(p, "failed")
    p.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and "\x1b[" not in out.getvalue()
    assert lines[0].startswith("[1/2] ok 1 failed 0 | a: succeeded")
    assert lines[1].startswith("[2/2] ok 1 failed 1 | a: failed")


def test_a_terminal_gets_the_lines_and_a_bar_with_the_counts() -> None:
    out = Terminal()
    p = Progress(2, out, heartbeat_s=0)
    _finish(p, "succeeded")
    _finish(p, "failed")
    p.close()
    text = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", out.getvalue())
    assert "\x1b[" in out.getvalue()
    assert "[2/2] ok 1 failed 1 | a: failed" in text
    assert re.search(r"bench .*2/2 1 failed", text.splitlines()[-1] or text.splitlines()[-2])
