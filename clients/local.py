"""A whole deployment on this machine: a router and every service as its own process.

This is the embedded default of `rhtamp solve` and `rhtamp serve` (no Docker, no
external router), and what the end-to-end tests start. Its bus is locked as compose's
is (TLS, a login per service, the router's access control; secrets made for the
stack in its log folder), unless `secure=False` keeps plain loopback TCP.
"""

from __future__ import annotations

import os
import socket
import sys
import threading
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from types import TracebackType

from clients.supervisor import Supervisor
from proto.keys import SERVICES, VIEWER
from services.common.bus import Client
from services.common.bus_secrets import ROUTER, ensure_secrets
from services.common.config import BusConfig
from services.common.view_tokens import VIEW_SECRET_FILE

WORKER_SERVICES = SERVICES  # task_planner, reasoner, motion_planner, simulator, executive


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class LocalStack:
    """A router and every service as processes of this one (see clients/supervisor.py for
    why none of them outlives it). Enter it from the main thread.

    With `restart=True` a process that exits on its own is started again, as long as
    the caller runs `supervise(stop)` (or `poll()`) in the thread that entered."""

    def __init__(
        self,
        services: tuple[str, ...] = WORKER_SERVICES,
        namespace: str | None = None,
        log_dir: Path | None = None,
        gateway_port: int | None = None,
        database: str | None = None,
        router_port: int | None = None,
        replicas: dict[str, int] | None = None,
        restart: bool = False,
        notify: Callable[[str], None] | None = None,
        secure: bool = True,
        api_keys_file: str | None = None,
        viewer_port: int | None = None,
    ) -> None:
        self.namespace = namespace or f"rhtamp-{uuid.uuid4().hex[:8]}"
        self.router_port = router_port or free_port()
        self.services = services
        unknown = sorted(set(replicas or {}) - set(services))
        if unknown:
            raise ValueError(f"replicas: {unknown} are not services of this stack")
        if any(n < 1 for n in (replicas or {}).values()):
            raise ValueError("replicas: every count must be >= 1")
        # Replicas of one service run as separate processes with distinct instance names
        # (`<service>-local`, `<service>-1-local`, ...); callers spread work among them.
        self.replicas = {s: (replicas or {}).get(s, 1) for s in services}
        self.gateway_port = gateway_port
        self.database = database
        self.log_dir = log_dir or Path(".cache") / "logs" / self.namespace
        self.secure = secure
        self.api_keys_file = api_keys_file
        # The 3D viewer runs beside the gateway when given a port.
        self.viewer_port = viewer_port
        self._supervisor = Supervisor(restart=restart, notify=notify)

    @property
    def endpoint(self) -> str:
        return f"{'tls' if self.secure else 'tcp'}/127.0.0.1:{self.router_port}"

    @property
    def secrets_dir(self) -> Path:
        return self.log_dir / "secrets"

    def config_for(self, principal: str) -> BusConfig:
        """The client config of one principal of this stack (its own login)."""
        config = BusConfig(mode="client", connect=[self.endpoint], namespace=self.namespace)
        if not self.secure:
            return config
        return config.with_secrets(ensure_secrets(self.secrets_dir) / principal)

    @property
    def bus(self) -> BusConfig:
        """The config this stack's local client (`rhtamp solve`, the bench) uses."""
        return self.config_for("cli")

    def _spawn(self, name: str, args: list[str], env: dict[str, str]) -> None:
        full_env = {
            **os.environ,
            "RHTAMP_INSTANCE": f"{name}-local",
            **env,
            "PYTHONUNBUFFERED": "1",
        }
        self._supervisor.start(
            name, [sys.executable, "-m", *args], full_env, self.log_dir / f"{name}.log"
        )

    def start_service(self, service: str, replica: int = 0) -> None:
        name = service if replica == 0 else f"{service}-{replica}"
        env = {**self.config_for(service).env(), "RHTAMP_INSTANCE": f"{name}-local"}
        self._spawn(name, [f"services.{service}"], env)

    def pids(self) -> dict[str, int]:
        """The pid of each process of this stack now, by name (`router`, `reasoner-1`)."""
        out = {}
        for name in self._supervisor.names():
            pid = self._supervisor.pid(name)
            if pid is not None:
                out[name] = pid
        return out

    def exited(self) -> list[str]:
        """Processes of this stack that have exited (by name: `reasoner`, `reasoner-1`)."""
        return self._supervisor.exited()

    def poll(self) -> None:
        """Log exits and, with `restart`, start again the processes that are due."""
        self._supervisor.poll()

    def supervise(self, stop: threading.Event) -> None:
        """Poll (restarting, with `restart`) until `stop` is set; in the entering thread."""
        self._supervisor.run(stop)

    def stop_service(self, service: str, timeout_s: float = 10.0) -> None:
        self._supervisor.stop([service], timeout_s)

    def __enter__(self) -> LocalStack:
        try:
            router = BusConfig(mode="router", listen=[self.endpoint], namespace=self.namespace)
            if self.secure:
                router = router.with_secrets(ensure_secrets(self.secrets_dir) / ROUTER)
            self._spawn("router", ["services.router"], router.env())
            for s in self.services:
                for r in range(self.replicas[s]):
                    self.start_service(s, r)
            if self.gateway_port is not None:
                env = self.config_for("gateway").env()
                if self.database:
                    env["RHTAMP_DB"] = self.database
                if self.api_keys_file:
                    env["RHTAMP_API_KEYS_FILE"] = self.api_keys_file
                if self.viewer_port is not None:
                    env["RHTAMP_VIEWER_URL"] = f"http://127.0.0.1:{self.viewer_port}"
                    env["RHTAMP_VIEW_SECRET_FILE"] = self._view_secret("gateway")
                self._spawn("gateway", ["services.gateway", "--port", str(self.gateway_port)], env)
                if self.viewer_port is not None:
                    viewer = self.config_for(VIEWER).env()
                    viewer["RHTAMP_VIEW_SECRET_FILE"] = self._view_secret(VIEWER)
                    viewer["RHTAMP_INSTANCE"] = "viewer-local"
                    self._spawn(
                        "viewer", ["services.viewer", "--port", str(self.viewer_port)], viewer
                    )
        except BaseException:
            # A signal or a failed start half-way: what did start is not left behind.
            self.__exit__(*sys.exc_info())
            raise
        return self

    def _view_secret(self, principal: str) -> str:
        """The view-link secret file of `principal` (made with the bus's secrets)."""
        return str(ensure_secrets(self.secrets_dir) / principal / VIEW_SECRET_FILE)

    def wait_ready(self, client: Client, timeout_s: float = 60.0) -> None:
        deadline = time.monotonic() + timeout_s
        while True:
            alive = client.alive(timeout_s=1.0)
            missing = [s for s in self.services if len(alive.get(s, [])) < self.replicas[s]]
            if not missing:
                return
            dead = self.exited()
            if dead:
                raise RuntimeError(f"services exited at start: {dead} (logs in {self.log_dir})")
            if time.monotonic() > deadline:
                raise TimeoutError(f"services not alive after {timeout_s:.0f} s: {missing}")
            time.sleep(0.2)

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        # Services first (together), router last, so nobody loses the bus while shutting
        # down; each group gets SIGTERM, a bounded wait, then SIGKILL.
        self._supervisor.stop_all(last=("router",))
