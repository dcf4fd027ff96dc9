"""The task planner core: PDDL problems from PlanRequests, solved by real Fast Downward."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from proto.messages import Action, Fact, PlanReply, PlanRequest
from services.task_planner import downward, solve
from services.task_planner.problem import build_problem, domain_spec
from services.task_planner.translator import WarmTranslator, warm_translator


def fact(name: str, *args: str) -> Fact:
    return Fact(name=name, args=list(args))


def clutter_request(
    n: int, obstructs: list[tuple[str, str]], *, table: str = "table"
) -> PlanRequest:
    objects = [f"object_{i}" for i in range(n)]
    init = [fact("on", o, table) for o in objects]
    init += [fact("obstructs", a, b) for a, b in obstructs]
    return PlanRequest(
        objects=objects, surfaces=[table], init=init, goal=[fact("inHand", "object_0")]
    )


def index_of(plan: list[Action], name: str, *args: str) -> int:
    return plan.index(Action(name=name, args=list(args)))


# ---------------------------------------------------------------- clutter


def test_blocked_target_obstructors_are_moved_before_what_they_block() -> None:
    blocks = [("object_1", "object_0"), ("object_2", "object_0"), ("object_3", "object_2")]
    reply = solve(clutter_request(6, blocks))

    assert reply.status == "solved"
    plan = reply.plan
    assert plan[-1] == Action(name="pick", args=["object_0", "table"])
    for obstructor, blocked in blocks:
        picked = index_of(plan, "pick", obstructor, "table")
        placed = index_of(plan, "place", obstructor, "table")
        assert picked < placed < index_of(plan, "pick", blocked, "table")
    # Objects nobody asked to move stay put.
    assert all(a.args[0] not in ("object_4", "object_5") for a in plan)
    assert reply.elapsed_s > 0


def test_plan_alternates_pick_and_place_with_one_gripper() -> None:
    reply = solve(clutter_request(5, [("object_1", "object_0"), ("object_2", "object_0")]))
    names = [a.name for a in reply.plan]
    assert names == ["pick", "place"] * ((len(names) - 1) // 2) + ["pick"]


def test_ids_come_back_with_their_original_case() -> None:
    request = PlanRequest(
        objects=["Target", "Blocker_A"],
        surfaces=["MainTable"],
        init=[
            fact("on", "Target", "MainTable"),
            fact("on", "Blocker_A", "MainTable"),
            fact("obstructs", "Blocker_A", "Target"),
        ],
        goal=[fact("inHand", "Target")],
    )
    reply = solve(request)
    assert reply.plan == [
        Action(name="pick", args=["Blocker_A", "MainTable"]),
        Action(name="place", args=["Blocker_A", "MainTable"]),
        Action(name="pick", args=["Target", "MainTable"]),
    ]


def test_object_already_in_hand_is_put_down_first() -> None:
    request = PlanRequest(
        objects=["object_0", "object_1"],
        surfaces=["table"],
        init=[fact("on", "object_0", "table"), fact("inHand", "object_1")],
        goal=[fact("inHand", "object_0")],
    )
    reply = solve(request)
    assert reply.plan == [
        Action(name="place", args=["object_1", "table"]),
        Action(name="pick", args=["object_0", "table"]),
    ]


def test_obstructed_surface_cannot_take_a_placement() -> None:
    # object_2 blocks the only surface, so object_1 can only be put down after
    # object_2 has been lifted, which needs the hand free: no plan exists.
    request = clutter_request(3, [("object_1", "object_0"), ("object_2", "table")])
    request.init.append(fact("obstructs", "object_1", "object_2"))
    assert solve(request).status == "unsolvable"


def test_cyclic_obstruction_is_unsolvable() -> None:
    reply = solve(clutter_request(2, [("object_0", "object_1"), ("object_1", "object_0")]))
    assert reply == PlanReply(status="unsolvable", plan=[], elapsed_s=reply.elapsed_s)


def test_goal_already_true_gives_an_empty_plan() -> None:
    request = PlanRequest(
        objects=["object_0"],
        surfaces=["table"],
        init=[fact("inHand", "object_0")],
        goal=[fact("inHand", "object_0")],
    )
    reply = solve(request)
    assert reply.status == "solved"
    assert reply.plan == []


def test_timeout_is_reported_not_raised() -> None:
    # No translation (the warm server forks, the translator parses) finishes in 1 ms.
    request = clutter_request(10, [("object_1", "object_0")]).model_copy(
        update={"timeout_s": 0.001}
    )
    reply = solve(request)
    assert reply.status == "timeout"
    assert reply.plan == []


def test_concurrent_calls_do_not_share_files() -> None:
    requests = [
        clutter_request(4, [("object_1", "object_0")]),
        clutter_request(4, [("object_2", "object_0"), ("object_3", "object_2")]),
    ]
    with ThreadPoolExecutor(max_workers=2) as pool:
        first, second = pool.map(solve, requests)
    assert [a.args[0] for a in first.plan] == ["object_1", "object_1", "object_0"]
    assert [a.args[0] for a in second.plan] == [
        "object_3", "object_3", "object_2", "object_2", "object_0"
    ]  # fmt: skip


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("init", "goal", "field"),
    [
        ([fact("holding", "object_0")], [fact("inHand", "object_0")], "init[0].name"),
        ([], [fact("in_hand", "object_0")], "goal[0].name"),
        ([fact("on", "object_0", "table")], [fact("inHand", "object_9")], "goal[0].args[0]"),
        ([fact("on", "object_0", "floor")], [fact("inHand", "object_0")], "init[0].args[1]"),
        ([fact("on", "table", "object_0")], [fact("inHand", "object_0")], "init[0].args[0]"),
        ([fact("on", "object_0")], [fact("inHand", "object_0")], "init[0].args"),
        (
            [fact("inHand", "object_0"), fact("inHand", "object_1")],
            [fact("on", "object_0", "table")],
            "init[1]",
        ),
        # leaveClear and slot belong to the non-monotonic domain only.
        ([fact("slot", "table")], [fact("inHand", "object_0")], "init[0].name"),
    ],
)
def test_bad_facts_raise_value_error_naming_the_field(
    init: list[Fact], goal: list[Fact], field: str
) -> None:
    request = PlanRequest(
        objects=["object_0", "object_1"], surfaces=["table"], init=init, goal=goal
    )
    with pytest.raises(ValueError, match=f"^{re.escape(field)}"):
        solve(request)


@pytest.mark.parametrize(
    ("objects", "surfaces", "field"),
    [
        (["object_0", "Object_0"], ["table"], "objects[1]"),
        (["object_0"], ["TABLE", "table"], "surfaces[1]"),
        (["table"], ["table"], "surfaces[0]"),
        (["object 0"], ["table"], "objects[0]"),
        (["object_0"], ["0table"], "surfaces[0]"),
    ],
)
def test_bad_ids_raise_value_error_naming_the_field(
    objects: list[str], surfaces: list[str], field: str
) -> None:
    request = PlanRequest(objects=objects, surfaces=surfaces, init=[], goal=[])
    with pytest.raises(ValueError, match=f"^{re.escape(field)}:"):
        build_problem(request)


def test_domain_without_a_pddl_file_is_rejected() -> None:
    with pytest.raises(ValueError, match="^domain: no PDDL domain for 'kitchen'"):
        domain_spec("kitchen")


# ---------------------------------------------------------------- Fast Downward wrapper


def test_parse_plan_reads_steps_and_skips_comments() -> None:
    text = "(pick object_1 table)\n(PLACE Object_1 TABLE)\n; cost = 2 (unit cost)\n"
    assert downward.parse_plan(text) == [
        downward.PlanStep("pick", ("object_1", "table")),
        downward.PlanStep("place", ("object_1", "table")),
    ]
    with pytest.raises(downward.DownwardError, match="line 1"):
        downward.parse_plan("pick object_1 table\n")


def test_malformed_pddl_raises_downward_error() -> None:
    problem = build_problem(clutter_request(2, []))
    with pytest.raises(downward.DownwardError, match="exited with code"):
        downward.run(problem.domain.replace("(:action pick", "(:action"), problem.problem, 10.0)


@pytest.mark.parametrize("which", ["clutter", "non_monotonic"])
def test_the_warm_translator_writes_what_fast_downwards_driver_writes(
    which: str, tmp_path: Path
) -> None:
    """The task the search gets is byte for byte the one the driver's own translator
    process writes, so plans are the driver's (and the same from run to run)."""
    if which == "clutter":
        request = clutter_request(12, [("object_1", "object_0"), ("object_3", "object_1")])
    else:
        knowledge = [fact("obstructs", f"object_{3 + i}", f"surface_{6 + i}") for i in range(3)]
        request = six_cylinders(knowledge)
    problem = build_problem(request)
    (tmp_path / "domain.pddl").write_text(problem.domain)
    (tmp_path / "problem.pddl").write_text(problem.problem)
    files = ["domain.pddl", "problem.pddl"]
    driver = subprocess.run(
        [sys.executable, str(downward.driver_path()), "--sas-file", "driver.sas",
         "--translate", *files],
        cwd=tmp_path, env={**os.environ, "PYTHONHASHSEED": "0"}, capture_output=True,
        check=True,
    )
    assert driver.returncode == 0
    for _ in range(2):  # a second task from the same server starts from the same state
        code = warm_translator().translate(
            tmp_path, [*files, "--sas-file", "warm.sas"], tmp_path / "warm.log",
            downward.MEMORY_BYTES, 30.0,
        )
        assert code == 0
        assert (tmp_path / "warm.sas").read_bytes() == (tmp_path / "driver.sas").read_bytes()


