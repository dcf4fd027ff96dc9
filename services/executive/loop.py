"""The RH-TAMP loop (the paper's Algorithm 1) and the baseline, free of transport.

The loop talks to the workers through `Workers` (the bus adapter implements it) and
reports progress through an `EventSink`.
"""

from __future__ import annotations

import contextlib
import math
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Protocol

from proto.messages import (
    PICK_ACTIONS,
    PLACE_ACTIONS,
    Ack,
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    CreateWorld,
    EventKind,
    ExecuteReply,
    ExecuteRequest,
    Failure,
    GraspsFromAbove,
    MotionReply,
    MotionRequest,
    Observation,
    PlanReply,
    PlanRequest,
    RunRef,
    RunResult,
    Timing,
    Trajectory,
    WorldCreated,
    WorldState,
)
from proto.scene import Scene
from services.executive.knowledge import Knowledge
from services.executive.state import (
    DEFAULT_POSITION_TOLERANCE,
    goal_reached,
    mismatches,
    observed_world,
    plan_request,
    predicted_world,
    support_of,
)
from services.geometry.poses import axis_tilt

EMPTY_TRAJECTORY = Trajectory(t=[], q=[])


class Workers(Protocol):
    def plan(self, req: PlanRequest) -> PlanReply: ...
    def check(self, req: CheckRequest) -> CheckReply: ...
    def motion(self, req: MotionRequest) -> MotionReply: ...
    def create(self, req: CreateWorld) -> WorldCreated: ...
    def execute(self, req: ExecuteRequest) -> ExecuteReply: ...
    def observe(self, req: RunRef) -> Observation: ...
    def destroy(self, req: RunRef) -> Ack: ...


class EventSink(Protocol):
    def __call__(
        self, kind: EventKind, message: str, iteration: int, data: dict[str, Any]
    ) -> None: ...


@dataclass(frozen=True)
class RunSettings:
    horizon: int | None = 4  # None: the whole remaining plan (h = inf)
    baseline: bool = False
    seed: int = 0
    max_iterations: int = 500
    time_limit_s: float = 600.0
    plan_timeout_s: float = 10.0  # the paper's Table 1
    motion_timeout_s: float = 10.0
    motion_attempts: int = 3
    tolerance: float = DEFAULT_POSITION_TOLERANCE
    velocity_scale: float = 1.0
    # Failures that teach the planner nothing new are retried with a fresh seed this
    # many times in a row before the run gives up.
    max_fruitless_failures: int = 3
    # Cycles of obstructions broken (forgotten and re-checked) before giving up.
    max_cycle_breaks: int = 10
    # Dead ends (the task planner finds no plan under the learned predicates and no
    # cycle explains it, or failures keep teaching nothing) answered by forgetting
    # everything and re-checking with fresh samples, before giving up. Each predicate
    # came from one sample of grasps and placements; a different sample often needs
    # none of them.
    max_resets: int = 5
    # A place is executed in two legs, with a look at the grasp between (see
    # Run._carry); rebound when the object turned more than this (rad) in the hand.
    check_grasp_before_release: bool = True
    grasps_from_above: GraspsFromAbove = "last_resort"  # RunRequest.grasps_from_above
    grasp_drift_tolerance: float = 0.035
    # A cylinder that turned more than this (rad) in the hand, and for which no set-down
    # can be bound as it is now, is not let go of (see Run._carry).
    release_drift_limit: float = 0.087
    # A set-down bound again mid-carry is taken only if its approach moves no joint
    # further than this (rad) from where the arm is (see Run._rebind_place).
    rebind_max_joint_move: float = 0.6


class RunFailed(Exception):
    pass


