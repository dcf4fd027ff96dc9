"""The executive's view of the world: geometric state, symbolic state, and gamma.

The symbolic state is always rebuilt from a geometric one (observed or predicted),
so the task planner reasons about what was seen, not about what was hoped for.
"""

from __future__ import annotations

import math

from proto.messages import (
    Fact,
    HeldObject,
    Observation,
    PlanRequest,
    WorldState,
)
from proto.scene import TRAY_ID, Pose, Scene, Surface
from services.executive import mobile_facts
from services.geometry.mobile import (
    base_offset,
    base_shift,
    in_tray,
    mobile_base,
    placed_base,
    tray_point,
)
from services.geometry.poses import axis_tilt
from services.geometry.predict import predicted_world as predicted_world

# Objects this close (m) to where they were expected count as unmoved. Above what a
# set-down and release shift a placed cylinder in the simulator (up to ~8 mm measured)
# and a few millimetres of perception noise, well below the paper's Clutter
# perturbation of (+0.02, +0.02) m, i.e. 2.8 cm.
DEFAULT_POSITION_TOLERANCE = 0.015
# An object whose axis turned this far (rad) from the expected one has tipped: leaning
# on a neighbour or lying down, which the next grasp must know (perception noise here
# is on positions only).
TILT_TOLERANCE = 0.1


def observed_world(scene: Scene, obs: Observation) -> WorldState:
    """The scene with every object at its observed pose (and a mobile base where it
    was seen)."""
    if obs.base is not None and mobile_base(scene) is not None:
        scene = placed_base(scene, obs.base)
    objects = [o.model_copy(update={"pose": obs.objects.get(o.id, o.pose)}) for o in scene.objects]
    held = None
    if obs.holding is not None:
        held = HeldObject(object_id=obs.holding, grasp=obs.grasp or Pose())
    return WorldState(scene=scene.model_copy(update={"objects": objects}), q=list(obs.q), held=held)


def _dist(a: Pose, b: Pose) -> float:
    return math.dist(a.xyz, b.xyz)


def mismatches(
    expected: WorldState, seen: WorldState, tolerance: float = DEFAULT_POSITION_TOLERANCE
) -> list[str]:
    """What differs between the expected and the perceived world, in words."""
    out = []
    if mobile_base(expected.scene) is not None:
        # A base off its planned pose moves the hand by its offset plus its turn at the
        # arm's reach: a mismatch as soon as that is more than an object's move that
        # counts as one, for motions made for the planned pose would miss by as much
        # (docs/decisions/0037-mobile-manipulation.md).
        planned, docked = expected.scene.robot.base, seen.scene.robot.base
        if base_shift(planned, docked) > tolerance:
            metres, yaw = base_offset(planned, docked)
            out.append(f"the base stands {metres * 100:.1f} cm and {math.degrees(yaw):.1f} "
                       "degrees off its planned pose")
    exp_held = expected.held.object_id if expected.held else None
    seen_held = seen.held.object_id if seen.held else None
    if exp_held != seen_held:
        out.append(f"holding {seen_held or 'nothing'}, expected {exp_held or 'nothing'}")
    seen_poses = {o.id: o.pose for o in seen.scene.objects}
    for o in expected.scene.objects:
        if o.id in (exp_held, seen_held):
            continue
        if support_of(seen.scene, seen_poses[o.id]) is None and (
            support_of(expected.scene, o.pose) is None
        ):
            continue  # off every support (fallen to the floor): out of play, not news
        d = _dist(o.pose, seen_poses[o.id])
        riding = in_tray(expected.scene, o.pose) and in_tray(seen.scene, seen_poses[o.id])
        if riding:
            # It rode with the base: where it stands in the tray is what matters (the
            # base's own offset is judged above).
            here = tray_point(expected.scene, o.pose)
            there = tray_point(seen.scene, seen_poses[o.id])
            assert here is not None and there is not None
            d = math.dist(here, there)
        tilt = axis_tilt(o.pose, seen_poses[o.id])
        if d > tolerance:
            out.append(f"{o.id} moved {d * 100:.1f} cm")
        if tilt > TILT_TOLERANCE:
            out.append(f"{o.id} tipped {math.degrees(tilt):.0f} degrees")
    return out


def _on_surface(surface: Surface, pose: Pose) -> bool:
    (cx, cy, _), (sx, sy, _) = surface.pose.xyz, surface.size
    return abs(pose.xyz[0] - cx) <= sx / 2 and abs(pose.xyz[1] - cy) <= sy / 2


def support_of(scene: Scene, pose: Pose) -> str | None:
    """The tray, the slot (if within its radius) or the surface under a pose."""
    if in_tray(scene, pose):
        return TRAY_ID
    for s in scene.surfaces:
        for slot in s.slots:
            if math.dist(slot.pose.xyz[:2], pose.xyz[:2]) <= slot.radius:
                return slot.id
    for s in scene.surfaces:
        if _on_surface(s, pose):
            return s.id
    return None


def symbolic_facts(world: WorldState) -> list[Fact]:
    facts = []
    held = world.held.object_id if world.held else None
    for o in world.scene.objects:
        if o.id == held:
            facts.append(Fact(name="inHand", args=[o.id]))
            continue
        where = support_of(world.scene, o.pose)
        if where is not None and where != TRAY_ID:  # in the tray: loaded(o), not on
            facts.append(Fact(name="on", args=[o.id, where]))
    return facts


def goal_facts(scene: Scene) -> list[Fact]:
    goal = [Fact(name="on", args=[o, s]) for o, s in scene.goal.on.items()]
    if scene.goal.holding is not None:
        goal.append(Fact(name="inHand", args=[scene.goal.holding]))
    return goal


def goal_reached(world: WorldState) -> bool:
    facts = {str(f) for f in symbolic_facts(world)}
    return all(str(f) in facts for f in goal_facts(world.scene))


def plan_request(world: WorldState, knowledge: list[Fact], timeout_s: float) -> PlanRequest:
    scene = world.scene
    slots = [sl.id for s in scene.surfaces for sl in s.slots]
    # The stack/unstack domain tells slots (one object each) from plain surfaces.
    typing = [Fact(name="slot", args=[s]) for s in slots] if scene.domain == "non_monotonic" else []
    mobile = scene.domain == "sort_clutter"
    if mobile:
        typing = mobile_facts.typing_facts(scene) + mobile_facts.base_facts(world)
    return PlanRequest(
        domain=scene.domain,
        objects=[o.id for o in scene.objects],
        surfaces=[s.id for s in scene.surfaces] + slots,
        init=typing + symbolic_facts(world) + knowledge,
        goal=goal_facts(scene),
        timeout_s=timeout_s,
        tray_capacity=mobile_facts.tray_capacity(scene) if mobile else 0,
        travel=mobile_facts.travel_estimates(scene) if mobile else [],
    )
