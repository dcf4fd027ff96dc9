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
    poses: list[BasePose]  # every `time_base_path` sample, start and goal exact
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
        timed, times = time_base_path(poses, base, options.turning_radius) if poses else ([], [])
        return BasePath(timed, times, status, checker.checks, time.perf_counter() - t0, msg)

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


def _pieces(poses: list[BasePose], turning_radius: float) -> list[tuple[int, int, float]]:
    """The path cut where it changes direction (forward <-> back) or curvature: (first
    step, last step, |curvature|) of each piece. The base stops at every cut: a jump in
    curvature at speed is a jump in yaw rate, which throws what stands in the tray. A
    step across the junction of an arc and a line has a curvature of its own, and is a
    piece of its own."""
    kinds = []
    for (x0, y0, a0), (x1, y1, a1) in zip(poses, poses[1:], strict=False):
        dx, dy = x1 - x0, y1 - y0
        forward = dx * math.cos(a0) + dy * math.sin(a0) >= 0.0
        length = max(math.hypot(dx, dy), 1e-12)
        kinds.append((forward, round(_wrapped(a1 - a0) / length * turning_radius, 3)))
    out = []
    k = 0
    while k < len(kinds):
        end = k
        while end + 1 < len(kinds) and kinds[end + 1] == kinds[k]:
            end += 1
        out.append((k, end, abs(kinds[k][1]) / turning_radius))
        k = end + 1
    return out


def time_base_path(poses: list[BasePose], base: MobileBase, turning_radius: float,
                   sample_dt: float = 0.02) -> tuple[list[BasePose], list[float]]:
    """`poses` (dense in length) timed rest to rest per piece (`_pieces`), each piece at
    the speed and acceleration its curvature k allows (v <= w_max / k, a <= alpha_max / k),
    returned sampled every `sample_dt` of time so that following the samples linearly
    keeps the speed ramps."""
    if len(poses) < 2:
        return list(poses), [0.0] * len(poses)
    arr = np.array(poses, dtype=np.float64)
    arr[:, 2] = np.unwrap(arr[:, 2])
    steps = np.hypot(np.diff(arr[:, 0]), np.diff(arr[:, 1]))
    out_poses: list[BasePose] = [poses[0]]
    out_times = [0.0]
    for first, last, curvature in _pieces(poses, turning_radius):
        v = base.max_speed
        a = base.max_acceleration
        if curvature > 0.0:
            v = min(v, base.max_yaw_rate / curvature)
            a = min(a, base.max_yaw_acceleration / curvature)
        lengths = np.concatenate([[0.0], np.cumsum(steps[first:last + 1])])
        total = float(lengths[-1])
        if total <= 0.0:
            continue
        duration = _rest_to_rest(total, v, a)
        n = max(1, math.ceil(duration / sample_dt))
        t0 = out_times[-1]
        for k in range(1, n + 1):
            tau = duration * k / n
            s = _distance_at(tau, total, v, a)
            row = np.array([np.interp(s, lengths, arr[first:last + 2, j]) for j in range(3)])
            out_poses.append((float(row[0]), float(row[1]), _wrapped(float(row[2]))))
            out_times.append(t0 + tau)
    out_poses[-1] = poses[-1]
    if len(out_poses) == 1:  # no way to go: the base stands still for one sample
        out_poses.append(poses[-1])
        out_times.append(sample_dt)
    return out_poses, out_times


def _rest_to_rest(total: float, v_max: float, a_max: float) -> float:
    v_peak = min(v_max, math.sqrt(a_max * total))
    return total / v_peak + v_peak / a_max


def _distance_at(t: float, total: float, v_max: float, a_max: float) -> float:
    """How far a rest-to-rest trapezoid over `total` has gone at time `t`."""
    v_peak = min(v_max, math.sqrt(a_max * total))
    ramp_t = v_peak / a_max
    duration = total / v_peak + ramp_t
    if t <= ramp_t:
        return 0.5 * a_max * t * t
    if t >= duration - ramp_t:
        left = max(0.0, duration - t)
        return total - 0.5 * a_max * left * left
    return 0.5 * a_max * ramp_t * ramp_t + v_peak * (t - ramp_t)
