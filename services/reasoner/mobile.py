"""The check of a window with drives in it (a mobile manipulator): the window is cut
into legs at each navigate; a leg's base pose is chosen among the candidates near its
station (base_poses.py) as the first one from which the arm binds the whole leg, and
the leg's actions are reasoned from that planned pose, not from where the base stands
(docs/decisions/0037-mobile-manipulation.md)."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from proto.messages import (
    NAVIGATE,
    PICK_ACTIONS,
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    Failure,
    WorldState,
)
from proto.scene import Pose, Scene
from services.geometry.mobile import stations, with_base
from services.geometry.predict import predicted_world
from services.geometry.robot import load_robot
from services.reasoner.base_poses import base_candidates
from services.reasoner.context import ReasonerOptions

FixedCheck = Callable[[CheckRequest, ReasonerOptions], CheckReply]


@dataclass(frozen=True)
class _Leg:
    start: int  # index of its first action (the navigate, if any) in the window
    navigate: Action | None
    actions: list[Action]  # the arm's actions after the navigate


def has_drives(actions: list[Action]) -> bool:
    return any(a.name == NAVIGATE for a in actions)


def _legs(actions: list[Action]) -> list[_Leg]:
    legs: list[_Leg] = []
    current = _Leg(0, None, [])
    for i, a in enumerate(actions):
        if a.name == NAVIGATE:
            if current.navigate is not None or current.actions:
                legs.append(current)
            current = _Leg(i, a, [])
        else:
            current.actions.append(a)
    legs.append(current)
    return legs


def _validate(request: CheckRequest) -> None:
    names = {s.id for s in stations(request.state.scene)}
    for i, a in enumerate(request.actions):
        if a.name != NAVIGATE:
            continue
        if len(a.args) != 1:
            raise ValueError(f"actions[{i}].args: navigate takes (station), got {a.args}")
        if a.args[0] not in names:
            raise ValueError(f"actions[{i}].args[0]: {a.args[0]!r} is not a station "
                             f"(tables: {sorted(names)})")
        if i == 0 and request.state.held is not None:
            raise ValueError(f"actions[{i}]: the base drives with an empty hand")


def _targets(scene: Scene, actions: list[Action]) -> list[tuple[float, float]]:
    """Where the leg's arm works: the objects it picks, the slots and tables it sets
    down on (the tray rides along, so it is no target)."""
    points = []
    for a in actions:
        if a.name in PICK_ACTIONS and a.name != "unload":
            o = next((o for o in scene.objects if o.id == a.args[0]), None)
            if o is not None:
                points.append((o.pose.xyz[0], o.pose.xyz[1]))
        elif a.name in ("stack", "place"):
            for s in scene.surfaces:
                if s.id == a.args[1]:
                    points.append((s.pose.xyz[0], s.pose.xyz[1]))
                points += [(sl.pose.xyz[0], sl.pose.xyz[1]) for sl in s.slots if sl.id == a.args[1]]
    return points


def _promise(reply: CheckReply) -> tuple[int, int, int]:
    """How near a leg came to binding from one base pose: the actions bound, then a
    failure with something movable to blame over one with none (the task planner can
    act on the first), then the fewest to move. The failure reported for a leg is that
    of its most promising pose, not of the first one tried."""
    f = reply.failure
    if f is None:
        return (len(reply.geometry), 1, 0)
    return (len(reply.geometry), 1 if f.obstructors else 0, -len(f.obstructors))


def _shifted(failure: Failure, offset: int) -> Failure:
    return failure.model_copy(update={"action_index": failure.action_index + offset})


def _advance(state: WorldState, geometry: list[ActionGeometry]) -> WorldState:
    for g in geometry:
        state = predicted_world(state, g)
    return state


def check_with_drives(request: CheckRequest, options: ReasonerOptions,
                      fixed: FixedCheck) -> CheckReply:
    _validate(request)
    scene = request.state.scene
    robot = load_robot(scene.robot.name)
    home = [float(v) for v in robot.home]
    state = request.state
    geometry: list[ActionGeometry] = []
    ik_calls = cache_hits = 0
    elapsed = 0.0

    def reply(failure: Failure | None) -> CheckReply:
        return CheckReply(geometry=geometry, failure=failure, elapsed_s=elapsed,
                          ik_calls=ik_calls, cache_hits=cache_hits)

    def sub(world: WorldState, actions: list[Action], start: int) -> CheckReply:
        nonlocal ik_calls, cache_hits, elapsed
        if not actions:
            return CheckReply(geometry=[])
        seed = (request.seed * 7_919 + start) % (2**31)
        got = fixed(request.model_copy(update={"state": world, "actions": actions, "seed": seed}),
                    options)
        ik_calls += got.ik_calls
        cache_hits += got.cache_hits
        elapsed += got.elapsed_s
        return got

    for leg in _legs(request.actions):
        offset = leg.start if leg.navigate is None else leg.start + 1
        if leg.navigate is None:
            got = sub(state, leg.actions, offset)
            geometry += got.geometry
            if got.failure is not None:
                return reply(_shifted(got.failure, offset))
            state = _advance(state, got.geometry)
            continue
        station = leg.navigate.args[0]
        hinted = [h.base for h in request.hints if h.action == leg.navigate and h.base is not None]
        rng = np.random.default_rng([request.seed % (1 << 64), leg.start])
        best: tuple[Pose, WorldState, CheckReply] | None = None
        # Lazily: a candidate is made (and its footprint checked) only if the ones
        # before it failed.
        candidates = base_candidates(robot, state.scene, station,
                                     _targets(state.scene, leg.actions), rng, options.base)
        for base in itertools.chain(hinted, candidates):
            there = WorldState(scene=with_base(state.scene, base), q=home, held=None)
            got = sub(there, leg.actions, offset)
            if best is None or _promise(got) > _promise(best[2]):
                best = (base, there, got)
            if got.failure is None:
                break
        if best is None:
            return reply(Failure(
                action_index=leg.start, action=leg.navigate, reason="no_placement",
                target=station, message=f"no base pose near {station} is clear of it by "
                                        f"{options.base.dock_clearance:g} m"))
        base, there, got = best
        geometry.append(ActionGeometry(
            action=leg.navigate, object_id=station,
            pre_q=home, q=home, post_q=home, grasp=Pose(), object_pose=Pose(), base=base))
        geometry += got.geometry
        if got.failure is not None:
            return reply(_shifted(got.failure, offset))
        state = _advance(there, got.geometry)
    return reply(None)
