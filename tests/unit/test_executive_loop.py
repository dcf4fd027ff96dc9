"""The RH-TAMP loop's decisions, with scripted workers (a unit test of the loop alone;
the real workers are exercised in tests/e2e)."""

from __future__ import annotations

import math
import time
from typing import Any

import pytest

from proto.messages import (
    Ack,
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    CreateWorld,
    ExecuteReply,
    ExecuteRequest,
    Failure,
    MotionReply,
    MotionRequest,
    Observation,
    PlanReply,
    PlanRequest,
    RunRef,
    Trajectory,
    WorldCreated,
)
from proto.runs import EventKind
from proto.scene import Pose
from services.common.scenarios import load_scene
from services.executive.loop import Run, RunSettings

SCENE = load_scene("clutter_table/15/problem_0")
Q = [0.0] * 7
SEG = Trajectory(t=[0.0, 1.0], q=[Q, Q])


def _act(name: str, obj: str) -> Action:
    return Action(name=name, args=[obj, "table"])


def _object_1_in_the_way(
    i: int, a: Action, geometry: list[ActionGeometry], obstructors: tuple[str, ...] = ("object_1",)
) -> CheckReply:
    """A scripted check's answer: object_1 (or `obstructors`) obstruct the pick of
    object_0 at `a`."""
    fail = Failure(
        action_index=i,
        action=a,
        reason="obstructed",
        obstructors=list(obstructors),
        target="object_0",
    )
    return CheckReply(geometry=geometry, failure=fail)


def _bound(a: Action, placement: Pose | None, object_pose: Pose) -> ActionGeometry:
    """A scripted binding of `a` with every configuration at Q."""
    return ActionGeometry(
        action=a, object_id=a.args[0], pre_q=Q, q=Q, post_q=Q, grasp=Pose(),
        placement=placement, object_pose=object_pose,
    )


class ScriptedWorld:
    """object_1 (or each of `blockers`) blocks object_0 until it is moved; `bump`
    moves object_5 once."""

    def __init__(
        self,
        bump_after: int | None = None,
        blockers: tuple[str, ...] = ("object_1",),
        seeded: bool = False,
        slips: tuple[str, ...] = (),
    ) -> None:
        self.poses = {o.id: o.pose for o in SCENE.objects}
        self.slips = list(slips)  # objects whose next grasp slides through the fingers
        self.blockers = blockers
        self.seeded = seeded
        self.holding: str | None = None
        self.plans: list[PlanRequest] = []
        self.check_requests: list[CheckRequest] = []
        self.placed: list[tuple[float, float, float]] = []  # where set-downs were bound
        self.executed: list[str] = []
        self.bump_after = bump_after

    def plan(self, req: PlanRequest) -> PlanReply:
        self.plans.append(req)
        held = [f.args[0] for f in req.init if f.name == "inHand"]
        blocked = {f.args[0] for f in req.init if f.name == "obstructs"} - set(held)
        steps = [Action(name="place", args=[h, "table"]) for h in held]
        for b in sorted(blocked):
            steps += [
                Action(name="pick", args=[b, "table"]),
                Action(name="place", args=[b, "table"]),
            ]
        return PlanReply(
            status="solved", plan=[*steps, Action(name="pick", args=["object_0", "table"])]
        )

    def check(self, req: CheckRequest) -> CheckReply:
        self.check_requests.append(req)
        poses = {o.id: o.pose for o in req.state.scene.objects}
        out: list[ActionGeometry] = []
        for i, a in enumerate(req.actions):
            obj = a.args[0]
            in_way = tuple(b for b in self.blockers if poses[b].xyz[0] > 0.5)
            if a.name == "pick" and obj == "object_0" and in_way:
                return _object_1_in_the_way(i, a, out, in_way)
            # Seeded, where a set-down goes depends on the request's seed, as a
            # sampler's does.
            spot = (0.3 + (0.01 * (req.seed % 7) if self.seeded else 0.0), 0.3, 0.096)
            placement = Pose(xyz=spot) if a.name == "place" else None
            if placement:
                self.placed.append(placement.xyz)
            if placement:
                poses[obj] = placement
            out.append(_bound(a, placement, poses[obj]))
        return CheckReply(geometry=out)

    def motion(self, req: MotionRequest) -> MotionReply:
        return MotionReply(status="ok", approach=SEG, engage=SEG, retreat=SEG)

    def create(self, req: CreateWorld) -> WorldCreated:
        return WorldCreated(run_id=req.run_id, q=Q)

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        # One second of robot time per leg of motion.
        legs = sum(1 for tr in (req.approach, req.engage, req.retreat) if tr.t)
        if not req.final:
            if req.gripper == "open" and not legs:  # the hand let go where it is
                self.holding = None
            return ExecuteReply(duration_s=float(legs), holding=self.holding)
        self.executed.append(str(req.action))
        if req.gripper == "close":
            self.holding = req.object_id
            if req.object_id in self.slips:  # in the hand, but left standing
                self.slips.remove(req.object_id)
            else:  # lifted with the hand
                x, y, z = self.poses[req.object_id].xyz
                self.poses[req.object_id] = Pose(xyz=(x, y, z + 0.05))
        else:
            self.holding = None
            self.poses[req.object_id] = Pose(xyz=(0.3, 0.3, 0.096))
        if self.bump_after is not None and len(self.executed) == self.bump_after:
            x, y, z = self.poses["object_5"].xyz
            self.poses["object_5"] = Pose(xyz=(x + 0.02, y + 0.02, z))
        return ExecuteReply(duration_s=float(legs), holding=self.holding)

    def observe(self, req: RunRef) -> Observation:
        return Observation(objects=dict(self.poses), q=Q, holding=self.holding)

    def destroy(self, req: RunRef) -> Ack:
        return Ack()


