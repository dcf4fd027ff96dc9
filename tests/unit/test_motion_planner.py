"""The motion planner: RRT-Connect paths, shortcutting, timing and plan_motion on a real scene."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from functools import partial

import numpy as np
import pytest

from proto.messages import Action, ActionGeometry, HeldObject, MotionRequest, Trajectory, WorldState
from proto.scene import Box, Cylinder, Goal, MovableObject, Pose, Scene
from services.common.scenarios import load_scene
from services.geometry import grasps
from services.geometry.collision import SAFETY_MARGIN, CollisionWorld
from services.geometry.ik import LOCAL_OPTIONS, IkSolver
from services.geometry.robot import load_robot
from services.geometry.timing import curve_parameterize, segment_duration
from services.geometry.transforms import pose_to_se3, se3_to_pose
from services.motion_planner import (
    MotionPlannerOptions,
    blended_parameterize,
    plan_motion,
    plan_motion_with_stats,
    solve,
    time_parameterize,
)
from services.motion_planner.clearance import CarryClearance
from services.motion_planner.overhead import over_the_top
from services.motion_planner.rrt import plan_path
from services.motion_planner.smoothing import (
    drop_redundant_waypoints,
    interpolate_segment,
    path_is_valid,
    path_length,
    segment_is_valid,
    shortcut,
)

FINE = 0.002  # rad: a much finer re-check than the planner's own 0.02
OPTIONS = MotionPlannerOptions()  # the defaults, as the service serves them

# ------------------------------------------------------------ a toy 7-D world

N = 7
LOWER, UPPER = -np.pi * np.ones(N), np.pi * np.ones(N)
START = np.array([-1.0, 0, 0, 0, 0, 0, 0])
GOAL = np.array([1.0, 0, 0, 0, 0, 0, 0])


def _wall(q: np.ndarray, grow: float) -> bool:
    """A wall across joint 0 that leaves a gap only at low joint-1 values."""
    return bool(abs(q[0]) < 0.3 + grow and q[1] > -2.0 - grow)


def planning_valid(q: np.ndarray) -> bool:
    # Planned against the wall grown by the check step, the path stays clear of the true
    # wall between checked states (no joint moves more than 0.02 between two of them).
    return not _wall(q, 0.02)


def true_valid(q: np.ndarray) -> bool:
    return not _wall(q, 0.0)


def test_rrt_connect_detours_around_an_obstacle_and_the_path_checks_densely() -> None:
    assert not segment_is_valid(planning_valid, START, GOAL, 0.02)  # no straight way
    out = solve(planning_valid, LOWER, UPPER, START, GOAL, timeout_s=5.0, seed=3)
    assert out.status == "solved" and out.path is not None
    np.testing.assert_array_equal(out.path[0], START)
    np.testing.assert_array_equal(out.path[-1], GOAL)
    assert path_is_valid(planning_valid, out.path, 0.02)
    assert path_is_valid(true_valid, out.path, FINE)
    assert min(q[1] for q in out.path) <= -2.0  # it went through the gap
    assert out.validity_checks > 0


def test_same_seed_same_path_and_another_seed_another_path() -> None:
    a = plan_path(planning_valid, LOWER, UPPER, START, GOAL, 5.0, seed=11)
    b = plan_path(planning_valid, LOWER, UPPER, START, GOAL, 5.0, seed=11)
    c = plan_path(planning_valid, LOWER, UPPER, START, GOAL, 5.0, seed=12)
    assert a is not None and b is not None and c is not None
    assert len(a) == len(b) and all(np.array_equal(p, q) for p, q in zip(a, b, strict=True))
    assert len(a) != len(c) or not all(np.array_equal(p, q) for p, q in zip(a, c, strict=True))


def test_a_free_straight_move_needs_no_search() -> None:
    out = solve(true_valid, LOWER, UPPER, START, START + 0.2, 1.0, seed=0)
    assert out.status == "direct" and out.path is not None and len(out.path) == 2


def test_invalid_ends_and_an_enclosed_goal_fail_without_a_path() -> None:
    inside = np.zeros(N)
    assert solve(true_valid, LOWER, UPPER, inside, GOAL, 1.0, 0).status == "invalid_start"
    assert solve(true_valid, LOWER, UPPER, START, inside, 1.0, 0).status == "invalid_goal"

    def boxed(q: np.ndarray) -> bool:  # the goal sits in a shell nothing can cross
        r = float(np.max(np.abs(q - GOAL)))
        return not 0.2 < r < 0.4

    out = solve(boxed, LOWER, UPPER, START, GOAL, timeout_s=0.3, seed=0)
    assert out.status == "timeout" and out.path is None


def test_a_search_bounded_in_checks_ends_at_the_same_sample_on_a_slow_machine() -> None:
    def boxed(q: np.ndarray) -> bool:  # no path: the search runs to its bound
        return not 0.2 < float(np.max(np.abs(q - GOAL))) < 0.4

    fast = solve(boxed, LOWER, UPPER, START, GOAL, 30.0, 0, check_budget=1500)
    slow = solve(_slowed(boxed), LOWER, UPPER, START, GOAL, 30.0, 0, check_budget=1500)
    assert fast.status == slow.status == "timeout"
    assert "1500 checks" in fast.message
    assert 1500 <= fast.validity_checks < 1600
    assert slow.validity_checks == fast.validity_checks
    assert slow.planning_s > fast.planning_s
    # A search that finds its path within the budget finds the same one either way.
    a = solve(planning_valid, LOWER, UPPER, START, GOAL, 30.0, 11, check_budget=100_000)
    b = solve(_slowed(planning_valid), LOWER, UPPER, START, GOAL, 30.0, 11,
              check_budget=100_000)
    assert a.status == b.status == "solved" and a.path is not None and b.path is not None
    assert a.validity_checks == b.validity_checks
    assert all(np.array_equal(p, q) for p, q in zip(a.path, b.path, strict=True))


def _slowed(valid: Callable[[np.ndarray], bool]) -> Callable[[np.ndarray], bool]:
    def slow(q: np.ndarray) -> bool:
        time.sleep(2e-5)  # every check several times as slow, as on a busy machine
        return valid(q)

    return slow


def test_bad_planner_input_names_the_field() -> None:
    with pytest.raises(ValueError, match="start: joint 0"):
        solve(true_valid, LOWER, UPPER, START - 10.0, GOAL, 1.0, 0)
    with pytest.raises(ValueError, match="goal: expected 7"):
        solve(true_valid, LOWER, UPPER, START, GOAL[:3], 1.0, 0)
    with pytest.raises(ValueError, match="timeout_s"):
        solve(true_valid, LOWER, UPPER, START, GOAL, 0.0, 0)
    with pytest.raises(ValueError, match="check_budget"):
        solve(true_valid, LOWER, UPPER, START, GOAL, 1.0, 0, check_budget=0)


def test_an_exception_in_the_validity_function_reaches_the_caller() -> None:
    def broken(q: np.ndarray) -> bool:
        if q[1] < -0.5:
            raise RuntimeError("checker broke")
        return planning_valid(q)

    with pytest.raises(RuntimeError, match="checker broke"):
        solve(broken, LOWER, UPPER, START, GOAL, 2.0, 0)


# ------------------------------------------------------------------ smoothing


def test_shortcut_keeps_the_path_valid_and_never_longer() -> None:
    zigzag = [START, np.array([-0.8, -2.5, 1, 0, 0, 0, 0]), np.array([0.0, -2.3, -1, 0, 0, 0, 0]),
              np.array([0.8, -2.5, 1, 0, 0, 0, 0]), GOAL]
    assert path_is_valid(planning_valid, zigzag, 0.02)
    short = shortcut(zigzag, planning_valid, np.random.default_rng(0), 0.02, iterations=100)
    assert path_is_valid(planning_valid, short, 0.02)
    assert path_length(short) < path_length(zigzag)
    np.testing.assert_array_equal(short[0], START)
    np.testing.assert_array_equal(short[-1], GOAL)


def test_redundant_waypoints_are_dropped_and_segments_interpolated_finely() -> None:
    a, b = np.zeros(2), np.array([1.0, 0.5])
    path = drop_redundant_waypoints([a, a, 0.5 * b, b, b])
    assert len(path) == 2
    states = interpolate_segment(a, b, 0.02)
    assert max(float(np.max(np.abs(states[k + 1] - states[k]))) for k in range(len(states) - 1)
               ) <= 0.02 + 1e-12


# --------------------------------------------------------------------- timing

VMAX = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
AMAX = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])


def _finite_differences(tr: Trajectory) -> tuple[np.ndarray, np.ndarray]:
    t, q = np.array(tr.t), np.array(tr.q)
    v = np.diff(q, axis=0) / np.diff(t)[:, None]
    centres = 0.5 * (t[1:] + t[:-1])
    a = np.diff(v, axis=0) / np.diff(centres)[:, None]
    return v, a


def _check_limits_and_ends(
    tr: Trajectory, path: list[np.ndarray], scale: float, acc_slack: float
) -> tuple[np.ndarray, np.ndarray]:
    """Within the scaled limits, from the first waypoint to the last, time increasing;
    the finite-difference velocities and accelerations."""
    v, a = _finite_differences(tr)
    assert np.all(np.abs(v) <= VMAX * scale * (1 + 1e-9))
    assert np.all(np.abs(a) <= AMAX * scale**2 * (1 + acc_slack))
    np.testing.assert_array_equal(tr.q[0], path[0])
    np.testing.assert_array_equal(tr.q[-1], path[-1])
    assert all(t1 > t0 for t0, t1 in zip(tr.t, tr.t[1:], strict=False))
    return v, a


@pytest.mark.parametrize("scale", [1.0, 0.4])
def test_time_parameterisation_respects_limits_and_starts_and_ends_at_rest(scale: float) -> None:
    rng = np.random.default_rng(5)
    path = [rng.uniform(-2, 2, N) for _ in range(5)]
    tr = time_parameterize(path, VMAX, AMAX, velocity_scale=scale, dt=0.01)
    v, _ = _check_limits_and_ends(tr, path, scale, acc_slack=1e-9)
    assert np.max(np.abs(v) / VMAX) > 0.9 * scale  # and it does use the velocity it has
    # at rest at both ends: the first and last intervals move at most a*dt/2 on average
    dt0, dt1 = tr.t[1] - tr.t[0], tr.t[-1] - tr.t[-2]
    assert np.all(np.abs(v[0]) <= AMAX * scale**2 * dt0)
    assert np.all(np.abs(v[-1]) <= AMAX * scale**2 * dt1)
    # every waypoint is a sample, so interpolating the samples never cuts a corner
    for w in path:
        assert any(np.array_equal(w, q) for q in np.array(tr.q))


@pytest.mark.parametrize("scale", [1.0, 0.4])
def test_blended_timing_keeps_the_limits_and_does_not_stop_at_corners(scale: float) -> None:
    rng = np.random.default_rng(7)
    path = [rng.uniform(-2, 2, N) for _ in range(6)]
    tr = blended_parameterize(path, VMAX, AMAX, velocity_scale=scale, dt=0.01)
    v, _ = _check_limits_and_ends(tr, path, scale, acc_slack=1e-6)
    exact = time_parameterize(path, VMAX, AMAX, velocity_scale=scale)
    assert tr.duration < 0.95 * exact.duration
    # It moves through every corner (no stop): the slowest interior sample is not at rest.
    speeds = np.max(np.abs(v) / (VMAX * scale), axis=1)
    assert float(np.min(speeds[5:-5])) > 0.01
    # Two waypoints: one straight move, the same as the exact law.
    two = blended_parameterize(path[:2], VMAX, AMAX, velocity_scale=scale)
    assert two.duration == pytest.approx(time_parameterize(path[:2], VMAX, AMAX, scale).duration)


def test_trapezoid_and_triangle_durations_and_velocity_scale() -> None:
    one = np.ones(1)
    assert segment_duration([0.0], [1.0], one, one) == pytest.approx(2.0)  # triangle
    assert segment_duration([0.0], [1.0], 0.5 * one, one) == pytest.approx(2.5)  # trapezoid
    path = [np.zeros(N), np.full(N, 0.7), np.zeros(N)]
    fast = time_parameterize(path, VMAX, AMAX, 1.0)
    slow = time_parameterize(path, VMAX, AMAX, 0.5)
    assert slow.duration == pytest.approx(2.0 * fast.duration)
    still = time_parameterize([np.zeros(N), np.zeros(N)], VMAX, AMAX)
    assert still.t == [0.0] and still.duration == 0.0


def test_bad_timing_input_names_the_field() -> None:
    with pytest.raises(ValueError, match="velocity_scale"):
        time_parameterize([np.zeros(N)], VMAX, AMAX, velocity_scale=0.0)
    with pytest.raises(ValueError, match="max_acceleration"):
        time_parameterize([np.zeros(N)], VMAX, -AMAX)
    with pytest.raises(ValueError, match=r"path\[1\]"):
        time_parameterize([np.zeros(N), np.zeros(3)], VMAX, AMAX)
    with pytest.raises(ValueError, match=r"path\[2\]"):
        blended_parameterize([np.zeros(N), np.ones(N), np.full(N, np.nan)], VMAX, AMAX)
    with pytest.raises(ValueError, match="velocity_scale"):
        blended_parameterize([np.zeros(N), np.ones(N)], VMAX, AMAX, velocity_scale=2.0)


# --------------------------------------------------- the real Panda and scene

# A side grasp of object_1 (IK solutions from services.geometry for the home seed).
PICK_PRE = [-0.51965, 1.13399, -0.23174, -1.30026, 1.53344, 1.26564, 1.47354]
PICK_Q = [-0.41669, 1.07538, -0.18659, -1.40343, 1.58344, 1.37181, 1.44761]
PICK_POST = [-0.40743, 0.96044, -0.19521, -1.48044, 1.57717, 1.36689, 1.48558]
GRASP = Pose(xyz=(0.0, 0.0, 0.0), rpy=(math.pi / 2, -math.pi / 8, -math.pi / 2))
# Placing it at (0.35, -0.25) on the table with that grasp.
PLACEMENT = Pose(xyz=(0.35, -0.25, 0.096))
PLACE_PRE = [-0.61088, 0.71095, -0.48044, -2.03041, 1.11093, 1.07914, 1.03257]
PLACE_Q = [-0.6341, 0.83583, -0.44589, -1.96818, 1.12891, 1.10206, 0.9741]
PLACE_POST = [-0.76173, 0.945, -0.47405, -1.75393, 1.07233, 0.98794, 1.00055]


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("clutter_table/15/problem_0")


def _home_state(scene: Scene) -> WorldState:
    return WorldState(scene=scene, q=list(load_robot("panda").home))


def _pick(scene: Scene) -> ActionGeometry:
    return ActionGeometry(
        action=Action(name="pick", args=["object_1", "table"]), object_id="object_1",
        pre_q=PICK_PRE, q=PICK_Q, post_q=PICK_POST, grasp=GRASP,
        object_pose=scene.object("object_1").pose,
    )


def _holding_state(scene: Scene) -> WorldState:
    return WorldState(scene=scene, q=PICK_POST, held=HeldObject(object_id="object_1", grasp=GRASP))


def _place(scene: Scene) -> ActionGeometry:
    return ActionGeometry(
        action=Action(name="place", args=["object_1", "table"]), object_id="object_1",
        pre_q=PLACE_PRE, q=PLACE_Q, post_q=PLACE_POST, grasp=GRASP, placement=PLACEMENT,
        object_pose=scene.object("object_1").pose,
    )


def test_panda_path_from_home_to_near_the_table_is_collision_free(scene: Scene) -> None:
    robot = load_robot("panda")
    state = _home_state(scene)
    world = CollisionWorld(robot, state)
    goal = np.array(PICK_PRE)
    assert world.is_valid(goal) and world.tool_pose(goal).translation[2] < 0.15
    assert not segment_is_valid(world.is_valid, robot.home, goal, 0.02)  # a search is needed
    out = solve(world.is_valid, robot.lower, robot.upper, robot.home, goal, 10.0, seed=0)
    assert out.status == "solved" and out.path is not None
    assert path_is_valid(world.is_valid, out.path, 0.02)
    # the robot's real geometry (no safety margin) is clear at a ten times finer step
    exact = CollisionWorld(robot, state, margin=0.0)
    assert path_is_valid(exact.is_valid, out.path, FINE)


def _samples_valid(tr: Trajectory, valid: Callable[[np.ndarray], bool]) -> bool:
    """Every sample and every state interpolated between samples (what a controller
    following the trajectory passes through) is valid."""
    return path_is_valid(valid, [np.array(q) for q in tr.q], 0.02)


def test_pick_then_place_on_the_real_scene(scene: Scene) -> None:
    robot = load_robot("panda")
    state = _home_state(scene)
    pick = _pick(scene)
    reply, stats = plan_motion_with_stats(MotionRequest(state=state, geometry=pick, seed=0))
    assert reply.status == "ok", reply.failure
    assert reply.approach and reply.engage and reply.retreat
    assert stats.validity_checks > 0 and reply.elapsed_s > 0
    np.testing.assert_allclose(reply.approach.q[0], robot.home)
    np.testing.assert_allclose(reply.approach.q[-1], PICK_PRE)
    np.testing.assert_allclose(reply.engage.q[-1], PICK_Q)
    np.testing.assert_allclose(reply.retreat.q[-1], PICK_POST)
    world = CollisionWorld(robot, state)
    assert _samples_valid(reply.approach, world.is_valid)
    assert _samples_valid(reply.engage, partial(world.is_valid, ignore={"object_1"}))
    lifted = CollisionWorld(robot, _holding_state(scene))
    assert _samples_valid(reply.retreat, partial(lifted.is_valid, held_may_touch={"table"}))
    # the lift does start with the object on the table: that is why the table is allowed
    assert not lifted.is_valid(np.array(PICK_Q)) and lifted.is_valid(np.array(PICK_POST))
    for tr in (reply.approach, reply.engage, reply.retreat):
        v, a = _finite_differences(tr)
        assert np.all(np.abs(v) <= robot.max_velocity * (1 + 1e-9))
        assert np.all(np.abs(a) <= robot.max_acceleration * (1 + 1e-9))

    holding = _holding_state(scene)
    place = plan_motion(MotionRequest(state=holding, geometry=_place(scene), seed=0))
    assert place.status == "ok", place.failure
    assert place.approach and place.engage and place.retreat
    np.testing.assert_allclose(place.approach.q[0], PICK_POST)
    np.testing.assert_allclose(place.retreat.q[-1], PLACE_POST)
    assert _samples_valid(place.approach, lifted.is_valid)


def test_plan_motion_is_deterministic_for_a_seed(scene: Scene) -> None:
    req = MotionRequest(state=_home_state(scene), geometry=_pick(scene), seed=7)
    a, b = plan_motion(req), plan_motion(req)
    assert a.approach is not None and b.approach is not None
    assert a.approach.q == b.approach.q and a.approach.t == b.approach.t


def test_an_object_in_the_way_of_the_engage_is_reported(scene: Scene) -> None:
    robot = load_robot("panda")
    world = CollisionWorld(robot, _home_state(scene))
    # put object_2 where the fingers pass halfway between pre_q and q
    mid = 0.5 * (np.array(PICK_PRE) + np.array(PICK_Q))
    xyz = world.tool_pose(mid).translation
    moved = scene.model_copy(deep=True)
    moved.object("object_2").pose = Pose(xyz=(float(xyz[0]), float(xyz[1]), 0.096))
    reply = plan_motion(MotionRequest(state=_home_state(moved), geometry=_pick(moved)))
    assert reply.status == "failed" and reply.failure is not None
    assert reply.failure.reason == "no_path"
    assert "object_2" in reply.failure.obstructors
    assert reply.failure.target == "object_1"
    assert reply.approach is None


def test_a_start_touching_an_object_escapes_but_one_in_the_table_is_reported(
    scene: Scene,
) -> None:
    robot = load_robot("panda")
    world = CollisionWorld(robot, _home_state(scene))
    xyz = world.tool_pose(robot.home).translation
    moved = scene.model_copy(deep=True)
    moved.object("object_5").pose = Pose(xyz=(float(xyz[0]), float(xyz[1]), float(xyz[2])))
    reply = plan_motion(MotionRequest(state=_home_state(moved), geometry=_pick(moved)))
    assert reply.status == "ok" and reply.approach is not None
    # Only near the start is the contact tolerated: the rest of the path is clear.
    escaped = CollisionWorld(robot, _home_state(moved))
    far = [q for q in reply.approach.q if np.max(np.abs(np.subtract(q, robot.home))) > 0.15]
    assert far and all(escaped.is_valid(np.asarray(q)) for q in far)

    sunk = robot.home.copy()
    sunk[1], sunk[3] = 1.7, -0.2  # shoulder down, elbow open: the hand in the table
    assert "table" in world.collisions(sunk)
    reply = plan_motion(MotionRequest(state=WorldState(scene=scene, q=list(sunk)),
                                      geometry=_pick(scene)))
    assert reply.failure is not None and "start configuration" in reply.failure.message


def test_place_without_holding_the_object_is_not_held(scene: Scene) -> None:
    reply = plan_motion(MotionRequest(state=_home_state(scene), geometry=_place(scene)))
    assert reply.status == "failed" and reply.failure is not None
    assert reply.failure.reason == "not_held"


def test_bad_motion_requests_name_the_field(scene: Scene) -> None:
    pick = _pick(scene)
    with pytest.raises(ValueError, match="geometry.action.name"):
        plan_motion(MotionRequest(
            state=_home_state(scene),
            geometry=pick.model_copy(update={"action": Action(name="fly", args=[])}),
        ))
    with pytest.raises(ValueError, match="state.q"):
        plan_motion(MotionRequest(state=WorldState(scene=scene, q=[0.0] * 6), geometry=pick))
    with pytest.raises(ValueError, match="geometry.pre_q: joint 3"):
        bad = pick.model_copy(update={"pre_q": [0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0]})
        plan_motion(MotionRequest(state=_home_state(scene), geometry=bad))


def test_bad_planner_options_name_the_field() -> None:
    with pytest.raises(ValueError, match="carry_clearance"):
        MotionPlannerOptions(carry_clearance=0.0)
    with pytest.raises(ValueError, match="resolution"):
        MotionPlannerOptions(resolution=2.0)
    with pytest.raises(ValueError, match="line_refinements"):
        MotionPlannerOptions(line_refinements=())
    with pytest.raises(ValueError, match="search_checks"):
        MotionPlannerOptions(search_checks=0)


# ------------------------------------------------------- over the clutter


def _wall_scene() -> Scene:
    """A wall 0.2 m high between two spots on the table, and a can beyond it."""
    wall = MovableObject(
        id="wall", geometry=Box(size=(0.3, 0.03, 0.2)), pose=Pose(xyz=(0.55, 0.0, 0.1))
    )
    can = MovableObject(
        id="can", geometry=Cylinder(radius=0.015, height=0.2), pose=Pose(xyz=(0.5, 0.2, 0.096))
    )
    table = load_scene("clutter_table/15/problem_0").surfaces[0]
    return Scene(name="wall", surfaces=[table], objects=[wall, can], goal=Goal(holding="can"))


def _side_grasp_q(
    world: CollisionWorld, ik: IkSolver, xy: tuple[float, float], back: float = 0.0
) -> np.ndarray:
    tool = pose_to_se3(Pose(xyz=(xy[0], xy[1], 0.096))) * grasps.tool_in_object(
        Cylinder(radius=0.015, height=0.2), 3 * math.pi / 4
    )
    tool = grasps.backed_off(tool, back) if back else tool
    home = load_robot("panda").home
    q, _ = ik.solve_filtered(tool, home, np.random.default_rng(0), world.is_valid)
    assert q is not None
    return q


def test_over_the_top_goes_up_across_and_down_where_the_straight_move_is_blocked() -> None:
    robot = load_robot("panda")
    world = CollisionWorld(robot, WorldState(scene=_wall_scene(), q=list(robot.home)))
    ik = IkSolver(robot)
    a = _side_grasp_q(world, ik, (0.5, -0.2))
    b = _side_grasp_q(world, ik, (0.5, 0.2), back=0.08)
    assert not segment_is_valid(world.is_valid, a, b, 0.02)
    path = over_the_top(world.is_valid, ik, a, b, lambda q: 0.29, 0.02, lambda x, y: None)
    assert path is not None and path_is_valid(world.is_valid, path, 0.02)
    np.testing.assert_allclose(path[0], a)
    np.testing.assert_allclose(path[-1], b)
    heights = [float(ik.tool_pose(q).translation[2]) for q in path]
    assert max(heights) >= 0.29 - 1e-3  # over the wall's top at 0.2
    # Unreachable height: no such path (and the caller falls back to a search).
    assert over_the_top(world.is_valid, ik, a, b, lambda q: 2.0, 0.02, lambda x, y: None) is None


def test_a_blocked_approach_is_planned_over_the_top_without_a_search() -> None:
    robot = load_robot("panda")
    scene = _wall_scene()
    state = WorldState(scene=scene, q=list(robot.home))
    world = CollisionWorld(robot, state)
    ik = IkSolver(robot)
    start = _side_grasp_q(world, ik, (0.5, -0.2))
    pre = _side_grasp_q(world, ik, (0.5, 0.2), back=0.08)
    grasp_q = ik.solve(
        pose_to_se3(scene.object("can").pose)
        * grasps.tool_in_object(Cylinder(radius=0.015, height=0.2), 3 * math.pi / 4),
        pre, np.random.default_rng(0), LOCAL_OPTIONS,
    )
    assert grasp_q is not None
    post = ik.solve(grasps.lifted(ik.tool_pose(grasp_q)), grasp_q, np.random.default_rng(0),
                    LOCAL_OPTIONS)
    assert post is not None
    tool_in_can = pose_to_se3(scene.object("can").pose).inverse() * ik.tool_pose(grasp_q)
    pick = ActionGeometry(
        action=Action(name="pick", args=["can", "table"]), object_id="can",
        pre_q=list(pre), q=list(grasp_q), post_q=list(post),
        grasp=se3_to_pose(tool_in_can.inverse()), object_pose=scene.object("can").pose,
    )
    req = MotionRequest(state=state.model_copy(update={"q": list(start)}), geometry=pick, seed=0)
    reply, stats = plan_motion_with_stats(req)
    assert reply.status == "ok", reply.failure
    assert stats.approach_status == "overhead"
    assert reply.approach is not None
    assert _samples_valid(reply.approach, world.is_valid)
    assert max(float(ik.tool_pose(q).translation[2]) for q in reply.approach.q) > 0.25


# ------------------------------------------------ room around a carried object


def _carry_clearance(state: WorldState, ends: list[np.ndarray]) -> CarryClearance:
    assert state.held is not None
    world = CollisionWorld(load_robot("panda"), state)
    return CarryClearance(world, state.scene.objects, state.held, ends)


def test_a_neighbour_closer_than_the_carry_clearance_is_refused_away_from_the_ends(
    scene: Scene,
) -> None:
    holding = _holding_state(scene)
    robot = load_robot("panda")
    world = CollisionWorld(robot, holding)
    q = np.array(PLACE_PRE)
    carried = world.tool_pose(q) * pose_to_se3(GRASP)
    centre = carried.translation
    radius = scene.object("object_1").geometry.radius  # type: ignore[union-attr]

    def with_neighbour(gap: float) -> WorldState:
        # An upright cylinder beside the carried one, `gap` between their surfaces.
        at = (float(centre[0]), float(centre[1] + 2 * radius + gap), float(centre[2]))
        near = MovableObject(
            id="near", geometry=Cylinder(radius=radius, height=0.2), pose=Pose(xyz=at)
        )
        return holding.model_copy(
            update={"scene": scene.model_copy(update={"objects": [*scene.objects, near]})}
        )

    close = with_neighbour(SAFETY_MARGIN + OPTIONS.carry_clearance / 2)
    assert CollisionWorld(robot, close).is_valid(q)  # the safety margin alone lets it pass
    assert not _carry_clearance(close, [np.array(PICK_POST)]).is_clear(q)
    # Straight above an end of the carry, neighbours may stand that close.
    assert _carry_clearance(close, [np.array(PICK_POST), q]).is_clear(q)
    roomy = with_neighbour(SAFETY_MARGIN + OPTIONS.carry_clearance + 0.005)
    assert _carry_clearance(roomy, [np.array(PICK_POST)]).is_clear(q)


def test_a_carry_keeps_its_clearance_where_it_can_and_does_without_where_it_cannot(
    scene: Scene,
) -> None:
    holding = _holding_state(scene)
    req = MotionRequest(state=holding, geometry=_place(scene), seed=0)
    reply, stats = plan_motion_with_stats(req)
    assert reply.status == "ok" and reply.approach is not None, reply.failure
    room = _carry_clearance(holding, [np.array(PICK_POST), np.array(PLACE_PRE)])
    assert _samples_valid(reply.approach, room.is_clear)
    assert stats.attempts == 1

    # No room anywhere away from the ends: the carry is searched for again, as tight
    # as the safety margin allows.
    tight, tight_stats = plan_motion_with_stats(req, MotionPlannerOptions(carry_clearance=1.0))
    assert tight.status == "ok" and tight.approach is not None, tight.failure
    assert tight_stats.attempts >= 2
    lifted = CollisionWorld(load_robot("panda"), holding)
    assert _samples_valid(tight.approach, lifted.is_valid)


# ------------------------------------------------- straight moves of the tool


@pytest.mark.parametrize("scale", [1.0, 0.4])
def test_a_smooth_curve_is_timed_within_the_limits_without_stopping(scale: float) -> None:
    # A dense sampling of a smooth joint curve, as IK along a tool line gives.
    s = np.linspace(0.0, 1.0, 12)
    path = [np.array([0.3 * x, 0.2 * x**2, -0.1 * x, 0.05 * np.sin(3 * x), 0, 0, x / 4]) for x in s]
    tr = curve_parameterize(path, VMAX, AMAX, velocity_scale=scale, dt=0.01)
    v, _ = _check_limits_and_ends(tr, path, scale, acc_slack=0.05)
    speeds = np.max(np.abs(v) / (VMAX * scale), axis=1)
    assert np.min(speeds[len(speeds) // 4 : -len(speeds) // 4]) > 0.05  # no stop midway
    exact = time_parameterize(path, VMAX, AMAX, velocity_scale=scale)
    assert tr.duration < 0.8 * exact.duration


# Measured on non_monotonic/8_cylinders (Panda, h=inf, seed 4): the IK waypoints of the
# 8 cm engage of unstack(object_0, surface_4), 1 cm apart. The arm is near stretched:
# the last centimetre turns joint 1 by 0.16 rad and joint 4 by 0.29, and joints 2 and
# 5 start at their limits.
STRETCHED_LINE = [
    [0.49154, 1.76280, -1.45287, -1.37647, -2.86482, 2.18604, 2.17106],
    [0.45920, 1.75049, -1.44929, -1.31488, -2.87185, 2.21497, 2.15427],
    [0.42531, 1.73834, -1.44441, -1.25044, -2.87887, 2.24522, 2.13710],
    [0.38873, 1.72672, -1.43848, -1.18113, -2.88570, 2.27771, 2.11933],
    [0.34982, 1.71712, -1.43152, -1.10743, -2.89167, 2.31224, 2.09970],
    [0.30293, 1.70835, -1.42403, -1.01931, -2.89676, 2.35326, 2.07881],
    [0.24452, 1.70207, -1.41663, -0.91008, -2.89730, 2.40376, 2.05503],
    [0.16930, 1.69857, -1.40812, -0.77028, -2.89730, 2.46780, 2.02569],
    [0.00731, 1.70049, -1.38393, -0.47569, -2.89730, 2.59868, 1.96023],
]


def test_a_tool_line_that_speeds_up_in_the_joints_is_swept_without_crossing_a_limit() -> None:
    robot = load_robot("panda")
    path = [np.array(q) for q in STRETCHED_LINE]
    tr = curve_parameterize(path, VMAX, AMAX)  # the Panda's rated limits
    # Within the rated limits, and never past a joint's waypoints: the line starts at
    # two joint limits, which a spline overshooting its waypoints crossed.
    _check_limits_and_ends(tr, path, 1.0, acc_slack=0.05)
    q = np.array(tr.q)
    lo, hi = np.min(path, axis=0), np.max(path, axis=0)
    assert np.all(q >= lo - 1e-9) and np.all(q <= hi + 1e-9)
    assert all(robot.within_limits(x, 1e-6) for x in q)
    # Slow only where the joints must be: one speed for the whole line, set by its last
    # centimetre, took 2.0 s, and stopping at every waypoint 1.46 s.
    exact = time_parameterize(path, VMAX, AMAX)
    assert tr.duration < 0.7 * exact.duration


# Measured on non_monotonic/8_cylinders (Panda), engages of unstack(object_0, surface_4):
# (pre_q, q, post_q, the grasp's pitch). The first's straight joint move takes the tool
# 28 mm off the line to the grasp, with 25 mm between either open finger and the
# cylinder; the second's 49 mm (it pushed the cylinder off the table), and near the
# stretched arm its line is found only at a step finer than 1 cm.
STRAYING_ENGAGES = {
    "28 mm": (
        [2.69085, -1.0257, -2.73056, -1.33323, -2.63904, 2.17186, 0.10263],
        [2.75039, -1.50078, -2.58234, -0.47767, -2.6691, 2.52051, -0.18945],
        [2.69718, -1.32985, -2.59737, -0.68718, -2.61939, 2.47684, -0.19661],
        (-math.pi / 2, -0.90796, math.pi / 2),
    ),
    "49 mm, stretched": (
        [-0.35265, 0.96852, -0.02098, -1.32065, 2.52106, 2.31214, 1.25426],
        [-0.18537, 1.49018, -0.40334, -0.44621, 2.59334, 2.59554, 1.685],
        [-0.1567, 1.30209, -0.35938, -0.66534, 2.5428, 2.56084, 1.66853],
        (math.pi / 2, -1.49119, -math.pi / 2),
    ),
}


@pytest.mark.parametrize("case", sorted(STRAYING_ENGAGES))
def test_an_engage_that_strays_in_joint_space_follows_the_tool_line(case: str) -> None:
    full = load_scene("non_monotonic/8_cylinders")
    # object_1 (at surface_5, beside it) had been moved away by then
    objects = [
        o.model_copy(update={"pose": Pose(xyz=(0.5, 0.5, o.pose.xyz[2]))}) if o.id == "object_1"
        else o
        for o in full.objects
    ]
    scene = full.model_copy(update={"objects": objects})
    robot = load_robot("panda")
    pre_q, q_grasp, post_q, grasp_rpy = STRAYING_ENGAGES[case]
    pre, q, post = np.array(pre_q), np.array(q_grasp), np.array(post_q)
    obj = scene.object("object_0")
    pick = ActionGeometry(
        action=Action(name="unstack", args=["object_0", "surface_4"]), object_id="object_0",
        pre_q=list(pre), q=list(q), post_q=list(post),
        grasp=Pose(xyz=(0.08, 0.0, 0.0), rpy=grasp_rpy),
        object_pose=obj.pose,
    )
    ik = IkSolver(robot)

    def strays(qs: list[np.ndarray]) -> float:
        a, b = ik.tool_pose(qs[0]).translation, ik.tool_pose(qs[-1]).translation
        worst = 0.0
        for c in qs:
            p = ik.tool_pose(c).translation
            u = float(np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0))
            worst = max(worst, float(np.linalg.norm(p - (a + u * (b - a)))))
        return worst

    assert strays([pre + (q - pre) * k / 20 for k in range(21)]) > 0.02
    state = WorldState(scene=scene, q=list(pre))
    reply = plan_motion(MotionRequest(state=state, geometry=pick, seed=0))
    assert reply.status == "ok" and reply.engage is not None, reply.failure
    engage = [np.array(c) for c in reply.engage.q]
    np.testing.assert_allclose(engage[0], pre)
    np.testing.assert_allclose(engage[-1], q)
    assert strays(engage) < 0.003
    v, a = _finite_differences(reply.engage)
    assert np.all(np.abs(v) <= robot.max_velocity * (1 + 1e-9))
    assert np.all(np.abs(a) <= robot.max_acceleration * (1 + 0.05))


def test_a_carry_over_a_wall_keeps_moving_through_its_corners_and_stays_upright() -> None:
    # Carries are blended as empty-hand approaches are: the corners of the path over
    # the wall (up, across, down) are cut at speed instead of stopped at, and every
    # sample stays clear with the can in the hand and within the carry's tilt.
    robot = load_robot("panda")
    scene = _wall_scene()
    empty = CollisionWorld(robot, WorldState(scene=scene, q=list(robot.home)))
    ik = IkSolver(robot)
    rng = np.random.default_rng(0)
    yaw = 3 * math.pi / 4
    grasp = se3_to_pose(grasps.tool_in_object(Cylinder(radius=0.015, height=0.2), yaw).inverse())
    held = HeldObject(object_id="can", grasp=grasp)
    picked = _side_grasp_q(empty, ik, (0.5, -0.2))
    start = ik.solve(grasps.lifted(ik.tool_pose(picked)), picked, rng, LOCAL_OPTIONS)
    q = _side_grasp_q(empty, ik, (0.5, 0.2))
    pre = ik.solve(grasps.lifted(ik.tool_pose(q)), q, rng, LOCAL_OPTIONS)
    post = ik.solve(grasps.backed_off(ik.tool_pose(q), 0.08), q, rng, LOCAL_OPTIONS)
    assert start is not None and pre is not None and post is not None
    place = ActionGeometry(
        action=Action(name="place", args=["can", "table"]), object_id="can",
        pre_q=list(pre), q=list(q), post_q=list(post), grasp=grasp,
        placement=Pose(xyz=(0.5, 0.2, 0.096)), object_pose=scene.object("can").pose,
    )
    state = WorldState(scene=scene, q=list(start), held=held)
    reply, stats = plan_motion_with_stats(MotionRequest(state=state, geometry=place, seed=0))
    assert reply.status == "ok", reply.failure
    assert reply.approach is not None
    assert stats.approach_status == "overhead"  # a path with corners
    carry = CollisionWorld(robot, state)
    axis = pose_to_se3(grasp).rotation[:, 2]
    for sample in reply.approach.q:
        qs = np.array(sample)
        assert carry.is_valid(qs)
        tilt = math.acos(min(1.0, float(ik.tool_pose(qs).rotation[2] @ axis)))
        assert tilt <= OPTIONS.max_carry_tilt + 1e-9
    v, _ = _finite_differences(reply.approach)
    speed = np.linalg.norm(v, axis=1)
    # Once up to speed, the arm never comes to rest until it slows for the end (the
    # exact law stops at every corner, down to ~0.05 rad/s at its nearest samples).
    fast = np.flatnonzero(speed > 0.5 * speed.max())
    assert speed[fast[0] : fast[-1] + 1].min() > 0.3 * speed.max()
