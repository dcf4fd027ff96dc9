"""Pose math on scene poses with numpy alone (no Pinocchio, no coal), for services
that only compare poses, such as the executive."""

from __future__ import annotations

import math

import numpy as np

from proto.scene import Pose

# A cylinder whose axis is this far (rad) from vertical lies on its side (one knocked
# over): the grasps around a lying axis (grasps.py) and the executive's answer to a
# blockage it is part of (recovery.py) both start there.
LYING_TILT = 1.0

# How far (m) a pick lifts its object straight up before carrying it (its post_q), and
# a place comes down onto its spot (pre_q): the reasoner's lift (grasps.py) and the
# executive's look at whether a picked object came up with the hand (execution.py).
LIFT_HEIGHT = 0.05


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


def is_lying(pose: Pose) -> bool:
    return axis_tilt(pose, Pose()) > LYING_TILT
