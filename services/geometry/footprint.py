"""The whole robot of a mobile manipulator, stowed, as coal shapes that move with its
base (the tray and what rides in it included), checked against the scene's other
surfaces and objects: where a base may stand and drive."""

from __future__ import annotations

import math

import coal
import numpy as np
import pinocchio as pin

from proto.scene import TRAY_ID, Box, Scene
from services.geometry.mobile import BasePose, in_tray
from services.geometry.robot import RobotModel
from services.geometry.shapes import exact_shape
from services.geometry.transforms import pose_to_se3


def _se3(pose: BasePose) -> pin.SE3:
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return pin.SE3(rot, np.array([x, y, 0.0]))


class FootprintChecker:
    """The robot stowed at `q` as coal shapes in its base frame (with its tray and what
    rides in it), against the scene's other surfaces and objects.

    Not thread-safe: one per request (it reuses its coal request and result)."""

    def __init__(self, robot: RobotModel, scene: Scene, q: np.ndarray, clearance: float) -> None:
        data = robot.model.createData()
        gdata = robot.collision_model.createData()
        pin.framesForwardKinematics(robot.model, data, robot.full_q(q, robot.finger_lower))
        pin.updateGeometryPlacements(robot.model, data, robot.collision_model, gdata)
        self._parts = [(go.geometry, pin.SE3(gdata.oMg[k]))
                       for k, go in enumerate(robot.collision_model.geometryObjects)]
        # The tray and what rides in it move with the base: parts of the robot here.
        to_base = pose_to_se3(scene.robot.base).inverse()
        self._obstacles: list[tuple[str, coal.CollisionGeometry, coal.Transform3s]] = []
        for s in scene.surfaces:
            shape, where = exact_shape(Box(size=s.size)), pose_to_se3(s.pose)
            if s.id == TRAY_ID:
                self._parts.append((shape, to_base * where))
            else:
                self._obstacles.append((s.id, shape, _tf(where)))
        for o in scene.objects:
            shape, where = exact_shape(o.geometry), pose_to_se3(o.pose)
            if in_tray(scene, o.pose):
                self._parts.append((shape, to_base * where))
            else:
                self._obstacles.append((o.id, shape, _tf(where)))
        self._request = coal.CollisionRequest()
        self._request.security_margin = clearance
        self._result = coal.CollisionResult()
        self.checks = 0

    def hits(self, pose: BasePose) -> set[str]:
        """Ids of the tables and objects the robot at `pose` comes within clearance of."""
        base = _se3(pose)
        found: set[str] = set()
        for geometry, local in self._parts:
            tf = _tf(base * local)
            for ident, shape, where in self._obstacles:
                if ident in found:
                    continue
                self._result.clear()
                if coal.collide(geometry, tf, shape, where, self._request, self._result):
                    found.add(ident)
        return found

    def __call__(self, pose: BasePose) -> bool:
        self.checks += 1
        return not self.hits(pose)


def _tf(m: pin.SE3) -> coal.Transform3s:
    return coal.Transform3s(np.asarray(m.rotation), np.asarray(m.translation))
