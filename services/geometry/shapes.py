"""The coal shapes of scene geometry: as it is, grown by a margin, and bounded by a sphere.

Shared by the collision world and the motion planner's carry clearance, so a shape is
made one way everywhere.
"""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin

from proto.scene import Box, Cylinder
from services.geometry.robot import FloatArray


def inflated(shape: Box | Cylinder, margin: float) -> coal.CollisionGeometry:
    """The coal shape of `shape` grown by `margin` on every side."""
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius + margin, shape.height + 2.0 * margin)
    return coal.Box(*(s + 2.0 * margin for s in shape.size))


def exact_shape(shape: Box | Cylinder) -> coal.CollisionGeometry:
    """The coal shape of `shape`, as it is."""
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius, shape.height)
    return coal.Box(*shape.size)


def holding_width(shape: Box | Cylinder, grasp: pin.SE3) -> float:
    """Half the held object's extent along the tool's y axis (the fingers' travel).

    That is the finger joint value of fingers closed on the object.
    """
    r = grasp.rotation  # object axes in the tool frame; row 1 = components along tool y
    if isinstance(shape, Cylinder):
        axis_y = abs(float(r[1, 2]))
        radial = float(np.sqrt(max(0.0, 1.0 - axis_y * axis_y)))
        return shape.radius * radial + 0.5 * shape.height * axis_y
    return float(np.sum(np.abs(r[1, :]) * np.asarray(shape.size)) / 2.0)


# A shape of the hand, its placement in the tool frame, and a bounding sphere (centre
# in the shape's frame, radius).
HandPart = tuple[coal.CollisionGeometry, pin.SE3, FloatArray, float]


def bounding_sphere(geometry: coal.CollisionGeometry) -> tuple[FloatArray, float]:
    """A sphere (centre in the shape's frame, radius) that holds all of the shape."""
    geometry.computeLocalAABB()
    return np.array(geometry.aabb_center, dtype=np.float64), float(geometry.aabb_radius)
