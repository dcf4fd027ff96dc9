"""The REST client and `rhtamp submit` / `rhtamp watch` against a running deployment
(`rhtamp serve`, every service real): submit, follow the events through a dropped
connection, wait, list and cancel."""

from __future__ import annotations

import json
import os
import pty
import re
import select
import subprocess
import sys
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from clients.bench.runner import load_records
from clients.rest_client import RestClient, RestError
from proto.runs import RunRequest
from tests.e2e.conftest import Server
from tests.e2e.cutting_proxy import CuttingProxy

SCENARIO = "clutter_table/15/problem_0"


def test_the_client_follows_a_run_through_a_dropped_connection(server: Server) -> None:
    url = urlsplit(server.base)
    assert url.hostname and url.port
    with CuttingProxy((url.hostname, url.port)) as proxy, RestClient(
        proxy.url, server.key, retry_s=0.2
    ) as api:
        run = api.submit(RunRequest(scenario=SCENARIO, horizon=4))
        assert run.status in ("queued", "running") and run.request.scenario == SCENARIO
        events = list(api.events(run.id))
        # The first stream was cut mid-way; the next one resumed after the last event.
        assert proxy.cuts == 1 and proxy.streams >= 2
        assert [e.seq for e in events] == list(range(1, len(events) + 1))
        assert events[0].kind == "run_started" and events[-1].kind == "run_finished"
        done = api.wait(run.id, timeout_s=60)
        assert done.status == "succeeded" and done.result is not None
        assert done.result.actions[-1] == "pick(object_0, table)"
        assert run.id in [r.id for r in api.list(limit=10)]
        # Asking again from a later event gives only what follows it.
        tail = list(api.events(run.id, after=len(events) - 2))
        assert [e.seq for e in tail] == [len(events) - 1, len(events)]


def test_the_client_cancels_and_names_what_the_gateway_refuses(server: Server) -> None:
    with RestClient(server.base, server.key) as api:
        run = api.submit(RunRequest(scenario=SCENARIO, horizon=1))
        api.cancel(run.id)
        assert api.wait(run.id, timeout_s=120).status == "cancelled"
        with pytest.raises(RestError) as refused:
            api.cancel(run.id)
        assert refused.value.status == 409 and refused.value.loc == ["path", "run_id"]
        with pytest.raises(RestError) as missing:
            api.submit(RunRequest(scenario="clutter_table/15/nope"))
        assert missing.value.status == 422 and missing.value.loc == ["body", "scenario"]
    with RestClient(server.base, "not-a-key-of-this-gateway") as stranger, pytest.raises(
        RestError
    ) as unknown:
        stranger.get(run.id)
    assert unknown.value.status == 401


def _rhtamp(server: Server, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "clients.cli", *args, "--url", server.base],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        env={**os.environ, "RHTAMP_API_KEY": server.key},
    )


def test_submit_watch_and_watch_again_on_the_command_line(server: Server) -> None:
    done = _rhtamp(server, "submit", SCENARIO, "--horizon", "4", "--watch")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("submitted ") and any("horizon @" in line for line in lines)
    assert "\x1b[" not in done.stdout  # a pipe gets plain lines, never a redrawn panel
    run_id = lines[0].split()[1]
    assert f"{run_id}: succeeded" in done.stdout
    again = _rhtamp(server, "watch", run_id, "--json")
    assert again.returncode == 0, again.stderr
    record = json.loads(again.stdout.strip().splitlines()[-1])
    assert record["id"] == run_id and record["status"] == "succeeded"
    bad = _rhtamp(server, "submit", "clutter_table/15/nope")
    assert bad.returncode == 2 and "scenario" in bad.stderr and "Traceback" not in bad.stderr
    gone = _rhtamp(server, "watch", "000000000000")
    assert gone.returncode == 2 and "404" in gone.stderr


def _on_a_terminal(server: Server, *args: str) -> tuple[int, str]:
    """`rhtamp ARGS --url ...` with a pseudo-terminal as its stdout: its exit code and
    everything it wrote."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(
        [sys.executable, "-m", "clients.cli", *args, "--url", server.base],
        stdin=subprocess.DEVNULL, stdout=slave, stderr=slave, close_fds=True,
        env={**os.environ, "RHTAMP_API_KEY": server.key, "TERM": "xterm-256color",
             "COLUMNS": "100"},
    )
    os.close(slave)
    out = bytearray()
    try:
        while True:
            ready, _, _ = select.select([master], [], [], 600)
            assert ready, "no output for 600 s"
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: every writer has closed the terminal
                break
            if not chunk:
                break
            out += chunk
    finally:
        os.close(master)
    return proc.wait(timeout=60), out.decode(errors="replace")


def test_watch_on_a_terminal_draws_the_live_panel(server: Server) -> None:
    """On a pseudo-terminal `submit --watch` redraws its panel (escape codes, the
    window, the time split) above the plain summary; in a pipe (the test above) it
    prints only plain lines."""
    code, text = _on_a_terminal(server, "submit", SCENARIO, "--horizon", "4", "--watch")
    assert code == 0, text[-2000:]
    plain = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", text)
    assert "\x1b[" in text
    assert re.search(r"window +pick\(object_\d+, table\)", plain), plain[-2000:]
    split = r"task [\d.]+ s +reasoning [\d.]+ s +motion [\d.]+ s +robot [1-9][\d.]* s"
    assert re.search(split, plain), plain[-2000:]
    assert "[succeeded]" in plain and ": succeeded" in plain


def test_the_bench_runs_its_grid_on_a_running_deployment(server: Server, tmp_path: Path) -> None:
    out = tmp_path / "remote.jsonl"
    done = subprocess.run(
        [
            sys.executable, "-m", "clients.cli", "bench", SCENARIO, "--modes", "1,4",
            "--workers", "2", "--url", server.base, "--out", str(out), "--no-charts",
        ],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
        env={**os.environ, "RHTAMP_API_KEY": server.key},
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert f"deployment at {server.base}" in done.stderr
    records = load_records(out)
    assert sorted(r.mode for r in records) == ["h=1", "h=4"]
    for r in records:
        assert r.succeeded and r.deployment == server.base and r.code_version == ""
        assert r.actions >= 3 and r.execution_s > 0 and r.run_id
    assert out.with_suffix(".md").exists()
