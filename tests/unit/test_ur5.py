"""The UR5 with its modelled parallel gripper, in every world the Panda works in: the
generated URDF, Pinocchio against PyBullet, IK, the reasoner and a real finger grasp."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Literal

import numpy as np
import numpy.typing as npt
import pinocchio as pin
import pybullet
import pytest
from pybullet_utils.bullet_client import BulletClient

from proto.messages import Action, CheckRequest, CreateWorld, ExecuteRequest, RunRef, Trajectory
from proto.messages import WorldState as State
from proto.scene import Cylinder, Goal, MovableObject, Pose, RobotSpec, Scene
from services.common.gripper_model import gripper_links
from services.common.robot_models import urdf_path
from services.common.robots import UR5, ParallelGripper, robot_facts
from services.common.scenarios import load_scene
from services.geometry import grasps
from services.geometry.collision import CollisionWorld
from services.geometry.ik import LOCAL_OPTIONS, IkSolver
from services.geometry.robot import RobotModel, load_robot
from services.reasoner.core import check
from services.simulator import Simulator
from services.simulator.urdf import pybullet_urdf

Vec = npt.NDArray[np.float64]
EMPTY = Trajectory(t=[], q=[])


def _gripper() -> ParallelGripper:
    assert UR5.gripper is not None
    return UR5.gripper


GRIPPER = _gripper()
LINKS = gripper_links(UR5)


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("ur5")


def with_ur5(scene: Scene) -> Scene:
    return scene.model_copy(update={"robot": RobotSpec(name="ur5", base=scene.robot.base)})


def lone_cylinder_scene() -> Scene:
    table = load_scene("clutter_table/15/problem_0").surface("table")
    cyl = MovableObject(
        id="cyl",
        geometry=Cylinder(radius=0.015, height=0.2),
        pose=Pose(xyz=(0.55, 0.0, table.top_z() + 0.1)),
    )
    return Scene(
        name="lone_cylinder", robot=RobotSpec(name="ur5"), surfaces=[table], objects=[cyl],
        goal=Goal(holding="cyl"),
    )


def home_state(scene: Scene) -> State:
    return State(scene=scene, q=list(UR5.home))


# ------------------------------------------------------------------ the model


def test_combined_urdf_is_the_arm_plus_a_gripper_with_resolved_meshes(
    robot: RobotModel,
) -> None:
    path = urdf_path(UR5)
    assert pybullet_urdf(UR5) == path  # PyBullet loads the very file Pinocchio does
    text = path.read_text()
    assert "package://" not in text
    root = ET.fromstring(text)
    links = {e.attrib["name"] for e in root.findall("link")}
    assert {"base_link", "wrist_3_link", "ee_link", "tool0", *LINKS.bodies, LINKS.tool} <= links
    prismatic = {
        e.attrib["name"]: e for e in root.findall("joint") if e.attrib["type"] == "prismatic"
    }
    assert set(prismatic) == set(UR5.finger_joints)
    for joint in prismatic.values():
        limit = joint.find("limit")
        assert limit is not None
        assert float(limit.attrib["upper"]) == pytest.approx(0.0425)  # the 85 mm stroke
    # Every mesh the file names exists.
    meshes = [e.attrib["filename"] for e in root.iter("mesh")]
    assert meshes and all(Path(m).is_file() for m in meshes)
    # The joint-limited arm: +-pi on every joint, the URDF's velocity limits.
    assert robot.nq == 6
    assert np.allclose(robot.upper, math.pi) and np.allclose(robot.lower, -math.pi)
    assert np.allclose(robot.max_velocity, [3.15, 3.15, 3.15, 3.2, 3.2, 3.2])
    assert robot.finger_lower == 0.0 and robot.finger_upper == pytest.approx(0.0425)


def test_tool_frame_sits_between_the_pads_out_along_ee_link_x(robot: RobotModel) -> None:
    model = robot.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, robot.full_q(robot.home, 0.02))
    ee = data.oMf[model.getFrameId("ee_link")]
    tool = data.oMf[robot.tool_frame_id]
    local = ee.inverse() * tool
    # 0.154 m along ee_link's x (the flange normal), which is the tool's approach z.
    assert local.translation == pytest.approx([GRIPPER.tcp_offset, 0.0, 0.0], abs=1e-9)
    assert GRIPPER.tcp_offset == pytest.approx(0.154)
    assert local.rotation[:, 2] == pytest.approx([1.0, 0.0, 0.0], abs=1e-9)
    # The pads' centres are on the tool's y axis, one each side, their inner faces at
    # the finger joint value.
    gdata = robot.collision_model.createData()
    pin.updateGeometryPlacements(model, data, robot.collision_model, gdata)
    for name, side in ((LINKS.left_finger, 1.0), (LINKS.right_finger, -1.0)):
        gid = robot.collision_model.getGeometryId(f"{name}_0")  # the pad
        pad = tool.inverse() * gdata.oMg[gid]
        half_thickness = GRIPPER.pad_size[1] / 2.0
        assert pad.translation == pytest.approx([0.0, side * (0.02 + half_thickness), 0.0],
                                                abs=1e-9)


def test_home_faces_the_table_and_is_free(robot: RobotModel) -> None:
    scene = with_ur5(load_scene("clutter_table/15/problem_0"))
    world = CollisionWorld(robot, home_state(scene))
    tool = world.tool_pose(robot.home)
    assert tool.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0], abs=1e-5)  # pointing down
    assert tool.rotation[:, 0] == pytest.approx([1.0, 0.0, 0.0], abs=1e-5)  # x along +x
    assert 0.4 < tool.translation[0] < 0.6 and tool.translation[2] > 0.25
    assert world.is_valid(robot.home)


class BulletRobot:
    """The combined URDF loaded in PyBullet, posed joint by joint (no physics)."""

    def __init__(self) -> None:
        self.p = BulletClient(connection_mode=pybullet.DIRECT)
        self.body = self.p.loadURDF(
            str(pybullet_urdf(UR5)), useFixedBase=True,
            flags=pybullet.URDF_USE_INERTIA_FROM_FILE | pybullet.URDF_IGNORE_VISUAL_SHAPES,
        )
        self.joint: dict[str, int] = {}
        self.link: dict[str, int] = {}
        for j in range(self.p.getNumJoints(self.body)):
            info = self.p.getJointInfo(self.body, j)
            self.joint[info[1].decode()] = j
            self.link[info[12].decode()] = j

    def pose(self, q: Vec, finger: float) -> None:
        for name, v in zip(UR5.arm_joints, q, strict=True):
            self.p.resetJointState(self.body, self.joint[name], float(v))
        for name in UR5.finger_joints:
            self.p.resetJointState(self.body, self.joint[name], finger)

    def link_frame(self, link: str) -> pin.SE3:
        state = self.p.getLinkState(self.body, self.link[link], computeForwardKinematics=True)
        return se3(state[4], state[5])

    def collision_shapes(self, link: str) -> list[pin.SE3]:
        """World poses of the link's collision boxes, in URDF order."""
        index = self.link[link]
        state = self.p.getLinkState(self.body, index, computeForwardKinematics=True)
        com = se3(state[0], state[1])
        # Shape frames are given relative to the link's inertial frame.
        return [com * se3(s[5], s[6]) for s in self.p.getCollisionShapeData(self.body, index)]

    def close(self) -> None:
        self.p.disconnect()


