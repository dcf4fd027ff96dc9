"""The tool's straight line: engage and retreat move the tool along a straight line
(IK waypoints solved one from the next) where the straight joint move strays from it,
and such a move is timed in one smooth sweep where its samples stay valid."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from proto.messages import Trajectory
from services.geometry.ik import LOCAL_OPTIONS, IkSolver
from services.geometry.timing import curve_parameterize, time_parameterize
from services.geometry.transforms import pose_to_se3
from services.motion_planner.segments import CHECK_STEP, ActionSegments, Segment
from services.motion_planner.smoothing import Vector, path_is_valid

# Engage and retreat move the tool along a straight line: IK waypoints this far apart
# (m, and rad of the tool's turn), each solved from the one before. A straight line in
# joint space strays from it: measured on non_monotonic/8_cylinders (Panda), by up to
# 28 mm on an engage and 47 mm on a retreat at the edge of the reach, where the open
# fingers have 25 mm on either side of a cylinder: the engage pushed its target off
# centre, and a retreat knocked the cylinder just set down off the table.
LINE_STEP = 0.01
# Where a line at that step loses IK or jumps, it is tried again at finer steps: near
# the stretched arm a small move of the tool is a large one of the joints (measured on
# non_monotonic/8_cylinders' surface_4, Panda: an 8 cm engage moving joint 4 by
# 0.87 rad found no line at 1 cm, one at 5 mm with 0.2 rad between waypoints; its
# straight joint move strayed 49 mm and pushed the cylinder off the table).
LINE_REFINEMENTS = (1, 2, 4)
# Followed only where the straight joint move strays further than this (m) from the
# tool's line: a line takes ~0.3 s longer (it is crossed at the pace of its slowest
# stretch), and most straight moves stray by 1-2 mm.
LINE_TOLERANCE = 0.005
LINE_TURN_STEP = 0.05
# Two waypoints of such a line further apart than this (rad, any joint) mean the IK
# jumped branch; the line is then not used.
LINE_MAX_JUMP = 0.3


class ToolLine(ActionSegments):
    """The straight line of the tool between two joint configurations, and its timing."""

    def _strays(self, a: Vector, b: Vector, samples: int = 10) -> float:
        """How far (m) the tool leaves the straight line between its ends when the
        joints move straight from a to b."""
        ik = self._ik()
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
        for refinement in LINE_REFINEMENTS:
            line = self._tool_line_at(a, b, LINE_STEP / refinement, LINE_TURN_STEP / refinement)
            if line is not None:
                return line
        return None

    def _tool_line_at(
        self, a: Vector, b: Vector, step: float, turn_step: float
    ) -> list[Vector] | None:
        ik = self._ik()
        start, end = ik.tool_pose(a), ik.tool_pose(b)
        distance = float(np.linalg.norm(end.translation - start.translation))
        turn = float(np.linalg.norm(pin.log3(start.rotation.T @ end.rotation)))
        n = max(1, math.ceil(max(distance / step, turn / turn_step)))
        rng = np.random.default_rng(0)  # LOCAL_OPTIONS makes no random restarts
        out = [a]
        for k in range(1, n):
            # Seeded from the straight joint move, each waypoint is that move pulled
            # onto the line: the redundant arm does not drift along its self-motion
            # away from b on the way.
            seed = a + (b - a) * (k / n)
            q = ik.solve(pin.SE3.Interpolate(start, end, k / n), seed, rng, LOCAL_OPTIONS)
            if q is None or float(np.max(np.abs(q - out[-1]))) > LINE_MAX_JUMP:
                return None
            out.append(np.asarray(q, dtype=np.float64))
        if float(np.max(np.abs(b - out[-1]))) > LINE_MAX_JUMP:
            return None
        out.append(b)
        return out

    def _timed_line(self, seg: Segment, line: list[Vector]) -> Trajectory:
        """A straight move in one smooth sweep when its samples are valid (they stray
        from the line by about a millimetre); else stopping at each waypoint, exactly
        on the checked line."""
        scale = self.request.velocity_scale
        vmax, amax = self.robot.max_velocity, self.robot.max_acceleration
        exact = time_parameterize(line, vmax, amax, scale)
        if len(line) < 3:
            return exact
        swept = curve_parameterize(line, vmax, amax, scale)
        samples = [np.asarray(q, dtype=np.float64) for q in swept.q]
        if path_is_valid(self._counted(seg), samples, CHECK_STEP):
            return swept
        return exact

    def _ik(self) -> IkSolver:
        if self._ik_solver is None:
            self._ik_solver = IkSolver(self.robot, pose_to_se3(self.scene.robot.base))
        return self._ik_solver
