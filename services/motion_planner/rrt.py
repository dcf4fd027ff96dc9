"""Collision-free joint paths with OMPL's RRT-Connect (ompl 2.0 nanobind bindings).

OMPL searches with its discrete motion checker at `resolution` x the space's maximum
extent (OMPL's own convention); the path it returns is then simplified and re-checked
here at a fixed per-joint step (`check_step`), and a path is returned only if every
interpolated state passes. Why these values: MotionPlannerOptions.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal, TypeVar

import numpy as np
import ompl.base as ob
import ompl.geometric as og
import ompl.util as ou
from numpy.typing import ArrayLike

from services.motion_planner.options import DEFAULT_OPTIONS
from services.motion_planner.smoothing import (
    SegmentCost,
    Validity,
    Vector,
    drop_redundant_waypoints,
    euclidean_cost,
    path_is_valid,
    segment_is_valid,
    shortcut,
)

# The defaults of `solve` and `plan_path` are the planner's (MotionPlannerOptions).
_DEFAULTS = DEFAULT_OPTIONS

T = TypeVar("T")

PlanStatus = Literal[
    "direct", "solved", "overhead", "invalid_start", "invalid_goal", "timeout", "unverified"
]

# OMPL seeds every new RNG from one process-wide seed generator. Re-seeding it before each
# query and building the planner under this lock makes a query's samples depend on its
# seed only, not on what other threads or earlier queries did.
_OMPL_LOCK = threading.Lock()


@dataclass(frozen=True)
class PlanOutcome:
    path: list[Vector] | None
    status: PlanStatus
    validity_checks: int
    planning_s: float
    raw_waypoints: int = 0
    message: str = ""
    searches: int = 0  # RRT-Connect runs (more than one after a failed dense check)

    @property
    def ok(self) -> bool:
        return self.path is not None


def plan_path(
    is_valid: Validity,
    lower: ArrayLike,
    upper: ArrayLike,
    start: ArrayLike,
    goal: ArrayLike,
    timeout_s: float,
    seed: int,
    resolution: float = _DEFAULTS.resolution,
    check_step: float = _DEFAULTS.check_step,
    segment_cost: SegmentCost = euclidean_cost,
) -> list[Vector] | None:
    """A path start -> goal valid at every `check_step`, or None."""
    return solve(
        is_valid, lower, upper, start, goal, timeout_s, seed, resolution, check_step,
        segment_cost=segment_cost,
    ).path


def solve(
    is_valid: Validity,
    lower: ArrayLike,
    upper: ArrayLike,
    start: ArrayLike,
    goal: ArrayLike,
    timeout_s: float,
    seed: int,
    resolution: float = _DEFAULTS.resolution,
    check_step: float = _DEFAULTS.check_step,
    shortcut_iterations: int = _DEFAULTS.shortcut_iterations,
    segment_cost: SegmentCost = euclidean_cost,
    check_budget: int | None = None,
    simplify_rounds: int = _DEFAULTS.simplify_rounds,
) -> PlanOutcome:
    """Plan with RRT-Connect, simplify (`simplify_rounds` of OMPL's vertex reduction),
    verify densely at `check_step`, shortcut; report how it went.

    The search ends at `timeout_s` of wall time, or once it has made `check_budget`
    validity checks. A bound in checks ends at the same sample however busy the
    machine is, so a seeded query gives the same path under load as on a quiet
    machine (while the wall bound is not reached first).
    """
    lo, hi, q0, q1 = _check_inputs(lower, upper, start, goal)
    if not timeout_s > 0:
        raise ValueError(f"timeout_s: must be > 0, got {timeout_s}")
    if check_budget is not None and check_budget < 1:
        raise ValueError(f"check_budget: must be >= 1, got {check_budget}")
    if not 0 < resolution <= 1:
        raise ValueError(f"resolution: must be in (0, 1], got {resolution}")
    if not check_step > 0:
        raise ValueError(f"check_step: must be > 0, got {check_step}")
    if simplify_rounds < 0:
        raise ValueError(f"simplify_rounds: must be >= 0, got {simplify_rounds}")

    t0 = time.perf_counter()
    counter = _CountingValidity(is_valid)

    rounds = 0

    def outcome(path: list[Vector] | None, status: PlanStatus, raw: int = 0, msg: str = "") -> (
        PlanOutcome
    ):
        return PlanOutcome(path, status, counter.calls, time.perf_counter() - t0, raw, msg, rounds)

    if not counter(q0):
        return outcome(None, "invalid_start", msg="the start configuration is invalid")
    if not counter(q1):
        return outcome(None, "invalid_goal", msg="the goal configuration is invalid")
    # Most moves in an uncluttered region need no search at all.
    if segment_is_valid(counter, q0, q1, check_step, skip_start=True):
        return outcome([q0, q1], "direct", 2)

    # A path OMPL accepted at its resolution can still fail the dense check (it slipped
    # past a thin object between two checked states). Then search again at half the
    # resolution, until a path passes or the time is up.
    deadline = t0 + timeout_s
    last_check = None if check_budget is None else counter.calls + check_budget

    def spent() -> bool:
        over_budget = last_check is not None and counter.calls >= last_check
        return over_budget or time.perf_counter() >= deadline

    raw_count = 0
    path: list[Vector] | None = None
    while path is None:
        if rounds > 0 and spent():
            return outcome(None, "unverified", raw_count,
                           f"no path found passed the dense check at {check_step:g} rad")
        found = _rrt_connect(counter, lo, hi, q0, q1, spent,
                             ompl_seed(seed, rounds), resolution / 2**rounds, simplify_rounds)
        rounds += 1
        if found is None:
            if rounds > 1:
                return outcome(None, "unverified", raw_count,
                               f"no path found passed the dense check at {check_step:g} rad")
            bound = f"{timeout_s:g} s" + (
                "" if check_budget is None else f" or {check_budget} checks"
            )
            return outcome(None, "timeout", 0, f"RRT-Connect found no path in {bound}")
        raw, simplified = found
        raw_count = len(raw)
        if path_is_valid(counter, simplified, check_step):
            path = simplified
        elif path_is_valid(counter, raw, check_step):
            path = raw
    rng = np.random.default_rng(seed & 0xFFFF_FFFF_FFFF_FFFF)
    path = shortcut(path, counter, rng, check_step, shortcut_iterations, segment_cost)
    path[0], path[-1] = q0, q1  # exact ends, not interpolation round-off
    return outcome(path, "solved", raw_count)


def _rrt_connect(
    is_valid: Validity,
    lo: Vector,
    hi: Vector,
    q0: Vector,
    q1: Vector,
    spent: Callable[[], bool],
    ompl_seed: int,
    resolution: float,
    simplify_rounds: int,
) -> tuple[list[Vector], list[Vector]] | None:
    """RRT-Connect's raw path and OMPL's vertex-reduced version of it, or None."""
    n = q0.size
    failure: list[BaseException] = []

    def check(state: Any) -> bool:
        if failure:
            return False
        try:
            return bool(is_valid(np.array([state[i] for i in range(n)], dtype=np.float64)))
        except BaseException as exc:  # noqa: BLE001 - re-raised below, outside OMPL
            failure.append(exc)
            return False

    def stop() -> bool:
        return bool(failure) or spent()

    def search() -> tuple[list[Vector], list[Vector]] | None:
        space = ob.RealVectorStateSpace(n)
        bounds = ob.RealVectorBounds(n)
        for i in range(n):
            bounds.setLow(i, float(lo[i]))
            bounds.setHigh(i, float(hi[i]))
        space.setBounds(bounds)
        setup = og.SimpleSetup(space)
        setup.setStateValidityChecker(check)
        si = setup.getSpaceInformation()
        si.setStateValidityCheckingResolution(resolution)
        setup.setPlanner(og.RRTConnect(si))
        setup.setStartAndGoalStates(_state(space, q0), _state(space, q1))
        setup.solve(ob.PlannerTerminationCondition(stop))
        if failure:
            raise failure[0]
        if not setup.haveExactSolutionPath():
            return None
        solution = setup.getSolutionPath()
        raw = _states(solution, n)
        reduced = og.PathGeometric(solution)
        # Vertex reduction and collapsing only: OMPL's B-spline smoothing would add
        # many vertices, and the trajectory stops at every vertex.
        simplifier = og.PathSimplifier(si)
        for _ in range(simplify_rounds):
            if not simplifier.reduceVertices(reduced):
                break
        simplifier.collapseCloseVertices(reduced)
        if failure:
            raise failure[0]
        return raw, _states(reduced, n)

    found = ompl_query(ompl_seed, search)
    if found is None:
        return None
    raw, simplified = found
    return raw, drop_redundant_waypoints(simplified)


def ompl_query(ompl_seed: int, search: Callable[[], T]) -> T:
    """`search()` run under the process-wide OMPL lock with OMPL's seed set first, so
    the samples it draws depend on `ompl_seed` alone (a positive 31-bit int)."""
    with _OMPL_LOCK:
        level = ou.getLogLevel()
        ou.setLogLevel(ou.LOG_WARN)
        try:
            # OMPL logs an error when the seed changes after RNGs exist; the reseed is
            # what we want, so that one message is silenced.
            ou.noOutputHandler()
            try:
                ou.RNG.setSeed(ompl_seed)
            finally:
                ou.restorePreviousOutputHandler()
            return search()
        finally:
            ou.setLogLevel(level)


def _state(space: ob.RealVectorStateSpace, q: Vector) -> Any:
    s = space.allocState()
    for i, v in enumerate(q):
        s[i] = float(v)  # copyFromReals crashes in ompl 2.0.1: set each value
    return s


def _states(path: og.PathGeometric, n: int) -> list[Vector]:
    out = []
    for k in range(path.getStateCount()):
        s = path.getState(k)
        out.append(np.array([s[i] for i in range(n)], dtype=np.float64))
    return out


def ompl_seed(seed: int, round_: int = 0) -> int:
    """A positive 31-bit seed for OMPL (0 is not accepted), derived from any int."""
    word = int(np.random.SeedSequence([seed & 0xFFFF_FFFF_FFFF_FFFF, round_]).generate_state(1)[0])
    return word % (2**31 - 1) + 1


class _CountingValidity:
    def __init__(self, fn: Callable[[Vector], bool]) -> None:
        self.fn = fn
        self.calls = 0

    def __call__(self, q: Vector) -> bool:
        self.calls += 1
        return bool(self.fn(q))


def _check_inputs(
    lower: ArrayLike, upper: ArrayLike, start: ArrayLike, goal: ArrayLike
) -> tuple[Vector, Vector, Vector, Vector]:
    arrays: dict[str, Vector] = {}
    for name, value in (("lower", lower), ("upper", upper), ("start", start), ("goal", goal)):
        a = np.asarray(value, dtype=np.float64)
        if a.ndim != 1 or a.size == 0:
            raise ValueError(f"{name}: expected a non-empty 1-D vector, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name}: every value must be finite")
        arrays[name] = a
    n = arrays["lower"].size
    for name, a in arrays.items():
        if a.size != n:
            raise ValueError(f"{name}: expected {n} values, got {a.size}")
    lo, hi = arrays["lower"], arrays["upper"]
    if np.any(lo >= hi):
        j = int(np.argmax(lo >= hi))
        raise ValueError(f"lower/upper: joint {j} has lower {lo[j]:g} >= upper {hi[j]:g}")
    for name in ("start", "goal"):
        q = arrays[name]
        out = (q < lo) | (q > hi)
        if np.any(out):
            j = int(np.argmax(out))
            raise ValueError(
                f"{name}: joint {j} = {q[j]:g} is outside [{lo[j]:g}, {hi[j]:g}]"
            )
    return lo, hi, arrays["start"], arrays["goal"]
