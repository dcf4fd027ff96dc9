"""Base paths of the Husky + UR5: OMPL Reeds-Shepp drives that keep the whole stowed
robot clear of the tables and of anything on the floor, timed within the base's limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from proto.messages import WorldState
from proto.scene import Pose, RobotSpec, Scene, Surface
from services.common.robots import HUSKY
from services.common.scenarios import load_scene
from services.geometry.collision import CollisionWorld
from services.geometry.robot import RobotModel, load_robot
from services.motion_planner.navigation import (
    BasePath,
    BasePose,
    NavigationOptions,
    plan_base_path,
    time_base_path,
)

DOCK_1: BasePose = (0.0, 0.9, math.pi / 2)
DOCK_2: BasePose = (0.0, -0.9, -math.pi / 2)
DOCK_3: BasePose = (1.55, 0.0, 0.0)


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("husky_ur5")


def with_crate(scene: Scene) -> Scene:
    """A 0.6 m crate on the floor between the first two docks, in the straight way."""
    crate = Surface(id="crate", pose=Pose(xyz=(0.0, 0.0, 0.3)), size=(0.6, 0.6, 0.6))
    return scene.model_copy(update={"surfaces": [*scene.surfaces, crate]})


def clear_everywhere(robot: RobotModel, scene: Scene, path: BasePath) -> None:
    """Every pose of the drive checked again by the planners' collision world (the
    robot's full collision model through Pinocchio), not the drive's own checker."""
    for x, y, yaw in path.poses:
        base = Pose(xyz=(x, y, 0.0), rpy=(0.0, 0.0, yaw))
        placed = scene.model_copy(update={"robot": RobotSpec(name="husky_ur5", base=base)})
        world = CollisionWorld(robot, WorldState(scene=placed, q=list(robot.home)))
        assert world.collisions(robot.home) == set(), (x, y, yaw)


def test_a_drive_round_a_crate_keeps_the_robot_clear_of_it_and_the_tables(
    robot: RobotModel,
) -> None:
    scene = with_crate(load_scene("sort_clutter/8_cylinders"))
    path = plan_base_path(robot, scene, DOCK_1, DOCK_2, seed=5)
    assert path.ok, path.message
    assert path.poses[0] == DOCK_1 and path.poses[-1] == DOCK_2
    clear_everywhere(robot, scene, path)
    # It went round: the straight way crosses the crate.
    assert max(abs(x) for x, _, _ in path.poses) > 0.3 + HUSKY.footprint[1] / 2.0
    steps = [math.dist(a[:2], b[:2]) for a, b in zip(path.poses, path.poses[1:], strict=False)]
    assert max(steps) <= NavigationOptions().check_step + 1e-9


def test_the_drive_is_timed_within_the_base_speed_and_acceleration(robot: RobotModel) -> None:
    scene = load_scene("sort_clutter/8_cylinders")
    path = plan_base_path(robot, scene, (0.0, 0.0, 0.0), DOCK_3, seed=2)
    assert path.ok, path.message
    t = np.array(path.times)
    xy = np.array([p[:2] for p in path.poses])
    yaw = np.unwrap([p[2] for p in path.poses])
    dt = np.diff(t)
    assert np.all(dt > 0)
    speed = np.linalg.norm(np.diff(xy, axis=0), axis=1) / dt
    assert speed.max() <= HUSKY.max_speed * 1.01
    assert (np.abs(np.diff(yaw)) / dt).max() <= HUSKY.max_yaw_rate * 1.05
    mid = (t[1:] + t[:-1]) / 2.0
    accel = np.abs(np.diff(speed)) / np.diff(mid)
    assert accel.max() <= HUSKY.max_acceleration * 1.1
    assert speed[0] < 0.2 and speed[-1] < 0.2  # from rest, to rest
    assert path.duration > math.dist((0.0, 0.0), DOCK_3[:2]) / HUSKY.max_speed


def test_a_rest_to_rest_straight_drive_takes_the_trapezoid_time() -> None:
    poses: list[BasePose] = [(0.01 * k, 0.0, 0.0) for k in range(201)]  # 2 m ahead
    timed, times = time_base_path(poses, HUSKY, 0.3)
    v, a = HUSKY.max_speed, HUSKY.max_acceleration
    assert times[-1] == pytest.approx(2.0 / v + v / a, rel=1e-6)
    assert timed[0] == poses[0] and timed[-1] == poses[-1]
    # Half way in time is half way along: the trapezoid is symmetric.
    middle = timed[len(timed) // 2]
    assert middle[0] == pytest.approx(1.0, abs=0.011)
    _, back = time_base_path(list(reversed(poses)), HUSKY, 0.3)
    assert back[-1] == pytest.approx(times[-1], rel=1e-6)


def test_the_base_stops_where_the_curvature_changes() -> None:
    """A straight metre, then a quarter turn left on a 0.3 m arc: two pieces, each from
    rest to rest, the arc no faster than the yaw rate allows."""
    straight = [(0.02 * k, 0.0, 0.0) for k in range(51)]
    arc = [(1.0 + 0.3 * math.sin(a), 0.3 - 0.3 * math.cos(a), a)
           for a in np.linspace(0.0, math.pi / 2, 25)[1:]]
    timed, times = time_base_path(straight + arc, HUSKY, 0.3)
    xy = np.array([p[:2] for p in timed])
    speed = np.linalg.norm(np.diff(xy, axis=0), axis=1) / np.diff(times)
    joint = int(np.argmin([math.dist(p[:2], (1.0, 0.0)) for p in timed]))
    assert speed[joint - 1] < 0.05 and speed[joint] < 0.05  # at rest where the arc begins
    assert speed[joint:].max() <= HUSKY.max_yaw_rate * 0.3 * 1.01


def test_same_seed_same_drive_and_a_goal_inside_a_table_is_named(robot: RobotModel) -> None:
    scene = with_crate(load_scene("sort_clutter/8_cylinders"))
    first = plan_base_path(robot, scene, DOCK_1, DOCK_2, seed=9)
    again = plan_base_path(robot, scene, DOCK_1, DOCK_2, seed=9)
    assert first.ok and first.poses == again.poses and first.times == again.times
    inside = plan_base_path(robot, scene, DOCK_1, (0.0, 1.8, 0.0), seed=9)
    assert inside.status == "invalid_goal" and "table_1" in inside.message


def test_docked_at_the_third_table_the_chassis_is_within_centimetres_of_it(
    robot: RobotModel,
) -> None:
    scene = load_scene("sort_clutter/8_cylinders")
    # The authors' dock leaves 5.7 cm to the table's edge: a 3 cm docking error forward
    # is still clear, 6 cm is not.
    assert plan_base_path(robot, scene, (0.0, 0.0, 0.0), DOCK_3, seed=1).ok
    ahead = (DOCK_3[0] + 0.06, 0.0, 0.0)
    assert plan_base_path(robot, scene, (0.0, 0.0, 0.0), ahead, seed=1).status == "invalid_goal"
