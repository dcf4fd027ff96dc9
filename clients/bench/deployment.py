"""The bench's deployment: how many processes of each service it starts (`Layout`),
and the local stack that runs one trial at a time per worker (`StackSubmitter`)."""

from __future__ import annotations

import contextlib
import math
import signal
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType

import zenoh

from clients.bench.grid import Trial
from clients.bench.runner import BenchAborted, TrialRecord, code_version, record_for
from clients.local import LocalStack
from clients.run_client import FINAL_EVENT_SLACK_S, RunClient
from proto.runs import RunEvent, RunResult, StartRun
from services.common.bus import ServiceError
from services.common.config import open_session
from services.common.scenarios import scene_for

# ---------------------------------------------------------------- the deployment


@dataclass(frozen=True)
class Layout:
    """How many processes of each service one bench deployment starts."""

    workers: int = 2  # trials in flight at once
    replicas: int = 1  # reasoner and motion-planner processes

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ValueError(f"workers: {self.workers} must be >= 1")
        if self.replicas < 1:
            raise ValueError(f"replicas: {self.replicas} must be >= 1")

    def stack_replicas(self) -> dict[str, int]:
        # One executive takes at most 4 runs at once.
        return {
            "reasoner": self.replicas,
            "motion_planner": self.replicas,
            "executive": math.ceil(self.workers / 4),
        }


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM ignored for the block (signals can only be set in the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, signal.SIG_IGN) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


class StackSubmitter:
    """A local deployment for the whole bench; `submit` runs one trial on it (blocking).

    Trials in flight share one session and one `RunClient`, which follows each run
    through its executive's history (clients/run_client.py).
    """

    def __init__(self, layout: Layout, log_dir: Path | None = None) -> None:
        self.layout = layout
        self.stack = LocalStack(log_dir=log_dir, replicas=layout.stack_replicas())
        self._session: zenoh.Session | None = None
        self._runs: RunClient | None = None
        self._closing = threading.Event()
        self.code_version = code_version()

    def __enter__(self) -> StackSubmitter:
        self.stack.__enter__()
        try:
            self._session = open_session(self.stack.bus)
            self._runs = RunClient(self._session, self.stack.namespace)
            self.stack.wait_ready(self._runs.client)
        except BaseException:
            self.__exit__(*sys.exc_info())
            raise
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self._closing.set()
        # A second Ctrl-C (or a SIGTERM) during shut-down would orphan the services.
        with _signals_held():
            try:
                if self._runs is not None:
                    self._runs.close()
                    self._runs = None
                if self._session is not None:
                    self._session.close()
                    self._session = None
            finally:
                self.stack.__exit__(exc_type, exc, tb)

    def submit(self, trial: Trial) -> TrialRecord:
        assert self._runs is not None
        runs = self._runs
        request = trial.request()
        run_id = uuid.uuid4().hex[:12]
        unavailable = 0

        def on_event(ev: RunEvent) -> None:
            nonlocal unavailable
            unavailable += ev.kind == "service_unavailable"

        started = time.time()
        t0 = time.monotonic()
        try:
            start = StartRun(run_id=run_id, request=request, scene=scene_for(request))
            executive = runs.start(start)
        except (ServiceError, ValueError) as exc:
            result = RunResult(run_id=run_id, status="failed", message=f"not started: {exc}")
        else:
            result = runs.follow(
                run_id,
                executive,
                trial.request().wall_limit_s() + FINAL_EVENT_SLACK_S,
                on_event,
                check=self._check_alive,
            )
        return record_for(
            trial,
            result,
            started,
            time.time(),
            time.monotonic() - t0,
            unavailable,
            self.code_version,
        )

    def _check_alive(self) -> None:
        """Stops following a run when the bench shuts down or a service died (a bench
        measures: a restarted service would skew its figures)."""
        if self._closing.is_set():
            raise BenchAborted("the bench is shutting down")
        dead = self.stack.exited()
        if dead:
            raise BenchAborted(
                f"service process(es) exited: {dead} (logs in {self.stack.log_dir})"
            )
