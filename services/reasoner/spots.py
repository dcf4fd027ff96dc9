"""Where on a support a placed object may go: its footprint and standing height, the
candidate spots (sampled on an open surface, or the slot) scored by open space, carry,
the arm's fan and the reach corridors, and whether a given spot is still free."""

from __future__ import annotations

import math

import numpy as np

from proto.scene import Box, Cylinder, MovableObject, Pose
from services.reasoner.context import BindContext
from services.reasoner.predicted import Support


def footprint_radius(shape: Box | Cylinder) -> float:
    if isinstance(shape, Cylinder):
        return shape.radius
    return 0.5 * math.hypot(shape.size[0], shape.size[1])


def standing_height(shape: Box | Cylinder) -> float:
    return shape.height if isinstance(shape, Cylinder) else shape.size[2]


def _sample_spots(ctx: BindContext, support: Support, radius: float) -> np.ndarray:
    """`placement_samples` spots (x, y) drawn on the support: its declared region, or
    its top face kept `radius` from the edges (and `tray_margin` more on a tray)."""
    surface, n = support.surface, ctx.options.placement_samples
    if surface.placement_region is not None:
        x0, x1, y0, y1 = surface.placement_region
        return np.column_stack([ctx.rng.uniform(x0, x1, n), ctx.rng.uniform(y0, y1, n)])
    margin = radius + (ctx.options.tray_margin if surface.kind == "tray" else 0.0)
    cx, cy, _ = surface.pose.xyz
    hx = max(0.0, surface.size[0] / 2.0 - margin)
    hy = max(0.0, surface.size[1] / 2.0 - margin)
    yaw = surface.pose.rpy[2]
    if yaw == 0.0:  # a table: drawn in the world's axes, as it always was
        return np.column_stack(
            [ctx.rng.uniform(cx - hx, cx + hx, n), ctx.rng.uniform(cy - hy, cy + hy, n)]
        )
    # A turned support (a mobile base's tray turns with it): drawn in its own axes, so
    # no spot's footprint hangs over an edge (docs/decisions/0037-mobile-manipulation.md).
    u, v = ctx.rng.uniform(-hx, hx, n), ctx.rng.uniform(-hy, hy, n)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([cx + c * u - s * v, cy + s * u + c * v])


def _gaps(xy: np.ndarray, radius: float, others: list[MovableObject]) -> np.ndarray:
    """Surface-to-surface gap (m, in the plane) from each spot to its nearest neighbour."""
    if not others:
        return np.full(len(xy), np.inf)
    centres = np.array([o.pose.xyz[:2] for o in others])
    radii = np.array([footprint_radius(o.geometry) for o in others])
    d = np.linalg.norm(xy[:, None, :] - centres[None, :, :], axis=2)
    return np.asarray(np.min(d - radii[None, :] - radius, axis=1))


def candidate_spots(
    ctx: BindContext,
    support: Support,
    shape: Box | Cylinder,
    others: list[MovableObject],
    near: tuple[float, float] | None = None,
) -> tuple[list[np.ndarray], list[str]]:
    """Spots (x, y) to try, best first, and the objects that leave none when empty.

    A spot keeps `placement_clearance` from every other object; among those, spots
    far from the clutter come first (up to `open_space`), so the placed object does
    not become the next obstruction, and then those near `near` (where the object was
    picked), so the carry is short.
    """
    opts = ctx.options
    radius = footprint_radius(shape)
    if support.slot_pose is not None:
        xy = np.array([support.slot_pose.xyz[:2]], dtype=np.float64)
    else:
        xy = _sample_spots(ctx, support, radius)
    gaps = _gaps(xy, radius, others)
    free = gaps >= opts.placement_clearance
    carry = np.linalg.norm(xy - np.asarray(near), axis=1) if near is not None else None
    if carry is not None and support.slot_pose is None:
        free &= carry >= opts.min_carry
    if ctx.avoid and support.slot_pose is None:
        d = np.linalg.norm(xy[:, None, :] - np.array(ctx.avoid)[None, :, :], axis=2)
        free &= np.min(d, axis=1) >= opts.avoid_radius
    if not np.any(free):
        blockers: list[str] = []
        if support.slot_pose is not None:
            centre = xy[0]  # the slot: name who stands too close to it
            for o in others:
                gap = float(np.linalg.norm(np.subtract(o.pose.xyz[:2], centre)))
                if gap - footprint_radius(o.geometry) - radius < opts.placement_clearance:
                    blockers.append(o.id)
        return [], blockers
    idx = np.flatnonzero(free)
    score = np.minimum(gaps[idx], opts.open_space)
    if carry is not None:
        score = score - opts.carry_weight * carry[idx]
    if opts.fan_weight > 0 and others:
        # Behind the hand that picks an object come its wrist and forearm, low over the
        # table: a spot within `fan_radius` of an object, on its side towards the
        # robot, is where the placed object would be the next obstruction.
        base = np.asarray(ctx.base_xy)
        centres = np.array([o.pose.xyz[:2] for o in others])
        rel = xy[idx][:, None, :] - centres[None, :, :]
        near_it = np.linalg.norm(rel, axis=2) < opts.fan_radius
        facing = np.einsum("skd,kd->sk", rel, base[None, :] - centres) > 0
        score = score - opts.fan_weight * np.sum(near_it & facing, axis=1)
        # Those spots are mostly behind the clutter, and the far ones have few yaws
        # the arm reaches: tried last, they cost no IK while a nearer one does.
        far = np.linalg.norm(xy[idx] - base[None, :], axis=1) > opts.comfortable_reach
        score = score - far * 1.0
    # The arm reaches an object over the strip from its base to it; a spot there would
    # make the placed object the next obstruction: of the goal's object above all.
    if ctx.corridor_to is not None:
        score = score - _in_strips(ctx, xy[idx], (ctx.corridor_to,)) * 1.0
    if ctx.later_picks and opts.later_pick_weight > 0:
        score = score - _in_strips(ctx, xy[idx], ctx.later_picks) * opts.later_pick_weight
    order = idx[np.argsort(-score, kind="stable")]
    return [xy[i] for i in order[: opts.max_spots]], []


def _in_strips(
    ctx: BindContext, p: np.ndarray, targets: tuple[tuple[float, float], ...]
) -> np.ndarray:
    """Whether each point in `p` lies within `corridor_half_width` of the strip from
    the robot base to any of `targets`."""
    base = np.asarray(ctx.base_xy)
    inside = np.zeros(len(p), dtype=bool)
    for target in targets:
        inside |= _segment_distance(p, base, np.asarray(target)) < ctx.options.corridor_half_width
    return inside


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point in `p` (n x 2) to the segment a-b."""
    ab = b - a
    s = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.asarray(np.linalg.norm(p - (a + s[:, None] * ab), axis=1))


def spot_free(
    ctx: BindContext, placement: Pose, shape: Box | Cylinder, others: list[MovableObject]
) -> bool:
    xy = np.array([placement.xyz[:2]], dtype=np.float64)
    gap = _gaps(xy, footprint_radius(shape), others)
    return bool(gap[0] >= ctx.options.placement_clearance)
