"""A finished run as a standalone HTML file: viser's scene recording of the run's world
frames, played back at robot time by viser's own client embedded in the page, with no
server (docs/decisions/0034-viewer-console-replays.md).

A recording is taken from a viser server's scene, so this module keeps one private
server on loopback with an ephemeral port, that no browser is told of, and builds one
replay at a time on it.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from proto.messages import WorldFrame
from proto.scene import Scene
from services.view3d.drawing import SceneDrawing, Targets


@dataclass(frozen=True)
class ReplayOptions:
    # At most one frame per this much robot time is played (the first of each): a
    # denser feed is thinned, the simulator's own 10 per second are all kept.
    min_step_s: float = 0.1
    # Robot time between the last frame and the end of the playback bar.
    tail_s: float = 1.0


DEFAULT_REPLAY = ReplayOptions()


# Frame times are sums of physics steps: 24 steps of 1/240 s come out a hair under
# 0.1 s about half the time, which must not count as "closer than min_step_s".
_TIME_SLACK_S = 1e-6


def frames_to_play(frames: Iterable[WorldFrame], min_step_s: float) -> list[WorldFrame]:
    """`frames` in `seq` order, thinned to at most one per `min_step_s` of robot time."""
    kept: list[WorldFrame] = []
    for frame in sorted(frames, key=lambda f: f.seq):
        if kept and frame.sim_time_s - kept[-1].sim_time_s < min_step_s - _TIME_SLACK_S:
            continue
        kept.append(frame)
    return kept


@dataclass(frozen=True)
class WindowMark:
    """From `sim_time_s` on, the horizon window touches these objects, these ways."""

    sim_time_s: float
    objects: tuple[str, ...]
    targets: Targets = field(default_factory=Targets)


class ReplayBuilder:
    """Builds replays on one private viser server, one at a time (a recording takes
    every message the server's scene gets while it lasts)."""

    def __init__(self, options: ReplayOptions = DEFAULT_REPLAY) -> None:
        self.options = options
        self._lock = threading.Lock()
        self._server: object | None = None

    def _viser(self) -> object:
        if self._server is None:
            import viser

            self._server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
        return self._server

    def build(
        self,
        scene: Scene,
        frames: Iterable[WorldFrame],
        marks: Sequence[WindowMark] = (),
        title: str = "",
    ) -> str:
        """The HTML of a replay of `frames` (in order of `seq`) of a run of `scene`."""
        played = frames_to_play(frames, self.options.min_step_s)
        with self._lock:
            server = self._viser()
            api = server.scene  # type: ignore[attr-defined]
            api.reset()
            recording = server.get_scene_serializer()  # type: ignore[attr-defined]
            try:
                drawing = SceneDrawing(server, scene)  # type: ignore[arg-type]
                camera = server.initial_camera  # type: ignore[attr-defined]
                camera.position, camera.look_at = drawing.camera, drawing.look_at
                if title:
                    api.add_label("/title", title, position=(0.0, 0.0, 1.6))
                pending = list(sorted(marks, key=lambda m: m.sim_time_s))
                last_t: float | None = None
                for frame in played:
                    t = frame.sim_time_s
                    if last_t is not None:
                        recording.insert_sleep(max(0.0, t - last_t))
                    while pending and pending[0].sim_time_s <= t:
                        mark = pending.pop(0)
                        drawing.mark_window(mark.objects)
                        drawing.mark_targets(mark.targets)
                    drawing.apply(frame)
                    last_t = t
                recording.insert_sleep(self.options.tail_s)
                html: str = recording.as_html()
            except BaseException:
                # Unregister the recording, or it would keep taking every later message.
                recording.serialize()
                raise
            finally:
                api.reset()
        return html

    def close(self) -> None:
        with self._lock:
            if self._server is not None:
                self._server.stop()  # type: ignore[attr-defined]
                self._server = None
