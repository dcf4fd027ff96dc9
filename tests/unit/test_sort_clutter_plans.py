"""The Sort Clutter domain solved by real Fast Downward: plans a checker replays step by
step (the base's place, the hand, the tray's capacity, free slots, obstructions), within
the paper's 10 s task-planning bound at 12 cylinders, with few drives."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import pytest

from proto.messages import Action, Fact, PlanRequest, Travel
from services.task_planner import solve
from services.task_planner.problem import build_problem

COLOURS = ("red", "green", "blue", "yellow")
STATIONS = ("table_1", "table_2", "table_3")
CAPACITY = 4


def fact(name: str, *args: str) -> Fact:
    return Fact(name=name, args=list(args))


def sort_request(n: int, obstructs: Sequence[tuple[str, str]] = ()) -> PlanRequest:
    """n cylinders on table_3, each to its own target slot: red and green ones on
    table_1, blue and yellow ones on table_2 (the reference scene's layout)."""
    objects = [f"{c}_{i}" for i in range(n // 4) for c in COLOURS]
    target = {o: o.replace("_", "_target_") for o in objects}
    slot_table = {s: ("table_1" if s.startswith(("red", "green")) else "table_2")
                  for s in target.values()}
    init = [fact("station", s) for s in STATIONS] + [fact("tray", "tray")]
    init += [fact("on", o, "table_3") for o in objects]
    init += [fact("within", s, t) for s, t in slot_table.items()]
    init += [fact("obstructs", a, b) for a, b in obstructs]
    travel = [Travel(source=a, target=b, seconds=7.0) for a in STATIONS for b in STATIONS if a != b]
    travel += [Travel(target=b, seconds=5.0) for b in STATIONS]
    return PlanRequest(
        domain="sort_clutter", objects=objects, surfaces=[*STATIONS, "tray", *target.values()],
        init=init, goal=[fact("on", o, s) for o, s in target.items()],
        tray_capacity=CAPACITY, travel=travel,
    )


@dataclass
class Replay:
    """The domain's rules, written again by hand, to replay a plan against."""

    request: PlanRequest
    on: dict[str, str] = field(default_factory=dict)
    within: dict[str, str] = field(default_factory=dict)
    obstructs: set[tuple[str, str]] = field(default_factory=set)
    obstructs_here: set[tuple[str, str]] = field(default_factory=set)
    out_of_reach: set[str] = field(default_factory=set)
    near: str | None = None
    hand: str | None = None
    taken_at: str | None = None
    tray: set[str] = field(default_factory=set)
    drives: int = 0

    def __post_init__(self) -> None:
        for f in self.request.init:
            if f.name == "on":
                self.on[f.args[0]] = f.args[1]
            elif f.name == "within":
                self.within[f.args[0]] = f.args[1]
            elif f.name == "obstructs":
                self.obstructs.add((f.args[0], f.args[1]))
            elif f.name == "obstructsHere":
                self.obstructs_here.add((f.args[0], f.args[1]))
            elif f.name == "outOfReach":
                self.out_of_reach.add(f.args[0])
            elif f.name == "near":
                self.near = f.args[0]

    def _reachable(self, a: str) -> bool:
        return not any(x == a for _, x in self.obstructs | self.obstructs_here)

    def step(self, action: Action) -> None:
        name, args = action.name, action.args
        if name == "navigate":
            assert self.hand is None, "drives with something in hand"
            assert args[0] in STATIONS
            # From the new pose (another station's, or a re-dock), what was seen
            # blocking from the old pose alone is unknown.
            self.obstructs_here, self.out_of_reach = set(), set()
            self.near, self.drives = args[0], self.drives + 1
        elif name in ("pick", "unstack"):
            a, b = args
            assert self.hand is None and self.on.get(a) == b and self._reachable(a)
            assert a not in self.out_of_reach, f"{a} is out of reach from here"
            assert (b if name == "pick" else self.within[b]) == self.near, "out of the arm's reach"
            del self.on[a]
            self.hand, self.taken_at = a, self.near
            self.obstructs = {(o, x) for o, x in self.obstructs if o != a}
            self.obstructs_here = {(o, x) for o, x in self.obstructs_here if o != a}
        elif name in ("place", "stack"):
            a, b = args
            assert self.hand == a and self._reachable(b)
            assert (b if name == "place" else self.within[b]) == self.near
            if name == "stack":
                assert b not in self.on.values(), f"{b} is taken"
            self.on[a], self.hand = b, None
        elif name == "load":
            assert args[1] == "tray"
            assert self.hand == args[0] and len(self.tray) < CAPACITY, "over the tray's capacity"
            self.tray.add(args[0])
            self.hand = None
        elif name == "unload":
            assert args[1] == "tray"
            assert self.hand is None and args[0] in self.tray
            self.tray.remove(args[0])
            self.hand = args[0]
        else:
            raise AssertionError(f"unknown action {name}")

    def reaches_goal(self) -> bool:
        return all(self.on.get(g.args[0]) == g.args[1] for g in self.request.goal)


def replayed(request: PlanRequest, plan: list[Action]) -> Replay:
    replay = Replay(request)
    for action in plan:
        replay.step(action)
    assert replay.reaches_goal() and replay.hand is None
    return replay


# The drives each size needs at least: one to reach table_3, then one per trip out
# and back; four cylinders a trip, the hand empty while driving.
FEWEST_DRIVES = {4: 3, 8: 4, 12: 7}


@pytest.mark.parametrize("n", [4, 8, 12])
def test_plans_sort_every_cylinder_within_the_bound_with_few_drives(n: int) -> None:
    request = sort_request(n)
    assert request.timeout_s == 10.0  # the paper's task-planning bound
    reply = solve(request)
    assert reply.status == "solved"
    replay = replayed(request, reply.plan)
    # Not the fewest (the search is weighted), but never the greedy search's two
    # drives for every trip (docs/decisions/0036-sort-clutter-domain.md).
    assert FEWEST_DRIVES[n] <= replay.drives <= FEWEST_DRIVES[n] + n // 2


def test_obstructors_are_moved_before_what_they_block_and_the_tray_takes_them() -> None:
    blocks = [("red_0", "green_0"), ("blue_0", "green_0"), ("yellow_1", "red_1")]
    request = sort_request(8, blocks)
    reply = solve(request)
    assert reply.status == "solved"
    replayed(request, reply.plan)  # asserts every obstruction is cleared before a pick


def test_a_full_tray_and_the_base_already_at_a_station_are_read_from_init() -> None:
    request = sort_request(4)
    request.init += [fact("near", "table_1")]
    problem = build_problem(request).problem
    assert "(near table_1)" in problem and "(lost)" not in problem
    loaded = [fact("loaded", o) for o in request.objects]
    over = request.model_copy(update={"init": request.init + loaded, "tray_capacity": 3})
    with pytest.raises(ValueError, match="^init: 4 objects loaded, over tray_capacity 3"):
        build_problem(over)


def test_travel_costs_are_integral_deciseconds_and_bad_stations_are_named() -> None:
    request = sort_request(4)
    problem = build_problem(request).problem
    assert "(= (travel table_1 table_2) 70)" in problem and "(= (approach table_3) 50)" in problem
    bad = request.model_copy(update={"travel": [Travel(source="red_target_0", target="table_1",
                                                         seconds=1.0)]})
    with pytest.raises(ValueError, match=r"^travel\[0\].source: 'red_target_0' is not a station"):
        build_problem(bad)


def test_near_takes_a_station_only() -> None:
    request = sort_request(4)
    request.init.append(fact("near", "red_target_0"))
    with pytest.raises(ValueError, match=r"^init\[\d+\].args\[0\]: 'red_target_0' is not in"):
        build_problem(request)


def test_a_cycle_of_obstructions_at_the_station_is_left_by_re_docking() -> None:
    """From where the base stands, red_0 blocks green_0 and green_0 blocks red_0: no
    order of picks helps, a new base pose at the same table does."""
    request = sort_request(4)
    # Blue and yellow are sorted already: only red_0 and green_0 stand on table_3.
    sorted_ = {"blue_0": "blue_target_0", "yellow_0": "yellow_target_0"}
    request.init = [f for f in request.init
                    if not (f.name == "on" and f.args[0] in sorted_)]
    request.init += [fact("on", o, s) for o, s in sorted_.items()]
    request.init += [fact("near", "table_3"), fact("obstructsHere", "red_0", "green_0"),
                     fact("obstructsHere", "green_0", "red_0")]
    reply = solve(request)
    assert reply.status == "solved"
    assert reply.plan[0] == Action(name="navigate", args=["table_3"])
    replayed(request, reply.plan)


def test_an_object_out_of_reach_from_where_the_base_stands_is_picked_after_a_re_dock(
) -> None:
    """No grasp of red_0 reaches from where the base stands at table_3: the plan moves
    the base at that table (a re-dock) before it picks red_0."""
    request = sort_request(4)
    # Only red_0 is left on table_3.
    sorted_ = {"blue_0": "blue_target_0", "yellow_0": "yellow_target_0",
               "green_0": "green_target_0"}
    request.init = [f for f in request.init
                    if not (f.name == "on" and f.args[0] in sorted_)]
    request.init += [fact("on", o, s) for o, s in sorted_.items()]
    request.init += [fact("near", "table_3"), fact("outOfReach", "red_0")]
    reply = solve(request)
    assert reply.status == "solved"
    assert reply.plan[:2] == [Action(name="navigate", args=["table_3"]),
                              Action(name="pick", args=["red_0", "table_3"])]
    replayed(request, reply.plan)  # never picks red_0 from the pose it is out of reach from


def test_what_blocked_from_every_pose_tried_survives_the_drives() -> None:
    """obstructs(o, x) was seen from every base pose the reasoner tried: no drive makes
    it go away, so o is moved first, whatever the drives."""
    request = sort_request(4, [("red_0", "green_0")])
    request.init.append(fact("near", "table_3"))
    reply = solve(request)
    assert reply.status == "solved"
    replay = replayed(request, reply.plan)  # never picks green_0 while red_0 blocks it
    picks = [a.args[0] for a in reply.plan if a.name == "pick"]
    assert picks.index("red_0") < picks.index("green_0")
    assert replay.drives >= 2
