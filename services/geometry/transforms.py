"""Conversions between scene poses (xyz + fixed-axis rpy) and pinocchio SE3."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from proto.scene import Pose


def pose_to_se3(pose: Pose) -> pin.SE3:
    # Fixed axes x, then y, then z: R = Rz(yaw) Ry(pitch) Rx(roll), which is rpyToMatrix.
    rotation = pin.rpy.rpyToMatrix(*(float(a) for a in pose.rpy))
    return pin.SE3(rotation, np.array(pose.xyz, dtype=np.float64))


def se3_to_pose(transform: pin.SE3) -> Pose:
    rpy = pin.rpy.matrixToRpy(transform.rotation)
    t = transform.translation
    return Pose(
        xyz=(float(t[0]), float(t[1]), float(t[2])),
        rpy=(float(rpy[0]), float(rpy[1]), float(rpy[2])),
    )


def translation(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z], dtype=np.float64))


def rot_z(angle: float) -> pin.SE3:
    c, s = math.cos(angle), math.sin(angle)
    return pin.SE3(np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.zeros(3))


def position_distance(a: Pose, b: Pose) -> float:
    return float(np.linalg.norm(np.subtract(a.xyz, b.xyz)))


def rotation_distance(a: pin.SE3, b: pin.SE3) -> float:
    """The angle (rad) of the rotation taking a's orientation to b's."""
    return float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation)))
