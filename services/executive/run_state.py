"""What a run keeps while it runs (`RunState`): its settings, workers and event sink,
the knowledge base and IK cache, the counters reported in its result, and its budget
(cancellation, iterations, time)."""

from __future__ import annotations

import threading
import time

from proto.messages import ActionGeometry
from proto.runs import Timing
from proto.scene import Scene
from services.executive.knowledge import Knowledge
from services.executive.settings import EventSink, RunFailed, RunSettings, Workers
from services.executive.speculation import Ahead
from services.geometry.mobile import with_tray


class RunState:
    """A run's state and budget; the base of `Run`."""

    def __init__(
        self,
        run_id: str,
        scene: Scene,
        settings: RunSettings,
        workers: Workers,
        emit: EventSink,
        cancelled: threading.Event | None = None,
    ) -> None:
        # A mobile robot's tray is a surface of the scene from the start.
        self.run_id, self.scene, self.settings = run_id, with_tray(scene), settings
        self.w, self._emit = workers, emit
        self.cancelled = cancelled or threading.Event()
        self.timing = Timing()
        self.kb = Knowledge()
        self.cache: dict[str, ActionGeometry] = {}
        # Objects the reasoner should name as obstructors only as a last resort; kept
        # with the knowledge base and cleared with it.
        self.protected: set[str] = set()
        self._cycle_breaks = 0
        self._broken: list[set[str]] = []  # cycles broken since the knowledge was cleared
        self._resets = 0
        self.actions: list[str] = []
        self.replans = 0
        self.iteration = 0
        self.perturbations = 0
        self.grasp_failures = 0
        self.mismatches = 0
        # Work ahead (RunSettings.speculate): look-aheads taken and dropped.
        self.ahead_taken = 0
        self.ahead_dropped = 0
        self._dropped: list[Ahead] = []
        self._t0 = 0.0
        # When the robot last finished moving (or the world was created): the start of
        # its current wait, for Timing.robot_idle_s.
        self._robot_free_at = 0.0
        self._fruitless = 0
        self.from_above = settings.grasps_from_above == "always"

    def _check_budget(self) -> None:
        if self.cancelled.is_set():
            raise RunFailed("cancelled")
        if self.iteration >= self.settings.max_iterations:
            raise RunFailed(f"no solution within {self.settings.max_iterations} iterations")
        t = self.timing
        planning = t.task_planning_s + t.reasoning_s + t.motion_planning_s
        if planning > self.settings.time_limit_s:
            raise RunFailed(f"planning time limit of {self.settings.time_limit_s:.0f} s reached")
        wall = time.perf_counter() - self._t0
        if wall > self.settings.wall_limit_s:
            raise RunFailed(
                f"wall time limit of {self.settings.wall_limit_s:.0f} s reached "
                f"(planning {planning:.0f} s)"
            )