def _run(world: ScriptedWorld, **settings: Any) -> tuple[Any, list[tuple[EventKind, str]]]:
    events: list[tuple[EventKind, str]] = []
    run = Run(
        "r",
        SCENE,
        RunSettings(**settings),
        world,
        lambda kind, msg, _it, _data: events.append((kind, msg)),
    )
    return run.run(), events


def test_obstruction_is_learned_then_cleared() -> None:
    world = ScriptedWorld()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded"
    assert result.actions == [
        "pick(object_1, table)",
        "place(object_1, table)",
        "pick(object_0, table)",
    ]
    assert any(k == "replan" and "obstructs object_1 object_0" in m for k, m in events)
    assert result.timing.execution_s == 9.0
    # The first plan knew nothing; the second knew the obstruction.
    assert [len([f for f in p.init if f.name == "obstructs"]) for p in world.plans] == [0, 1]


@pytest.mark.parametrize("baseline", [False, True])
def test_an_object_left_standing_by_the_lift_is_let_go_of_and_picked_again(
    baseline: bool,
) -> None:
    # The hand closes on object_1 but the lift leaves it where it stood (it slid
    # through the fingers): carried on, it would drag along the table.
    world = ScriptedWorld(slips=("object_1",))
    result, events = _run(world, horizon=4, baseline=baseline)
    assert result.status == "succeeded"
    assert result.actions[:2] == ["pick(object_1, table)", "pick(object_1, table)"]
    assert any(k == "replan" and "object_1 did not come up with the hand" in m for k, m in events)
    assert any(k == "mismatch" and "holding nothing, expected object_1" in m for k, m in events)
    assert result.grasp_failures == 1


def test_a_lifted_object_is_kept_in_the_hand() -> None:
    world = ScriptedWorld()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded" and result.grasp_failures == 0
    assert not any("did not come up" in m for _, m in events)


def test_horizon_one_executes_without_seeing_the_blockage_ahead() -> None:
    world = ScriptedWorld()
    result, events = _run(world, horizon=1)
    assert result.status == "succeeded"
    # Every check saw exactly one action: the window never reached past the next one.
    assert world.check_requests and all(len(c.actions) == 1 for c in world.check_requests)
    assert [k for k, _ in events].count("horizon_check") == len(world.check_requests) >= 4


def test_mismatch_triggers_replan_with_cleared_knowledge() -> None:
    # Two blockers: lifting object_1 ends its own obstruction, object_2's stays known.
    world = ScriptedWorld(bump_after=1, blockers=("object_1", "object_2"))
    seen: list[tuple[EventKind, str, list[str]]] = []
    run = Run(
        "r",
        SCENE,
        RunSettings(horizon=2),
        world,
        lambda kind, msg, _it, _data: seen.append((kind, msg, [str(f) for f in run.kb.facts])),
    )
    result = run.run()
    assert result.status == "succeeded"
    at = next(i for i, (k, m, _) in enumerate(seen) if k == "mismatch" and "object_5 moved" in m)
    # Known when the mismatch was seen, forgotten by the re-plan that answers it.
    assert "(obstructs object_2 object_0)" in seen[at][2]
    replan = next(s for s in seen[at:] if s[0] == "replan")
    assert replan[2] == []


def test_baseline_plans_everything_before_executing() -> None:
    world = ScriptedWorld()
    result, events = _run(world, baseline=True)
    assert result.status == "succeeded"
    kinds = [k for k, _ in events]
    first_exec = kinds.index("execution")
    assert kinds[:first_exec].count("motion_plan") == 3


