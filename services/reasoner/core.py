"""The geometric reasoner: bind a horizon of symbolic actions to robot configurations.

`check` walks the actions in order on a predicted world (after a pick the object is
in the hand, after a place it stands where it was put), binds each one to geometry
(IK + collision checks), and stops at the first action that cannot be bound, saying
why and, when other objects are in the way, which ones.
"""

from __future__ import annotations

import time

import numpy as np

from proto.messages import (
    PICK_ACTIONS,
    PLACE_ACTIONS,
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    Failure,
    HeldObject,
)
from proto.scene import Pose
from services.geometry.analytic_ik import make_ik
from services.geometry.ik import InverseKinematics
from services.geometry.robot import FloatArray, as_arm_q, load_robot
from services.geometry.transforms import pose_to_se3, se3_to_pose
from services.reasoner.context import BindContext, Counters, ReasonerOptions
from services.reasoner.mobile import check_with_drives, has_drives
from services.reasoner.pick import bind_pick
from services.reasoner.place import bind_place
from services.reasoner.predicted import PredictedWorld

DEFAULT_OPTIONS = ReasonerOptions()


def _validate(request: CheckRequest, world: PredictedWorld) -> None:
    for i, action in enumerate(request.actions):
        if action.name not in PICK_ACTIONS | PLACE_ACTIONS:
            known = ", ".join(sorted(PICK_ACTIONS | PLACE_ACTIONS))
            raise ValueError(f"actions[{i}].name: unknown action {action.name!r} (known: {known})")
        if len(action.args) != 2:
            raise ValueError(
                f"actions[{i}].args: {action.name} takes (object, support), got {action.args}"
            )
        obj, support = action.args
        if world.object(obj) is None:
            raise ValueError(f"actions[{i}].args[0]: unknown object {obj!r}")
        if world.support(support) is None:
            raise ValueError(f"actions[{i}].args[1]: unknown surface or slot {support!r}")


def _rng(seed: int, index: int, redraw: int = 0) -> np.random.Generator:
    # Each action draws from its own stream, so binding action i does not depend on
    # how many random numbers the earlier actions happened to consume.
    return np.random.default_rng([seed % (1 << 64), index, redraw])


def _goal_xy(world: PredictedWorld) -> tuple[float, float] | None:
    """Where the object the goal wants held stands now (None once it is held)."""
    target = world.scene.goal.holding
    obj = world.object(target) if target is not None else None
    if obj is None or (world.held is not None and world.held.object_id == target):
        return None
    return (obj.pose.xyz[0], obj.pose.xyz[1])


def _later_picks(
    world: PredictedWorld, actions: list[Action], index: int
) -> tuple[tuple[float, float], ...]:
    """Where the objects picked after action `index` stand now (not the one held)."""
    held = world.held.object_id if world.held is not None else None
    ids = dict.fromkeys(a.args[0] for a in actions[index + 1 :] if a.name in PICK_ACTIONS)
    spots = (world.object(i) for i in ids if i != held)
    return tuple((o.pose.xyz[0], o.pose.xyz[1]) for o in spots if o is not None)


def _blocking_placement(
    failure: Failure, actions: list[Action], bound: list[ActionGeometry], index: int
) -> int | None:
    """The latest earlier action of this check that put an obstructor where it blocks
    (a placement on an open surface, which could have gone elsewhere), if any."""
    for j in range(min(index, len(bound)) - 1, -1, -1):
        a = actions[j]
        if (
            a.name == "place"
            and a.args[0] in failure.obstructors
            and bound[j].placement is not None
        ):
            return j
    return None


def _pick_to_raise(failure: Failure, actions: list[Action], index: int) -> int | None:
    """The earlier action of this check that picked the object a failed set-down holds,
    when nothing movable is to blame (no IK solution with the grasp it was picked with,
    or only fixed things in the way): picked higher up, the arm reaches farther."""
    if failure.action.name not in PLACE_ACTIONS or failure.obstructors:
        return None
    return _earlier_pick(actions, index)


def _grasp_final(actions: list[Action], index: int, raised: set[int]) -> bool:
    """Whether a set-down at `index` holds its object with the grasp it will keep: no
    earlier pick of it in this check, or that pick bound again already."""
    k = _earlier_pick(actions, index)
    return k is None or k in raised


def _earlier_pick(actions: list[Action], index: int) -> int | None:
    """The earlier action of this check that picked the object of action `index`."""
    obj = actions[index].args[0]
    for j in range(index - 1, -1, -1):
        a = actions[j]
        if a.name in PICK_ACTIONS and a.args[0] == obj:
            return j
    return None