def test_a_translator_server_that_died_is_started_again(tmp_path: Path) -> None:
    problem = build_problem(clutter_request(3, [("object_1", "object_0")]))
    (tmp_path / "domain.pddl").write_text(problem.domain)
    (tmp_path / "problem.pddl").write_text(problem.problem)
    args = ["domain.pddl", "problem.pddl", "--sas-file", "out.sas"]
    translator = WarmTranslator()
    try:
        assert translator.translate(tmp_path, args, tmp_path / "log", 2**31, 30.0) == 0
        server = translator._proc
        assert server is not None
        server.kill()
        server.wait()
        assert translator.translate(tmp_path, args, tmp_path / "log", 2**31, 30.0) == 0
        assert translator._proc is not server
        assert (tmp_path / "out.sas").stat().st_size > 0
    finally:
        translator.close()


def test_problem_text_uses_pddl_names_and_bookkeeping_atoms() -> None:
    problem = build_problem(clutter_request(2, [("object_1", "object_0")]))
    assert "(obstructs object_1 object_0)" in problem.problem
    assert "(hand-empty)" in problem.problem
    assert "(in-hand object_0)" in problem.problem
    assert problem.ids["object_1"] == "object_1"


# ---------------------------------------------------------------- non-monotonic


def simulate_non_monotonic(request: PlanRequest, plan: list[Action]) -> dict[str, str]:
    """Replay `plan` under the domain's rules; returns object -> support at the end."""
    slots = {f.args[0] for f in request.init if f.name == "slot"}
    where = {f.args[0]: f.args[1] for f in request.init if f.name == "on"}
    obstructs = {(f.args[0], f.args[1]) for f in request.init if f.name == "obstructs"}
    leave_clear = {(f.args[0], f.args[1]) for f in request.init if f.name == "leaveClear"}
    held: str | None = None
    for step, action in enumerate(plan):
        a, b = action.args
        assert (b in slots) == (action.name in ("stack", "unstack")), (step, action)
        if action.name in ("pick", "unstack"):
            assert held is None and where.get(a) == b, (step, action)
            assert not any(x == a for _, x in obstructs), (step, action)
            held = a
            del where[a]
            obstructs = {(o, x) for o, x in obstructs if o != a}
            leave_clear = {(s, o) for s, o in leave_clear if o != a}
        else:
            assert held == a, (step, action)
            assert not any(x == b for _, x in obstructs), (step, action)
            if action.name == "stack":
                assert b not in where.values(), (step, action)
                assert not any(s == b for s, _ in leave_clear), (step, action)
            held = None
            where[a] = b
    assert held is None
    return where


