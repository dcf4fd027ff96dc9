"""The geometry package on the real Panda model: kinematics, IK, collisions, grasps."""

from __future__ import annotations

import dataclasses
import math
from typing import NoReturn

import coal
import numpy as np
import pinocchio as pin
import pytest

from proto.messages import HeldObject, WorldState
from proto.scene import Cylinder, Goal, MovableObject, Pose, Scene, Surface
from services.common.scenarios import load_scene
from services.geometry import grasps
from services.geometry.collision import SAFETY_MARGIN, SELF, CollisionWorld
from services.geometry.ik import IkOptions, IkSolver, solve_ik
from services.geometry.lift import LEG_STEP, MAX_RISE, vertical_leg
from services.geometry.robot import RobotModel, load_robot
from services.geometry.transforms import pose_to_se3, se3_to_pose, translation

TABLE = Surface(
    id="table",
    pose=Pose(xyz=(0.3, 0.0, -0.03)),
    size=(1.3, 0.75, 0.05),
    placement_region=(0.25, 0.92, -0.35, 0.35),
)
CYL = Cylinder(radius=0.015, height=0.2)


def lone_scene(xy: tuple[float, float] = (0.6, 0.0), extra: list[MovableObject] | None = None
               ) -> Scene:
    objects = [MovableObject(id="can", geometry=CYL, pose=Pose(xyz=(xy[0], xy[1], 0.096)))]
    return Scene(name="lone", surfaces=[TABLE], objects=objects + (extra or []),
                 goal=Goal(holding="can"))


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("panda")


def state(scene: Scene, robot: RobotModel, held: HeldObject | None = None) -> WorldState:
    return WorldState(scene=scene, q=[float(v) for v in robot.home], held=held)


def side_grasp_target(scene: Scene, yaw: float = math.pi) -> pin.SE3:
    obj = scene.object("can")
    return pose_to_se3(obj.pose) * grasps.tool_in_object(CYL, yaw)


def top_down(x: float, y: float, z: float) -> pin.SE3:
    # The home hand orientation: tool z pointing down, x forward.
    return pin.SE3(np.diag([1.0, -1.0, -1.0]), np.array([x, y, z]))


# ------------------------------------------------------------------ model


def test_robot_model_is_loaded_once_with_arm_limits(robot: RobotModel) -> None:
    assert load_robot("panda") is robot
    assert load_robot() is robot
    assert robot.nq == 7
    assert robot.lower.shape == robot.upper.shape == (7,)
    assert np.all(robot.lower < robot.upper)
    assert np.all(robot.max_velocity > 0)
    assert np.allclose(robot.home, robot.facts.home)
    full = robot.full_q(robot.home, 0.02)
    assert full.shape == (robot.model.nq,)
    assert np.allclose(full[list(robot.finger_idx_q)], 0.02)
    # The SRDF's disabled pairs are gone (e.g. adjacent links 1-2).
    names = {
        frozenset((robot.collision_model.geometryObjects[p.first].name,
                   robot.collision_model.geometryObjects[p.second].name))
        for p in robot.collision_model.collisionPairs
    }
    assert frozenset(("panda_link1_0", "panda_link2_0")) not in names
    assert frozenset(("panda_link0_0", "panda_link5_0")) in names


def test_unknown_robot_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="robot"):
        load_robot("kuka")


def test_pose_round_trip() -> None:
    pose = Pose(xyz=(0.1, -0.2, 0.3), rpy=(0.3, -0.4, 2.0))
    back = se3_to_pose(pose_to_se3(pose))
    assert np.allclose(back.xyz, pose.xyz)
    assert np.allclose(back.rpy, pose.rpy)
    # Fixed axes x, then y, then z: the yaw is applied last.
    r = pose_to_se3(Pose(rpy=(0.0, 0.0, math.pi / 2))).rotation
    assert np.allclose(r @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])


# -------------------------------------------------------------------- IK


