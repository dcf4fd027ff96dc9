"""The Husky + UR5 mobile manipulator as one generated model: the base's file set under
the arm, the same file in Pinocchio and PyBullet, its footprint, stow pose and tray, and
the arm's IK from a given base pose."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet
import pytest
from pybullet_utils.bullet_client import BulletClient

from proto.messages import Action, CheckRequest
from proto.messages import WorldState as State
from proto.scene import Pose, RobotSpec, Scene
from services.common.mobile_model import ARM_MOUNT_JOINT, mesh_bounds
from services.common.robot_models import srdf_path, urdf_path
from services.common.robots import HUSKY, HUSKY_UR5, UR5, pybullet_data_dir
from services.common.scenarios import load_scene
from services.geometry.collision import CollisionWorld
from services.geometry.mobile import in_tray, tray_surface, with_base, with_tray
from services.geometry.robot import RobotModel, load_robot
from services.reasoner.core import check
from services.simulator.urdf import pybullet_urdf


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("husky_ur5")


def _root(path: Path) -> ET.Element:
    return ET.fromstring(path.read_text())


def test_one_file_the_base_renamed_under_the_arm_with_every_mesh_present() -> None:
    path = urdf_path(HUSKY_UR5)
    assert pybullet_urdf(HUSKY_UR5) == path  # physics loads the file planning loads
    root = _root(path)
    links = [e.attrib["name"] for e in root.findall("link")]
    assert len(links) == len(set(links))  # the base's base_link no longer clashes
    assert {"base_link", "tool0", UR5.tool_frame, "husky_base_footprint"} <= set(links)
    assert "world" not in links and "husky_imu_link" not in links
    joints = {e.attrib["name"]: e for e in root.findall("joint")}
    children = {e.find("child").attrib["link"] for e in joints.values()}  # type: ignore[union-attr]
    assert [name for name in links if name not in children] == ["husky_base_footprint"]
    moving = {n for n, e in joints.items() if e.attrib["type"] != "fixed"}
    assert moving == {*UR5.arm_joints, *UR5.finger_joints}  # the wheels are fixed
    mount = joints[ARM_MOUNT_JOINT]
    assert mount.find("child").attrib["link"] == "base_link"  # type: ignore[union-attr]
    meshes = [e.attrib["filename"] for e in root.iter("mesh")]
    assert meshes and all(Path(m).is_file() for m in meshes)
    assert "package://" not in path.read_text()


def test_pinocchio_has_the_arm_and_fingers_only_and_the_arm_where_the_facts_put_it(
    robot: RobotModel,
) -> None:
    assert robot.nq == 6 and robot.model.nq == 8
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.full_q(robot.home, 0.0))
    arm_base = data.oMf[robot.model.getFrameId("base_link")]
    assert arm_base.translation == pytest.approx(HUSKY.arm_mount, abs=1e-9)
    assert np.allclose(arm_base.rotation, np.eye(3))


def test_the_footprint_fact_is_the_base_geometry_outline(robot: RobotModel) -> None:
    data = robot.model.createData()
    gdata = robot.collision_model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.full_q(robot.home, 0.0))
    pin.updateGeometryPlacements(robot.model, data, robot.collision_model, gdata)
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for k, go in enumerate(robot.collision_model.geometryObjects):
        if not go.name.startswith(HUSKY.link_prefix):
            continue
        go.geometry.computeLocalAABB()
        box = go.geometry.aabb_local
        for corner in (box.min_, box.max_):
            xy = (gdata.oMg[k].act(np.asarray(corner)))[:2]
            lo, hi = np.minimum(lo, xy), np.maximum(hi, xy)
    length, width = HUSKY.footprint
    assert hi - lo == pytest.approx([length, width], abs=2e-3)
    assert (hi + lo) / 2.0 == pytest.approx([0.0, 0.0], abs=2e-3)  # centred on the base frame


def test_chassis_collides_as_its_mesh_box_not_the_taller_box_in_the_file(
    robot: RobotModel,
) -> None:
    lo, hi = mesh_bounds(pybullet_data_dir() / "husky" / "meshes" / "base_link.stl")
    gid = robot.collision_model.getGeometryId("husky_base_link_0")
    box = robot.collision_model.geometryObjects[gid].geometry
    assert 2.0 * np.asarray(box.halfSide) == pytest.approx(np.subtract(hi, lo), abs=1e-6)
    top = robot.collision_model.geometryObjects[gid].placement.translation[2] + box.halfSide[2]
    assert top < HUSKY.arm_mount[2]  # the arm and the tray stand above it


def test_stowed_home_is_free_inside_the_footprint_and_off_the_tray(robot: RobotModel) -> None:
    scene = with_tray(load_scene("sort_clutter/8_cylinders"))
    world = CollisionWorld(robot, State(scene=scene, q=list(robot.home)))
    assert world.is_valid(robot.home)  # the tray (a surface of the scene) included
    data = robot.model.createData()
    gdata = robot.collision_model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.full_q(robot.home, 0.0))
    pin.updateGeometryPlacements(robot.model, data, robot.collision_model, gdata)
    length, width = HUSKY.footprint
    tray_front = HUSKY.tray_centre[0] + HUSKY.tray_size[0] / 2.0
    for k, go in enumerate(robot.collision_model.geometryObjects):
        if go.parentJoint == 0:
            continue  # the base and the arm's root
        x, y, _ = gdata.oMg[k].translation
        assert abs(x) < length / 2.0 and abs(y) < width / 2.0, go.name
        assert x > tray_front, go.name
    tool = world.tool_pose(robot.home)
    assert tool.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0], abs=1e-4)


def test_srdf_stands_the_arm_root_on_the_base() -> None:
    root = _root(srdf_path(HUSKY_UR5))
    pairs = {(e.attrib["link1"], e.attrib["link2"]) for e in root.iter("disable_collisions")}
    assert ("base_link", "husky_user_rail_link") in pairs
    assert ("shoulder_link", "husky_base_link") not in pairs  # a real collision stays checked


def test_pinocchio_and_pybullet_agree_on_the_tool_with_the_base_posed(robot: RobotModel) -> None:
    base = Pose(xyz=(1.2, -0.7, 0.0), rpy=(0.0, 0.0, 2.1))
    scene = load_scene("sort_clutter/8_cylinders")
    scene = scene.model_copy(update={"robot": RobotSpec(name="husky_ur5", base=base)})
    bullet = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        quat = bullet.getQuaternionFromEuler(base.rpy)
        body = bullet.loadURDF(str(pybullet_urdf(HUSKY_UR5)), base.xyz, quat, useFixedBase=True)
        infos = [bullet.getJointInfo(body, j) for j in range(bullet.getNumJoints(body))]
        index = {info[1].decode(): j for j, info in enumerate(infos)}
        tool_link = {info[12].decode(): j for j, info in enumerate(infos)}[UR5.tool_frame]
        rng = np.random.default_rng(3)
        for _ in range(5):
            q = robot.random_q(rng)
            for name, v in zip(UR5.arm_joints, q, strict=True):
                bullet.resetJointState(body, index[name], float(v))
            world = CollisionWorld(robot, State(scene=scene, q=list(q)))
            expected = world.tool_pose(q)
            state = bullet.getLinkState(body, tool_link, computeForwardKinematics=True)
            assert np.asarray(state[4]) == pytest.approx(expected.translation, abs=1e-6)
            x, y, z, w = state[5]
            rot = pin.Quaternion(w, x, y, z).toRotationMatrix()
            assert np.linalg.norm(pin.log3(rot.T @ expected.rotation)) < 1e-6
    finally:
        bullet.disconnect()


def _docked(scene: Scene, table: str) -> Scene:
    dock = scene.surface(table).dock
    assert dock is not None
    return scene.model_copy(update={"robot": RobotSpec(name="husky_ur5", base=dock)})


def test_arm_reaches_a_pick_on_the_cluttered_table_from_its_dock(robot: RobotModel) -> None:
    scene = _docked(load_scene("sort_clutter/8_cylinders"), "table_3")
    # Of the cylinders nearest the base, one nothing stands in front of.
    reply = check(CheckRequest(state=State(scene=scene, q=list(robot.home)),
                               actions=[Action(name="pick", args=["red_0", "table_3"])]))
    assert reply.failure is None, reply.failure
    world = CollisionWorld(robot, State(scene=scene, q=list(robot.home)))
    tool = world.tool_pose(reply.geometry[0].q)
    assert np.linalg.norm(tool.translation - np.array(scene.object("red_0").pose.xyz)) < 2e-3
    assert abs(tool.rotation[2, 2]) < 0.02  # a side grasp, as the fixed arms take
    assert math.isfinite(float(np.sum(reply.geometry[0].q)))


def test_the_tray_rides_with_the_base_and_so_does_what_stands_in_it() -> None:
    scene = with_tray(load_scene("sort_clutter/8_cylinders"))
    tray = scene.surface("tray")
    assert tray.kind == "tray" and tray.top_z() == pytest.approx(HUSKY.tray_centre[2])
    # Put red_0 in the tray, then drive a quarter turn round to (1, 2).
    spot = (tray.pose.xyz[0] + 0.05, tray.pose.xyz[1], tray.top_z() + 0.1)
    objects = [o.model_copy(update={"pose": Pose(xyz=spot)}) if o.id == "red_0" else o
               for o in scene.objects]
    scene = scene.model_copy(update={"objects": objects})
    assert in_tray(scene, scene.object("red_0").pose)
    assert not in_tray(scene, scene.object("red_1").pose)
    moved = with_base(scene, Pose(xyz=(1.0, 2.0, 0.0), rpy=(0.0, 0.0, math.pi / 2)))
    assert moved.surface("tray") == tray_surface(HUSKY, moved.robot.base)
    assert in_tray(moved, moved.object("red_0").pose)
    # In the base frame it stands where it stood: 0.2 m behind the base centre.
    x, y, z = moved.object("red_0").pose.xyz
    assert (x, y, z) == pytest.approx((1.0, 2.0 - 0.2, spot[2]), abs=1e-9)
    assert moved.object("red_1").pose == scene.object("red_1").pose
