"""The docker-compose deployment, for real: images built here with no registry, the
stack from compose.yaml, faults injected with the docker SDK."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest
from docker.models.containers import Container

import docker
from clients.local import free_port

ROOT = Path(__file__).resolve().parents[2]
RUN = {"scenario": "clutter_table/15/problem_0", "horizon": 4, "seed": 0}


def admin_key() -> str:
    """The `admin` key that `make secrets` writes for the gateway."""
    for line in (ROOT / ".secrets" / "gateway" / "api-keys").read_text().splitlines():
        name, _, key = line.partition(":")
        if name.strip() == "admin":
            return key.strip()
    raise AssertionError("no admin key in .secrets/gateway/api-keys")


@dataclass
class Stack:
    project: str
    base: str
    env: dict[str, str]
    client: docker.DockerClient
    key: str = ""

    @property
    def headers(self) -> dict[str, str]:
        return {"Authorization": f"Bearer {self.key}"}

    def compose(self, *args: str) -> None:
        subprocess.run(
            ["docker-compose", "-p", self.project, "-f", str(ROOT / "compose.yaml"), *args],
            check=True,
            env=self.env,
            capture_output=True,
            timeout=300,
        )

    def containers(self, service: str) -> list[Container]:
        found = self.client.containers.list(
            all=True,
            filters={
                "label": [
                    f"com.docker.compose.project={self.project}",
                    f"com.docker.compose.service={service}",
                ]
            },
        )
        return sorted(found, key=lambda c: c.name)

    def wait_healthy(self, timeout_s: float = 180) -> None:
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                h = httpx.get(f"{self.base}/healthz", timeout=3).json()
                if (
                    h["status"] == "ok"
                    and len(h["services"]["reasoner"]) == 2
                    and len(h["services"]["motion_planner"]) == 2
                ):
                    return
            except (httpx.HTTPError, ValueError):
                pass
            assert time.monotonic() < deadline, f"stack not healthy after {timeout_s} s"
            time.sleep(1)

    def submit(self, body: dict[str, Any] = RUN) -> str:
        r = httpx.post(f"{self.base}/v1/runs", json=body, headers=self.headers, timeout=30)
        assert r.status_code == 202, r.text
        run_id: str = r.json()["id"]
        return run_id

    def events(self, run_id: str, on_event: Any = None) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = []
        with httpx.stream(
            "GET", f"{self.base}/v1/runs/{run_id}/events", headers=self.headers, timeout=900
        ) as s:
            for line in s.iter_lines():
                if line.startswith("data: "):
                    ev = json.loads(line[len("data: ") :])
                    out.append(ev)
                    if on_event is not None:
                        on_event(ev)
        return out

    def record(self, run_id: str) -> dict[str, Any]:
        rec: dict[str, Any] = httpx.get(
            f"{self.base}/v1/runs/{run_id}", headers=self.headers, timeout=10
        ).json()
        return rec


@pytest.fixture(scope="module")
def stack() -> Iterator[Stack]:
    subprocess.run(
        ["bash", str(ROOT / "docker" / "build-images.sh")],
        check=True,
        timeout=1800,
        env={**os.environ, "PY": sys.executable},
    )
    # The bus's secrets, as `make secrets` makes them (kept if they exist): compose
    # mounts each service's folder of .secrets/ and the router refuses anyone else.
    subprocess.run(
        [sys.executable, "-m", "services.common.bus_secrets", "--out", str(ROOT / ".secrets")],
        check=True,
        timeout=60,
        cwd=ROOT,
    )
    port = free_port()
    env = {**os.environ, "RHTAMP_PORT": str(port), "RHTAMP_VIEWER_PORT": str(free_port())}
    s = Stack(
        f"rhtamp-test-{uuid.uuid4().hex[:6]}",
        f"http://127.0.0.1:{port}",
        env,
        docker.from_env(),
        admin_key(),
    )
    try:
        s.compose("up", "-d")
        s.wait_healthy()
        yield s
    finally:
        logs = subprocess.run(
            [
                "docker-compose",
                "-p",
                s.project,
                "-f",
                str(ROOT / "compose.yaml"),
                "logs",
                "--no-color",
            ],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
        (ROOT / ".cache").mkdir(exist_ok=True)
        (ROOT / ".cache" / f"{s.project}.log").write_text(logs.stdout + logs.stderr)
        s.compose("down", "-v", "--remove-orphans")
        s.client.close()


def _assert_succeeded(stack: Stack, run_id: str, events: list[dict[str, Any]]) -> None:
    seqs = [e["seq"] for e in events]
    assert seqs == list(range(1, len(seqs) + 1)), "events missing or out of order"
    assert events[-1]["kind"] == "run_finished"
    rec = stack.record(run_id)
    assert rec["status"] == "succeeded", rec
    assert rec["result"]["actions"][-1] == "pick(object_0, table)"


def test_rest_run_completes_with_ordered_events(stack: Stack) -> None:
    run_id = stack.submit()
    events = stack.events(run_id)
    _assert_succeeded(stack, run_id, events)
    assert any(e["kind"] == "horizon_check" and e["data"]["start"] > 0 for e in events)
    # The viewer is a healthy service of the stack, at the address the view link gives,
    # and the run's world frames, recorded by the gateway, make its replay.
    (viewer,) = stack.containers("viewer")
    deadline = time.monotonic() + 120
    while viewer.attrs["State"]["Health"]["Status"] != "healthy":
        assert time.monotonic() < deadline, viewer.attrs["State"]["Health"]
        time.sleep(2)
        viewer.reload()
    link = httpx.get(f"{stack.base}/v1/runs/{run_id}/view", headers=stack.headers).json()
    port = stack.env["RHTAMP_VIEWER_PORT"]
    assert link["url"].startswith(f"http://localhost:{port}/?websocket=")
    assert httpx.get(f"http://127.0.0.1:{port}/", timeout=10).status_code == 200
    replay = httpx.get(f"{stack.base}/v1/runs/{run_id}/replay", headers=stack.headers, timeout=120)
    assert replay.status_code == 200 and "__VISER_EMBED_DATA__" in replay.text


@pytest.mark.parametrize("service", ["motion_planner", "reasoner"])
def test_run_survives_killing_one_replica(stack: Stack, service: str) -> None:
    victim = stack.containers(service)[0]
    killed = threading.Event()

    def kill_after_first_execution(ev: dict[str, Any]) -> None:
        if ev["kind"] == "execution" and not killed.is_set():
            killed.set()
            victim.kill()

    run_id = stack.submit()
    events = stack.events(run_id, kill_after_first_execution)
    assert killed.is_set()
    _assert_succeeded(stack, run_id, events)
    after_kill = events[[e["kind"] for e in events].index("execution") + 1 :]
    kinds = [e["kind"] for e in after_kill]
    assert "horizon_check" in kinds and "execution" in kinds  # served by the other replica
    victim.reload()
    if victim.status != "running":  # restore the replica for the tests that follow
        victim.start()
    stack.wait_healthy()


def test_task_planner_outage_is_reported_and_waited_out(stack: Stack) -> None:
    (planner,) = stack.containers("task_planner")
    planner.stop(timeout=10)
    restarted = threading.Event()

    def restart_later(ev: dict[str, Any]) -> None:
        if ev["kind"] == "service_unavailable" and not restarted.is_set():
            restarted.set()
            threading.Timer(10.0, planner.start).start()

    try:
        run_id = stack.submit()
        events = stack.events(run_id, restart_later)
    finally:
        planner.reload()
        if planner.status != "running":
            planner.start()
    unavailable = [e for e in events if e["kind"] == "service_unavailable"]
    assert unavailable and "task_planner" in unavailable[0]["message"]
    _assert_succeeded(stack, run_id, events)
    stack.wait_healthy()


def test_gateway_restart_keeps_finished_runs(stack: Stack) -> None:
    run_id = stack.submit()
    before = stack.events(run_id)
    (gateway,) = stack.containers("gateway")
    gateway.restart(timeout=10)
    stack.wait_healthy()
    assert stack.record(run_id)["status"] == "succeeded"
    after = stack.events(run_id)
    assert [e["seq"] for e in after] == [e["seq"] for e in before]
    assert after[-1] == before[-1]


def test_runs_beyond_capacity_wait_queued_and_all_complete(stack: Stack) -> None:
    """8 runs at once on one executive with room for 4: the others wait as `queued`
    (with their place), then start; every run completes with every event."""
    ids = [stack.submit() for _ in range(8)]
    seen_queued: set[str] = set()
    most_running = 0
    finished: dict[str, dict[str, Any]] = {}
    deadline = time.monotonic() + 1500
    while len(finished) < len(ids):
        assert time.monotonic() < deadline, f"not all finished: {finished.keys()}"
        # One list read is one snapshot of the store; eight record reads are not (a run
        # may end and the next start between two of them).
        listed = httpx.get(
            f"{stack.base}/v1/runs", headers=stack.headers, params={"limit": 1000}, timeout=30
        ).json()
        recs = [r for r in listed if r["id"] in ids]
        most_running = max(most_running, sum(r["status"] == "running" for r in recs))
        for r in recs:
            if r["status"] == "queued":
                assert r["queue_position"] >= 1
                seen_queued.add(r["id"])
            elif r["status"] not in ("running",):
                finished[r["id"]] = r
        time.sleep(1)
    assert len(seen_queued) >= 4 and most_running <= 4
    for run_id in ids:
        assert finished[run_id]["status"] == "succeeded", finished[run_id]
        _assert_succeeded(stack, run_id, stack.events(run_id))


def test_schemathesis_finds_no_server_error_and_no_schema_violation(stack: Stack) -> None:
    """The deployed API against its own schema, with a bounded budget; the runs it
    submitted are cancelled after."""
    try:
        done = subprocess.run(
            [
                sys.executable, "-m", "schemathesis.cli", "run", f"{stack.base}/openapi.json",
                "--checks", "not_a_server_error,status_code_conformance,"
                "content_type_conformance,response_schema_conformance",
                "--max-examples", "25", "--header", f"Authorization: Bearer {stack.key}",
                "--exclude-path-regex", "/events$", "--request-timeout", "30",
            ],
            capture_output=True, text=True, timeout=900, check=False,
        )
    finally:
        for rec in httpx.get(
            f"{stack.base}/v1/runs", headers=stack.headers, params={"limit": 1000}, timeout=30
        ).json():
            if rec["status"] in ("queued", "running"):
                httpx.post(
                    f"{stack.base}/v1/runs/{rec['id']}/cancel", headers=stack.headers, timeout=30
                )
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]


def test_a_mobile_manipulator_run_sorts_cylinders_in_the_stack(stack: Stack) -> None:
    """The Husky + UR5 over REST in the compose deployment: Sort Clutter's 4 cylinders,
    the base driving between the tables with the docking error on."""
    run_id = stack.submit({"scenario": "sort_clutter/4_cylinders", "robot": "husky_ur5",
                           "horizon": 4, "seed": 1, "dock_noise": 0.02})
    events = stack.events(run_id)
    rec = stack.record(run_id)
    assert rec["status"] == "succeeded", rec
    actions = rec["result"]["actions"]
    assert any(a.startswith("navigate(") for a in actions)
    assert any(a.startswith("load(") for a in actions)
    assert any(a.startswith("unload(") for a in actions)
    assert events[-1]["kind"] == "run_finished"
