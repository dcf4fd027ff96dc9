"""The run's instrumented calls (`Calls`): events, timing, the seeds handed to the
samplers, and the observe, check and motion calls to the workers, each timed and
reported as an event."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from proto.messages import (
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    ExecuteReply,
    ExecuteRequest,
    MotionReply,
    MotionRequest,
    RunRef,
    WorldState,
)
from proto.runs import EventKind
from services.executive.run_state import RunState
from services.executive.speculation import AheadWork
from services.executive.state import observed_world


class Calls(RunState):
    """The instrumented worker calls of a run (a part of `Run`)."""

    # ------------------------------------------------------------ plumbing

    def emit(self, kind: EventKind, message: str, **data: Any) -> None:
        # The time split so far rides on every event, so a follower draws it live.
        data.setdefault("spent", self.timing.split())
        self._emit(kind, message, self.iteration, data)

    @contextmanager
    def _timed(self, field: str) -> Iterator[None]:
        t = time.perf_counter()
        try:
            yield
        finally:
            setattr(self.timing, field, getattr(self.timing, field) + time.perf_counter() - t)

    def _execute_call(self, req: ExecuteRequest) -> ExecuteReply:
        """The simulator's execute, its wait counted: the robot stood idle from when it
        last stopped until this call began (docs/decisions/0027-honest-time.md)."""
        t = time.perf_counter()
        self.timing.robot_idle_s += max(0.0, t - self._robot_free_at)
        try:
            reply = self.w.execute(req)
        finally:
            self._robot_free_at = time.perf_counter()
        self.timing.execution_s += reply.duration_s
        return reply

    def _seed(self, salt: int = 0, iteration: int | None = None) -> int:
        """The seed of this iteration's samplers (or of `iteration`'s, for work ahead)."""
        it = self.iteration if iteration is None else iteration
        return (
            self.settings.seed * 1_000_003 + it * 7919 + self._resets * 104_729 + salt
        ) % (2**31)

    def _observe(self) -> WorldState:
        return observed_world(self.scene, self.w.observe(RunRef(run_id=self.run_id)))

    def _check_request(
        self,
        world: WorldState,
        window: list[Action],
        iteration: int | None = None,
        spent: str | None = None,
    ) -> CheckRequest:
        """The check of `window` on `world`, with the cached bindings as hints (less the
        binding `spent`, which the action about to run uses up)."""
        hints = [self.cache[str(a)] for a in window if str(a) in self.cache and str(a) != spent]
        return CheckRequest(
            state=world,
            actions=window,
            hints=hints,
            seed=self._seed(iteration=iteration),
            protected=sorted(self.protected),
            grasps_from_above=self.from_above,
        )

    def _check(
        self,
        world: WorldState,
        window: list[Action],
        start: int,
        ahead: AheadWork | None = None,
    ) -> CheckReply:
        """Check `window`, or take the reply worked out ahead (`ahead`)."""
        if ahead is None:
            req = self._check_request(world, window)
            with self._timed("reasoning_s"):
                reply = self.w.check(req)
        else:
            reply = ahead.check
            self.timing.reasoning_s += ahead.check_s
        for g in reply.geometry:
            self.cache[str(g.action)] = g
        self.emit(
            "horizon_check",
            f"actions {start + 1}..{start + len(window)}: "
            + (
                "feasible"
                if reply.failure is None
                else f"{reply.failure.reason} at {reply.failure.action}"
            ),
            start=start,
            window=[str(a) for a in window],
            feasible=len(reply.geometry),
            failure=reply.failure.model_dump() if reply.failure else None,
            cache_hits=reply.cache_hits,
            ik_calls=reply.ik_calls,
            ahead=ahead is not None,
            # Where the window's places put their objects and how its picks hold them:
            # what a viewer draws over the scene.
            placements=[
                {"object": g.object_id, "pose": g.placement.model_dump()}
                for g in reply.geometry
                if g.placement is not None
            ],
            grasps=[
                {"object": g.object_id, "object_pose": g.object_pose.model_dump(),
                 "grasp": g.grasp.model_dump()}
                for g in reply.geometry
                if g.placement is None
            ],
        )
        return reply

    def _motion_request(
        self, world: WorldState, g: ActionGeometry, iteration: int | None = None
    ) -> MotionRequest:
        return MotionRequest(
            state=world,
            geometry=g,
            timeout_s=self.settings.motion_timeout_s,
            attempts=self.settings.motion_attempts,
            seed=self._seed(1, iteration),
            velocity_scale=self.settings.velocity_scale,
        )

    def _motion(
        self, world: WorldState, g: ActionGeometry, ahead: AheadWork | None = None
    ) -> MotionReply:
        """Plan the motion of `g`, or take the one planned ahead (`ahead`)."""
        if ahead is None or ahead.motion is None:
            req = self._motion_request(world, g)
            with self._timed("motion_planning_s"):
                reply = self.w.motion(req)
        else:
            reply = ahead.motion
            self.timing.motion_planning_s += ahead.motion_s
        durations = [s.duration for s in (reply.approach, reply.engage, reply.retreat) if s]
        self.emit(
            "motion_plan",
            f"{g.action}: {reply.status}",
            action=str(g.action),
            status=reply.status,
            duration_s=sum(durations),
            failure=reply.failure.model_dump() if reply.failure else None,
            ahead=ahead is not None,
        )
        return reply
