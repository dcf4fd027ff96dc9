"""The one registry of key expressions and their request/reply types.

Key space (``ns`` comes from config, so tests and runs stay apart):
  <ns>/alive/<service>/<instance>               liveliness token of a live instance
  <ns>/svc/<service>/<instance>/<method>        a complete queryable (request/reply)
  <ns>/run/<run_id>/events                      progress events of one run
  <ns>/run/<run_id>/world                       the run's world while it executes (frames)
  <ns>/hold/<service>/<instance>/<run_id>       liveliness token: this instance holds this run

Liveliness lives under ``alive`` rather than DESIGN.md's ``@alive``: chunks that start
with ``@`` are verbatim in Zenoh 1.x and no wildcard ever matches them, which makes
``<ns>/**`` debugging subscriptions silently blind to them.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydantic import BaseModel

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
    Ping,
    PlanReply,
    PlanRequest,
    Pong,
    RunRef,
    WorldCreated,
    WorldFrame,
    WorldScene,
)
from proto.runs import RunAccepted, RunEvent, RunHistory, RunHistoryRequest, StartRun

SCHEMA_PREFIX = "rhtamp.v1"
SERVICES = ("task_planner", "reasoner", "motion_planner", "simulator", "executive")
# The 3D viewer: not a worker (nothing calls it over the bus; browsers reach it on its
# own port), but a principal that watches runs.
VIEWER = "viewer"
# The port browsers reach it on, unless a deployment says otherwise.
VIEWER_PORT = 8080
# Who logs in to the bus: every service as itself, the viewer, the gateway, and `cli`
# (the local clients of `rhtamp solve` and `rhtamp bench`). The router's access control
# is built from the tables below, so a method's callers are written down once, here.
PRINCIPALS = (*SERVICES, VIEWER, "gateway", "cli")
# Who starts and follows runs; the executive calls every worker and the simulator.
RUN_CLIENTS = frozenset({"gateway", "cli"})
# Who may follow a run without starting one: run clients and the viewer.
RUN_WATCHERS = RUN_CLIENTS | {VIEWER}
# Only the executive publishes run events; only run clients receive them.
EVENT_PUBLISHERS = frozenset({"executive"})
EVENT_SUBSCRIBERS = RUN_CLIENTS
# Only the simulator publishes a run's world frames; run clients and the viewer watch.
FRAME_PUBLISHERS = frozenset({"simulator"})
FRAME_SUBSCRIBERS = RUN_WATCHERS


@dataclass(frozen=True)
class Method:
    service: str
    name: str
    request: type[Message]
    reply: type[Message]
    timeout_s: float
    # Principals allowed to call it (besides the service itself, for its health check).
    callers: frozenset[str] = frozenset({"executive"})

    def key(self, ns: str, instance: str) -> str:
        return f"{ns}/svc/{self.service}/{instance}/{self.name}"


def _ping(service: str) -> Method:
    return Method(service, "ping", Ping, Pong, 2.0, frozenset(PRINCIPALS))


# Timeouts are the caller's patience, set above each service's own internal limit
# (Fast Downward 10 s, OMPL 10 s x 3 attempts), so a slow answer is not cut short.
METHODS: dict[str, dict[str, Method]] = {
    "task_planner": {
        "ping": _ping("task_planner"),
        "plan": Method("task_planner", "plan", PlanRequest, PlanReply, 30.0),
    },
    "reasoner": {
        "ping": _ping("reasoner"),
        # A whole-plan check (h = inf) of a 30-40 object table, with its placements
        # redrawn, took over 120 s on 2 shared cores (clutter_table/30/problem_0, Panda):
        # the call may take as long as a trial may.
        "check": Method("reasoner", "check", CheckRequest, CheckReply, 600.0),
    },
    "motion_planner": {
        "ping": _ping("motion_planner"),
        "plan": Method("motion_planner", "plan", MotionRequest, MotionReply, 150.0),
    },
    "simulator": {
        "ping": _ping("simulator"),
        "create": Method("simulator", "create", CreateWorld, WorldCreated, 30.0),
        "execute": Method("simulator", "execute", ExecuteRequest, ExecuteReply, 120.0),
        "observe": Method("simulator", "observe", RunRef, Observation, 10.0),
        "destroy": Method("simulator", "destroy", RunRef, Ack, 10.0),
        # What a viewer that joins mid-run draws before the frames move it.
        "scene": Method("simulator", "scene", RunRef, WorldScene, 10.0, RUN_WATCHERS),
    },
    "executive": {
        "ping": _ping("executive"),
        "start": Method("executive", "start", StartRun, RunAccepted, 10.0, RUN_CLIENTS),
        "cancel": Method("executive", "cancel", RunRef, Ack, 10.0, RUN_CLIENTS),
        # The executive's own record of a run's events: the truth a client stores.
        "history": Method(
            "executive", "history", RunHistoryRequest, RunHistory, 10.0, RUN_WATCHERS
        ),
    },
}

EVENT_TYPE = RunEvent
# What is put on a run's world key.
FRAME_TYPE = WorldFrame


def method(service: str, name: str) -> Method:
    try:
        return METHODS[service][name]
    except KeyError:
        raise KeyError(f"no method {service}/{name} in the registry") from None


def alive_key(ns: str, service: str, instance: str) -> str:
    return f"{ns}/alive/{service}/{instance}"


def alive_pattern(ns: str, service: str = "*") -> str:
    return f"{ns}/alive/{service}/*"


def parse_alive_key(key: str) -> tuple[str, str]:
    """(service, instance) of a liveliness key."""
    parts = key.split("/")
    return parts[-2], parts[-1]


def events_key(ns: str, run_id: str) -> str:
    return f"{ns}/run/{run_id}/events"


def world_key(ns: str, run_id: str) -> str:
    return f"{ns}/run/{run_id}/world"


def run_id_of_key(key: str, leaf: str) -> str | None:
    """The run id of `<ns>/run/<id>/<leaf>` (`events`, `world`), or None for any other key."""
    parts = key.split("/")
    if len(parts) >= 3 and parts[-1] == leaf and parts[-3] == "run":
        return parts[-2]
    return None


def hold_key(ns: str, service: str, instance: str, run_id: str) -> str:
    return f"{ns}/hold/{service}/{instance}/{run_id}"


def hold_pattern(ns: str, service: str = "*", instance: str = "*", run_id: str = "*") -> str:
    return f"{ns}/hold/{service}/{instance}/{run_id}"


def parse_hold_key(key: str) -> tuple[str, str, str]:
    """(service, instance, run_id) of a hold token's key."""
    parts = key.split("/")
    return parts[-3], parts[-2], parts[-1]


def schema_name(model: type[BaseModel]) -> str:
    return f"{SCHEMA_PREFIX}.{model.__name__}"
