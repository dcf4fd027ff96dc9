"""plan_motion: the approach, engage and retreat of one pick or place.

approach  state.q -> pre_q   RRT-Connect, against everything
engage    pre_q -> q         straight in joint space; pick: the target is ignored (the
                             fingers surround it); place: the held object may touch the
                             destination surface
retreat   q -> post_q        straight in joint space; pick: the object is attached and may
                             touch the surface it is lifted from; place: the object is
                             released at its placement and ignored

Every segment is checked at `MotionPlannerOptions.check_step` per joint; the cheap
straight segments first, so an action that cannot be engaged fails without a search.

The parts: the request and its segments (segments.py), the tool's straight line
(tool_line.py), the approach and carry search (search.py) and the failure diagnosis
(diagnosis.py); this module is the entry point, `plan_motion`. Every tuned number is a
field of the one `MotionPlannerOptions` (options.py) a call is given.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from proto.messages import NAVIGATE, MotionReply, MotionRequest, Trajectory
from services.geometry.collision import SELF
from services.geometry.timing import blended_parameterize, time_parameterize
from services.motion_planner.diagnosis import Diagnosis
from services.motion_planner.drive import plan_drive
from services.motion_planner.options import DEFAULT_OPTIONS, MotionPlannerOptions
from services.motion_planner.search import Search
from services.motion_planner.segments import Segment
from services.motion_planner.smoothing import Vector, first_invalid_on_segment, path_is_valid
from services.motion_planner.tool_line import ToolLine

__all__ = ["MotionPlannerOptions", "MotionStats", "plan_motion", "plan_motion_with_stats"]


@dataclass(frozen=True)
class MotionStats:
    """What a plan_motion call cost, for benchmarks (the reply has no room for it)."""

    validity_checks: int
    attempts: int
    approach_status: str
    approach_waypoints: int
    planning_s: float


def plan_motion(
    request: MotionRequest, options: MotionPlannerOptions = DEFAULT_OPTIONS
) -> MotionReply:
    """The three timed segments of `request.geometry`, or a failure saying what blocks."""
    return plan_motion_with_stats(request, options)[0]


def plan_motion_with_stats(
    request: MotionRequest, options: MotionPlannerOptions = DEFAULT_OPTIONS
) -> tuple[MotionReply, MotionStats]:
    t0 = time.perf_counter()
    if request.geometry.action.name == NAVIGATE:
        drive = plan_drive(request, options)
        drive.elapsed_s = time.perf_counter() - t0
        return drive, MotionStats(0, 1, drive.status, 0, drive.elapsed_s)
    planner = _ActionPlanner(request, options)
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
        step, tolerance = self.options.check_step, self.options.limit_tolerance
        target = g.object_id if self.kind == "pick" else self._destination()

        if not self._valid(approach, self.pre):
            return self._blocked(approach, self.pre, target, "the approach pose pre_q"), "goal"
        straight: dict[str, Trajectory] = {}
        for name, seg, a, b in (
            ("engage", engage, self.pre, self.q),
            ("retreat", retreat, self.q, self.post),
        ):
            strays = self._strays(a, b) > self.options.line_tolerance
            line = self._tool_line(a, b) if strays else None
            if line is not None and path_is_valid(self._counted(seg), line, step):
                straight[name] = self._timed_line(seg, line)
                continue
            bad = first_invalid_on_segment(self._counted(seg), a, b, step)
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
                and self.robot.within_limits(self.start, tolerance)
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
        tilt included, and it is quicker; else stopping at each waypoint, exactly on the
        checked path. Carries are blended too: with the pads' torsional friction a
        blended carry leaves the object as upright as one that stops, and saves robot
        time (docs/decisions/0010-timing-blending-and-early-release.md)."""
        opts, scale = self.options, self.request.velocity_scale
        vmax, amax = self.robot.max_velocity, self.robot.max_acceleration
        exact = time_parameterize(path, vmax, amax, scale, opts.sample_dt)
        if len(path) < 3 or not opts.blend_corners:
            return exact
        blended = blended_parameterize(path, vmax, amax, scale, opts.sample_dt)
        samples = [np.asarray(q, dtype=np.float64) for q in blended.q]
        if blended.t[-1] < exact.t[-1] and path_is_valid(
            self._counted(seg), samples, opts.check_step
        ):
            return blended
        return exact
