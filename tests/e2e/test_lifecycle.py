"""No process outlives the command that started it, and `rhtamp serve` restarts what dies.

Real processes throughout. A process "of a stack" is found two ways, both recorded
before the command is signalled: its environment holds the stack's RHTAMP_NAMESPACE
(every service, the router, the gateway, and what they start: the task planner's
translator server and its children, the search), or it descends from the command.
A pid is "gone" when /proc has no process of that pid and start time, or a zombie.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

from clients.local import free_port

SERVICES = ("task_planner", "reasoner", "motion_planner", "simulator", "executive")
GONE_WITHIN_S = 10.0


@dataclass(frozen=True)
class Proc:
    pid: int
    start: int  # clock ticks after boot: tells a pid apart from a later reuse
    cmdline: str
    env: dict[str, str]


def _stat(pid: int) -> tuple[str, int, int] | None:
    """State, parent pid and start time of `pid`, or None if there is no such process."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    rest = text[text.rfind(")") + 2 :].split()
    return rest[0], int(rest[1]), int(rest[19])


def _proc(pid: int) -> Proc | None:
    st = _stat(pid)
    try:
        raw_env = Path(f"/proc/{pid}/environ").read_bytes()
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return None
    if st is None:
        return None
    env = dict(
        kv.split("=", 1) for kv in raw_env.decode(errors="replace").split("\0") if "=" in kv
    )
    return Proc(pid, st[2], cmd.replace(b"\0", b" ").decode(errors="replace"), env)


def _all() -> list[Proc]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            p = _proc(int(entry.name))
            if p is not None:
                out.append(p)
    return out


def stack_processes(namespace: str, root: int | None = None) -> dict[int, Proc]:
    """Live processes with the stack's namespace in their environment, and (with
    `root`) every descendant of `root`."""
    procs = _all()
    found = {p.pid: p for p in procs if p.env.get("RHTAMP_NAMESPACE") == namespace}
    if root is not None:
        children: dict[int, list[int]] = {}
        for p in procs:
            st = _stat(p.pid)
            if st is not None:
                children.setdefault(st[1], []).append(p.pid)
        todo = list(children.get(root, []))
        by_pid = {p.pid: p for p in procs}
        while todo:
            pid = todo.pop()
            if pid in by_pid:
                found[pid] = by_pid[pid]
            todo.extend(children.get(pid, []))
    return {pid: p for pid, p in found.items() if _alive(p)}


def _alive(p: Proc) -> bool:
    st = _stat(p.pid)
    return st is not None and st[2] == p.start and st[0] not in ("Z", "X")


def survivors(procs: dict[int, Proc], namespace: str, within_s: float) -> list[str]:
    """What of `procs`, or of the namespace, is still alive after `within_s` seconds."""
    deadline = time.monotonic() + within_s
    while True:
        left = {pid: p for pid, p in procs.items() if _alive(p)}
        left.update(stack_processes(namespace))
        if not left or time.monotonic() > deadline:
            return [f"{p.pid}: {p.cmdline}" for p in left.values()]
        time.sleep(0.2)


def _kill_all(procs: dict[int, Proc]) -> None:
    for p in procs.values():
        if _alive(p):
            with contextlib.suppress(ProcessLookupError):
                os.kill(p.pid, signal.SIGKILL)


def wait_for(what: str, check: Callable[[], bool], timeout_s: float, cli: subprocess.Popen[bytes],
             log: Path) -> None:
    deadline = time.monotonic() + timeout_s
    while not check():
        assert cli.poll() is None, f"the command exited ({cli.returncode}):\n{log.read_text()}"
        assert time.monotonic() < deadline, f"{what}: not after {timeout_s:.0f} s:\n" + (
            log.read_text()[-3000:]
        )
        time.sleep(0.1)


def _service(procs: dict[int, Proc], service: str) -> Proc | None:
    for p in procs.values():
        if p.env.get("RHTAMP_INSTANCE") == f"{service}-local" and (
            f"services.{service}" in p.cmdline
        ):
            return p
    return None


def _stack_complete(procs: dict[int, Proc]) -> bool:
    return all(_service(procs, s) is not None for s in (*SERVICES, "router"))


@pytest.fixture()
def cleanup() -> Iterator[list[dict[int, Proc]]]:
    """Whatever a failing test leaves behind is killed, so later tests start clean."""
    seen: list[dict[int, Proc]] = []
    yield seen
    for procs in seen:
        _kill_all(procs)


# ---------------------------------------------------------------- rhtamp solve


