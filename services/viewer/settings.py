"""The viewer's settings, in one place (environment, then flags).

Environment:
  RHTAMP_VIEWER_PORT       the port browsers reach (default 8080)
  RHTAMP_VIEW_SECRET_FILE  the secret shared with the gateway that checks view links
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from proto.keys import VIEWER_PORT
from services.common.config import BusConfig
from services.viewer.watch import DEFAULT_VIEWER, ViewerOptions


@dataclass(frozen=True)
class ViewerSettings:
    bus: BusConfig = field(default_factory=BusConfig.from_env)
    host: str = "127.0.0.1"
    port: int = field(
        default_factory=lambda: int(os.environ.get("RHTAMP_VIEWER_PORT", str(VIEWER_PORT)))
    )
    view_secret_file: str | None = field(
        default_factory=lambda: os.environ.get("RHTAMP_VIEW_SECRET_FILE") or None
    )
    options: ViewerOptions = DEFAULT_VIEWER