def test_ik_reaches_a_side_grasp_of_a_lone_cylinder(robot: RobotModel) -> None:
    scene = lone_scene()
    target = side_grasp_target(scene)
    q = solve_ik(robot, target, robot.home, np.random.default_rng(0))
    assert q is not None
    assert np.all(q >= robot.lower) and np.all(q <= robot.upper)
    reached = CollisionWorld(robot, state(scene, robot)).tool_pose(q)
    assert np.linalg.norm(reached.translation - target.translation) < 1e-3
    assert np.linalg.norm(pin.log3(reached.rotation.T @ target.rotation)) < 1e-2
    # The approach is horizontal and the fingers close horizontally.
    assert abs(reached.rotation[2, 2]) < 1e-2
    assert abs(reached.rotation[2, 1]) < 1e-2


def test_ik_fails_out_of_reach_and_counts_calls(robot: RobotModel) -> None:
    solver = IkSolver(robot)
    assert solver.solve(top_down(2.0, 0.0, 0.1), robot.home, np.random.default_rng(0)) is None
    # Within the reach sphere but kinematically impossible (inside the base, facing up).
    inside = pin.SE3(np.diag([1.0, 1.0, 1.0]), np.array([0.0, 0.0, 0.05]))
    assert solver.solve(inside, robot.home, np.random.default_rng(0)) is None
    assert solver.calls == 2


def test_ik_is_deterministic_for_a_seeded_rng(robot: RobotModel) -> None:
    target = side_grasp_target(lone_scene((0.7, 0.2)), yaw=1.0)
    a = solve_ik(robot, target, robot.home, np.random.default_rng(5))
    b = solve_ik(robot, target, robot.home, np.random.default_rng(5))
    assert (a is None) == (b is None)
    if a is not None and b is not None:
        assert np.array_equal(a, b)


def test_ik_rejects_a_badly_sized_seed(robot: RobotModel) -> None:
    with pytest.raises(ValueError, match="q_seed"):
        solve_ik(robot, top_down(0.5, 0.0, 0.3), [0.0] * 6, np.random.default_rng(0))


# ------------------------------------------------------------- collisions


def test_home_is_valid_and_the_hand_in_the_table_is_not(robot: RobotModel) -> None:
    world = CollisionWorld(robot, state(lone_scene((0.6, 0.3)), robot))
    assert world.is_valid(robot.home)
    assert world.collisions(robot.home) == set()
    # TCP on the table top: the fingertips are below it.
    q = solve_ik(robot, top_down(0.5, -0.1, TABLE.top_z()), robot.home, np.random.default_rng(0))
    assert q is not None
    assert not world.is_valid(q)
    assert world.collisions(q) == {"table"}
    assert world.is_valid(q, ignore={"table"})
    # 5 cm higher the same hand is clear.
    q_up = solve_ik(robot, top_down(0.5, -0.1, TABLE.top_z() + 0.05), q,
                    np.random.default_rng(0))
    assert q_up is not None and world.is_valid(q_up)


def pushed_in(scene: Scene, depth: float = 0.05) -> pin.SE3:
    """The side grasp pushed `depth` further along the approach: the palm in the can."""
    return side_grasp_target(scene) * translation(0.0, 0.0, depth)


def test_open_fingers_clear_the_can_but_the_palm_does_not(robot: RobotModel) -> None:
    scene = lone_scene()
    world = CollisionWorld(robot, state(scene, robot))
    grasp_q = solve_ik(robot, side_grasp_target(scene), robot.home, np.random.default_rng(0))
    assert grasp_q is not None
    # Open fingers (0.06 m) leave room for the can (0.03 m) and the margin.
    assert world.is_valid(grasp_q)
    q = solve_ik(robot, pushed_in(scene), grasp_q, np.random.default_rng(0))
    assert q is not None
    assert world.collisions(q) == {"can"}
    assert not world.is_valid(q)
    assert world.is_valid(q, ignore=("can",))
    # Moving the cylinder away frees the pose; moving it back blocks it again.
    world.set_object_pose("can", Pose(xyz=(0.6, 0.3, 0.096)))
    assert world.is_valid(q)
    world.set_object_pose("can", scene.object("can").pose)
    assert not world.is_valid(q)