def se3(pos: Sequence[float], quat: Sequence[float]) -> pin.SE3:
    x, y, z, w = quat
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.array(pos, dtype=float))


def test_pinocchio_and_pybullet_agree_on_tool_frame_and_pads(robot: RobotModel) -> None:
    bullet = BulletRobot()
    try:
        model = robot.model
        data = model.createData()
        gdata = robot.collision_model.createData()
        rng = np.random.default_rng(7)
        for _ in range(6):
            q = robot.random_q(rng)
            finger = float(rng.uniform(0.0, GRIPPER.stroke))
            bullet.pose(q, finger)
            pin.framesForwardKinematics(model, data, robot.full_q(q, finger))
            pin.updateGeometryPlacements(model, data, robot.collision_model, gdata)
            tool = data.oMf[robot.tool_frame_id]
            got = bullet.link_frame(UR5.tool_frame)
            assert np.linalg.norm(got.translation - tool.translation) < 1e-6
            assert np.linalg.norm(pin.log3(got.rotation.T @ tool.rotation)) < 1e-6
            for link in (LINKS.left_finger, LINKS.right_finger):
                shapes = bullet.collision_shapes(link)
                assert len(shapes) == 2  # pad and finger body
                for k, shape in enumerate(shapes):
                    gid = robot.collision_model.getGeometryId(f"{link}_{k}")
                    expected = gdata.oMg[gid]
                    assert np.linalg.norm(shape.translation - expected.translation) < 1e-6
                    assert np.linalg.norm(pin.log3(shape.rotation.T @ expected.rotation)) < 1e-6
            # The pads' inner faces are 2 * finger apart, across the tool's y axis.
            pads = [bullet.collision_shapes(link)[0] for link in (LINKS.left_finger,
                                                                  LINKS.right_finger)]
            gap = float((pads[0].translation - pads[1].translation) @ tool.rotation[:, 1])
            assert gap - GRIPPER.pad_size[1] == pytest.approx(2.0 * finger, abs=1e-6)
    finally:
        bullet.close()


# --------------------------------------------------------------- IK, reasoner


