"""PDDL text for a `PlanRequest`: the domain file it names and a problem built from it.

Ids keep their case in messages, while PDDL folds case; the problem therefore writes
lowercased ids and keeps a map back to the request's own spelling. Ids that would
collide after folding, or that are not PDDL names, are rejected rather than renamed,
so a PDDL file read while debugging still shows the real ids.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from importlib import resources
from typing import Literal

from proto.messages import Fact, PlanRequest
from services.task_planner.downward import SEARCH

# What an argument position accepts: a movable object, a surface (any support, slots
# and stations included), a slot only, a station only, or an object or a surface.
ArgKind = Literal["object", "surface", "slot", "station", "thing"]


@dataclass(frozen=True)
class FactSpec:
    pddl: str
    kinds: tuple[ArgKind, ...]
    static: bool = False  # typing information: accepted in init only, never in a goal


@dataclass(frozen=True)
class DomainSpec:
    file: str
    pddl_name: str
    facts: dict[str, FactSpec]
    # A surface named by a typing fact gets the fact's name as PDDL type; the others
    # get `default_type`.
    typing_facts: tuple[str, ...] = ()
    default_type: str = "surface"
    search: str = SEARCH
    # A mobile base's domain: action costs, the tray's fill and the base's place.
    mobile: bool = False
    # How a plan step becomes an action: its name in the shared vocabulary and the
    # PDDL arguments it keeps (all when absent).
    renamed: dict[str, str] = field(default_factory=dict)
    kept_args: dict[str, tuple[int, ...]] = field(default_factory=dict)


_ON = FactSpec("on", ("object", "surface"))
_IN_HAND = FactSpec("in-hand", ("object",))
_OBSTRUCTS = FactSpec("obstructs", ("object", "thing"))

DOMAINS: dict[str, DomainSpec] = {
    "clutter": DomainSpec(
        file="clutter.pddl",
        pddl_name="clutter",
        facts={"on": _ON, "inHand": _IN_HAND, "obstructs": _OBSTRUCTS},
    ),
    "non_monotonic": DomainSpec(
        file="non_monotonic.pddl",
        pddl_name="non-monotonic",
        facts={
            "on": _ON,
            "inHand": _IN_HAND,
            "obstructs": _OBSTRUCTS,
            "leaveClear": FactSpec("leave-clear", ("slot", "object")),
            "cannotStack": FactSpec("cannot-stack", ("object", "slot")),
            # `slot(s)` marks surface s as a one-object slot (stack/unstack); it becomes
            # the PDDL type of s, not an atom.
            "slot": FactSpec("slot", ("surface",), static=True),
        },
        typing_facts=("slot",),
    ),
    "sort_clutter": DomainSpec(
        file="sort_clutter.pddl",
        pddl_name="sort-clutter",
        facts={
            "on": _ON,
            "inHand": _IN_HAND,
            "obstructs": _OBSTRUCTS,
            "obstructsHere": FactSpec("obstructs-here", ("object", "thing")),
            "outOfReach": FactSpec("out-of-reach", ("object",)),
            "near": FactSpec("near", ("station",)),
            "loaded": FactSpec("loaded", ("object",)),
            "within": FactSpec("within", ("slot", "station")),
            # `station(t)` marks surface t as a table the base drives to; every other
            # surface is a one-object slot.
            "station": FactSpec("station", ("surface",), static=True),
            # `tray(r)`: surface r is the base's tray, which load and unload work on.
            "tray": FactSpec("tray", ("surface",), static=True),
        },
        typing_facts=("station", "tray"),
        default_type="slot",
        # Weighted A* (w = 2) on FF without preferred operators: on 4-12 cylinders it
        # needs about half the drives the greedy FF search takes, in under a second
        # (docs/decisions/0036-sort-clutter-domain.md).
        search="eager_wastar([ff()], w=2)",
        mobile=True,
        renamed={"approach": "navigate", "redock": "navigate"},
        # The station a slot lies on, and the tray's counts, are the planner's own.
        kept_args={"navigate": (1,), "approach": (0,), "redock": (0,), "stack": (0, 1),
                   "unstack": (0, 1),
                   "load": (0, 1), "unload": (0, 1)},
    ),
}

# Deciseconds: Fast Downward's action costs are integers. A drive with no estimate in
# the request is priced as this many seconds.
COST_UNIT_S = 0.1
DEFAULT_TRAVEL_S = 10.0

_PDDL_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*\Z")


@dataclass(frozen=True)
class PddlProblem:
    domain: str
    problem: str
    ids: dict[str, str]  # lowercased PDDL name -> the id as the request spells it
    spec: DomainSpec


def domain_spec(domain: str) -> DomainSpec:
    try:
        return DOMAINS[domain]
    except KeyError:
        known = ", ".join(sorted(DOMAINS))
        raise ValueError(f"domain: no PDDL domain for {domain!r} (known: {known})") from None


def domain_text(domain: str) -> str:
    spec = domain_spec(domain)
    return resources.files("services.task_planner").joinpath("pddl", spec.file).read_text()


def _check_ids(field: str, ids: list[str], seen: dict[str, str]) -> None:
    for i, ident in enumerate(ids):
        if not _PDDL_NAME.match(ident):
            raise ValueError(
                f"{field}[{i}]: {ident!r} is not a PDDL name "
                "(a letter, then letters, digits, '_' or '-')"
            )
        folded = ident.lower()
        if folded in seen:
            raise ValueError(
                f"{field}[{i}]: {ident!r} clashes with {seen[folded]!r} (PDDL names ignore case)"
            )
        seen[folded] = f"{field}[{i}]"


def _check_fact(
    field: str,
    fact: Fact,
    spec: DomainSpec,
    objects: set[str],
    types: dict[str, str],
) -> FactSpec:
    fs = spec.facts.get(fact.name)
    if fs is None:
        known = ", ".join(sorted(spec.facts))
        raise ValueError(
            f"{field}.name: unknown fact {fact.name!r} for domain "
            f"{spec.pddl_name!r} (known: {known})"
        )
    if len(fact.args) != len(fs.kinds):
        raise ValueError(
            f"{field}.args: {fact.name} takes {len(fs.kinds)} argument(s), got {len(fact.args)}"
        )
    for j, (arg, kind) in enumerate(zip(fact.args, fs.kinds, strict=True)):
        ok = {
            "object": arg in objects,
            "surface": arg in types,
            "slot": types.get(arg) == "slot",
            "station": types.get(arg) == "station",
            "thing": arg in objects or arg in types,
        }[kind]
        if not ok:
            where = {
                "object": "objects",
                "surface": "surfaces",
                "slot": ("the slots" if spec.default_type == "slot"
                         else "the surfaces marked slot(...) in init"),
                "station": "the surfaces marked station(...) in init",
                "thing": "objects or surfaces",
            }[kind]
            raise ValueError(f"{field}.args[{j}]: {arg!r} is not in {where}")
    return fs


def _atom(fs: FactSpec, args: list[str]) -> str:
    return f"({fs.pddl} {' '.join(a.lower() for a in args)})"


def _surface_types(request: PlanRequest, spec: DomainSpec, objects: set[str]) -> dict[str, str]:
    """Each surface's PDDL type: its typing fact's name if init marks it, else the
    domain's default (checked before any other fact: they depend on it)."""
    types = dict.fromkeys(request.surfaces, spec.default_type)
    untyped = dict.fromkeys(request.surfaces, "surface")
    for i, fact in enumerate(request.init):
        if fact.name in spec.typing_facts:
            _check_fact(f"init[{i}]", fact, spec, objects, untyped)
            types[fact.args[0]] = fact.name
    return types


