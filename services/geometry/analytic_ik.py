"""Closed-form IK of the Panda (`frankik`) and the UR5 (`ur-analytic-ik`), behind the
interface of the damped-least-squares `IkSolver`, which stays the fallback for robots
with no closed form and the cross-check in tests.

Each library solves for its own flange in its own base frame: frankik for
`panda_link8` in `panda_link0`, with the seventh joint as the free parameter (up to 4
solutions per value); ur-analytic-ik for `tool0` in `base` (up to 8). The project's
tool frame and base pose are mapped onto those frames with transforms read from the
Pinocchio model once, and every solution is checked against the joint limits and by
Pinocchio's forward kinematics before it is offered (one that misses the target is
dropped). Solutions are offered nearest first to where the DLS solver starts its
first attempt (the seed turned to face the target), so the branch the arm works in
comes first (docs/decisions/0024-analytic-ik.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from services.geometry.closed_form import (
    WristCircle,
    at_most_a_turn,
    panda_solutions,
    ur5_solutions,
    within_limits,
)
from services.geometry.ik import DEFAULT_OPTIONS, IkOptions, IkSolver, SolvesFromFiltered
from services.geometry.robot import FloatArray, RobotModel


@dataclass(frozen=True)
class AnalyticOptions:
    # The Panda's seventh joint is swept when its value in the seed gives no accepted
    # solution: first this coarse grid over its range (rad apart), nearest to the
    # seed's value first...
    q7_coarse_step: float = 0.3
    # ...then, only if the coarse grid gave no solution at all, this fine one: a pose
    # reachable only over a narrow band of q7 is still found.
    q7_fine_step: float = 0.05
    # A global solve offers at most this many solutions to its `accept` check (a
    # collision check each): the DLS solver's six starts found at most six.
    max_offered: int = 12
    # A local solve (one attempt: a move from a known solution) takes the seed's own q7
    # where its nearest solution moves no joint more than this (rad): a 1 cm tool step
    # moves the joints by a few hundredths...
    local_short_move: float = 0.1
    # ...and else solves q7 values this far apart (rad) within a fine step of the
    # seed's, with the coarse grid.
    local_q7_step: float = 0.01

    def __post_init__(self) -> None:
        for name in ("q7_coarse_step", "q7_fine_step", "local_short_move", "local_q7_step"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0")
        if self.max_offered < 1:
            raise ValueError("max_offered: must be >= 1")


DEFAULT_ANALYTIC = AnalyticOptions()
# A local DLS solve (one attempt, from the seed) draws nothing; it is handed this.
_NO_DRAWS = np.random.default_rng(0)
# Which library solves which robot, and for which of its frames (base, flange).
_FRAMES = {"panda": ("panda_link0", "panda_link8"), "ur5": ("base", "tool0")}


def has_analytic_ik(robot: RobotModel) -> bool:
    return robot.facts.name in _FRAMES


class AnalyticIk(SolvesFromFiltered):
    """Closed-form IK for one robot; owns its Pinocchio Data (one per thread), counts
    its work as `IkSolver` does (`attempts`: solutions offered; `iterations`: library
    calls)."""

    def __init__(
        self,
        robot: RobotModel,
        base: pin.SE3 | None = None,
        options: AnalyticOptions = DEFAULT_ANALYTIC,
    ) -> None:
        if not has_analytic_ik(robot):
            raise ValueError(f"robot: no analytic IK for {robot.facts.name!r}")
        self._robot = robot
        self._options = options
        self._dls = IkSolver(robot, base)  # facing, forward kinematics
        self._data = robot.model.createData()
        self._base = base if base is not None else pin.SE3.Identity()
        self._base_inv = self._base.inverse()
        lib_base, flange = _FRAMES[robot.facts.name]
        model, data = robot.model, self._data
        pin.framesForwardKinematics(model, data, robot.full_q(robot.home, 0.0))
        base_in_model = data.oMf[model.getFrameId(lib_base)]
        flange_pose = data.oMf[model.getFrameId(flange)]
        tool_in_flange = flange_pose.actInv(data.oMf[robot.tool_frame_id])
        # flange target (library base) = base_in_model^-1 * tool target * tool_in_flange^-1
        self._pre = base_in_model.inverse()
        self._post = tool_in_flange.inverse()
        self._library = panda_solutions if robot.facts.name == "panda" else ur5_solutions
        self._one_turn = at_most_a_turn(robot.lower, robot.upper)
        lo, hi = float(robot.lower[-1]), float(robot.upper[-1])
        steps = (options.q7_coarse_step, options.q7_fine_step)
        self._grids = [np.arange(lo, hi + 1e-9, step) for step in steps]
        self._wrist = WristCircle(robot) if robot.facts.name == "panda" else None
        self.calls = 0
        self.attempts = 0
        self.iterations = 0
        self.skipped = 0

    def solve_filtered(
        self,
        target: pin.SE3,
        q_seed: npt.ArrayLike,
        rng: np.random.Generator,
        accept: Callable[[FloatArray], bool] | None,
        options: IkOptions = DEFAULT_OPTIONS,
    ) -> tuple[FloatArray | None, FloatArray | None]:
        """Like `IkSolver.solve_filtered`: the first offered solution `accept` takes,
        and the first it turned down. `rng` is not drawn from: the answer is exact."""
        del rng
        self.calls += 1
        robot = self._robot
        local = self._base_inv * target
        out = local.translation - robot.reach_origin
        if float(out @ out) > robot.reach_radius**2:
            return None, None
        seed = np.asarray(q_seed, dtype=np.float64)
        if seed.shape != (robot.nq,):
            raise ValueError(f"q_seed: expected {robot.nq} arm joint values, got {seed.shape}")
        seed = np.clip(seed, robot.lower, robot.upper)
        rejected: FloatArray | None = None
        for aim in self._aims(local, options):
            flange = np.ascontiguousarray((self._pre * aim * self._post).homogeneous)
            offers = (
                self._local(flange, local, seed, options)
                if options.attempts == 1
                else self._global(flange, local, seed, options)
            )
            offered = False
            for q in offers:
                offered = True
                self.attempts += 1
                if accept is None or accept(q):
                    return q, rejected
                if rejected is None:
                    rejected = q
            if offered:
                break
        return None, rejected

    def _aims(self, target: pin.SE3, options: IkOptions) -> Iterator[pin.SE3]:
        """The target itself; then, where it has no exact solution, the target pulled
        towards the first joint by 0.99 of the position tolerance. At the edge
        of the reach (a slot 0.93 m out) the exact pose lies just beyond the stretched
        arm while one within the tolerance does not, and the DLS descent, which stops
        within the tolerance, takes it; so does this."""
        yield target
        out = target.translation - self._robot.reach_origin
        norm = float(np.linalg.norm(out))
        if norm > 0:
            pull = 0.99 * options.position_tolerance / norm
            yield pin.SE3(target.rotation, target.translation - pull * out)

    def tool_pose(self, q: npt.ArrayLike) -> pin.SE3:
        return self._dls.tool_pose(q)

    # ----------------------------------------------------------------- private

    def _global(
        self, flange: FloatArray, target: pin.SE3, seed: FloatArray, options: IkOptions
    ) -> Iterator[FloatArray]:
        """Solutions on the facing seed's side of the base (the branch the DLS descent
        from it would find), the quickest move from the seed first, stage by stage:
        the seed's q7 (or the nearest feasible one) refined about the best; then, if
        `accept` refused all of those, the rest of the coarse grid, for other elbow
        postures; then, only where nothing had a solution, the fine grid."""
        facing = self._dls.facing(seed, target)
        offered = 0
        for qs in self._stages(flange, seed, facing):
            if not qs.shape[0]:
                continue
            for i in np.argsort(self.cost(qs, seed, facing), kind="stable"):
                if self._hits(qs[i], target, options):
                    yield qs[i]
                    offered += 1
                    if offered >= self._options.max_offered:
                        return

    def _stages(
        self, flange: FloatArray, seed: FloatArray, facing: FloatArray
    ) -> Iterator[FloatArray]:
        """The candidate solutions of each stage (see `_global`), solved as asked for."""
        wrist = self._wrist
        if wrist is None:
            yield self._candidates(flange, facing, [math.nan])
            return
        coarse, fine = self._grids
        q7 = float(seed[6])
        solved = {q7}
        qs = self._candidates(flange, facing, [q7])
        if not qs.shape[0]:
            # The nearest q7 of the coarse grid that has a solution; only those that put
            # the wrist where the elbow can reach it are solved.
            feasible = coarse[wrist.reachable(flange, coarse)]
            for v in feasible[np.argsort(np.abs(feasible - q7), kind="stable")]:
                solved.add(float(v))
                qs = self._candidates(flange, facing, [float(v)])
                if qs.shape[0]:
                    break
        if qs.shape[0]:
            best = float(qs[int(np.argmin(self.cost(qs, seed, facing)))][6])
            around = [best + k * self._options.q7_fine_step for k in (-2, -1, 1, 2)]
            solved.update(around)
            qs = np.concatenate([qs, self._candidates(flange, facing, around)])
            yield qs
            rest = [float(v) for v in coarse[wrist.reachable(flange, coarse)] if v not in solved]
            yield self._candidates(flange, facing, rest)
            return
        feasible = fine[wrist.reachable(flange, fine)]
        for v in feasible[np.argsort(np.abs(feasible - q7), kind="stable")]:
            qs = self._candidates(flange, facing, [float(v)])
            if qs.shape[0]:
                yield qs
                return

    def cost(self, qs: FloatArray, seed: FloatArray, facing: FloatArray) -> FloatArray:
        """The rest-to-rest time proxy of the move from the seed (the slowest joint's
        distance over its speed), plus the distance from the facing seed, which keeps
        the branch the DLS descent would find ahead of one across the base."""
        move = np.max(np.abs(qs - seed) / self._robot.max_velocity, axis=1)
        return np.asarray(move + 0.1 * np.sum((qs - facing) ** 2, axis=1), dtype=np.float64)

    def _around(self, q: FloatArray) -> list[float]:
        """The fine steps about a solution's q7: the grid's 0.3 rad is coarse for a
        posture, and the DLS descent lands anywhere between."""
        step = self._options.q7_fine_step
        return [float(q[6]) + k * step for k in (-3, -2, -1, 1, 2, 3)]

    def _local(
        self, flange: FloatArray, target: pin.SE3, seed: FloatArray, options: IkOptions
    ) -> Iterator[FloatArray]:
        """The solution that moves the joints least from the seed (the largest joint
        move), as the DLS descent from the seed finds. For the Panda: at the seed's
        q7 where that is a short move; else over q7 values finely about the seed's and
        the coarse grid; and where even that is not short, the DLS descent is asked
        too and the shorter kept (near a joint limit or a singularity a grid of q7
        values lands off the short move the descent finds by moving every joint a
        little)."""
        opts = self._options
        best: FloatArray | None = None
        if self._wrist is not None:
            best = self._least_move(flange, target, seed, [float(seed[6])], options)
        if best is None or self._move(best, seed) > opts.local_short_move:
            q7s = [math.nan]
            if self._wrist is not None:
                q7, near = float(seed[6]), opts.local_q7_step
                k_near = round(opts.q7_fine_step / near)
                q7s = [q7 + k * near for k in range(-k_near, k_near + 1)]
                q7s += [float(v) for v in self._grids[0]]
            best = self._shorter(best, self._least_move(flange, target, seed, q7s, options), seed)
        if best is None or self._move(best, seed) > opts.local_short_move:
            q = self._dls.solve(self._dls_target(target), seed, _NO_DRAWS, options)
            best = self._shorter(best, q, seed)
        if best is not None:
            yield best

    def _shorter(
        self, a: FloatArray | None, b: FloatArray | None, seed: FloatArray
    ) -> FloatArray | None:
        if a is None or (b is not None and self._move(b, seed) < self._move(a, seed)):
            return b
        return a

    @staticmethod
    def _move(q: FloatArray, seed: FloatArray) -> float:
        return float(np.max(np.abs(q - seed)))

    def _least_move(
        self, flange: FloatArray, target: pin.SE3, seed: FloatArray, q7s: list[float],
        options: IkOptions,
    ) -> FloatArray | None:
        qs = self._candidates(flange, seed, q7s)
        if not qs.shape[0]:
            return None
        moves = np.max(np.abs(qs - seed), axis=1)
        for i in np.argsort(moves, kind="stable"):
            if self._hits(qs[i], target, options):
                return np.asarray(qs[i], dtype=np.float64)
        return None

    def _dls_target(self, local: pin.SE3) -> pin.SE3:
        """A target in the robot's base frame as the DLS solver takes it (the world)."""
        return self._base * local

    def _candidates(self, flange: FloatArray, near: FloatArray, q7s: list[float]) -> FloatArray:
        """The library's solutions (at the q7 values `q7s` for the Panda) brought within
        the limits; rows of no solution dropped."""
        robot = self._robot
        rows = []
        for q7 in q7s:
            if math.isnan(q7) or robot.lower[6] <= q7 <= robot.upper[6]:
                self.iterations += 1
                rows.append(self._library(flange, q7))
        if not rows:
            return np.empty((0, robot.nq))
        qs: FloatArray = np.concatenate(rows) if len(rows) > 1 else rows[0]
        qs = np.asarray(qs[qs[:, 0] == qs[:, 0]], dtype=np.float64)  # no solution: NaN rows
        if not qs.shape[0]:
            return qs
        qs = within_limits(qs, near, robot.lower, robot.upper, self._one_turn)
        return np.asarray(qs[qs[:, 0] == qs[:, 0]], dtype=np.float64)

    def _hits(self, q: FloatArray, target: pin.SE3, options: IkOptions) -> bool:
        err = pin.log6(self._dls.local_tool_pose(q).actInv(target)).vector
        p, r = err[:3], err[3:]
        return bool(
            p @ p < options.position_tolerance**2 and r @ r < options.rotation_tolerance**2
        )


def make_ik(
    robot: RobotModel, base: pin.SE3 | None = None, analytic: bool = True
) -> IkSolver | AnalyticIk:
    """The robot's closed-form IK where it has one (and `analytic`), else the DLS."""
    if analytic and has_analytic_ik(robot):
        return AnalyticIk(robot, base)
    return IkSolver(robot, base)
