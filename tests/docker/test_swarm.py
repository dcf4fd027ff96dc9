"""The Docker Swarm deployment, for real: a single-node swarm made for the test,
deploy/swarm/stack.yaml deployed on it, runs submitted over REST while the workers
are updated one task at a time, and the swarm left afterwards."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from clients.local import free_port
from clients.rest_client import RestClient
from proto.runs import RunRecord, RunRequest
from tests.docker.test_compose import admin_key

ROOT = Path(__file__).resolve().parents[2]
STACK_FILE = ROOT / "deploy" / "swarm" / "stack.yaml"
WANTED = {"executive": 2, "simulator": 2, "reasoner": 2, "motion_planner": 2, "task_planner": 1}


def _docker(*args: str, timeout: float = 300, env: dict[str, str] | None = None) -> str:
    done = subprocess.run(
        ["docker", *args], capture_output=True, text=True, timeout=timeout, check=False,
        cwd=ROOT, env=env,
    )
    assert done.returncode == 0, f"docker {' '.join(args)}: {done.stderr[-2000:]}"
    return done.stdout


def _swarm_state() -> str:
    return _docker("info", "--format", "{{.Swarm.LocalNodeState}}").strip()


class Swarm:
    def __init__(self, name: str, base: str, key: str, viewer_port: int) -> None:
        self.name, self.base, self.key = name, base, key
        self.viewer_port = viewer_port

    def wait_healthy(self, timeout_s: float = 300) -> None:
        deadline = time.monotonic() + timeout_s
        seen: object = None
        while time.monotonic() < deadline:
            try:
                seen = httpx.get(f"{self.base}/healthz", timeout=3).json()
                alive = seen["services"]  # type: ignore[index]
                if all(len(alive.get(s, [])) >= n for s, n in WANTED.items()):
                    return
            except (httpx.HTTPError, ValueError, KeyError, TypeError):
                pass
            time.sleep(2)
        raise AssertionError(f"the stack is not healthy after {timeout_s} s: {seen}")

    def update(self, service: str) -> None:
        """A rolling update of every task of `service`, waited out to convergence."""
        _docker("service", "update", "--force", "--quiet", f"{self.name}_{service}", timeout=600)


@pytest.fixture(scope="module")
def swarm() -> Iterator[Swarm]:
    assert _swarm_state() == "inactive", "this engine is in a swarm already: not touching it"
    subprocess.run(
        ["bash", str(ROOT / "docker" / "build-images.sh")],
        check=True, timeout=1800, env={**os.environ, "PY": sys.executable},
    )
    subprocess.run(
        [sys.executable, "-m", "services.common.bus_secrets", "--out", str(ROOT / ".secrets")],
        check=True, timeout=60, cwd=ROOT,
    )
    name = f"rhtamp-swarm-{uuid.uuid4().hex[:6]}"
    port, viewer_port = free_port(), free_port()
    _docker("swarm", "init", "--advertise-addr", "127.0.0.1")
    try:
        _docker(
            "stack", "deploy", "--resolve-image", "never", "-c", str(STACK_FILE), name,
            env={**os.environ, "RHTAMP_PORT": str(port), "RHTAMP_VIEWER_PORT": str(viewer_port)},
        )
        s = Swarm(name, f"http://127.0.0.1:{port}", admin_key(), viewer_port)
        s.wait_healthy()
        yield s
    finally:
        subprocess.run(["docker", "stack", "rm", name], capture_output=True, timeout=120)
        subprocess.run(["docker", "swarm", "leave", "--force"], capture_output=True, timeout=120)
        # The stack's volume outlives it; nothing else of the test is left behind.
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            gone = subprocess.run(
                ["docker", "volume", "rm", f"{name}_gateway-data"], capture_output=True,
                timeout=30,
            )
            if gone.returncode == 0 or b"no such volume" in gone.stderr.lower():
                break
            time.sleep(2)


def test_runs_complete_on_two_executives_through_a_rolling_update(swarm: Swarm) -> None:
    """Runs are kept in flight all through a rolling update of the motion planners, then
    of the reasoners (each task replaced, the new one healthy before the old stops);
    every run succeeds, and both executives took some."""
    with RestClient(swarm.base, swarm.key) as api:

        def submit(k: int) -> RunRecord:
            return api.submit(RunRequest(scenario="clutter_table/15/problem_0", seed=k))

        runs = [submit(k) for k in range(6)]
        updated: list[str] = []

        def roll() -> None:
            for service in ("motion_planner", "reasoner"):
                swarm.update(service)
                updated.append(service)

        roller = threading.Thread(target=roll)
        roller.start()
        while roller.is_alive() and len(runs) < 30:
            # Another run as soon as fewer than four are under way.
            active = [r for r in api.list(limit=100) if r.status in ("queued", "running")]
            if len(active) < 4:
                runs.append(submit(len(runs)))
            time.sleep(3)
        roller.join(timeout=900)
        done = [api.wait(r.id, timeout_s=1500) for r in runs]
    assert updated == ["motion_planner", "reasoner"], "the rolling updates did not finish"
    assert len(runs) > 6, "no run was submitted during the updates"
    assert [(r.status, r.result.message if r.result else "") for r in done] == [
        ("succeeded", "goal reached")
    ] * len(runs)
    assert len({r.executive for r in done}) == 2, "both executives should have taken runs"
    assert _swarm_state() == "active"


def test_the_viewer_serves_on_its_node_at_the_address_of_the_view_links(swarm: Swarm) -> None:
    with RestClient(swarm.base, swarm.key) as api:
        run = api.submit(RunRequest(scenario="clutter_table/15/problem_0"))
        done = api.wait(run.id, timeout_s=600)
    assert done.status == "succeeded"
    link = httpx.get(
        f"{swarm.base}/v1/runs/{run.id}/view",
        headers={"Authorization": f"Bearer {swarm.key}"}, timeout=10,
    ).json()
    assert link["url"].startswith(f"http://localhost:{swarm.viewer_port}/?websocket=")
    deadline = time.monotonic() + 180
    while True:
        try:
            if httpx.get(f"http://127.0.0.1:{swarm.viewer_port}/", timeout=5).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        assert time.monotonic() < deadline, "the viewer does not answer on its port"
        time.sleep(2)
