"""`python -m services.common.healthcheck SERVICE`: exit 0 if this container's instance
of SERVICE answers a ping over the bus (liveliness alone would not prove it serves).

For `router`: exit 0 if a client session reaches the router on this host, on the port
and protocol it listens on, logged in with the router container's own credentials (a
secured router refuses anonymous sessions; its ACL grants this login nothing). For
`gateway`: exit 0 if its /healthz answers; for `viewer`, if its page is served. Every
check uses the container's own config (RHTAMP_SECRETS and friends), so it proves that
login works too.
"""

from __future__ import annotations

import json
import os
import sys
import time
import urllib.request
from dataclasses import replace

from proto.keys import SERVICES, VIEWER_PORT
from proto.messages import Ping, Pong
from services.common.bus import Client, ServiceError
from services.common.config import BusConfig, open_session
from services.common.runtime import default_instance


def router_probe(config: BusConfig, timeout_s: float = 3.0) -> BusConfig:
    """A client config that dials the router's own listen endpoint on loopback."""
    default = "tls/0.0.0.0:7447" if config.tls_cert else "tcp/0.0.0.0:7447"
    listen = config.listen[0] if config.listen else default
    proto, _, address = listen.partition("/")
    port = address.rsplit(":", 1)[-1]
    return replace(
        config,
        mode="client",
        connect=[f"{proto}/127.0.0.1:{port}"],
        listen=[],
        tls_cert=None,
        tls_key=None,
        users_file=None,
        connect_timeout_ms=int(timeout_s * 1000),
    )


def check(service: str, config: BusConfig, timeout_s: float = 3.0) -> str:
    """A one-line verdict; raises RuntimeError when unhealthy."""
    if service == "gateway":
        with urllib.request.urlopen("http://127.0.0.1:8000/healthz", timeout=timeout_s) as r:
            return f"gateway: {json.load(r)['status']}"
    if service == "viewer":
        port = os.environ.get("RHTAMP_VIEWER_PORT", str(VIEWER_PORT))
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=timeout_s) as r:
            return f"viewer: HTTP {r.status}"
    if service == "router":
        with open_session(router_probe(config, timeout_s)) as session:
            deadline = time.monotonic() + timeout_s
            while not list(session.info.routers_zid()):
                if time.monotonic() > deadline:
                    raise RuntimeError("router: no session reached it")
                time.sleep(0.1)
        return "router: reachable"
    if service not in SERVICES:
        raise RuntimeError(f"service: {service!r} is not one of {', '.join(SERVICES)}")
    instance = default_instance(service)
    bounded = replace(config, connect_timeout_ms=int(timeout_s * 1000))
    with open_session(bounded if config.mode == "client" else config) as session:
        try:
            pong = Client(session, config.namespace).call(
                service, "ping", Ping(), Pong, timeout_s=timeout_s, instance=instance
            )
        except ServiceError as exc:
            raise RuntimeError(f"{service}/{instance}: {exc.message}") from None
    return f"{pong.service}/{pong.instance}: ok (pid {pong.pid})"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m services.common.healthcheck SERVICE")
    try:
        print(check(sys.argv[1], BusConfig.from_env()))
    except (RuntimeError, OSError, ValueError) as exc:  # BusOpenError is a RuntimeError
        print(f"unhealthy: {exc}")
        sys.exit(1)