def test_same_seed_same_decisions() -> None:
    a_world, b_world, c_world = (ScriptedWorld(2, seeded=True) for _ in range(3))
    a, _ = _run(a_world, horizon=2, seed=3)
    b, _ = _run(b_world, horizon=2, seed=3)
    c, _ = _run(c_world, horizon=2, seed=4)
    assert a.actions == b.actions and a.replans == b.replans
    assert [r.seed for r in a_world.check_requests] == [r.seed for r in b_world.check_requests]
    assert a_world.placed == b_world.placed
    # The seed reaches the samplers: another seed draws other seeds for them.
    assert [r.seed for r in a_world.check_requests] != [r.seed for r in c_world.check_requests]


def test_mismatch_tolerance_separates_noise_from_moves() -> None:
    import numpy as np

    from proto.messages import WorldState
    from services.executive.state import DEFAULT_POSITION_TOLERANCE, mismatches

    world = WorldState(scene=SCENE, q=Q)
    rng = np.random.default_rng(0)

    def shifted(dx: float, dy: float, noise: float) -> WorldState:
        objs = [
            o.model_copy(
                update={
                    "pose": Pose(
                        xyz=(
                            o.pose.xyz[0] + dx + rng.normal(0, noise),
                            o.pose.xyz[1] + dy + rng.normal(0, noise),
                            o.pose.xyz[2],
                        )
                    )
                }
            )
            for o in SCENE.objects
        ]
        return WorldState(scene=SCENE.model_copy(update={"objects": objs}), q=Q)

    assert DEFAULT_POSITION_TOLERANCE > 3 * 0.003 * 2**0.5  # 3 sigma of two noisy looks
    assert mismatches(world, shifted(0, 0, 0.003)) == []
    moved = shifted(0.02, 0.02, 0.0)
    assert len(mismatches(world, moved)) == len(SCENE.objects)


def test_knowledge_tracks_picks_and_breaks_cycles() -> None:
    from proto.messages import Fact, WorldState
    from services.executive.knowledge import Knowledge

    kb = Knowledge()
    world = WorldState(scene=SCENE, q=Q)

    def blocked(target: str, *by: str) -> Failure:
        return Failure(
            action_index=0,
            action=_act("pick", target),
            reason="obstructed",
            obstructors=list(by),
            target=target,
        )

    assert len(kb.learn(blocked("object_0", "object_1", "object_0"), world)) == 1
    kb.learn(blocked("object_1", "object_2"), world)
    kb.learn(blocked("object_2", "object_1"), world)  # object_1 and object_2: a cycle
    assert kb.break_cycles() == {"object_1", "object_2"}
    assert [str(f) for f in kb.facts] == [
        str(Fact(name="obstructs", args=["object_1", "object_0"]))
    ]
    kb.executed(_act("pick", "object_1"))  # lifting it ends what it obstructed
    assert kb.facts == []


def test_an_obstructor_the_window_moves_is_learned_where_the_window_puts_it() -> None:
    from proto.messages import HeldObject, WorldState
    from services.executive.knowledge import Knowledge

    scene = load_scene("non_monotonic/8_cylinders")

    def with_object_5_at(x: float, y: float) -> WorldState:
        objs = [
            o.model_copy(update={"pose": Pose(xyz=(x, y, o.pose.xyz[2]))})
            if o.id == "object_5"
            else o
            for o in scene.objects
        ]
        return WorldState(scene=scene.model_copy(update={"objects": objs}), q=Q)

    blocked = Failure(
        action_index=8,
        action=Action(name="unstack", args=["object_0", "surface_4"]),
        reason="obstructed",
        obstructors=["object_5"],
        target="object_0",
    )
    on_slot_1 = with_object_5_at(0.8, -0.1)  # where the window stacks it
    held = WorldState(
        scene=scene, q=Q, held=HeldObject(object_id="object_5", grasp=Pose())
    )
    # In the hand now: only the slot is to be kept clear; obstructs(object_5, object_0)
    # would have the planner set object_5 down and lift it again to be rid of it.
    kb = Knowledge()
    assert [str(f) for f in kb.learn(blocked, on_slot_1, held)] == [
        "(leaveClear surface_1 object_0)"
    ]
    # Standing there now, it is in the way where it is.
    assert [str(f) for f in Knowledge().learn(blocked, on_slot_1)] == [
        "(obstructs object_5 object_0)",
        "(leaveClear surface_1 object_0)",
    ]
    # Where nothing else would say it, obstructs is learned as before: a table spot
    # (whose binding the loop draws again), or a set-down onto a slot that it blocks.
    assert [str(f) for f in Knowledge().learn(blocked, with_object_5_at(0.5, 0.4), held)] == [
        "(obstructs object_5 object_0)"
    ]
    set_down = Failure(
        action_index=3,
        action=Action(name="stack", args=["object_0", "surface_8"]),
        reason="no_placement",
        obstructors=["object_5"],
        target="surface_8",
    )
    assert [str(f) for f in Knowledge().learn(set_down, on_slot_1, held)] == [
        "(obstructs object_5 surface_8)"
    ]
    # Lifting object_0 ends the slot's reservation, as the domain's unstack does.
    kb.executed(Action(name="unstack", args=["object_5", "surface_13"]))
    assert len(kb.facts) == 1
    kb.executed(Action(name="unstack", args=["object_0", "surface_4"]))
    assert kb.facts == []


