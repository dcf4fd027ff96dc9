"""The worlds of all runs, by run id, with the limits that keep a simulator alive.

- At most `max_worlds` worlds at once, each of at most `max_bodies` bodies (objects
  plus surfaces): a world beyond either is refused before anything is built.
- A world nobody has touched for `idle_ttl_s` is abandoned (its executive died or
  lost it) and destroyed at the next call.
- A `destroy` for a world still being built (its create timed out on the caller's
  side) is remembered, and the world is dropped as soon as it is finished.
`on_hold` / `on_release` tell the service adapter which runs this process holds, so
it can announce them on the bus; `frame_sink` gives a world a sink for its frames
(frame_feed.py), or none.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from proto.messages import (
    Ack,
    CreateWorld,
    ExecuteReply,
    ExecuteRequest,
    Observation,
    RunRef,
    WorldCreated,
    WorldScene,
)
from services.common.bus import ServiceError
from services.simulator.frame_feed import DEFAULT_FRAMES, FrameFeed, FrameOptions, FrameSink
from services.simulator.physics import DEFAULT_PHYSICS, PhysicsParams
from services.simulator.world import SimWorld


@dataclass(frozen=True)
class RegistryLimits:
    max_worlds: int = 16
    max_bodies: int = 256
    idle_ttl_s: float = 900.0
    # How long a destroy of a world not yet built is remembered.
    tombstone_s: float = 300.0


def _noop(_run_id: str) -> None:
    pass


def _no_sink(_run_id: str) -> FrameSink | None:
    return None


class Simulator:
    """Safe to call from several threads: calls on one world are serialised, different
    worlds proceed independently."""

    def __init__(
        self,
        physics: PhysicsParams = DEFAULT_PHYSICS,
        limits: RegistryLimits = RegistryLimits(),
        on_hold: Callable[[str], None] = _noop,
        on_release: Callable[[str], None] = _noop,
        clock: Callable[[], float] = time.monotonic,
        frame_sink: Callable[[str], FrameSink | None] = _no_sink,
        frames: FrameOptions = DEFAULT_FRAMES,
    ) -> None:
        self.physics, self.limits = physics, limits
        self._frame_sink, self._frames = frame_sink, frames
        self._on_hold, self._on_release, self._clock = on_hold, on_release, clock
        self._worlds: dict[str, tuple[SimWorld, threading.Lock]] = {}
        self._touched: dict[str, float] = {}
        self._building: set[str] = set()
        self._tombstones: dict[str, float] = {}
        self._lock = threading.Lock()

    def create(self, request: CreateWorld) -> WorldCreated:
        """A fresh world for the run; a world already there under that id is replaced
        (so a retried create is harmless)."""
        scene = request.scene
        bodies = len(scene.objects) + len(scene.surfaces)
        if bodies > self.limits.max_bodies:
            raise ServiceError(
                "invalid_request",
                f"scene: {bodies} bodies, more than this simulator's {self.limits.max_bodies}",
                "scene",
            )
        self.reap()
        with self._lock:
            held = len(self._worlds) + len(self._building - set(self._worlds))
            if request.run_id not in self._worlds and held >= self.limits.max_worlds:
                raise ServiceError(
                    "unavailable", f"simulator full: {held} worlds of {self.limits.max_worlds}"
                )
            self._building.add(request.run_id)
            self._tombstones.pop(request.run_id, None)
        try:
            world = SimWorld(
                scene, seed=request.seed, physics=self.physics, realtime=request.realtime
            )
            sink = self._frame_sink(request.run_id)
            if sink is not None:
                every = round(self._frames.period_s / self.physics.dt)
                world.feed = FrameFeed(request.run_id, sink, every)
        finally:
            with self._lock:
                self._building.discard(request.run_id)
        with self._lock:
            if request.run_id in self._tombstones:  # destroyed while it was being built
                self._tombstones.pop(request.run_id)
                dropped: SimWorld | None = world
                old = None
            else:
                dropped = None
                old = self._worlds.pop(request.run_id, None)
                self._worlds[request.run_id] = (world, threading.Lock())
                self._touched[request.run_id] = self._clock()
        if dropped is not None:
            dropped.close()
            raise ServiceError("invalid_request", f"run_id: {request.run_id!r} was destroyed")
        if old is not None:
            with old[1]:
                old[0].close()
        else:
            self._on_hold(request.run_id)
        return WorldCreated(run_id=request.run_id, q=world.q())

    def world(self, run_id: str) -> SimWorld:
        """The world of a run (KeyError if there is none); callers that step it
        concurrently with the service must hold `lock(run_id)`."""
        return self._entry(run_id)[0]

    def lock(self, run_id: str) -> threading.Lock:
        return self._entry(run_id)[1]

    def _entry(self, run_id: str) -> tuple[SimWorld, threading.Lock]:
        with self._lock:
            try:
                entry = self._worlds[run_id]
            except KeyError:
                raise KeyError(f"run_id: no world for run {run_id!r}") from None
            self._touched[run_id] = self._clock()
            return entry

    def execute(self, request: ExecuteRequest) -> ExecuteReply:
        world, lock = self._entry(request.run_id)
        with lock:
            return world.execute(request)

    def observe(self, request: RunRef) -> Observation:
        world, lock = self._entry(request.run_id)
        with lock:
            return world.observe()

    def scene(self, request: RunRef) -> WorldScene:
        """The scene a run's world was made from. Read without the world's lock (a scene
        never changes) and without touching the world, so a viewer asking neither waits
        behind an execute nor keeps an abandoned world alive."""
        with self._lock:
            entry = self._worlds.get(request.run_id)
        if entry is None:
            raise KeyError(f"run_id: no world for run {request.run_id!r}")
        return WorldScene(run_id=request.run_id, scene=entry[0].scene)

    def perturb_move(self, run_id: str, object_id: str, xyz: Sequence[float]) -> None:
        world, lock = self._entry(run_id)
        with lock:
            world.perturb_move(object_id, xyz)

    def destroy(self, request: RunRef) -> Ack:
        with self._lock:
            entry = self._worlds.pop(request.run_id, None)
            self._touched.pop(request.run_id, None)
            if entry is None:
                if request.run_id in self._building:
                    self._tombstones[request.run_id] = self._clock()
                    return Ack()
                raise KeyError(f"run_id: no world for run {request.run_id!r}")
        self._close(request.run_id, entry)
        return Ack()

    def reap(self) -> list[str]:
        """Destroy the worlds idle for longer than the TTL; their run ids."""
        now = self._clock()
        with self._lock:
            stale = [r for r, t in self._touched.items() if now - t > self.limits.idle_ttl_s]
            entries = [(r, self._worlds.pop(r)) for r in stale if r in self._worlds]
            for r in stale:
                self._touched.pop(r, None)
            for r, t in list(self._tombstones.items()):
                if now - t > self.limits.tombstone_s:
                    del self._tombstones[r]
        for run_id, entry in entries:
            self._close(run_id, entry)
        return stale

    def held(self) -> list[str]:
        with self._lock:
            return sorted(self._worlds)

    def _close(self, run_id: str, entry: tuple[SimWorld, threading.Lock]) -> None:
        with entry[1]:
            entry[0].close()
        self._on_release(run_id)

    def close(self) -> None:
        """Release every world."""
        with self._lock:
            entries = list(self._worlds.items())
            self._worlds.clear()
            self._touched.clear()
        for run_id, entry in entries:
            self._close(run_id, entry)