def test_the_hand_at_a_tool_pose_touches_what_the_robot_there_touches(robot: RobotModel) -> None:
    # No IK needed: the palm pushed into the can, at the tool pose alone.
    scene = lone_scene()
    world = CollisionWorld(robot, state(scene, robot))
    assert world.tool_collisions(side_grasp_target(scene)) == set()
    assert world.tool_collisions(pushed_in(scene)) == {"can"}
    assert world.tool_collisions(pushed_in(scene), ignore=("can",)) == set()
    assert world.tool_collisions(top_down(0.5, -0.1, TABLE.top_z())) == {"table"}
    world.set_object_pose("can", Pose(xyz=(0.6, 0.3, 0.096)))
    assert world.tool_collisions(pushed_in(scene)) == set()
    # Holding the can, the can itself may rest on the table; the hand may not.
    tool_in_obj = grasps.tool_in_object(CYL, math.pi)
    held = HeldObject(object_id="can", grasp=se3_to_pose(grasps.grasp_of(tool_in_obj)))
    holding = CollisionWorld(robot, state(scene, robot, held))
    assert holding.tool_collisions(side_grasp_target(scene)) == {"table"}
    assert holding.tool_collisions(side_grasp_target(scene), held_may_touch=("table",)) == set()
    # Re-gripped 6 cm higher up the can, lifted 5 cm, the can's bottom is in the table.
    lifted = grasps.lifted(side_grasp_target(scene))
    assert holding.tool_collisions(lifted) == set()
    lower = translation(0.06, 0.0, 0.0) * pose_to_se3(held.grasp)
    holding.set_held(HeldObject(object_id="can", grasp=se3_to_pose(lower)))
    assert holding.tool_collisions(lifted) == {"table"}


@pytest.mark.parametrize("name", ["panda", "ur5"])
def test_the_hand_alone_reports_a_part_of_what_the_whole_arm_hits_in_clutter(name: str) -> None:
    robot = load_robot(name)
    scene = load_scene("clutter_table/40/problem_12")
    world = CollisionWorld(robot, state(scene, robot))
    rng = np.random.default_rng(3)
    solver = IkSolver(robot)
    checked = with_hits = 0
    for obj in scene.objects[:12]:
        for yaw in grasps.side_grasp_yaws(0.1, 10):
            tool = pose_to_se3(obj.pose) * grasps.tool_in_object(CYL, yaw)
            q = solver.solve(tool, robot.home, rng)
            if q is None:
                continue
            hand = world.tool_collisions(world.tool_pose(q), ignore=(obj.id,))
            assert hand <= world.collisions(q, ignore=(obj.id,))
            checked += 1
            with_hits += bool(hand)
    assert checked > 40 and with_hits > 10


def test_limits_and_bad_input(robot: RobotModel) -> None:
    world = CollisionWorld(robot, state(lone_scene(), robot))
    beyond = robot.home.copy()
    beyond[3] = robot.upper[3] + 0.1
    assert not world.is_valid(beyond)
    with pytest.raises(ValueError, match="q"):
        world.is_valid([0.0] * 5)
    with pytest.raises(ValueError, match="object_id"):
        world.set_object_pose("ghost", Pose())
    bad = WorldState(scene=lone_scene(), q=[0.0] * 7,
                     held=HeldObject(object_id="ghost", grasp=Pose()))
    with pytest.raises(ValueError, match="state.held.object_id"):
        CollisionWorld(robot, bad)


def test_self_collision_is_reported_as_self(robot: RobotModel) -> None:
    world = CollisionWorld(robot, state(lone_scene((0.6, 0.3)), robot))
    rng = np.random.default_rng(3)
    found = None
    for _ in range(2000):
        q = robot.random_q(rng)
        hits = world.collisions(q)
        if hits == {SELF}:
            found = q
            break
    assert found is not None
    assert not world.is_valid(found)
    assert not world.is_valid(found, ignore={"table", "can"})


def _contact_offset(robot: RobotModel, q: np.ndarray, margin: float) -> float:
    """How far (m, along +y) a probe cylinder stands from `can` when it first touches
    the hand at `q`, found by bisection."""
    lo, hi = 0.0, 0.3  # lo: touching, hi: free
    scene = lone_scene(extra=[MovableObject(id="probe", geometry=CYL,
                                            pose=Pose(xyz=(0.6, 0.3, 0.096)))])
    world = CollisionWorld(robot, state(scene, robot), margin=margin)
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        world.set_object_pose("probe", Pose(xyz=(0.6, mid, 0.096)))
        if "probe" in world.collisions(q, ignore={"can"}):
            lo = mid
        else:
            hi = mid
    return hi