class PlacementInTheWay(ScriptedWorld):
    """object_1's first placement blocks object_0; every later draw does not."""

    def __init__(self) -> None:
        super().__init__()
        self.checks: list[CheckRequest] = []
        self.placed: list[tuple[float, float, float]] = []  # where set-downs were bound

    def plan(self, req: PlanRequest) -> PlanReply:
        self.plans.append(req)
        rest = [_act("place", "object_1"), _act("pick", "object_0")]
        if any(f.name == "inHand" for f in req.init):
            return PlanReply(status="solved", plan=rest)
        return PlanReply(status="solved", plan=[_act("pick", "object_1"), *rest])

    def check(self, req: CheckRequest) -> CheckReply:
        self.checks.append(req)
        out: list[ActionGeometry] = []
        first_draw = len(self.checks) == 1
        in_the_way = False
        for i, a in enumerate(req.actions):
            hint = next((h for h in req.hints if h.action == a), None)
            if a.name == "place":
                in_the_way = hint is not None or first_draw
                spot = (0.6, 0.0, 0.096) if in_the_way else (0.3, 0.3, 0.096)
                placement: Pose | None = hint.placement if hint else Pose(xyz=spot)
            else:
                placement = None
            if a.name == "pick" and a.args[0] == "object_0" and in_the_way:
                return _object_1_in_the_way(i, a, out)
            out.append(_bound(a, placement, placement or Pose(xyz=(0.5, 0.0, 0.096))))
        return CheckReply(geometry=out)


def test_a_placement_in_the_way_is_drawn_again() -> None:
    world = PlacementInTheWay()
    result, events = _run(world, horizon=2)
    assert result.status == "succeeded"
    assert result.actions == [
        "pick(object_1, table)",
        "place(object_1, table)",
        "pick(object_0, table)",
    ]
    # The window that failed had reused the first draw; the re-check drew afresh.
    blocked = [c for c in world.checks if any(h.action.name == "place" for h in c.hints)]
    assert len(blocked) == 1
    recheck = world.checks[world.checks.index(blocked[0]) + 1]
    assert not any(h.action.name == "place" for h in recheck.hints)


class NoPathOnce(ScriptedWorld):
    """The first motion for placing object_1 finds no path; later ones do."""

    def __init__(self) -> None:
        super().__init__()
        self.motions: list[MotionRequest] = []
        self.checks: list[CheckRequest] = []
        self.placed: list[tuple[float, float, float]] = []  # where set-downs were bound

    def check(self, req: CheckRequest) -> CheckReply:
        self.checks.append(req)
        return super().check(req)

    def motion(self, req: MotionRequest) -> MotionReply:
        self.motions.append(req)
        place = req.geometry.action.name == "place"
        if place and not [m for m in self.motions[:-1] if m.geometry.action.name == "place"]:
            fail = Failure(
                action_index=0,
                action=req.geometry.action,
                reason="no_path",
                obstructors=["object_2"],
                target="table",
            )
            return MotionReply(status="failed", failure=fail)
        return super().motion(req)


def test_place_without_path_redraws_instead_of_forbidding_the_table() -> None:
    world = NoPathOnce()
    result, _ = _run(world, horizon=4)
    assert result.status == "succeeded"
    # obstructs(object_2, table) with object_1 in the hand would be a dead end: not learned.
    assert not any(
        f.name == "obstructs" and f.args[1] == "table" for p in world.plans for f in p.init
    )
    # The re-check after the failure got no hint for the failed place: a new placement.
    after = world.checks[-1]
    assert not [h for h in after.hints if h.action.name == "place"]


class MovedTwice(ScriptedWorld):
    """object_1 is moved out of the way twice before object_0 is picked; each binding
    is tagged (its pre_q[0]) with the number of place(object_1) executed before it."""

    def __init__(self) -> None:
        super().__init__()
        self.checks: list[tuple[int, CheckRequest]] = []

    def _places(self) -> int:
        return self.executed.count("place(object_1, table)")

    def plan(self, req: PlanRequest) -> PlanReply:
        self.plans.append(req)
        twice = [_act(n, "object_1") for n in ("pick", "place", "pick", "place")]
        return PlanReply(status="solved", plan=[*twice, _act("pick", "object_0")])

    def check(self, req: CheckRequest) -> CheckReply:
        self.checks.append((self._places(), req))
        reply = super().check(req)
        tag = [float(self._places()), *Q[1:]]
        return reply.model_copy(
            update={"geometry": [g.model_copy(update={"pre_q": tag}) for g in reply.geometry]}
        )


