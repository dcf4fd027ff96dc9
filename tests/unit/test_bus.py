"""The request/reply layer on a real Zenoh session: typed replies, typed errors."""

from __future__ import annotations

import os
import threading
import time

import pytest
import zenoh

from proto.keys import method
from proto.messages import Ack, Ping, PlanReply, PlanRequest, Pong, RunRef
from proto.runs import RunAccepted, StartRun
from services.common.bus import Client, ServiceError, encoding_for, serve
from services.common.config import BusConfig


def test_config_rejects_bad_mode_and_namespace() -> None:
    with pytest.raises(ValueError, match="mode"):
        BusConfig(mode="bogus")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="namespace"):
        BusConfig(namespace="a/*")
    env = BusConfig(mode="client", connect=["tcp/h:1"], namespace="x").env()
    assert BusConfig.from_env(env) == BusConfig(mode="client", connect=["tcp/h:1"], namespace="x")


def test_typed_reply_error_and_service_keeps_serving(
    bus: tuple[BusConfig, zenoh.Session], client: Client
) -> None:
    config, session = bus
    seen: list[str] = []

    def start(req: StartRun) -> RunAccepted:
        seen.append(req.run_id)
        return RunAccepted(run_id=req.run_id, executive="t1")

    def cancel(req: RunRef) -> Ack:
        raise ServiceError("infeasible", f"run_id: {req.run_id} cannot be cancelled", "run_id")

    handlers = {"start": start, "cancel": cancel, "history": cancel}
    with serve(session, config.namespace, "executive", "t1", handlers):
        assert client.instances("executive") == ["t1"]
        assert client.ping("executive") == Pong(service="executive", instance="t1", pid=os.getpid())
        # Garbage on the wire: a typed error naming the field, not a dead service.
        m = method("executive", "start")
        replies = list(
            session.get(
                m.key(config.namespace, "t1"),
                payload='{"run_id": 5}',
                encoding=encoding_for(m.request),
                timeout=5,
            )
        )
        assert len(replies) == 1 and replies[0].err is not None
        assert b'"invalid_request"' in replies[0].err.payload.to_bytes()
        replies = list(
            session.get(m.key(config.namespace, "t1"), payload=b"\xff not json", timeout=5)
        )
        assert (
            replies[0].err is not None and b"invalid_request" in replies[0].err.payload.to_bytes()
        )
        with pytest.raises(ServiceError) as info:
            client.call("executive", "cancel", RunRef(run_id="r9"), Ack)
        assert info.value.code == "infeasible" and info.value.field == "run_id"
        # ... and it still serves.
        with pytest.raises(ServiceError, match="cannot be cancelled"):
            client.call("executive", "cancel", RunRef(run_id="r10"), Ack)


def test_call_without_instance_is_unavailable_after_timeout(client: Client) -> None:
    t0 = time.monotonic()
    with pytest.raises(ServiceError) as info:
        client.call("reasoner", "ping", method("reasoner", "ping").request(), Pong, timeout_s=1.5)
    assert info.value.code == "unavailable"
    assert time.monotonic() - t0 >= 1.4  # it waited for an instance, then gave up


def test_round_robin_between_instances(
    bus: tuple[BusConfig, zenoh.Session], client: Client
) -> None:
    config, session = bus
    with (
        serve(session, config.namespace, "task_planner", "a", {"plan": lambda r: r}),
        serve(session, config.namespace, "task_planner", "b", {"plan": lambda r: r}),
    ):
        answered = {client.ping("task_planner").instance for _ in range(4)}
    assert answered == {"a", "b"}


def test_discovery_bound_reports_an_outage_early(client: Client) -> None:
    t0 = time.monotonic()
    with pytest.raises(ServiceError) as info:
        client.call("reasoner", "ping", Ping(), Pong, timeout_s=60.0, discovery_s=0.5)
    assert info.value.code == "unavailable"
    assert time.monotonic() - t0 < 30  # it did not sit out the 60 s call timeout


def test_ping_is_answered_while_every_worker_is_busy(
    bus: tuple[BusConfig, zenoh.Session], client: Client
) -> None:
    """A health check pings: a service whose workers are all on long requests still
    answers it, or an orchestrator would replace a replica for being busy."""
    config, session = bus
    release = threading.Event()
    started = threading.Semaphore(0)

    def plan(req: PlanRequest) -> PlanReply:
        started.release()
        release.wait(30)
        return PlanReply(status="solved")

    def call() -> None:
        request = PlanRequest(objects=[], surfaces=[], init=[], goal=[])
        client.call("task_planner", "plan", request, PlanReply, timeout_s=30)

    with serve(session, config.namespace, "task_planner", "busy", {"plan": plan}, workers=2):
        calls = [threading.Thread(target=call) for _ in range(3)]  # 2 on workers, 1 queued
        for t in calls:
            t.start()
        assert started.acquire(timeout=10) and started.acquire(timeout=10)
        try:
            assert client.ping("task_planner", timeout_s=2.0).instance == "busy"
        finally:
            release.set()
            for t in calls:
                t.join(timeout=30)
