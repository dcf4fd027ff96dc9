"""The authenticated, least-privilege bus on real sessions: a TLS router on loopback that
requires logins and enforces the access control built from proto.keys, with secrets
made for each test run by services.common.bus_secrets. No mocks: every "denied" below
is the router dropping a real message, checked against an allowed control."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import pytest
import zenoh

from clients.local import free_port
from proto.keys import PRINCIPALS, events_key, method, world_key
from proto.messages import (
    Ack,
    CreateWorld,
    ExecuteReply,
    ExecuteRequest,
    Message,
    Observation,
    RunRef,
    WorldCreated,
    WorldFrame,
    WorldScene,
)
from proto.runs import RunAccepted, RunEvent, RunRequest, StartRun
from services.common.bus import Client, Handler, ServiceError, encoding_for, serve
from services.common.bus_secrets import ROUTER, ensure_secrets
from services.common.config import BusConfig, BusOpenError, open_session
from services.common.healthcheck import check
from services.common.runtime import default_instance
from services.common.scenarios import load_scene
from services.router.acl import MESSAGE_KINDS, access_control, router_config

SCENE = load_scene("clutter_table/15/problem_0")


@dataclass
class SecureBus:
    namespace: str
    port: int
    secrets: Path

    @property
    def endpoint(self) -> str:
        return f"tls/127.0.0.1:{self.port}"

    def login(self, principal: str, namespace: str | None = None) -> BusConfig:
        base = BusConfig(
            mode="client",
            connect=[self.endpoint],
            namespace=namespace or self.namespace,
            connect_timeout_ms=5000,
        )
        return base.with_secrets(self.secrets / principal)


@pytest.fixture(scope="module")
def secrets_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return ensure_secrets(tmp_path_factory.mktemp("secrets") / "bus", namespace="test")


@pytest.fixture()
def secure(secrets_dir: Path) -> Iterator[SecureBus]:
    port = free_port()
    ns = f"sec-{uuid.uuid4().hex[:8]}"
    router = BusConfig(mode="router", listen=[f"tls/127.0.0.1:{port}"], namespace=ns).with_secrets(
        secrets_dir / ROUTER
    )
    with zenoh.open(router_config(router)):
        yield SecureBus(ns, port, secrets_dir)


def _collector() -> tuple[list[RunEvent], threading.Event, Callable[[zenoh.Sample], None]]:
    """A subscriber callback that only appends (never blocks in Zenoh's thread)."""
    got: list[RunEvent] = []
    genuine = threading.Event()

    def on_sample(s: zenoh.Sample) -> None:
        ev = RunEvent.model_validate_json(s.payload.to_bytes())
        got.append(ev)
        if ev.message == "genuine":
            genuine.set()

    return got, genuine, on_sample


def _put(session: zenoh.Session, key: str, ev: RunEvent) -> None:
    session.put(key, ev.model_dump_json(), encoding=encoding_for(RunEvent))


def test_secrets_layout_is_least_privilege_and_idempotent(secrets_dir: Path) -> None:
    assert stat.S_IMODE(secrets_dir.stat().st_mode) == 0o700
    for principal in PRINCIPALS:
        folder = secrets_dir / principal
        expected = ["ca.pem", "password", "user"]
        if principal == "gateway":  # the REST API's keys are the gateway's secret too
            expected = ["api-keys", *expected]
        if principal in ("gateway", "viewer"):  # both hold the view links' secret
            expected = sorted([*expected, "view-secret"])
        assert sorted(p.name for p in folder.iterdir()) == expected
        assert stat.S_IMODE(folder.stat().st_mode) == 0o700
        assert all(stat.S_IMODE(p.stat().st_mode) == 0o600 for p in folder.iterdir())
        assert (folder / "user").read_text() == principal
    router = secrets_dir / ROUTER
    assert {"cert.pem", "key.pem", "ca.pem", "users.txt"} <= {p.name for p in router.iterdir()}
    users = dict(line.split(":", 1) for line in (router / "users.txt").read_text().splitlines())
    for principal in PRINCIPALS:
        assert users[principal] == (secrets_dir / principal / "password").read_text()
    assert len(set(users.values())) == len(users)  # every password its own
    view = (secrets_dir / "gateway" / "view-secret").read_bytes()
    assert len(view) > 32 and (secrets_dir / "viewer" / "view-secret").read_bytes() == view
    before = {p: p.read_bytes() for p in secrets_dir.rglob("*") if p.is_file()}
    ensure_secrets(secrets_dir, namespace="test")
    assert {p: p.read_bytes() for p in secrets_dir.rglob("*") if p.is_file()} == before


def test_forged_run_events_never_reach_a_subscriber(secure: SecureBus) -> None:
    """(a) Only the executive publishes run events: a reasoner's or a cli's forged
    `run_finished` and forged early-seq event are dropped, the executive's arrives."""
    ns, run = secure.namespace, "r1"
    got, genuine, on_sample = _collector()
    finished = RunEvent(run_id=run, seq=99, kind="run_finished", message="forged: finished")
    early = RunEvent(run_id=run, seq=1, kind="run_started", message="forged: early seq")
    with open_session(secure.login("gateway")) as gw:
        sub = gw.declare_subscriber(events_key(ns, "*"), on_sample)
        time.sleep(0.5)  # let the subscription reach the router
        for forger in ("reasoner", "cli"):
            with open_session(secure.login(forger)) as s:
                _put(s, events_key(ns, run), finished)
                _put(s, events_key(ns, run), early)
                time.sleep(0.2)
        with open_session(secure.login("executive")) as ex:
            ev = RunEvent(run_id=run, seq=1, kind="run_started", message="genuine")
            _put(ex, events_key(ns, run), ev)
            assert genuine.wait(5), "the executive's event did not arrive"
        time.sleep(1.0)  # time for anything forged still in flight
        sub.undeclare()
    assert [e.message for e in got] == ["genuine"]


def _sim_handlers(seen: list[str]) -> dict[str, Handler]:
    def create(req: CreateWorld) -> WorldCreated:
        seen.append("create")
        return WorldCreated(run_id=req.run_id, q=[0.0])

    def observe(req: RunRef) -> Observation:
        seen.append("observe")
        raise ServiceError("infeasible", f"run_id: no world {req.run_id}", "run_id")

    def execute(req: ExecuteRequest) -> ExecuteReply:
        seen.append("execute")
        raise ServiceError("infeasible", "no world")

    def destroy(req: RunRef) -> Ack:
        seen.append(f"destroy {req.run_id}")
        return Ack()

    def scene(req: RunRef) -> WorldScene:
        seen.append(f"scene {req.run_id}")
        return WorldScene(run_id=req.run_id, scene=SCENE)

    return {
        "create": create, "observe": observe, "execute": execute, "destroy": destroy,
        "scene": scene,
    }


def _raw_get(session: zenoh.Session, key: str, request: Message) -> list[zenoh.Reply]:
    return list(
        session.get(
            key, payload=request.model_dump_json(), encoding=encoding_for(type(request)), timeout=2
        )
    )


def test_only_registered_callers_reach_a_method(secure: SecureBus) -> None:
    """(b) The simulator only answers the executive, and the executive's `start` only
    the run clients: other principals' queries never reach the serving side."""
    ns = secure.namespace
    sim_seen: list[str] = []
    ex_seen: list[str] = []

    def start(req: StartRun) -> RunAccepted:
        ex_seen.append(f"start {req.run_id}")
        return RunAccepted(run_id=req.run_id, executive="ex1")

    def cancel(req: RunRef) -> Ack:
        ex_seen.append(f"cancel {req.run_id}")
        return Ack()

    ex_handlers: dict[str, Handler] = {"start": start, "cancel": cancel, "history": cancel}
    start_req = StartRun(
        run_id="r1", request=RunRequest(scenario="clutter_table/15/problem_0"), scene=SCENE
    )
    with (
        open_session(secure.login("simulator")) as sim,
        serve(sim, ns, "simulator", "sim1", _sim_handlers(sim_seen)),
        open_session(secure.login("executive")) as ex,
        serve(ex, ns, "executive", "ex1", ex_handlers),
    ):
        caller = Client(ex, ns)
        # Allowed first, so the denials below are not a queryable still propagating.
        assert caller.call("simulator", "destroy", RunRef(run_id="ok"), Ack) == Ack()
        with open_session(secure.login("gateway")) as gw:
            accepted = Client(gw, ns).call("executive", "start", start_req, RunAccepted)
        assert accepted == RunAccepted(run_id="r1", executive="ex1")
        # The viewer reads a world's scene, and may do nothing else to it.
        with open_session(secure.login("viewer")) as v:
            got = Client(v, ns).call("simulator", "scene", RunRef(run_id="seen"), WorldScene)
        assert got.run_id == "seen"
        for intruder in ("reasoner", "gateway", "viewer"):
            with open_session(secure.login(intruder)) as s:
                key = method("simulator", "destroy").key(ns, "sim1")
                assert _raw_get(s, key, RunRef(run_id=f"by-{intruder}")) == []
                with pytest.raises(ServiceError) as info:
                    Client(s, ns).call(
                        "simulator", "destroy", RunRef(run_id="x"), Ack, timeout_s=1.5
                    )
                assert info.value.code == "unavailable"
        with open_session(secure.login("reasoner")) as s:
            forged = start_req.model_copy(update={"run_id": "r2"})
            assert _raw_get(s, method("executive", "start").key(ns, "ex1"), forged) == []
            assert (
                _raw_get(s, method("executive", "cancel").key(ns, "ex1"), RunRef(run_id="r1")) == []
            )
    assert sim_seen == ["destroy ok", "scene seen"]
    assert ex_seen == ["start r1"]


def test_matching_status_follows_the_grants(secure: SecureBus) -> None:
    """Allowed callers and the publisher learn that a matching queryable or subscriber
    exists (DESIGN.md's "wait for matching"); a principal without the grant does not."""
    ns = secure.namespace
    key = method("simulator", "destroy").key(ns, "sim1")
    with (
        open_session(secure.login("simulator")) as sim,
        serve(sim, ns, "simulator", "sim1", _sim_handlers([])),
        open_session(secure.login("gateway")) as gw,
        open_session(secure.login("executive")) as ex,
        open_session(secure.login("reasoner")) as rs,
    ):
        sub = gw.declare_subscriber(events_key(ns, "*"), lambda _s: None)
        allowed = ex.declare_querier(key)
        publisher = ex.declare_publisher(events_key(ns, "r1"))
        denied = rs.declare_querier(key)
        deadline = time.monotonic() + 5
        while not (allowed.matching_status.matching and publisher.matching_status.matching):
            assert time.monotonic() < deadline, "no matching status for the allowed side"
            time.sleep(0.1)
        assert not denied.matching_status.matching
        for obj in (sub, allowed, publisher, denied):
            obj.undeclare()


def test_wrong_password_fails_open_quickly_and_clearly(secure: SecureBus, tmp_path: Path) -> None:
    """(c) A refused login is an error naming the endpoint and the login, not a hang."""
    wrong = tmp_path / "password"
    wrong.write_text("not-the-password")
    cfg = replace(secure.login("executive"), password_file=str(wrong))
    t0 = time.monotonic()
    with pytest.raises(BusOpenError) as info:
        open_session(cfg)
    assert time.monotonic() - t0 < 20
    msg = str(info.value)
    assert secure.endpoint in msg and "refused the login of 'executive'" in msg
    # The right password, same everything else, opens at once.
    with open_session(secure.login("executive")) as s:
        assert list(s.info.routers_zid())


def test_service_with_wrong_password_exits_with_the_message(
    secure: SecureBus, tmp_path: Path
) -> None:
    """(c) A service process given a wrong password exits by itself, saying why."""
    wrong = tmp_path / "password"
    wrong.write_text("not-the-password")
    cfg = replace(secure.login("task_planner"), password_file=str(wrong), connect_timeout_ms=3000)
    env = {**os.environ, **cfg.env(), "RHTAMP_INSTANCE": "tp-wrong"}
    t0 = time.monotonic()
    proc = subprocess.run(
        [sys.executable, "-m", "services.task_planner"],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert time.monotonic() - t0 < 20
    assert proc.returncode != 0
    assert "refused the login of 'task_planner'" in proc.stderr
    assert secure.endpoint in proc.stderr


def test_default_client_connect_is_bounded() -> None:
    cfg = BusConfig.from_env({"RHTAMP_ZENOH_MODE": "client", "RHTAMP_ZENOH_CONNECT": "tcp/h:1"})
    assert 0 < cfg.connect_timeout_ms <= 30_000
    assert cfg.zenoh_config().get_json("connect/timeout_ms") == str(cfg.connect_timeout_ms)


def test_session_without_the_ca_or_on_plain_tcp_fails_clearly(
    secure: SecureBus, secrets_dir: Path, tmp_path: Path
) -> None:
    """(d) No CA, a foreign CA, a plain tcp endpoint or no login: each fails clearly."""
    good = secure.login("executive")
    no_ca = replace(good, tls_ca=None)
    with pytest.raises(ValueError, match="root CA"):
        no_ca.zenoh_config()
    foreign = ensure_secrets(tmp_path / "other")  # another deployment's CA
    with pytest.raises(BusOpenError, match="certificate was refused") as info:
        open_session(replace(good, tls_ca=str(foreign / "executive" / "ca.pem")))
    assert secure.endpoint in str(info.value)
    plain = f"tcp/127.0.0.1:{secure.port}"
    with pytest.raises(BusOpenError, match="tls/ against tcp/") as info:
        open_session(replace(good, connect=[plain]))
    assert plain in str(info.value)
    anonymous = replace(good, user=None, password_file=None)
    with pytest.raises(BusOpenError, match="requires a login"):
        open_session(anonymous)


def test_acl_of_one_namespace_denies_another(secure: SecureBus) -> None:
    """(e) The rules name only their own namespace, and the router holds to it: the
    executive may neither publish into nor serve under another namespace's keys."""
    ns, other = secure.namespace, f"{secure.namespace}-other"
    acl = access_control(ns)
    keys = [k for rule in acl["rules"] for k in rule["key_exprs"]]
    assert keys and all(k.startswith(f"{ns}/") for k in keys)
    assert {m for rule in acl["rules"] for m in rule["messages"]} <= set(MESSAGE_KINDS)
    assert acl["default_permission"] == "deny"
    got, genuine, on_sample = _collector()
    with open_session(secure.login("gateway")) as gw:
        subs = [gw.declare_subscriber(events_key(n, "*"), on_sample) for n in (other, ns)]
        time.sleep(0.5)
        with open_session(secure.login("executive")) as ex:
            _put(ex, events_key(other, "r1"), RunEvent(run_id="r1", seq=1, kind="run_started"))
            _put(
                ex,
                events_key(ns, "r1"),
                RunEvent(run_id="r1", seq=1, kind="run_started", message="genuine"),
            )
            assert genuine.wait(5)
        time.sleep(1.0)
        for sub in subs:
            sub.undeclare()
    assert [e.message for e in got] == ["genuine"]
    seen: list[str] = []
    with (
        open_session(secure.login("simulator", namespace=other)) as sim,
        serve(sim, other, "simulator", "sim1", _sim_handlers(seen)),
        open_session(secure.login("executive", namespace=other)) as ex,
    ):
        time.sleep(0.5)
        assert Client(ex, other).instances("simulator") == []
        key = method("simulator", "destroy").key(other, "sim1")
        assert _raw_get(ex, key, RunRef(run_id="x")) == []
    assert seen == []


def test_health_checks_log_in_with_the_containers_own_credentials(
    secure: SecureBus, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The router's check logs in as `router`; a service's check pings its own
    instance as that service (the only call the ACL grants a worker)."""
    router = BusConfig(
        mode="router", listen=[secure.endpoint], namespace=secure.namespace
    ).with_secrets(secure.secrets / ROUTER)
    assert check("router", router) == "router: reachable"
    monkeypatch.setenv("RHTAMP_INSTANCE", "tp-health")
    cfg = secure.login("task_planner")
    with (
        open_session(cfg) as s,
        serve(
            s,
            secure.namespace,
            "task_planner",
            default_instance("task_planner"),
            {"plan": lambda r: r},
        ),
    ):
        assert check("task_planner", cfg).startswith("task_planner/tp-health: ok")


def test_secured_config_round_trips_through_env_and_secrets_folder(secrets_dir: Path) -> None:
    """A parent hands a child its secured config through the environment, and
    RHTAMP_SECRETS alone fills the CA, user and password file."""
    cfg = BusConfig(mode="client", connect=["tls/router:7447"], namespace="x").with_secrets(
        secrets_dir / "gateway"
    )
    assert cfg.user == "gateway" and cfg.tls_ca and cfg.password_file
    assert BusConfig.from_env(cfg.env()) == cfg
    from_folder = BusConfig.from_env(
        {
            "RHTAMP_ZENOH_MODE": "client",
            "RHTAMP_ZENOH_CONNECT": "tls/router:7447",
            "RHTAMP_NAMESPACE": "x",
            "RHTAMP_SECRETS": str(secrets_dir / "gateway"),
        }
    )
    assert from_folder == cfg
    router = BusConfig.from_env(
        {"RHTAMP_ZENOH_MODE": "router", "RHTAMP_SECRETS": str(secrets_dir / ROUTER)}
    )
    assert router.users_file and router.tls_cert and router.tls_key
    on = router_config(router).get_json("access_control/enabled")
    off = router_config(replace(router, access_control=False)).get_json("access_control/enabled")
    assert (on, off) == ("true", "false")


def test_only_the_simulator_puts_world_frames(secure: SecureBus) -> None:
    """A viewer draws what arrives on `run/<id>/world`: an executive's or a cli's
    forged frame is dropped by the router, the simulator's arrives."""
    ns = secure.namespace
    got: list[str] = []
    genuine = threading.Event()

    def on_sample(s: zenoh.Sample) -> None:
        frame = WorldFrame.model_validate_json(s.payload.to_bytes())
        got.append(frame.run_id)
        if frame.run_id == "genuine":
            genuine.set()

    def put(session: zenoh.Session, run_id: str) -> None:
        frame = WorldFrame(run_id=run_id, seq=0, q=[0.0])
        payload = frame.model_dump_json()
        session.put(world_key(ns, run_id), payload, encoding=encoding_for(WorldFrame))

    with open_session(secure.login("gateway")) as gw:
        sub = gw.declare_subscriber(world_key(ns, "*"), on_sample)
        time.sleep(0.5)  # let the subscription reach the router
        for forger in ("executive", "cli", "viewer"):
            with open_session(secure.login(forger)) as s:
                put(s, f"forged{forger[:3]}")
                time.sleep(0.2)
        with open_session(secure.login("simulator")) as sim:
            put(sim, "genuine")
            assert genuine.wait(5), "the simulator's frame did not arrive"
        time.sleep(1.0)
        sub.undeclare()
    assert got == ["genuine"]