@pytest.mark.parametrize("horizon", [1, 2])
def test_an_executed_binding_is_not_the_hint_of_the_next_move_of_its_object(
    horizon: int,
) -> None:
    world = MovedTwice()
    result, _ = _run(world, horizon=horizon)
    assert result.status == "succeeded"
    assert result.actions[:4] == [
        "pick(object_1, table)", "place(object_1, table)",
        "pick(object_1, table)", "place(object_1, table)",
    ]
    # Once object_1 has been set down, the set-down bound before is no one's hint: its
    # spot is where the object is picked from next, in the way.
    stale = [
        (done, h.pre_q[0])
        for done, c in world.checks
        for h in c.hints
        if str(h.action) == "place(object_1, table)" and h.pre_q[0] < done
    ]
    assert stale == []
    assert any(done == 1 for done, _ in world.checks)


class DeadEnd(ScriptedWorld):
    """Unsolvable while any obstructs fact is given, the first two times."""

    def __init__(self) -> None:
        super().__init__()
        self.refusals = 0

    def plan(self, req: PlanRequest) -> PlanReply:
        if any(f.name == "obstructs" for f in req.init) and self.refusals < 2:
            self.refusals += 1
            self.plans.append(req)
            return PlanReply(status="unsolvable")
        return super().plan(req)


def test_dead_end_resets_the_knowledge_base_and_recovers() -> None:
    world = DeadEnd()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded"
    assert sum(1 for k, m in events if k == "replan" and "reset" in m) >= 1


def test_dead_end_gives_up_after_max_resets() -> None:
    world = DeadEnd()
    result, events = _run(world, horizon=4, max_resets=0)
    assert result.status == "failed"
    assert "unsolvable" in result.message


def test_a_tipped_object_is_a_mismatch_even_where_it_stands() -> None:
    from proto.messages import WorldState
    from services.executive.state import TILT_TOLERANCE, mismatches

    world = WorldState(scene=SCENE, q=Q)
    objs = list(SCENE.objects)
    o = objs[3]
    objs[3] = o.model_copy(update={"pose": Pose(xyz=o.pose.xyz, rpy=(2 * TILT_TOLERANCE, 0, 0))})
    seen = WorldState(scene=SCENE.model_copy(update={"objects": objs}), q=Q)
    degrees = math.degrees(2 * TILT_TOLERANCE)
    assert mismatches(world, seen) == [f"{o.id} tipped {degrees:.0f} degrees"]
    objs[3] = o.model_copy(update={"pose": Pose(xyz=o.pose.xyz, rpy=(0.5 * TILT_TOLERANCE, 0, 0))})
    seen = WorldState(scene=SCENE.model_copy(update={"objects": objs}), q=Q)
    assert mismatches(world, seen) == []


class Ring(ScriptedWorld):
    """object_1 and object_2 block each other whatever is protected; the planner finds
    no plan while both obstructions are known."""

    def plan(self, req: PlanRequest) -> PlanReply:
        edges = {(f.args[0], f.args[1]) for f in req.init if f.name == "obstructs"}
        self.plans.append(req)
        if ("object_1", "object_2") in edges and ("object_2", "object_1") in edges:
            return PlanReply(status="unsolvable")
        # Obstructors first: what blocks a blocker is moved before it.
        order: list[str] = []
        todo = sorted({o for o, _ in edges})
        while todo:
            ready = [o for o in todo if not any(t == o and b in todo for b, t in edges)]
            order += ready or todo[:1]
            todo = [o for o in todo if o not in order]
        steps = [Action(name=n, args=[o, "table"]) for o in order for n in ("pick", "place")]
        return PlanReply(status="solved", plan=[*steps, _act("pick", "object_0")])

    def check(self, req: CheckRequest) -> CheckReply:
        blocker = {"object_0": "object_1", "object_1": "object_2", "object_2": "object_1"}
        for i, a in enumerate(req.actions):
            if a.name == "pick" and a.args[0] in blocker:
                fail = Failure(
                    action_index=i,
                    action=a,
                    reason="obstructed",
                    obstructors=[blocker[a.args[0]]],
                    target=a.args[0],
                )
                return CheckReply(geometry=super().check(req).geometry[:i], failure=fail)
        return super().check(req)


