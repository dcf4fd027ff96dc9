"""Single-process faults against a real deployment (router, services and gateway as
processes): no run is left `running`, no event lost, no forged event stored."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
import zenoh

from clients.local import free_port
from proto.keys import events_key
from proto.runs import RunEvent, RunResult
from services.common.bus import Client
from services.common.config import BusConfig
from tests.conftest import LOG_DIR, Spawn

KEY = "e2e-key-0123456789abcdef"
HEADERS = {"Authorization": f"Bearer {KEY}"}
RUN = {"scenario": "clutter_table/15/problem_0", "horizon": 4, "seed": 0}
WORKERS = ("task_planner", "reasoner", "motion_planner", "simulator", "executive")


class Gateway:
    def __init__(self, config: BusConfig, db: Path) -> None:
        self.config, self.db = config, db
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> None:
        LOG_DIR.mkdir(parents=True, exist_ok=True)
        log = open(LOG_DIR / f"{self.config.namespace}-gateway.log", "ab")  # noqa: SIM115
        env = {**os.environ, **self.config.env(), "RHTAMP_API_KEYS": f"tester:{KEY}"}
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "services.gateway", "--port", str(self.port),
             "--database", str(self.db)],
            env=env, stdout=log, stderr=subprocess.STDOUT,
        )
        log.close()
        deadline = time.monotonic() + 60
        while True:
            assert self.proc.poll() is None, "gateway exited"
            try:
                if httpx.get(f"{self.base}/healthz", timeout=2).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, "gateway not up after 60 s"
            time.sleep(0.2)

    def kill(self) -> None:
        assert self.proc is not None
        self.proc.kill()
        self.proc.wait()

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def submit(self, body: dict[str, Any] = RUN) -> str:
        r = httpx.post(f"{self.base}/v1/runs", json=body, headers=HEADERS, timeout=10)
        assert r.status_code == 202, r.text
        run_id: str = r.json()["id"]
        return run_id

    def record(self, run_id: str) -> dict[str, Any]:
        r = httpx.get(f"{self.base}/v1/runs/{run_id}", headers=HEADERS, timeout=10)
        assert r.status_code == 200, r.text
        rec: dict[str, Any] = r.json()
        return rec

    def events(self, run_id: str) -> list[dict[str, Any]]:
        out = []
        with httpx.stream(
            "GET", f"{self.base}/v1/runs/{run_id}/events", headers=HEADERS, timeout=600
        ) as s:
            for line in s.iter_lines():
                if line.startswith("data: "):
                    out.append(RunEvent.model_validate_json(line[6:]).model_dump())
        return out

    def wait(self, run_id: str, done: Callable[[dict[str, Any]], bool], timeout_s: float) -> float:
        """Seconds until `done(record)`; fails after `timeout_s`."""
        t0 = time.monotonic()
        while not done(rec := self.record(run_id)):
            assert time.monotonic() - t0 < timeout_s, f"after {timeout_s} s: {rec}"
            time.sleep(0.2)
        return time.monotonic() - t0


@pytest.fixture()
def deployment(
    bus: tuple[BusConfig, zenoh.Session], spawn: Spawn, tmp_path: Path
) -> Iterator[tuple[Gateway, dict[str, subprocess.Popen[bytes]]]]:
    config, _ = bus
    procs = {s: spawn(s) for s in WORKERS}
    gw = Gateway(config, tmp_path / "runs.sqlite3")
    gw.start()
    try:
        yield gw, procs
    finally:
        gw.stop()


def _after_first_execution(gw: Gateway, run_id: str) -> None:
    with httpx.stream(
        "GET", f"{gw.base}/v1/runs/{run_id}/events", headers=HEADERS, timeout=300
    ) as s:
        for line in s.iter_lines():
            if line.startswith("event: execution"):
                return
    raise AssertionError("the run ended before executing anything")


@pytest.mark.parametrize("victim", ["executive", "simulator"])
def test_a_killed_process_never_leaves_its_run_running(
    deployment: tuple[Gateway, dict[str, subprocess.Popen[bytes]]], victim: str
) -> None:
    gw, procs = deployment
    run_id = gw.submit()
    _after_first_execution(gw, run_id)
    procs[victim].kill()
    took = gw.wait(run_id, lambda r: r["status"] != "running", timeout_s=15)
    rec = gw.record(run_id)
    assert rec["status"] == "failed", rec
    assert victim in rec["result"]["message"] and "gone" in rec["result"]["message"]
    assert took < 15


def test_a_gateway_killed_mid_run_stores_every_event_in_order_after_restart(
    deployment: tuple[Gateway, dict[str, subprocess.Popen[bytes]]],
) -> None:
    gw, _ = deployment
    run_id = gw.submit()
    _after_first_execution(gw, run_id)
    gw.kill()
    time.sleep(15)  # the run goes on (and may finish) while no gateway listens
    gw.start()
    gw.wait(run_id, lambda r: r["status"] != "running", timeout_s=300)
    events = gw.events(run_id)
    assert [e["seq"] for e in events] == list(range(1, len(events) + 1))
    assert events[-1]["kind"] == "run_finished"
    final = RunResult.model_validate(events[-1]["data"]["result"])
    rec = gw.record(run_id)
    assert rec["status"] == final.status == "succeeded"


def test_forged_events_on_an_open_bus_are_never_stored(
    deployment: tuple[Gateway, dict[str, subprocess.Popen[bytes]]],
    bus: tuple[BusConfig, zenoh.Session],
) -> None:
    """Even without the bus's access control (local plain mode), the gateway stores
    only what the run's executive recorded."""
    gw, _ = deployment
    config, session = bus
    run_id = gw.submit()
    _after_first_execution(gw, run_id)
    key = events_key(config.namespace, run_id)
    forged_end = RunEvent(
        run_id=run_id, seq=900, kind="run_finished", message="forged",
        data={"result": RunResult(run_id=run_id, status="failed", message="forged").model_dump()},
    )
    early = RunEvent(run_id=run_id, seq=2, kind="replan", message="forged early")
    for ev in (forged_end, early):
        session.put(key, ev.model_dump_json())
    session.put(events_key(config.namespace, "nosuchrun"), b"x" * 500_000)
    gw.wait(run_id, lambda r: r["status"] != "running", timeout_s=300)
    events = gw.events(run_id)
    assert "forged" not in str(events)
    assert [e["seq"] for e in events] == list(range(1, len(events) + 1))
    assert gw.record(run_id)["status"] == "succeeded"
    assert httpx.get(f"{gw.base}/v1/runs/nosuchrun", headers=HEADERS).status_code == 404


