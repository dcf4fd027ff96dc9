"""What every service process shares: arguments, logging, serving until SIGTERM."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import socket
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

import zenoh

from services.common.bus import Handler, serve
from services.common.config import BusConfig, BusOpenError, open_session


def default_instance(service: str) -> str:
    """RHTAMP_INSTANCE, else the host name: unique per container (a compose replica's
    host name is its container id), and what its health check asks for."""
    given = os.environ.get("RHTAMP_INSTANCE")
    if given:
        return given
    return socket.gethostname().split(".")[0].replace("/", "-") or service


def setup_logging(service: str) -> None:
    logging.basicConfig(
        level=os.environ.get("RHTAMP_LOG_LEVEL", "INFO"),
        format=f"%(asctime)s {service} %(levelname)s %(name)s: %(message)s",
    )


@contextmanager
def stop_signals() -> Iterator[threading.Event]:
    """An event set by SIGTERM or SIGINT, so a service shuts down cleanly under docker stop."""
    stop = threading.Event()
    previous = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    for s in previous:
        signal.signal(s, lambda *_: stop.set())
    try:
        yield stop
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def parser_for(
    service: str, description: str, workers: int = 2
) -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog=f"python -m services.{service}", description=description)
    BusConfig.add_arguments(ap)
    ap.add_argument("--instance", help="instance name (default: RHTAMP_INSTANCE or host-id)")
    ap.add_argument(
        "--workers", type=int, default=workers, help=f"requests served at once ({workers})"
    )
    return ap


def run_service(
    service: str,
    config: BusConfig,
    handlers: dict[str, Handler],
    instance: str | None = None,
    workers: int = 2,
    on_session: Callable[[zenoh.Session], None] | None = None,
) -> None:
    """Serve `handlers` under `service` until SIGTERM/SIGINT."""
    log = logging.getLogger(f"rhtamp.{service}")
    inst = instance or default_instance(service)
    try:
        opened = open_session(config)
    except (BusOpenError, ValueError) as exc:
        # One clear line and a prompt exit (compose restarts us), not a traceback.
        log.error("%s/%s cannot join the bus: %s", service, inst, exc)
        raise SystemExit(2) from None
    with stop_signals() as stop, opened as session:
        if on_session is not None:
            on_session(session)
        with serve(session, config.namespace, service, inst, handlers, workers):
            log.info("%s/%s serving on %s (%s)", service, inst, config.namespace, config.mode)
            stop.wait()
            log.info("%s/%s stopping", service, inst)


def service_cli(
    service: str, main: Callable[[BusConfig, str | None, int], None], workers: int = 2
) -> None:
    """Parse the standard service flags and run `main(config, instance, workers)`;
    `workers` is the service's default for `--workers`."""
    args = parser_for(service, f"run the rhtamp {service} service", workers).parse_args()
    setup_logging(service)
    main(BusConfig.from_args(args), args.instance, args.workers)