def test_a_recurring_cycle_resets_instead_of_being_broken_again() -> None:
    result, events = _run(
        Ring(), horizon=4, max_resets=2, max_iterations=200, grasps_from_above="never"
    )
    assert result.status == "failed"
    breaks = [m for k, m in events if k == "replan" and "form a cycle" in m]
    recurs = [m for k, m in events if k == "replan" and "recur" in m]
    assert len(recurs) == 2  # each reset spent on the repeat, not on ten more breaks
    # One break per fresh start, then (resets spent) the remaining breaks.
    assert len(breaks) == 3 + RunSettings().max_cycle_breaks - 1


class TurnsInTheHand(ScriptedWorld):
    """Whatever is carried turns 5 degrees in the grip on the way to its spot."""

    def __init__(self) -> None:
        super().__init__()
        self.checks: list[CheckRequest] = []
        self.placed: list[tuple[float, float, float]] = []  # where set-downs were bound
        self.carrying = False

    def check(self, req: CheckRequest) -> CheckReply:
        self.checks.append(req)
        return super().check(req)

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        self.carrying = not req.final
        return super().execute(req)

    def observe(self, req: RunRef) -> Observation:
        obs = super().observe(req)
        if self.carrying:
            return obs.model_copy(update={"grasp": Pose(rpy=(math.radians(5), 0.0, 0.0))})
        return obs


def test_a_grasp_turned_on_the_way_is_set_down_by_a_new_binding() -> None:
    world = TurnsInTheHand()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded"
    drift = [m for k, m in events if k == "replan" and "turned 5.0 degrees" in m]
    assert len(drift) == 1 and "bound again" in drift[0]
    # The place was checked again alone, from the world as seen mid-carry, with the
    # first binding as its hint.
    again = [c for c in world.checks if [str(a) for a in c.actions] == ["place(object_1, table)"]]
    assert again and again[-1].state.held is not None and again[-1].hints
    assert again[-1].state.held.grasp.rpy[0] == pytest.approx(math.radians(5))
    assert result.actions == [
        "pick(object_1, table)",
        "place(object_1, table)",
        "pick(object_0, table)",
    ]


class TurnsTooFarOnce(TurnsInTheHand):
    """The first carry turns its object 10 degrees in the grip, and the set-down cannot
    be bound again for it there (the arm cannot tilt the hand that far); planned again,
    from where the hand is, it can."""

    def __init__(self) -> None:
        super().__init__()
        self.carries = 0
        self.refused = False

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        if not req.final:
            self.carries += 1
        return super().execute(req)

    def observe(self, req: RunRef) -> Observation:
        obs = ScriptedWorld.observe(self, req)
        if self.carrying and self.carries == 1:
            return obs.model_copy(update={"grasp": Pose(rpy=(math.radians(10), 0.0, 0.0))})
        return obs

    def check(self, req: CheckRequest) -> CheckReply:
        held = req.state.held
        if held is not None and abs(held.grasp.rpy[0]) > 0.05 and not self.refused:
            self.refused = True
            a = req.actions[0]
            fail = Failure(action_index=0, action=a, reason="no_placement", target="table")
            return CheckReply(geometry=[], failure=fail)
        return super().check(req)


def test_a_grasp_turned_too_far_to_stand_is_not_let_go_of() -> None:
    world = TurnsTooFarOnce()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded", result.message
    kept = [m for k, m in events if k == "replan" and "not let go of" in m]
    assert kept == ["object_1 is not let go of: it would stand 10.0 degrees tilted"]
    turned = [m for k, m in events if k == "replan" and "turned 10.0 degrees" in m]
    assert turned and "set down as planned" not in turned[0]
    # Still in the hand: the mismatch re-plans from there; it was set down once, later.
    mismatch = [m for k, m in events if k == "mismatch"]
    assert mismatch and "holding object_1" in mismatch[0]
    assert world.executed.count("place(object_1, table)") == 1
    assert world.carries >= 2


class RebindsFarAway(TurnsInTheHand):
    """Whatever is carried turns 10 degrees; its set-down, bound again for the grasp as
    it is then, has the arm in another posture (the last leg would swing it round)."""

    def observe(self, req: RunRef) -> Observation:
        obs = ScriptedWorld.observe(self, req)
        if self.carrying:
            return obs.model_copy(update={"grasp": Pose(rpy=(math.radians(10), 0.0, 0.0))})
        return obs

    def check(self, req: CheckRequest) -> CheckReply:
        reply = super().check(req)
        held = req.state.held
        if held is not None and abs(held.grasp.rpy[0]) > 0.05 and reply.geometry:
            far = [q + 1.0 for q in reply.geometry[0].pre_q]
            reply.geometry[0] = reply.geometry[0].model_copy(update={"pre_q": far})
        return reply


