"""A run's world frames for viewers: the arm, the fingers and every object, taken every
`FrameOptions.period_s` of robot time while the world steps, and only while the sink
wants them (someone is watching), so an unwatched run pays nothing.

The feed only reads the world: physics, seeds and decisions are the same with or
without it (docs/decisions/0033-world-frames.md).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from proto.messages import WorldFrame

if TYPE_CHECKING:
    from services.simulator.world import SimWorld

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class FrameOptions:
    # 10 frames per second of robot time: a 1-3 s move is drawn in 10-30 frames, and a
    # Clutter 40 frame is about 2.6 kB.
    period_s: float = 0.1


DEFAULT_FRAMES = FrameOptions()


class FrameSink(Protocol):
    def wanted(self) -> bool:
        """Is anyone watching this run now?"""

    def send(self, frame: WorldFrame) -> None: ...


class FrameFeed:
    """Frames of one world to one sink, every `every_steps` physics steps."""

    def __init__(self, run_id: str, sink: FrameSink, every_steps: int) -> None:
        self.run_id, self.sink = run_id, sink
        self.every_steps = max(1, every_steps)
        self.seq = 0

    def tick(self, world: SimWorld, steps: int) -> None:
        if steps % self.every_steps:
            return
        try:
            if not self.sink.wanted():
                return
            self.sink.send(
                WorldFrame(
                    run_id=self.run_id,
                    seq=self.seq,
                    sim_time_s=world.sim_time,
                    q=world.q(),
                    fingers=world.fingers(),
                    objects=world.object_poses(),
                    base=world.base_frame_pose(),
                )
            )
            self.seq += 1
        except Exception:  # a viewer's trouble must never stop the robot
            log.exception("world frame of run %s not sent", self.run_id)
