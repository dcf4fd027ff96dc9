"""The world as the reasoner predicts it along a horizon: each bound action's effects
applied to a private copy of the requested state."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from proto.messages import HeldObject, WorldState
from proto.scene import MovableObject, Pose, Scene, Surface
from services.geometry.collision import CollisionWorld
from services.geometry.robot import FloatArray, RobotModel


@dataclass(frozen=True)
class Support:
    """Where an object stands or goes: a surface, or one slot of a surface."""

    id: str
    surface: Surface
    slot_pose: Pose | None = None  # set when `id` names a slot


class PredictedWorld:
    def __init__(self, robot: RobotModel, state: WorldState, q: FloatArray) -> None:
        self.robot = robot
        self.scene: Scene = state.scene.model_copy(deep=True)
        self.q = q.copy()
        self.held: HeldObject | None = state.held
        self._objects = {o.id: o for o in self.scene.objects}
        self._supports: dict[str, Support] = {}
        for s in self.scene.surfaces:
            self._supports[s.id] = Support(s.id, s)
            for slot in s.slots:
                self._supports[slot.id] = Support(slot.id, s, slot.pose)
        # One collision world per object in the hand (None: empty), built once and synced
        # on every later ask: building one is most of a check's cost in a big scene.
        self._worlds: dict[str | None, CollisionWorld] = {}

    def object(self, object_id: str) -> MovableObject | None:
        return self._objects.get(object_id)

    def support(self, support_id: str) -> Support | None:
        return self._supports.get(support_id)

    def others(self, object_id: str) -> list[MovableObject]:
        """Every object except `object_id` and what the hand holds."""
        held = self.held.object_id if self.held is not None else None
        return [o for o in self.scene.objects if o.id not in (object_id, held)]

    def state(self, held: HeldObject | None) -> WorldState:
        return WorldState(scene=self.scene, q=[float(v) for v in self.q], held=held)

    def collision_world(self, held: HeldObject | None) -> CollisionWorld:
        """The world as predicted now, with `held` in the hand. The same object is
        handed out again for the same held object, so a caller's world is valid only
        until its next ask for that object (each binding asks afresh)."""
        key = held.object_id if held is not None else None
        world = self._worlds.get(key)
        if world is None:
            world = self._worlds[key] = CollisionWorld(self.robot, self.state(held))
        else:
            world.sync(self.scene.objects, held)
        return world

    def apply_pick(self, post_q: FloatArray, held: HeldObject, lifted_pose: Pose) -> None:
        self.held = held
        self.q = np.asarray(post_q, dtype=np.float64).copy()
        self._objects[held.object_id].pose = lifted_pose

    def apply_place(self, post_q: FloatArray, object_id: str, placement: Pose) -> None:
        self.held = None
        self.q = np.asarray(post_q, dtype=np.float64).copy()
        self._objects[object_id].pose = placement

    def snapshot(self) -> tuple[dict[str, Pose], FloatArray, HeldObject | None]:
        """What binding an action changes, to return to it when backtracking."""
        poses = {i: o.pose.model_copy() for i, o in self._objects.items()}
        return poses, self.q.copy(), self.held

    def restore(self, snap: tuple[dict[str, Pose], FloatArray, HeldObject | None]) -> None:
        poses, q, held = snap
        for i, pose in poses.items():
            self._objects[i].pose = pose.model_copy()
        self.q = q.copy()
        self.held = held