def test_a_set_down_bound_again_far_from_the_arm_is_not_taken() -> None:
    result, events = _run(RebindsFarAway(), horizon=4, max_iterations=12)
    turned = [m for k, m in events if k == "replan" and "turned 10.0 degrees" in m]
    assert turned and all("no new binding near the arm" in m for m in turned)
    assert not [m for k, m in events if k == "replan" and "bound again" in m]
    assert [m for k, m in events if k == "replan" and "not let go of" in m]
    assert "place(object_1, table)" not in result.actions


def test_a_steady_grasp_is_set_down_as_planned() -> None:
    world = TurnsInTheHand()
    result, events = _run(world, horizon=4, grasp_drift_tolerance=0.2)
    assert result.status == "succeeded"
    assert not [m for k, m in events if k == "replan" and "in the hand" in m]


def test_baseline_restarts_when_a_set_down_was_bound_again() -> None:
    """The motions planned ahead start where the first binding left the arm."""
    result, events = _run(TurnsInTheHand(), baseline=True)
    assert result.status == "succeeded"
    assert any(k == "replan" and "bound again on the way" in m for k, m in events)


class BlockEachOther(ScriptedWorld):
    """object_0 and object_4 block each other's every level grasp (a ring in dense
    clutter); with grasps from above, object_0 can be picked at once."""

    def __init__(self) -> None:
        super().__init__()
        self.from_above: list[bool] = []

    def check(self, req: CheckRequest) -> CheckReply:
        self.from_above.append(req.grasps_from_above)
        a = req.actions[0]
        if req.grasps_from_above or a.args[0] not in ("object_0", "object_4"):
            return super().check(req)
        other = "object_4" if a.args[0] == "object_0" else "object_0"
        fail = Failure(
            action_index=0, action=a, reason="obstructed", obstructors=[other], target=a.args[0]
        )
        return CheckReply(geometry=[], failure=fail)

    def plan(self, req: PlanRequest) -> PlanReply:
        blocked = {f.args[0] for f in req.init if f.name == "obstructs"}
        if {"object_0", "object_4"} <= blocked:
            self.plans.append(req)
            return PlanReply(status="unsolvable", plan=[])
        return super().plan(req)


def test_a_dead_end_turns_grasps_from_above_on_as_a_last_resort() -> None:
    world = BlockEachOther()
    result, events = _run(world, horizon=4)
    assert result.status == "succeeded", result.message
    assert result.grasps_from_above and result.actions[-1] == "pick(object_0, table)"
    assert not world.from_above[0] and world.from_above[-1]  # the paper's grasps first
    assert any("last resort" in msg for kind, msg in events if kind == "replan")
    # Never: the same dead end fails the run; always: from the first check on.
    never, _ = _run(BlockEachOther(), horizon=4, grasps_from_above="never")
    assert never.status == "failed" and not never.grasps_from_above
    always = BlockEachOther()
    first, _ = _run(always, horizon=4, grasps_from_above="always")
    assert first.status == "succeeded" and all(always.from_above)
    assert not any("object_4" in a for a in first.actions)


class LyingBlocksEachOther(BlockEachOther):
    """As BlockEachOther, with object_4 knocked over (lying on its side)."""

    def __init__(self) -> None:
        super().__init__()
        x, y, _ = self.poses["object_4"].xyz
        self.poses["object_4"] = Pose(xyz=(x, y, 0.01), rpy=(math.pi / 2, 0.0, 0.0))


def test_a_cycle_with_a_lying_cylinder_turns_grasps_from_above_on_at_once() -> None:
    """Level grasps of a knocked-over cylinder and its upright neighbour touch each
    other from every side: no re-sample breaks that cycle, so no reset is spent on it."""
    result, events = _run(LyingBlocksEachOther(), horizon=4)
    assert result.status == "succeeded", result.message
    replans = [m for k, m in events if k == "replan"]
    resort = next(i for i, m in enumerate(replans) if "last resort" in m)
    assert "one of them lying" in replans[resort]
    assert not any("reset" in m or "form a cycle" in m for m in replans[:resort])
    # Upright, the same cycle is broken and reset first (the paper's grasps longer).
    _, upright = _run(BlockEachOther(), horizon=4)
    assert any("form a cycle" in m for k, m in upright if k == "replan")


def test_a_set_down_with_nobody_to_blame_is_learned_as_cannot_stack() -> None:
    from proto.messages import WorldState
    from services.executive.knowledge import Knowledge

    scene = load_scene("non_monotonic/8_cylinders")
    world = WorldState(scene=scene, q=Q)
    out_of_reach = Failure(
        action_index=1,
        action=Action(name="stack", args=["object_7", "surface_11"]),
        reason="no_placement",
        obstructors=[],
        target="surface_11",
    )
    kb = Knowledge()
    assert [str(f) for f in kb.learn(out_of_reach, world)] == ["(cannotStack object_7 surface_11)"]
    assert kb.learn(out_of_reach, world) == []  # known already: a retry, not news
    kb.executed(Action(name="unstack", args=["object_7", "surface_15"]))
    assert len(kb.facts) == 1  # not undone by lifting the object
    # On the open table nothing is learned: the placement is drawn again instead.
    on_table = out_of_reach.model_copy(
        update={"action": Action(name="place", args=["object_7", "table"]), "target": "table"}
    )
    assert Knowledge().learn(on_table, world) == []


