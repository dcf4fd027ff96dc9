"""An action's request, checked and parsed, and its three segments and their validity.

`ActionSegments` holds what every part of the planner shares: the request's start and
ends as arm vectors, the work counters a `MotionStats` reports, the approach, engage and
retreat as `Segment`s (what each may touch, the carried object kept upright, room
around a carry), and the validity checks, counted. The planner (core.py) is built on it
with the tool's straight line (tool_line.py), the approach search (search.py) and the
failure diagnosis (diagnosis.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from proto.messages import (
    PICK_ACTIONS,
    PLACE_ACTIONS,
    ActionGeometry,
    HeldObject,
    MotionRequest,
    WorldState,
)
from proto.scene import Box, MovableObject, Pose, Scene
from services.geometry.collision import CollisionWorld
from services.geometry.ik import InverseKinematics
from services.geometry.robot import RobotModel, load_robot
from services.geometry.transforms import pose_to_se3
from services.motion_planner import clearance as room
from services.motion_planner.options import DEFAULT_OPTIONS, MotionPlannerOptions
from services.motion_planner.smoothing import Validity, Vector


@dataclass(frozen=True)
class Segment:
    """One segment's validity: its collision world and what it may touch."""

    world: CollisionWorld
    ignore: frozenset[str] = frozenset()
    held_may_touch: frozenset[str] = frozenset()
    # The held object's axis in the tool frame, when the segment must keep it upright
    # (within `max_tilt`, rad: MotionPlannerOptions.max_carry_tilt, or more for an
    # object picked lying).
    carried_axis: Vector | None = None
    max_tilt: float = DEFAULT_OPTIONS.max_carry_tilt
    # A start that already touches objects (one that settled against the hand after a
    # place, or the hand left within the safety margin of one): within `escape_radius`
    # (rad, per joint) of it, those contacts are allowed, so the arm can move away
    # instead of being stuck. A start in a surface or in itself is still a failure.
    escape_from: Vector | None = None
    escape_ignore: frozenset[str] = frozenset()
    escape_radius: float = DEFAULT_OPTIONS.escape_radius
    # A carry's first search also keeps room around what it carries (clearance.py).
    clearance: room.CarryClearance | None = None

    def is_valid(self, q: Vector) -> bool:
        ignore = self.ignore
        if self.escape_from is not None and float(np.max(np.abs(q - self.escape_from))) <= (
            self.escape_radius
        ):
            ignore = ignore | self.escape_ignore
        if not self.world.is_valid(q, ignore, self.held_may_touch):
            return False
        if self.carried_axis is not None and not self._upright(q):
            return False
        return self.clearance is None or self.clearance.is_clear(q)

    def _upright(self, q: Vector) -> bool:
        return self.tilt(q) <= self.max_tilt

    def tilt(self, q: Vector) -> float:
        """How far (rad) the carried object's axis is from vertical at `q`."""
        assert self.carried_axis is not None
        axis_z = float(self.world.tool_pose(q).rotation[2] @ self.carried_axis)
        return math.acos(max(-1.0, min(1.0, axis_z)))

    def collisions(self, q: Vector) -> set[str]:
        return self.world.collisions(q, self.ignore, self.held_may_touch)