def _solve_until_planning(
    tmp_path: Path, seen: list[dict[int, Proc]]
) -> tuple[subprocess.Popen[bytes], str, dict[int, Proc], Path]:
    """`rhtamp solve` started, and its stack up with the translator server running."""
    log = tmp_path / "solve.out"
    with log.open("wb") as out:
        cli = subprocess.Popen(
            [sys.executable, "-m", "clients.cli", "solve", "clutter_table/15/problem_0"],
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    found: list[str] = []

    def namespace() -> bool:
        m = re.search(r"logs in (\S+)\)", log.read_text())
        if m:
            found.append(Path(m.group(1)).name)
        return bool(m)

    wait_for("the log directory line", namespace, 60, cli, log)
    ns = found[0]
    procs: dict[int, Proc] = {}
    seen.append(procs)

    def planning() -> bool:
        procs.update(stack_processes(ns, cli.pid))
        return _stack_complete(procs) and any(
            "translator_server.py" in p.cmdline for p in procs.values()
        )

    # The translator server (a grandchild) starts with the first task plan of the run.
    wait_for("the stack with a translator server", planning, 180, cli, log)
    procs.update(stack_processes(ns, cli.pid))
    return cli, ns, procs, log


def test_sigterm_of_solve_stops_its_whole_stack(
    tmp_path: Path, cleanup: list[dict[int, Proc]]
) -> None:
    cli, ns, procs, log = _solve_until_planning(tmp_path, cleanup)
    cli.send_signal(signal.SIGTERM)
    try:
        code = cli.wait(timeout=60)
    except subprocess.TimeoutExpired:
        cli.kill()
        raise
    left = survivors(procs, ns, GONE_WITHIN_S)
    assert not left, "left running after SIGTERM of solve:\n" + "\n".join(left)
    assert code == 128 + signal.SIGTERM, log.read_text()[-2000:]


def test_sigkill_of_solve_takes_children_and_grandchildren(
    tmp_path: Path, cleanup: list[dict[int, Proc]]
) -> None:
    cli, ns, procs, _ = _solve_until_planning(tmp_path, cleanup)
    assert len(procs) >= 7, procs  # router, five services, the translator server
    cli.kill()
    cli.wait()
    left = survivors(procs, ns, GONE_WITHIN_S)
    assert not left, "left running after SIGKILL of solve:\n" + "\n".join(left)


# ---------------------------------------------------------------- rhtamp serve


def _health(base: str) -> dict[str, object] | None:
    try:
        body: dict[str, object] = httpx.get(f"{base}/healthz", timeout=2).json()
    except (httpx.HTTPError, ValueError):
        return None
    return body


def test_serve_restarts_a_killed_service_and_sigterm_leaves_nothing(
    tmp_path: Path, cleanup: list[dict[int, Proc]]
) -> None:
    port, ns = free_port(), f"life-{uuid.uuid4().hex[:6]}"
    log = tmp_path / "serve.out"
    with log.open("wb") as out:
        cli = subprocess.Popen(
            [sys.executable, "-m", "clients.cli", "serve", "--port", str(port),
             "--database", str(tmp_path / "runs.sqlite3"), "--namespace", ns,
             "--viewer-port", str(free_port())],
            stdout=out,
            stderr=subprocess.STDOUT,
            # The gateway asks for API keys (/healthz needs none); an older one ignores it.
            env={**os.environ, "RHTAMP_API_KEYS": f"lifecycle:{uuid.uuid4().hex}"},
        )
    procs: dict[int, Proc] = {}
    cleanup.append(procs)
    base = f"http://127.0.0.1:{port}"

    def healthy() -> bool:
        procs.update(stack_processes(ns, cli.pid))
        h = _health(base)
        serving = "rhtamp serving:" in log.read_text()  # past its start-up checks
        return serving and h is not None and h.get("status") == "ok"

    try:
        wait_for("/healthz ok", healthy, 120, cli, log)
        old = _service(stack_processes(ns), "task_planner")
        assert old is not None
        os.kill(old.pid, signal.SIGKILL)

        def restarted() -> bool:
            procs.update(stack_processes(ns, cli.pid))
            new = _service(stack_processes(ns), "task_planner")
            h = _health(base)
            services = h.get("services") if h else None
            return (
                new is not None
                and new.pid != old.pid
                and h is not None
                and h.get("status") == "ok"
                and isinstance(services, dict)
                and bool(services.get("task_planner"))
            )

        wait_for("task_planner restarted and /healthz ok", restarted, 90, cli, log)
        assert re.search(r"task_planner: .*killed by SIGKILL.*restarting", log.read_text())
        logs = re.search(r"logs in (\S+)\)", log.read_text())
        assert logs, log.read_text()
        assert "restarted as pid" in (Path(logs.group(1)) / "task_planner.log").read_text()

        procs.update(stack_processes(ns, cli.pid))
        cli.send_signal(signal.SIGTERM)
        code = cli.wait(timeout=60)
    finally:
        if cli.poll() is None:
            cli.kill()
            cli.wait()
    left = survivors(procs, ns, GONE_WITHIN_S)
    assert not left, "left running after SIGTERM of serve:\n" + "\n".join(left)
    assert code == 128 + signal.SIGTERM, log.read_text()[-2000:]
