"""What the closed-form IK libraries answer, and the joint-space screens around them:
the Panda's wrist circle (which q7 values can have a solution) and bringing solutions
within the joint limits. Used by `analytic_ik.AnalyticIk`."""

from __future__ import annotations

import math

import frankik
import numpy as np
import numpy.typing as npt
import pinocchio as pin
from ur_analytic_ik import ur5

from services.geometry.robot import FloatArray, RobotModel


class WristCircle:
    """Where the Panda's wrist (joint 6's origin) can be for a flange pose: on a circle
    about the flange axis, its place set by q7; and how far from the shoulder (joint 2's
    origin, fixed) the elbow can put it: a function of q4 alone, sampled over q4's range
    when the model loads. A q7 that puts the wrist outside that range has no solution,
    which one vectorised test tells for a whole grid of q7 values."""

    def __init__(self, robot: RobotModel) -> None:
        model, data = robot.model, robot.model.createData()
        j2, j6, j7 = (model.getJointId(f"panda_joint{i}") for i in (2, 6, 7))
        flange = model.getFrameId("panda_link8")
        q = robot.home.copy()
        q[6] = 0.0
        pin.framesForwardKinematics(model, data, robot.full_q(q, 0.0))
        self._shoulder = data.oMi[j2].translation.copy()
        # joint 6's origin in joint 7's frame at q7 = 0; at q7 it is turned by -q7 about z.
        self._p7 = data.oMi[j7].actInv(data.oMi[j6].translation)
        self._link7_in_flange = data.oMf[flange].actInv(data.oMi[j7])
        distances = []
        for q4 in np.linspace(robot.lower[3], robot.upper[3], 400):
            q[3] = q4
            pin.forwardKinematics(model, data, robot.full_q(q, 0.0))
            distances.append(float(np.linalg.norm(data.oMi[j6].translation - self._shoulder)))
        # Sampled, so widened by a few millimetres: the test must never refuse a q7
        # that has a solution.
        self._near, self._far = min(distances) - 0.005, max(distances) + 0.005

    def reachable(self, flange: FloatArray, q7: FloatArray) -> npt.NDArray[np.bool_]:
        c, s = np.cos(q7), np.sin(q7)
        x, y, z = self._p7
        in7 = np.stack([c * x + s * y, -s * x + c * y, np.full_like(q7, z)])  # Rz(-q7) p7
        m = self._link7_in_flange
        in_flange = m.rotation @ in7 + m.translation[:, None]
        wrist = flange[:3, :3] @ in_flange + flange[:3, 3:4]
        d = np.linalg.norm(wrist - self._shoulder[:, None], axis=0)
        return np.asarray((d >= self._near) & (d <= self._far))


def at_most_a_turn(lower: FloatArray, upper: FloatArray) -> bool:
    """Whether no joint's range spans more than a turn."""
    return bool(np.all(upper - lower <= 2.0 * math.pi + 1e-5))


_TURNS = 2.0 * math.pi * np.array([-1.0, 0.0, 1.0])[:, None, None]


def within_limits(
    qs: FloatArray, near: FloatArray, lower: FloatArray, upper: FloatArray, one_turn: bool
) -> FloatArray:
    """Each row of `qs` with every joint moved by whole turns into the limits (to the
    value nearest `near` where a joint's range spans more than a turn); a row with a
    joint that has no such value becomes NaN. `one_turn`: `at_most_a_turn` of the limits."""
    if one_turn:
        # The libraries answer in (-pi, pi] or within the limits already: at most a
        # rounding of the limits' last digit (the UR5's are +-3.14159) to clip.
        out = np.clip(qs, lower, upper)
        out[(np.abs(out - qs) > 1e-5).any(axis=1)] = np.nan
        return np.asarray(out, dtype=np.float64)
    cand = qs[None, :, :] + _TURNS  # (turn, solution, joint)
    ok = (cand >= lower - 1e-9) & (cand <= upper + 1e-9)
    gap = np.where(ok, np.abs(cand - near), np.inf)
    pick = np.argmin(gap, axis=0)
    out = np.take_along_axis(cand, pick[None], axis=0)[0]
    out = np.clip(out, lower, upper)
    out[~np.isfinite(np.min(gap, axis=0)).all(axis=1)] = np.nan
    return np.asarray(out, dtype=np.float64)


def panda_solutions(flange: FloatArray, q7: float) -> FloatArray:
    rows: FloatArray = np.asarray(frankik.ik_full(flange, None, q7), dtype=np.float64)
    return rows


def ur5_solutions(flange: FloatArray, q7: float) -> FloatArray:
    del q7
    return np.asarray(ur5.inverse_kinematics(flange), dtype=np.float64).reshape(-1, 6)
