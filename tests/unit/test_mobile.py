"""Mobile manipulation across the services' cores: a window with drives bound from the
base poses the reasoner chooses, a drive executed in physics with cylinders riding in
the tray, the docking error, and the executive telling a base off its pose."""

from __future__ import annotations

import math

import numpy as np
import pytest

from proto.messages import Action, ActionGeometry, CheckRequest, ExecuteRequest, MotionRequest
from proto.messages import WorldState as State
from proto.scene import TRAY_ID, Pose, Scene
from services.common.scenarios import load_scene
from services.executive.mobile_facts import base_facts
from services.executive.state import (
    DEFAULT_POSITION_TOLERANCE,
    mismatches,
    observed_world,
    symbolic_facts,
)
from services.geometry.analytic_ik import make_ik
from services.geometry.collision import CollisionWorld
from services.geometry.footprint import FootprintChecker
from services.geometry.mobile import in_tray, plane_pose, station_at, with_base, with_tray
from services.geometry.predict import predicted_world
from services.geometry.robot import RobotModel, load_robot
from services.motion_planner.core import plan_motion
from services.reasoner.base_poses import DEFAULT_BASE_OPTIONS
from services.reasoner.context import BindContext, ReasonerOptions
from services.reasoner.core import check
from services.reasoner.predicted import Support
from services.reasoner.spots import candidate_spots
from services.simulator.world import SimWorld


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("husky_ur5")


def act(name: str, *args: str) -> Action:
    return Action(name=name, args=list(args))


def calm(scene: Scene, dock_noise: float = 0.0) -> Scene:
    """The scene with no perturbation but the given docking error."""
    p = scene.perturbation.model_copy(update={"move_prob": 0.0, "base_dock_noise": dock_noise})
    return scene.model_copy(update={"perturbation": p})


SORT_TWO = [
    act("navigate", "table_3"), act("pick", "red_0", "table_3"), act("load", "red_0", "tray"),
    act("pick", "green_0", "table_3"), act("load", "green_0", "tray"),
    act("navigate", "table_1"), act("unload", "red_0", "tray"),
    act("stack", "red_0", "red_target_0"),
]


def test_a_window_with_drives_is_bound_from_the_base_poses_it_chooses(robot: RobotModel) -> None:
    scene = with_tray(load_scene("sort_clutter/8_cylinders"))
    reply = check(CheckRequest(state=State(scene=scene, q=list(robot.home)), actions=SORT_TWO,
                               seed=3))
    assert reply.failure is None, reply.failure
    assert [g.action for g in reply.geometry] == SORT_TWO
    world = State(scene=scene, q=list(robot.home))
    margin = DEFAULT_BASE_OPTIONS.dock_clearance
    strict = FootprintChecker(robot, scene, np.asarray(robot.home), margin)
    for g in reply.geometry:
        if g.action.name == "navigate":
            assert g.base is not None
            # Near the station it drives to, clear of everything by the docking margin.
            assert station_at(with_base(world.scene, g.base)) == g.action.args[0]
            assert strict(plane_pose(g.base))
        else:
            # Every arm action is bound from the base pose of its leg.
            tool = CollisionWorld(robot, world).tool_pose(g.q)
            if g.action.name in ("pick", "unload"):
                target = np.array(world.scene.object(g.object_id).pose.xyz)
                assert np.linalg.norm(tool.translation - target) < 0.01
        world = predicted_world(world, g)
    assert world.scene.object("red_0").pose.xyz[:2] == pytest.approx((0.07, 1.8), abs=0.01)
    assert in_tray(world.scene, world.scene.object("green_0").pose)


def test_a_binding_is_reused_only_from_the_base_pose_it_was_made_for(robot: RobotModel) -> None:
    # A dock 2 cm off (under the mismatch tolerance: no re-plan) still moves the hand
    # 2 cm off the cylinder if the binding made for the planned pose were reused.
    scene = with_tray(load_scene("sort_clutter/8_cylinders"))
    start = State(scene=scene, q=list(robot.home))
    pick = act("pick", "red_0", "table_3")
    planned = check(CheckRequest(state=start, actions=[act("navigate", "table_3"), pick], seed=3))
    assert planned.failure is None, planned.failure
    drive, bound = planned.geometry
    assert drive.base is not None and bound.base == drive.base
    there = predicted_world(start, drive)
    same = check(CheckRequest(state=there, actions=[pick], hints=[bound], seed=4))
    assert same.failure is None and same.geometry[0].q == bound.q  # the cached binding
    x, y, _ = drive.base.xyz
    off = drive.base.model_copy(update={"xyz": (x + 0.02, y, 0.0)})
    docked = State(scene=with_base(there.scene, off), q=there.q)
    rebound = check(CheckRequest(state=docked, actions=[pick], hints=[bound], seed=4))
    assert rebound.failure is None, rebound.failure
    g = rebound.geometry[0]
    assert g.q != bound.q and g.base == docked.scene.robot.base
    tool = CollisionWorld(robot, docked).tool_pose(g.q)
    target = np.array(docked.scene.object("red_0").pose.xyz)
    assert np.linalg.norm(tool.translation - target) < 0.01