def test_ik_reaches_a_level_side_grasp_of_a_lone_cylinder(robot: RobotModel) -> None:
    scene = lone_cylinder_scene()
    reply = check(CheckRequest(state=home_state(scene), actions=[Action(name="pick",
                                                                        args=["cyl", "table"])]))
    assert reply.failure is None and len(reply.geometry) == 1
    g = reply.geometry[0]
    world = CollisionWorld(robot, home_state(scene))
    tool = world.tool_pose(g.q)
    cylinder = np.array(scene.object("cyl").pose.xyz)
    assert np.linalg.norm(tool.translation - cylinder) < 1.5e-3  # on the axis, mid-height
    assert abs(tool.rotation[2, 2]) < 0.02  # approach horizontal
    assert abs(tool.rotation[2, 1]) < 0.02  # fingers close horizontally
    assert tool.rotation[2, 0] == pytest.approx(grasps.TOOL_X_ALONG_AXIS, abs=0.02)
    assert robot.within_limits(np.asarray(g.q))
    assert world.is_valid(g.q, ignore={"cyl"}) and world.is_valid(g.pre_q)
    pre = world.tool_pose(g.pre_q)
    back = tool.translation - pre.translation
    assert float(back @ tool.rotation[:, 2]) == pytest.approx(grasps.APPROACH_STANDOFF, abs=2e-3)


def test_pick_in_the_clutter_is_obstructed_by_real_neighbours(robot: RobotModel) -> None:
    clutter = with_ur5(load_scene("clutter_table/15/problem_0"))
    pick = Action(name="pick", args=["object_0", "table"])
    reply = check(CheckRequest(state=home_state(clutter), actions=[pick]))
    failure = reply.failure
    assert failure is not None and failure.reason == "obstructed"
    assert failure.obstructors and "object_0" not in failure.obstructors
    target = np.array(clutter.object("object_0").pose.xyz[:2])
    for o in failure.obstructors:
        assert np.linalg.norm(np.array(clutter.object(o).pose.xyz[:2]) - target) < 0.25
    # The obstruction is the real cause: without those objects the pick is feasible.
    freed = clutter.model_copy(deep=True)
    freed.objects = [o for o in freed.objects if o.id not in failure.obstructors]
    again = check(CheckRequest(state=home_state(freed), actions=[pick]))
    assert again.failure is None
    world = CollisionWorld(robot, home_state(freed))
    assert world.is_valid(again.geometry[0].q, ignore={"object_0"})


def test_unknown_robot_names_the_field() -> None:
    with pytest.raises(ValueError, match="robot"):
        robot_facts("ur10")


# ---------------------------------------------------------------- simulation


def smooth(waypoints: Sequence[Vec], speed: float = 0.8, dt: float = 0.02) -> Trajectory:
    """Quintic segments through `waypoints`, peak joint speed `speed` (rad/s)."""
    t, q, t0 = [0.0], [list(map(float, waypoints[0]))], 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        duration = max(0.2, 1.875 * float(np.max(np.abs(b - a))) / speed)
        n = max(2, math.ceil(duration / dt))
        for k in range(1, n + 1):
            s = k / n
            q.append(list(map(float, a + (b - a) * (10 * s**3 - 15 * s**4 + 6 * s**5))))
            t.append(t0 + s * duration)
        t0 += duration
    return Trajectory(t=t, q=q)


def request(
    gripper: Literal["close", "open"],
    approach: Trajectory = EMPTY,
    engage: Trajectory = EMPTY,
    retreat: Trajectory = EMPTY,
) -> ExecuteRequest:
    return ExecuteRequest(
        run_id="g",
        action=Action(name="pick" if gripper == "close" else "place", args=["cyl"]),
        object_id="cyl",
        gripper=gripper,
        approach=approach,
        engage=engage,
        retreat=retreat,
    )


@pytest.fixture
def sim() -> Iterator[Simulator]:
    s = Simulator()
    yield s
    s.close()


