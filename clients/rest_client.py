"""A typed client of the gateway's REST API (`RestClient`): submit, get, list, cancel,
a run's events with resume after a dropped connection, and wait for the end.

    with RestClient("http://127.0.0.1:8000", key) as api:
        run = api.submit(RunRequest(scenario="clutter_table/15/problem_0"))
        for ev in api.events(run.id):
            print(ev.kind, ev.message)
        print(api.get(run.id).status)
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Iterator
from pathlib import Path
from types import TracebackType
from typing import Any
from urllib.parse import urlsplit

import httpx
from pydantic import TypeAdapter, ValidationError

from proto.runs import RunEvent, RunRecord, RunRequest

FINAL_STATUSES = ("succeeded", "failed", "cancelled")
# An API key from the environment, or from the file `rhtamp serve` writes (`name:key`).
KEY_ENV = "RHTAMP_API_KEY"
DEFAULT_KEY_FILE = Path(".cache") / "api-keys"
_RECORDS = TypeAdapter(list[RunRecord])


class RestError(Exception):
    """The gateway refused a call: its status, and the error body's first item (the
    field it names, `loc`, and why)."""

    def __init__(self, status: int, loc: list[str | int], message: str, kind: str) -> None:
        where = ".".join(str(p) for p in loc)
        super().__init__(f"{status} {where}: {message}" if where else f"{status}: {message}")
        self.status, self.loc, self.message, self.kind = status, loc, message, kind


def checked_url(url: str) -> str:
    """`url` without a trailing slash, or ValueError naming `url` when it is not an
    http(s) URL with a host."""
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise ValueError(f"url: {url!r} is not an http:// or https:// URL with a host")
    return url.rstrip("/")


def api_key(key_file: Path | None = None) -> str:
    """The key to call with: `RHTAMP_API_KEY`, else the first line of `key_file` (or of
    .cache/api-keys, which `rhtamp serve` makes), as `key` or `name:key`."""
    env = os.environ.get(KEY_ENV, "").strip()
    if env and key_file is None:
        return env
    path = key_file or DEFAULT_KEY_FILE
    try:
        first = path.read_text().strip().splitlines()[0]
    except (OSError, IndexError):
        raise ValueError(
            f"key: set {KEY_ENV} or give --key-file (no key in {path})"
        ) from None
    return first.partition(":")[2].strip() if ":" in first else first.strip()


class RestClient:
    """One gateway, one API key. Every call raises `RestError` for a refusal and
    `httpx.HTTPError` when the gateway cannot be reached."""

    def __init__(
        self,
        base_url: str,
        key: str,
        timeout_s: float = 30.0,
        retry_s: float = 1.0,
        transport: httpx.BaseTransport | None = None,
    ) -> None:
        self.base = checked_url(base_url)
        self._retry_s = retry_s
        self._http = httpx.Client(
            base_url=self.base,
            headers={"Authorization": f"Bearer {key}"},
            timeout=timeout_s,
            transport=transport,
        )

    def __enter__(self) -> RestClient:
        return self

    def __exit__(
        self, t: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    # ------------------------------------------------------------------ calls

    def submit(self, request: RunRequest) -> RunRecord:
        body = request.model_dump(mode="json", exclude_none=True)
        return RunRecord.model_validate(self._call("POST", "/v1/runs", json=body))

    def get(self, run_id: str) -> RunRecord:
        return RunRecord.model_validate(self._call("GET", f"/v1/runs/{run_id}"))

    def list(self, limit: int = 100) -> list[RunRecord]:
        return _RECORDS.validate_python(self._call("GET", "/v1/runs", params={"limit": limit}))

    def get_health(self) -> dict[str, Any]:
        """`GET /healthz`: which services the gateway sees alive."""
        health: dict[str, Any] = self._call("GET", "/healthz")
        return health

    def cancel(self, run_id: str) -> RunRecord:
        return RunRecord.model_validate(self._call("POST", f"/v1/runs/{run_id}/cancel"))

    def events(self, run_id: str, after: int = 0, patience_s: float = 60.0) -> Iterator[RunEvent]:
        """The run's events after `after`, in order, to its last. A dropped connection
        is opened again with Last-Event-ID, so none is missed or repeated; the stream
        gives up after `patience_s` without reaching the gateway."""
        last = after
        lost_since: float | None = None
        while True:
            headers = {"Last-Event-ID": str(last)} if last else {}
            try:
                with self._http.stream(
                    "GET", f"/v1/runs/{run_id}/events", headers=headers, timeout=None
                ) as r:
                    if r.status_code != 200:
                        r.read()
                        raise _refusal(r)
                    lost_since = None
                    for ev in _parse_sse(r.iter_lines()):
                        if ev.seq <= last:
                            continue
                        last = ev.seq
                        yield ev
                        if ev.kind == "run_finished":
                            return
                # The stream ended with no final event: the run ended without one.
                if self.get(run_id).status in FINAL_STATUSES:
                    return
            except httpx.TransportError:  # dropped, refused, or cut mid-event
                now = time.monotonic()
                lost_since = now if lost_since is None else lost_since
                if now - lost_since > patience_s:
                    raise
            time.sleep(self._retry_s)

    def wait(self, run_id: str, timeout_s: float, poll_s: float = 1.0) -> RunRecord:
        """The run's record once it has ended; TimeoutError after `timeout_s`."""
        deadline = time.monotonic() + timeout_s
        while True:
            rec = self.get(run_id)
            if rec.status in FINAL_STATUSES:
                return rec
            if time.monotonic() >= deadline:
                raise TimeoutError(f"run {run_id} still {rec.status} after {timeout_s:g} s")
            time.sleep(poll_s)

    # ---------------------------------------------------------------- private

    def _call(self, method: str, path: str, **kw: Any) -> Any:
        r = self._http.request(method, path, **kw)
        if r.status_code >= 400:
            raise _refusal(r)
        return r.json()


def _refusal(r: httpx.Response) -> RestError:
    try:
        item = r.json()["detail"][0]
        return RestError(r.status_code, list(item["loc"]), str(item["msg"]), str(item["type"]))
    except (ValueError, KeyError, IndexError, TypeError):
        return RestError(r.status_code, [], r.text[:200] or r.reason_phrase, "http")


def _parse_sse(lines: Iterator[str]) -> Iterator[RunEvent]:
    """The events of a Server-Sent Events stream (its `data:` lines; comments and the
    `id:`/`event:` lines, which repeat what the data holds, are skipped)."""
    data: list[str] = []
    for line in lines:
        if line.startswith("data:"):
            data.append(line[5:].lstrip())
        elif not line and data:
            try:
                yield RunEvent.model_validate(json.loads("\n".join(data)))
            except (ValueError, ValidationError) as exc:
                raise RestError(200, ["events"], f"a malformed event: {exc}", "malformed") from None
            data = []
