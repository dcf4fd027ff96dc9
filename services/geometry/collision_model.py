"""The pinocchio geometry model a `CollisionWorld` checks: the robot's link meshes, the
held object fixed to the tool, and the scene's surfaces and objects as obstacles grown
by the margin, with every collision pair that can matter and what each pair is about.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import coal
import pinocchio as pin

from proto.messages import HeldObject
from proto.scene import Box, Cylinder, MovableObject, Pose, Surface
from services.geometry.robot import RobotModel
from services.geometry.shapes import exact_shape, inflated
from services.geometry.transforms import pose_to_se3

# Penetration (m) `CollisionWorld.tool_collisions` overlooks; well inside the margin.
HAND_CHECK_SLACK = 0.002
# The label of a robot-robot pair (the others are labelled with their obstacle's id).
SELF = "self"


@dataclass
class GeometryBuild:
    model: pin.GeometryModel
    labels: list[str]  # per collision pair: SELF or the obstacle's id
    tool_mount: pin.SE3  # the tool frame in its parent joint
    hand_joints: set[int]  # the joints of the hand and fingers
    held_geom: int  # the held object's geometry index, -1 when the hand is empty
    obstacle_geom: dict[str, int]  # surface or object id -> geometry index
    # Per obstacle geometry: its shape HAND_CHECK_SLACK smaller, for the quick hand check.
    slack_shape: dict[int, coal.CollisionGeometry]


def build_geometry(
    robot: RobotModel,
    surfaces: Mapping[str, Surface],
    objects: Mapping[str, MovableObject],
    poses: Mapping[str, Pose],
    held: HeldObject | None,
    margin: float,
    base_inv: pin.SE3,
) -> GeometryBuild:
    gm = pin.GeometryModel()
    for go in robot.collision_model.geometryObjects:
        gm.addGeometryObject(pin.GeometryObject(go))
    n_robot = len(robot.collision_model.geometryObjects)
    labels: list[str] = []
    for pair in robot.collision_model.collisionPairs:
        gm.addCollisionPair(pin.CollisionPair(pair.first, pair.second))
        labels.append(SELF)

    tool = robot.model.frames[robot.tool_frame_id]
    tool_mount: pin.SE3 = tool.placement
    hand_joints = {int(tool.parentJoint)} | {
        int(robot.model.getJointId(j)) for j in robot.facts.finger_joints
    }
    held_geom = -1
    if held is not None:
        shape = objects[held.object_id].geometry
        held_geom = gm.addGeometryObject(
            pin.GeometryObject(
                f"held:{held.object_id}",
                int(tool.parentJoint),
                robot.tool_frame_id,
                tool_mount * pose_to_se3(held.grasp),
                exact_shape(shape),
            )
        )
        # The hand and fingers touch what they hold by design; the rest of the arm
        # must not.
        for i, go in enumerate(robot.collision_model.geometryObjects):
            if int(go.parentJoint) not in hand_joints:
                gm.addCollisionPair(pin.CollisionPair(i, held_geom))
                labels.append(SELF)

    obstacle_geom: dict[str, int] = {}
    moving = [
        i for i, go in enumerate(robot.collision_model.geometryObjects) if go.parentJoint != 0
    ]
    fixed = [i for i in range(n_robot) if i not in moving]
    if held_geom >= 0:
        moving.append(held_geom)
    obstacles: list[tuple[str, pin.SE3, coal.CollisionGeometry, bool]] = []
    for s in surfaces.values():
        obstacles.append((s.id, pose_to_se3(s.pose), inflated(Box(size=s.size), margin), True))
    for o in objects.values():
        if held is not None and o.id == held.object_id:
            continue
        obstacles.append((o.id, pose_to_se3(poses[o.id]), inflated(o.geometry, margin), False))
    # The same obstacles HAND_CHECK_SLACK smaller, for `tool_collisions`: a contact
    # that shallow is left to `collisions` to decide (right at the margin GJK's
    # answer depends on its starting guess), so the quick check never turns down
    # what the full one lets through.
    slack_shape: dict[int, coal.CollisionGeometry] = {}
    slack = margin - HAND_CHECK_SLACK
    for oid, pose, geometry, is_surface in obstacles:
        gid = gm.addGeometryObject(
            pin.GeometryObject(f"obstacle:{oid}", 0, 0, base_inv * pose, geometry)
        )
        exact: Box | Cylinder = (
            Box(size=surfaces[oid].size) if is_surface else objects[oid].geometry
        )
        slack_shape[gid] = inflated(exact, max(slack, 0.0))
        obstacle_geom[oid] = gid
        # Links fixed to the world cannot change their contact with a support (the
        # robot is mounted on the table); against objects they still count.
        for i in moving + ([] if is_surface else fixed):
            gm.addCollisionPair(pin.CollisionPair(i, gid))
            labels.append(oid)
    return GeometryBuild(gm, labels, tool_mount, hand_joints, held_geom, obstacle_geom, slack_shape)
