"""Inverse kinematics of the tool frame: damped least squares on SE3 (CLIK).

Each attempt iterates q <- clip(q + dq, limits) with dq the damped least-squares step
that shrinks the SE3 error log(oMtool^-1 * target) expressed in the tool frame. Unless
the solve is local (one attempt: the seed only), the attempts start from: the caller's
seed (usually the current configuration) turned about the first joint to face the
target; the seed as it is; the home configuration turned to face the target; then
`attempts - 1` random configurations.

Why the turned seed: a random restart lands on any branch of the arm, and a carry
between branches swings the held object round. It comes in addition to the random
restarts (in place of one, the UR5, whose branches are discrete, lost grasps).

Why it comes first, and home after the seed: from the seed as it is, a target a
quarter turn around the base pulls the descent through the arm's other branches; and
when the seed has its wrist at a joint limit, both it and its turned copy get stuck
there. The home posture, turned, is the branch the arm works in
(docs/decisions/0013-ik-branches-and-reach-check.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from services.geometry.robot import FloatArray, RobotModel


@dataclass(frozen=True)
class IkOptions:
    attempts: int = 4  # the turned seed, then random restarts (plus the seed and home; see above)
    max_iterations: int = 80
    position_tolerance: float = 1e-3  # m
    rotation_tolerance: float = 1e-2  # rad
    damping: float = 1e-3
    max_step: float = 0.8  # rad, per iteration (keeps the linearisation honest)
    # An attempt whose error has not improved by 1 % over this many iterations is stuck
    # (usually at a joint limit) and a restart is cheaper than waiting.
    patience: int = 10

    def __post_init__(self) -> None:
        if self.attempts < 1:
            raise ValueError("attempts: must be >= 1")
        if self.max_iterations < 1:
            raise ValueError("max_iterations: must be >= 1")
        if self.position_tolerance <= 0 or self.rotation_tolerance <= 0:
            raise ValueError("tolerances: must be > 0")


def _linear_solver() -> Callable[[FloatArray, FloatArray], FloatArray]:
    """`numpy.linalg.solve` for one square system, without its argument checks.

    Of its ~8 us on the 6x6 damped system of each IK iteration (numpy 2.4), ~6 go to
    checking and converting the arguments; the gufunc underneath does the work (the
    same LAPACK gesv, so the same result) in ~2 us. It is private, so it is looked up
    defensively and checked once; the public function is the fallback. The system is
    J J^T + damping I, positive definite, so the checks had nothing to catch.
    """
    try:
        from numpy.linalg import _umath_linalg

        gufunc = _umath_linalg.solve1

        def solve(a: FloatArray, b: FloatArray) -> FloatArray:
            return np.asarray(gufunc(a, b, signature="dd->d"))

        a, b = np.eye(2) * 2.0, np.ones(2)
        if np.array_equal(solve(a, b), np.linalg.solve(a, b)):
            return solve
    except (ImportError, AttributeError, TypeError):
        pass

    def checked(a: FloatArray, b: FloatArray) -> FloatArray:
        return np.asarray(np.linalg.solve(a, b), dtype=np.float64)

    return checked


_solve_linear = _linear_solver()
DEFAULT_OPTIONS = IkOptions()
# For a small move from a known solution (approach stand-off, lift): only the seed, so
# the result stays on the seed's branch and the Cartesian move stays short in joints.
LOCAL_OPTIONS = IkOptions(attempts=1, max_iterations=60)


class InverseKinematics(Protocol):
    """What the reasoner and the motion planner ask of an IK solver: the DLS `IkSolver`
    here, or the closed-form `analytic_ik.AnalyticIk`. Counters say how much work it did."""

    calls: int
    attempts: int
    iterations: int
    skipped: int

    def solve(
        self, target: pin.SE3, q_seed: npt.ArrayLike, rng: np.random.Generator,
        options: IkOptions = ...,
    ) -> FloatArray | None: ...

    def solve_filtered(
        self, target: pin.SE3, q_seed: npt.ArrayLike, rng: np.random.Generator,
        accept: Callable[[FloatArray], bool] | None, options: IkOptions = ...,
    ) -> tuple[FloatArray | None, FloatArray | None]: ...

    def tool_pose(self, q: npt.ArrayLike) -> pin.SE3: ...


class SolvesFromFiltered:
    """`solve` for a solver that has `solve_filtered`: the same search, nothing refused."""

    def solve_filtered(
        self, target: pin.SE3, q_seed: npt.ArrayLike, rng: np.random.Generator,
        accept: Callable[[FloatArray], bool] | None, options: IkOptions = DEFAULT_OPTIONS,
    ) -> tuple[FloatArray | None, FloatArray | None]:
        raise NotImplementedError

    def solve(
        self,
        target: pin.SE3,
        q_seed: npt.ArrayLike,
        rng: np.random.Generator,
        options: IkOptions = DEFAULT_OPTIONS,
    ) -> FloatArray | None:
        """An arm q within limits whose tool frame is at `target` (world frame), or None."""
        accepted, _rejected = self.solve_filtered(target, q_seed, rng, None, options)
        return accepted


class IkSolver(SolvesFromFiltered):
    """IK for one robot; owns its pinocchio Data (one per thread) and counts its work."""

    def __init__(self, robot: RobotModel, base: pin.SE3 | None = None) -> None:
        self._robot = robot
        self._data = robot.model.createData()
        self._base_inv = base.inverse() if base is not None else pin.SE3.Identity()
        self._fq = robot.full_q(robot.home, robot.facts.finger_open)
        self._arm_q = np.array(robot.arm_idx_q, dtype=np.intp)
        self._arm_v = list(robot.arm_idx_v)
        self.calls = 0
        self.attempts = 0
        self.iterations = 0
        self.skipped = 0  # calls answered by the wrist's reach alone (`_wrist_reaches`)
        self._azimuth_of: tuple[bytes, float] = (b"", 0.0)
        # How the tool's azimuth about the first joint follows that joint (+1 or -1: the
        # joint's axis points up or down), measured once at home.
        turned = robot.home.copy()
        turned[0] += 0.1
        self._turn_sign = (
            1.0 if _wrap(self._azimuth(turned) - self._azimuth(robot.home)) > 0 else -1.0
        )

    def solve_filtered(
        self,
        target: pin.SE3,
        q_seed: npt.ArrayLike,
        rng: np.random.Generator,
        accept: Callable[[FloatArray], bool] | None,
        options: IkOptions = DEFAULT_OPTIONS,
    ) -> tuple[FloatArray | None, FloatArray | None]:
        """Like `solve`, but a solution `accept` rejects (e.g. one in collision) counts as a
        failed attempt, so the redundancy of the arm gets explored by the restarts.

        Returns (the first accepted solution or None, the first rejected one or None).
        """
        self.calls += 1
        robot = self._robot
        local_target = self._base_inv * target
        if np.linalg.norm(local_target.translation - robot.reach_origin) > robot.reach_radius:
            return None, None
        seed = np.asarray(q_seed, dtype=np.float64)
        if seed.shape != (robot.nq,):
            raise ValueError(f"q_seed: expected {robot.nq} arm joint values, got {seed.shape}")
        if not self._wrist_reaches(local_target, options):
            # Every attempt would fail, after drawing its random restart: drawn here too,
            # the generator moves on as after the full search, so a seeded run takes
            # the same decisions as it would without this shortcut.
            self.skipped += 1
            if options.attempts > 1:
                for _ in range(options.attempts - 1):
                    robot.random_q(rng)
            return None, None
        seed = np.clip(seed, robot.lower, robot.upper)
        rejected: FloatArray | None = None
        for start in self._starts(seed, local_target, rng, options):
            self.attempts += 1
            q = self._descend(local_target, start, options)
            if q is None:
                continue
            if accept is None or accept(q):
                return q, rejected
            if rejected is None:
                rejected = q
        return None, rejected

    def _wrist_reaches(self, target: pin.SE3, options: IkOptions) -> bool:
        """False when the last arm joint, which the tool frame's pose places, would be
        beyond its reach (RobotModel.wrist_radius): a yaw that puts it there is turned
        away for the price of one product instead of every restart's descent
        (docs/decisions/0013-ik-branches-and-reach-check.md)."""
        robot = self._robot
        if robot.wrist_in_tool is None:
            return True
        wrist = target.rotation @ robot.wrist_in_tool + target.translation
        # A solution within the tolerances may put the wrist this much further out.
        slack = options.position_tolerance + options.rotation_tolerance * float(
            np.linalg.norm(robot.wrist_in_tool)
        )
        return bool(np.linalg.norm(wrist - robot.reach_origin) <= robot.wrist_radius + slack)

    def _starts(
        self, seed: FloatArray, target: pin.SE3, rng: np.random.Generator, options: IkOptions
    ) -> Iterator[FloatArray]:
        """Where the attempts start, in order (module docstring); made as they are asked
        for, so a first attempt that succeeds costs no more."""
        if options.attempts == 1:
            yield seed  # a local solve: the seed's neighbourhood only
            return
        yield self.facing(seed, target)
        yield seed
        yield self.facing(self._robot.home, target)
        for _ in range(options.attempts - 1):
            yield self._robot.random_q(rng)

    def _azimuth(self, q: FloatArray) -> float:
        """The tool's direction (rad) seen from the first joint, in the base frame; the
        last answer is kept, as the many targets of one binding share their seed."""
        key = q.tobytes()
        if key == self._azimuth_of[0]:
            return self._azimuth_of[1]
        value = self._azimuth_uncached(q)
        self._azimuth_of = (key, value)
        return value

    def _azimuth_uncached(self, q: FloatArray) -> float:
        robot = self._robot
        self._fq[self._arm_q] = q
        pin.forwardKinematics(robot.model, self._data, self._fq)
        pin.updateFramePlacement(robot.model, self._data, robot.tool_frame_id)
        d = self._data.oMf[robot.tool_frame_id].translation - robot.reach_origin
        return float(np.arctan2(d[1], d[0]))

    def facing(self, q: FloatArray, target: pin.SE3) -> FloatArray:
        """`q` with its first joint turned so the tool faces `target` (base frame)."""
        robot = self._robot
        d = target.translation - robot.reach_origin
        turn = _wrap(float(np.arctan2(d[1], d[0])) - self._azimuth(q)) * self._turn_sign
        out = q.copy()
        for j0 in (q[0] + turn, q[0] + turn - 2 * np.pi, q[0] + turn + 2 * np.pi):
            if robot.lower[0] <= j0 <= robot.upper[0]:
                out[0] = j0
                return out
        out[0] = float(np.clip(q[0] + turn, robot.lower[0], robot.upper[0]))
        return out

    def tool_pose(self, q: npt.ArrayLike) -> pin.SE3:
        """Forward kinematics: the tool frame in the world at arm configuration `q`."""
        return self._base_inv.inverse() * self.local_tool_pose(q)

    def local_tool_pose(self, q: npt.ArrayLike) -> pin.SE3:
        """Forward kinematics: the tool frame in the robot's base frame."""
        robot = self._robot
        self._fq[self._arm_q] = np.asarray(q, dtype=np.float64)
        pin.forwardKinematics(robot.model, self._data, self._fq)
        pin.updateFramePlacement(robot.model, self._data, robot.tool_frame_id)
        return self._data.oMf[robot.tool_frame_id].copy()

    def _descend(self, target: pin.SE3, start: FloatArray, options: IkOptions) -> FloatArray | None:
        robot = self._robot
        model, data, fid = robot.model, self._data, robot.tool_frame_id
        fq = self._fq
        q = start.copy()
        best = np.inf
        since_best = 0
        eye6 = np.eye(6)
        lower, upper = robot.lower, robot.upper
        arm_q, arm_v = self._arm_q, self._arm_v
        for _ in range(options.max_iterations):
            self.iterations += 1
            fq[arm_q] = q
            # The joint Jacobians come with the forward kinematics: one pass for both.
            pin.computeJointJacobians(model, data, fq)
            pin.updateFramePlacement(model, data, fid)
            error_frame = data.oMf[fid].actInv(target)
            err = pin.log6(error_frame).vector
            pos_err = math.sqrt(float(err[:3] @ err[:3]))
            rot_err = math.sqrt(float(err[3:] @ err[3:]))
            if pos_err < options.position_tolerance and rot_err < options.rotation_tolerance:
                return q
            total = pos_err + rot_err
            if total < 0.99 * best:
                best, since_best = total, 0
            else:
                since_best += 1
                if since_best > options.patience:
                    return None
            jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL)[:, arm_v]
            jac = pin.Jlog6(error_frame.inverse()) @ jac
            dq = jac.T @ _solve_linear(jac @ jac.T + options.damping * eye6, err)
            step = float(np.abs(dq).max())
            if step > options.max_step:
                dq *= options.max_step / step
            q = np.minimum(np.maximum(q + dq, lower), upper)
        return None


def _wrap(angle: float) -> float:
    return float((angle + np.pi) % (2 * np.pi) - np.pi)


def solve_ik(
    robot: RobotModel,
    target: pin.SE3,
    q_seed: npt.ArrayLike,
    rng: np.random.Generator,
    options: IkOptions = DEFAULT_OPTIONS,
    base: pin.SE3 | None = None,
) -> FloatArray | None:
    """An arm q within limits with the tool frame at `target` (world frame), or None.

    `base` is the robot base pose in the world (identity when None). Attempts: first
    from `q_seed`, then from random configurations drawn from `rng`.
    """
    return IkSolver(robot, base).solve(target, q_seed, rng, options)
