"""Lifting straight up out of the clutter: how high the hand must go to clear every
object, and the configurations that take it there.

The cylinders stand 0.2 m tall, and a pick lifts its object only 5 cm, so a carry
starts with the held cylinder still 15 cm deep among its neighbours, where RRT-Connect
rarely finds the way up with the object kept upright
(docs/decisions/0009-action-geometry-and-overhead-moves.md).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pinocchio as pin

from proto.scene import Box, MovableObject
from services.geometry.ik import LOCAL_OPTIONS, InverseKinematics
from services.geometry.robot import FloatArray

# Height (m) between two configurations of a vertical leg: the joint-space segment
# between them stays within a millimetre or two of the vertical line.
LEG_STEP = 0.04
# A leg rises no more than this (m): higher is out of reach anyway.
MAX_RISE = 0.45
# The hand's lowest point is taken this far (m) below the tool frame (a side grasp
# holds the hand level, the fingers horizontal)...
HAND_BELOW_TOOL = 0.06
# ...and what the hand carries passes this far (m) above the highest object.
CLEARANCE = 0.03


def bounding_radius(obj: MovableObject) -> float:
    """The radius of a sphere about the object's origin that holds all of it."""
    shape = obj.geometry
    if isinstance(shape, Box):
        return 0.5 * math.sqrt(sum(v * v for v in shape.size))
    return math.hypot(shape.radius, 0.5 * shape.height)


def highest_top(objects: Iterable[MovableObject], skip: str | None = None) -> float:
    """The highest point (m, world z) any of `objects` but `skip` may reach."""
    return max(
        (o.pose.xyz[2] + bounding_radius(o) for o in objects if o.id != skip), default=0.0
    )


def clear_tool_z(
    top: float, tool: pin.SE3, held: tuple[MovableObject, pin.SE3] | None = None
) -> float:
    """The tool height at which the hand, in `tool`'s orientation, and the object it
    holds (with its pose in the tool frame) pass `CLEARANCE` above `top`."""
    below = HAND_BELOW_TOOL
    if held is not None:
        obj, grasp = held
        lowest = float((tool * grasp).translation[2]) - bounding_radius(obj)
        below = max(below, float(tool.translation[2]) - lowest)
    return top + CLEARANCE + below


def vertical_leg(
    ik: InverseKinematics, q: FloatArray, to_z: float, whole: bool = True
) -> list[FloatArray] | None:
    """Configurations from `q` up to the tool at height `to_z` (world), the tool's
    orientation kept, `LEG_STEP` apart; `[q]` when it is there already. Where the IK
    loses the way (a joint at its limit, out of reach) or the rise exceeds `MAX_RISE`:
    None, or with `whole=False` the part of the way it got (at least `[q]`)."""
    tool = ik.tool_pose(q)
    rise = to_z - float(tool.translation[2])
    if rise <= 0:
        return [q]
    if rise > MAX_RISE:
        return None if whole else [q]
    steps = math.ceil(rise / LEG_STEP)
    rng = np.random.default_rng(0)  # LOCAL_OPTIONS makes no random restarts
    out, current = [q], q
    for k in range(1, steps + 1):
        up = np.array([0.0, 0.0, rise * k / steps])
        nxt = ik.solve(pin.SE3(tool.rotation, tool.translation + up), current, rng, LOCAL_OPTIONS)
        if nxt is None:
            return None if whole else out
        current = np.asarray(nxt, dtype=np.float64)
        out.append(current)
    return out
