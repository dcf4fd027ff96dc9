"""Collision checking of the robot (and what it holds) against a scene, with coal.

The scene's surfaces and objects become coal boxes and cylinders attached to the
world; the robot keeps its real link meshes. The safety margin is built into the
obstacle shapes (each is grown by the margin) rather than set as coal's
`security_margin`, so pinocchio's AABB-tree broad phase, which does not see the
request margins, stays exact: it culls far pairs in C++ and only near pairs reach
the narrow phase. Self-collision pairs use the robot's real geometry, no margin.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from proto.messages import HeldObject, WorldState
from proto.scene import MovableObject, Pose
from services.geometry.collision_model import SELF as SELF
from services.geometry.collision_model import build_geometry
from services.geometry.robot import FloatArray, RobotModel
from services.geometry.shapes import HandPart, bounding_sphere, holding_width
from services.geometry.transforms import pose_to_se3

SAFETY_MARGIN = 0.005


def _frozen(ids: Collection[str]) -> frozenset[str]:
    return ids if isinstance(ids, frozenset) else frozenset(ids)


class CollisionWorld:
    """The robot (with its held object, if any) against the scene's surfaces and objects.

    Not thread-safe: make one per request/thread (it owns its pinocchio Data/GeometryData).
    """

    def __init__(
        self,
        robot: RobotModel,
        state: WorldState,
        finger: float | None = None,
        margin: float = SAFETY_MARGIN,
    ) -> None:
        if margin < 0:
            raise ValueError(f"margin: must be >= 0, got {margin}")
        scene = state.scene
        self._robot = robot
        self._margin = margin
        self._finger_override = finger
        self._base = pose_to_se3(scene.robot.base)
        self._base_inv = self._base.inverse()
        self._surfaces = {s.id: s for s in scene.surfaces}
        self._objects: dict[str, MovableObject] = {o.id: o for o in scene.objects}
        self._poses: dict[str, Pose] = {o.id: o.pose for o in scene.objects}
        self._data = robot.model.createData()
        self._arm_index = np.array(robot.arm_idx_q, dtype=np.intp)
        self._arm_shape = (robot.nq,)
        self._lower = robot.lower - 1e-6
        self._upper = robot.upper + 1e-6
        self._template = np.zeros(robot.model.nq)
        self._template_finger: float | None = None
        self._held: HeldObject | None = None
        self._check_held(state.held, "state.held")
        self._held = state.held
        # The hand's shapes for `tool_collisions`, made when first asked for.
        self._hand: list[HandPart] = []
        self._hand_held_part = -1
        self._hand_key: float | None = None
        self._build()

    # ------------------------------------------------------------------ public

    @property
    def robot(self) -> RobotModel:
        return self._robot

    @property
    def margin(self) -> float:
        return self._margin

    @property
    def held(self) -> HeldObject | None:
        return self._held

    @property
    def finger(self) -> float:
        return self._finger

    @property
    def obstacle_ids(self) -> tuple[str, ...]:
        return tuple(self._obstacle_geom)

    def object_pose(self, object_id: str) -> Pose:
        try:
            return self._poses[object_id]
        except KeyError:
            raise ValueError(f"object_id: unknown object {object_id!r}") from None

    def collisions(
        self,
        q: npt.ArrayLike,
        ignore: Collection[str] = (),
        held_may_touch: Collection[str] = (),
    ) -> set[str]:
        """Ids of scene objects / surfaces touched by any robot link or by the held object.

        "self" if the robot collides with itself (or with what it holds). Objects in
        `ignore` are skipped; ids in `held_may_touch` are skipped for the held object
        only (it may rest on the surface it is placed on while the hand may not).
        """
        fq = self._full_q(q)
        self._set_filters(ignore, held_may_touch)
        self._collector.init()
        pin.computeCollisions(self._robot.model, self._data, self._broadphase, self._collector, fq)
        hits: set[str] = set()
        active = self._gdata.activeCollisionPairs
        for k in self._collector.pair_indexes:
            label = self._pair_label[k]
            if label in hits or not active[k]:
                continue
            if pin.computeCollision(self._gmodel, self._gdata, k):
                hits.add(label)
        return hits

    def is_valid(
        self,
        q: npt.ArrayLike,
        ignore: Collection[str] = (),
        held_may_touch: Collection[str] = (),
    ) -> bool:
        """Within the joint limits and `collisions(q, ignore, held_may_touch)` is empty."""
        fq = self._full_q(q)
        arm = fq[self._arm_index]
        if (arm < self._lower).any() or (arm > self._upper).any():
            return False
        self._set_filters(ignore, held_may_touch)
        return not pin.computeCollisions(
            self._robot.model, self._data, self._broadphase, fq, True
        )

    def tool_collisions(
        self,
        tool: pin.SE3,
        ignore: Collection[str] = (),
        held_may_touch: Collection[str] = (),
    ) -> set[str]:
        """Ids of scene objects / surfaces touched by the hand (every link rigid with the
        tool frame, and the fingers) or the held object, with the tool frame at `tool`
        (world): what `collisions(q)` reports for those links at any q that puts the tool
        there, so it answers without an IK solution. The rest of the arm is not checked.
        """
        parts = self._hand_parts()
        local = self._base_inv * tool
        ignored, touch = _frozen(ignore), _frozen(held_may_touch)
        held_ignored = self._held is not None and self._held.object_id in ignored
        objects = self._gmodel.geometryObjects
        ids, gids, centres = self._obstacle_ids, self._obstacle_gids, self._obstacle_centres
        # Bounding spheres first: only the pairs whose spheres meet reach coal.
        placed = [local * rel for _, rel, _, _ in parts]
        part_centres = np.array([p.act(c) for p, (_, _, c, _) in zip(placed, parts, strict=True)])
        part_radii = np.array([r for _, _, _, r in parts])
        gap = np.linalg.norm(part_centres[:, None, :] - centres[None, :, :], axis=2)
        near = gap <= part_radii[:, None] + self._obstacle_radii[None, :]
        hits: set[str] = set()
        request, result = coal.CollisionRequest(), coal.CollisionResult()
        for k in np.flatnonzero(near.any(axis=0)):
            oid = ids[k]
            if oid in ignored:
                continue
            obstacle = objects[gids[k]]
            o_tf = coal.Transform3s(obstacle.placement.rotation, obstacle.placement.translation)
            for i in np.flatnonzero(near[:, k]):
                geometry, _, _, _ = parts[i]
                if i == self._hand_held_part and (held_ignored or oid in touch):
                    continue
                result.clear()
                if coal.collide(
                    geometry, coal.Transform3s(placed[i].rotation, placed[i].translation),
                    self._slack_shape[gids[k]], o_tf, request, result,
                ):
                    hits.add(oid)
                    break
        return hits

    def _hand_parts(self) -> list[HandPart]:
        """The hand's (and held object's) shapes: each with its placement in the tool
        frame and a bounding sphere (centre in its own frame, radius), for the current
        finger opening; made when first asked for."""
        key = self._finger
        if self._hand_key == key:
            return self._hand
        robot = self._robot
        fq = self._full_q(robot.home)
        pin.forwardKinematics(robot.model, self._data, fq)
        pin.updateFramePlacement(robot.model, self._data, robot.tool_frame_id)
        tool_inv = self._data.oMf[robot.tool_frame_id].inverse()
        parts: list[HandPart] = []
        self._hand_held_part = -1
        obstacles = set(self._obstacle_geom.values())
        for gid, go in enumerate(self._gmodel.geometryObjects):
            if gid in obstacles or int(go.parentJoint) not in self._hand_joints:
                continue
            rel = tool_inv * self._data.oMi[int(go.parentJoint)] * go.placement
            if gid == self._held_geom:
                self._hand_held_part = len(parts)
            parts.append((go.geometry, rel, *bounding_sphere(go.geometry)))
        self._hand, self._hand_key = parts, key
        return parts

    def tool_pose(self, q: npt.ArrayLike) -> pin.SE3:
        """The tool frame in the world frame."""
        fq = self._full_q(q)
        pin.forwardKinematics(self._robot.model, self._data, fq)
        pin.updateFramePlacement(self._robot.model, self._data, self._robot.tool_frame_id)
        return self._base * self._data.oMf[self._robot.tool_frame_id]

    def set_object_pose(self, object_id: str, pose: Pose) -> None:
        if object_id not in self._objects:
            raise ValueError(f"object_id: unknown object {object_id!r}")
        self._poses[object_id] = pose
        gid = self._obstacle_geom.get(object_id)
        if gid is not None:  # a held object has no obstacle entry; its pose is the grasp's
            placement = self._base_inv * pose_to_se3(pose)
            self._gmodel.geometryObjects[gid].placement = placement
            self._obstacle_centres[self._obstacle_index[object_id]] = placement.translation

    def sync(self, objects: Iterable[MovableObject], held: HeldObject | None) -> None:
        """Bring the world to `objects`' poses and `held`, moving only what differs: a
        world kept and synced answers as a new one built from that state would, at a
        fraction of the cost (docs/decisions/0028-collision-worlds-kept.md)."""
        for o in objects:
            if self._poses.get(o.id) != o.pose:
                self.set_object_pose(o.id, o.pose)
        if held != self._held:
            self.set_held(held)

    def set_held(self, held: HeldObject | None) -> None:
        """Attach `held` to the tool (or release): a released object stays an obstacle at
        its last pose given to `set_object_pose` (or the scene's)."""
        self._check_held(held, "held")
        same_object = (
            held is not None and self._held is not None and held.object_id == self._held.object_id
        )
        self._held = held
        if same_object and held is not None:
            grasp = pose_to_se3(held.grasp)
            self._gmodel.geometryObjects[self._held_geom].placement = self._tool_mount * grasp
            self._finger = self._finger_for(held)
            self._hand_key = None  # the held object's place in the hand changed
        else:
            self._build()

    # ----------------------------------------------------------------- private

    def _check_held(self, held: HeldObject | None, field: str) -> None:
        if held is not None and held.object_id not in self._objects:
            raise ValueError(f"{field}.object_id: unknown object {held.object_id!r}")

    def _finger_for(self, held: HeldObject | None) -> float:
        if self._finger_override is not None:
            return self._finger_override
        if held is None:
            return self._robot.facts.finger_open
        shape = self._objects[held.object_id].geometry
        return holding_width(shape, pose_to_se3(held.grasp))

    def _full_q(self, q: npt.ArrayLike) -> FloatArray:
        # Called for every state a planner checks: a copy of a template with the fingers
        # set is a fraction of building the configuration afresh.
        arm = np.asarray(q, dtype=np.float64)
        if arm.shape != self._arm_shape:
            raise ValueError(
                f"q: expected {self._robot.nq} arm joint values, got shape {arm.shape}"
            )
        if self._template_finger != self._finger:
            self._template = self._robot.full_q(self._robot.home, self._finger)
            self._template_finger = self._finger
        fq = self._template.copy()
        fq[self._arm_index] = arm
        return fq

    def _build(self) -> None:
        robot = self._robot
        b = build_geometry(
            robot, self._surfaces, self._objects, self._poses, self._held, self._margin,
            self._base_inv,
        )
        gm, labels = b.model, b.labels
        self._tool_mount, self._hand_joints = b.tool_mount, b.hand_joints
        self._held_geom, self._obstacle_geom, self._slack_shape = (
            b.held_geom, b.obstacle_geom, b.slack_shape,
        )
        self._gmodel = gm
        self._gdata = gm.createData()
        self._obstacle_ids = list(self._obstacle_geom)
        # Kept beside the model for the hand check's sphere test (tool_collisions), which
        # runs for every yaw of every spot: read back from the model on each call, these
        # cost about a sixth of it (measured on a 42-action check of Clutter 40).
        self._obstacle_index = {oid: k for k, oid in enumerate(self._obstacle_ids)}
        self._obstacle_gids = [self._obstacle_geom[oid] for oid in self._obstacle_ids]
        self._obstacle_centres = np.array(
            [gm.geometryObjects[g].placement.translation for g in self._obstacle_gids]
        ).reshape(-1, 3)
        spheres = [bounding_sphere(gm.geometryObjects[g].geometry) for g in self._obstacle_gids]
        self._obstacle_radii = np.array([float(np.linalg.norm(c)) + r for c, r in spheres])
        self._hand_key = None  # the hand's shapes are made again for this model
        self._pair_label: list[str] = labels
        self._pair_is_held = [
            self._held_geom >= 0 and self._held_geom in (p.first, p.second)
            for p in gm.collisionPairs
        ]
        self._held_pair_ids = [k for k, h in enumerate(self._pair_is_held) if h]
        self._pairs_of: dict[str, list[int]] = {}
        for k, label in enumerate(labels):
            self._pairs_of.setdefault(label, []).append(k)
        self._broadphase = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(
            robot.model, self._gmodel, self._gdata
        )
        self._collector = pin.CollisionCallBackCollect(self._gmodel, self._gdata)
        self._filters: tuple[frozenset[str], frozenset[str]] = (frozenset(), frozenset())
        self._finger = self._finger_for(self._held)

    def _set_filters(self, ignore: Collection[str], held_may_touch: Collection[str]) -> None:
        wanted = (_frozen(ignore), _frozen(held_may_touch))
        if wanted == self._filters:
            return
        (old_ignore, old_touch), (new_ignore, new_touch) = self._filters, wanted
        held_id = self._held.object_id if self._held is not None else None
        affected: set[int] = set()
        for label in old_ignore | new_ignore | old_touch | new_touch:
            affected.update(self._pairs_of.get(label, ()))
        if held_id is not None and (held_id in old_ignore or held_id in new_ignore):
            affected.update(self._held_pair_ids)
        gd = self._gdata
        for k in affected:
            label = self._pair_label[k]
            on = label not in new_ignore
            if on and self._pair_is_held[k]:
                on = held_id not in new_ignore and label not in new_touch
            if on:
                gd.activateCollisionPair(k)
            else:
                gd.deactivateCollisionPair(k)
        self._filters = wanted

