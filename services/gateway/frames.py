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

from proto.keys import run_id_of_key, world_key
from proto.messages import WorldFrame, read_frame
from services.gateway.frame_store import FrameStore

log = logging.getLogger("rhtamp.gateway")

QUEUE_FRAMES = 4096
BATCH_FRAMES = 256


class FrameRecorder:
    """Frames off the bus into `store`, for runs `is_running(run_id)` says are live."""

    def __init__(self, store: FrameStore, is_running: Callable[[str], bool]) -> None:
        self._store, self._is_running = store, is_running
        self._queue: queue.Queue[tuple[str, bytes] | None] = queue.Queue(QUEUE_FRAMES)
        self.dropped = 0
        self.rejected = 0
        self._thread = threading.Thread(target=self._work, name="frame-recorder", daemon=True)
        self._thread.start()

    def offer(self, key: str, payload: bytes) -> None:
        """What a subscriber hands over (called on Zenoh's thread: no parsing here)."""
        try:
            self._queue.put_nowait((key, payload))
        except queue.Full:
            self.dropped += 1

    def _work(self) -> None:
        stop = False
        while not stop:
            items = [self._queue.get()]
            while len(items) < BATCH_FRAMES:
                try:
                    items.append(self._queue.get_nowait())
                except queue.Empty:
                    break
            stop = None in items
            try:
                self._store_batch([i for i in items if i is not None])
            except Exception:  # a store error must not end the recorder
                log.exception("frames not stored")
            finally:
                for _ in items:
                    self._queue.task_done()

    def _store_batch(self, items: list[tuple[str, bytes]]) -> None:
        running: dict[str, bool] = {}  # asked of the store once per run per batch
        batch: list[WorldFrame] = []
        for key, payload in items:
            run_id = run_id_of_key(key, "world")
            if run_id is not None and run_id not in running:
                running[run_id] = self._is_running(run_id)
            frame = read_frame(payload, run_id) if run_id and running[run_id] else None
            if frame is None:
                self.rejected += 1
            else:
                batch.append(frame)
        self._store.add(batch)

    def wait_idle(self, timeout_s: float = 2.0) -> bool:
        """Wait until every frame offered so far is stored (or `timeout_s`); whether it is."""
        deadline = time.monotonic() + timeout_s
        while self._queue.unfinished_tasks:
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
