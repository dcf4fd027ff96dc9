"""Binding pick(obj, support) to a side grasp: grasp, approach and lift configurations."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from proto.messages import ActionGeometry, Failure, HeldObject
from proto.scene import Cylinder, MovableObject
from services.geometry import grasps
from services.geometry.collision import CollisionWorld
from services.geometry.lift import clear_tool_z, highest_top, vertical_leg
from services.geometry.poses import axis_tilt
from services.geometry.robot import FloatArray, as_arm_q
from services.geometry.segments import (
    DEFAULT_CHECK_STEP as STEP,
)
from services.geometry.segments import (
    path_is_valid,
    segment_collisions,
    segment_is_valid,
)
from services.geometry.transforms import (
    pose_to_se3,
    position_distance,
    se3_to_pose,
)
from services.reasoner.blockage import Blockage, better, blockage
from services.reasoner.context import BindContext, Quickest
from services.reasoner.predicted import PredictedWorld


@dataclass(frozen=True)
class PickConfigs:
    pre_q: FloatArray
    q: FloatArray
    post_q: FloatArray
    grasp: pin.SE3  # object in the tool frame


def _pick_blockage(
    free: CollisionWorld,
    holding: CollisionWorld,
    obj_id: str,
    support: tuple[str, ...],
    configs: PickConfigs,
) -> set[str]:
    """Everything the approach pose, the engage and the lift touch (the target is
    ignored where the fingers surround it)."""
    hits = free.collisions(configs.pre_q)
    hits |= segment_collisions(
        lambda q: free.collisions(q, ignore=(obj_id,)), configs.pre_q, configs.q, STEP
    )
    hits |= segment_collisions(
        lambda q: holding.collisions(q, held_may_touch=support), configs.q, configs.post_q, STEP
    )
    return hits | holding.collisions(configs.post_q)


def _pick_valid(
    free: CollisionWorld,
    holding: CollisionWorld,
    obj_id: str,
    support: tuple[str, ...],
    configs: PickConfigs,
) -> bool:
    # The segments as the motion planner checks them (services.motion_planner.segments):
    # engage ignores the target, the lift may let the object touch its support. Pre
    # and post end the free segments around them, so they are checked strictly.
    return (
        free.is_valid(configs.pre_q)
        and holding.is_valid(configs.post_q)
        and segment_is_valid(
            lambda q: free.is_valid(q, ignore=(obj_id,)), configs.pre_q, configs.q, STEP
        )
        and segment_is_valid(
            lambda q: holding.is_valid(q, held_may_touch=support), configs.q, configs.post_q, STEP
        )
    )


def _liftable(
    ctx: BindContext, predicted: PredictedWorld, holding: CollisionWorld, obj: MovableObject,
    configs: PickConfigs,
) -> bool:
    """From the lift, the object can go straight on up until it clears every other
    object: IK all the way, and free of collisions."""
    top = highest_top(predicted.scene.objects, obj.id)
    tool = ctx.ik.tool_pose(configs.post_q)
    leg = vertical_leg(ctx.ik, configs.post_q, clear_tool_z(top, tool, (obj, configs.grasp)))
    return leg is not None and path_is_valid(holding.is_valid, leg, STEP)


def _holding(
    world: CollisionWorld | None, predicted: PredictedWorld, held: HeldObject
) -> CollisionWorld:
    """A world with `held` in the hand, reusing `world` (re-attaching is cheap, building
    is not)."""
    if world is None:
        return predicted.collision_world(held)
    world.set_held(held)
    return world


def _protected(ctx: BindContext, predicted: PredictedWorld) -> tuple[str, ...]:
    """Objects not to be named as obstructors while another choice exists: the goal's
    object, and those the caller asks for (e.g. caught in a cycle of obstructions)."""
    holding = predicted.scene.goal.holding
    return ctx.protected + ((holding,) if holding is not None else ())


def _support_ids(ctx: BindContext, predicted: PredictedWorld) -> tuple[str, ...]:
    """The surface a picked object is lifted from (a slot's surface for a slot)."""
    if len(ctx.action.args) < 2:
        return ()
    support = predicted.support(ctx.action.args[1])
    return (support.surface.id,) if support is not None else ()


def _geometry(ctx: BindContext, obj: MovableObject, configs: PickConfigs) -> ActionGeometry:
    return ActionGeometry(
        action=ctx.action,
        object_id=obj.id,
        pre_q=[float(v) for v in configs.pre_q],
        q=[float(v) for v in configs.q],
        post_q=[float(v) for v in configs.post_q],
        grasp=se3_to_pose(configs.grasp),
        placement=None,
        object_pose=obj.pose.model_copy(),
        base=ctx.base,
    )


def _from_hint(
    ctx: BindContext, predicted: PredictedWorld, obj: MovableObject, free: CollisionWorld
) -> ActionGeometry | None:
    """The paper's IK cache: an earlier binding of the same action, if still good."""
    opts = ctx.options
    for i, hint in enumerate(ctx.hints):
        if hint.action != ctx.action or hint.object_id != obj.id or not ctx.fits_base(hint):
            continue
        if position_distance(hint.object_pose, obj.pose) > opts.hint_position_tolerance:
            continue
        if axis_tilt(hint.object_pose, obj.pose) > opts.hint_rotation_tolerance:
            continue
        configs = PickConfigs(
            pre_q=as_arm_q(hint.pre_q, ctx.robot, f"hints[{i}].pre_q"),
            q=as_arm_q(hint.q, ctx.robot, f"hints[{i}].q"),
            post_q=as_arm_q(hint.post_q, ctx.robot, f"hints[{i}].post_q"),
            grasp=pose_to_se3(hint.grasp),
        )
        holding = predicted.collision_world(HeldObject(object_id=obj.id, grasp=hint.grasp))
        if _pick_valid(free, holding, obj.id, _support_ids(ctx, predicted), configs):
            return hint.model_copy(deep=True)
    return None


def bind_pick(
    ctx: BindContext, predicted: PredictedWorld, obj_id: str
) -> tuple[ActionGeometry | Failure, PickConfigs | None]:
    """The first side grasp (in sampling order) whose grasp, approach and lift are all
    collision-free, or a quicker one to reach among the next few when it is slow;
    else a failure naming what blocks the least blocked one."""
    obj = predicted.object(obj_id)
    if obj is None:  # checked by the caller; kept for the type checker
        raise ValueError(f"actions[{ctx.index}].args[0]: unknown object {obj_id!r}")
    if predicted.held is not None:
        what = "it" if predicted.held.object_id == obj_id else predicted.held.object_id
        return ctx.fail("not_held", obj_id, message=f"the hand already holds {what}"), None
    shape = obj.geometry
    if not isinstance(shape, Cylinder):
        return ctx.fail("unreachable", obj_id, message="only cylinders have side grasps"), None
    if shape.radius > ctx.robot.finger_upper:
        return ctx.fail("unreachable", obj_id, message="wider than the gripper opens"), None

    free = predicted.collision_world(None)
    support = _support_ids(ctx, predicted)
    hinted = _from_hint(ctx, predicted, obj, free)
    quickest: Quickest[PickConfigs] = Quickest(ctx, predicted.q)
    if hinted is not None:
        cached = PickConfigs(
            pre_q=np.asarray(hinted.pre_q), q=np.asarray(hinted.q),
            post_q=np.asarray(hinted.post_q), grasp=pose_to_se3(hinted.grasp),
        )
        if quickest.keeps_hint(cached):
            return hinted, cached

    object_frame = pose_to_se3(obj.pose)
    standoffs = grasps.standoffs_for(object_frame.rotation)
    object_ids = {o.id for o in predicted.scene.objects}
    yaws = grasps.side_grasp_yaws(grasps.random_yaw_start(ctx.rng), ctx.max_grasps)
    holding: CollisionWorld | None = None
    best: Blockage | None = None
    stuck: PickConfigs | None = None
    solved = 0
    opts = ctx.options

    def grasp_free(q: FloatArray) -> bool:
        return free.is_valid(q, ignore=(obj_id,))

    heights: tuple[float, ...] = (grasps.GRASP_HEIGHT_FRACTION, *grasps.FALLBACK_HEIGHT_FRACTIONS)
    if ctx.highest_grasps_first:
        heights = tuple(sorted(heights, reverse=True))
    level = [
        (h, s, p, yaw)
        for h in heights
        for s in standoffs
        for p in opts.grasp_pitches
        for yaw in yaws
    ]
    # Grasps from above, when asked for, come after every level grasp (ReasonerOptions);
    # a lying cylinder has its own grasps from above among its side grasps.
    upright = standoffs == (0.0,)
    above = [(h, 0.0, p, yaw) for p, h in ctx.grasps_from_above for yaw in yaws] if upright else []

    def least_turn_first(
        rest: list[tuple[float, float, float, float]],
    ) -> list[tuple[float, float, float, float]]:
        # Looking for a quicker grasp than the one in hand: the hand turning least from
        # where it points now first.
        tool_z = ctx.ik.tool_pose(predicted.q).rotation[:2, 2]
        heading = tool_z / max(float(np.linalg.norm(tool_z)), 1e-9)

        def turn(c: tuple[float, float, float, float]) -> float:
            approach = object_frame.rotation @ np.array([-np.cos(c[3]), -np.sin(c[3]), 0.0])
            return -float(approach[:2] @ heading)

        return sorted(rest, key=turn)

    def sweep() -> Iterator[tuple[float, float, float, float]]:
        for i, candidate in enumerate(level):
            if quickest.best is not None:
                yield from least_turn_first(level[i:])
                return
            yield candidate
        yield from above
        if solved == 0 and upright:
            # At the edge of the reach only a few degrees of yaw have an IK solution, and
            # then only high up; the 40 samples can miss them all, and then the yaws
            # between them are tried at the highest grasp
            # (docs/decisions/0016-grasp-set-reach-and-grasps-from-above.md).
            for yaw in grasps.yaws_between(yaws, opts.yaws_between):
                yield (max(heights), 0.0, 0.0, float(yaw))

    for order, (height, standoff, pitch, yaw) in enumerate(sweep()):
        # The next height is tried only while no grasp at the one before had any IK
        # solution (higher after lower, or lower after higher when the highest come first).
        if order < len(level) and height != heights[0] and solved > 0:
            continue
        if quickest.best is not None and order >= len(level):
            break
        ik_options = quickest.ik_options()
        if ik_options is None:
            break
        tool_in_object = grasps.tool_in_object(shape, yaw, height, standoff, pitch)
        tool = object_frame * tool_in_object
        # Restarts also hunt for a collision-free arm posture (the arm is redundant);
        # a colliding solution is kept to say what is in the way.
        q, rejected = ctx.ik.solve_filtered(tool, predicted.q, ctx.rng, grasp_free, ik_options)
        at = q if q is not None else rejected
        if at is None:
            continue
        pre_q = ctx.ik.solve(grasps.backed_off(tool), at, ctx.rng, opts.local_ik)
        post_q = ctx.ik.solve(grasps.lifted(tool), at, ctx.rng, opts.local_ik)
        if pre_q is None or post_q is None:
            continue
        solved += 1
        grasp = grasps.grasp_of(tool_in_object)
        configs = PickConfigs(pre_q=pre_q, q=at, post_q=post_q, grasp=grasp)
        held = HeldObject(object_id=obj_id, grasp=se3_to_pose(grasp))
        holding = _holding(holding, predicted, held)
        if q is not None and _pick_valid(free, holding, obj_id, support, configs):
            # A grasp the arm cannot lift out of the clutter (a joint at its limit)
            # leaves the carry to find the way out, and a search often cannot: taken
            # only if every valid grasp is like that.
            if _liftable(ctx, predicted, holding, obj, configs):
                if quickest.offer(configs):
                    break
                continue
            if stuck is None:
                stuck = configs
            continue
        candidate = blockage(
            _pick_blockage(free, holding, obj_id, support, configs), object_ids, {obj_id}, order,
            protected=_protected(ctx, predicted),
        )
        if better(candidate, best):
            best = candidate

    if quickest.best is not None:
        if hinted is not None and quickest.best_is_hint():
            return hinted, quickest.best
        return _geometry(ctx, obj, quickest.best), quickest.best
    if stuck is not None:
        return _geometry(ctx, obj, stuck), stuck
    if best is None:
        return ctx.fail(
            "unreachable", obj_id,
            message=f"no IK solution for any of {len(yaws)} side grasps at "
                    f"{len(heights)} heights",
        ), None
    if best.fixed:
        return ctx.fail(
            "unreachable", obj_id,
            message=(f"every one of {solved} reachable side grasps hits "
                     f"{', '.join(best.fixed)}"),
        ), None
    return ctx.fail(
        "obstructed", obj_id, list(best.movable),
        message=f"{solved} reachable side grasps, all blocked; the least blocked one touches "
                f"{', '.join(best.movable)}",
    ), None
