"""Side grasps of cylinders and the stand-off poses around a grasp.

Tool frame convention, every robot's `tool_frame` (the Panda's `panda_hand_tcp`, the
UR5 gripper's `gripper_tcp`): z is the approach direction (out of the palm), y the
direction the fingers travel, x the remaining axis. A side grasp has
z horizontal and pointing at the cylinder's axis, y horizontal (fingers closing
across the cylinder) and x along the cylinder's axis.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from proto.scene import Cylinder
from services.geometry.poses import LIFT_HEIGHT, LYING_TILT
from services.geometry.transforms import translation

APPROACH_STANDOFF = 0.08  # m back along the approach for pick pre_q and place post_q
GRASP_HEIGHT_FRACTION = 0.5  # where along the cylinder's height the tool frame sits
# Where no side grasp at mid-height has any IK solution (an object at the edge of the
# arm's reach), grasps higher up are tried, in this order: the shoulder is above the
# table, so a higher tool reaches farther
# (docs/decisions/0016-grasp-set-reach-and-grasps-from-above.md).
FALLBACK_HEIGHT_FRACTIONS = (0.7, 0.9)
# Tool x points down the cylinder's axis: from the home seed this posture solves more
# table-height side grasps on the first IK attempt than the flipped one (x up), on both
# arms (docs/decisions/0008-robots-and-tool-frames.md).
TOOL_X_ALONG_AXIS = -1.0
# A cylinder lying on its side (LYING_TILT from vertical, one knocked over): its side
# grasps around the axis include the ones from above; with the tool on
# the axis, a 0.015 m radius puts the fingertips into the table (the Panda's reach
# ~0.012 m past its tool frame, the 2F-85-like pads' 0.019 m), so the tool stops back
# along the approach: the first of these that clears the table. The pads are
# parallel, so they still close on the widest points, at the axis height, while it
# stays within their half-length (Panda ~0.009 m, UR5 gripper 0.019 m). The grasp is
# the same transform as an upright side grasp: the object is set down upright.
LYING_STANDOFFS = (0.006, 0.012)


def side_grasp_yaws(start: float, count: int) -> list[float]:
    """`count` yaws evenly spaced around the circle from `start`, each in [0, 2 pi)."""
    if count < 1:
        raise ValueError(f"count: must be >= 1, got {count}")
    step = 2.0 * math.pi / count
    return [math.fmod(start + k * step, 2.0 * math.pi) % (2.0 * math.pi) for k in range(count)]


def yaws_between(yaws: list[float], per_gap: int) -> list[float]:
    """`per_gap` yaws evenly between each of the evenly spaced `yaws` and the next (its
    gap split in per_gap + 1), in the order of `yaws`."""
    if not yaws or per_gap < 1:
        return []
    step = 2.0 * math.pi / len(yaws)
    return [yaw + k * step / (per_gap + 1) for yaw in yaws for k in range(1, per_gap + 1)]


def random_yaw_start(rng: np.random.Generator) -> float:
    return float(rng.uniform(0.0, 2.0 * math.pi))


def tool_in_object(
    cylinder: Cylinder,
    yaw: float,
    height_fraction: float = GRASP_HEIGHT_FRACTION,
    standoff: float = 0.0,
    pitch: float = 0.0,
) -> pin.SE3:
    """The tool pose in the object frame for a side grasp from direction `yaw`.

    `yaw` is the direction (about the object's z axis, in its frame) the hand comes
    from: the tool sits on the axis, or `standoff` back from it, and its z points back
    towards the axis, i.e. along -(cos yaw, sin yaw, 0). A `pitch` (rad) > 0 tilts the
    approach down by that much, the hand coming from above the side: the fingers still
    close level, across the axis, and the pads still hold it along a line.
    """
    if not 0.0 <= height_fraction <= 1.0:
        raise ValueError(f"height_fraction: must be in [0, 1], got {height_fraction}")
    if not 0.0 <= standoff < cylinder.radius + 0.05:
        raise ValueError(f"standoff: must be in [0, radius + 0.05), got {standoff}")
    approach = -np.array([math.cos(yaw), math.sin(yaw), 0.0])
    x_axis = np.array([0.0, 0.0, TOOL_X_ALONG_AXIS])
    y_axis = np.cross(approach, x_axis)
    rotation = np.column_stack([x_axis, y_axis, approach])
    position = np.array([0.0, 0.0, (height_fraction - 0.5) * cylinder.height]) - standoff * approach
    level = pin.SE3(rotation, position)
    if pitch == 0.0:
        return level
    # About the closing axis (tool y), the approach turning downwards.
    return level * pin.SE3(pin.utils.rpyToMatrix(0.0, pitch, 0.0), np.zeros(3))


def axis_tilt_from_vertical(rotation: np.ndarray) -> float:
    """The angle (rad) between an object's z axis and the world's."""
    return float(math.acos(max(-1.0, min(1.0, float(rotation[2, 2])))))


def standoffs_for(rotation: np.ndarray) -> tuple[float, ...]:
    """How far back from the axis side grasps of a cylinder so oriented stop, in the
    order to try them."""
    return LYING_STANDOFFS if axis_tilt_from_vertical(rotation) > LYING_TILT else (0.0,)


def grasp_of(tool_pose_in_object: pin.SE3) -> pin.SE3:
    """The object pose in the tool frame (what HeldObject.grasp holds)."""
    return tool_pose_in_object.inverse()


def backed_off(tool_pose: pin.SE3, distance: float = APPROACH_STANDOFF) -> pin.SE3:
    """The tool moved `distance` back along its approach axis."""
    return tool_pose * translation(0.0, 0.0, -distance)


def lifted(tool_pose: pin.SE3, height: float = LIFT_HEIGHT) -> pin.SE3:
    """The tool moved `height` straight up in the world."""
    return translation(0.0, 0.0, height) * tool_pose
