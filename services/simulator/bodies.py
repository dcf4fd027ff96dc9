"""Building the bodies of a scene in a physics client: the floor, the static
surfaces, the dynamic objects, and the robot loaded from its URDF with its joint table.

Each function makes exactly the PyBullet calls the world's build used to make, in the
same order: PyBullet's results depend on the order bodies are created in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient

from proto.scene import Box, MovableObject, Pose, Scene, Surface
from services.common.robots import RobotFacts
from services.simulator.frames import to_transform
from services.simulator.physics import Contact, PhysicsParams
from services.simulator.trajectory import JointBounds
from services.simulator.urdf import pybullet_urdf


def set_contact(p: BulletClient, body: int, link: int, c: Contact) -> None:
    p.changeDynamics(
        body,
        link,
        lateralFriction=c.lateral,
        spinningFriction=c.spinning,
        rollingFriction=c.rolling,
        frictionAnchor=int(c.anchor),
    )


def add_floor(p: BulletClient, scene: Scene, physics: PhysicsParams) -> None:
    # Scenes describe table tops only; a floor under them lets an object knocked
    # off come to rest (and stay observable) instead of falling forever.
    lowest = min(s.pose.xyz[2] - s.size[2] / 2.0 for s in scene.surfaces)
    shape = p.createCollisionShape(pybullet.GEOM_PLANE)
    floor = p.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=shape,
        basePosition=[0.0, 0.0, lowest - physics.floor_below_surfaces],
    )
    set_contact(p, floor, -1, physics.surface)


def add_surface(p: BulletClient, s: Surface, physics: PhysicsParams) -> int:
    half = [v / 2.0 for v in s.size]
    shape = p.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
    pos, quat = to_transform(s.pose)
    body: int = p.createMultiBody(
        baseMass=0.0, baseCollisionShapeIndex=shape, basePosition=pos, baseOrientation=quat
    )
    set_contact(p, body, -1, physics.surface)
    return body


def add_object(p: BulletClient, o: MovableObject, physics: PhysicsParams) -> int:
    g = o.geometry
    if isinstance(g, Box):
        shape = p.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[v / 2.0 for v in g.size])
    else:
        shape = p.createCollisionShape(pybullet.GEOM_CYLINDER, radius=g.radius, height=g.height)
    pos, quat = to_transform(o.pose)
    body: int = p.createMultiBody(
        baseMass=o.mass,
        baseCollisionShapeIndex=shape,
        basePosition=pos,
        baseOrientation=quat,
        # A lone rigid body needs no reduced coordinates, and the maximal form
        # steps faster.
        useMaximalCoordinates=True,
    )
    set_contact(p, body, -1, physics.object)
    # A resting object that fell asleep would ignore a teleport or a neighbour
    # taken away from under it.
    p.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_DISABLE_SLEEPING)
    return body


@dataclass(frozen=True)
class RobotBody:
    """The robot's body and the joint indices the world drives, from its URDF."""

    body: int
    arm: list[int]
    fingers: list[int]
    tool: int
    bounds: JointBounds
    arm_forces: list[float]


def load_robot(p: BulletClient, base: Pose, rf: RobotFacts) -> RobotBody:
    """Load the robot's URDF on its fixed base and read its joint table (nothing is
    set on the joints yet)."""
    pos, quat = to_transform(base)
    robot: int = p.loadURDF(
        str(pybullet_urdf(rf)),
        basePosition=pos,
        baseOrientation=quat,
        useFixedBase=True,
        # Inertias as the URDF gives them (PyBullet otherwise derives them from
        # the collision shapes); visuals are not needed without a renderer.
        flags=pybullet.URDF_USE_INERTIA_FROM_FILE | pybullet.URDF_IGNORE_VISUAL_SHAPES,
    )
    joints: dict[str, int] = {}
    links: dict[str, int] = {}
    lower, upper, effort, velocity = {}, {}, {}, {}
    for j in range(p.getNumJoints(robot)):
        info = p.getJointInfo(robot, j)
        name = info[1].decode()
        joints[name] = j
        links[info[12].decode()] = j
        lower[name], upper[name], effort[name], velocity[name] = info[8:12]
    missing = [n for n in (*rf.arm_joints, *rf.finger_joints) if n not in joints]
    if missing or rf.tool_frame not in links:
        raise ValueError(f"robot: URDF lacks {missing or [rf.tool_frame]}")
    return RobotBody(
        body=robot,
        arm=[joints[n] for n in rf.arm_joints],
        fingers=[joints[n] for n in rf.finger_joints],
        tool=links[rf.tool_frame],
        bounds=JointBounds(
            lower=np.array([lower[n] for n in rf.arm_joints]),
            upper=np.array([upper[n] for n in rf.arm_joints]),
            velocity=np.array([velocity[n] for n in rf.arm_joints]),
        ),
        arm_forces=[float(effort[n]) for n in rf.arm_joints],
    )
