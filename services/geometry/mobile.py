"""A mobile manipulator in a scene: its base pose in the plane, the tray it carries (a
surface of the scene that moves with the base), what rides in it, and which station
(table) the base stands at. Shared by the executive, the reasoner, the motion planner
and the simulator, so each answers these questions the same way
(docs/decisions/0037-mobile-manipulation.md)."""

from __future__ import annotations

import math

import numpy as np

from proto.scene import TRAY_ID, Pose, Scene, Surface
from services.common.robots import MobileBase, robot_facts
from services.geometry.transforms import pose_to_se3, se3_to_pose

BasePose = tuple[float, float, float]  # x, y, yaw in the world

# The arm works at a table when its root stands within this horizontal distance (m) of
# the table's top: 0.3 m at the authors' docks, the other tables 1.5 m and more away.
NEAR_REACH = 0.5


def mobile_base(scene: Scene) -> MobileBase | None:
    return robot_facts(scene.robot.name).mobile


def plane_pose(pose: Pose) -> BasePose:
    return (pose.xyz[0], pose.xyz[1], pose.rpy[2])


def floor_pose(base: BasePose) -> Pose:
    return Pose(xyz=(base[0], base[1], 0.0), rpy=(0.0, 0.0, base[2]))


def tray_surface(base: MobileBase, at: Pose) -> Surface:
    """The tray as a surface of the scene, for the base standing at `at`."""
    cx, cy, top = base.tray_centre
    sx, sy, thickness = base.tray_size
    local = Pose(xyz=(cx, cy, top - thickness / 2.0))
    return Surface(id=TRAY_ID, kind="tray", pose=se3_to_pose(pose_to_se3(at) * pose_to_se3(local)),
                   size=(sx, sy, thickness))


def in_tray(scene: Scene, pose: Pose) -> bool:
    """Whether an object at `pose` stands on the tray (within its outline)."""
    tray = next((s for s in scene.surfaces if s.id == TRAY_ID), None)
    if tray is None:
        return False
    local = pose_to_se3(tray.pose).inverse() * pose_to_se3(pose)
    x, y, z = local.translation
    sx, sy, sz = tray.size
    return bool(abs(x) <= sx / 2.0 and abs(y) <= sy / 2.0 and 0.0 <= z <= sz / 2.0 + 0.3)


def with_tray(scene: Scene) -> Scene:
    """`scene` with its robot's tray in place (or as given, for a fixed arm)."""
    base = mobile_base(scene)
    if base is None:
        return scene
    others = [s for s in scene.surfaces if s.id != TRAY_ID]
    return scene.model_copy(update={"surfaces": [*others, tray_surface(base, scene.robot.base)]})


def with_base(scene: Scene, at: Pose) -> Scene:
    """`scene` with the base moved to `at`, the tray and what rides in it with it."""
    base = mobile_base(scene)
    if base is None:
        raise ValueError(f"robot: {scene.robot.name!r} has no mobile base")
    move = pose_to_se3(at) * pose_to_se3(scene.robot.base).inverse()
    objects = [
        o.model_copy(update={"pose": se3_to_pose(move * pose_to_se3(o.pose))})
        if in_tray(scene, o.pose) else o
        for o in scene.objects
    ]
    others = [s for s in scene.surfaces if s.id != TRAY_ID]
    robot = scene.robot.model_copy(update={"base": at})
    return scene.model_copy(update={
        "robot": robot, "objects": objects, "surfaces": [*others, tray_surface(base, at)],
    })


def arm_root_xy(base: MobileBase, at: Pose) -> tuple[float, float]:
    x, y, yaw = plane_pose(at)
    mx, my, _ = base.arm_mount
    c, s = math.cos(yaw), math.sin(yaw)
    return (x + mx * c - my * s, y + mx * s + my * c)


def edge_distance(surface: Surface, xy: tuple[float, float]) -> float:
    """The horizontal distance from `xy` to the surface's top rectangle (0 inside)."""
    local = pose_to_se3(surface.pose).inverse().act(np.array([xy[0], xy[1], surface.pose.xyz[2]]))
    dx = max(0.0, abs(float(local[0])) - surface.size[0] / 2.0)
    dy = max(0.0, abs(float(local[1])) - surface.size[1] / 2.0)
    return math.hypot(dx, dy)


def stations(scene: Scene) -> list[Surface]:
    """The tables a mobile base drives to."""
    return [s for s in scene.surfaces if s.kind == "table"]


def station_at(scene: Scene) -> str | None:
    """The station the base stands at: the nearest table within `NEAR_REACH` of the arm."""
    base = mobile_base(scene)
    if base is None:
        return None
    root = arm_root_xy(base, scene.robot.base)
    best = min(((edge_distance(s, root), s.id) for s in stations(scene)), default=None)
    return best[1] if best is not None and best[0] <= NEAR_REACH else None


def station_of(scene: Scene, support: str) -> str | None:
    """The station a support belongs to: a table itself, or the table a slot lies on."""
    for s in stations(scene):
        if s.id == support or any(slot.id == support for slot in s.slots):
            return s.id
    return None
