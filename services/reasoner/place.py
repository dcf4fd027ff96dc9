"""Binding place(obj, support) to a free spot: above-spot, release and back-off configurations.

This module holds the search over spots and yaws (`bind_place`); the spots and their
scoring are in `services.reasoner.spots`, the configurations and their checks in
`services.reasoner.set_down`."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from proto.messages import ActionGeometry, Failure
from proto.scene import Pose
from services.geometry import grasps
from services.geometry.ik import IkOptions
from services.geometry.robot import FloatArray
from services.geometry.transforms import pose_to_se3
from services.reasoner.blockage import Blockage, better, blockage
from services.reasoner.context import BindContext, Quickest
from services.reasoner.predicted import PredictedWorld, Support
from services.reasoner.set_down import (
    PlaceConfigs,
    place_geometry,
    place_hits,
    place_valid,
    placement_from_hint,
)
from services.reasoner.spots import (
    candidate_spots,
    footprint_radius,
    spot_free,
    standing_height,
)

__all__ = [
    "REST_GAP",
    "PlaceConfigs",
    "bind_place",
    "candidate_spots",
    "footprint_radius",
    "standing_height",
]

# A placed object is set down this far above the surface, as the scenario files do.
REST_GAP = 0.001


def _ordered_yaws(
    ctx: BindContext, spot: np.ndarray, tool_in_object: pin.SE3
) -> tuple[list[float], list[float]]:
    """The held grasp's yaws about the placed object's axis, those with the hand between
    the robot and the spot first (the ones the arm reaches); and the yaws between them
    (`yaws_between`), in the same order (tried at a slot where none of the first had
    any IK solution)."""
    yaws = grasps.side_grasp_yaws(grasps.random_yaw_start(ctx.rng), ctx.max_grasps)
    between = grasps.yaws_between(yaws, ctx.options.yaws_between)
    outward = spot - np.asarray(ctx.base_xy)
    norm = float(np.linalg.norm(outward))
    outward = outward / norm if norm > 1e-9 else np.array([1.0, 0.0])
    a0, a1 = (float(v) for v in tool_in_object.rotation[:2, 2])
    o0, o1 = float(outward[0]), float(outward[1])

    def facing(yaw: float) -> float:
        # The approach, rotated with the object by `yaw`, against the outward direction.
        c, s = math.cos(yaw), math.sin(yaw)
        return -((c * a0 - s * a1) * o0 + (s * a0 + c * a1) * o1)

    return sorted(yaws, key=facing), sorted(between, key=facing)


def bind_place(
    ctx: BindContext, predicted: PredictedWorld, obj_id: str, support: Support
) -> tuple[ActionGeometry | Failure, PlaceConfigs | None]:
    """The first spot (best first) and yaw whose above-spot, release and back-off
    configurations are collision-free (among that spot's next few yaws, a quicker one
    to reach when it is slow); else a failure naming what blocked the least
    blocked candidate."""
    obj = predicted.object(obj_id)
    if obj is None:
        raise ValueError(f"actions[{ctx.index}].args[0]: unknown object {obj_id!r}")
    held = predicted.held
    if held is None or held.object_id != obj_id:
        holding_what = "nothing" if held is None else held.object_id
        message = f"{obj_id} is not in the hand (it holds {holding_what})"
        return ctx.fail("not_held", support.id, message=message), None

    surface_id = support.surface.id
    holding = predicted.collision_world(held)
    released = predicted.collision_world(None)
    hinted = placement_from_hint(ctx, predicted, obj, held, holding, released, surface_id)
    # From where the carry starts; a spot's yaws are compared, not spots (the first
    # spot with a valid yaw is taken). A hint too slow to keep names the first spot
    # below, so it is compared with that spot's other yaws.
    quickest: Quickest[PlaceConfigs] = Quickest(ctx, predicted.q)
    if hinted is not None and hinted.placement is not None:
        cached = PlaceConfigs(
            pre_q=np.asarray(hinted.pre_q), q=np.asarray(hinted.q),
            post_q=np.asarray(hinted.post_q), placement=hinted.placement,
        )
        if quickest.keeps_hint(cached):
            return hinted, cached

    shape = obj.geometry
    others = predicted.others(obj_id)
    near = (float(obj.pose.xyz[0]), float(obj.pose.xyz[1]))
    spots, crowding = candidate_spots(ctx, support, shape, others, near)
    # A hint that no longer fits as it is (the object turned in the hand, or a
    # configuration is now blocked) still names a good spot: it is tried first, so a
    # set-down bound again mid-carry stays where the hand already is.
    for hint in ctx.hints:
        if (
            hint.action == ctx.action
            and hint.object_id == obj_id
            and hint.placement is not None
            and support.slot_pose is None
            and ctx.fits_base(hint)
            and spot_free(ctx, hint.placement, shape, others)
        ):
            spots.insert(0, np.array(hint.placement.xyz[:2], dtype=np.float64))
            break
    if not spots:
        return ctx.fail(
            "no_placement", support.id, crowding,
            message=f"no spot on {support.id} keeps {ctx.options.placement_clearance} m "
                    "from the other objects",
        ), None

    tool_in_object = pose_to_se3(held.grasp).inverse()
    z = support.surface.top_z() + standing_height(shape) / 2.0 + REST_GAP
    object_ids = {o.id for o in predicted.scene.objects}
    best: Blockage | None = None
    order = 0
    opts = ctx.options

    def release_free(q: FloatArray) -> bool:
        # The object rests on the surface in the hand, then stands there released.
        return holding.is_valid(q, held_may_touch=(surface_id,)) and released.is_valid(
            q, ignore=(obj_id,)
        )

    # A set-down bound again mid-carry tries the yaw it was bound with first, at its
    # spot: the tool then stays about where it is, and the arm on the branch it is on
    # (another yaw can flip the wrist, and the last leg swing the arm right round).
    kept = next(
        (
            (np.array(h.placement.xyz[:2], dtype=np.float64), float(h.placement.rpy[2]))
            for h in ctx.hints
            if h.action == ctx.action and h.object_id == obj_id and h.placement is not None
            and ctx.fits_base(h)
        ),
        None,
    )

    def attempt(
        placement: Pose, tool: pin.SE3, order: int, ik_options: IkOptions = opts.ik
    ) -> PlaceConfigs | Blockage | None:
        """The configurations if free, else what the candidate hits; None: no IK."""
        released.set_object_pose(obj_id, placement)
        q, rejected = ctx.ik.solve_filtered(tool, predicted.q, ctx.rng, release_free, ik_options)
        at = q if q is not None else rejected
        if at is None:
            return None
        pre_q = ctx.ik.solve(grasps.lifted(tool), at, ctx.rng, opts.local_ik)
        post_q = ctx.ik.solve(grasps.backed_off(tool), at, ctx.rng, opts.local_ik)
        if pre_q is None or post_q is None:
            return None
        configs = PlaceConfigs(pre_q=pre_q, q=at, post_q=post_q, placement=placement)
        if q is not None and place_valid(holding, released, obj_id, surface_id, configs):
            return configs
        hits = place_hits(holding, released, obj_id, surface_id, configs)
        return blockage(hits, object_ids, {obj_id}, order)

    def hand_hits(tool: pin.SE3) -> set[str]:
        # As `release_free` sees it; `released` ignores the object being set down, so
        # where that object stands does not matter here. The second query only when
        # the first finds nothing: either names what is in the way.
        return holding.tool_collisions(tool, held_may_touch=(surface_id,)) or (
            released.tool_collisions(tool, ignore=(obj_id,))
        )

    # A slot's yaws turned down by the hand check, in order: if none is free they go
    # through IK after all, so the failure names what it would have named without the
    # check (and says "no IK" where there is none: another slot, or a higher pick).
    skipped: list[tuple[Pose, pin.SE3, int]] = []
    # On an open surface they are named by what their hand touches instead, without IK:
    # the executive learns nothing from what blocks a place on one (Knowledge.learn), and
    # within the check the names only say which placement to redraw
    # (docs/decisions/0018-failure-causes-and-placements.md).
    hand_named: Blockage | None = None
    base = np.asarray(ctx.base_xy)
    reach_limit = math.inf  # spots this far out or farther wait (see below)
    queue = list(spots)
    deferred: list[np.ndarray] = []
    while queue or deferred:
        spot = queue.pop(0) if queue else deferred.pop(0)
        out = float(np.linalg.norm(spot - base))
        if queue and out >= reach_limit:
            deferred.append(spot)
            continue
        failures, reached = 0, False
        yaws, between = _ordered_yaws(ctx, spot, tool_in_object)
        if kept is not None and float(np.linalg.norm(kept[0] - spot)) < 1e-6:
            yaws.insert(0, kept[1])
        first = len(yaws)
        if support.slot_pose is not None and ctx.grasp_final:
            # At the edge of the reach a grasp has an IK solution over a few degrees of
            # heading only, and the 40 samples can miss them all; when none of them had
            # any, the yaws between are tried
            # (docs/decisions/0018-failure-causes-and-placements.md).
            yaws = [*yaws, *between]
        for n_tried, yaw in enumerate(yaws):
            if n_tried == first and reached:
                break
            order += 1
            placement = Pose(xyz=(float(spot[0]), float(spot[1]), z), rpy=(0.0, 0.0, yaw))
            tool = pose_to_se3(placement) * tool_in_object
            if opts.hand_check_first and (hits := hand_hits(tool)):
                if support.slot_pose is not None:
                    skipped.append((placement, tool, order))
                else:
                    named = blockage(hits, object_ids, {obj_id}, order)
                    if better(named, hand_named):
                        hand_named = named
                continue
            ik_options = quickest.ik_options()
            if ik_options is None:
                break
            outcome = attempt(placement, tool, order, ik_options)
            reached = reached or outcome is not None
            if outcome is None:
                failures += 1
                # A slot is the only spot there is: every yaw is tried (at the edge of
                # the reach only a few have an IK solution, and with an object that
                # turned in the hand, other ones than before).
                if failures >= opts.spot_ik_failures and support.slot_pose is None:
                    break
                continue
            if isinstance(outcome, PlaceConfigs):
                if quickest.offer(outcome):
                    break
                continue
            if better(outcome, best):
                best = outcome
        if quickest.best is not None:
            if hinted is not None and quickest.best_is_hint():
                return hinted, quickest.best
            return place_geometry(ctx, obj, held, quickest.best), quickest.best
        if failures and not reached and support.slot_pose is None and opts.reach_deferral:
            # No yaw of this spot had an IK solution: the arm does not reach this far
            # out with this grasp, over the headings it tried. Spots as far out wait
            # until the nearer ones are tried: ranked by open space, a crowded table's
            # best spots are mostly behind the clutter, near the edge of the reach
            # (docs/decisions/0018-failure-causes-and-placements.md).
            reach_limit = min(reach_limit, out - opts.reach_deferral)
    if hand_named is not None and better(hand_named, best):
        best = hand_named
    for placement, tool, order in skipped:
        outcome = attempt(placement, tool, order)
        if isinstance(outcome, PlaceConfigs):  # a contact within the check's slack
            return place_geometry(ctx, obj, held, outcome), outcome
        if outcome is not None and better(outcome, best):
            best = outcome

    blockers = list(best.movable) if best is not None else []
    if best is None:
        detail = "no IK solution at any spot"
    elif best.fixed:
        detail = f"the least blocked candidate hits {', '.join(best.fixed + best.movable)}"
    else:
        detail = f"the least blocked candidate touches {', '.join(best.movable)}"
    return ctx.fail(
        "no_placement", support.id, blockers,
        message=f"{len(spots)} spots tried on {support.id}; {detail}",
    ), None
