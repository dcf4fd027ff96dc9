"""The REST surface and the keeper, with the executives replaced by an in-memory
double (a unit test of the gateway's own code; the end-to-end and compose tests drive
the real services)."""

from __future__ import annotations

import re
import sqlite3
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from proto.runs import WALL_LIMIT_FACTOR, RunAccepted, RunEvent, RunHistory, RunResult, StartRun
from services.common.bus import ServiceError
from services.gateway.app import create_app
from services.gateway.auth import ApiKeys
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore

ALICE, BOB, ADMIN = "alice-key-0123456789", "bob-key-0123456789ab", "admin-key-0123456789"
KEYS = f"alice:{ALICE},bob:{BOB},admin:{ADMIN}"
RUN = {"scenario": "clutter_table/15/problem_0", "horizon": 4}


def auth(key: str = ALICE) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


class Executives:
    """Executives as the keeper sees them: start, cancel, history, liveliness."""

    def __init__(self, capacity: int = 4) -> None:
        self.live = {"e1"}
        self.capacity = capacity
        self.events: dict[str, list[RunEvent]] = {}
        self.active: set[str] = set()
        self.started: list[StartRun] = []
        self.cancelled: list[str] = []

    def executives(self) -> list[str]:
        return sorted(self.live)

    def start(self, req: StartRun, executive: str, timeout_s: float) -> RunAccepted:
        if len(self.active) >= self.capacity:
            raise ServiceError("unavailable", f"executive busy: {len(self.active)} runs")
        self.started.append(req)
        self.active.add(req.run_id)
        self.events[req.run_id] = []
        self.emit(req.run_id, "run_started")
        return RunAccepted(run_id=req.run_id, executive=executive, holding=sorted(self.active))

    def emit(self, run_id: str, kind: str, **data: Any) -> None:
        evs = self.events[run_id]
        evs.append(RunEvent(run_id=run_id, seq=len(evs) + 1, kind=kind, data=data))  # type: ignore[arg-type]

    def finish(self, run_id: str, status: str = "succeeded") -> None:
        result = RunResult(run_id=run_id, status=status, actions=["pick(object_0, table)"])  # type: ignore[arg-type]
        self.emit(run_id, "run_finished", result=result.model_dump())
        self.active.discard(run_id)

    def cancel(self, run_id: str, executive: str, timeout_s: float) -> None:
        self.cancelled.append(run_id)

    def history(self, run_id: str, executive: str, after: int, timeout_s: float) -> RunHistory:
        if executive not in self.live:
            raise ServiceError("unavailable", "executive/history: no reply")
        if run_id not in self.events:
            return RunHistory(run_id=run_id, known=False)
        evs = self.events[run_id][after:]
        return RunHistory(run_id=run_id, known=True, events=evs, finished=run_id not in self.active)

    def alive(self) -> dict[str, list[str]]:
        return {"executive": sorted(self.live), "reasoner": []}


class Clock:
    def __init__(self) -> None:
        self.t = 1_000_000.0

    def __call__(self) -> float:
        return self.t


def _gateway(
    tmp_path: Path, backend: Executives, **settings: Any
) -> tuple[TestClient, RunStore, RunKeeper, Clock]:
    s = GatewaySettings(
        database=str(tmp_path / "runs.sqlite3"), sse_poll_s=0.01, api_keys=KEYS, **settings
    )
    store = RunStore(s.database)
    clock = Clock()
    keeper = RunKeeper(store, backend, s, clock=clock)
    app = create_app(s, backend, store, keeper, ApiKeys.parse(s.api_keys))
    return TestClient(app), store, keeper, clock


