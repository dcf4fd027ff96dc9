"""`rhtamp solve` end to end: every service its own process, a real Clutter Table
problem solved with Fast Downward, Pinocchio/coal, OMPL and PyBullet."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest


def _solve(*args: str) -> tuple[int, dict[str, object]]:
    proc = subprocess.run(
        [sys.executable, "-m", "clients.cli", "solve", *args, "--json"],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.stdout.strip(), f"no output; stderr:\n{proc.stderr[-3000:]}"
    return proc.returncode, json.loads(proc.stdout.strip().splitlines()[-1])


def test_solve_clutter_15_horizon_4_json() -> None:
    code, out = _solve("scenarios/clutter_table/15/problem_0.yaml", "--horizon", "4")
    assert code == 0 and out["status"] == "succeeded", out
    actions = out["actions"]
    assert isinstance(actions, list) and actions[-1] == "pick(object_0, table)"
    # Obstructors were moved first: every pick but the last is followed by its place.
    for pick, place in zip(actions[:-1:2], actions[1:-1:2], strict=True):
        assert pick.startswith("pick(") and place == pick.replace("pick(", "place(", 1)
    assert isinstance(out["replans"], int) and out["replans"] >= 1
    timing = out["timing"]
    assert isinstance(timing, dict)
    for key in ("task_planning_s", "reasoning_s", "motion_planning_s", "execution_s", "wall_s"):
        assert timing[key] > 0, key
    pids = out["service_pids"]
    assert isinstance(pids, dict)
    assert set(pids) == {"task_planner", "reasoner", "motion_planner", "simulator", "executive"}
    assert len(set(pids.values())) == 5 and os.getpid() not in pids.values()


@pytest.mark.parametrize("mode", [["--horizon", "inf"], ["--baseline"]])
def test_solve_other_modes(mode: list[str]) -> None:
    code, out = _solve("clutter_table/15/problem_1", *mode, "--seed", "3")
    assert code == 0 and out["status"] == "succeeded", out
    assert out["actions"][-1] == "pick(object_0, table)"  # type: ignore[index]


def test_solve_bad_scenario_is_a_clear_error() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "clients.cli", "solve", "clutter_table/15/nope"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert proc.returncode == 2
    assert "scenario" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("ahead", [[], ["--speculate"]], ids=["in_turn", "work_ahead"])
def test_realtime_takes_the_same_decisions_and_the_robots_time(ahead: list[str]) -> None:
    """`--realtime` paces execution only: the same seeded run (with or without the next
    window worked out while the robot moves) takes the same actions, its wall time
    covers its robot time, and both record the robot's idle time."""
    runs = {}
    for pace in ([], ["--realtime"]):
        code, out = _solve(
            "clutter_table/15/problem_1", "--horizon", "2", "--seed", "3", *ahead, *pace
        )
        assert code == 0 and out["status"] == "succeeded", out
        runs[bool(pace)] = out
    assert runs[True]["actions"] == runs[False]["actions"]
    for key in ("ahead_taken", "ahead_dropped"):
        assert runs[True][key] == runs[False][key]
    assert (runs[True]["ahead_taken"] > 0) == bool(ahead)
    paced = runs[True]["timing"]
    assert isinstance(paced, dict)
    assert paced["wall_s"] >= paced["execution_s"] + paced["robot_idle_s"]
    for out in runs.values():
        timing = out["timing"]
        assert isinstance(timing, dict) and 0 < timing["robot_idle_s"] < timing["wall_s"]
