"""The tool's straight line: engage and retreat move the tool along a straight line
(IK waypoints solved one from the next) where the straight joint move strays from it,
and such a move is timed in one smooth sweep where its samples stay valid.

At the edge of the reach a straight joint move strays from the tool's line by more than
the open fingers' room beside a cylinder, and pushes it (docs/decisions/0014-straight-
tool-moves.md); the steps, tolerances and refinements are MotionPlannerOptions.line_*.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from proto.messages import Trajectory
from services.geometry.analytic_ik import make_ik
from services.geometry.ik import InverseKinematics
from services.geometry.timing import curve_parameterize, time_parameterize
from services.geometry.transforms import pose_to_se3
from services.motion_planner.segments import ActionSegments, Segment
from services.motion_planner.smoothing import Vector, path_is_valid


class ToolLine(ActionSegments):
    """The straight line of the tool between two joint configurations, and its timing."""

    def _strays(self, a: Vector, b: Vector) -> float:
        """How far (m) the tool leaves the straight line between its ends when the
        joints move straight from a to b (at `line_stray_samples` points)."""
        ik = self._ik()
        samples = self.options.line_stray_samples
        start, end = ik.tool_pose(a).translation, ik.tool_pose(b).translation
        span = end - start
        length2 = float(span @ span)
        worst = 0.0
        for k in range(1, samples):
            p = ik.tool_pose(a + (b - a) * (k / samples)).translation - start
            u = min(1.0, max(0.0, float(p @ span) / length2)) if length2 > 0 else 0.0
            worst = max(worst, float(np.linalg.norm(p - u * span)))
        return worst

    def _tool_line(self, a: Vector, b: Vector) -> list[Vector] | None:
        """Joint waypoints from a to b along which the tool moves in a straight line
        (and turns evenly); None where IK loses the line or jumps at every step tried."""
        opts = self.options
        for refinement in opts.line_refinements:
            line = self._tool_line_at(
                a, b, opts.line_step / refinement, opts.line_turn_step / refinement
            )
            if line is not None:
                return line
        return None

    def _tool_line_at(
        self, a: Vector, b: Vector, step: float, turn_step: float
    ) -> list[Vector] | None:
        ik, max_jump = self._ik(), self.options.line_max_jump
        start, end = ik.tool_pose(a), ik.tool_pose(b)
        distance = float(np.linalg.norm(end.translation - start.translation))
        turn = float(np.linalg.norm(pin.log3(start.rotation.T @ end.rotation)))
        n = max(1, math.ceil(max(distance / step, turn / turn_step)))
        rng = np.random.default_rng(0)  # local IK (line_ik) makes no random restarts
        out = [a]
        for k in range(1, n):
            # Seeded from the straight joint move, each waypoint is that move pulled
            # onto the line: the redundant arm does not drift along its self-motion
            # away from b on the way.
            seed = a + (b - a) * (k / n)
            q = ik.solve(pin.SE3.Interpolate(start, end, k / n), seed, rng, self.options.line_ik)
            if q is None or float(np.max(np.abs(q - out[-1]))) > max_jump:
                return None
            out.append(np.asarray(q, dtype=np.float64))
        if float(np.max(np.abs(b - out[-1]))) > max_jump:
            return None
        out.append(b)
        return out

    def _timed_line(self, seg: Segment, line: list[Vector]) -> Trajectory:
        """A straight move in one smooth sweep when its samples are valid (they stray
        from the line by about a millimetre) and `sweep_lines` is on; else stopping at
        each waypoint, exactly on the checked line."""
        opts, scale = self.options, self.request.velocity_scale
        vmax, amax = self.robot.max_velocity, self.robot.max_acceleration
        exact = time_parameterize(line, vmax, amax, scale, opts.sample_dt)
        if len(line) < 3 or not opts.sweep_lines:
            return exact
        swept = curve_parameterize(line, vmax, amax, scale, opts.sample_dt)
        samples = [np.asarray(q, dtype=np.float64) for q in swept.q]
        if path_is_valid(self._counted(seg), samples, opts.check_step):
            return swept
        return exact

    def _ik(self) -> InverseKinematics:
        if self._ik_solver is None:
            self._ik_solver = make_ik(
                self.robot, pose_to_se3(self.scene.robot.base), analytic=self.options.analytic_ik
            )
        return self._ik_solver