def test_a_submission_queues_then_starts_on_an_executive(tmp_path: Path) -> None:
    ex = Executives()
    http, _, keeper, _ = _gateway(tmp_path, ex)
    r = http.post("/v1/runs", json=RUN, headers=auth())
    assert r.status_code == 202
    run_id = r.json()["id"]
    assert r.headers["location"] == f"/v1/runs/{run_id}"
    assert r.json()["status"] == "queued" and r.json()["queue_position"] == 1
    keeper.tick()
    assert ex.started[0].scene.name == "clutter_table/15/problem_0"
    rec = http.get(f"/v1/runs/{run_id}", headers=auth()).json()
    assert rec["status"] == "running" and rec["executive"] == "e1" and rec["owner"] == "alice"
    ex.finish(run_id)
    keeper.nudge(run_id)
    keeper.tick()
    rec = http.get(f"/v1/runs/{run_id}", headers=auth()).json()
    assert rec["status"] == "succeeded" and rec["result"]["actions"] == ["pick(object_0, table)"]


def test_a_mobile_manipulator_run_starts_with_its_docking_error(tmp_path: Path) -> None:
    ex = Executives()
    http, _, keeper, _ = _gateway(tmp_path, ex)
    body = {"scenario": "sort_clutter/4_cylinders", "robot": "husky_ur5", "dock_noise": 0.03}
    r = http.post("/v1/runs", json=body, headers=auth())
    assert r.status_code == 202, r.text
    keeper.tick()
    scene = ex.started[0].scene
    assert scene.robot.name == "husky_ur5" and scene.perturbation.base_dock_noise == 0.03


NAN_SCENE = (
    '{"scene": {"name": "x", "surfaces": [{"id": "table", "pose": {"xyz": [NaN, 0, 0]},'
    ' "size": [1, 1, 0.1]}], "objects": [], "goal": {"on": {"table": "table"}}}}'
)


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"scenario": "clutter_table/15/missing"}, "scenario"),
        ({**RUN, "horizon": 0}, "horizon"),
        ({**RUN, "horizon": True}, "horizon"),
        ({**RUN, "baseline": "yes"}, "baseline"),
        ({**RUN, "seed": -1}, "seed"),
        ({**RUN, "robot": "r2d2"}, "robot"),
        ({**RUN, "robot": "husky_ur5"}, "robot"),
        ({"scenario": "sort_clutter/4_cylinders", "robot": "panda"}, "robot"),
        ({"scenario": "sort_clutter/4_cylinders", "dock_noise": -0.01}, "dock_noise"),
        ('{"scenario": "sort_clutter/4_cylinders", "dock_noise": NaN}', "dock_noise"),
        ({"scenario": "x" * 5000}, "scenario"),
        ({"scenario": "/work/main/compose.yaml"}, "scenario"),
        ({"scenario": "../compose"}, "scenario"),
        ({}, "scenario"),
        (NAN_SCENE, "xyz"),
        (NAN_SCENE.replace("NaN", "Infinity"), "xyz"),
        (NAN_SCENE.replace("NaN", "1e999"), "xyz"),
        ('{"scenario": "clutter_table/15/problem_0", "perception_noise": NaN}', "perception_noise"),
    ],
)
def test_a_bad_submission_is_refused_naming_the_field_and_stores_nothing(
    tmp_path: Path, body: dict[str, Any] | str, field: str
) -> None:
    http, store, _, _ = _gateway(tmp_path, Executives())
    if isinstance(body, str):
        headers = {**auth(), "Content-Type": "application/json"}
        r = http.post("/v1/runs", content=body, headers=headers)
    else:
        r = http.post("/v1/runs", json=body, headers=auth())
    assert r.status_code == 422, r.text
    items = r.json()["detail"]
    assert all(set(i) == {"loc", "msg", "type"} for i in items)
    assert field in str(items)
    assert "/work" not in r.text and "scenarios" not in r.text.replace('"scenario"', "")
    assert store.recent() == []
    assert http.get("/v1/runs", headers=auth(ADMIN)).status_code == 200