class ActionSegments:
    """The parsed request, its segments and the counted validity checks (see the
    module docstring); the planner's parts extend it."""

    def __init__(self, request: MotionRequest, options: MotionPlannerOptions) -> None:
        self.request = request
        self.options = options
        state, g = request.state, request.geometry
        self.scene = state.scene
        self.robot = load_robot(self.scene.robot.name)
        self.kind = _action_kind(g.action.name)
        self.object_ids = {o.id for o in self.scene.objects}
        if g.object_id not in self.object_ids:
            raise ValueError(f"geometry.object_id: unknown object {g.object_id!r}")
        self.start = _arm_q("state.q", state.q, self.robot, options.start_limit_tolerance)
        self.pre = _arm_q("geometry.pre_q", g.pre_q, self.robot, options.limit_tolerance)
        self.q = _arm_q("geometry.q", g.q, self.robot, options.limit_tolerance)
        self.post = _arm_q("geometry.post_q", g.post_q, self.robot, options.limit_tolerance)
        if self.kind == "pick" and state.held is not None:
            raise ValueError(
                f"state.held: cannot {g.action.name} {g.object_id!r} while holding "
                f"{state.held.object_id!r}"
            )
        if self.kind == "place" and g.placement is None:
            raise ValueError(f"geometry.placement: required for {g.action.name}")
        self.checks = 0
        self.attempts = 0
        self.approach_waypoints = 0
        self.rrt_s = 0.0
        self._ik_solver: InverseKinematics | None = None

    def _segments(self) -> tuple[Segment, Segment, Segment]:
        state, g, opts = self.request.state, self.request.geometry, self.options
        approach_world = CollisionWorld(self.robot, state)
        approach = self._segment(approach_world, carried_axis=self._carried_axis())
        if approach.carried_axis is not None:
            started = approach.tilt(self.start) + opts.carry_tilt_slack
            approach = replace(approach, max_tilt=max(opts.max_carry_tilt, started))
        if self.kind == "pick":
            engage = self._segment(approach_world, ignore=frozenset({g.object_id}))
            lifted = state.model_copy(
                update={"held": HeldObject(object_id=g.object_id, grasp=g.grasp)}
            )
            support = _support_of(
                self.scene, g, self.scene.object(g.object_id).pose, opts.support_tolerance
            )
            retreat = self._segment(CollisionWorld(self.robot, lifted), held_may_touch=support)
        else:
            engage = self._segment(
                approach_world, held_may_touch=frozenset({self._destination()})
            )
            assert g.placement is not None
            objects = [
                o.model_copy(update={"pose": g.placement}) if o.id == g.object_id else o
                for o in self.scene.objects
            ]
            released = WorldState(
                scene=self.scene.model_copy(update={"objects": objects}), q=state.q, held=None
            )
            retreat = self._segment(
                CollisionWorld(self.robot, released), ignore=frozenset({g.object_id})
            )
        return approach, engage, retreat

    def _segment(
        self,
        world: CollisionWorld,
        *,
        ignore: frozenset[str] = frozenset(),
        held_may_touch: frozenset[str] = frozenset(),
        carried_axis: Vector | None = None,
    ) -> Segment:
        """A segment with this call's options' tilt limit and escape radius."""
        return Segment(
            world,
            ignore=ignore,
            held_may_touch=held_may_touch,
            carried_axis=carried_axis,
            max_tilt=self.options.max_carry_tilt,
            escape_radius=self.options.escape_radius,
        )

    def _carried_axis(self) -> Vector | None:
        """The held object's up axis in the tool frame (its z, as it stood), if any."""
        held = self.request.state.held
        if held is None:
            return None
        return np.asarray(pose_to_se3(held.grasp).rotation[:, 2], dtype=np.float64)

    def _destination(self) -> str:
        """The surface a place puts its object on (the failure's target)."""
        g = self.request.geometry
        assert g.placement is not None
        found = sorted(_support_of(self.scene, g, g.placement, self.options.support_tolerance))
        if found:
            return found[0]
        others = [a for a in g.action.args if a != g.object_id]
        return others[-1] if others else g.object_id

    def _valid(self, seg: Segment, q: Vector) -> bool:
        self.checks += 1
        return seg.is_valid(q)

    def _counted(self, seg: Segment) -> Validity:
        def check(q: Vector) -> bool:
            self.checks += 1
            return seg.is_valid(q)

        return check


# ---------------------------------------------------------------- helpers


def _action_kind(name: str) -> Literal["pick", "place"]:
    if name in PICK_ACTIONS:
        return "pick"
    if name in PLACE_ACTIONS:
        return "place"
    known = sorted(PICK_ACTIONS | PLACE_ACTIONS)
    raise ValueError(f"geometry.action.name: {name!r} is not one of {known}")


def _arm_q(field: str, q: list[float], robot: RobotModel, tolerance: float) -> Vector:
    """`q` as an arm vector clamped into the limits, if it is within `tolerance` of them."""
    arr = np.asarray(q, dtype=np.float64)
    if arr.shape != (robot.nq,):
        raise ValueError(f"{field}: expected {robot.nq} arm joint values, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: values must be finite")
    outside = (arr < robot.lower - tolerance) | (arr > robot.upper + tolerance)
    if np.any(outside):
        j = int(np.argmax(outside))
        raise ValueError(
            f"{field}: joint {j} = {arr[j]:g} is outside [{robot.lower[j]:g}, {robot.upper[j]:g}]"
        )
    return np.clip(arr, robot.lower, robot.upper)


def _support_of(
    scene: Scene, g: ActionGeometry, pose: Pose, tolerance: float
) -> frozenset[str]:
    """The surface the moved object stands on at `pose`: the one the action names (a
    surface, or a slot's surface), else the one whose top is within `tolerance` (m) of
    the object's bottom."""
    slot_owner = {slot.id: s.id for s in scene.surfaces for slot in s.slots}
    surfaces = {s.id for s in scene.surfaces}
    named = {
        a if a in surfaces else slot_owner[a]
        for a in g.action.args
        if a in surfaces or a in slot_owner
    }
    if named:
        return frozenset(named)
    obj = scene.object(g.object_id)
    bottom = pose.xyz[2] - _half_height(obj)
    best: tuple[float, str] | None = None
    for s in scene.surfaces:
        local = pose_to_se3(s.pose).actInv(np.array(pose.xyz, dtype=np.float64))
        inside = abs(local[0]) <= s.size[0] / 2 and abs(local[1]) <= s.size[1] / 2
        gap = abs(bottom - s.top_z())
        if inside and gap <= tolerance and (best is None or gap < best[0]):
            best = (gap, s.id)
    return frozenset({best[1]}) if best else frozenset()


def _half_height(obj: MovableObject) -> float:
    if isinstance(obj.geometry, Box):
        return obj.geometry.size[2] / 2.0
    return obj.geometry.height / 2.0