class Run:
    def __init__(
        self,
        run_id: str,
        scene: Scene,
        settings: RunSettings,
        workers: Workers,
        emit: EventSink,
        cancelled: threading.Event | None = None,
    ) -> None:
        self.run_id, self.scene, self.settings = run_id, scene, settings
        self.w, self._emit = workers, emit
        self.cancelled = cancelled or threading.Event()
        self.timing = Timing()
        self.kb = Knowledge()
        self.cache: dict[str, ActionGeometry] = {}
        # Objects the reasoner should name as obstructors only as a last resort; kept
        # with the knowledge base and cleared with it.
        self.protected: set[str] = set()
        self._cycle_breaks = 0
        self._broken: list[set[str]] = []  # cycles broken since the knowledge was cleared
        self._resets = 0
        self.actions: list[str] = []
        self.replans = 0
        self.iteration = 0
        self.perturbations = 0
        self.grasp_failures = 0
        self.mismatches = 0
        self._t0 = 0.0
        self._fruitless = 0
        self.from_above = settings.grasps_from_above == "always"

    # ------------------------------------------------------------ plumbing

    def emit(self, kind: EventKind, message: str, **data: Any) -> None:
        self._emit(kind, message, self.iteration, data)

    @contextmanager
    def _timed(self, field: str) -> Iterator[None]:
        t = time.perf_counter()
        try:
            yield
        finally:
            setattr(self.timing, field, getattr(self.timing, field) + time.perf_counter() - t)

    def _seed(self, salt: int = 0) -> int:
        return (
            self.settings.seed * 1_000_003 + self.iteration * 7919 + self._resets * 104_729 + salt
        ) % (2**31)

    def _check_budget(self) -> None:
        if self.cancelled.is_set():
            raise RunFailed("cancelled")
        if self.iteration >= self.settings.max_iterations:
            raise RunFailed(f"no solution within {self.settings.max_iterations} iterations")
        if time.perf_counter() - self._t0 > self.settings.time_limit_s:
            raise RunFailed(f"time limit of {self.settings.time_limit_s:.0f} s reached")

    def _observe(self) -> WorldState:
        return observed_world(self.scene, self.w.observe(RunRef(run_id=self.run_id)))

    def _task_plan(self, world: WorldState) -> list[Action]:
        while True:
            req = plan_request(world, self.kb.facts, self.settings.plan_timeout_s)
            with self._timed("task_planning_s"):
                reply = self.w.plan(req)
            if (
                reply.status == "unsolvable"
                and self._cycle_breaks < self.settings.max_cycle_breaks
                and (caught := self.kb.break_cycles())
            ):
                if caught in self._broken and self._resets < self.settings.max_resets:
                    # The same objects block each other again with the same samples
                    # protected: breaking it once more would only repeat it.
                    self._reset(f"obstructions among {', '.join(sorted(caught))} recur")
                    continue
                self._broken.append(caught)
                self._cycle_breaks += 1
                self.protected |= caught
                self.replans += 1
                self.emit(
                    "replan",
                    f"obstructions form a cycle among {', '.join(sorted(caught))}: "
                    "forgotten, to be re-checked with those objects protected",
                    reason="obstruction_cycle",
                    added=[],
                )
                continue
            if (
                reply.status == "unsolvable"
                and self.kb.facts
                and self._resets < self.settings.max_resets
            ):
                self._reset(f"no plan under {len(self.kb.facts)} learned predicates")
                continue
            if reply.status == "unsolvable" and self._last_resort(
                f"no plan under {len(self.kb.facts)} learned predicates"
            ):
                continue
            break
        if reply.status != "solved":
            raise RunFailed(
                f"task planner: {reply.status} with {len(self.kb.facts)} failure predicates"
                + _unsupported(world)
            )
        self.emit(
            "task_plan",
            f"plan of {len(reply.plan)} actions",
            plan=[str(a) for a in reply.plan],
            predicates=[str(f) for f in self.kb.facts],
            elapsed_s=reply.elapsed_s,
        )
        return reply.plan

    def _check(self, world: WorldState, window: list[Action], start: int) -> CheckReply:
        hints = [self.cache[str(a)] for a in window if str(a) in self.cache]
        req = CheckRequest(
            state=world,
            actions=window,
            hints=hints,
            seed=self._seed(),
            protected=sorted(self.protected),
            grasps_from_above=self.from_above,
        )
        with self._timed("reasoning_s"):
            reply = self.w.check(req)
        for g in reply.geometry:
            self.cache[str(g.action)] = g
        self.emit(
            "horizon_check",
            f"actions {start + 1}..{start + len(window)}: "
            + (
                "feasible"
                if reply.failure is None
                else f"{reply.failure.reason} at {reply.failure.action}"
            ),
            start=start,
            window=[str(a) for a in window],
            feasible=len(reply.geometry),
            failure=reply.failure.model_dump() if reply.failure else None,
            cache_hits=reply.cache_hits,
            ik_calls=reply.ik_calls,
        )
        return reply

    def _motion(self, world: WorldState, g: ActionGeometry) -> MotionReply:
        req = MotionRequest(
            state=world,
            geometry=g,
            timeout_s=self.settings.motion_timeout_s,
            attempts=self.settings.motion_attempts,
            seed=self._seed(1),
            velocity_scale=self.settings.velocity_scale,
        )
        with self._timed("motion_planning_s"):
            reply = self.w.motion(req)
        durations = [s.duration for s in (reply.approach, reply.engage, reply.retreat) if s]
        self.emit(
            "motion_plan",
            f"{g.action}: {reply.status}",
            action=str(g.action),
            status=reply.status,
            duration_s=sum(durations),
            failure=reply.failure.model_dump() if reply.failure else None,
        )
        return reply

    def _reset(self, why: str) -> None:
        self._resets += 1
        self._fruitless = 0
        self.replans += 1
        self.emit(
            "replan",
            f"{why}: everything learned is forgotten (reset {self._resets} of "
            f"{self.settings.max_resets}), to be re-checked with fresh samples",
            reason="dead_end",
            added=[],
        )
        self._forget()

    def _last_resort(self, why: str) -> bool:
        """Where the paper's grasps have led to a dead end every reset ran into again (in
        dense clutter, cylinders whose level grasps each touch the other), turn grasps
        from above on, once, if the request allows it as a last resort: everything is
        forgotten and the resets count afresh. False when the run is to fail instead."""
        if self.settings.grasps_from_above != "last_resort" or self.from_above:
            return False
        spent, self._resets, self._fruitless = self._resets, 0, 0
        self.from_above = True
        self.replans += 1
        self.emit(
            "replan",
            f"{why} after {spent} resets: grasps from above are tried "
            "from now on (last resort), everything learned is forgotten",
            reason="dead_end",
            added=[],
        )
        self._forget()
        return True

    def _forget(self, keep_cache: bool = False) -> None:
        """Drop the knowledge base and what was derived with it (the IK cache too,
        unless kept: its hints are re-checked against the world anyway)."""
        self.kb.clear()
        self.protected.clear()
        self._cycle_breaks = 0
        self._broken.clear()
        if not keep_cache:
            self.cache.clear()

    def _motion_failed(self, failure: Failure, world: WorldState) -> None:
        # The cached binding is the one that has no path: re-used, it would fail the
        # same way, so the retry draws a new grasp or placement.
        self.cache.pop(str(failure.action), None)
        self._learn(failure, world, world)

    def _check_failed(self, world: WorldState, checked: CheckReply) -> None:
        assert checked.failure is not None
        # An obstructor that an earlier set-down of the window put on a table spot
        # stands on one draw of a placement: the re-check draws it again.
        for g in checked.geometry:
            if g.action.name == "place" and g.object_id in checked.failure.obstructors:
                self.cache.pop(str(g.action), None)
        self._learn(checked.failure, _world_at_failure(world, checked), world)

    def _learn(
        self, failure: Failure, world: WorldState, now: WorldState | None = None
    ) -> None:
        """Failure causes become predicates; the task is then re-planned (from `now`,
        by default `world`)."""
        now = now or world
        new = self.kb.learn(failure, world, now)
        self.replans += 1
        if new:
            self._fruitless = 0
        else:
            self._fruitless += 1
            if self._fruitless > self.settings.max_fruitless_failures:
                if self._resets < self.settings.max_resets:
                    self._reset(f"{failure.reason} at {failure.action} and nothing left to learn")
                    return
                dead_end = f"{failure.reason} at {failure.action}, nothing left to learn"
                if self._last_resort(dead_end):
                    return
                raise RunFailed(f"{failure.reason} at {failure.action} and nothing left to learn")
        self.emit(
            "replan",
            f"{failure.reason} at {failure.action}"
            + (f": learned {', '.join(map(str, new))}" if new else ": retrying"),
            reason=failure.reason,
            added=[str(f) for f in new],
        )

    def _execute(
        self, world: WorldState, g: ActionGeometry, m: MotionReply
    ) -> tuple[WorldState, ActionGeometry]:
        """Execute one action and observe: the observed world, and the geometry that
        was executed (a place may be re-bound on the way, see `_carry`)."""
        assert m.approach and m.engage and m.retreat
        duration = 0.0
        approach = m.approach
        if g.action.name in PLACE_ACTIONS and self.settings.check_grasp_before_release:
            carried = self._carry(g, m)
            if carried is None:  # the object left the hand on the way, or was kept in it
                return self._observe(), g
            g, m, approach, duration = carried
            assert m.engage and m.retreat
        req = ExecuteRequest(
            run_id=self.run_id,
            action=g.action,
            object_id=g.object_id,
            gripper="close" if g.action.name in PICK_ACTIONS else "open",
            approach=approach,
            engage=m.engage,
            retreat=m.retreat,
        )
        reply = self.w.execute(req)
        duration += reply.duration_s
        self.timing.execution_s += reply.duration_s
        self.actions.append(str(g.action))
        self.emit(
            "execution",
            f"{g.action} done in {duration:.2f} s (robot time)",
            action=str(g.action),
            duration_s=duration,
            holding=reply.holding,
        )
        for p in reply.perturbations:
            self.perturbations += 1
            self.emit("perturbation", p)
        # The binding is spent. Kept under its action's name, it would be the hint of
        # the next pick or place of the same object: measured on
        # clutter_table/35/problem_0 (Panda, h=4), 9 of 40 set-downs put an object
        # moved out of the way back on the spot where it had been in the way.
        self.cache.pop(str(g.action), None)
        self.kb.executed(g.action)
        return self._observe(), g

    def _carry(
        self, g: ActionGeometry, m: MotionReply
    ) -> tuple[ActionGeometry, MotionReply, Trajectory, float] | None:
        """The first leg of a place: carry the object to above its spot and look at
        it in the hand before letting go. A cylinder that pivoted in the grip on the way
        (a few degrees is common) would be set down tilted, and these tip past 8.5
        degrees; past `grasp_drift_tolerance` the place is bound again for the grasp as
        it is now, so the hand tilts to stand the object upright.

        Returns the geometry and motion to finish with, the approach still to run
        (empty unless re-bound) and the carry's duration; None if the object was lost,
        or turned too far to be let go of (`release_drift_limit`)."""
        assert m.approach
        carry = ExecuteRequest(
            run_id=self.run_id,
            action=g.action,
            object_id=g.object_id,
            gripper="close",
            approach=m.approach,
            engage=EMPTY_TRAJECTORY,
            retreat=EMPTY_TRAJECTORY,
            final=False,
        )
        reply = self.w.execute(carry)
        self.timing.execution_s += reply.duration_s
        seen = self._observe()
        if seen.held is None or seen.held.object_id != g.object_id:
            return None
        drift = axis_tilt(g.grasp, seen.held.grasp)
        if drift > self.settings.grasp_drift_tolerance:
            rebound = self._rebind_place(seen, g, drift)
            if rebound is not None:
                g2, m2 = rebound
                assert m2.approach
                return g2, m2, m2.approach, reply.duration_s
            if drift > self.settings.release_drift_limit:
                # Set down that tilted, it falls: measured on non_monotonic/8_cylinders
                # (Panda), cylinders that turned 7.3 and 9.3 degrees on the way to a
                # slot 0.93 m out, where the arm could not tilt the hand to right them,
                # fell, one off the table. Kept in the hand, the object is planned for
                # again from here (the mismatch re-plans), e.g. set down elsewhere and
                # picked again with a fresh grasp.
                self.emit(
                    "replan",
                    f"{g.object_id} is not let go of: it would stand "
                    f"{math.degrees(drift):.1f} degrees tilted",
                    reason="grasp_drift",
                    added=[],
                )
                return None
        return g, m, EMPTY_TRAJECTORY, reply.duration_s

    def _rebind_place(
        self, seen: WorldState, g: ActionGeometry, drift: float
    ) -> tuple[ActionGeometry, MotionReply] | None:
        req = CheckRequest(
            state=seen,
            actions=[g.action],
            hints=[g],
            seed=self._seed(2),
            protected=sorted(self.protected),
        )
        with self._timed("reasoning_s"):
            checked = self.w.check(req)
        ok = checked.failure is None and bool(checked.geometry)
        # The hand is above the spot already: a binding whose arm posture is far from
        # where the arm is means a last leg that swings the arm right round with the
        # object in the hand (measured on non_monotonic/8_cylinders, Panda: up to 1 m
        # high and round the base, the cylinder turning from 6.5 to 21 degrees, set
        # down so and fallen off the table). Such a binding is not taken.
        near = ok and float(
            max(abs(a - b) for a, b in zip(checked.geometry[0].pre_q, seen.q, strict=True))
        ) <= self.settings.rebind_max_joint_move
        motion = self._motion(seen, checked.geometry[0]) if near else None
        good = motion is not None and motion.status == "ok"
        self.emit(
            "replan",
            f"{g.object_id} turned {math.degrees(drift):.1f} degrees in the hand on the way: "
            + (
                f"{g.action} bound again for the grasp as it is"
                if good
                else ("no new binding" if not ok else "no new binding near the arm")
                + ("; set down as planned" if drift <= self.settings.release_drift_limit else "")
            ),
            reason="grasp_drift",
            added=[],
        )
        if not good:
            return None
        assert motion is not None
        return checked.geometry[0], motion

    def _compare(self, expected: WorldState, seen: WorldState) -> list[str]:
        diff = mismatches(expected, seen, self.settings.tolerance)
        if diff:
            self.mismatches += 1
            exp_held = expected.held.object_id if expected.held else None
            if exp_held is not None and (seen.held is None or seen.held.object_id != exp_held):
                self.grasp_failures += 1
            self.emit("mismatch", "; ".join(diff), differences=diff)
        return diff

    # ------------------------------------------------------------ loops

    def run(self) -> RunResult:
        self._t0 = time.perf_counter()
        status, message = "failed", ""
        try:
            self.w.create(
                CreateWorld(run_id=self.run_id, scene=self.scene, seed=self.settings.seed)
            )
        except Exception:
            # A create that timed out may still finish: the simulator then drops it.
            with contextlib.suppress(Exception):
                self.w.destroy(RunRef(run_id=self.run_id))
            raise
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
            timing=self.timing,
        )
        self.emit("run_finished", f"{status}: {message}", result=result.model_dump())
        return result

    def _rhtamp(self) -> None:
        h = self.settings.horizon
        world = self._observe()
        plan: list[Action] | None = None
        i = 0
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
            checked = self._check(world, window, i)
            if checked.failure is not None:
                self._check_failed(world, checked)
                plan = None
                continue
            g = checked.geometry[0]
            motion = self._motion(world, g)
            if motion.status != "ok":
                assert motion.failure is not None
                self._motion_failed(motion.failure, world)
                plan = None
                continue
            before = world
            world, g = self._execute(world, g, motion)
            if self._compare(predicted_world(before, g), world):
                # Algorithm 1, lines 4-7: adopt the perceived state, forget, re-plan.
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
            i += 1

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


def _world_at_failure(world: WorldState, checked: CheckReply) -> WorldState:
    """The predicted world in which the failing action was checked: the feasible
    prefix applied, so obstructors are seen where they will be (e.g. on a goal slot)."""
    for g in checked.geometry:
        world = predicted_world(world, g)
    return world


def _unsupported(world: WorldState) -> str:
    """Why a plan may not exist whatever was learned: objects on no surface at all
    (knocked off the table, or lying across others), which no action can pick."""
    held = world.held.object_id if world.held else None
    lost = [
        f"{o.id} at ({o.pose.xyz[0]:.2f}, {o.pose.xyz[1]:.2f}, {o.pose.xyz[2]:.2f})"
        for o in world.scene.objects
        if o.id != held and support_of(world.scene, o.pose) is None
    ]
    return f"; on no surface: {', '.join(lost)}" if lost else ""
