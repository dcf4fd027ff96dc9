"""Each service started alone, as its own process, against the registry's contracts."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
import zenoh

from proto.keys import METHODS, method, world_key
from proto.messages import (
    Action,
    ActionGeometry,
    CheckRequest,
    CreateWorld,
    ErrorInfo,
    ExecuteReply,
    ExecuteRequest,
    Fact,
    Message,
    MotionRequest,
    Observation,
    PlanRequest,
    RunRef,
    Trajectory,
    WorldCreated,
    WorldFrame,
    WorldState,
)
from proto.runs import RunHistoryRequest, RunRequest, StartRun
from proto.scene import Pose
from services.common.bus import Client, ServiceError, encoding_for
from services.common.config import BusConfig
from services.common.robots import PANDA
from services.common.scenarios import load_scene
from tests.conftest import Spawn

SCENE = load_scene("clutter_table/15/problem_0")
HOME = list(PANDA.home)
NEAR_HOME = [q + 0.05 for q in HOME]
HOLD = Trajectory(t=[0.0, 0.5], q=[HOME, HOME])


def _world() -> WorldState:
    return WorldState(scene=SCENE, q=HOME)


def sample_requests(service: str) -> list[tuple[str, Message]]:
    """One valid request per method, in an order that works on a fresh instance."""
    pick = Action(name="pick", args=["object_2", "table"])
    if service == "task_planner":
        return [
            (
                "plan",
                PlanRequest(
                    objects=["object_0"],
                    surfaces=["table"],
                    init=[Fact(name="on", args=["object_0", "table"])],
                    goal=[Fact(name="inHand", args=["object_0"])],
                ),
            )
        ]
    if service == "reasoner":
        return [("check", CheckRequest(state=_world(), actions=[pick]))]
    if service == "motion_planner":
        g = ActionGeometry(
            action=pick,
            object_id="object_2",
            pre_q=NEAR_HOME,
            q=NEAR_HOME,
            post_q=NEAR_HOME,
            grasp=Pose(),
            object_pose=SCENE.objects[2].pose,
        )
        return [("plan", MotionRequest(state=_world(), geometry=g))]
    if service == "simulator":
        return [
            ("create", CreateWorld(run_id="c1", scene=SCENE)),
            ("observe", RunRef(run_id="c1")),
            (
                "execute",
                ExecuteRequest(
                    run_id="c1",
                    action=pick,
                    object_id="object_2",
                    gripper="open",
                    approach=HOLD,
                    engage=HOLD,
                    retreat=HOLD,
                ),
            ),
            ("scene", RunRef(run_id="c1")),
            ("destroy", RunRef(run_id="c1")),
        ]
    if service == "executive":
        req = RunRequest(scenario="clutter_table/15/problem_0")
        return [
            ("start", StartRun(run_id="e1", request=req, scene=SCENE)),
            ("cancel", RunRef(run_id="e1")),
            ("history", RunHistoryRequest(run_id="e1")),
        ]
    raise AssertionError(service)


SERVICES = sorted(METHODS)


@pytest.mark.parametrize("service", SERVICES)
def test_service_answers_its_keys_with_registered_types(
    service: str, spawn: Spawn, client: Client
) -> None:
    spawn(service)
    samples = sample_requests(service)
    assert {name for name, _ in samples} | {"ping"} == set(METHODS[service])
    assert client.ping(service).service == service
    for name, req in samples:
        m = method(service, name)
        reply = client.call(service, name, req, m.reply)
        assert isinstance(reply, m.reply), f"{service}/{name} answered {type(reply).__name__}"


@pytest.mark.parametrize("service", SERVICES)
def test_malformed_payload_gets_typed_error_and_service_keeps_serving(
    service: str, spawn: Spawn, bus: tuple[BusConfig, zenoh.Session], client: Client
) -> None:
    config, session = bus
    spawn(service)
    (instance,) = client.instances(service)
    for m in METHODS[service].values():
        if m.name == "ping":
            continue
        for garbage in (b"\x00\xffnot json", b'{"unexpected": [1, 2]}', b"[]"):
            replies = list(
                session.get(
                    m.key(config.namespace, instance),
                    payload=garbage,
                    encoding=encoding_for(m.request),
                    timeout=10,
                )
            )
            assert len(replies) == 1 and replies[0].err is not None, f"{m.name}: {replies}"
            info = ErrorInfo.model_validate_json(replies[0].err.payload.to_bytes())
            assert info.code == "invalid_request" and info.message
    assert client.ping(service).instance == instance


def test_invalid_field_is_named(spawn: Spawn, client: Client) -> None:
    spawn("task_planner")
    bad = PlanRequest(
        objects=["object_0"],
        surfaces=["table"],
        init=[Fact(name="levitating", args=["object_0"])],
        goal=[Fact(name="inHand", args=["object_0"])],
    )
    with pytest.raises(ServiceError) as info:
        client.call("task_planner", "plan", bad, method("task_planner", "plan").reply)
    assert info.value.code == "invalid_request" and "init" in info.value.message


def test_call_to_a_stopped_service_is_unavailable(spawn: Spawn, client: Client) -> None:
    proc = spawn("reasoner")
    proc.terminate()
    proc.wait(timeout=15)
    deadline = time.monotonic() + 10
    while client.instances("reasoner") and time.monotonic() < deadline:
        time.sleep(0.1)  # its liveliness token goes away with its session
    ((name, req),) = sample_requests("reasoner")
    with pytest.raises(ServiceError) as info:
        client.call("reasoner", name, req, method("reasoner", name).reply, timeout_s=2.0)
    assert info.value.code == "unavailable"


def test_simulator_answers_one_world_while_others_execute(spawn: Spawn, client: Client) -> None:
    """Two long executes on two worlds do not hold up an observe of a third: the
    observe's reply comes while both executes are still running."""
    spawn("simulator")
    long_hold = Trajectory(t=[0.0, 20.0], q=[HOME, HOME])
    for run_id in ("w1", "w2", "w3"):
        client.call("simulator", "create", CreateWorld(run_id=run_id, scene=SCENE), WorldCreated)
    done: list[str] = []

    def execute(run_id: str) -> None:
        req = ExecuteRequest(
            run_id=run_id,
            action=Action(name="pick", args=["object_2", "table"]),
            object_id="object_2",
            gripper="open",
            approach=long_hold,
            engage=HOLD,
            retreat=HOLD,
        )
        client.call("simulator", "execute", req, ExecuteReply)
        done.append(run_id)

    threads = [threading.Thread(target=execute, args=(r,)) for r in ("w1", "w2")]
    for t in threads:
        t.start()
    time.sleep(0.5)  # both executes have reached the simulator
    obs = client.call("simulator", "observe", RunRef(run_id="w3"), Observation)
    finished_before_observe = list(done)
    for t in threads:
        t.join()
    assert obs.sim_time_s < long_hold.duration and len(obs.objects) == len(SCENE.objects)
    assert finished_before_observe == [] and sorted(done) == ["w1", "w2"]


