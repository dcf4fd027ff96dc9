"""Room around a carried object on its way between the two columns it is lifted out of
and lowered into.

A grip by two pads is a pivot: while the arm swings, the carried cylinder turns about
the line between the pads, and its far end swings into neighbours the path passes
close by. So a carry's search first asks for `MotionPlannerOptions.carry_clearance`
more room around the carried object, against the other objects, everywhere except
straight above the spots where the carry starts and ends (there the neighbours of a
cluttered spot stand closer than that, and the hand moves up and down, which does not
swing it). The measurements: docs/decisions/0012-carry-clearance.md.
"""

from __future__ import annotations

from collections.abc import Sequence

import coal
import numpy as np
import pinocchio as pin

from proto.messages import HeldObject
from proto.scene import Cylinder, MovableObject
from services.geometry.collision import CollisionWorld
from services.geometry.shapes import inflated
from services.geometry.transforms import pose_to_se3
from services.motion_planner.options import DEFAULT_OPTIONS
from services.motion_planner.smoothing import Vector


def _coal_transform(frame: pin.SE3) -> coal.Transform3s:
    return coal.Transform3s(np.asarray(frame.rotation), np.asarray(frame.translation))


def _bounding_radius(obj: MovableObject) -> float:
    g = obj.geometry
    if isinstance(g, Cylinder):
        return float(np.hypot(g.radius, g.height / 2.0))
    return float(np.linalg.norm(g.size) / 2.0)


class CarryClearance:
    """Whether the carried object, grown by `clearance` (m), is clear of every other
    object at a configuration, or is within `column_radius` (m, horizontally) of where
    it is at one of `ends`. Not thread-safe (it asks `world` for tool poses)."""

    def __init__(
        self,
        world: CollisionWorld,
        objects: Sequence[MovableObject],
        held: HeldObject,
        ends: Sequence[Vector],
        clearance: float = DEFAULT_OPTIONS.carry_clearance,
        column_radius: float = DEFAULT_OPTIONS.column_radius,
    ) -> None:
        if clearance <= 0:
            raise ValueError(f"clearance: must be > 0, got {clearance}")
        if column_radius < 0:
            raise ValueError(f"column_radius: must be >= 0, got {column_radius}")
        carried = next((o for o in objects if o.id == held.object_id), None)
        if carried is None:
            raise ValueError(f"state.held.object_id: unknown object {held.object_id!r}")
        self._world = world
        self._grasp = pose_to_se3(held.grasp)
        self._clearance = clearance
        self._column = column_radius
        self._shape = inflated(carried.geometry, clearance)
        margin = world.margin
        self._others = [
            (
                np.asarray(pose_to_se3(o.pose).translation),
                _bounding_radius(o) + margin,
                inflated(o.geometry, margin),
                _coal_transform(pose_to_se3(o.pose)),
            )
            for o in objects
            if o.id != held.object_id
        ]
        self._reach = _bounding_radius(carried) + clearance
        self._ends = [self._carried(q).translation[:2].copy() for q in ends]
        self._request = coal.CollisionRequest()
        self._result = coal.CollisionResult()

    def _carried(self, q: Vector) -> pin.SE3:
        return self._world.tool_pose(q) * self._grasp

    def is_clear(self, q: Vector) -> bool:
        frame = self._carried(q)
        centre = np.asarray(frame.translation)
        if any(float(np.linalg.norm(centre[:2] - e)) < self._column for e in self._ends):
            return True
        tf: coal.Transform3s | None = None
        for position, radius, shape, shape_tf in self._others:
            if float(np.linalg.norm(position - centre)) > radius + self._reach:
                continue
            if tf is None:
                tf = _coal_transform(frame)
            self._result.clear()
            if coal.collide(self._shape, tf, shape, shape_tf, self._request, self._result):
                return False
        return True