def test_the_safety_margin_is_five_millimetres(robot: RobotModel) -> None:
    q = solve_ik(robot, side_grasp_target(lone_scene()), robot.home, np.random.default_rng(0))
    assert q is not None
    exact = _contact_offset(robot, q, 0.0)
    padded = _contact_offset(robot, q, SAFETY_MARGIN)
    assert padded - exact == pytest.approx(SAFETY_MARGIN, abs=1e-3)


def _naive_hits(robot: RobotModel, scene: Scene, q: np.ndarray, finger: float) -> set[str]:
    """The same question answered pair by pair with coal, no broad phase."""
    model, gm = robot.model, robot.collision_model
    data, gd = model.createData(), gm.createData()
    pin.updateGeometryPlacements(model, data, gm, gd, robot.full_q(q, finger))
    hits: set[str] = set()
    if pin.computeCollisions(gm, gd, False):
        hits.add(SELF)
    m = SAFETY_MARGIN
    obstacles = [(s.id, pose_to_se3(s.pose), coal.Box(*(v + 2 * m for v in s.size)), True)
                 for s in scene.surfaces]
    obstacles += [(o.id, pose_to_se3(o.pose),
                   coal.Cylinder(o.geometry.radius + m, o.geometry.height + 2 * m), False)
                  for o in scene.objects if isinstance(o.geometry, Cylinder)]
    for oid, pose, shape, is_surface in obstacles:
        tf = coal.Transform3s(pose.rotation, pose.translation)
        for i, go in enumerate(gm.geometryObjects):
            if is_surface and go.parentJoint == 0:
                continue
            g_tf = coal.Transform3s(gd.oMg[i].rotation, gd.oMg[i].translation)
            result = coal.CollisionResult()
            if coal.collide(go.geometry, g_tf, shape, tf, coal.CollisionRequest(), result):
                hits.add(oid)
    return hits


def test_broad_phase_matches_pairwise_checks_on_the_clutter_scene(robot: RobotModel) -> None:
    scene = load_scene("clutter_table/15/problem_0")
    world = CollisionWorld(robot, state(scene, robot))
    rng = np.random.default_rng(11)
    solver = IkSolver(robot)
    configs = [robot.random_q(rng) for _ in range(60)]
    for obj in scene.objects[:6]:  # near-contact configurations: grasps in the clutter
        for yaw in grasps.side_grasp_yaws(0.2, 8):
            tool = pose_to_se3(obj.pose) * grasps.tool_in_object(CYL, yaw)
            q = solver.solve(tool, robot.home, rng)
            if q is not None:
                configs.append(q)
    assert len(configs) > 70
    some_hit = 0
    for q in configs:
        expected = _naive_hits(robot, scene, q, world.finger)
        assert world.collisions(q) == expected
        assert world.is_valid(q) == (not expected)
        some_hit += bool(expected - {SELF})
    assert some_hit > 5