def test_finger_grasp_lifts_the_cylinder_and_open_releases_it(
    robot: RobotModel, sim: Simulator
) -> None:
    scene = lone_cylinder_scene()
    created = sim.create(CreateWorld(run_id="g", scene=scene))
    home = np.array(UR5.home)
    assert np.max(np.abs(np.array(created.q) - home)) < 1e-3
    assert sim.world("g").fingers() == pytest.approx([UR5.finger_open] * 2, abs=1e-4)
    start = sim.observe(RunRef(run_id="g")).objects["cyl"]

    # A level side grasp at mid-height from -x (the robot's side), by Pinocchio IK.
    ik = IkSolver(robot)
    rng = np.random.default_rng(0)
    cylinder = pin.SE3(np.eye(3), np.array(start.xyz))
    tool = cylinder * grasps.tool_in_object(Cylinder(radius=0.015, height=0.2), math.pi)
    q_grasp = ik.solve(tool, home, rng)
    assert q_grasp is not None
    line: list[Vec] = []
    seed = q_grasp
    for s in np.linspace(0.0, 1.0, 6):  # straight in along the approach axis
        q = ik.solve(grasps.backed_off(tool, grasps.APPROACH_STANDOFF * (1.0 - s)), seed, rng,
                     LOCAL_OPTIONS)
        assert q is not None
        line.append(q)
        seed = q
    q_pre, q_grasp = line[0], line[-1]
    q_lift = ik.solve(grasps.lifted(tool, 0.1), q_grasp, rng, LOCAL_OPTIONS)
    assert q_lift is not None

    reply = sim.execute(request(
        "close",
        approach=smooth([home, q_pre]),
        engage=smooth(line, speed=0.2),
        retreat=smooth([q_grasp, q_lift], speed=0.3),
    ))
    obs = sim.observe(RunRef(run_id="g"))
    assert reply.holding == "cyl" and obs.holding == "cyl"
    lifted = obs.objects["cyl"]
    assert lifted.xyz[2] - start.xyz[2] == pytest.approx(0.1, abs=5e-3)
    assert np.linalg.norm(np.subtract(lifted.xyz[:2], start.xyz[:2])) < 5e-3
    assert obs.grasp is not None and np.linalg.norm(obs.grasp.xyz) < 3e-3  # between the pads
    # The pads stopped on the cylinder: each finger at its radius.
    assert sim.world("g").fingers() == pytest.approx([0.015, 0.015], abs=1.5e-3)

    # Carried fast, the cylinder stays put in the hand and upright.
    far = ik.solve(translation_of(tool, (-0.15, -0.25, 0.15)), q_lift, rng, LOCAL_OPTIONS)
    assert far is not None
    sim.execute(request("close", approach=smooth([q_lift, far], speed=2.0),
                        retreat=smooth([far, q_lift], speed=2.0)))
    carried = sim.observe(RunRef(run_id="g"))
    assert carried.holding == "cyl" and carried.grasp is not None
    assert np.linalg.norm(np.subtract(carried.grasp.xyz, obs.grasp.xyz)) < 2e-3

    # Set down, open, back off: released, standing where it was.
    reply = sim.execute(request(
        "open",
        engage=smooth([q_lift, q_grasp], speed=0.3),
        retreat=smooth([q_grasp, q_pre], speed=0.3),
    ))
    obs = sim.observe(RunRef(run_id="g"))
    assert reply.holding is None and obs.holding is None
    placed = obs.objects["cyl"]
    assert placed.xyz[2] == pytest.approx(start.xyz[2], abs=2e-3)
    assert max(abs(placed.rpy[0]), abs(placed.rpy[1])) < 0.02
    assert np.linalg.norm(np.subtract(placed.xyz[:2], start.xyz[:2])) < 5e-3
    assert sim.world("g").fingers() == pytest.approx([UR5.finger_open] * 2, abs=1e-3)


def translation_of(pose: pin.SE3, offset: tuple[float, float, float]) -> pin.SE3:
    """`pose` moved by `offset` in the world frame."""
    return pin.SE3(pose.rotation, pose.translation + np.array(offset))


def test_the_planner_collides_a_link_as_pybullet_does_by_its_meshs_hull(
    robot: RobotModel,
) -> None:
    # clutter_table/35/problem_3 (h=2): on its mesh the upper arm was 1.9 cm clear of
    # a cylinder here, and PyBullet's arm, which collides the mesh's convex hull,
    # knocked it over.
    q = np.array([-0.019, -0.621, 0.587, 0.02, -1.396, -1.598])
    cyl = MovableObject(
        id="cyl", geometry=Cylinder(radius=0.015, height=0.2), pose=Pose(xyz=(0.264, 0.178, 0.095))
    )
    scene = lone_cylinder_scene().model_copy(update={"objects": [cyl]})
    world = CollisionWorld(robot, home_state(scene), margin=0.0)
    assert world.collisions(q) == {"cyl"}
    assert world.is_valid(np.array(UR5.home))  # the hulls do not meet at home

    client = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        arm = client.loadURDF(str(pybullet_urdf(UR5)), useFixedBase=True)
        count = client.getNumJoints(arm)
        joints = {client.getJointInfo(arm, j)[1].decode(): j for j in range(count)}
        for name, value in zip(UR5.arm_joints, q, strict=True):
            client.resetJointState(arm, joints[name], float(value))
        shape = client.createCollisionShape(pybullet.GEOM_CYLINDER, radius=0.015, height=0.2)
        body = client.createMultiBody(0, shape, basePosition=list(cyl.pose.xyz))
        closest = client.getClosestPoints(arm, body, 0.05)
        assert min(c[8] for c in closest) < 0.0  # the physics' arm is in it too
    finally:
        client.disconnect()
