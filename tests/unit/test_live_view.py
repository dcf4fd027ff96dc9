"""The live progress of a run: redrawn in place on a terminal, plain lines elsewhere."""

from __future__ import annotations

import io
import re

from clients.live_view import RunDisplay, RunView
from proto.runs import RunEvent, RunResult, Timing

SPENT = {"task_planning_s": 0.5, "reasoning_s": 1.5, "motion_planning_s": 1.0, "execution_s": 6.0}


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _events() -> list[RunEvent]:
    def ev(seq: int, kind: str, message: str, it: int = 0, **data: object) -> RunEvent:
        return RunEvent.model_validate(
            {"run_id": "r1", "seq": seq, "kind": kind, "iteration": it, "message": message,
             "data": data}
        )

    result = RunResult(
        run_id="r1", status="succeeded", message="goal reached",
        actions=["pick(object_1, table)"],
        timing=Timing(task_planning_s=0.5, reasoning_s=2.0, motion_planning_s=1.0,
                      execution_s=9.0),
    )
    return [
        ev(1, "run_started", "clutter_table/15/problem_0: RH-TAMP h=4"),
        ev(2, "horizon_check", "actions 1..2: feasible", 1,
           window=["pick(object_1, table)", "place(object_1, table)"], start=0, spent=SPENT),
        ev(3, "execution", "pick(object_1, table) done in 6.00 s (robot time)", 1,
           action="pick(object_1, table)", spent=SPENT),
        ev(4, "run_finished", "succeeded: goal reached", 2, result=result.model_dump()),
    ]


def test_the_view_holds_the_window_the_action_and_the_split() -> None:
    view = RunView()
    evs = _events()
    for e in evs[:3]:
        view.update(e)
    assert view.window == ["pick(object_1, table)", "place(object_1, table)"]
    assert view.verdict == "feasible" and view.iteration == 1
    assert view.action == "done pick(object_1, table)"
    assert view.spent == SPENT
    view.update(evs[3])
    assert view.status == "succeeded" and view.spent["reasoning_s"] == 2.0


def test_off_a_terminal_the_progress_is_plain_lines() -> None:
    out = io.StringIO()
    with RunDisplay(out) as display:
        assert not display.live
        for e in _events():
            display.show(e)
    text = out.getvalue()
    assert "\x1b[" not in text  # no escape codes in a pipe or a log file
    lines = text.splitlines()
    assert lines[0] == "[  0] run_started: clutter_table/15/problem_0: RH-TAMP h=4"
    assert lines[1].startswith("[  1] horizon @1: pick(object_1, table) place(object_1, table)")
    assert lines[-1] == "[  2] run_finished: succeeded: goal reached"


def test_on_a_terminal_the_panel_shows_the_split_live() -> None:
    out = Terminal()
    with RunDisplay(out) as display:
        assert display.live
        for e in _events()[:3]:
            display.show(e)
    text = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", out.getvalue())
    assert "\x1b[" in out.getvalue()
    assert "reasoning 1.5 s" in text and "robot 6.0 s" in text
    assert "window pick(object_1, table) place(object_1, table)" in re.sub(r" +", " ", text)
    assert "[  1] execution: pick(object_1, table) done in 6.00 s" in text


def test_quiet_shows_nothing() -> None:
    out = Terminal()
    with RunDisplay(out, quiet=True) as display:
        for e in _events():
            display.show(e)
    assert out.getvalue() == ""