def _mobile_atoms(request: PlanRequest, types: dict[str, str]) -> list[str]:
    """The bookkeeping of a mobile base's domain: where the base is, the tray's fill,
    the drives' costs (see the domain file). The init facts are checked already."""

    def args(name: str) -> list[str]:
        # dict.fromkeys: a fact repeated in the request counts once.
        return list(dict.fromkeys(f.args[0].lower() for f in request.init if f.name == name))

    stations = [s for s in request.surfaces if types[s] == "station"]
    near = args("near")
    atoms = [] if near else ["(lost)"]
    # What the hand holds was taken where the base stands.
    atoms += [f"(taken-at {a} {t})" for a in args("inHand") for t in near]
    loaded = len(args("loaded"))
    if loaded > request.tray_capacity:
        raise ValueError(
            f"init: {loaded} objects loaded, over tray_capacity {request.tray_capacity}"
        )
    atoms.append(f"(tray-count n{loaded})")
    atoms += [f"(succ n{k} n{k + 1})" for k in range(request.tray_capacity)]
    atoms.append("(= (total-cost) 0)")
    given: dict[tuple[str | None, str], float] = {}
    for i, travel in enumerate(request.travel):
        for end, name in (("source", travel.source), ("target", travel.target)):
            if name is not None and types.get(name) != "station":
                raise ValueError(f"travel[{i}].{end}: {name!r} is not a station")
        given[(travel.source, travel.target)] = travel.seconds
    default = max(given.values(), default=DEFAULT_TRAVEL_S)

    def cost(source: str | None, target: str) -> int:
        return math.ceil(given.get((source, target), default) / COST_UNIT_S - 1e-9)

    for b in stations:
        atoms.append(f"(= (approach {b.lower()}) {cost(None, b)})")
        atoms += [f"(= (travel {a.lower()} {b.lower()}) {cost(a, b)})" for a in stations]
    return atoms


