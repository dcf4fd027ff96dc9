"""The recovery policy (`Recovery`): task planning with its answers to a dead end
(cycles of obstructions broken, resets of the knowledge base, grasps from above as the
last resort), and failures learned as predicates of the knowledge base."""

from __future__ import annotations

from proto.messages import NAVIGATE, Action, CheckReply, Failure, WorldState
from services.executive.calls import Calls
from services.executive.settings import RunFailed
from services.executive.state import plan_request, predicted_world, support_of
from services.geometry.poses import is_lying


class Recovery(Calls):
    """Task planning and the answers to failures and dead ends (a part of `Run`)."""

    def _task_plan(self, world: WorldState) -> list[Action]:
        while True:
            req = plan_request(world, self.kb.facts, self.settings.plan_timeout_s)
            with self._timed("task_planning_s"):
                reply = self.w.plan(req)
            if (
                reply.status == "unsolvable"
                and self._cycle_breaks < self.settings.max_cycle_breaks
                and (caught := self.kb.break_cycles())
            ):
                if self._lying(world, caught) and self._last_resort(
                    f"obstructions among {', '.join(sorted(caught))}, one of them lying"
                ):
                    # A knocked-over cylinder against an upright one: level grasps of
                    # either touch the other from every side, so no re-sample breaks
                    # the cycle; from above, one of them comes free.
                    continue
                if caught in self._broken and self._resets < self.settings.max_resets:
                    # The same objects block each other again with the same samples
                    # protected: breaking it once more would only repeat it.
                    self._reset(f"obstructions among {', '.join(sorted(caught))} recur")
                    continue
                self._broken.append(caught)
                self._cycle_breaks += 1
                self.protected |= caught
                self.replans += 1
                self.emit(
                    "replan",
                    f"obstructions form a cycle among {', '.join(sorted(caught))}: "
                    "forgotten, to be re-checked with those objects protected",
                    reason="obstruction_cycle",
                    added=[],
                )
                continue
            if (
                reply.status == "unsolvable"
                and self.kb.facts
                and self._resets < self.settings.max_resets
            ):
                self._reset(f"no plan under {len(self.kb.facts)} learned predicates")
                continue
            if reply.status == "unsolvable" and self._last_resort(
                f"no plan under {len(self.kb.facts)} learned predicates"
            ):
                continue
            break
        if reply.status != "solved":
            raise RunFailed(
                f"task planner: {reply.status} with {len(self.kb.facts)} failure predicates"
                + _unsupported(world)
            )
        self.emit(
            "task_plan",
            f"plan of {len(reply.plan)} actions",
            plan=[str(a) for a in reply.plan],
            predicates=[str(f) for f in self.kb.facts],
            elapsed_s=reply.elapsed_s,
        )
        return reply.plan

    @staticmethod
    def _lying(world: WorldState, ids: set[str]) -> bool:
        return any(is_lying(o.pose) for o in world.scene.objects if o.id in ids)

    def _reset(self, why: str) -> None:
        self._resets += 1
        self._fruitless = 0
        self.replans += 1
        self.emit(
            "replan",
            f"{why}: everything learned is forgotten (reset {self._resets} of "
            f"{self.settings.max_resets}), to be re-checked with fresh samples",
            reason="dead_end",
            added=[],
        )
        self._forget()

    def _last_resort(self, why: str) -> bool:
        """Where the paper's grasps have led to a dead end every reset ran into again (in
        dense clutter, cylinders whose level grasps each touch the other), turn grasps
        from above on, once, if the request allows it as a last resort: everything is
        forgotten and the resets count afresh. False when the run is to fail instead."""
        if self.settings.grasps_from_above != "last_resort" or self.from_above:
            return False
        spent, self._resets, self._fruitless = self._resets, 0, 0
        self.from_above = True
        self.replans += 1
        self.emit(
            "replan",
            f"{why} after {spent} resets: grasps from above are tried "
            "from now on (last resort), everything learned is forgotten",
            reason="dead_end",
            added=[],
        )
        self._forget()
        return True

    def _forget(self, keep_cache: bool = False) -> None:
        """Drop the knowledge base and what was derived with it (the IK cache too,
        unless kept: its hints are re-checked against the world anyway)."""
        self.kb.clear()
        self.protected.clear()
        self._cycle_breaks = 0
        self._broken.clear()
        if not keep_cache:
            self.cache.clear()

    def _motion_failed(self, failure: Failure, world: WorldState) -> None:
        # The cached binding is the one that has no path: re-used, it would fail the
        # same way, so the retry draws a new grasp or placement.
        self.cache.pop(str(failure.action), None)
        self._learn(failure, world, world, from_here=self._mobile())

    def _check_failed(self, world: WorldState, checked: CheckReply) -> None:
        assert checked.failure is not None
        # An obstructor that an earlier set-down of the window put on a table spot
        # stands on one draw of a placement: the re-check draws it again.
        for g in checked.geometry:
            if g.action.name == "place" and g.object_id in checked.failure.obstructors:
                self.cache.pop(str(g.action), None)
        # Bound after a drive, the failing action was tried from every base pose the
        # reasoner sampled near its station; bound from where the base stands, only
        # from there.
        driven = any(g.action.name == NAVIGATE for g in checked.geometry)
        self._learn(checked.failure, _world_at_failure(world, checked), world,
                    from_here=self._mobile() and not driven)

    def _mobile(self) -> bool:
        return self.scene.domain == "sort_clutter"

    def _learn(
        self, failure: Failure, world: WorldState, now: WorldState | None = None,
        from_here: bool = False,
    ) -> None:
        """Failure causes become predicates; the task is then re-planned (from `now`,
        by default `world`)."""
        now = now or world
        new = self.kb.learn(failure, world, now, from_here)
        self.replans += 1
        if new:
            self._fruitless = 0
        else:
            self._fruitless += 1
            if self._fruitless > self.settings.max_fruitless_failures:
                if self._resets < self.settings.max_resets:
                    self._reset(f"{failure.reason} at {failure.action} and nothing left to learn")
                    return
                dead_end = f"{failure.reason} at {failure.action}, nothing left to learn"
                if self._last_resort(dead_end):
                    return
                raise RunFailed(f"{failure.reason} at {failure.action} and nothing left to learn")
        self.emit(
            "replan",
            f"{failure.reason} at {failure.action}"
            + (f": learned {', '.join(map(str, new))}" if new else ": retrying"),
            reason=failure.reason,
            added=[str(f) for f in new],
        )


def _world_at_failure(world: WorldState, checked: CheckReply) -> WorldState:
    """The predicted world in which the failing action was checked: the feasible
    prefix applied, so obstructors are seen where they will be (e.g. on a goal slot)."""
    for g in checked.geometry:
        world = predicted_world(world, g)
    return world


def _unsupported(world: WorldState) -> str:
    """Why a plan may not exist whatever was learned: objects on no surface at all
    (knocked off the table, or lying across others), which no action can pick."""
    held = world.held.object_id if world.held else None
    lost = [
        f"{o.id} at ({o.pose.xyz[0]:.2f}, {o.pose.xyz[1]:.2f}, {o.pose.xyz[2]:.2f})"
        for o in world.scene.objects
        if o.id != held and support_of(world.scene, o.pose) is None
    ]
    return f"; on no surface: {', '.join(lost)}" if lost else ""
