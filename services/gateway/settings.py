"""The gateway's settings, in one place (environment, then flags).

Environment:
  RHTAMP_DB               SQLite file of run records and events
  RHTAMP_API_KEYS         comma-separated `name:key` pairs
  RHTAMP_API_KEYS_FILE    a file of `name:key` lines (# comments allowed)
  RHTAMP_MAX_QUEUED       submissions that may wait for an executive (default 64)
  RHTAMP_VIEWER_URL       the 3D viewer as a browser reaches it (default http://localhost:8080)
  RHTAMP_VIEW_SECRET_FILE the secret shared with the viewer, to sign links to a run's view
The key named `admin` sees and cancels every run; any other key only its own.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from proto.keys import VIEWER_PORT
from services.common.config import BusConfig


def _env_int(name: str, default: int) -> int:
    raw = os.environ.get(name)
    if raw is None or not raw.strip():
        return default
    try:
        return int(raw)
    except ValueError:
        raise ValueError(f"{name}: {raw!r} is not an integer") from None


@dataclass(frozen=True)
class GatewaySettings:
    bus: BusConfig = field(default_factory=BusConfig.from_env)
    host: str = "127.0.0.1"
    port: int = 8000
    # SQLite file of run records and events; ":memory:" keeps nothing across restarts.
    database: str = field(
        default_factory=lambda: os.environ.get("RHTAMP_DB", str(Path(".cache") / "gateway.sqlite3"))
    )
    # Raw `name:key` pairs; parsed and checked by services.gateway.auth.
    api_keys: str = field(default_factory=lambda: os.environ.get("RHTAMP_API_KEYS", ""))
    api_keys_file: str | None = field(
        default_factory=lambda: os.environ.get("RHTAMP_API_KEYS_FILE") or None
    )
    sse_poll_s: float = 0.2
    # A request body larger than this is refused with 413 before it is parsed. A scene
    # at its object limit (proto.scene.MAX_OBJECTS) is ~100 KB of JSON.
    max_body_bytes: int = 1 << 20
    # Submissions beyond the executives' capacity wait as `queued`, this many at most;
    # past that, 429 with Retry-After.
    max_queued: int = field(default_factory=lambda: _env_int("RHTAMP_MAX_QUEUED", 64))
    retry_after_s: int = 10
    # The keeper's tick: dispatching queued runs, fetching events, finding lost runs.
    keeper_interval_s: float = 1.0
    # A run still not final this long after its time limit is failed by the gateway
    # (and cancelled on its executive): the limit plus world setup and a final reply.
    deadline_slack_s: float = 120.0
    # A queued run that found no executive with room for this long is failed.
    queue_timeout_s: float = 3600.0
    # Patience of one call to an executive from the keeper.
    call_timeout_s: float = 5.0
    # The viewer's address as the browser sees it: the console embeds its page.
    viewer_url: str = field(
        default_factory=lambda: os.environ.get(
            "RHTAMP_VIEWER_URL", f"http://localhost:{VIEWER_PORT}"
        )
    )
    # Without it the gateway signs with a secret of its own that no viewer holds: its
    # view links are then refused (a deployment without a viewer).
    view_secret_file: str | None = field(
        default_factory=lambda: os.environ.get("RHTAMP_VIEW_SECRET_FILE") or None
    )
    # World frames kept per run for its replay: an hour of robot time at the simulator's
    # 10 frames per second; later frames are not kept.
    max_frames_per_run: int = 36000
