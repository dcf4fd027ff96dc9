"""`python -m services.router`: a Zenoh router (no zenohd image can be pulled here).

With a users file (RHTAMP_ZENOH_USERS_FILE, or RHTAMP_SECRETS=DIR/router) it requires
every session to log in and enforces the access control built from the key registry
(services/router/acl.py); give it a `tls/` listen endpoint with its certificate and key
so logins and traffic are encrypted. Without one it is the open router of local runs.
"""

from __future__ import annotations

import argparse
import logging
from dataclasses import replace

from services.common.config import BusConfig, open_session
from services.common.runtime import setup_logging, stop_signals
from services.router.acl import router_config


def main(config: BusConfig) -> None:
    if config.mode != "router" or not config.listen:
        raise ValueError(
            "listen: a router needs mode router and an endpoint, e.g. tls/0.0.0.0:7447"
        )
    log = logging.getLogger("rhtamp.router")
    if config.users_file is None:
        log.warning("no users file: any session may join and do anything (local mode)")
    elif not config.access_control:
        log.warning("access control off: any logged-in session may do anything")
    with stop_signals() as stop, open_session(config, router_config(config)):
        acl = "on" if config.users_file and config.access_control else "off"
        log.info(
            "router listening on %s (namespace %s, logins %s, access control %s)",
            config.listen,
            config.namespace,
            "required" if config.users_file else "not required",
            acl,
        )
        stop.wait()


if __name__ == "__main__":
    ap = argparse.ArgumentParser(prog="python -m services.router", description=__doc__)
    BusConfig.add_arguments(ap)
    args = ap.parse_args()
    setup_logging("router")
    cfg = BusConfig.from_args(args)
    default = "tls/0.0.0.0:7447" if cfg.tls_cert else "tcp/0.0.0.0:7447"
    main(replace(cfg, mode="router", listen=cfg.listen or [default]))