def test_a_scene_beyond_the_object_limit_is_refused(tmp_path: Path) -> None:
    http, _, _, _ = _gateway(tmp_path, Executives(), max_body_bytes=10 << 20)
    objects = [
        {"id": f"o{i}", "geometry": {"shape": "cylinder", "radius": 0.02, "height": 0.1},
         "pose": {"xyz": [0.5, 0.0, 0.85]}}
        for i in range(201)
    ]
    scene = {"name": "big", "surfaces": [{"id": "table", "pose": {}, "size": [1, 1, 0.1]}],
             "objects": objects, "goal": {"holding": "o0"}}
    r = http.post("/v1/runs", json={"scene": scene}, headers=auth())
    assert r.status_code == 422 and "objects" in str(r.json()["detail"][0]["loc"])


def test_a_body_over_the_limit_is_413(tmp_path: Path) -> None:
    http, store, _, _ = _gateway(tmp_path, Executives(), max_body_bytes=1000)
    r = http.post("/v1/runs", json={**RUN, "pad": "x" * 2000}, headers=auth())
    assert r.status_code == 413 and r.json()["detail"][0]["type"] == "too_large"
    assert store.recent() == []


def test_keys_are_needed_and_a_run_is_its_owners(tmp_path: Path) -> None:
    http, _, _, _ = _gateway(tmp_path, Executives())
    assert http.post("/v1/runs", json=RUN).status_code == 401
    assert http.post("/v1/runs", json=RUN, headers=auth("not-a-key-at-all-xx")).status_code == 401
    assert http.get("/v1/runs").json()["detail"][0]["type"] == "unauthorized"
    run_id = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    assert http.get(f"/v1/runs/{run_id}", headers=auth(BOB)).status_code == 404
    assert http.post(f"/v1/runs/{run_id}/cancel", headers=auth(BOB)).status_code == 404
    assert http.get(f"/v1/runs/{run_id}/events", headers=auth(BOB)).status_code == 404
    assert http.get("/v1/runs", headers=auth(BOB)).json() == []
    assert [r["id"] for r in http.get("/v1/runs", headers=auth()).json()] == [run_id]
    assert [r["id"] for r in http.get("/v1/runs", headers=auth(ADMIN)).json()] == [run_id]


def test_beyond_capacity_runs_wait_queued_in_order_and_a_full_queue_is_429(
    tmp_path: Path,
) -> None:
    ex = Executives(capacity=2)
    http, _, keeper, _ = _gateway(tmp_path, ex, max_queued=3)
    ids = [http.post("/v1/runs", json=RUN, headers=auth()).json()["id"] for _ in range(3)]
    full = http.post("/v1/runs", json=RUN, headers=auth())
    assert full.status_code == 429 and int(full.headers["retry-after"]) > 0
    keeper.tick()
    recs = {r["id"]: r for r in http.get("/v1/runs", headers=auth()).json()}
    assert [recs[i]["status"] for i in ids] == ["running", "running", "queued"]
    assert recs[ids[2]]["queue_position"] == 1
    ex.finish(ids[0])  # no nudge: the gateway learns of the end from the next start
    keeper.tick()
    recs = {r["id"]: r for r in http.get("/v1/runs", headers=auth()).json()}
    assert [recs[i]["status"] for i in ids] == ["succeeded", "running", "running"]
    assert [s.run_id for s in ex.started] == ids


def test_events_are_taken_from_the_executive_never_from_the_bus(tmp_path: Path) -> None:
    ex = Executives()
    http, store, keeper, _ = _gateway(tmp_path, ex)
    run_id = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    keeper.tick()
    # A nudge for a run nobody submitted, and one for ours with nothing new, add nothing.
    keeper.nudge("forged0run")
    keeper.nudge(run_id)
    keeper.tick()
    assert store.get("forged0run") is None
    assert [e.seq for e in store.events(run_id)] == [1]
    ex.emit(run_id, "task_plan")
    ex.emit(run_id, "horizon_check")
    ex.finish(run_id, "failed")
    keeper.nudge(run_id)
    keeper.tick()
    assert [e.kind for e in store.events(run_id)] == [
        "run_started", "task_plan", "horizon_check", "run_finished"
    ]
    rec = store.get(run_id)
    assert rec is not None and rec.status == "failed"