def _drive_with_load(robot: RobotModel, dock_noise: float, seed: int = 1
                     ) -> tuple[SimWorld, State, ActionGeometry]:
    """A world with four cylinders in the tray, driven from table_3's side to table_1."""
    scene = calm(with_tray(load_scene("sort_clutter/8_cylinders")), dock_noise)
    start = Pose(xyz=(1.55, 0.0, 0.0))
    scene = with_base(scene, start)
    tray = scene.surface("tray")
    spots = {"red_0": (-0.08, -0.08), "red_1": (0.08, -0.08), "green_0": (-0.08, 0.08),
             "green_1": (0.08, 0.08)}
    objects = [
        o.model_copy(update={"pose": Pose(xyz=(tray.pose.xyz[0] + spots[o.id][0],
                                               tray.pose.xyz[1] + spots[o.id][1],
                                               tray.top_z() + 0.1005))})
        if o.id in spots else o
        for o in scene.objects
    ]
    scene = scene.model_copy(update={"objects": objects})
    state = State(scene=scene, q=list(robot.home))
    reply = check(CheckRequest(state=state, actions=[act("navigate", "table_1")], seed=2))
    assert reply.failure is None
    return SimWorld(scene, seed=seed), state, reply.geometry[0]


def _execute(world: SimWorld, state: State, g: ActionGeometry) -> float:
    m = plan_motion(MotionRequest(state=state, geometry=g, seed=1))
    assert m.status == "ok" and m.drive is not None, m.failure
    assert m.approach is not None and m.engage is not None and m.retreat is not None
    reply = world.execute(ExecuteRequest(
        run_id="r1", action=g.action, object_id=g.object_id, gripper="open",
        approach=m.approach, engage=m.engage, retreat=m.retreat, drive=m.drive))
    return reply.duration_s


def test_cylinders_in_the_tray_ride_a_drive_upright(robot: RobotModel) -> None:
    world, state, g = _drive_with_load(robot, dock_noise=0.0)
    try:
        duration = _execute(world, state, g)
        seen = observed_world(state.scene, world.observe())
        assert duration > 3.0  # a real drive, 2.5 m and a quarter turn
        assert seen.scene.robot.base.xyz[:2] == pytest.approx(g.base.xyz[:2], abs=1e-6)  # type: ignore[union-attr]
        for oid in ("red_0", "red_1", "green_0", "green_1"):
            pose = seen.scene.object(oid).pose
            assert in_tray(seen.scene, pose), oid
            assert max(abs(pose.rpy[0]), abs(pose.rpy[1])) < 0.05, oid  # upright
        # The symbolic state after the drive: at table_1, four loaded, none on a table.
        facts = {str(f) for f in base_facts(seen) + symbolic_facts(seen)}
        assert "(near table_1)" in facts and "(loaded red_0)" in facts
        assert not any(f.startswith("(on red_0") for f in facts)
    finally:
        world.close()


def test_a_turned_trays_spots_keep_every_footprint_on_it(robot: RobotModel) -> None:
    """A tray turns with its base: its spots are drawn in its own axes, each cylinder's
    footprint `tray_margin` inside its edges (drawn in the world's axes, one 2 cm from
    the corner hung over it and tipped off in the drive)."""
    yaw = 0.6
    scene = with_tray(with_base(load_scene("sort_clutter/4_cylinders"),
                                Pose(xyz=(1.5, 0.0, 0.0), rpy=(0.0, 0.0, yaw))))
    tray = scene.surface(TRAY_ID)
    options = ReasonerOptions()
    ctx = BindContext(robot=robot, ik=make_ik(robot), rng=np.random.default_rng(0),
                      options=options, max_grasps=8, hints=[], index=0,
                      action=act("load", "red_0", "tray"))
    red = scene.object("red_0").geometry
    spots, _ = candidate_spots(ctx, Support(id=TRAY_ID, surface=tray), red, [])
    assert len(spots) == options.max_spots
    inside = tray.size[0] / 2.0 - red.radius - options.tray_margin  # type: ignore[union-attr]
    c, s = math.cos(yaw), math.sin(yaw)
    for x, y in spots:
        dx, dy = x - tray.pose.xyz[0], y - tray.pose.xyz[1]
        u, v = c * dx + s * dy, -s * dx + c * dy  # in the tray's axes
        assert max(abs(u), abs(v)) <= inside + 1e-9