def check(request: CheckRequest, options: ReasonerOptions = DEFAULT_OPTIONS) -> CheckReply:
    """Bind `request.actions` in order; see the module docstring. A window with drives
    (a mobile base) is bound leg by leg from the base poses chosen for it (mobile.py)."""
    if has_drives(request.actions):
        return check_with_drives(request, options, check_fixed)
    return check_fixed(request, options)


def check_fixed(request: CheckRequest, options: ReasonerOptions = DEFAULT_OPTIONS) -> CheckReply:
    """Bind `request.actions` in order from where the base stands."""
    started = time.perf_counter()
    scene = request.state.scene
    robot = load_robot(scene.robot.name)
    q = as_arm_q(request.state.q, robot, "state.q")
    held = request.state.held
    if held is not None and held.object_id not in {o.id for o in scene.objects}:
        raise ValueError(f"state.held.object_id: unknown object {held.object_id!r}")
    world = PredictedWorld(robot, request.state, q)
    _validate(request, world)

    base = pose_to_se3(scene.robot.base)
    ik = make_ik(robot, base, analytic=options.analytic_ik)
    counters = Counters()
    geometry: list[ActionGeometry] = []
    failure: Failure | None = None
    snapshots: dict[int, tuple[dict[str, Pose], FloatArray, HeldObject | None]] = {}
    redraws: dict[int, int] = {}
    avoid: dict[int, tuple[tuple[float, float], ...]] = {}
    raised: set[int] = set()  # picks bound again with the highest grasps first
    index = 0
    while index < len(request.actions):
        action = request.actions[index]
        snapshots[index] = world.snapshot()
        ctx = BindContext(
            robot=robot,
            ik=ik,
            rng=_rng(request.seed, index, redraws.get(index, 0)),
            options=options,
            max_grasps=request.max_grasps,
            hints=request.hints if index not in redraws and index not in raised else [],
            index=index,
            action=action,
            counters=counters,
            base_xy=(float(base.translation[0]), float(base.translation[1])),
            base=scene.robot.base if robot.facts.mobile is not None else None,
            avoid=avoid.get(index, ()),
            protected=tuple(request.protected),
            corridor_to=_goal_xy(world),
            later_picks=_later_picks(world, request.actions, index),
            grasps_from_above=options.grasps_from_above if request.grasps_from_above else (),
            highest_grasps_first=index in raised,
            next_to_run=index == 0,
            grasp_final=_grasp_final(request.actions, index, raised),
        )
        result = _bind(ctx, world, action, ik)
        if isinstance(result, Failure):
            j = _blocking_placement(result, request.actions, geometry, index)
            if (
                j is not None
                and redraws.get(j, 0) < options.placement_retries
                and sum(redraws.values()) < options.redraws_per_check
            ):
                # Backtrack: the object this check placed at action j is in the way.
                placement = geometry[j].placement
                assert placement is not None
                redraws[j] = redraws.get(j, 0) + 1
                avoid[j] = (*avoid.get(j, ()), (placement.xyz[0], placement.xyz[1]))
                world.restore(snapshots[j])
                del geometry[j:]
                index = j
                continue
            k = _pick_to_raise(result, request.actions, index)
            if k is not None and k not in raised:
                # E.g. a goal slot at the edge of the reach, for an object a perturbation
                # moved near the robot, where a mid-height grasp was the first to fit.
                raised.add(k)
                world.restore(snapshots[k])
                del geometry[k:]
                index = k
                continue
            failure = result
            break
        geometry.append(result)
        index += 1

    return CheckReply(
        geometry=geometry,
        failure=failure,
        elapsed_s=time.perf_counter() - started,
        ik_calls=ik.calls,
        cache_hits=counters.cache_hits,
    )


def _bind(
    ctx: BindContext, world: PredictedWorld, action: Action, ik: InverseKinematics
) -> ActionGeometry | Failure:
    obj_id, support_id = action.args
    if action.name in PICK_ACTIONS:
        picked, pick_configs = bind_pick(ctx, world, obj_id)
        if isinstance(picked, ActionGeometry) and pick_configs is not None:
            lifted = ik.tool_pose(pick_configs.post_q) * pick_configs.grasp
            world.apply_pick(
                pick_configs.post_q,
                HeldObject(object_id=obj_id, grasp=picked.grasp),
                se3_to_pose(lifted),
            )
        return picked
    support = world.support(support_id)
    if support is None:  # _validate rejected it already; kept for the type checker
        raise ValueError(f"actions[{ctx.index}].args[1]: unknown surface or slot {support_id!r}")
    placed, place_configs = bind_place(ctx, world, obj_id, support)
    if isinstance(placed, ActionGeometry) and place_configs is not None:
        world.apply_place(place_configs.post_q, obj_id, place_configs.placement)
    return placed
