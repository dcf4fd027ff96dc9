"""A run seen, not read: a signed link to its live 3D view in the viewer, and its replay
as one standalone HTML file made from the world frames the gateway recorded.

A link and a replay are given for a run the caller may see, as every other route of a
run (docs/decisions/0034-viewer-console-replays.md).
"""

from __future__ import annotations

import time
from typing import Annotated
from urllib.parse import quote

from fastapi import APIRouter, Depends, Response
from pydantic import BaseModel

from proto.runs import RunEvent
from proto.scene import Scene
from services.common.scenarios import ScenarioError, scene_for
from services.common.view_tokens import VIEW_TOKEN_TTL_S, issue
from services.gateway.auth import Principal, principal
from services.gateway.deps import (
    get_frames,
    get_recorder,
    get_replays,
    get_settings,
    get_store,
    get_view_secret,
)
from services.gateway.errors import ApiError, responses
from services.gateway.frame_store import FrameStore
from services.gateway.frames import FrameRecorder
from services.gateway.routers.runs import visible_run
from services.gateway.settings import GatewaySettings
from services.gateway.store import FINAL, RunStore
from services.view3d.replay import ReplayBuilder, WindowMark
from services.view3d.window import window_objects, window_targets

router = APIRouter(prefix="/v1/runs", tags=["views"])

Store = Annotated[RunStore, Depends(get_store)]
Who = Annotated[Principal, Depends(principal)]


class ViewLink(BaseModel):
    url: str
    expires_at: float


@router.get("/{run_id}/view", response_model=ViewLink, responses=responses(401, 404))
def view_link(
    run_id: str,
    store: Store,
    who: Who,
    settings: Annotated[GatewaySettings, Depends(get_settings)],
    secret: Annotated[bytes, Depends(get_view_secret)],
) -> ViewLink:
    """A link to the run's live 3D view, valid for a few hours."""
    visible_run(store, run_id, who)
    now = time.time()
    token = issue(secret, run_id, now, VIEW_TOKEN_TTL_S)
    base = settings.viewer_url.rstrip("/")
    ws = ("wss" if base.startswith("https") else "ws") + base[base.index(":"):]
    url = f"{base}/?websocket={quote(f'{ws}/view/{token}', safe='')}&hideViserLogo"
    return ViewLink(url=url, expires_at=now + VIEW_TOKEN_TTL_S)


def window_marks(events: list[RunEvent], scene: Scene, start_s: float) -> list[WindowMark]:
    """When each horizon check's window began, in robot time from `start_s` (the run's
    first frame): the executed robot time an event carries in its time split."""
    marks = []
    for ev in events:
        window = ev.data.get("window")
        spent = ev.data.get("spent")
        if ev.kind != "horizon_check" or not isinstance(window, list):
            continue
        at = spent.get("execution_s", 0.0) if isinstance(spent, dict) else 0.0
        names = [str(a) for a in window]
        objects = tuple(window_objects(names, scene))
        marks.append(WindowMark(start_s + float(at), objects, window_targets(ev.data, scene)))
    return marks


@router.get(
    "/{run_id}/replay",
    response_class=Response,
    responses={
        **responses(401, 404, 409),
        200: {
            "content": {"text/html": {"schema": {"type": "string"}}},
            "description": "a standalone HTML replay",
        },
    },
)
def replay(
    run_id: str,
    store: Store,
    who: Who,
    frames: Annotated[FrameStore, Depends(get_frames)],
    recorder: Annotated[FrameRecorder | None, Depends(get_recorder)],
    builder: Annotated[ReplayBuilder, Depends(get_replays)],
) -> Response:
    """The ended run as one HTML file that plays in a browser with no server."""
    rec = visible_run(store, run_id, who)
    if rec.status not in FINAL:
        raise ApiError(409, ["path", "run_id"], "the run has not ended yet", "not_finished")
    html = frames.replay(run_id)
    if html is None:
        if recorder is not None:
            recorder.wait_idle()  # the run's last frames may still be on their way in
        recorded = frames.frames(run_id)
        if not recorded:
            raise ApiError(
                404, ["path", "run_id"], "no world frames were recorded for this run", "no_frames"
            )
        try:
            scene = scene_for(rec.request)
        except ScenarioError as exc:
            raise ApiError(409, ["path", "run_id"], str(exc), "scenario_gone") from None
        marks = window_marks(store.events(run_id), scene, recorded[0].sim_time_s)
        html = builder.build(scene, recorded, marks, title=f"rhtamp run {run_id}")
        frames.put_replay(run_id, html)
    return Response(
        html,
        media_type="text/html",
        headers={"Content-Disposition": f'attachment; filename="rhtamp-run-{run_id}.html"'},
    )
