"""plan_motion: the approach, engage and retreat of one pick or place.

approach  state.q -> pre_q   RRT-Connect, against everything
engage    pre_q -> q         straight in joint space; pick: the target is ignored (the
                             fingers surround it); place: the held object may touch the
                             destination surface
retreat   q -> post_q        straight in joint space; pick: the object is attached and may
                             touch the surface it is lifted from; place: the object is
                             released at its placement and ignored

Every segment is checked at `CHECK_STEP` per joint; the cheap straight segments first, so
an action that cannot be engaged fails without a search.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Collection
from dataclasses import dataclass, replace
from functools import partial
from typing import Literal

import numpy as np
import pinocchio as pin

from proto.messages import (
    PICK_ACTIONS,
    PLACE_ACTIONS,
    ActionGeometry,
    Failure,
    HeldObject,
    MotionReply,
    MotionRequest,
    Trajectory,
    WorldState,
)
from proto.scene import Box, MovableObject, Pose, Scene
from services.geometry.collision import SELF, CollisionWorld
from services.geometry.ik import LOCAL_OPTIONS, IkSolver
from services.geometry.lift import clear_tool_z, highest_top
from services.geometry.robot import RobotModel, load_robot
from services.geometry.timing import (
    blended_parameterize,
    curve_parameterize,
    segment_duration,
    time_parameterize,
)
from services.geometry.transforms import pose_to_se3
from services.motion_planner import clearance as room
from services.motion_planner import rrt
from services.motion_planner.overhead import over_the_top
from services.motion_planner.smoothing import (
    DEFAULT_CHECK_STEP,
    SegmentCost,
    Validity,
    Vector,
    first_invalid_on_segment,
    path_is_valid,
    segment_is_valid,
    shortcut,
)

CHECK_STEP = DEFAULT_CHECK_STEP
# A start this far outside a joint limit is taken as sensor/tracking noise and clamped.
START_LIMIT_TOLERANCE = 1e-3
# An object counts as standing on a surface when its bottom is this close to the top.
SUPPORT_TOLERANCE = 0.02


@dataclass(frozen=True)
class MotionStats:
    """What a plan_motion call cost, for benchmarks (the reply has no room for it)."""

    validity_checks: int
    attempts: int
    approach_status: str
    approach_waypoints: int
    planning_s: float


# A carried object is kept within this tilt (rad) of how it was picked, as one carries
# a glass: a free joint-space path may roll the wrist and swing a 0.2 m cylinder
# through 100 degrees, which no real two-finger grip holds (measured in the
# simulator: it slid and was set down toppled). Pick and place keep it upright.
# One picked lying (knocked over) is righted on the way: its limit is the tilt it
# starts the carry with, plus CARRY_TILT_SLACK, so it may only come nearer upright.
MAX_CARRY_TILT = 0.3
CARRY_TILT_SLACK = 0.05
# How far (rad, per joint) from a start in contact its contacts are tolerated.
ESCAPE_RADIUS = 0.15
# The search for a carry with room around the carried object (clearance.py) gets this
# many validity checks (about 1 s of work on a quiet 2-core machine) before the carry
# is searched for as tightly as the obstacles' margin allows: where such a path
# exists, RRT-Connect finds one in a fraction of it. A bound in checks, not seconds:
# bounded by 1 s of wall time, the search ended earlier on a busy machine and the
# carry took the other path, so the same seeded run set an object down 1 mm away and
# went on differently (clutter_table/35/problem_0, Panda, h=4, from the 21st set-down;
# alone 33 picks, beside a bench run 74).
ROOMY_CARRY_CHECKS = 12_000
# Engage and retreat move the tool along a straight line: IK waypoints this far apart
# (m, and rad of the tool's turn), each solved from the one before. A straight line in
# joint space strays from it: measured on non_monotonic/8_cylinders (Panda), by up to
# 28 mm on an engage and 47 mm on a retreat at the edge of the reach, where the open
# fingers have 25 mm on either side of a cylinder: the engage pushed its target off
# centre, and a retreat knocked the cylinder just set down off the table.
LINE_STEP = 0.01
# Where a line at that step loses IK or jumps, it is tried again at finer steps: near
# the stretched arm a small move of the tool is a large one of the joints (measured on
# non_monotonic/8_cylinders' surface_4, Panda: an 8 cm engage moving joint 4 by
# 0.87 rad found no line at 1 cm, one at 5 mm with 0.2 rad between waypoints; its
# straight joint move strayed 49 mm and pushed the cylinder off the table).
LINE_REFINEMENTS = (1, 2, 4)
# Followed only where the straight joint move strays further than this (m) from the
# tool's line: a line takes ~0.3 s longer (it is crossed at the pace of its slowest
# stretch), and most straight moves stray by 1-2 mm.
LINE_TOLERANCE = 0.005
LINE_TURN_STEP = 0.05
# Two waypoints of such a line further apart than this (rad, any joint) mean the IK
# jumped branch; the line is then not used.
LINE_MAX_JUMP = 0.3


@dataclass(frozen=True)
class _Segment:
    world: CollisionWorld
    ignore: frozenset[str] = frozenset()
    held_may_touch: frozenset[str] = frozenset()
    # The held object's axis in the tool frame, when the segment must keep it upright.
    carried_axis: Vector | None = None
    max_tilt: float = MAX_CARRY_TILT
    # A start that already touches objects (one that settled against the hand after a
    # place, or the hand left within the safety margin of one): near it, those
    # contacts are allowed, so the arm can move away instead of being stuck. A start
    # in a surface or in itself is still a failure.
    escape_from: Vector | None = None
    escape_ignore: frozenset[str] = frozenset()
    # A carry's first search also keeps room around what it carries (clearance.py).
    clearance: room.CarryClearance | None = None

    def is_valid(self, q: Vector) -> bool:
        ignore = self.ignore
        if self.escape_from is not None and float(np.max(np.abs(q - self.escape_from))) <= (
            ESCAPE_RADIUS
        ):
            ignore = ignore | self.escape_ignore
        if not self.world.is_valid(q, ignore, self.held_may_touch):
            return False
        if self.carried_axis is not None and not self._upright(q):
            return False
        return self.clearance is None or self.clearance.is_clear(q)

    def _upright(self, q: Vector) -> bool:
        return self.tilt(q) <= self.max_tilt

    def tilt(self, q: Vector) -> float:
        """How far (rad) the carried object's axis is from vertical at `q`."""
        assert self.carried_axis is not None
        axis_z = float(self.world.tool_pose(q).rotation[2] @ self.carried_axis)
        return math.acos(max(-1.0, min(1.0, axis_z)))

    def collisions(self, q: Vector) -> set[str]:
        return self.world.collisions(q, self.ignore, self.held_may_touch)


