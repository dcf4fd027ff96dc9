"""One line of progress per event worth showing, for `rhtamp solve`, `submit` and `watch`."""

from __future__ import annotations

from proto.runs import RunEvent

SHOWN = (
    "execution",
    "replan",
    "mismatch",
    "perturbation",
    "service_unavailable",
    "task_plan",
    "run_started",
    "run_finished",
)


def progress_line(ev: RunEvent) -> str | None:
    d = ev.data
    if ev.kind == "horizon_check":
        window = " ".join(d.get("window", []))
        verdict = ev.message.split(": ", 1)[-1]
        ahead = " (worked out ahead)" if d.get("ahead") else ""
        at = d.get("start", 0) + 1
        return f"[{ev.iteration:3d}] horizon @{at}: {window}  -> {verdict}{ahead}"
    if ev.kind == "motion_plan" and d.get("failure"):
        return f"[{ev.iteration:3d}] motion plan failed: {d['failure'].get('message', '')}"
    if ev.kind in SHOWN:
        return f"[{ev.iteration:3d}] {ev.kind}: {ev.message}"
    return None
