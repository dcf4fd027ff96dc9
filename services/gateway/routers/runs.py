"""/v1/runs: submit a problem, list and read runs, cancel one, stream its progress.

Every route needs an API key; a run is visible only to the key that submitted it (and
to `admin`). Another key's run answers 404, as a run that does not exist does.
"""

from __future__ import annotations

import asyncio
import uuid
from collections.abc import AsyncIterator
from typing import Annotated

from fastapi import APIRouter, Depends, Header, Query, Response
from fastapi.responses import StreamingResponse

from proto.runs import RunEvent, RunRecord, RunRequest, RunResult
from services.common.bus import ServiceError
from services.common.scenarios import ScenarioError, scene_for
from services.gateway.auth import Principal, principal
from services.gateway.backend import Backend
from services.gateway.deps import get_backend, get_keeper, get_settings, get_store
from services.gateway.errors import ApiError, responses
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import FINAL, RunStore

router = APIRouter(prefix="/v1/runs", tags=["runs"])

Store = Annotated[RunStore, Depends(get_store)]
Settings = Annotated[GatewaySettings, Depends(get_settings)]
Who = Annotated[Principal, Depends(principal)]


def visible_run(store: RunStore, run_id: str, who: Principal) -> RunRecord:
    rec = store.get(run_id)
    if rec is None or not who.may_see(rec.owner):
        raise ApiError(404, ["path", "run_id"], "no such run", "not_found")
    return rec


@router.post(
    "", status_code=202, response_model=RunRecord, responses=responses(400, 401, 413, 422, 429)
)
def submit(
    req: RunRequest,
    response: Response,
    store: Store,
    keeper: Annotated[RunKeeper, Depends(get_keeper)],
    settings: Settings,
    who: Who,
) -> RunRecord:
    """Queue a run; it starts as soon as an executive has room (see `queue_position`)."""
    try:
        scene_for(req)
    except ScenarioError as exc:
        named = str(exc).split(":", 1)[0]
        field = named if named in ("scenario", "robot") else "scene"
        raise ApiError(422, ["body", field], str(exc), "invalid_scenario") from None
    if len(store.queued()) >= settings.max_queued:
        raise ApiError(
            429,
            ["body"],
            f"{settings.max_queued} runs are already waiting; retry later",
            "queue_full",
            headers={"Retry-After": str(settings.retry_after_s)},
        )
    run_id = uuid.uuid4().hex[:12]
    record = store.create(run_id, req, who.name)
    record.queue_position = store.queue_position(run_id)
    keeper.wake()
    response.headers["Location"] = f"/v1/runs/{run_id}"
    return record


@router.get("", response_model=list[RunRecord], responses=responses(401, 422))
def list_runs(
    store: Store, who: Who, limit: Annotated[int, Query(ge=1, le=1000)] = 100
) -> list[RunRecord]:
    """The caller's newest runs (every run, for `admin`)."""
    return store.recent(limit, owner=None if who.admin else who.name)


@router.get("/{run_id}", response_model=RunRecord, responses=responses(401, 404))
def get_run(run_id: str, store: Store, who: Who) -> RunRecord:
    return visible_run(store, run_id, who)


@router.post(
    "/{run_id}/cancel",
    status_code=202,
    response_model=RunRecord,
    responses=responses(401, 404, 409, 503),
)
def cancel_run(
    run_id: str,
    store: Store,
    who: Who,
    backend: Annotated[Backend, Depends(get_backend)],
    settings: Settings,
) -> RunRecord:
    """Cancel a run: a queued one at once, a running one at its next iteration (it
    then ends `cancelled`, as its executive reports)."""
    rec = visible_run(store, run_id, who)
    if rec.status in FINAL:
        raise ApiError(409, ["path", "run_id"], f"the run is already {rec.status}", "final")
    if rec.status == "queued":
        store.finish(
            run_id,
            RunResult(run_id=run_id, status="cancelled", message="cancelled before it started"),
        )
    elif rec.executive is not None:
        try:
            backend.cancel(run_id, rec.executive, settings.call_timeout_s)
        except ServiceError as exc:
            if exc.code in ("unavailable", "timeout"):
                raise ApiError(
                    503, ["executive"], "the run's executive did not answer", "unavailable"
                ) from None
            # "no active run": it ended meanwhile; the keeper stores how.
    return visible_run(store, run_id, who)


def _sse(ev: RunEvent) -> str:
    return f"id: {ev.seq}\nevent: {ev.kind}\ndata: {ev.model_dump_json()}\n\n"


@router.get(
    "/{run_id}/events",
    response_class=StreamingResponse,
    responses={200: {"content": {"text/event-stream": {}}}, **responses(401, 404, 422)},
)
async def stream_events(
    run_id: str,
    store: Store,
    settings: Settings,
    who: Who,
    last_event_id: Annotated[int | None, Header(ge=0)] = None,
) -> StreamingResponse:
    """Server-Sent Events of a run, from the first (or after Last-Event-ID) to the end."""
    visible_run(store, run_id, who)

    async def gen() -> AsyncIterator[str]:
        after = last_event_id or 0
        idle = 0.0
        while True:
            events = await asyncio.to_thread(store.events, run_id, after)
            for ev in events:
                after = ev.seq
                yield _sse(ev)
                if ev.kind == "run_finished":
                    return
            status = await asyncio.to_thread(store.status, run_id)
            if not events and status in FINAL and idle > 1.0:
                return  # ended without a final event (never started, lost, cancelled)
            idle = 0.0 if events else idle + settings.sse_poll_s
            if idle and int(idle / settings.sse_poll_s) % 75 == 0:
                yield ": keep-alive\n\n"
            await asyncio.sleep(settings.sse_poll_s)

    return StreamingResponse(
        gen(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
    )