def test_a_dead_end_names_the_objects_on_no_surface() -> None:
    from proto.messages import WorldState
    from services.executive.loop import _unsupported

    world = WorldState(scene=SCENE, q=Q)
    assert _unsupported(world) == ""
    fallen = SCENE.model_copy(deep=True)
    fallen.object("object_3").pose = Pose(xyz=(0.36, -1.68, -0.74))  # on the floor
    message = _unsupported(WorldState(scene=fallen, q=Q))
    assert message == "; on no surface: object_3 at (0.36, -1.68, -0.74)"


class _SlowWorld(ScriptedWorld):
    """Reasoning takes 20 ms of wall time a call, executing 20 ms more."""

    def check(self, req: CheckRequest) -> CheckReply:
        time.sleep(0.02)
        return super().check(req)

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        time.sleep(0.02)
        return super().execute(req)


def test_the_time_bound_is_on_planning_and_a_wall_bound_ends_any_run() -> None:
    """The paper's Table 1 bounds planning time; the wall time is bounded too, so that
    a run whose simulator crawls still ends (docs/decisions/0025)."""
    result, _ = _run(_SlowWorld(), horizon=4, time_limit_s=0.03)
    assert result.status == "failed" and "planning time limit" in result.message
    assert result.timing.reasoning_s > 0.03
    # Planning within its bound, the wall time not: ended by the wall bound.
    result, _ = _run(_SlowWorld(), horizon=4, time_limit_s=600.0, wall_limit_s=0.05)
    assert result.status == "failed" and "wall time limit" in result.message
    # Both bounds wide: the same world succeeds.
    assert _run(_SlowWorld(), horizon=4)[0].status == "succeeded"


class SlowToCheck(ScriptedWorld):
    """Every horizon check takes 50 ms of wall time; executing is instant."""

    def check(self, req: CheckRequest) -> CheckReply:
        time.sleep(0.05)
        return super().check(req)


def test_robot_idle_time_is_the_wait_between_executions() -> None:
    """The robot waits for every check before the action it precedes: the idle time
    covers those checks and never exceeds the wall time up to the last action."""
    world = SlowToCheck()
    result, _ = _run(world)
    checks = len(world.check_requests)
    assert result.status == "succeeded" and checks >= len(result.actions) >= 3
    t = result.timing
    assert t.robot_idle_s >= 0.05 * checks
    assert t.robot_idle_s <= t.wall_s
    assert t.reasoning_s <= t.robot_idle_s


def test_every_event_carries_the_time_split_so_far() -> None:
    """The live views draw the split from the events: it is there on each, and the
    robot time it reports grows with each execution up to the result's."""
    spent: list[tuple[EventKind, dict[str, float]]] = []
    run = Run(
        "r",
        SCENE,
        RunSettings(horizon=4),
        ScriptedWorld(),
        lambda kind, _msg, _it, data: spent.append((kind, data["spent"])),
    )
    result = run.run()
    assert result.status == "succeeded"
    robot = [s["execution_s"] for k, s in spent if k == "execution"]
    assert robot == sorted(robot) and robot[-1] == result.timing.execution_s == 9.0
    assert all(
        set(s) == {"task_planning_s", "reasoning_s", "motion_planning_s", "execution_s"}
        for _, s in spent
    )


def test_a_horizon_check_event_says_where_places_put_objects_and_picks_hold_them() -> None:
    """What the viewer draws over the scene: each feasible binding of the window, a
    place by the object's pose after it, a pick by the object's pose and the grasp."""
    checks: list[dict[str, Any]] = []
    world = ScriptedWorld()
    run = Run(
        "r",
        SCENE,
        RunSettings(horizon=4),
        world,
        lambda kind, _msg, _it, data: checks.append(data) if kind == "horizon_check" else None,
    )
    assert run.run().status == "succeeded"
    for data in checks:
        assert len(data["placements"]) + len(data["grasps"]) == data["feasible"]
        for p in data["placements"]:
            Pose.model_validate(p["pose"])
        for g in data["grasps"]:
            Pose.model_validate(g["object_pose"])
            Pose.model_validate(g["grasp"])
    assert any(d["placements"] for d in checks) and any(d["grasps"] for d in checks)
