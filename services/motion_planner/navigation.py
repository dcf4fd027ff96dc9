"""Base paths for a mobile manipulator: OMPL on Reeds-Shepp curves in SE(2), the whole
robot (chassis, tray and the arm stowed at home) checked with coal against the scene's
tables and objects, then timed within the base's speed and acceleration limits.

Reeds-Shepp curves (arcs of one turning radius and straight lines, forward or back) are
paths a skid-steer base can follow at a speed and yaw rate within its limits; the
drive stops at every change of direction. Why these values: NavigationOptions.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import ompl.base as ob
import ompl.geometric as og

from proto.scene import Scene
from services.common.robots import MobileBase
from services.geometry.footprint import FootprintChecker
from services.geometry.mobile import BasePose
from services.geometry.robot import RobotModel
from services.motion_planner.rrt import ompl_query, ompl_seed

NavStatus = Literal["solved", "invalid_start", "invalid_goal", "timeout"]


@dataclass(frozen=True)
class NavigationOptions:
    # Every robot part keeps this far (m) from a table or object: the docking error the
    # executive tolerates before it re-plans is about this size.
    clearance: float = 0.03
    # m; a skid-steer base turns in place, but an arc at 1 rad/s and 0.3 m/s wears its
    # tyres less than spinning and keeps the speed within both limits.
    turning_radius: float = 0.3
    # Path length (m, in the space's metric) between two checked states.
    check_step: float = 0.02
    # The search ends after this many validity checks (seeded determinism), or at the
    # wall bound, whichever comes first.
    check_budget: int = 40000
    timeout_s: float = 10.0
    # The region searched: the scene's tables and the two poses, grown by this (m).
    bounds_margin: float = 1.5
    simplify_rounds: int = 5


DEFAULT_NAVIGATION = NavigationOptions()


@dataclass(frozen=True)
class BasePath:
    poses: list[BasePose]  # dense, every `check_step`, start and goal exact
    times: list[float]  # s from the start, one per pose
    status: NavStatus
    validity_checks: int
    planning_s: float
    message: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "solved"

    @property
    def duration(self) -> float:
        return self.times[-1] if self.times else 0.0


def plan_base_path(
    robot: RobotModel,
    scene: Scene,
    start: BasePose,
    goal: BasePose,
    seed: int,
    options: NavigationOptions = DEFAULT_NAVIGATION,
) -> BasePath:
    """A timed, collision-free drive of the stowed robot from `start` to `goal`."""
    base = robot.facts.mobile
    if base is None:
        raise ValueError(f"robot: {robot.facts.name!r} has no mobile base")
    t0 = time.perf_counter()
    checker = FootprintChecker(robot, scene, np.asarray(robot.home), options.clearance)

    def outcome(poses: list[BasePose], status: NavStatus, msg: str = "") -> BasePath:
        times = time_base_path(poses, base, options.turning_radius) if poses else []
        return BasePath(poses, times, status, checker.checks, time.perf_counter() - t0, msg)

    for end, pose in (("start", start), ("goal", goal)):
        if not checker(pose):
            touched = sorted(checker.hits(pose))
            status: NavStatus = "invalid_start" if end == "start" else "invalid_goal"
            return outcome([], status, f"the robot at its {end} comes within "
                                       f"{options.clearance:g} m of {touched}")
    space = ob.ReedsSheppStateSpace(options.turning_radius)
    bounds = ob.RealVectorBounds(2)
    (x0, x1), (y0, y1) = _region(scene, start, goal, options.bounds_margin)
    bounds.setLow(0, x0)
    bounds.setHigh(0, x1)
    bounds.setLow(1, y0)
    bounds.setHigh(1, y1)
    space.setBounds(bounds)
    last_check = checker.checks + options.check_budget
    deadline = t0 + options.timeout_s

    def check(state: Any) -> bool:
        return checker((state.getX(), state.getY(), state.getYaw()))

    def spent() -> bool:
        return checker.checks >= last_check or time.perf_counter() >= deadline

    def search() -> list[BasePose] | None:
        setup = og.SimpleSetup(space)
        setup.setStateValidityChecker(check)
        si = setup.getSpaceInformation()
        si.setStateValidityCheckingResolution(options.check_step / space.getMaximumExtent())
        setup.setPlanner(og.RRTConnect(si))
        setup.setStartAndGoalStates(_state(space, start), _state(space, goal))
        setup.solve(ob.PlannerTerminationCondition(spent))
        if not setup.haveExactSolutionPath():
            return None
        path = og.PathGeometric(setup.getSolutionPath())
        simplifier = og.PathSimplifier(si)
        for _ in range(options.simplify_rounds):
            if not simplifier.reduceVertices(path):
                break
        length = path.length()
        # OMPL shares the states among the segments by length, rounding each share:
        # the margin keeps every gap within the step.
        path.interpolate(math.ceil(1.25 * length / options.check_step) + path.getStateCount())
        return [(path.getState(k).getX(), path.getState(k).getY(), path.getState(k).getYaw())
                for k in range(path.getStateCount())]

    poses = ompl_query(ompl_seed(seed), search)
    if poses is None:
        return outcome([], "timeout", f"no drive found in {options.check_budget} checks "
                                      f"or {options.timeout_s:g} s")
    if not all(checker(p) for p in poses):
        return outcome([], "timeout", "the interpolated drive touched an obstacle")
    poses[0], poses[-1] = start, goal
    return outcome(poses, "solved")


def _region(scene: Scene, start: BasePose, goal: BasePose, margin: float
            ) -> tuple[tuple[float, float], tuple[float, float]]:
    xs = [start[0], goal[0]]
    ys = [start[1], goal[1]]
    for s in scene.surfaces:
        half = 0.5 * math.hypot(s.size[0], s.size[1])
        xs += [s.pose.xyz[0] - half, s.pose.xyz[0] + half]
        ys += [s.pose.xyz[1] - half, s.pose.xyz[1] + half]
    return (min(xs) - margin, max(xs) + margin), (min(ys) - margin, max(ys) + margin)


def _state(space: ob.ReedsSheppStateSpace, pose: BasePose) -> Any:
    s = space.allocState()
    s.setX(float(pose[0]))
    s.setY(float(pose[1]))
    s.setYaw(float(pose[2]))
    return s


def _wrapped(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def time_base_path(poses: list[BasePose], base: MobileBase, turning_radius: float
                   ) -> list[float]:
    """Times for dense `poses` along which the base accelerates, cruises and brakes
    within its limits, stopping where it changes direction (forward <-> back).

    The path is cut at each reversal; each piece runs a trapezoidal profile in its
    arc length at the speed its arcs allow (a turn at radius r needs v <= w_max r)."""
    if len(poses) < 2:
        return [0.0] * len(poses)
    steps: list[float] = []
    forward: list[bool] = []
    for (x0, y0, a0), (x1, y1, _a1) in zip(poses, poses[1:], strict=False):
        dx, dy = x1 - x0, y1 - y0
        steps.append(math.hypot(dx, dy))
        forward.append(dx * math.cos(a0) + dy * math.sin(a0) >= 0.0)
    turning = [abs(_wrapped(b[2] - a[2])) > 1e-9 for a, b in zip(poses, poses[1:], strict=False)]
    times = [0.0]
    k = 0
    while k < len(steps):
        end = k
        while end + 1 < len(steps) and forward[end + 1] == forward[k]:
            end += 1
        piece = steps[k:end + 1]
        speed = base.max_speed
        if any(turning[k:end + 1]):
            speed = min(speed, base.max_yaw_rate * turning_radius,
                        math.sqrt(base.max_yaw_acceleration / base.max_yaw_rate) * turning_radius)
        times += _trapezoid(piece, speed, base.max_acceleration, times[-1])
        k = end + 1
    return times


def _trapezoid(steps: list[float], v_max: float, a_max: float, t_start: float) -> list[float]:
    """Times at the end of each step of a rest-to-rest move along `steps`."""
    total = sum(steps)
    # Too short to reach v_max: a triangle.
    v_peak = min(v_max, math.sqrt(a_max * total))
    ramp = v_peak * v_peak / (2.0 * a_max)
    duration = total / v_peak + v_peak / a_max if total > 0 else 0.0
    out: list[float] = []
    s = 0.0
    for step in steps:
        s += step
        if s <= ramp:
            t = math.sqrt(2.0 * s / a_max)
        elif s >= total - ramp:
            t = duration - math.sqrt(max(0.0, 2.0 * (total - s) / a_max))
        else:
            t = v_peak / a_max + (s - ramp) / v_peak
        out.append(t_start + t)
    return out
