"""The executive on the bus: `start` runs a problem in the background, events go out
on `<ns>/run/<id>/events` and into the run's history (`history` serves it), `cancel`
stops a run at its next iteration. While it holds a run, the executive keeps a
liveliness token `<ns>/hold/executive/<instance>/<run_id>`, so a client sees at once
when the process holding a run is gone."""

from __future__ import annotations

import logging
import threading
import time
from typing import Any

import zenoh

from proto.keys import EVENT_TYPE, events_key, hold_key
from proto.messages import Ack, RunRef
from proto.runs import EventKind, RunAccepted, RunEvent, RunHistory, RunHistoryRequest, StartRun
from services.common.bus import Client, ServiceError, encoding_for
from services.common.config import BusConfig
from services.common.runtime import default_instance, run_service
from services.executive.history import RunHistoryLog
from services.executive.loop import Run, RunSettings
from services.executive.workers import BusWorkers

log = logging.getLogger("rhtamp.executive")


def settings_for(start: StartRun) -> RunSettings:
    r = start.request
    return RunSettings(
        horizon=None if r.horizon == "inf" else int(r.horizon),
        baseline=r.baseline,
        seed=r.seed,
        max_iterations=r.max_iterations,
        time_limit_s=r.time_limit_s,
        wall_limit_s=r.wall_limit_s(),
        grasps_from_above=r.grasps_from_above,
        realtime=r.realtime,
        speculate=r.speculate,
    )


class Executive:
    def __init__(
        self, session: zenoh.Session, namespace: str, instance: str, max_runs: int = 4
    ) -> None:
        self._session, self._ns, self._instance = session, namespace, instance
        self._client = Client(session, namespace)
        self._runs: dict[str, threading.Event] = {}
        self._lock = threading.Lock()
        self._max_runs = max_runs
        self.history_log = RunHistoryLog()

    def history(self, req: RunHistoryRequest) -> RunHistory:
        return self.history_log.query(req)

    def start(self, req: StartRun) -> RunAccepted:
        with self._lock:
            if req.run_id in self._runs or self.history_log.query(
                RunHistoryRequest(run_id=req.run_id, limit=1)
            ).known:
                raise ServiceError(
                    "invalid_request", f"run_id: {req.run_id!r} is already known", "run_id"
                )
            if len(self._runs) >= self._max_runs:
                raise ServiceError(
                    "unavailable", f"executive busy: {len(self._runs)} runs in progress"
                )
            cancelled = threading.Event()
            self._runs[req.run_id] = cancelled
            self.history_log.open(req.run_id)
            holding = sorted(self._runs)
        token = self._session.liveliness().declare_token(
            hold_key(self._ns, "executive", self._instance, req.run_id)
        )
        threading.Thread(
            target=self._run,
            args=(req, cancelled, token),
            daemon=True,
            name=f"run-{req.run_id}",
        ).start()
        return RunAccepted(run_id=req.run_id, executive=self._instance, holding=holding)

    def cancel(self, req: RunRef) -> Ack:
        with self._lock:
            ev = self._runs.get(req.run_id)
        if ev is None:
            raise ServiceError("invalid_request", f"run_id: no active run {req.run_id!r}", "run_id")
        ev.set()
        return Ack()

    def _run(
        self, req: StartRun, cancelled: threading.Event, token: zenoh.LivelinessToken
    ) -> None:
        seq = 0
        t0 = time.perf_counter()
        key = events_key(self._ns, req.run_id)
        enc = encoding_for(EVENT_TYPE)
        lock = threading.Lock()

        def emit(kind: EventKind, message: str, iteration: int, data: dict[str, Any]) -> None:
            nonlocal seq
            with lock:
                seq += 1
                ev = RunEvent(
                    run_id=req.run_id,
                    seq=seq,
                    kind=kind,
                    iteration=iteration,
                    wall_s=time.perf_counter() - t0,
                    message=message,
                    data=data,
                )
                # Into the history first: a client told of it must be able to fetch it.
                self.history_log.append(ev)
                self._session.put(key, ev.model_dump_json(), encoding=enc)

        def unavailable(service: str, msg: str) -> None:
            emit(
                "service_unavailable",
                f"{service} unavailable, waiting: {msg}",
                0,
                {"service": service},
            )

        try:
            workers = BusWorkers(self._client, on_unavailable=unavailable)
            Run(req.run_id, req.scene, settings_for(req), workers, emit, cancelled).run()
        except Exception as exc:  # report, never die silently
            log.exception("run %s crashed", req.run_id)
            emit(
                "run_finished",
                f"failed: {type(exc).__name__}: {exc}",
                0,
                {"result": {"run_id": req.run_id, "status": "failed", "message": str(exc)}},
            )
        finally:
            self.history_log.finish(req.run_id)
            with self._lock:
                self._runs.pop(req.run_id, None)
            token.undeclare()


def main(config: BusConfig, instance: str | None = None, workers: int = 2) -> None:
    holder: dict[str, Executive] = {}
    inst = instance or default_instance("executive")

    def bind(session: zenoh.Session) -> None:
        holder["x"] = Executive(session, config.namespace, inst)

    def start(req: StartRun) -> RunAccepted:
        return holder["x"].start(req)

    def cancel(req: RunRef) -> Ack:
        return holder["x"].cancel(req)

    def history(req: RunHistoryRequest) -> RunHistory:
        return holder["x"].history(req)

    run_service(
        "executive",
        config,
        {"start": start, "cancel": cancel, "history": history},
        inst,
        workers,
        on_session=bind,
    )
