"""A changing world, end to end through `rhtamp solve`: perturbations detected and
re-planned, noise tolerated, failed grasps retried, seeded runs repeated, and the
Non-Monotonic problem solved with the reds out of the blues' way and at their goals after them."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any


def _solve(tmp_path: Path, *args: str) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    events = tmp_path / f"events-{len(list(tmp_path.iterdir()))}.jsonl"
    proc = subprocess.run(
        [sys.executable, "-m", "clients.cli", "solve", *args, "--json", "--events", str(events)],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.stdout.strip(), proc.stderr[-3000:]
    out: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    evs = [json.loads(line) for line in events.read_text().splitlines()]
    return out, evs


def _kinds(evs: list[dict[str, Any]]) -> list[str]:
    return [e["kind"] for e in evs]


def test_moved_object_is_detected_and_replanned(tmp_path: Path) -> None:
    out, evs = _solve(tmp_path, "clutter_table/15/problem_0", "--move-prob", "0.3", "--seed", "2")
    assert out["status"] == "succeeded", out["message"]
    assert out["perturbations"] >= 1
    kinds = _kinds(evs)
    first = kinds.index("perturbation")
    moved = evs[first]["message"].split()[0]
    assert kinds[first + 1] == "mismatch" and moved in evs[first + 1]["message"]
    assert kinds[first + 2] == "replan" and evs[first + 2]["data"]["reason"] == "mismatch"
    assert "task_plan" in kinds[first + 3 :]  # planned again from what was seen
    assert out["mismatches"] == kinds.count("mismatch") >= 1


def test_noise_under_the_tolerance_does_not_trip(tmp_path: Path) -> None:
    out, evs = _solve(tmp_path, "clutter_table/15/problem_2", "--perception-noise", "0.003")
    assert out["status"] == "succeeded", out["message"]
    assert "mismatch" not in _kinds(evs)


def test_failed_grasp_is_retried_until_it_holds(tmp_path: Path) -> None:
    out, evs = _solve(
        tmp_path, "clutter_table/15/problem_4", "--grasp-fail-prob", "0.5", "--seed", "1"
    )
    assert out["status"] == "succeeded", out["message"]
    assert out["grasp_failures"] >= 1
    assert out["actions"] == ["pick(object_0, table)"] * (out["grasp_failures"] + 1)
    failed = [e for e in evs if e["kind"] == "perturbation" and "grasp" in e["message"]]
    assert len(failed) == out["grasp_failures"]
    assert any(e["kind"] == "mismatch" and "holding nothing" in e["message"] for e in evs)


def test_same_seed_same_perturbations_and_actions(tmp_path: Path) -> None:
    args = ("clutter_table/15/problem_0", "--move-prob", "0.3", "--seed", "2", "--horizon", "4")
    a, ea = _solve(tmp_path, *args)
    b, eb = _solve(tmp_path, *args)
    assert a["actions"] == b["actions"] and a["replans"] == b["replans"]
    pa = [e["message"] for e in ea if e["kind"] == "perturbation"]
    pb = [e["message"] for e in eb if e["kind"] == "perturbation"]
    assert pa == pb and pa


def test_non_monotonic_6_moves_the_reds_away_and_brings_them_back_after_the_blues(
    tmp_path: Path,
) -> None:
    """The paper's section 6.1.2: each red stands on a blue's goal slot, and a red on
    its own goal slot blocks that blue's pick; so each red leaves before its blue is
    set down, and reaches its goal only once the blue has been lifted. One of each
    pair waits on the table on the way (which one is the planner's choice: either
    takes 6 moves)."""
    out, _ = _solve(tmp_path, "non_monotonic/6_cylinders", "--horizon", "4")
    assert out["status"] == "succeeded", out["message"]
    actions: list[str] = out["actions"]
    assert len(actions) == 18, actions
    # (red, its start, its goal), (blue, its start, its goal)
    pairs = [
        (("object_3", "surface_9", "surface_0"), ("object_0", "surface_3", "surface_6")),
        (("object_4", "surface_10", "surface_1"), ("object_1", "surface_4", "surface_7")),
        (("object_5", "surface_11", "surface_2"), ("object_2", "surface_5", "surface_8")),
    ]
    for (red, red_start, red_goal), (blue, blue_start, blue_goal) in pairs:
        red_away = actions.index(f"unstack({red}, {red_start})")
        red_home = actions.index(f"stack({red}, {red_goal})")
        blue_lifted = actions.index(f"unstack({blue}, {blue_start})")
        blue_home = actions.index(f"stack({blue}, {blue_goal})")
        assert red_away < blue_home and blue_lifted < red_home, (red, blue, actions)
        waits = [f"place({o}, table)" in actions for o in (red, blue)]
        assert any(waits), (red, blue, actions)
