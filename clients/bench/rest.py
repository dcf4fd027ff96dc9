"""A bench on a deployment that is already running (`RestSubmitter`): each trial
submitted to its gateway over REST and followed to its end, as `rhtamp submit
--watch` does. The deployment's code is its own: a record names the gateway it ran
on (`deployment`), and no code version of this checkout."""

from __future__ import annotations

import threading
import time
from types import TracebackType

from clients.bench.grid import Trial
from clients.bench.runner import BenchAborted, TrialRecord, record_for
from clients.rest_client import RestClient, RestError
from proto.runs import RunResult

# While the gateway's queue is full (429), a trial asks again this often.
QUEUE_FULL_RETRY_S = 2.0


class RestSubmitter:
    def __init__(self, url: str, key: str) -> None:
        self.url = url
        self._api = RestClient(url, key)
        self._closing = threading.Event()

    def __enter__(self) -> RestSubmitter:
        self._api.get_health()
        return self

    def __exit__(
        self, t: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._closing.set()
        self._api.close()

    def submit(self, trial: Trial) -> TrialRecord:
        started, t0 = time.time(), time.monotonic()
        unavailable = 0
        try:
            run_id = self._accepted(trial)
        except RestError as exc:
            result = RunResult(run_id="-", status="failed", message=f"not started: {exc}")
        else:
            for ev in self._api.events(run_id):
                if self._closing.is_set():
                    raise BenchAborted("the bench is shutting down")
                unavailable += ev.kind == "service_unavailable"
            final = self._api.get(run_id)
            result = final.result or RunResult(
                run_id=run_id, status=final.status, message="ended with no result"
            )
        record = record_for(
            trial, result, started, time.time(), time.monotonic() - t0, unavailable
        )
        return record.model_copy(update={"deployment": self.url})

    def _accepted(self, trial: Trial) -> str:
        while True:
            try:
                return self._api.submit(trial.request()).id
            except RestError as exc:
                if exc.status != 429 or self._closing.wait(QUEUE_FULL_RETRY_S):
                    raise