def test_a_run_whose_executive_is_gone_or_restarted_is_failed_with_the_reason(
    tmp_path: Path,
) -> None:
    ex = Executives()
    http, store, keeper, clock = _gateway(tmp_path, ex)
    gone, restarted = (http.post("/v1/runs", json=RUN, headers=auth()).json()["id"] for _ in "ab")
    keeper.tick()
    del ex.events[restarted]  # the executive came back with no record of it
    ex.live.clear()
    keeper.tick()
    assert store.status(gone) == "running"  # a blip is not a loss
    clock.t += 5
    keeper.tick()
    rec = store.get(gone)
    assert rec is not None and rec.status == "failed" and rec.result is not None
    assert "executive e1 is gone" in rec.result.message
    ex.live.add("e1")
    # The other one had already failed with the first; a restarted executive's run:
    other = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    keeper.tick()
    del ex.events[other]
    keeper.nudge(other)
    keeper.tick()
    rec = store.get(other)
    assert rec is not None and rec.status == "failed" and rec.result is not None
    assert "no record of the run" in rec.result.message


def test_a_run_past_its_deadline_is_cancelled_and_failed(tmp_path: Path) -> None:
    """The deadline is the run's wall time limit (WALL_LIMIT_FACTOR times its planning
    time limit) plus the slack."""
    ex = Executives()
    http, store, keeper, clock = _gateway(tmp_path, ex, deadline_slack_s=10.0)
    run_id = http.post("/v1/runs", json={**RUN, "time_limit_s": 5.0}, headers=auth()).json()["id"]
    keeper.tick()
    clock.t += 5.0 * WALL_LIMIT_FACTOR + 10.0 - 1.0  # its wall time limit, plus the slack
    keeper.tick()
    assert store.status(run_id) == "running"
    clock.t += 2
    keeper.tick()
    assert store.status(run_id) == "failed" and ex.cancelled == [run_id]


def test_cancel_over_rest(tmp_path: Path) -> None:
    ex = Executives(capacity=1)
    http, store, keeper, _ = _gateway(tmp_path, ex)
    running, waiting = (http.post("/v1/runs", json=RUN, headers=auth()).json()["id"] for _ in "ab")
    keeper.tick()
    r = http.post(f"/v1/runs/{waiting}/cancel", headers=auth())
    assert r.status_code == 202 and r.json()["status"] == "cancelled"
    assert http.post(f"/v1/runs/{waiting}/cancel", headers=auth()).status_code == 409
    assert http.post(f"/v1/runs/{running}/cancel", headers=auth(ADMIN)).status_code == 202
    assert ex.cancelled == [running]
    ex.finish(running, "cancelled")
    keeper.nudge(running)
    keeper.tick()
    assert store.status(running) == "cancelled"
    assert [s.run_id for s in ex.started] == [running]  # the cancelled one never started


def test_an_unreadable_record_never_takes_the_list_down_and_old_files_migrate(
    tmp_path: Path,
) -> None:
    db = tmp_path / "runs.sqlite3"
    old = sqlite3.connect(db)
    old.executescript(
        "CREATE TABLE runs (id TEXT PRIMARY KEY, status TEXT NOT NULL, request TEXT NOT NULL,"
        " result TEXT, created_at REAL NOT NULL);"
        "CREATE TABLE events (run_id TEXT NOT NULL, seq INTEGER NOT NULL, body TEXT NOT NULL,"
        " PRIMARY KEY (run_id, seq));"
    )
    old.execute(
        "INSERT INTO runs VALUES ('old1', 'succeeded', ?, NULL, 1.0)",
        ('{"scenario": "clutter_table/15/problem_0"}',),
    )
    old.execute(
        "INSERT INTO runs VALUES ('bad1', 'running', ?, NULL, 2.0)",
        ('{"scene": {"name": "x", "surfaces": [{"id": "t", "pose": {"xyz": [null, 0, 0]}}]}}',),
    )
    old.commit()
    old.close()
    http, store, _, _ = _gateway(tmp_path, Executives())
    r = http.get("/v1/runs", headers=auth(ADMIN))
    assert r.status_code == 200 and [x["id"] for x in r.json()] == ["old1"]
    assert http.get("/v1/runs/bad1", headers=auth(ADMIN)).status_code == 404
    assert http.get("/v1/runs", headers=auth()).json() == []  # ownerless: admin's only


