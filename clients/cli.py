"""The `rhtamp` command: solve one problem, or serve the whole system locally."""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import uuid
from pathlib import Path
from typing import TextIO

from pydantic import ValidationError

from clients.live_view import RunDisplay
from clients.local import LocalStack
from clients.remote import add_remote_commands
from clients.run_client import FINAL_EVENT_SLACK_S, RunClient
from clients.run_flags import add_run_flags, run_request
from clients.supervisor import Interrupted, stop_on_signals
from proto.keys import VIEWER_PORT
from proto.runs import RunEvent, RunRequest, RunResult, StartRun
from services.common.bus import Client, ServiceError
from services.common.bus_secrets import ensure_api_keys_file
from services.common.config import open_session
from services.common.scenarios import ScenarioError, scene_for


def solve(
    request: RunRequest,
    as_json: bool = False,
    log_dir: Path | None = None,
    out: TextIO = sys.stdout,
    events_file: Path | None = None,
    secure: bool = True,
) -> tuple[RunResult, dict[str, int]]:
    """Start every service locally, run one problem; its result and each service's pid."""
    scene = scene_for(request)
    run_id = uuid.uuid4().hex[:12]
    display = RunDisplay(out, quiet=as_json)

    def on_event(ev: RunEvent) -> None:
        if events_file is not None:
            with events_file.open("a") as f:
                f.write(ev.model_dump_json() + "\n")
        display.show(ev)

    say = display.say
    with (
        display,
        LocalStack(log_dir=log_dir, secure=secure) as stack,
        open_session(stack.bus) as session,
    ):
        runs = RunClient(session, stack.namespace)
        try:
            say(f"starting services (logs in {stack.log_dir}) ...")
            stack.wait_ready(runs.client)
            processes = {s: runs.client.ping(s).pid for s in stack.services}
            executive = runs.start(StartRun(run_id=run_id, request=request, scene=scene))
            result = runs.follow(
                run_id, executive, request.wall_limit_s() + FINAL_EVENT_SLACK_S, on_event
            )
        finally:
            runs.close()
    return result, processes


def _summary(result: RunResult) -> str:
    t = result.timing
    return "\n".join(
        [
            f"status: {result.status} ({result.message})",
            f"actions ({len(result.actions)}): {', '.join(result.actions)}",
            f"replans: {result.replans}  iterations: {result.iterations}  "
            f"perturbations: {result.perturbations}  grasp failures: {result.grasp_failures}  "
            f"mismatches: {result.mismatches}",
            f"time: task planning {t.task_planning_s:.2f} s, reasoning {t.reasoning_s:.2f} s, "
            f"motion planning {t.motion_planning_s:.2f} s, "
            f"execution {t.execution_s:.2f} s (robot), wall {t.wall_s:.2f} s",
        ]
    )


def _cmd_solve(args: argparse.Namespace) -> int:
    try:
        with stop_on_signals():
            req = run_request(args)
            result, processes = solve(
                req, as_json=args.json, events_file=args.events, secure=not args.plain_bus
            )
    except Interrupted as exc:
        print(f"rhtamp solve: stopped by {exc}", file=sys.stderr)
        return exc.exit_code
    except (ScenarioError, ValidationError, ServiceError, TimeoutError, RuntimeError) as exc:
        print(f"rhtamp solve: {exc}", file=sys.stderr)
        return 2
    if args.json:
        body = result.model_dump(mode="json")
        body["scenario"] = args.scenario
        body["horizon"] = args.horizon
        body["baseline"] = args.baseline
        body["service_pids"] = processes
        print(json.dumps(body))
    else:
        print(_summary(result))
    return 0 if result.status == "succeeded" else 1


def _cmd_serve(args: argparse.Namespace) -> int:
    """Serve until SIGINT/SIGTERM; a process of the stack that exits is restarted."""

    def say(text: str) -> None:
        print(f"rhtamp serve: {text}", flush=True)

    keys_file: str | None = None
    if not (os.environ.get("RHTAMP_API_KEYS") or os.environ.get("RHTAMP_API_KEYS_FILE")):
        # No keys given: one made here on first start (an `admin` key), kept after.
        keys_file = str(ensure_api_keys_file(args.api_keys_file))
    try:
        with (
            stop_on_signals(),
            LocalStack(
                gateway_port=args.port,
                database=args.database,
                namespace=args.namespace,
                restart=True,
                notify=say,
                secure=not args.plain_bus,
                api_keys_file=keys_file,
                viewer_port=args.viewer_port or None,
            ) as stack,
            open_session(stack.bus) as session,
        ):
            stack.wait_ready(Client(session, stack.namespace))
            keys = f"; API keys in {keys_file}" if keys_file else ""
            viewer = f", 3D viewer on port {args.viewer_port}" if args.viewer_port else ""
            print(
                f"rhtamp serving: http://127.0.0.1:{args.port}{viewer}  (logs in {stack.log_dir}"
                f"{keys}); Ctrl-C stops",
                flush=True,
            )
            stack.supervise(threading.Event())  # until a signal raises Interrupted
    except Interrupted as exc:
        say(f"stopped by {exc}")
        return exc.exit_code
    except (TimeoutError, RuntimeError) as exc:
        print(f"rhtamp serve: {exc}", file=sys.stderr)
        return 2
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["bench"]:
        # The bench has its own parser (`rhtamp bench --help`, `rhtamp bench report FILE`).
        from clients.bench import main as bench_main

        return bench_main(argv[1:])
    ap = argparse.ArgumentParser(prog="rhtamp", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("solve", help="solve one scenario with every service in its own process")
    add_run_flags(s)
    s.add_argument("--json", action="store_true", help="print one JSON object")
    s.add_argument("--events", type=Path, help="append every progress event to this JSONL file")
    s.add_argument(
        "--plain-bus", action="store_true",
        help="plain loopback TCP with no logins (default: TLS, logins, access control)",
    )
    s.set_defaults(func=_cmd_solve)
    v = sub.add_parser("serve", help="run every service and the REST gateway locally")
    v.add_argument("--port", type=int, default=8000)
    v.add_argument("--database", default=str(Path(".cache") / "gateway.sqlite3"))
    v.add_argument("--namespace", default="rhtamp")
    v.add_argument(
        "--viewer-port", type=int, default=VIEWER_PORT,
        help="the 3D viewer's port, which the console embeds (0: no viewer)",
    )
    v.add_argument(
        "--api-keys-file",
        default=str(Path(".cache") / "api-keys"),
        help="the gateway's name:key lines, made with an admin key if missing (unless "
        "RHTAMP_API_KEYS or RHTAMP_API_KEYS_FILE is set)",
    )
    v.add_argument(
        "--plain-bus", action="store_true",
        help="plain loopback TCP with no logins (default: TLS, logins, access control)",
    )
    v.set_defaults(func=_cmd_serve)
    add_remote_commands(sub)
    sub.add_parser(
        "bench", help="run a benchmark grid and report it like the paper (rhtamp bench --help)"
    )
    args = ap.parse_args(argv)
    code: int = args.func(args)
    return code


if __name__ == "__main__":
    sys.exit(main())
