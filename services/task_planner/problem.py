"""PDDL text for a `PlanRequest`: the domain file it names and a problem built from it.

Ids keep their case in messages, while PDDL folds case; the problem therefore writes
lowercased ids and keeps a map back to the request's own spelling. Ids that would
collide after folding, or that are not PDDL names, are rejected rather than renamed,
so a PDDL file read while debugging still shows the real ids.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import resources
from typing import Literal

from proto.messages import Fact, PlanRequest

# What an argument position accepts: a movable object, a surface (any support, slots
# included), a slot only, or either an object or a surface.
ArgKind = Literal["object", "surface", "slot", "thing"]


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
    ),
}

_PDDL_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*\Z")


@dataclass(frozen=True)
class PddlProblem:
    domain: str
    problem: str
    ids: dict[str, str]  # lowercased PDDL name -> the id as the request spells it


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
    surfaces: set[str],
    slots: set[str],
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
            "surface": arg in surfaces,
            "slot": arg in slots,
            "thing": arg in objects or arg in surfaces,
        }[kind]
        if not ok:
            where = {
                "object": "objects",
                "surface": "surfaces",
                "slot": "the surfaces marked slot(...) in init",
                "thing": "objects or surfaces",
            }[kind]
            raise ValueError(f"{field}.args[{j}]: {arg!r} is not in {where}")
    return fs


def _atom(fs: FactSpec, args: list[str]) -> str:
    return f"({fs.pddl} {' '.join(a.lower() for a in args)})"


def build_problem(request: PlanRequest) -> PddlProblem:
    """The domain and problem text for `request`; ValueError names any bad field."""
    spec = domain_spec(request.domain)
    seen: dict[str, str] = {}
    _check_ids("objects", request.objects, seen)
    _check_ids("surfaces", request.surfaces, seen)
    objects, surfaces = set(request.objects), set(request.surfaces)

    # Slots first: leaveClear and typing depend on them wherever they appear in init.
    slots: set[str] = set()
    for i, fact in enumerate(request.init):
        if fact.name == "slot" and "slot" in spec.facts:
            _check_fact(f"init[{i}]", fact, spec, objects, surfaces, slots)
            slots.add(fact.args[0])

    init: list[str] = []
    held: str | None = None
    occupied: set[str] = set()
    for i, fact in enumerate(request.init):
        fs = _check_fact(f"init[{i}]", fact, spec, objects, surfaces, slots)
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
    init += [f"(free {s.lower()})" for s in request.surfaces if s in slots and s not in occupied]
    goal: list[str] = []
    for i, fact in enumerate(request.goal):
        fs = _check_fact(f"goal[{i}]", fact, spec, objects, surfaces, slots)
        if fs.static:
            raise ValueError(f"goal[{i}].name: {fact.name!r} is static and cannot be a goal")
        goal.append(_atom(fs, fact.args))

    declared = [f"{o.lower()} - movable" for o in request.objects]
    declared += [f"{s.lower()} - {'slot' if s in slots else 'surface'}" for s in request.surfaces]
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
        "  )))",
    ]
    ids = {ident.lower(): ident for ident in [*request.objects, *request.surfaces]}
    return PddlProblem(domain=domain_text(request.domain), problem="\n".join(lines) + "\n", ids=ids)