def six_cylinders(knowledge: list[Fact]) -> PlanRequest:
    """The 6-cylinder layout: blues 0-2 on slots 3-5 go to 6-8, reds 3-5 on 9-11 go to 0-2."""
    slots = [f"surface_{i}" for i in range(12)]
    init = [fact("slot", s) for s in slots]
    init += [fact("on", f"object_{i}", f"surface_{3 + i}") for i in range(3)]
    init += [fact("on", f"object_{3 + i}", f"surface_{9 + i}") for i in range(3)]
    goal = [fact("on", f"object_{i}", f"surface_{6 + i}") for i in range(3)]
    goal += [fact("on", f"object_{3 + i}", f"surface_{i}") for i in range(3)]
    return PlanRequest(
        domain="non_monotonic",
        objects=[f"object_{i}" for i in range(6)],
        surfaces=["table", *slots],
        init=init + knowledge,
        goal=goal,
    )


def test_six_cylinders_with_learned_blockages() -> None:
    # What the reasoner learns in that layout: each red start blocks a blue goal slot,
    # and a red on its goal slot would block the blue pick next to it.
    knowledge = [fact("obstructs", f"object_{3 + i}", f"surface_{6 + i}") for i in range(3)]
    knowledge += [fact("leaveClear", f"surface_{i}", f"object_{i}") for i in range(3)]
    request = six_cylinders(knowledge)
    reply = solve(request)

    assert reply.status == "solved"
    final = simulate_non_monotonic(request, reply.plan)
    assert final == {g.args[0]: g.args[1] for g in request.goal}
    for i in range(3):
        red, blue = f"object_{3 + i}", f"object_{i}"
        # The blue may only enter its goal once the red has left its start...
        assert index_of(reply.plan, "unstack", red, f"surface_{9 + i}") < index_of(
            reply.plan, "stack", blue, f"surface_{6 + i}"
        )
        # ...and the red may only enter its goal once the blue has been lifted.
        assert index_of(reply.plan, "unstack", blue, f"surface_{3 + i}") < index_of(
            reply.plan, "stack", red, f"surface_{i}"
        )


