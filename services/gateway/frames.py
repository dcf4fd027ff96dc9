"""The gateway's recorder of world frames: it subscribes to every run's world key and
keeps, in the frame store, the frames of the runs it has running, for their replays.

Only the simulator may put on a world key (the router's ACL), yet a frame is still read
as untrusted input: parsed off Zenoh's thread, its size bounded, kept only when it names
the run of its key and that run is running here. A full queue drops frames rather than
block the bus (a replay then skips a few tenths of a second).
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable

import zenoh
from pydantic import ValidationError

from proto.keys import run_id_of_key, world_key
from proto.messages import WorldFrame
from services.gateway.frame_store import FrameStore

log = logging.getLogger("rhtamp.gateway")

# A frame of a scene at its object limit is ~30 kB; anything far larger is not a frame.
MAX_FRAME_BYTES = 256 * 1024
QUEUE_FRAMES = 4096
BATCH_FRAMES = 256


class FrameRecorder:
    """Frames off the bus into `store`, for runs `is_running(run_id)` says are live."""

    def __init__(self, store: FrameStore, is_running: Callable[[str], bool]) -> None:
        self._store, self._is_running = store, is_running
        self._queue: queue.Queue[tuple[str, bytes] | None] = queue.Queue(QUEUE_FRAMES)
        self.dropped = 0
        self.rejected = 0
        self._busy = threading.Event()
        self._thread = threading.Thread(target=self._work, name="frame-recorder", daemon=True)
        self._thread.start()

    def offer(self, key: str, payload: bytes) -> None:
        """What a subscriber hands over (called on Zenoh's thread: no parsing here)."""
        try:
            self._queue.put_nowait((key, payload))
        except queue.Full:
            self.dropped += 1

    def _frame(self, key: str, payload: bytes) -> WorldFrame | None:
        run_id = run_id_of_key(key, "world")
        if run_id is None or len(payload) > MAX_FRAME_BYTES:
            return None
        try:
            frame = WorldFrame.model_validate_json(payload)
        except ValidationError:
            return None
        return frame if frame.run_id == run_id and self._is_running(run_id) else None

    def _work(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            self._busy.set()
            batch: list[WorldFrame] = []
            while item is not None:
                frame = self._frame(*item)
                if frame is None:
                    self.rejected += 1
                else:
                    batch.append(frame)
                if len(batch) >= BATCH_FRAMES:
                    break
                try:
                    item = self._queue.get_nowait()
                except queue.Empty:
                    break
            try:
                self._store.add(batch)
            except Exception:  # a store error must not end the recorder
                log.exception("frames not stored")
            self._busy.clear()
            if item is None:
                return

    def wait_idle(self, timeout_s: float = 2.0) -> bool:
        """Wait until every frame offered so far is stored (or `timeout_s`); whether it is."""
        deadline = time.monotonic() + timeout_s
        while not self._queue.empty() or self._busy.is_set():
            if time.monotonic() > deadline:
                return False
            time.sleep(0.02)
        return True

    def close(self, timeout_s: float = 5.0) -> None:
        """Store what was offered so far, then stop."""
        self._queue.put(None)
        self._thread.join(timeout_s)


class BusFrames:
    """The recorder's subscription to every run's world key."""

    def __init__(self, session: zenoh.Session, namespace: str, recorder: FrameRecorder) -> None:
        def hear(sample: zenoh.Sample) -> None:
            recorder.offer(str(sample.key_expr), sample.payload.to_bytes())

        self._sub = session.declare_subscriber(world_key(namespace, "*"), hear)

    def close(self) -> None:
        self._sub.undeclare()