def test_events_stream_in_order_and_survive_restart(tmp_path: Path) -> None:
    ex = Executives()
    http, store, keeper, _ = _gateway(tmp_path, ex)
    run_id = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    keeper.tick()
    ex.emit(run_id, "task_plan")
    ex.finish(run_id)
    keeper.nudge(run_id)
    keeper.tick()
    store.close()
    http2, _, _, _ = _gateway(tmp_path, ex)
    with http2.stream("GET", f"/v1/runs/{run_id}/events", headers=auth()) as r:
        body = "".join(r.iter_text())
    kinds = [line.split(": ", 1)[1] for line in body.splitlines() if line.startswith("event: ")]
    assert kinds == ["run_started", "task_plan", "run_finished"]
    headers = {**auth(), "Last-Event-ID": "2"}
    with http2.stream("GET", f"/v1/runs/{run_id}/events", headers=headers) as r:
        assert r.status_code == 200
        rest = "".join(r.iter_text())
    assert "event: task_plan" not in rest and "event: run_finished" in rest
    assert [x["id"] for x in http2.get("/v1/runs?limit=1", headers=auth()).json()] == [run_id]
    assert http2.get("/v1/runs?limit=0", headers=auth()).status_code == 422


def test_the_schema_documents_every_status_and_health_is_open(tmp_path: Path) -> None:
    http, _, _, _ = _gateway(tmp_path, Executives())
    paths = http.get("/openapi.json").json()["paths"]
    assert set(paths["/v1/runs"]["post"]["responses"]) >= {"202", "401", "413", "422", "429"}
    assert set(paths["/v1/runs/{run_id}/cancel"]["post"]["responses"]) >= {"404", "409", "503"}
    h = http.get("/healthz").json()
    assert h["status"] == "degraded" and h["services"]["executive"] == ["e1"]


def test_keys_must_be_configured_and_well_formed() -> None:
    with pytest.raises(ValueError, match="none configured"):
        ApiKeys.parse("")
    with pytest.raises(ValueError, match="shorter"):
        ApiKeys.parse("a:short")
    assert ApiKeys.parse(KEYS).who(BOB) == "bob"
    assert ApiKeys.parse(KEYS).who(BOB + "x") is None


def test_api_pages_load_every_asset_from_the_deployment(tmp_path: Path) -> None:
    """/docs and /redoc name no CDN: every script and style they load is served here."""
    http, _, _, _ = _gateway(tmp_path, Executives())
    for page, needed in (("/docs", "swagger-ui-bundle.js"), ("/redoc", "redoc.standalone.js")):
        r = http.get(page)
        assert r.status_code == 200 and "text/html" in r.headers["content-type"]
        assets = re.findall(r'(?:src|href)="([^"]+)"', r.text)
        assert any(a.endswith(needed) for a in assets), assets
        for url in assets:
            assert url.startswith("/"), f"{page} loads {url} from elsewhere"
            got = http.get(url)
            assert got.status_code == 200 and len(got.content) > 1000, url
    assert http.get("/docs/oauth2-redirect").status_code == 200
    assert "/docs" not in http.get("/openapi.json").json()["paths"]