def test_a_run_cancelled_over_rest_ends_cancelled_on_its_executive(
    deployment: tuple[Gateway, dict[str, subprocess.Popen[bytes]]],
) -> None:
    gw, _ = deployment
    run_id = gw.submit()
    _after_first_execution(gw, run_id)
    r = httpx.post(f"{gw.base}/v1/runs/{run_id}/cancel", headers=HEADERS, timeout=30)
    assert r.status_code == 202, r.text
    gw.wait(run_id, lambda rec: rec["status"] != "running", timeout_s=120)
    events = gw.events(run_id)
    assert events[-1]["kind"] == "run_finished"
    assert events[-1]["data"]["result"]["status"] == "cancelled"
    assert gw.record(run_id)["status"] == "cancelled"
    again = httpx.post(f"{gw.base}/v1/runs/{run_id}/cancel", headers=HEADERS, timeout=30)
    assert again.status_code == 409


def test_an_executive_killed_takes_only_its_own_runs_down(
    bus: tuple[BusConfig, zenoh.Session], spawn: Spawn, tmp_path: Path
) -> None:
    """Two executives, a run on each (the gateway starts a run on the least loaded);
    one executive is killed mid-run: its run ends failed with the reason, the other's
    run goes on to its goal."""
    config, session = bus
    procs = {s: spawn(s) for s in WORKERS}
    procs["executive-5"] = spawn("executive")  # the spawn fixture names it executive-5
    client = Client(session, config.namespace)
    deadline = time.monotonic() + 60
    while len(client.instances("executive")) < 2:
        assert time.monotonic() < deadline, "the second executive is not alive"
        time.sleep(0.2)
    gw = Gateway(config, tmp_path / "runs.sqlite3")
    gw.start()
    try:
        runs = [gw.submit(), gw.submit({**RUN, "seed": 1})]
        for run_id in runs:
            gw.wait(run_id, lambda r: r["executive"] is not None, timeout_s=60)
        held = {gw.record(r)["executive"]: r for r in runs}
        assert set(held) == {"executive-4", "executive-5"}, held
        _after_first_execution(gw, held["executive-5"])
        procs["executive-5"].kill()
        gw.wait(held["executive-5"], lambda r: r["status"] != "running", timeout_s=15)
        lost = gw.record(held["executive-5"])
        assert lost["status"] == "failed" and "gone" in lost["result"]["message"], lost
        gw.wait(held["executive-4"], lambda r: r["status"] != "running", timeout_s=600)
        kept = gw.record(held["executive-4"])
        assert kept["status"] == "succeeded", kept
    finally:
        gw.stop()
