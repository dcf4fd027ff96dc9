"""The view links' tokens, the gateway's frame recorder, and the viewer's seating of
browsers, without a bus (the browser tests in tests/e2e run them for real)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import pytest

from proto.messages import WorldFrame
from proto.runs import RunHistory
from proto.scene import Pose, Scene
from services.common.view_tokens import ViewTokenError, issue, verify
from services.gateway.frame_store import FrameStore
from services.gateway.frames import FrameRecorder
from services.viewer.watch import ViewerOptions, Watchers, token_of_path

SECRET = b"s" * 40


def test_a_view_token_grants_its_run_only_while_valid_and_unforged() -> None:
    token = issue(SECRET, "run_1", now=1000.0, ttl_s=60)
    assert verify(SECRET, token, now=1059.0) == "run_1"
    with pytest.raises(ViewTokenError, match="expired"):
        verify(SECRET, token, now=1061.0)
    with pytest.raises(ViewTokenError, match="not signed"):
        verify(b"t" * 40, token, now=1000.0)
    run, expires, sig = token.split(".")
    with pytest.raises(ViewTokenError, match="not signed"):
        verify(SECRET, f"run_2.{expires}.{sig}", now=1000.0)  # another run, same signature
    with pytest.raises(ViewTokenError, match="not signed"):
        verify(SECRET, f"{run}.{int(expires) + 3600}.{sig}", now=1000.0)  # stretched
    for garbage in ("", "a.b", "x" * 300, "../../etc.1.x", "r.notanumber.sig"):
        with pytest.raises(ViewTokenError):
            verify(SECRET, garbage, now=1000.0)
    assert token_of_path(f"/view/{token}?x=1") == token
    assert token_of_path("/other/abc") == ""


def _frame(run_id: str, seq: int) -> bytes:
    return WorldFrame(run_id=run_id, seq=seq, q=[0.1 * seq]).model_dump_json().encode()


def test_the_recorder_keeps_only_well_formed_frames_of_running_runs_up_to_the_limit() -> None:
    store = FrameStore(":memory:", max_frames=3)
    recorder = FrameRecorder(store, lambda run_id: run_id == "live")
    ns = "t/run"
    for seq in range(5):
        recorder.offer(f"{ns}/live/world", _frame("live", seq))
    recorder.offer(f"{ns}/live/world", _frame("live", 1))  # a repeat
    recorder.offer(f"{ns}/done/world", _frame("done", 0))  # not running here
    recorder.offer(f"{ns}/live/world", _frame("other", 9))  # names another run
    recorder.offer(f"{ns}/live/world", b"{not json")
    recorder.offer(f"{ns}/live/world", b"x" * (300 * 1024))
    recorder.offer(f"{ns}/live/events", _frame("live", 7))  # not a world key
    recorder.close()
    assert [f.seq for f in store.frames("live")] == [0, 1, 2]
    assert store.frames("done") == [] and store.frames("other") == []
    assert recorder.rejected == 5
    store.put_replay("live", "<html>replay</html>")
    assert store.replay("live") == "<html>replay</html>" and store.replay("done") is None


@dataclass
class _Markdown:
    content: str


@dataclass
class _Gui:
    shown: list[_Markdown] = field(default_factory=list)

    def add_markdown(self, content: str) -> _Markdown:
        self.shown.append(_Markdown(content))
        return self.shown[-1]


@dataclass
class _Browser:
    client_id: int
    gui: _Gui = field(default_factory=_Gui)
    scene: Any = None
    camera: Any = None


class _Source:
    def __init__(self) -> None:
        self.followed: list[str] = []
        self.stopped: list[str] = []
        self.asked = 0

    def scene(self, run_id: str) -> Scene | None:
        self.asked += 1
        return None  # not executing yet: nothing to draw

    def history(self, run_id: str, after: int) -> RunHistory | None:
        return None

    def follow(self, run_id: str, on_frame: Callable[[bytes], None]) -> Callable[[], None]:
        self.followed.append(run_id)
        on_frame(_frame(run_id, 0))
        return lambda: self.stopped.append(run_id)


def test_the_viewer_seats_a_browser_at_the_run_of_its_link_and_no_other() -> None:
    source = _Source()
    watchers = Watchers(source, SECRET, ViewerOptions(max_per_run=2))
    token = issue(SECRET, "run_1", now=1000.0)
    forged = issue(b"x" * 40, "run_2", now=1000.0)
    refused = _Browser(1)
    assert watchers.join(refused, f"/view/{forged}", now=1000.0) is None
    assert "No view" in refused.gui.shown[0].content and watchers.runs() == []
    a, b, c = _Browser(2), _Browser(3), _Browser(4)
    assert watchers.join(a, f"/view/{token}", now=1000.0) == "run_1"
    assert watchers.join(b, f"/view/{token}", now=1000.0) == "run_1"
    assert watchers.join(c, f"/view/{token}", now=1000.0) is None  # the run is full
    assert source.followed == ["run_1"]  # one subscription per run, not per browser
    watchers.pump(now=5.0)
    panel = a.gui.shown[-1].content
    assert "Run run_1" in panel and "joints: `0.000`" in panel and "not executing" in panel
    for k in range(10):  # drawn 20 times a second, the bus asked once a second
        watchers.pump(now=5.0 + k / 20)
    assert source.asked == 1
    watchers.leave(2)
    assert source.stopped == []
    watchers.leave(3)
    assert source.stopped == ["run_1"] and watchers.runs() == []


def test_the_window_targets_are_read_from_event_data_skipping_what_is_malformed() -> None:

    from services.common.scenarios import load_scene
    from services.geometry.transforms import pose_to_se3
    from services.view3d.window import window_objects, window_targets

    scene = load_scene("clutter_table/15/problem_0")
    a, b = scene.objects[0].id, scene.objects[1].id
    at = {"xyz": (0.5, 0.1, 0.8), "rpy": (0.0, 0.0, 1.0)}
    grasp = {"xyz": (0.0, 0.0, 0.02), "rpy": (3.14159, 0.0, 0.0)}
    data = {
        "placements": [
            {"object": a, "pose": at},
            {"object": "ghost", "pose": at},  # not an object of the scene
            {"object": b, "pose": {"xyz": "high"}},  # not a pose
            "garbage",
        ],
        "grasps": [{"object": b, "object_pose": at, "grasp": grasp}, {"object": b}],
    }
    t = window_targets(data, scene)
    assert [(o, p.xyz) for o, p in t.placements] == [(a, (0.5, 0.1, 0.8))]
    ((held, tool),) = t.grasps
    assert held == b
    # The hand at `tool`, holding by `grasp`, has the object where it is.
    held_at = tool * pose_to_se3(Pose.model_validate(grasp))
    assert held_at.isApprox(pose_to_se3(Pose.model_validate(at)))
    assert window_targets({}, scene).placements == ()
    assert window_objects([f"pick({a}, table)", f"place({b}, table)", "noop"], scene) == [a, b]


def test_a_replay_draws_the_windows_targets_and_plays_the_frames() -> None:
    import base64

    from services.common.scenarios import load_scene
    from services.view3d.replay import ReplayBuilder, WindowMark
    from services.view3d.window import window_targets

    scene = load_scene("clutter_table/15/problem_0")
    a = scene.objects[0].id
    at = {"xyz": (0.5, 0.1, 0.8), "rpy": (0.0, 0.0, 1.0)}
    data = {
        "placements": [{"object": a, "pose": at}],
        "grasps": [{"object": a, "object_pose": at, "grasp": at}],
    }
    marks = [
        WindowMark(0.0, (a,), window_targets(data, scene)),
        WindowMark(0.5, (a,), window_targets(data, scene)),
        WindowMark(1.0, (), window_targets({}, scene)),
    ]
    frames = [WorldFrame(run_id="r", seq=i, sim_time_s=i / 10, q=[0.01 * i] * 7) for i in range(15)]
    builder = ReplayBuilder()
    try:
        html = builder.build(scene, reversed(frames), marks, title="t")
    finally:
        builder.close()
    embedded = html.split('window.__VISER_EMBED_DATA__="', 1)[1].split('"', 1)[0]
    assert len(base64.b64decode(embedded)) > 1000


def test_a_replay_plays_every_frame_the_simulator_sends_and_thins_denser_feeds() -> None:
    from services.view3d.replay import frames_to_play

    dt = 1.0 / 240.0  # the simulator's frames: every 24 physics steps
    sent = [WorldFrame(run_id="r", seq=k, sim_time_s=k * 24 * dt, q=[0.0]) for k in range(200)]
    assert [f.seq for f in frames_to_play(reversed(sent), 0.1)] == list(range(200))
    dense = [WorldFrame(run_id="r", seq=k, sim_time_s=k * 0.02, q=[0.0]) for k in range(50)]
    assert [f.seq for f in frames_to_play(dense, 0.1)] == list(range(0, 50, 5))


def test_a_mobile_base_and_its_tray_are_drawn_where_the_frames_put_them() -> None:
    import viser

    from proto.scene import Pose
    from services.common.scenarios import load_scene
    from services.geometry.mobile import placed_base, with_tray
    from services.view3d.drawing import SceneDrawing

    scene = with_tray(load_scene("sort_clutter/4_cylinders"))
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        drawing = SceneDrawing(server, scene)
        base = Pose(xyz=(1.2, -0.4, 0.0), rpy=(0.0, 0.0, 0.7))
        drawing.apply(WorldFrame(run_id="r", seq=0, q=[0.0] * 6, fingers=[0.0, 0.0], base=base))
        assert tuple(drawing._root.position) == pytest.approx(base.xyz)  # type: ignore[attr-defined]
        tray = placed_base(scene, base).surface("tray")
        drawn = drawing._surfaces["tray"].position  # type: ignore[attr-defined]
        assert tuple(drawn) == pytest.approx(tray.pose.xyz)
        assert tuple(drawn) != pytest.approx(scene.surface("tray").pose.xyz)
    finally:
        server.stop()
