"""The end-to-end fixtures: `server`, a whole local deployment (`rhtamp serve`) with
its REST gateway on a free port."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from clients.local import free_port


class Server:
    def __init__(self, base: str, key: str, viewer_port: int) -> None:
        self.base, self.key = base, key
        self.viewer = f"http://127.0.0.1:{viewer_port}"
        self.headers = {"Authorization": f"Bearer {key}"}


@pytest.fixture()
def server(tmp_path: Path) -> Iterator[Server]:
    port, viewer_port = free_port(), free_port()
    keys = tmp_path / "api-keys"
    log_path = tmp_path / "serve.log"
    log = log_path.open("wb")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "clients.cli",
            "serve",
            "--port",
            str(port),
            "--database",
            str(tmp_path / "runs.sqlite3"),
            "--namespace",
            f"e2e-{uuid.uuid4().hex[:6]}",
            "--api-keys-file",
            str(keys),
            "--viewer-port",
            str(viewer_port),
        ],
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    log.close()
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 90
        while True:
            assert proc.poll() is None, log_path.read_text()
            try:
                if httpx.get(f"{base}/healthz", timeout=2).json()["status"] == "ok":
                    break
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, "gateway not healthy after 90 s"
            time.sleep(0.5)
        # `rhtamp serve` made the file with an admin key on its first start.
        name, _, key = keys.read_text().strip().partition(":")
        assert name == "admin" and len(key) >= 16
        yield Server(base, key, viewer_port)
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