def plan_motion(request: MotionRequest) -> MotionReply:
    """The three timed segments of `request.geometry`, or a failure saying what blocks."""
    return plan_motion_with_stats(request)[0]


def plan_motion_with_stats(request: MotionRequest) -> tuple[MotionReply, MotionStats]:
    t0 = time.perf_counter()
    planner = _ActionPlanner(request)
    reply, status = planner.run()
    reply.elapsed_s = time.perf_counter() - t0
    stats = MotionStats(
        validity_checks=planner.checks,
        attempts=planner.attempts,
        approach_status=status,
        approach_waypoints=planner.approach_waypoints,
        planning_s=planner.rrt_s,
    )
    return reply, stats


class _ActionPlanner:
    def __init__(self, request: MotionRequest) -> None:
        self.request = request
        state, g = request.state, request.geometry
        self.scene = state.scene
        self.robot = load_robot(self.scene.robot.name)
        self.kind = _action_kind(g.action.name)
        self.object_ids = {o.id for o in self.scene.objects}
        if g.object_id not in self.object_ids:
            raise ValueError(f"geometry.object_id: unknown object {g.object_id!r}")
        self.start = _arm_q("state.q", state.q, self.robot, START_LIMIT_TOLERANCE)
        self.pre = _arm_q("geometry.pre_q", g.pre_q, self.robot)
        self.q = _arm_q("geometry.q", g.q, self.robot)
        self.post = _arm_q("geometry.post_q", g.post_q, self.robot)
        if self.kind == "pick" and state.held is not None:
            raise ValueError(
                f"state.held: cannot {g.action.name} {g.object_id!r} while holding "
                f"{state.held.object_id!r}"
            )
        if self.kind == "place" and g.placement is None:
            raise ValueError(f"geometry.placement: required for {g.action.name}")
        self.checks = 0
        self.attempts = 0
        self.approach_waypoints = 0
        self.rrt_s = 0.0
        self._ik_solver: IkSolver | None = None

    # ------------------------------------------------------------------ plan

    def run(self) -> tuple[MotionReply, str]:
        state, g = self.request.state, self.request.geometry
        if self.kind == "place" and (state.held is None or state.held.object_id != g.object_id):
            holding = state.held.object_id if state.held else "nothing"
            return self._fail(
                f"{g.action} needs {g.object_id} in the hand, but it holds {holding}",
                reason="not_held",
            ), "not_held"

        approach, engage, retreat = self._segments()
        target = g.object_id if self.kind == "pick" else self._destination()

        if not self._valid(approach, self.pre):
            return self._blocked(approach, self.pre, target, "the approach pose pre_q"), "goal"
        straight: dict[str, Trajectory] = {}
        for name, seg, a, b in (
            ("engage", engage, self.pre, self.q),
            ("retreat", retreat, self.q, self.post),
        ):
            line = self._tool_line(a, b) if self._strays(a, b) > LINE_TOLERANCE else None
            if line is not None and path_is_valid(self._counted(seg), line, CHECK_STEP):
                straight[name] = self._timed_line(seg, line)
                continue
            bad = first_invalid_on_segment(self._counted(seg), a, b, CHECK_STEP)
            if bad is not None:
                return self._blocked(seg, bad, target, f"the {name} segment"), name
            straight[name] = self._timed_line(seg, [a, b])
        if not self._valid(approach, self.start):
            hits = approach.collisions(self.start)
            touching = frozenset(hits) - {SELF}
            surfaces = {s.id for s in self.scene.surfaces}
            if (
                touching
                and not touching & surfaces
                and SELF not in hits
                and self.robot.within_limits(self.start, 1e-6)
            ):
                approach = replace(approach, escape_from=self.start, escape_ignore=touching)
        if not self._valid(approach, self.start):
            return self._blocked(
                approach,
                self.start,
                target,
                "the start configuration",
                hint=" (is the held object still touching its support?)" if state.held else "",
            ), "invalid_start"

        outcome, found_in = self._approach(approach)
        if outcome.path is None:
            obstructors = self._obstructors_along(approach, self.start, self.pre)
            return self._fail(
                f"no collision-free approach to {g.action} after {self.attempts} attempt(s) "
                f"of {self.request.timeout_s:g} s ({outcome.message})"
                + (f"; in the way: {', '.join(obstructors)}" if obstructors else ""),
                obstructors=obstructors,
                target=target,
            ), outcome.status

        reply = MotionReply(
            status="ok",
            approach=self._timed_approach(found_in, outcome.path),
            engage=straight["engage"],
            retreat=straight["retreat"],
        )
        return reply, outcome.status

    def _strays(self, a: Vector, b: Vector, samples: int = 10) -> float:
        """How far (m) the tool leaves the straight line between its ends when the
        joints move straight from a to b."""
        ik = self._ik()
        start, end = ik.tool_pose(a).translation, ik.tool_pose(b).translation
        span = end - start
        length2 = float(span @ span)
        worst = 0.0
        for k in range(1, samples):
            p = ik.tool_pose(a + (b - a) * (k / samples)).translation - start
            u = min(1.0, max(0.0, float(p @ span) / length2)) if length2 > 0 else 0.0
            worst = max(worst, float(np.linalg.norm(p - u * span)))
        return worst

    def _tool_line(self, a: Vector, b: Vector) -> list[Vector] | None:
        """Joint waypoints from a to b along which the tool moves in a straight line
        (and turns evenly); None where IK loses the line or jumps at every step tried."""
        for refinement in LINE_REFINEMENTS:
            line = self._tool_line_at(a, b, LINE_STEP / refinement, LINE_TURN_STEP / refinement)
            if line is not None:
                return line
        return None

    def _tool_line_at(
        self, a: Vector, b: Vector, step: float, turn_step: float
    ) -> list[Vector] | None:
        ik = self._ik()
        start, end = ik.tool_pose(a), ik.tool_pose(b)
        distance = float(np.linalg.norm(end.translation - start.translation))
        turn = float(np.linalg.norm(pin.log3(start.rotation.T @ end.rotation)))
        n = max(1, math.ceil(max(distance / step, turn / turn_step)))
        rng = np.random.default_rng(0)  # LOCAL_OPTIONS makes no random restarts
        out = [a]
        for k in range(1, n):
            # Seeded from the straight joint move, each waypoint is that move pulled
            # onto the line: the redundant arm does not drift along its self-motion
            # away from b on the way.
            seed = a + (b - a) * (k / n)
            q = ik.solve(pin.SE3.Interpolate(start, end, k / n), seed, rng, LOCAL_OPTIONS)
            if q is None or float(np.max(np.abs(q - out[-1]))) > LINE_MAX_JUMP:
                return None
            out.append(np.asarray(q, dtype=np.float64))
        if float(np.max(np.abs(b - out[-1]))) > LINE_MAX_JUMP:
            return None
        out.append(b)
        return out

    def _timed_line(self, seg: _Segment, line: list[Vector]) -> Trajectory:
        """A straight move in one smooth sweep when its samples are valid (they stray
        from the line by about a millimetre); else stopping at each waypoint, exactly
        on the checked line."""
        scale = self.request.velocity_scale
        vmax, amax = self.robot.max_velocity, self.robot.max_acceleration
        exact = time_parameterize(line, vmax, amax, scale)
        if len(line) < 3:
            return exact
        swept = curve_parameterize(line, vmax, amax, scale)
        samples = [np.asarray(q, dtype=np.float64) for q in swept.q]
        if path_is_valid(self._counted(seg), samples, CHECK_STEP):
            return swept
        return exact

    def _ik(self) -> IkSolver:
        if self._ik_solver is None:
            self._ik_solver = IkSolver(self.robot, pose_to_se3(self.scene.robot.base))
        return self._ik_solver

    def _timed_approach(self, seg: _Segment, path: list[Vector]) -> Trajectory:
        """The approach, or the carry, with its corners blended when every sample of the
        blended motion (and every state between two) is valid, the carried object's
        tilt included; else stopping at each waypoint, exactly on the checked path.

        Carries were kept on the exact law once: blending one carry of
        clutter_table/15/problem_5 pivoted the cylinder 7.7 degrees in the hand (2 with
        stops). With the pads' torsional friction and anchored contacts
        (`PhysicsParams.finger`) that is gone: measured on non_monotonic/8_cylinders
        (Panda, h=8, seeds 0-4) and 8 Clutter instances, a cylinder stood within 1.9
        degrees of upright when let go, blended or not, and blending took 2.2-4.2 s off
        each non-monotonic run's robot time."""
        scale = self.request.velocity_scale
        vmax, amax = self.robot.max_velocity, self.robot.max_acceleration
        exact = time_parameterize(path, vmax, amax, scale)
        if len(path) < 3:
            return exact
        blended = blended_parameterize(path, vmax, amax, scale)
        samples = [np.asarray(q, dtype=np.float64) for q in blended.q]
        if blended.t[-1] < exact.t[-1] and path_is_valid(self._counted(seg), samples, CHECK_STEP):
            return blended
        return exact

    def _segments(self) -> tuple[_Segment, _Segment, _Segment]:
        state, g = self.request.state, self.request.geometry
        approach_world = CollisionWorld(self.robot, state)
        approach = _Segment(approach_world, carried_axis=self._carried_axis())
        if approach.carried_axis is not None:
            started = approach.tilt(self.start) + CARRY_TILT_SLACK
            approach = replace(approach, max_tilt=max(MAX_CARRY_TILT, started))
        if self.kind == "pick":
            engage = _Segment(approach_world, ignore=frozenset({g.object_id}))
            lifted = state.model_copy(
                update={"held": HeldObject(object_id=g.object_id, grasp=g.grasp)}
            )
            support = _support_of(self.scene, g, self.scene.object(g.object_id).pose)
            retreat = _Segment(CollisionWorld(self.robot, lifted), held_may_touch=support)
        else:
            engage = _Segment(approach_world, held_may_touch=frozenset({self._destination()}))
            assert g.placement is not None
            objects = [
                o.model_copy(update={"pose": g.placement}) if o.id == g.object_id else o
                for o in self.scene.objects
            ]
            released = WorldState(
                scene=self.scene.model_copy(update={"objects": objects}), q=state.q, held=None
            )
            retreat = _Segment(
                CollisionWorld(self.robot, released), ignore=frozenset({g.object_id})
            )
        return approach, engage, retreat

    def _carried_axis(self) -> Vector | None:
        """The held object's up axis in the tool frame (its z, as it stood), if any."""
        held = self.request.state.held
        if held is None:
            return None
        return np.asarray(pose_to_se3(held.grasp).rotation[:, 2], dtype=np.float64)

    def _approach(self, seg: _Segment) -> tuple[rrt.PlanOutcome, _Segment]:
        """The search's outcome, and the segment it was found in (its blend must keep
        the same room around a carry)."""
        cost = partial(
            segment_duration,
            max_velocity=self.robot.max_velocity,
            max_acceleration=self.robot.max_acceleration,
        )
        held = self.request.state.held
        if held is not None:
            roomy = replace(
                seg,
                clearance=room.CarryClearance(
                    seg.world, self.scene.objects, held, (self.start, self.pre),
                    clearance=room.CARRY_CLEARANCE,  # read here: tests turn it up
                ),
            )
            found = self._search(
                roomy, cost, 1, self.request.timeout_s, check_budget=ROOMY_CARRY_CHECKS
            )
            if found.path is not None:
                return found, roomy
        return self._search(seg, cost, self.request.attempts, self.request.timeout_s), seg

    def _search(
        self,
        seg: _Segment,
        cost: SegmentCost,
        attempts: int,
        timeout_s: float,
        check_budget: int | None = None,
    ) -> rrt.PlanOutcome:
        """Over the top (when the straight move is blocked), else up to `attempts`
        RRT-Connect searches of `timeout_s` (and `check_budget` checks) each."""
        over = self._overhead(seg, cost, timeout_s, check_budget)
        if over is not None:
            self.attempts += 1
            self.approach_waypoints = len(over.path or ())
            return over
        outcome: rrt.PlanOutcome | None = None
        for attempt in range(attempts):
            self.attempts += 1
            outcome = rrt.solve(
                seg.is_valid,
                self.robot.lower,
                self.robot.upper,
                self.start,
                self.pre,
                timeout_s,
                _attempt_seed(self.request.seed, attempt),
                check_step=CHECK_STEP,
                segment_cost=cost,
                check_budget=check_budget,
            )
            self.checks += outcome.validity_checks
            self.rrt_s += outcome.planning_s
            if outcome.path is not None:
                self.approach_waypoints = len(outcome.path)
                break
        assert outcome is not None
        return outcome

    def _overhead(
        self, seg: _Segment, cost: SegmentCost, timeout_s: float, check_budget: int | None
    ) -> rrt.PlanOutcome | None:
        """Up, across and down (overhead.py), tried before any search when the straight
        move is blocked; None when the direct move is free or this way is not."""
        check = self._counted(seg)
        if segment_is_valid(check, self.start, self.pre, CHECK_STEP):
            return None  # the search's own first test takes it
        t0 = time.perf_counter()
        ik = IkSolver(self.robot, pose_to_se3(self.scene.robot.base))
        seed = _attempt_seed(self.request.seed, 0)

        def across(a: Vector, b: Vector) -> list[Vector] | None:
            out = rrt.solve(
                seg.is_valid,
                self.robot.lower,
                self.robot.upper,
                a,
                b,
                timeout_s / 2,
                seed,
                check_step=CHECK_STEP,
                segment_cost=cost,
                check_budget=None if check_budget is None else max(1, check_budget // 2),
            )
            self.checks += out.validity_checks
            return out.path

        path = over_the_top(check, ik, self.start, self.pre, self._clear_z(ik), CHECK_STEP, across)
        if path is not None:
            path = shortcut(path, check, np.random.default_rng(seed), CHECK_STEP, cost=cost)
            path[0], path[-1] = self.start, self.pre
        elapsed = time.perf_counter() - t0
        self.rrt_s += elapsed
        if path is None:
            return None
        return rrt.PlanOutcome(path, "overhead", 0, elapsed, len(path))

    def _clear_z(self, ik: IkSolver) -> Callable[[Vector], float]:
        """The tool height at which the hand, and what it holds, clear every object."""
        held = self.request.state.held
        top = highest_top(self.scene.objects, held.object_id if held else None)
        carried = (self.scene.object(held.object_id), pose_to_se3(held.grasp)) if held else None
        return lambda q: clear_tool_z(top, ik.tool_pose(q), carried)

    # -------------------------------------------------------------- failures

    def _destination(self) -> str:
        """The surface a place puts its object on (the failure's target)."""
        g = self.request.geometry
        assert g.placement is not None
        found = sorted(_support_of(self.scene, g, g.placement))
        if found:
            return found[0]
        others = [a for a in g.action.args if a != g.object_id]
        return others[-1] if others else g.object_id

    def _valid(self, seg: _Segment, q: Vector) -> bool:
        self.checks += 1
        return seg.is_valid(q)

    def _counted(self, seg: _Segment) -> Validity:
        def check(q: Vector) -> bool:
            self.checks += 1
            return seg.is_valid(q)

        return check

    def _movable(self, ids: Collection[str]) -> list[str]:
        held = self.request.state.held
        skip = {held.object_id} if held else set()
        return sorted(i for i in ids if i in self.object_ids and i not in skip)

    def _blocked(
        self, seg: _Segment, q: Vector, target: str, where: str, hint: str = ""
    ) -> MotionReply:
        self.checks += 1
        hits = seg.collisions(q)
        if not self.robot.within_limits(q, 1e-6):
            hits.add("joint limits")
        obstructors = self._movable(hits)
        what = ", ".join(sorted(hits)) or "nothing (numerical edge case)"
        return self._fail(
            f"{where} of {self.request.geometry.action} is in collision with {what}{hint}",
            obstructors=obstructors,
            target=target,
        )

    def _obstructors_along(self, seg: _Segment, a: Vector, b: Vector) -> list[str]:
        """Movable objects the direct joint-space move a -> b runs into: the likely
        reason no path was found (a search failure has no single blocking pose)."""
        hits: set[str] = set()
        span = float(np.max(np.abs(b - a)))
        n = max(1, int(np.ceil(span / CHECK_STEP)))
        for k in range(n + 1):
            q = a + (b - a) * (k / n)
            self.checks += 1
            hits |= seg.collisions(q)
        hits.discard(SELF)
        return self._movable(hits)

    def _fail(
        self,
        message: str,
        *,
        obstructors: list[str] | None = None,
        target: str | None = None,
        reason: Literal["no_path", "not_held"] = "no_path",
    ) -> MotionReply:
        g = self.request.geometry
        failure = Failure(
            # The request does not carry the action's index in the plan; the executive,
            # which knows it, is expected to set it.
            action_index=0,
            action=g.action,
            reason=reason,
            obstructors=obstructors or [],
            target=target if target is not None else g.object_id,
            message=message,
        )
        return MotionReply(status="failed", failure=failure)


# ---------------------------------------------------------------- helpers


def _action_kind(name: str) -> Literal["pick", "place"]:
    if name in PICK_ACTIONS:
        return "pick"
    if name in PLACE_ACTIONS:
        return "place"
    known = sorted(PICK_ACTIONS | PLACE_ACTIONS)
    raise ValueError(f"geometry.action.name: {name!r} is not one of {known}")


def _attempt_seed(seed: int, attempt: int) -> int:
    return int(np.random.SeedSequence([seed & 0xFFFF_FFFF_FFFF_FFFF, attempt]).generate_state(1)[0])


def _arm_q(field: str, q: list[float], robot: RobotModel, tolerance: float = 1e-6) -> Vector:
    """`q` as an arm vector clamped into the limits, if it is within `tolerance` of them."""
    arr = np.asarray(q, dtype=np.float64)
    if arr.shape != (robot.nq,):
        raise ValueError(f"{field}: expected {robot.nq} arm joint values, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: values must be finite")
    outside = (arr < robot.lower - tolerance) | (arr > robot.upper + tolerance)
    if np.any(outside):
        j = int(np.argmax(outside))
        raise ValueError(
            f"{field}: joint {j} = {arr[j]:g} is outside [{robot.lower[j]:g}, {robot.upper[j]:g}]"
        )
    return np.clip(arr, robot.lower, robot.upper)


def _support_of(scene: Scene, g: ActionGeometry, pose: Pose) -> frozenset[str]:
    """The surface the moved object stands on at `pose`: the one the action names (a
    surface, or a slot's surface), else the one whose top is at the object's bottom."""
    slot_owner = {slot.id: s.id for s in scene.surfaces for slot in s.slots}
    surfaces = {s.id for s in scene.surfaces}
    named = {
        a if a in surfaces else slot_owner[a]
        for a in g.action.args
        if a in surfaces or a in slot_owner
    }
    if named:
        return frozenset(named)
    obj = scene.object(g.object_id)
    bottom = pose.xyz[2] - _half_height(obj)
    best: tuple[float, str] | None = None
    for s in scene.surfaces:
        local = pose_to_se3(s.pose).actInv(np.array(pose.xyz, dtype=np.float64))
        inside = abs(local[0]) <= s.size[0] / 2 and abs(local[1]) <= s.size[1] / 2
        gap = abs(bottom - s.top_z())
        if inside and gap <= SUPPORT_TOLERANCE and (best is None or gap < best[0]):
            best = (gap, s.id)
    return frozenset({best[1]}) if best else frozenset()


def _half_height(obj: MovableObject) -> float:
    if isinstance(obj.geometry, Box):
        return obj.geometry.size[2] / 2.0
    return obj.geometry.height / 2.0
