"""The RH-TAMP loop (the paper's Algorithm 1) and the baseline, free of transport.

The loop talks to the workers through `Workers` (the bus adapter implements it) and
reports progress through an `EventSink`. What the loop calls is split by job:
`settings` (what a run is given), `run_state` (what it keeps), `calls` (the
instrumented worker calls), `recovery` (the answers to failures and dead ends) and
`execution` (execution with the carry and the re-bind of a set-down).
"""

from __future__ import annotations

import contextlib
import time

from proto.messages import Action, ActionGeometry, CreateWorld, MotionReply, RunRef, WorldState
from proto.runs import RunResult
from services.executive.execution import Execution
from services.executive.recovery import _unsupported as _unsupported
from services.executive.settings import EventSink, RunFailed, RunSettings, Workers
from services.executive.speculation import Ahead, AheadWork
from services.executive.state import goal_reached, predicted_world

__all__ = ["EventSink", "Run", "RunFailed", "RunSettings", "Workers"]

# How long the end of a run waits for a dropped look-ahead still running, to count it.
DROPPED_WAIT_S = 1.0


class Run(Execution):
    """One run: the RH-TAMP loop or the baseline, from world creation to result."""

    # ------------------------------------------------------------ loops

    def run(self) -> RunResult:
        self._t0 = time.perf_counter()
        status, message = "failed", ""
        try:
            self.w.create(
                CreateWorld(
                    run_id=self.run_id,
                    scene=self.scene,
                    seed=self.settings.seed,
                    realtime=self.settings.realtime,
                )
            )
        except Exception:
            # A create that timed out may still finish: the simulator then drops it.
            with contextlib.suppress(Exception):
                self.w.destroy(RunRef(run_id=self.run_id))
            raise
        self._robot_free_at = time.perf_counter()
        try:
            self.emit(
                "run_started",
                f"{self.scene.name}: "
                + (
                    "baseline"
                    if self.settings.baseline
                    else f"RH-TAMP h={self.settings.horizon or 'inf'}"
                ),
                horizon=self.settings.horizon,
                baseline=self.settings.baseline,
                robot=self.scene.robot.name,
            )
            if self.settings.baseline:
                self._baseline()
            else:
                self._rhtamp()
            status, message = "succeeded", "goal reached"
        except RunFailed as exc:
            status = "cancelled" if str(exc) == "cancelled" else "failed"
            message = str(exc)
        finally:
            # The world dies with the run; a lost reply to this changes nothing.
            with contextlib.suppress(Exception):
                self.w.destroy(RunRef(run_id=self.run_id))
        self.timing.wall_s = time.perf_counter() - self._t0
        # Work thrown away is reported beside the planning time, not in it; a look-ahead
        # still running at the end (the run failed) is not waited for long.
        self.timing.discarded_s = sum(a.spent_s(DROPPED_WAIT_S) for a in self._dropped)
        result = RunResult(
            run_id=self.run_id,
            status=status,
            message=message,
            actions=self.actions,
            replans=self.replans,
            iterations=self.iteration,
            perturbations=self.perturbations,
            grasp_failures=self.grasp_failures,
            mismatches=self.mismatches,
            grasps_from_above=self.from_above,
            ahead_taken=self.ahead_taken,
            ahead_dropped=self.ahead_dropped,
            timing=self.timing,
        )
        self.emit("run_finished", f"{status}: {message}", result=result.model_dump())
        return result

    def _rhtamp(self) -> None:
        h = self.settings.horizon
        world = self._observe()
        plan: list[Action] | None = None
        i = 0
        ahead: Ahead | None = None  # the work done ahead for this iteration, if any
        while not goal_reached(world):
            self._check_budget()
            self.iteration += 1
            if plan is None:
                plan, i = self._task_plan(world), 0
                if not plan:
                    raise RunFailed("task planner returned an empty plan for an unmet goal")
            window = plan[i:] if h is None else plan[i : i + h]
            if not window:
                raise RunFailed("plan exhausted but the goal is not reached")
            work = self._take(ahead, i, window)
            ahead = None
            checked = self._check(world, window, i, work)
            if checked.failure is not None:
                self._check_failed(world, checked)
                plan = None
                continue
            g = checked.geometry[0]
            motion = self._motion(world, g, work)
            if motion.status != "ok":
                assert motion.failure is not None
                self._motion_failed(motion.failure, world)
                plan = None
                continue
            before = world
            ahead = self._work_ahead(world, g, plan, i + 1)
            world, done = self._execute(world, g, motion)
            if self._compare(predicted_world(before, done), world):
                # Algorithm 1, lines 4-7: adopt the perceived state, forget, re-plan.
                self._drop(ahead)
                ahead = None
                self._forget(keep_cache=True)
                self.replans += 1
                plan = None
                self.emit(
                    "replan",
                    "the perceived state differs from the expected one",
                    reason="mismatch",
                    added=[],
                )
                continue
            if done is not g:  # bound again on the way: not the state worked ahead on
                self._drop(ahead)
                ahead = None
            i += 1
        self._drop(ahead)

    def _work_ahead(
        self, world: WorldState, g: ActionGeometry, plan: list[Action], nxt: int
    ) -> Ahead | None:
        """Start checking the window after `g` (and planning its first motion) on the
        state `g` is predicted to leave, the next iteration's seeds and hints fixed now."""
        h = self.settings.horizon
        window = plan[nxt:] if h is None else plan[nxt : nxt + h]
        if not self.settings.speculate or not window:
            return None
        predicted = predicted_world(world, g)
        following = self.iteration + 1
        check = self._check_request(predicted, window, following, spent=str(g.action))
        return Ahead(
            self.w, nxt, window, check,
            lambda first: self._motion_request(predicted, first, following),
        )

    def _take(self, ahead: Ahead | None, start: int, window: list[Action]) -> AheadWork | None:
        if ahead is None:
            return None
        if not ahead.matches(start, window):  # cannot happen while the plan is kept
            self._drop(ahead)
            return None
        self.ahead_taken += 1
        return ahead.result()

    def _drop(self, ahead: Ahead | None) -> None:
        """Throw a look-ahead away (its time is counted at the run's end)."""
        if ahead is not None:
            self.ahead_dropped += 1
            self._dropped.append(ahead)

    def _baseline(self) -> None:
        """Whole plan's geometry and motions first, then execution; restart on change."""
        world = self._observe()
        while not goal_reached(world):
            self._check_budget()
            self.iteration += 1
            plan = self._task_plan(world)
            checked = self._check(world, plan, 0)
            if checked.failure is not None:
                self._check_failed(world, checked)
                continue
            motions: list[MotionReply] = []
            w = world
            for g in checked.geometry:
                m = self._motion(w, g)
                if m.status != "ok":
                    assert m.failure is not None
                    self.cache.pop(str(m.failure.action), None)
                    self._learn(m.failure, w, world)
                    break
                motions.append(m)
                w = predicted_world(w, g)
            if len(motions) < len(checked.geometry):
                continue
            for g, m in zip(checked.geometry, motions, strict=True):
                before = world
                world, done = self._execute(world, g, m)
                if self._compare(predicted_world(before, done), world):
                    self._forget()
                    self.replans += 1
                    self.emit(
                        "replan",
                        "unexpected change: restarting from scratch",
                        reason="mismatch",
                        added=[],
                    )
                    break
                if done is not g:
                    # The set-down was bound again mid-carry (see _carry): the arm ends
                    # elsewhere than the motions planned ahead start from.
                    self._forget()
                    self.replans += 1
                    self.emit(
                        "replan",
                        f"{done.action} was bound again on the way: restarting from scratch",
                        reason="grasp_drift",
                        added=[],
                    )
                    break