def test_the_simulator_puts_world_frames_of_a_watched_run(
    spawn: Spawn, client: Client, bus: tuple[BusConfig, zenoh.Session]
) -> None:
    """An execute watched on `run/<id>/world` sends frames about every 0.1 s of robot
    time, in order, with the arm's joints and every object in each."""
    config, session = bus
    spawn("simulator")
    hold = Trajectory(t=[0.0, 2.0], q=[HOME, HOME])
    frames: list[WorldFrame] = []

    def execute(run_id: str) -> None:
        client.call("simulator", "create", CreateWorld(run_id=run_id, scene=SCENE), WorldCreated)
        req = ExecuteRequest(
            run_id=run_id, action=Action(name="pick", args=["object_2", "table"]),
            object_id="object_2", gripper="open", approach=hold, engage=HOLD, retreat=HOLD,
        )
        client.call("simulator", "execute", req, ExecuteReply)

    sub = session.declare_subscriber(
        world_key(config.namespace, "*"),
        lambda s: frames.append(WorldFrame.model_validate_json(s.payload.to_bytes())),
    )
    try:
        time.sleep(0.5)  # the subscription reaches the simulator's publisher
        execute("watched")
        time.sleep(0.5)
    finally:
        sub.undeclare()
    assert frames and {f.run_id for f in frames} == {"watched"}
    assert [f.seq for f in frames] == list(range(len(frames)))
    steps = np.diff([f.sim_time_s for f in frames])
    assert np.allclose(steps, 0.1, atol=0.01) and len(frames) >= 15  # >= 1.5 s of 2 s
    assert all(len(f.q) == len(HOME) and set(f.objects) == {o.id for o in SCENE.objects}
               for f in frames)
