"""The symbolic state of a mobile manipulator's world (the Sort Clutter domain): which
tables are stations, which slot lies on which, where the base stands, what rides in the
tray, and the drives' estimated times (docs/decisions/0037-mobile-manipulation.md)."""

from __future__ import annotations

import math

from proto.messages import Fact, Travel, WorldState
from proto.scene import TRAY_ID, Scene
from services.common.robots import MobileBase
from services.geometry.mobile import (
    arm_root_xy,
    edge_distance,
    in_tray,
    mobile_base,
    station_at,
    stations,
)

# How far a re-dock is priced as driving (m): along a table's side, about its half.
REDOCK_M = 0.5


def typing_facts(scene: Scene) -> list[Fact]:
    out = [Fact(name="station", args=[s.id]) for s in stations(scene)]
    out.append(Fact(name="tray", args=[TRAY_ID]))
    out += [Fact(name="within", args=[slot.id, s.id]) for s in stations(scene) for slot in s.slots]
    return out


def base_facts(world: WorldState) -> list[Fact]:
    """near(t) for the station the base stands at, loaded(o) for what is in the tray."""
    scene = world.scene
    held = world.held.object_id if world.held else None
    out = [Fact(name="loaded", args=[o.id]) for o in scene.objects
           if o.id != held and in_tray(scene, o.pose)]
    here = station_at(scene)
    if here is not None:
        out.append(Fact(name="near", args=[here]))
    return out


def _drive_s(base: MobileBase, metres: float) -> float:
    # Straight at full speed, a half turn, and the speed ramps: a rough price, the same
    # for every pair, so the planner compares drives with arm work fairly.
    ramps = base.max_speed / base.max_acceleration
    return metres / base.max_speed + math.pi / base.max_yaw_rate + ramps


def travel_estimates(scene: Scene) -> list[Travel]:
    base = mobile_base(scene)
    if base is None:
        return []
    tables = stations(scene)
    here = arm_root_xy(base, scene.robot.base)
    out = [Travel(target=t.id, seconds=_drive_s(base, edge_distance(t, here))) for t in tables]
    for a in tables:
        for b in tables:
            # From a station to itself: a re-dock, a short drive along the table.
            metres = math.dist(a.pose.xyz[:2], b.pose.xyz[:2]) if a.id != b.id else REDOCK_M
            out.append(Travel(source=a.id, target=b.id, seconds=_drive_s(base, metres)))
    return out


def tray_capacity(scene: Scene) -> int:
    base = mobile_base(scene)
    return 0 if base is None else base.tray_capacity
