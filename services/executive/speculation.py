"""Work ahead (`Ahead`): while the robot executes an action, the window after it is
checked, and its first motion planned, on the state the action is predicted to leave.

The look-ahead's requests are fixed before the action starts (the predicted state,
the next iteration's seeds, the hints as they will be), and the loop either takes its
replies whole or throws them away. It takes them when the observation after the
action matches the prediction, never depending on how far the look-ahead got. So a
seeded run takes the same decisions however the threads are timed
(docs/decisions/0029-work-ahead.md).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from proto.messages import (
    Action,
    ActionGeometry,
    CheckReply,
    CheckRequest,
    MotionReply,
    MotionRequest,
)
from services.executive.settings import Workers


@dataclass(frozen=True)
class AheadWork:
    """The replies the next iteration takes instead of calling, with their call times."""

    check: CheckReply
    check_s: float
    motion: MotionReply | None  # None when the check failed
    motion_s: float = 0.0

    @property
    def planning_s(self) -> float:
        return self.check_s + self.motion_s


def look_ahead(
    workers: Workers,
    check: CheckRequest,
    motion_for: Callable[[ActionGeometry], MotionRequest],
) -> AheadWork:
    """Check the window; if it is feasible, plan the motion of its first action."""
    t = time.perf_counter()
    reply = workers.check(check)
    check_s = time.perf_counter() - t
    if reply.failure is not None or not reply.geometry:
        return AheadWork(reply, check_s, None)
    request = motion_for(reply.geometry[0])
    t = time.perf_counter()
    motion = workers.motion(request)
    return AheadWork(reply, check_s, motion, time.perf_counter() - t)


class Ahead:
    """One look-ahead, on its own thread: the window `window` from plan index `start`."""

    def __init__(
        self,
        workers: Workers,
        start: int,
        window: list[Action],
        check: CheckRequest,
        motion_for: Callable[[ActionGeometry], MotionRequest],
    ) -> None:
        self.start, self.window = start, list(window)
        self._work = (workers, check, motion_for)
        self._done: AheadWork | None = None
        self._thread = threading.Thread(target=self._run, name="look-ahead", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        # An error (a worker unavailable, a timeout) is left for `result`, which asks
        # again with the same requests.
        try:
            self._done = look_ahead(*self._work)
        except Exception:
            self._done = None

    def matches(self, start: int, window: list[Action]) -> bool:
        return self.start == start and self.window == window

    def result(self) -> AheadWork:
        """The replies, waiting for them; if the look-ahead failed, the same requests
        asked again on this thread (so an error surfaces as the sequential call's would)."""
        self._thread.join()
        if self._done is None:
            self._done = look_ahead(*self._work)
        return self._done

    def spent_s(self, wait_s: float) -> float:
        """The planning time this look-ahead took, once it has ended (0 if it has not
        within `wait_s`): what a dropped look-ahead cost."""
        self._thread.join(wait_s)
        return self._done.planning_s if self._done is not None else 0.0