def test_six_cylinders_without_knowledge_moves_each_object_once() -> None:
    request = six_cylinders([])
    reply = solve(request)
    assert reply.status == "solved"
    assert simulate_non_monotonic(request, reply.plan) == {
        g.args[0]: g.args[1] for g in request.goal
    }
    assert len(reply.plan) == 12


def test_red_object_is_moved_away_and_brought_back() -> None:
    # The red object_1 already stands on its goal slot but blocks the blue object_0;
    # putting it back before the blue is lifted would block the blue again.
    request = PlanRequest(
        domain="non_monotonic",
        objects=["object_0", "object_1"],
        surfaces=["table", "surface_0", "surface_1", "surface_2"],
        init=[
            fact("slot", "surface_0"),
            fact("slot", "surface_1"),
            fact("slot", "surface_2"),
            fact("on", "object_0", "surface_0"),
            fact("on", "object_1", "surface_1"),
            fact("obstructs", "object_1", "object_0"),
            fact("leaveClear", "surface_1", "object_0"),
        ],
        goal=[fact("on", "object_0", "surface_2"), fact("on", "object_1", "surface_1")],
    )
    reply = solve(request)

    assert reply.status == "solved"
    plan = reply.plan
    assert simulate_non_monotonic(request, plan) == {
        "object_0": "surface_2",
        "object_1": "surface_1",
    }
    away = index_of(plan, "unstack", "object_1", "surface_1")
    blue_lifted = index_of(plan, "unstack", "object_0", "surface_0")
    back = index_of(plan, "stack", "object_1", "surface_1")
    assert away < blue_lifted < back
    assert plan[-1] == Action(name="stack", args=["object_1", "surface_1"])


def test_slot_holds_one_object() -> None:
    # Both objects want slot surface_1; the planner cannot put both there.
    request = PlanRequest(
        domain="non_monotonic",
        objects=["object_0", "object_1"],
        surfaces=["table", "surface_0", "surface_1"],
        init=[
            fact("slot", "surface_0"),
            fact("slot", "surface_1"),
            fact("on", "object_0", "surface_0"),
            fact("on", "object_1", "table"),
        ],
        goal=[fact("on", "object_0", "surface_1"), fact("on", "object_1", "surface_1")],
    )
    assert solve(request).status == "unsolvable"


def test_leave_clear_needs_a_slot() -> None:
    request = six_cylinders([fact("leaveClear", "table", "object_0")])
    bad_arg = r"^init\[\d+\]\.args\[0\]: 'table' is not in the surfaces marked slot"
    with pytest.raises(ValueError, match=bad_arg):
        solve(request)


def test_cannot_stack_sends_the_object_to_another_slot() -> None:
    # object_1 must leave surface_1 (it blocks object_0) and has two free slots to
    # go to; the reasoner found none of its set-downs on surface_2 feasible.
    def request(extra: list[Fact]) -> PlanRequest:
        return PlanRequest(
            domain="non_monotonic",
            objects=["object_0", "object_1"],
            surfaces=["surface_0", "surface_1", "surface_2", "surface_3"],
            init=[
                *(fact("slot", f"surface_{k}") for k in range(4)),
                fact("on", "object_0", "surface_0"),
                fact("on", "object_1", "surface_1"),
                fact("obstructs", "object_1", "object_0"),
                *extra,
            ],
            goal=[fact("on", "object_0", "surface_1")],
        )

    learned = solve(request([fact("cannotStack", "object_1", "surface_2")]))
    assert learned.status == "solved"
    assert Action(name="stack", args=["object_1", "surface_2"]) not in learned.plan
    assert Action(name="stack", args=["object_1", "surface_3"]) in learned.plan
    both = [fact("cannotStack", "object_1", f"surface_{k}") for k in (2, 3)]
    around = solve(request(both))  # by way of object_0's slot, once it is free
    assert around.status == "solved"
    assert not any(a.name == "stack" and a.args[0] == "object_1"
                   and a.args[1] in ("surface_2", "surface_3") for a in around.plan)