def test_a_drive_planned_from_a_pose_the_base_is_near_eases_it_onto_the_path(
    robot: RobotModel,
) -> None:
    """The baseline's drives are planned before the docking error: the base stands a
    few centimetres off the path's start, and is brought onto it without a jolt that
    tips what rides in the tray."""
    world, state, g = _drive_with_load(robot, dock_noise=0.0)
    world.close()
    off = Pose(xyz=(1.55 - 0.025, -0.01, 0.0), rpy=(0.0, 0.0, 0.03))
    world = SimWorld(with_base(state.scene, off), seed=1)
    try:
        _execute(world, state, g)
        seen = observed_world(state.scene, world.observe()).scene
        for oid in ("red_0", "red_1", "green_0", "green_1"):
            pose = seen.object(oid).pose
            assert in_tray(seen, pose), oid
            assert max(abs(pose.rpy[0]), abs(pose.rpy[1])) < 0.05, oid  # upright
        assert seen.robot.base.xyz[:2] == pytest.approx(g.base.xyz[:2], abs=1e-6)  # type: ignore[union-attr]
    finally:
        world.close()


def test_the_docking_error_is_seeded_and_a_base_off_its_pose_is_a_mismatch(
    robot: RobotModel,
) -> None:
    ends = []
    for seed in (1, 1, 2):
        world, state, g = _drive_with_load(robot, dock_noise=0.03, seed=seed)
        try:
            _execute(world, state, g)
            ends.append(plane_pose(observed_world(state.scene, world.observe()).scene.robot.base))
        finally:
            world.close()
    assert g.base is not None
    planned = plane_pose(g.base)
    assert ends[0] == ends[1] and ends[0] != ends[2]  # the same seed docks the same
    assert math.dist(ends[0][:2], planned[:2]) > 1e-3  # off its pose

    expected = predicted_world(state, g)

    def seen_at(dx: float) -> State:
        x, y, yaw = planned
        moved = with_base(expected.scene, Pose(xyz=(x + dx, y, 0.0), rpy=(0.0, 0.0, yaw)))
        return expected.model_copy(update={"scene": moved})

    beyond = mismatches(expected, seen_at(DEFAULT_POSITION_TOLERANCE + 0.01))
    assert beyond and beyond[0].startswith("the base stands 2.5 cm")
    # Under the tolerance nothing differs: the cylinders in the tray moved with the base
    # and are compared where they stand in it.
    assert mismatches(expected, seen_at(DEFAULT_POSITION_TOLERANCE - 0.01)) == []
    # A turn counts at the arm's reach: 1 degree moves the hand 1.7 cm.
    x, y, yaw = planned
    turned = with_base(expected.scene, Pose(xyz=(x, y, 0.0), rpy=(0.0, 0.0, yaw + 0.0175)))
    assert mismatches(expected, expected.model_copy(update={"scene": turned}))


def test_a_drive_forgets_what_blocked_from_the_old_pose_alone(robot: RobotModel) -> None:
    from proto.messages import Failure
    from services.executive.knowledge import Knowledge

    scene = with_tray(load_scene("sort_clutter/8_cylinders"))
    world = State(scene=scene, q=list(robot.home))
    kb = Knowledge()
    for target, by, here in (("blue_0", "red_0", True), ("blue_1", "yellow_1", False)):
        kb.learn(Failure(action_index=0, action=act("pick", target, "table_3"),
                         reason="obstructed", obstructors=[by], target=target), world,
                 from_here=here)
    assert {str(f) for f in kb.facts} == {"(obstructsHere red_0 blue_0)",
                                            "(obstructs yellow_1 blue_1)"}
    # Out of reach from here, nothing to blame: a drive or re-dock is what helps.
    for here in (True, False):
        kb.learn(Failure(action_index=0, action=act("pick", "green_0", "table_3"),
                         reason="unreachable", target="green_0"), world, from_here=here)
    assert "(outOfReach green_0)" in {str(f) for f in kb.facts} and len(kb.facts) == 3
    kb.executed(act("navigate", "table_3"))
    assert {str(f) for f in kb.facts} == {"(obstructs yellow_1 blue_1)"}
    kb.executed(act("pick", "yellow_1", "table_3"))
    assert kb.facts == []
