"""Execution (`Execution`): an action executed and observed, a place carried in two
legs with a look at the grasp between and its set-down bound again if the object turned
in the hand, and the observed world compared with the expected one."""

from __future__ import annotations

import math

from proto.messages import (
    PICK_ACTIONS,
    PLACE_ACTIONS,
    ActionGeometry,
    CheckRequest,
    ExecuteRequest,
    MotionReply,
    Trajectory,
    WorldState,
)
from services.executive.recovery import Recovery
from services.executive.state import mismatches
from services.geometry.poses import LIFT_HEIGHT, axis_tilt

EMPTY_TRAJECTORY = Trajectory(t=[], q=[])


class Execution(Recovery):
    """Execution of bound, motion-planned actions (a part of `Run`)."""

    def _execute(
        self, world: WorldState, g: ActionGeometry, m: MotionReply
    ) -> tuple[WorldState, ActionGeometry]:
        """Execute one action and observe: the observed world, and the geometry that
        was executed (a place may be re-bound on the way, see `_carry`)."""
        assert m.approach and m.engage and m.retreat
        duration = 0.0
        approach = m.approach
        if g.action.name in PLACE_ACTIONS and self.settings.check_grasp_before_release:
            carried = self._carry(g, m)
            if carried is None:  # the object left the hand on the way, or was kept in it
                return self._observe(), g
            g, m, approach, duration = carried
            assert m.engage and m.retreat
        req = ExecuteRequest(
            run_id=self.run_id,
            action=g.action,
            object_id=g.object_id,
            gripper="close" if g.action.name in PICK_ACTIONS else "open",
            approach=approach,
            engage=m.engage,
            retreat=m.retreat,
            drive=m.drive,
        )
        reply = self._execute_call(req)
        duration += reply.duration_s
        self.actions.append(str(g.action))
        self.emit(
            "execution",
            f"{g.action} done in {duration:.2f} s (robot time)",
            action=str(g.action),
            duration_s=duration,
            holding=reply.holding,
        )
        for p in reply.perturbations:
            self.perturbations += 1
            self.emit("perturbation", p)
        # The binding is spent: kept, it would be the hint of the next move of the same
        # object and put it back where it stood in the way
        # (docs/decisions/0005-key-space-and-stateless-workers.md).
        self.cache.pop(str(g.action), None)
        self.kb.executed(g.action)
        seen = self._observe()
        if g.action.name in PICK_ACTIONS and self._left_behind(g, seen):
            seen = self._let_go(g)
        return seen, g

    def _left_behind(self, g: ActionGeometry, seen: WorldState) -> bool:
        """Whether the hand closed on the object but the lift left it standing where it
        stood: it slid through the fingers (a grasp far off the object's axis, a hand
        placed for a base that docked elsewhere). Carried on like that it drags along
        its support, and no motion starts from there."""
        if seen.held is None or seen.held.object_id != g.object_id:
            return False
        obj = next((o for o in seen.scene.objects if o.id == g.object_id), None)
        if obj is None:
            return False
        rise = float(obj.pose.xyz[2]) - float(g.object_pose.xyz[2])
        return rise < self.settings.lifted_fraction * LIFT_HEIGHT

    def _let_go(self, g: ActionGeometry) -> WorldState:
        """Open the hand where it is (the object stands on its support, held by the
        fingers' tips), and look again: a failed grasp, re-planned from there."""
        self.emit(
            "replan",
            f"{g.object_id} did not come up with the hand: it slid through the fingers, "
            "and is let go of where it stands",
            reason="slipped",
            added=[],
        )
        release = ExecuteRequest(
            run_id=self.run_id,
            action=g.action,
            object_id=g.object_id,
            gripper="open",
            approach=EMPTY_TRAJECTORY,
            engage=EMPTY_TRAJECTORY,
            retreat=EMPTY_TRAJECTORY,
            final=False,
        )
        self._execute_call(release)
        return self._observe()

    def _carry(
        self, g: ActionGeometry, m: MotionReply
    ) -> tuple[ActionGeometry, MotionReply, Trajectory, float] | None:
        """The first leg of a place: carry the object to above its spot and look at
        it in the hand before letting go. A cylinder that pivoted in the grip on the way
        (a few degrees is common) would be set down tilted, and these tip past 8.5
        degrees; past `grasp_drift_tolerance` the place is bound again for the grasp as
        it is now, so the hand tilts to stand the object upright.

        Returns the geometry and motion to finish with, the approach still to run
        (empty unless re-bound) and the carry's duration; None if the object was lost,
        or turned too far to be let go of (`release_drift_limit`)."""
        assert m.approach
        carry = ExecuteRequest(
            run_id=self.run_id,
            action=g.action,
            object_id=g.object_id,
            gripper="close",
            approach=m.approach,
            engage=EMPTY_TRAJECTORY,
            retreat=EMPTY_TRAJECTORY,
            final=False,
        )
        reply = self._execute_call(carry)
        seen = self._observe()
        if seen.held is None or seen.held.object_id != g.object_id:
            return None
        drift = axis_tilt(g.grasp, seen.held.grasp)
        if drift > self.settings.grasp_drift_tolerance:
            rebound = self._rebind_place(seen, g, drift)
            if rebound is not None:
                g2, m2 = rebound
                assert m2.approach
                return g2, m2, m2.approach, reply.duration_s
            if drift > self.settings.release_drift_limit:
                # Set down that tilted, it falls; kept in the hand, it is planned for
                # again from here (the mismatch re-plans)
                # (docs/decisions/0015-look-before-letting-go.md).
                self.emit(
                    "replan",
                    f"{g.object_id} is not let go of: it would stand "
                    f"{math.degrees(drift):.1f} degrees tilted",
                    reason="grasp_drift",
                    added=[],
                )
                return None
        return g, m, EMPTY_TRAJECTORY, reply.duration_s

    def _rebind_place(
        self, seen: WorldState, g: ActionGeometry, drift: float
    ) -> tuple[ActionGeometry, MotionReply] | None:
        req = CheckRequest(
            state=seen,
            actions=[g.action],
            hints=[g],
            seed=self._seed(2),
            protected=sorted(self.protected),
        )
        with self._timed("reasoning_s"):
            checked = self.w.check(req)
        ok = checked.failure is None and bool(checked.geometry)
        # The hand is above the spot already: a binding whose arm posture is far from
        # where the arm is swings the arm round with the object in the hand, so it is
        # not taken (docs/decisions/0015-look-before-letting-go.md).
        near = ok and float(
            max(abs(a - b) for a, b in zip(checked.geometry[0].pre_q, seen.q, strict=True))
        ) <= self.settings.rebind_max_joint_move
        motion = self._motion(seen, checked.geometry[0]) if near else None
        good = motion is not None and motion.status == "ok"
        self.emit(
            "replan",
            f"{g.object_id} turned {math.degrees(drift):.1f} degrees in the hand on the way: "
            + (
                f"{g.action} bound again for the grasp as it is"
                if good
                else ("no new binding" if not ok else "no new binding near the arm")
                + ("; set down as planned" if drift <= self.settings.release_drift_limit else "")
            ),
            reason="grasp_drift",
            added=[],
        )
        if not good:
            return None
        assert motion is not None
        return checked.geometry[0], motion

    def _compare(self, expected: WorldState, seen: WorldState) -> list[str]:
        diff = mismatches(expected, seen, self.settings.tolerance)
        if diff:
            self.mismatches += 1
            exp_held = expected.held.object_id if expected.held else None
            if exp_held is not None and (seen.held is None or seen.held.object_id != exp_held):
                self.grasp_failures += 1
            self.emit("mismatch", "; ".join(diff), differences=diff)
        return diff