def test_a_synced_world_answers_as_a_new_one(robot: RobotModel) -> None:
    """A world kept and synced to a changed scene (objects moved, something taken into
    the hand and let go) reports what a world built from that scene reports."""
    scene = load_scene("clutter_table/15/problem_0")
    kept = CollisionWorld(robot, state(scene, robot))
    moved = scene.model_copy(deep=True)
    for o in moved.objects[:8:2]:  # four cylinders shifted 2-3 cm, into their neighbours
        x, y, z = o.pose.xyz
        o.pose = Pose(xyz=(x + 0.02, y - 0.03, z), rpy=o.pose.rpy)
    rng = np.random.default_rng(5)
    solver = IkSolver(robot)
    configs = [robot.random_q(rng) for _ in range(30)]
    for obj in moved.objects[:6]:
        for yaw in grasps.side_grasp_yaws(0.4, 6):
            tool = pose_to_se3(obj.pose) * grasps.tool_in_object(CYL, yaw)
            q = solver.solve(tool, robot.home, rng)
            if q is not None:
                configs.append(q)
    held = HeldObject(
        object_id=moved.objects[3].id,
        grasp=se3_to_pose(grasps.grasp_of(grasps.tool_in_object(CYL, 0.0))),
    )
    before = [kept.collisions(q) for q in configs]
    for hand in (held, None):
        kept.sync(moved.objects, hand)
        fresh = CollisionWorld(robot, state(moved, robot, hand))
        assert kept.obstacle_ids == fresh.obstacle_ids and kept.held == hand
        for q in configs:
            assert kept.collisions(q) == fresh.collisions(q)
            assert kept.is_valid(q) == fresh.is_valid(q)
            tool = kept.tool_pose(q)
            assert kept.tool_collisions(tool) == fresh.tool_collisions(tool)
    after = [kept.collisions(q) for q in configs]
    assert before != after, "the moves should change some answer (else this proves little)"


def test_held_object_moves_with_the_hand(robot: RobotModel) -> None:
    scene = lone_scene()
    tool_in_obj = grasps.tool_in_object(CYL, math.pi)
    held = HeldObject(object_id="can", grasp=se3_to_pose(grasps.grasp_of(tool_in_obj)))
    world = CollisionWorld(robot, state(scene, robot, held))
    assert world.finger == pytest.approx(CYL.radius)
    assert "can" not in world.obstacle_ids
    # The can is set down 1 mm above the table: within the margin, so it touches the
    # table; only the held object may be allowed to.
    q = solve_ik(robot, side_grasp_target(scene), robot.home, np.random.default_rng(0))
    assert q is not None
    assert world.collisions(q) == {"table"}
    assert world.is_valid(q, held_may_touch={"table"})
    # Lifted 5 cm, it is clear of everything.
    q_up = solve_ik(robot, grasps.lifted(side_grasp_target(scene)), q, np.random.default_rng(0))
    assert q_up is not None and world.is_valid(q_up)
    # Re-gripped 6 cm higher up the can (tool x runs down its axis), the can's bottom
    # reaches into the table again.
    lower = translation(0.06, 0.0, 0.0) * pose_to_se3(held.grasp)
    world.set_held(HeldObject(object_id="can", grasp=se3_to_pose(lower)))
    assert world.collisions(q_up) == {"table"}
    world.set_held(held)
    assert world.is_valid(q_up)
    # The held object pushed into a second object is that object's collision.
    world_b = CollisionWorld(robot, state(lone_scene(extra=[
        MovableObject(id="other", geometry=CYL, pose=Pose(xyz=(0.6, 0.0, 0.146 + 0.2)))
    ]), robot, held))
    assert "other" in world_b.collisions(q_up)
    assert world_b.is_valid(q_up, ignore={"other"})
    # Released, the can is an obstacle again where it was last put.
    world.set_held(None)
    assert world.finger == pytest.approx(robot.facts.finger_open)
    q_in = solve_ik(robot, pushed_in(scene), q, np.random.default_rng(0))
    assert q_in is not None
    assert "can" in world.collisions(q_in)


def test_tool_pose_honours_the_robot_base(robot: RobotModel) -> None:
    scene = lone_scene()
    moved = scene.model_copy(deep=True)
    moved.robot.base = Pose(xyz=(0.1, 0.2, 0.0), rpy=(0.0, 0.0, 0.5))
    a = CollisionWorld(robot, state(scene, robot)).tool_pose(robot.home)
    b = CollisionWorld(robot, state(moved, robot)).tool_pose(robot.home)
    expected = pose_to_se3(moved.robot.base) * a
    assert np.allclose(b.homogeneous, expected.homogeneous)


# ----------------------------------------------------------------- grasps


def test_side_grasp_yaws_are_forty_distinct_and_evenly_spaced() -> None:
    start = grasps.random_yaw_start(np.random.default_rng(9))
    yaws = grasps.side_grasp_yaws(start, 40)
    assert len(yaws) == 40
    assert len({round(y, 9) for y in yaws}) == 40
    assert all(0.0 <= y < 2 * math.pi for y in yaws)
    assert yaws[0] == pytest.approx(start)
    gaps = np.diff(np.sort(yaws + [min(yaws) + 2 * math.pi]))
    assert np.allclose(gaps, 2 * math.pi / 40)


