"""The motion of a navigate: the arm stowed at home (RRT-Connect, against everything,
from where the base stands), then the base's drive to the pose the reasoner chose
(navigation.py), the tray and what rides in it moving with it."""

from __future__ import annotations

import numpy as np

from proto.messages import Failure, MotionReply, MotionRequest, Trajectory
from services.geometry.collision import CollisionWorld
from services.geometry.mobile import plane_pose
from services.geometry.robot import load_robot
from services.geometry.timing import segment_duration, time_parameterize
from services.motion_planner import rrt
from services.motion_planner.navigation import DEFAULT_NAVIGATION, NavigationOptions, plan_base_path
from services.motion_planner.options import MotionPlannerOptions

EMPTY = Trajectory(t=[], q=[])


def plan_drive(
    request: MotionRequest,
    options: MotionPlannerOptions,
    navigation: NavigationOptions = DEFAULT_NAVIGATION,
) -> MotionReply:
    g, state = request.geometry, request.state
    scene = state.scene
    robot = load_robot(scene.robot.name)
    station = g.action.args[0] if g.action.args else g.object_id

    def failed(message: str, obstructors: list[str] | None = None) -> MotionReply:
        return MotionReply(status="failed", failure=Failure(
            action_index=0, action=g.action, reason="no_path", target=station,
            obstructors=obstructors or [], message=message))

    if g.base is None:
        return failed(f"{g.action} has no base pose to drive to")
    if state.held is not None:
        return failed(f"{g.action} drives with an empty hand; it holds {state.held.object_id}")
    q = np.asarray(state.q, dtype=np.float64)
    home = np.asarray(robot.home, dtype=np.float64)
    stow = EMPTY
    if float(np.max(np.abs(q - home))) > 1e-6:
        world = CollisionWorld(robot, state)
        outcome = rrt.solve(
            world.is_valid, robot.lower, robot.upper, q, home, request.timeout_s, request.seed,
            resolution=options.resolution, check_step=options.check_step,
            shortcut_iterations=options.shortcut_iterations,
            segment_cost=lambda a, b: segment_duration(a, b, robot.max_velocity,
                                                       robot.max_acceleration),
            check_budget=options.search_checks, simplify_rounds=options.simplify_rounds,
        )
        if outcome.path is None:
            return failed(f"the arm cannot be stowed for {g.action}: {outcome.message}")
        stow = time_parameterize(outcome.path, robot.max_velocity, robot.max_acceleration,
                                 request.velocity_scale, options.sample_dt)
    path = plan_base_path(robot, scene, plane_pose(scene.robot.base), plane_pose(g.base),
                          request.seed, navigation)
    if not path.ok:
        return failed(f"no drive for {g.action}: {path.message}")
    drive = Trajectory(t=path.times, q=[list(p) for p in path.poses])
    return MotionReply(status="ok", approach=stow, engage=EMPTY, retreat=EMPTY, drive=drive)
