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

The parts: the request and its segments (segments.py), the tool's straight line
(tool_line.py), the approach and carry search (search.py) and the failure diagnosis
(diagnosis.py); this module is the entry point, `plan_motion`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from proto.messages import MotionReply, MotionRequest, Trajectory
from services.geometry.collision import SELF
from services.geometry.timing import blended_parameterize, time_parameterize
from services.motion_planner.diagnosis import Diagnosis
from services.motion_planner.search import ROOMY_CARRY_CHECKS, Search
from services.motion_planner.segments import (
    CARRY_TILT_SLACK,
    CHECK_STEP,
    ESCAPE_RADIUS,
    MAX_CARRY_TILT,
    START_LIMIT_TOLERANCE,
    SUPPORT_TOLERANCE,
    Segment,
)
from services.motion_planner.smoothing import Vector, first_invalid_on_segment, path_is_valid
from services.motion_planner.tool_line import (
    LINE_MAX_JUMP,
    LINE_REFINEMENTS,
    LINE_STEP,
    LINE_TOLERANCE,
    LINE_TURN_STEP,
    ToolLine,
)

# The constants moved with their code; named here too for those that read them here.
__all__ = [
    "CARRY_TILT_SLACK",
    "CHECK_STEP",
    "ESCAPE_RADIUS",
    "LINE_MAX_JUMP",
    "LINE_REFINEMENTS",
    "LINE_STEP",
    "LINE_TOLERANCE",
    "LINE_TURN_STEP",
    "MAX_CARRY_TILT",
    "ROOMY_CARRY_CHECKS",
    "START_LIMIT_TOLERANCE",
    "SUPPORT_TOLERANCE",
    "MotionStats",
    "plan_motion",
    "plan_motion_with_stats",
]


@dataclass(frozen=True)
class MotionStats:
    """What a plan_motion call cost, for benchmarks (the reply has no room for it)."""

    validity_checks: int
    attempts: int
    approach_status: str
    approach_waypoints: int
    planning_s: float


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


class _ActionPlanner(ToolLine, Search, Diagnosis):
    """One plan_motion call: the request and its segments, the straight moves along
    the tool's line, the approach search and the failures, put together by `run`."""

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

    def _timed_approach(self, seg: Segment, path: list[Vector]) -> Trajectory:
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
