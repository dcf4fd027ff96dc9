"""Shared fixtures: a real Zenoh router on loopback, services as real processes, and a
PyBullet simulator in this process."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import zenoh

from clients.local import free_port
from services.common.bus import Client
from services.common.config import BusConfig
from services.simulator import Simulator

LOG_DIR = Path(".cache") / "test-logs"


@pytest.fixture
def sim() -> Iterator[Simulator]:
    s = Simulator()
    yield s
    s.close()


@pytest.fixture()
def bus() -> Iterator[tuple[BusConfig, zenoh.Session]]:
    """A router session owned by the test; services connect to it as clients."""
    port = free_port()
    ns = f"test-{uuid.uuid4().hex[:8]}"
    router = BusConfig(mode="router", listen=[f"tcp/127.0.0.1:{port}"], namespace=ns)
    with zenoh.open(router.zenoh_config()) as session:
        yield BusConfig(mode="client", connect=[f"tcp/127.0.0.1:{port}"], namespace=ns), session


@pytest.fixture()
def client(bus: tuple[BusConfig, zenoh.Session]) -> Client:
    config, session = bus
    return Client(session, config.namespace)


Spawn = Callable[[str], subprocess.Popen[bytes]]


@pytest.fixture()
def spawn(bus: tuple[BusConfig, zenoh.Session], client: Client) -> Iterator[Spawn]:
    """Start `python -m services.<name>` against the test bus and wait until it is alive."""
    config, _ = bus
    procs: list[subprocess.Popen[bytes]] = []
    LOG_DIR.mkdir(parents=True, exist_ok=True)

    def start(service: str) -> subprocess.Popen[bytes]:
        log = open(LOG_DIR / f"{config.namespace}-{service}.log", "ab")  # noqa: SIM115
        env = {**os.environ, **config.env(), "RHTAMP_INSTANCE": f"{service}-{len(procs)}"}
        p = subprocess.Popen(
            [sys.executable, "-m", f"services.{service}"],
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        log.close()
        procs.append(p)
        deadline = time.monotonic() + 60
        while not client.instances(service, timeout_s=0.5):
            assert p.poll() is None, f"{service} exited with {p.returncode}; see {LOG_DIR}"
            assert time.monotonic() < deadline, f"{service} not alive after 60 s"
            time.sleep(0.1)
        return p

    yield start
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
