"""The approach and carry search: a carry first with room around what it carries
(clearance.py) within a budget of checks (MotionPlannerOptions.roomy_carry_checks: a
bound in checks, not seconds, so a seeded run takes the same carry on a busy machine as
on a quiet one; docs/decisions/0012-carry-clearance.md), then as tightly as the
obstacles' margin allows; each search tries over the top (overhead.py) where the
straight move is blocked, else RRT-Connect attempts, each with its own seed."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from functools import partial

import numpy as np

from services.geometry.analytic_ik import make_ik
from services.geometry.ik import InverseKinematics
from services.geometry.lift import clear_tool_z, highest_top
from services.geometry.timing import segment_duration
from services.geometry.transforms import pose_to_se3
from services.motion_planner import clearance as room
from services.motion_planner import rrt
from services.motion_planner.overhead import over_the_top
from services.motion_planner.segments import ActionSegments, Segment
from services.motion_planner.smoothing import SegmentCost, Vector, segment_is_valid, shortcut


class Search(ActionSegments):
    """The search for the approach (or the carry) from the start to pre_q."""

    def _approach(self, seg: Segment) -> tuple[rrt.PlanOutcome, Segment]:
        """The search's outcome, and the segment it was found in (its blend must keep
        the same room around a carry)."""
        cost = partial(
            segment_duration,
            max_velocity=self.robot.max_velocity,
            max_acceleration=self.robot.max_acceleration,
        )
        held, opts = self.request.state.held, self.options
        if held is not None:
            roomy = replace(
                seg,
                clearance=room.CarryClearance(
                    seg.world, self.scene.objects, held, (self.start, self.pre),
                    clearance=opts.carry_clearance,
                    column_radius=opts.column_radius,
                ),
            )
            found = self._search(
                roomy,
                cost,
                opts.roomy_carry_attempts,
                self.request.timeout_s,
                check_budget=opts.roomy_carry_checks,
            )
            if found.path is not None:
                return found, roomy
        return (
            self._search(
                seg, cost, self.request.attempts, self.request.timeout_s,
                check_budget=opts.search_checks,
            ),
            seg,
        )

    def _search(
        self,
        seg: Segment,
        cost: SegmentCost,
        attempts: int,
        timeout_s: float,
        check_budget: int | None = None,
    ) -> rrt.PlanOutcome:
        """Over the top (when the straight move is blocked), else up to `attempts`
        RRT-Connect searches of `timeout_s` (and `check_budget` checks) each."""
        over = self._overhead(seg, cost, timeout_s, check_budget)
        if over is not None:
            self.attempts += 1
            self.approach_waypoints = len(over.path or ())
            return over
        outcome: rrt.PlanOutcome | None = None
        for attempt in range(attempts):
            self.attempts += 1
            outcome = self._solve(
                seg, self.start, self.pre, timeout_s, _attempt_seed(self.request.seed, attempt),
                cost, check_budget,
            )
            self.checks += outcome.validity_checks
            self.rrt_s += outcome.planning_s
            if outcome.path is not None:
                self.approach_waypoints = len(outcome.path)
                break
        assert outcome is not None
        return outcome

    def _overhead(
        self, seg: Segment, cost: SegmentCost, timeout_s: float, check_budget: int | None
    ) -> rrt.PlanOutcome | None:
        """Up, across and down (overhead.py), tried before any search when the straight
        move is blocked; None when the direct move is free or this way is not. The
        search across gets 1/`across_share` of the time and checks of one search."""
        check, step, share = self._counted(seg), self.options.check_step, self.options.across_share
        if segment_is_valid(check, self.start, self.pre, step):
            return None  # the search's own first test takes it
        t0 = time.perf_counter()
        ik = make_ik(
            self.robot, pose_to_se3(self.scene.robot.base), analytic=self.options.analytic_ik
        )
        seed = _attempt_seed(self.request.seed, 0)

        def across(a: Vector, b: Vector) -> list[Vector] | None:
            budget = None if check_budget is None else max(1, check_budget // share)
            out = self._solve(seg, a, b, timeout_s / share, seed, cost, budget)
            self.checks += out.validity_checks
            return out.path

        path = over_the_top(check, ik, self.start, self.pre, self._clear_z(ik), step, across)
        if path is not None:
            rng = np.random.default_rng(seed)
            path = shortcut(path, check, rng, step, self.options.shortcut_iterations, cost)
            path[0], path[-1] = self.start, self.pre
        elapsed = time.perf_counter() - t0
        self.rrt_s += elapsed
        if path is None:
            return None
        return rrt.PlanOutcome(path, "overhead", 0, elapsed, len(path))

    def _solve(
        self,
        seg: Segment,
        a: Vector,
        b: Vector,
        timeout_s: float,
        seed: int,
        cost: SegmentCost,
        check_budget: int | None,
    ) -> rrt.PlanOutcome:
        """One RRT-Connect search a -> b in `seg`, with this call's options."""
        opts = self.options
        return rrt.solve(
            seg.is_valid,
            self.robot.lower,
            self.robot.upper,
            a,
            b,
            timeout_s,
            seed,
            resolution=opts.resolution,
            check_step=opts.check_step,
            shortcut_iterations=opts.shortcut_iterations,
            segment_cost=cost,
            check_budget=check_budget,
            simplify_rounds=opts.simplify_rounds,
        )

    def _clear_z(self, ik: InverseKinematics) -> Callable[[Vector], float]:
        """The tool height at which the hand, and what it holds, clear every object."""
        held = self.request.state.held
        top = highest_top(self.scene.objects, held.object_id if held else None)
        carried = (self.scene.object(held.object_id), pose_to_se3(held.grasp)) if held else None
        return lambda q: clear_tool_z(top, ik.tool_pose(q), carried)


def _attempt_seed(seed: int, attempt: int) -> int:
    return int(np.random.SeedSequence([seed & 0xFFFF_FFFF_FFFF_FFFF, attempt]).generate_state(1)[0])
