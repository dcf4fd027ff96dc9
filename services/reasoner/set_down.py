"""A set-down's configurations and what is checked and reported of them: the
above-spot, release and back-off configurations (`PlaceConfigs`), their validity and
collisions as the motion planner sees the segments, the reuse of a cached placement
(hint), and the `ActionGeometry` a bound place returns."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from proto.messages import ActionGeometry, HeldObject
from proto.scene import MovableObject, Pose
from services.geometry.collision import CollisionWorld
from services.geometry.robot import FloatArray, as_arm_q
from services.geometry.segments import DEFAULT_CHECK_STEP as STEP
from services.geometry.segments import segment_collisions, segment_is_valid
from services.geometry.transforms import pose_to_se3, rotation_distance
from services.reasoner.context import BindContext
from services.reasoner.predicted import PredictedWorld
from services.reasoner.spots import spot_free


@dataclass(frozen=True)
class PlaceConfigs:
    pre_q: FloatArray
    q: FloatArray
    post_q: FloatArray
    placement: Pose


def place_valid(
    holding: CollisionWorld, released: CollisionWorld, obj_id: str, surface_id: str,
    configs: PlaceConfigs,
) -> bool:
    # The segments as the motion planner checks them (services.motion_planner.segments):
    # the set-down may let the held object touch its surface, the back-off ignores the
    # released object.
    released.set_object_pose(obj_id, configs.placement)
    return (
        holding.is_valid(configs.pre_q)
        and released.is_valid(configs.post_q)
        and segment_is_valid(
            lambda q: holding.is_valid(q, held_may_touch=(surface_id,)),
            configs.pre_q, configs.q, STEP,
        )
        and segment_is_valid(
            lambda q: released.is_valid(q, ignore=(obj_id,)), configs.q, configs.post_q, STEP
        )
    )


def place_hits(
    holding: CollisionWorld, released: CollisionWorld, obj_id: str, surface_id: str,
    configs: PlaceConfigs,
) -> set[str]:
    released.set_object_pose(obj_id, configs.placement)
    hits = holding.collisions(configs.pre_q)
    hits |= segment_collisions(
        lambda q: holding.collisions(q, held_may_touch=(surface_id,)),
        configs.pre_q, configs.q, STEP,
    )
    hits |= segment_collisions(
        lambda q: released.collisions(q, ignore=(obj_id,)), configs.q, configs.post_q, STEP
    )
    return hits | released.collisions(configs.post_q)


def placement_from_hint(
    ctx: BindContext, predicted: PredictedWorld, obj: MovableObject, held: HeldObject,
    holding: CollisionWorld, released: CollisionWorld, surface_id: str,
) -> ActionGeometry | None:
    """A cached placement of the same action, reused while the grasp is the same and the
    spot and the three configurations are still free."""
    opts = ctx.options
    grasp = pose_to_se3(held.grasp)
    others = predicted.others(obj.id)
    for i, hint in enumerate(ctx.hints):
        if (
            hint.action != ctx.action
            or hint.object_id != obj.id
            or hint.placement is None
            or not ctx.fits_base(hint)
        ):
            continue
        hint_grasp = pose_to_se3(hint.grasp)
        shift = float(np.linalg.norm(hint_grasp.translation - grasp.translation))
        turn = rotation_distance(hint_grasp, grasp)
        if shift > opts.hint_position_tolerance or turn > opts.hint_rotation_tolerance:
            continue
        if not spot_free(ctx, hint.placement, obj.geometry, others):
            continue
        configs = PlaceConfigs(
            pre_q=as_arm_q(hint.pre_q, ctx.robot, f"hints[{i}].pre_q"),
            q=as_arm_q(hint.q, ctx.robot, f"hints[{i}].q"),
            post_q=as_arm_q(hint.post_q, ctx.robot, f"hints[{i}].post_q"),
            placement=hint.placement,
        )
        if place_valid(holding, released, obj.id, surface_id, configs):
            return hint.model_copy(deep=True)
    return None


def place_geometry(
    ctx: BindContext, obj: MovableObject, held: HeldObject, configs: PlaceConfigs
) -> ActionGeometry:
    return ActionGeometry(
        action=ctx.action,
        object_id=obj.id,
        pre_q=[float(v) for v in configs.pre_q],
        q=[float(v) for v in configs.q],
        post_q=[float(v) for v in configs.post_q],
        grasp=held.grasp.model_copy(),
        placement=configs.placement,
        object_pose=obj.pose.model_copy(),
        base=ctx.base,
    )
