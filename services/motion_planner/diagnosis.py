"""Failure diagnosis: what blocks a segment (the colliding objects at a pose, or along
the direct move when a search found no path), and the failed reply that says so."""

from __future__ import annotations

from collections.abc import Collection
from typing import Literal

import numpy as np

from proto.messages import Failure, MotionReply
from services.geometry.collision import SELF
from services.motion_planner.segments import ActionSegments, Segment
from services.motion_planner.smoothing import Vector


class Diagnosis(ActionSegments):
    """The failed replies of a plan_motion call, naming what is in the way."""

    def _movable(self, ids: Collection[str]) -> list[str]:
        held = self.request.state.held
        skip = {held.object_id} if held else set()
        return sorted(i for i in ids if i in self.object_ids and i not in skip)

    def _blocked(
        self, seg: Segment, q: Vector, target: str, where: str, hint: str = ""
    ) -> MotionReply:
        self.checks += 1
        hits = seg.collisions(q)
        if not self.robot.within_limits(q, self.options.limit_tolerance):
            hits.add("joint limits")
        obstructors = self._movable(hits)
        what = ", ".join(sorted(hits)) or "nothing (numerical edge case)"
        return self._fail(
            f"{where} of {self.request.geometry.action} is in collision with {what}{hint}",
            obstructors=obstructors,
            target=target,
        )

    def _obstructors_along(self, seg: Segment, a: Vector, b: Vector) -> list[str]:
        """Movable objects the direct joint-space move a -> b runs into: the likely
        reason no path was found (a search failure has no single blocking pose)."""
        hits: set[str] = set()
        span = float(np.max(np.abs(b - a)))
        n = max(1, int(np.ceil(span / self.options.check_step)))
        for k in range(n + 1):
            q = a + (b - a) * (k / n)
            self.checks += 1
            hits |= seg.collisions(q)
        hits.discard(SELF)
        return self._movable(hits)

    def _fail(
        self,
        message: str,
        *,
        obstructors: list[str] | None = None,
        target: str | None = None,
        reason: Literal["no_path", "not_held"] = "no_path",
    ) -> MotionReply:
        g = self.request.geometry
        failure = Failure(
            # The request does not carry the action's index in the plan; the executive,
            # which knows it, is expected to set it.
            action_index=0,
            action=g.action,
            reason=reason,
            obstructors=obstructors or [],
            target=target if target is not None else g.object_id,
            message=message,
        )
        return MotionReply(status="failed", failure=failure)
