"""`python -m services.viewer`: the 3D viewer (port 8080 by default)."""

import argparse
import os

from services.common.config import BusConfig
from services.common.runtime import setup_logging
from services.viewer.service import main
from services.viewer.settings import ViewerSettings

if __name__ == "__main__":
    ap = argparse.ArgumentParser(prog="python -m services.viewer", description=__doc__)
    BusConfig.add_arguments(ap)
    ap.add_argument("--host", default=os.environ.get("RHTAMP_HOST", "127.0.0.1"))
    ap.add_argument("--port", type=int, help="env RHTAMP_VIEWER_PORT, default 8080")
    args = ap.parse_args()
    setup_logging("viewer")
    defaults = ViewerSettings()
    main(
        ViewerSettings(
            bus=BusConfig.from_args(args),
            host=args.host,
            port=args.port or defaults.port,
        )
    )
