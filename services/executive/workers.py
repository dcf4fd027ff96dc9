"""The loop's `Workers` over the bus: typed calls, patience with services that are down."""

from __future__ import annotations

import time
import zlib
from collections.abc import Callable
from typing import TypeVar

from proto.messages import (
    Ack,
    CheckReply,
    CheckRequest,
    CreateWorld,
    ExecuteReply,
    ExecuteRequest,
    Message,
    MotionReply,
    MotionRequest,
    Observation,
    PlanReply,
    PlanRequest,
    RunRef,
    WorldCreated,
)
from services.common.bus import Client, InstanceGone, ServiceError

R = TypeVar("R", bound=Message)

# How long one call waits for a live instance before the outage is reported (as a
# `service_unavailable` event) and the call is tried again.
DISCOVERY_S = 3.0


class BusWorkers:
    """Calls each worker; `unavailable` is retried until `patience_s` has passed.

    A run sticks to the simulator instance that created its world, since worlds live
    in that process; the stateless workers are chosen afresh for every call.
    """

    def __init__(
        self,
        client: Client,
        patience_s: float = 120.0,
        on_unavailable: Callable[[str, str], None] | None = None,
    ) -> None:
        self._client = client
        self._patience = patience_s
        self._on_unavailable = on_unavailable or (lambda _svc, _msg: None)
        self._simulator: str | None = None

    def _call(
        self, service: str, method: str, req: Message, reply: type[R], instance: str | None = None
    ) -> R:
        deadline = time.monotonic() + self._patience
        while True:
            try:
                return self._client.call(
                    service, method, req, reply, instance=instance, discovery_s=DISCOVERY_S
                )
            except InstanceGone:
                raise  # the simulator that held the run's world is gone: nothing to wait for
            except ServiceError as exc:
                if exc.code != "unavailable" or time.monotonic() > deadline:
                    raise
                self._on_unavailable(service, exc.message)
                time.sleep(1.0)

    def plan(self, req: PlanRequest) -> PlanReply:
        return self._call("task_planner", "plan", req, PlanReply)

    def check(self, req: CheckRequest) -> CheckReply:
        return self._call("reasoner", "check", req, CheckReply)

    def motion(self, req: MotionRequest) -> MotionReply:
        return self._call("motion_planner", "plan", req, MotionReply)

    def create(self, req: CreateWorld) -> WorldCreated:
        deadline = time.monotonic() + self._patience
        while not (live := self._client.instances("simulator")):
            if time.monotonic() > deadline:
                raise ServiceError("unavailable", "simulator: no live instance")
            self._on_unavailable("simulator", "no live instance")
            time.sleep(1.0)
        # Spread runs over the simulators; a run then stays with the one it got.
        self._simulator = live[zlib.crc32(req.run_id.encode()) % len(live)]
        return self._call("simulator", "create", req, WorldCreated, self._simulator)

    def execute(self, req: ExecuteRequest) -> ExecuteReply:
        return self._call("simulator", "execute", req, ExecuteReply, self._simulator)

    def observe(self, req: RunRef) -> Observation:
        return self._call("simulator", "observe", req, Observation, self._simulator)

    def destroy(self, req: RunRef) -> Ack:
        return self._call("simulator", "destroy", req, Ack, self._simulator)
