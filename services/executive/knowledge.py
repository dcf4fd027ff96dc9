"""The knowledge base of the RH-TAMP loop: failure predicates learned from the
reasoner and the motion planner, kept true as actions execute."""

from __future__ import annotations

import math

from proto.messages import NAVIGATE, PICK_ACTIONS, PLACE_ACTIONS, Action, Fact, Failure, WorldState
from proto.scene import MovableObject
from services.executive.state import support_of

# m: an object that the predicted window has not touched stands exactly where it was
# observed; one it moves is centimetres away at the least.
MOVED_DISTANCE = 1e-3


# Obstruction facts: seen from every base pose tried, or from where a mobile base stands.
OBSTRUCTIONS = frozenset({"obstructs", "obstructsHere"})
# What a mobile base's next drive forgets: seen from where it stands alone.
SEEN_FROM_HERE = frozenset({"obstructsHere", "outOfReach"})


class Knowledge:
    """The knowledge base of failure predicates, kept true as actions execute."""

    def __init__(self) -> None:
        self._facts: dict[str, Fact] = {}

    @property
    def facts(self) -> list[Fact]:
        return list(self._facts.values())

    def clear(self) -> None:
        self._facts.clear()

    def learn(
        self, failure: Failure, world: WorldState, now: WorldState | None = None,
        from_here: bool = False,
    ) -> list[Fact]:
        """obstructs(o, target) for each obstructor; and where an obstructor stands on a
        slot and blocks an object, leaveClear(slot, target): that slot must stay empty
        until the target has been lifted (the paper's section 5.1.1), or the planner would
        put the obstructor straight back.

        `world` is the predicted state the failing action was checked in; `now` the
        state the task is re-planned from (by default `world`). An obstructor that the
        window's earlier actions move onto a slot (it is in the hand now, or stands
        elsewhere) and that blocks an object there gets leaveClear alone: that says all
        of it, and obstructs(o, target) would be false of where o is now. Where nothing
        else would say it (a set-down it blocks, or o on a table spot, whose binding the
        loop draws again), obstructs(o, target) is learned as before
        (docs/decisions/0021-where-the-window-puts-it.md).

        `from_here`: the failure was seen from where a mobile base stands, not from every
        base pose the reasoner tried near its station; it is learned as
        obstructsHere(o, target), which the base's next drive forgets; an object that no
        grasp reaches from there, with nothing movable to blame, as outOfReach(object),
        which the planner answers with a drive or a re-dock."""
        now = now or world
        blocks = "obstructsHere" if from_here else "obstructs"
        if (
            from_here
            and failure.reason == "unreachable"
            and failure.action.name == "pick"
            and not failure.obstructors
        ):
            return self._add([Fact(name="outOfReach", args=[failure.action.args[0]])])
        holding_now = now.held is not None
        objects = {o.id: o for o in world.scene.objects}
        objects_now = {o.id: o for o in now.scene.objects}
        held_now = now.held.object_id if now.held is not None else None
        slots = {sl.id for s in world.scene.surfaces for sl in s.slots}
        surfaces = {s.id for s in world.scene.surfaces}
        open_surface = failure.target in surfaces and failure.target not in slots
        new: list[Fact] = []
        if open_surface and (failure.reason == "no_placement" or holding_now):
            # obstructs(o, table) forbids every place on the table until o is picked.
            # For a crowded table, picking o needs a place; with an object in the hand,
            # o cannot be picked before it is put down: dead ends both. The placement
            # is drawn afresh on the retry instead.
            return new
        if (
            failure.reason == "no_placement"
            and not failure.obstructors
            and failure.target in slots
            and failure.action.name in PLACE_ACTIONS
        ):
            # Nothing movable is to blame (no IK solution with any grasp the check
            # tried, or only fixed things in the way): another slot, then.
            fact = Fact(name="cannotStack", args=[failure.action.args[0], failure.target])
            if str(fact) not in self._facts:
                self._facts[str(fact)] = fact
                new.append(fact)
            return new
        for o in failure.obstructors:
            if o == failure.target:
                continue
            where = support_of(world.scene, objects[o].pose) if o in objects else None
            facts = []
            if failure.target in objects and where in slots:
                facts.append(Fact(name="leaveClear", args=[str(where), failure.target]))
            if not (facts and (o == held_now or _moved(objects.get(o), objects_now.get(o)))):
                facts.insert(0, Fact(name=blocks, args=[o, failure.target]))
            for f in facts:
                if str(f) not in self._facts:
                    self._facts[str(f)] = f
                    new.append(f)
        return new

    def _add(self, facts: list[Fact]) -> list[Fact]:
        """Learn `facts`; those that were not known yet."""
        new = [f for f in facts if str(f) not in self._facts]
        self._facts.update((str(f), f) for f in new)
        return new

    def break_cycles(self) -> set[str]:
        """Forget obstructions that block each other in a cycle (a obstructs b, b
        obstructs a: no plan can start), returning the objects caught in them. Each
        came from one least-blocked grasp; re-checked with these objects protected,
        the reasoner looks for grasps blocked by others instead."""
        edges: dict[str, set[str]] = {}
        for f in self._facts.values():
            if f.name in OBSTRUCTIONS:
                edges.setdefault(f.args[0], set()).add(f.args[1])
        caught = {n for n in edges if _reaches(edges, n, n)}
        self._facts = {
            k: f
            for k, f in self._facts.items()
            if not (f.name in OBSTRUCTIONS and f.args[0] in caught and f.args[1] in caught)
        }
        return caught

    def executed(self, action: Action) -> None:
        # pick(a, _) negates obstructs(a, *) and leaveClear(*, a) (the domain's effects);
        # keep the KB in step so a later re-plan does not move `a` again for a blockage
        # it no longer causes, nor lift `a` again only to free the slot it kept clear.
        if action.name == NAVIGATE:
            # What was seen blocking from the base's old pose is unknown from its new
            # one (the authors' code cleared obstructions on arrival; the domain's
            # drives do the same); what blocked from every pose tried stays.
            self._facts = {k: f for k, f in self._facts.items() if f.name not in SEEN_FROM_HERE}
        if action.name in PICK_ACTIONS:
            moved = action.args[0]
            self._facts = {
                k: f
                for k, f in self._facts.items()
                if not (
                    (f.name in OBSTRUCTIONS and f.args[0] == moved)
                    or (f.name == "leaveClear" and f.args[1] == moved)
                )
            }


def _moved(then: MovableObject | None, now: MovableObject | None) -> bool:
    """Whether an object stands elsewhere `now` than where the check saw it `then`."""
    if then is None or now is None:
        return False
    return math.dist(then.pose.xyz, now.pose.xyz) > MOVED_DISTANCE


def _reaches(edges: dict[str, set[str]], start: str, goal: str) -> bool:
    seen: set[str] = set()
    todo = list(edges.get(start, ()))
    while todo:
        n = todo.pop()
        if n == goal:
            return True
        if n not in seen:
            seen.add(n)
            todo.extend(edges.get(n, ()))
    return False
