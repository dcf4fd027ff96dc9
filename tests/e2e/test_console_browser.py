"""The web console, the 3D viewer and replays in a real browser: Debian's chromium,
headless with software WebGL, driven by Playwright, against a whole local deployment
(`rhtamp serve`, the viewer included). Screenshots go to .cache/artifacts/."""

from __future__ import annotations

import re
import shutil
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from playwright.sync_api import Browser, Page, Route, sync_playwright
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from services.common.scenarios import resolve
from tests.e2e.conftest import Server

ARTIFACTS = Path(".cache") / "artifacts"
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
JOINTS = re.compile(r"joints:\s*([-\d. ]+)")


@pytest.fixture()
def browser() -> Iterator[Browser]:
    chromium = shutil.which("chromium")
    assert chromium, "Debian's chromium is needed (make browser installs it)"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()


def _local_only(route: Route) -> None:
    """Let requests to this machine through, and nothing else (a cell with no internet)."""
    url = route.request.url
    local = url.startswith(("http://127.0.0.1", "ws://127.0.0.1", "file:", "data:", "blob:"))
    if local:
        route.continue_()
    else:
        route.abort()


def _sign_in(page: Page, server: Server) -> None:
    page.goto(server.base + "/")
    page.fill("#api-key", server.key)
    page.click("#sign-in-form button[type=submit]")
    page.wait_for_selector("#runs:not([hidden])")


def _joints(page: Page) -> str | None:
    """The joints the viewer's panel shows now (None while its page is loading)."""
    try:
        body = page.frame_locator("#viewer").locator("body").inner_text(timeout=5000)
    except PlaywrightTimeout:
        return None
    m = JOINTS.search(body)
    return m.group(1).strip() if m else None


def test_the_console_submits_a_run_and_shows_it_live_in_3d(
    server: Server, browser: Browser, tmp_path: Path
) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    context = browser.new_context(viewport={"width": 1400, "height": 900})
    context.route("**/*", _local_only)
    page = context.new_page()
    _sign_in(page, server)
    page.click("a[href='#/submit']")
    page.wait_for_selector("#scenario option[value='clutter_table/15/problem_0']", state="attached")
    # A scene file with a wrong field is refused, the field named, nothing submitted.
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(resolve("clutter_table/15/problem_0").read_text().replace("goal:", "gaol:"))
    page.set_input_files("#scene-file", str(wrong))
    page.click("#submit-button")
    page.wait_for_selector("#submit-error:has-text('Scene file not accepted')")
    assert "body.goal: Field required" in page.inner_text("#submit-error")
    assert httpx.get(f"{server.base}/v1/runs", headers=server.headers).json() == []
    page.set_input_files("#scene-file", [])
    page.select_option("#scenario", "clutter_table/15/problem_0")
    page.check("#realtime")  # at the robot's own speed, so the view has time to move
    page.click("#submit-button")
    page.wait_for_selector("#run:not([hidden])")
    run_id = page.inner_text("#run-id")
    assert re.fullmatch(r"[A-Za-z0-9_-]+", run_id)
    # The viewer's page is framed, its canvas drawn, and the robot's joints change.
    seen: list[str] = []
    deadline = time.monotonic() + 180
    while len(set(seen)) < 3:
        assert time.monotonic() < deadline, f"joints never moved in the view: {seen}"
        j = _joints(page)
        if j is not None and (not seen or j != seen[-1]):
            seen.append(j)
        time.sleep(0.5)
    assert page.frame_locator("#viewer").locator("canvas").count() >= 1
    page.screenshot(path=str(ARTIFACTS / "console-run.png"))
    page.wait_for_selector("#run-status[data-status='succeeded']", timeout=400_000)
    events = page.locator("#events li").all_inner_texts()
    assert any("run_finished" in e for e in events)
    assert any("horizon_check" in e for e in events)
    assert page.locator("#split-bar span").count() == 4
    # The run is in the list with its status.
    page.click("a[href='#/runs']")
    row = page.locator(f"#run-rows tr:has(a:text-is('{run_id}'))")
    row.wait_for()
    assert row.get_attribute("data-status") == "succeeded"
    context.close()


def test_a_downloaded_replay_plays_with_no_server(
    server: Server, browser: Browser, tmp_path: Path
) -> None:
    body = {"scenario": "clutter_table/15/problem_0", "horizon": 4, "seed": 0}
    r = httpx.post(f"{server.base}/v1/runs", json=body, headers=server.headers, timeout=30)
    assert r.status_code == 202, r.text
    run_id = r.json()["id"]
    deadline = time.monotonic() + 400
    while True:
        rec = httpx.get(f"{server.base}/v1/runs/{run_id}", headers=server.headers).json()
        if rec["status"] in ("succeeded", "failed", "cancelled"):
            break
        assert time.monotonic() < deadline, rec
        time.sleep(1)
    assert rec["status"] == "succeeded", rec
    got = httpx.get(f"{server.base}/v1/runs/{run_id}/replay", headers=server.headers, timeout=120)
    assert got.status_code == 200, got.text[:300]
    assert got.headers["content-type"].startswith("text/html")
    assert f"rhtamp-run-{run_id}.html" in got.headers["content-disposition"]
    replay = tmp_path / "replay.html"
    replay.write_bytes(got.content)
    # Without a valid key there is no replay.
    wrong = {"Authorization": "Bearer x"}
    other = httpx.get(f"{server.base}/v1/runs/{run_id}/replay", headers=wrong)
    assert other.status_code == 401

    context = browser.new_context(viewport={"width": 1000, "height": 700})
    context.route("**/*", _local_only)
    page = context.new_page()
    page.goto(replay.as_uri())
    page.wait_for_selector("canvas")
    slider = page.locator("[role=slider]").first
    slider.wait_for(state="attached")
    times = []
    shots = []
    for _ in range(3):
        time.sleep(1.5)
        times.append(float(slider.get_attribute("aria-valuenow") or "nan"))
        shots.append(page.locator("canvas").first.screenshot())
    # Moving (it loops at the end, so only the change is certain).
    assert len(set(times)) == 3, f"the playback bar does not move: {times}"
    assert shots[0] != shots[2], "the scene did not change while playing"
    page.screenshot(path=str(ARTIFACTS / "replay.png"))
    context.close()


def test_the_api_pages_work_with_the_network_blocked(server: Server, browser: Browser) -> None:
    context = browser.new_context()
    blocked: list[str] = []

    def local_only(route: Route) -> None:
        # What a page needs to work (code, styles, data); ReDoc's footer asks a CDN for
        # its vendor's logo, an image the page does without.
        needed = route.request.resource_type != "image"
        if needed and not route.request.url.startswith("http://127.0.0.1"):
            blocked.append(route.request.url)
        _local_only(route)

    context.route("**/*", local_only)
    page = context.new_page()
    page.goto(server.base + "/docs")
    page.wait_for_selector(".opblock", timeout=30_000)
    summaries = page.locator(".opblock-summary-path").all_inner_texts()
    assert "/v1/runs" in summaries and "/v1/runs/{run_id}/replay" in summaries
    page.goto(server.base + "/redoc")
    page.get_by_text("/v1/runs/{run_id}/replay").first.wait_for(timeout=30_000)
    # The console links both.
    page.goto(server.base + "/")
    assert page.locator("a[href='/docs']").count() == 1
    assert page.locator("a[href='/redoc']").count() == 1
    assert blocked == [], f"the pages asked the internet for {blocked}"
    context.close()
