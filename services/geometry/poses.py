"""Pose math on scene poses with numpy alone (no Pinocchio, no coal), for services
that only compare poses, such as the executive."""

from __future__ import annotations

import math

import numpy as np

from proto.scene import Pose


def z_axis(pose: Pose) -> np.ndarray:
    """The z axis of a pose's rotation: the third column of Rz(yaw) Ry(pitch) Rx(roll),
    the fixed-axis convention of proto.scene (pinocchio's rpyToMatrix)."""
    r, p, y = (float(a) for a in pose.rpy)
    cr, sr = math.cos(r), math.sin(r)
    cp, sp = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    return np.array([cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr])


def axis_tilt(a: Pose, b: Pose) -> float:
    """The angle (rad) between the z axes of two poses (a cylinder's axis)."""
    return float(math.acos(max(-1.0, min(1.0, float(z_axis(a) @ z_axis(b))))))
