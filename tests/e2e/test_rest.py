"""`rhtamp serve` end to end: a problem submitted over REST, its SSE stream followed
(the `server` fixture is in conftest.py)."""

from __future__ import annotations

import json

import httpx

from tests.e2e.conftest import Server


def test_rest_submission_succeeds_and_stream_shows_the_horizon_moving(server: Server) -> None:
    health = httpx.get(f"{server.base}/healthz").json()
    assert all(health["services"][s] for s in ("task_planner", "reasoner", "executive"))
    assert httpx.post(f"{server.base}/v1/runs", json={"scenario": "x"}).status_code == 401
    r = httpx.post(
        f"{server.base}/v1/runs",
        json={"scenario": "clutter_table/15/problem_0", "horizon": 4, "seed": 0},
        headers=server.headers,
    )
    assert r.status_code == 202, r.text
    run_id = r.json()["id"]
    assert r.headers["location"] == f"/v1/runs/{run_id}"

    events = []
    with httpx.stream(
        "GET", f"{server.base}/v1/runs/{run_id}/events", headers=server.headers, timeout=900
    ) as stream:
        for line in stream.iter_lines():
            if line.startswith("data: "):
                events.append(json.loads(line[len("data: ") :]))
    seqs = [e["seq"] for e in events]
    assert seqs == list(range(1, len(seqs) + 1)), "events out of order or missing"
    assert events[0]["kind"] == "run_started" and events[-1]["kind"] == "run_finished"
    starts = [e["data"]["start"] for e in events if e["kind"] == "horizon_check"]
    assert max(starts) >= 3, f"the horizon never moved: {starts}"
    windows = [e["data"]["window"] for e in events if e["kind"] == "horizon_check"]
    assert all(1 <= len(w) <= 4 for w in windows)

    record = httpx.get(f"{server.base}/v1/runs/{run_id}", headers=server.headers).json()
    assert record["status"] == "succeeded", record
    assert record["result"]["actions"][-1] == "pick(object_0, table)"


def test_rest_rejects_bad_submission_and_keeps_serving(server: Server) -> None:
    r = httpx.post(
        f"{server.base}/v1/runs",
        json={"scenario": "clutter_table/15/problem_0", "horizon": "forever"},
        headers=server.headers,
    )
    assert r.status_code == 422 and "horizon" in r.text
    r = httpx.post(
        f"{server.base}/v1/runs",
        content=b"{not json",
        headers={**server.headers, "content-type": "application/json"},
    )
    assert r.status_code == 422
    assert httpx.get(f"{server.base}/healthz").status_code == 200