def test_side_grasp_points_the_approach_at_the_axis() -> None:
    for yaw in grasps.side_grasp_yaws(0.3, 8):
        t = grasps.tool_in_object(CYL, yaw)
        assert np.allclose(t.rotation.T @ t.rotation, np.eye(3))
        assert np.linalg.det(t.rotation) == pytest.approx(1.0)
        approach, fingers = t.rotation[:, 2], t.rotation[:, 1]
        assert abs(approach[2]) < 1e-12 and abs(fingers[2]) < 1e-12
        # Backed off along the approach, the tool stands out on the side `yaw` names.
        back = grasps.backed_off(t).translation
        assert np.allclose(back[:2], 0.08 * np.array([math.cos(yaw), math.sin(yaw)]))
        assert back[2] == pytest.approx(0.0)


class _NoRestarts(np.random.Generator):
    """A generator that fails the test if the IK draws a random restart."""

    def __init__(self) -> None:
        super().__init__(np.random.PCG64(0))

    def uniform(self, *args: object, **kwargs: object) -> NoReturn:  # type: ignore[override]
        raise AssertionError("a random restart was drawn")


def test_ik_turns_a_seed_facing_away_to_face_the_target_before_any_random_restart(
    robot: RobotModel,
) -> None:
    target = side_grasp_target(lone_scene((0.1, -0.6)), yaw=math.pi / 2)
    away = robot.home.copy()
    away[0] = 2.0  # the hand points to the other side of the robot
    solver = IkSolver(robot)
    assert solver.solve(target, away, np.random.default_rng(0), IkOptions(attempts=1)) is None
    q = solver.solve(target, away, _NoRestarts(), IkOptions(attempts=2))
    assert q is not None
    reached = solver.tool_pose(q)
    assert np.linalg.norm(reached.translation - target.translation) < 1e-3


def test_ik_a_quarter_turn_away_with_the_wrist_at_its_limit_stays_on_the_working_branch(
    robot: RobotModel,
) -> None:
    # Measured on non_monotonic/8_cylinders (Panda): the arm just lifted a cylinder at
    # (0.9, -0.25), the fifth joint at its limit, and must set it down at (-0.25, 0.9).
    # From the seed as it was, the descent got stuck and random restarts found the arm
    # reaching over its own shoulder (the second joint negative), on a branch that
    # depended on the restart drawn.
    seed = np.array([0.132, 1.726, -1.597, -0.723, -2.897, 2.432, 2.204])
    rotation = np.array([[0.0, -0.994, 0.114], [0.0, 0.114, 0.994], [-1.0, 0.0, 0.0]])
    u, _, vt = np.linalg.svd(rotation)
    target = pin.SE3(u @ vt, np.array([-0.25, 0.901, 0.226]))
    solver = IkSolver(robot)
    found = [solver.solve(target, seed, np.random.default_rng(k)) for k in range(3)]
    for q in found:
        assert q is not None
        assert np.linalg.norm(solver.tool_pose(q).translation - target.translation) < 1e-3
        assert q[1] > 0.5  # the shoulder leans out towards the target, not back over itself
        np.testing.assert_array_equal(q, found[0])  # no random restart was needed


