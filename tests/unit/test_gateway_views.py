"""The gateway's console, scene parsing, view links and replays, with the executives
replaced by the in-memory double of test_gateway.py."""

from __future__ import annotations

import time
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlsplit

from proto.messages import WorldFrame
from proto.runs import RunResult
from services.common.scenarios import load_scene, resolve
from services.common.view_tokens import verify
from tests.unit.test_gateway import BOB, RUN, Executives, _gateway, auth


def test_a_scene_file_is_read_checked_and_answered_as_json(tmp_path: Path) -> None:
    http, *_ = _gateway(tmp_path, Executives())
    text = resolve("clutter_table/15/problem_0").read_text()
    r = http.post("/v1/scenes/parse", content=text, headers=auth())
    assert r.status_code == 200, r.text
    assert r.json() == load_scene("clutter_table/15/problem_0").model_dump(mode="json")
    # The answer is what a submission takes inline.
    sub = http.post("/v1/runs", json={"scene": r.json()}, headers=auth())
    assert sub.status_code == 202, sub.text
    bomb = "a: &a [x, x]\nb: &b [*a, *a]\nc: [*b, *b]\n"
    cases = {
        bomb: "anchors and aliases",
        "- just\n- a list\n": "must hold a mapping",
        "name: [unclosed": "not YAML or JSON",
        "[" * 5000: "",
    }
    for body, says in cases.items():
        bad = http.post("/v1/scenes/parse", content=body, headers=auth())
        assert bad.status_code == 422, (body[:40], bad.text)
        assert says in bad.json()["detail"][0]["msg"]
    wrong = text.replace("name:", "nome:", 1)
    bad = http.post("/v1/scenes/parse", content=wrong, headers=auth())
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"][0] == "body"
    assert http.post("/v1/scenes/parse", content=b"\xff\xfe", headers=auth()).status_code == 422
    assert http.post("/v1/scenes/parse", content=text).status_code == 401


def test_the_console_is_served_with_a_policy_that_frames_only_the_viewer(tmp_path: Path) -> None:
    http, *_ = _gateway(tmp_path, Executives(), viewer_url="http://cell-7:8080")
    page = http.get("/")
    assert page.status_code == 200 and 'id="submit-form"' in page.text
    policy = page.headers["content-security-policy"]
    assert "default-src 'self'" in policy and "frame-src http://cell-7:8080" in policy
    assert 'data-viewer-origin="http://cell-7:8080"' in page.text
    assert http.get("/console/console.js").status_code == 200
    assert http.get("/console/%2e%2e/settings.py").status_code == 404
    names = http.get("/v1/scenarios", headers=auth()).json()["scenarios"]
    assert "clutter_table/15/problem_0" in names and all(not n.endswith(".yaml") for n in names)
    assert http.get("/v1/scenarios").status_code == 401


def test_a_view_link_is_signed_for_a_run_its_caller_may_see(tmp_path: Path) -> None:
    http, *_ = _gateway(tmp_path, Executives(), viewer_url="http://cell-7:8080")
    run_id = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    assert http.get(f"/v1/runs/{run_id}/view", headers=auth(BOB)).status_code == 404
    link = http.get(f"/v1/runs/{run_id}/view", headers=auth()).json()
    url = urlsplit(link["url"])
    assert (url.scheme, url.netloc) == ("http", "cell-7:8080")
    ws = urlsplit(unquote(parse_qs(url.query)["websocket"][0]))
    assert (ws.scheme, ws.netloc) == ("ws", "cell-7:8080") and ws.path.startswith("/view/")
    secret = http.app.state.view_secret  # type: ignore[attr-defined]
    assert verify(secret, ws.path[len("/view/"):], time.time()) == run_id
    assert link["expires_at"] > time.time() + 3600


def test_a_replay_is_made_of_the_recorded_frames_once_the_run_has_ended(tmp_path: Path) -> None:
    http, store, *_ = _gateway(tmp_path, Executives())
    run_id = http.post("/v1/runs", json=RUN, headers=auth()).json()["id"]
    r = http.get(f"/v1/runs/{run_id}/replay", headers=auth())
    assert r.status_code == 409 and r.json()["detail"][0]["type"] == "not_finished"
    store.finish(run_id, RunResult(run_id=run_id, status="succeeded", message="goal reached"))
    r = http.get(f"/v1/runs/{run_id}/replay", headers=auth())
    assert r.status_code == 404 and r.json()["detail"][0]["type"] == "no_frames"
    frames = http.app.state.frames  # type: ignore[attr-defined]
    recorded = [WorldFrame(run_id=run_id, seq=i, sim_time_s=i / 10, q=[0.0] * 7)
                for i in range(20)]
    frames.add(recorded)
    r = http.get(f"/v1/runs/{run_id}/replay", headers=auth())
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert "__VISER_EMBED_DATA__" in r.text
    assert f'filename="rhtamp-run-{run_id}.html"' in r.headers["content-disposition"]
    assert frames.replay(run_id) == r.text  # stored: made once
    assert http.get(f"/v1/runs/{run_id}/replay", headers=auth(BOB)).status_code == 404
