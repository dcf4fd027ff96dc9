"""A mobile manipulator in a scene: its base pose in the plane, the tray it carries (a
surface of the scene that moves with the base), what rides in it, and which station
(table) the base stands at. Shared by the executive, the reasoner, the motion planner
and the simulator, so each answers these questions the same way
(docs/decisions/0037-mobile-manipulation.md).

Plane geometry only (a base drives on a level floor, turning about z), in plain Python:
the executive uses it and loads no robotics library."""

from __future__ import annotations

import math

from proto.scene import TRAY_ID, Pose, Scene, Surface
from services.common.robots import MobileBase, robot_facts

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


def _to_world(frame: Pose, x: float, y: float) -> tuple[float, float]:
    """A point given in the plane frame of `frame` (its position and yaw), in the world."""
    c, s = math.cos(frame.rpy[2]), math.sin(frame.rpy[2])
    return (frame.xyz[0] + x * c - y * s, frame.xyz[1] + x * s + y * c)


def _to_local(frame: Pose, x: float, y: float) -> tuple[float, float]:
    c, s = math.cos(frame.rpy[2]), math.sin(frame.rpy[2])
    dx, dy = x - frame.xyz[0], y - frame.xyz[1]
    return (dx * c + dy * s, -dx * s + dy * c)


def tray_surface(base: MobileBase, at: Pose) -> Surface:
    """The tray as a surface of the scene, for the base standing at `at`."""
    cx, cy, top = base.tray_centre
    sx, sy, thickness = base.tray_size
    x, y = _to_world(at, cx, cy)
    pose = Pose(xyz=(x, y, at.xyz[2] + top - thickness / 2.0), rpy=(0.0, 0.0, at.rpy[2]))
    return Surface(id=TRAY_ID, kind="tray", pose=pose, size=(sx, sy, thickness))


# An object stands in the tray when its centre is over the plate and no higher above it
# than this (m): the tallest object the tray is meant for, a 0.2 m cylinder, and more.
_TRAY_HEIGHT = 0.3


def tray_point(scene: Scene, pose: Pose) -> tuple[float, float, float] | None:
    """Where `pose` stands in the tray's frame (x, y in the plate, z above its top), or
    None when the scene has no tray."""
    tray = next((s for s in scene.surfaces if s.id == TRAY_ID), None)
    if tray is None:
        return None
    x, y = _to_local(tray.pose, pose.xyz[0], pose.xyz[1])
    return (x, y, pose.xyz[2] - tray.top_z())


def in_tray(scene: Scene, pose: Pose) -> bool:
    """Whether an object at `pose` stands on the tray (within its outline)."""
    at = tray_point(scene, pose)
    if at is None:
        return False
    sx, sy, _ = scene.surface(TRAY_ID).size
    x, y, above = at
    return abs(x) <= sx / 2.0 and abs(y) <= sy / 2.0 and 0.0 <= above <= _TRAY_HEIGHT


def with_tray(scene: Scene) -> Scene:
    """`scene` with its robot's tray in place (or as given, for a fixed arm)."""
    return scene if mobile_base(scene) is None else placed_base(scene, scene.robot.base)


def placed_base(scene: Scene, at: Pose) -> Scene:
    """`scene` with the base and its tray at `at`, every object where it is."""
    base = mobile_base(scene)
    if base is None:
        raise ValueError(f"robot: {scene.robot.name!r} has no mobile base")
    others = [s for s in scene.surfaces if s.id != TRAY_ID]
    robot = scene.robot.model_copy(update={"base": at})
    return scene.model_copy(update={"robot": robot, "surfaces": [*others, tray_surface(base, at)]})


def with_base(scene: Scene, at: Pose) -> Scene:
    """`scene` with the base moved to `at`, the tray and what rides in it with it."""
    old = scene.robot.base
    turn = at.rpy[2] - old.rpy[2]

    def carried(pose: Pose) -> Pose:
        # A turn about z composes with fixed-axis rpy by adding to the yaw.
        x, y = _to_world(at, *_to_local(old, pose.xyz[0], pose.xyz[1]))
        roll, pitch, yaw = pose.rpy
        z = pose.xyz[2] + at.xyz[2] - old.xyz[2]
        return Pose(xyz=(x, y, z), rpy=(roll, pitch, math.remainder(yaw + turn, 2.0 * math.pi)))

    objects = [o.model_copy(update={"pose": carried(o.pose)}) if in_tray(scene, o.pose) else o
               for o in scene.objects]
    return placed_base(scene.model_copy(update={"objects": objects}), at)


def base_offset(a: Pose, b: Pose) -> tuple[float, float]:
    """How far apart two base poses are: metres in the plane, radians of yaw."""
    return math.dist(a.xyz[:2], b.xyz[:2]), abs(math.remainder(b.rpy[2] - a.rpy[2], 2.0 * math.pi))


def base_shift(a: Pose | None, b: Pose | None, reach: float = 1.0) -> float:
    """How far (m, at most) a point `reach` out from the base moves when the base goes
    from `a` to `b`: what a binding made for one base pose is off by at the other. Zero
    when either is None (a fixed arm, whose bindings name no base)."""
    if a is None or b is None:
        return 0.0
    distance, turn = base_offset(a, b)
    return distance + reach * turn


def arm_root_xy(base: MobileBase, at: Pose) -> tuple[float, float]:
    return _to_world(at, base.arm_mount[0], base.arm_mount[1])


def edge_distance(surface: Surface, xy: tuple[float, float]) -> float:
    """The horizontal distance from `xy` to the surface's top rectangle (0 inside)."""
    x, y = _to_local(surface.pose, *xy)
    dx = max(0.0, abs(x) - surface.size[0] / 2.0)
    dy = max(0.0, abs(y) - surface.size[1] / 2.0)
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
