"""Work ahead (RunSettings.speculate): the window after an action checked, and its
first motion planned, while the action runs; taken when the observation matches the
prediction, dropped when not; the same decisions however the threads are timed. The
workers are scripted (a unit test of the loop alone)."""

from __future__ import annotations

import threading
import time
from typing import Any

from proto.messages import (
    CheckReply,
    CheckRequest,
    ExecuteReply,
    ExecuteRequest,
    MotionReply,
    MotionRequest,
)
from services.executive.loop import Run, RunSettings
from tests.unit.test_executive_loop import SCENE, ScriptedWorld

BLOCKERS = ("object_1", "object_2")


class Paced(ScriptedWorld):
    """The scripted world with wall time spent in checks, motions and executions, and a
    record of which checks arrived while an action was being executed."""

    def __init__(
        self, check_s: float, execute_s: float, seeded: bool = True, **kw: Any
    ) -> None:
        # Seeded, a set-down is bound to a spot the script does not put it on: the
        # observation after it differs from the prediction.
        super().__init__(blockers=BLOCKERS, seeded=seeded, **kw)
        self.check_s, self.execute_s = check_s, execute_s
        self.executing = threading.Event()
        self.during_execution: list[CheckRequest] = []
        self.motion_seeds: list[int] = []

    def check(self, req: CheckRequest) -> CheckReply:
        time.sleep(self.check_s)
        if self.executing.is_set():  # the check ran (at least in part) during an action
            self.during_execution.append(req)
        return super().check(req)

    def motion(self, req: MotionRequest) -> MotionReply:
        self.motion_seeds.append(req.seed)
        return super().motion(req)

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        self.executing.set()
        try:
            time.sleep(self.execute_s)
            return super().execute(req)
        finally:
            self.executing.clear()


def _run(world: ScriptedWorld, **settings: Any) -> Any:
    run = Run("r", SCENE, RunSettings(**settings), world, lambda *_: None)
    return run.run()


def test_the_next_window_is_checked_while_the_robot_moves_and_taken() -> None:
    world = Paced(check_s=0.01, execute_s=0.05, seeded=False)
    result = _run(world, horizon=2, seed=3, speculate=True)
    assert result.status == "succeeded" and len(result.actions) == 5
    # Every action of the plan but its first was checked ahead, while the one before ran.
    assert result.ahead_taken == 4 and result.ahead_dropped == 0
    assert len(world.during_execution) == 4
    # A look-ahead checks the predicted state: while object_1 is being set down, the
    # next window sees it where it was bound to go, away from object_0.
    after_place = next(
        r for r in world.during_execution if str(r.actions[0]) == "pick(object_2, table)"
    )
    assert after_place.state.scene.object("object_1").pose.xyz == (0.3, 0.3, 0.096)
    assert after_place.state.held is None


def test_the_same_seed_takes_the_same_decisions_however_the_threads_are_timed() -> None:
    runs = []
    for check_s, execute_s in ((0.0, 0.05), (0.05, 0.0), (0.02, 0.02)):
        world = Paced(check_s, execute_s, bump_after=2)
        result = _run(world, horizon=2, seed=3, speculate=True)
        runs.append((world, result))
    (w0, r0), *rest = runs
    assert r0.status == "succeeded" and r0.ahead_taken > 0 and r0.ahead_dropped > 0
    for w, r in rest:
        assert r.actions == r0.actions and r.replans == r0.replans
        assert (r.ahead_taken, r.ahead_dropped) == (r0.ahead_taken, r0.ahead_dropped)
        assert [c.seed for c in w.check_requests] == [c.seed for c in w0.check_requests]
        assert w.motion_seeds == w0.motion_seeds and w.placed == w0.placed


def test_a_mismatch_drops_the_work_done_ahead_and_the_loop_replans() -> None:
    world = Paced(check_s=0.0, execute_s=0.01, bump_after=1)
    result = _run(world, horizon=2, seed=3, speculate=True)
    assert result.status == "succeeded" and result.replans >= 2
    assert result.ahead_dropped >= 1 and result.mismatches >= 1
    assert result.timing.discarded_s >= 0.0


def test_without_speculation_nothing_is_checked_while_the_robot_moves() -> None:
    world = Paced(check_s=0.0, execute_s=0.02)
    result = _run(world, horizon=2, seed=3)
    assert result.status == "succeeded"
    assert world.during_execution == [] and result.ahead_taken == result.ahead_dropped == 0