def test_a_vertical_leg_rises_straight_up_keeping_the_orientation(robot: RobotModel) -> None:
    scene = lone_scene()
    solver = IkSolver(robot)
    q = solve_ik(robot, side_grasp_target(scene, 3 * math.pi / 4), robot.home,
                 np.random.default_rng(0))
    assert q is not None
    start = solver.tool_pose(q)
    leg = vertical_leg(solver, q, 0.35)
    assert leg is not None and len(leg) >= 2
    np.testing.assert_array_equal(leg[0], q)
    tools = [solver.tool_pose(c) for c in leg]
    for before, after in zip(tools, tools[1:], strict=False):
        assert 0 < after.translation[2] - before.translation[2] <= LEG_STEP + 1e-3
    for t in tools:
        assert np.linalg.norm(t.translation[:2] - start.translation[:2]) < 2e-3
        assert np.linalg.norm(pin.log3(t.rotation.T @ start.rotation)) < 2e-2
    assert abs(tools[-1].translation[2] - 0.35) < 1e-3
    assert vertical_leg(solver, q, 0.05) == [q]  # already above
    assert vertical_leg(solver, q, start.translation[2] + MAX_RISE + 0.01) is None
    # The grasp from the other side, as IK finds it from home, has the wrist (joint 5)
    # at its limit: it can't be lifted far (why the reasoner prefers liftable grasps).
    stuck = solve_ik(robot, side_grasp_target(scene, math.pi), robot.home,
                     np.random.default_rng(0))
    assert stuck is not None and stuck[4] <= robot.lower[4] + 1e-6
    assert vertical_leg(solver, stuck, 0.35) is None


def test_the_ik_linear_solve_gives_numpys_answer() -> None:
    """The IK's unchecked solve (services.geometry.ik._linear_solver) is the same LAPACK
    routine as numpy.linalg.solve: bit-identical on damped J J^T systems."""
    from services.geometry.ik import _solve_linear

    rng = np.random.default_rng(3)
    for _ in range(50):
        jac = rng.normal(size=(6, 7))
        a = jac @ jac.T + 1e-3 * np.eye(6)
        b = rng.normal(size=6)
        assert np.array_equal(_solve_linear(a, b), np.linalg.solve(a, b))


@pytest.mark.parametrize("name", ["panda", "ur5"])
def test_the_wrists_reach_holds_every_posture_and_is_near_the_stretched_arm(name: str) -> None:
    robot = load_robot(name)
    assert robot.wrist_in_tool is not None
    model, data = robot.model, robot.model.createData()
    last = model.getJointId(robot.facts.arm_joints[-1])
    solver = IkSolver(robot)
    rng = np.random.default_rng(7)
    farthest = 0.0
    for _ in range(3000):
        q = robot.random_q(rng)
        pin.forwardKinematics(model, data, robot.full_q(q, 0.0))
        wrist = data.oMi[last].translation
        # The wrist is where the tool frame's pose says it is.
        tool = solver.tool_pose(q)
        np.testing.assert_allclose(tool.rotation @ robot.wrist_in_tool + tool.translation,
                                   wrist, atol=1e-9)
        farthest = max(farthest, float(np.linalg.norm(wrist - robot.reach_origin)))
    assert farthest <= robot.wrist_radius
    # Near what random postures reach, and well inside the chain's triangle inequality.
    assert robot.wrist_radius < farthest + 0.03
    assert robot.wrist_radius < robot.reach_radius - 0.2


def test_yaws_whose_wrist_is_out_of_reach_are_refused_unsolved_and_the_rest_solve_as_before(
    robot: RobotModel,
) -> None:
    # non_monotonic/8_cylinders' outer slot, 0.934 m out, where few yaws have a solution.
    scene = lone_scene((0.9, -0.25))
    cylinder = scene.objects[0]
    assert isinstance(cylinder.geometry, Cylinder)
    frame = pose_to_se3(cylinder.pose)
    no_shortcut = dataclasses.replace(robot, wrist_in_tool=None)
    fast, full = IkSolver(robot), IkSolver(no_shortcut)
    rng_fast, rng_full = np.random.default_rng(3), np.random.default_rng(3)
    solved = 0
    for yaw in grasps.side_grasp_yaws(0.0, 60):
        target = frame * grasps.tool_in_object(cylinder.geometry, yaw, 0.9)
        a = fast.solve(target, robot.home, rng_fast)
        b = full.solve(target, robot.home, rng_full)
        assert (a is None) == (b is None)
        if a is not None and b is not None:
            solved += 1
            np.testing.assert_array_equal(a, b)
    assert solved > 0
    assert fast.skipped > 20  # the yaws that put the wrist beyond the base's side
    assert fast.attempts < full.attempts
    # The refused calls drew the restarts a full search draws: the streams still agree.
    assert rng_fast.uniform() == rng_full.uniform()