def build_problem(request: PlanRequest) -> PddlProblem:
    """The domain and problem text for `request`; ValueError names any bad field."""
    spec = domain_spec(request.domain)
    seen: dict[str, str] = {}
    _check_ids("objects", request.objects, seen)
    _check_ids("surfaces", request.surfaces, seen)
    objects = set(request.objects)
    types = _surface_types(request, spec, objects)

    init: list[str] = []
    held: str | None = None
    occupied: set[str] = set()
    for i, fact in enumerate(request.init):
        fs = _check_fact(f"init[{i}]", fact, spec, objects, types)
        if fact.name == "inHand":
            if held is not None and held != fact.args[0]:
                raise ValueError(
                    f"init[{i}]: inHand({fact.args[0]}) but {held} is already in hand (one gripper)"
                )
            held = fact.args[0]
        elif fact.name == "on":
            occupied.add(fact.args[1])
        if not fs.static:
            init.append(_atom(fs, fact.args))
    # Bookkeeping atoms the domains use instead of negated quantifiers (see the
    # domain files for why).
    if held is None:
        init.append("(hand-empty)")
    init += [f"(free {s.lower()})" for s in request.surfaces
             if types[s] == "slot" and s not in occupied]
    if spec.mobile:
        init += _mobile_atoms(request, types)
    goal: list[str] = []
    for i, fact in enumerate(request.goal):
        fs = _check_fact(f"goal[{i}]", fact, spec, objects, types)
        if fs.static:
            raise ValueError(f"goal[{i}].name: {fact.name!r} is static and cannot be a goal")
        goal.append(_atom(fs, fact.args))

    declared = [f"{o.lower()} - movable" for o in request.objects]
    declared += [f"{s.lower()} - {types[s]}" for s in request.surfaces]
    if spec.mobile:
        declared += [f"n{k} - count" for k in range(request.tray_capacity + 1)]
    # dict.fromkeys: drop repeated facts but keep the request's order (determinism).
    lines = [
        "(define (problem request)",
        f"  (:domain {spec.pddl_name})",
        "  (:objects",
        *(f"    {d}" for d in declared),
        "  )",
        "  (:init",
        *(f"    {a}" for a in dict.fromkeys(init)),
        "  )",
        "  (:goal (and",
        *(f"    {a}" for a in dict.fromkeys(goal)),
        "  ))",
        *(["  (:metric minimize (total-cost))"] if spec.mobile else []),
        ")",
    ]
    ids = {ident.lower(): ident for ident in [*request.objects, *request.surfaces]}
    return PddlProblem(domain=domain_text(request.domain), problem="\n".join(lines) + "\n",
                       ids=ids, spec=spec)
