"""The `rhtamp` command: solve one problem, or serve the whole system locally."""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import uuid
from pathlib import Path

from pydantic import ValidationError

from clients.local import LocalStack
from clients.run_client import FINAL_EVENT_SLACK_S, RunClient
from clients.supervisor import Interrupted, stop_on_signals
from proto.messages import (
    GRASPS_FROM_ABOVE_CHOICES,
    Horizon,
    RunEvent,
    RunRequest,
    RunResult,
    StartRun,
)
from proto.scene import Scene
from services.common.bus import Client, ServiceError
from services.common.bus_secrets import ensure_api_keys_file
from services.common.config import open_session
from services.common.scenarios import ScenarioError, load_scene, scene_for


def parse_horizon(text: str) -> Horizon:
    if text.lower() in ("inf", "infinity", "all"):
        return "inf"
    try:
        h = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"horizon: {text!r} is not an integer or 'inf'") from None
    if h < 1:
        raise argparse.ArgumentTypeError("horizon: must be >= 1 or 'inf'")
    return h


def _progress_line(ev: RunEvent) -> str | None:
    d = ev.data
    if ev.kind == "horizon_check":
        window = " ".join(d.get("window", []))
        verdict = ev.message.split(": ", 1)[-1]
        return f"[{ev.iteration:3d}] horizon @{d.get('start', 0) + 1}: {window}  -> {verdict}"
    if ev.kind == "motion_plan" and d.get("failure"):
        return f"[{ev.iteration:3d}] motion plan failed: {d['failure'].get('message', '')}"
    if ev.kind in (
        "execution",
        "replan",
        "mismatch",
        "perturbation",
        "service_unavailable",
        "task_plan",
        "run_started",
        "run_finished",
    ):
        return f"[{ev.iteration:3d}] {ev.kind}: {ev.message}"
    return None


def solve(
    request: RunRequest,
    as_json: bool = False,
    log_dir: Path | None = None,
    out: object = sys.stdout,
    events_file: Path | None = None,
    secure: bool = True,
) -> tuple[RunResult, dict[str, int]]:
    """Start every service locally, run one problem; its result and each service's pid."""
    scene = scene_for(request)
    run_id = uuid.uuid4().hex[:12]
    say = (lambda _s: None) if as_json else (lambda s: print(s, file=out, flush=True))  # type: ignore[call-overload]

    def on_event(ev: RunEvent) -> None:
        if events_file is not None:
            with events_file.open("a") as f:
                f.write(ev.model_dump_json() + "\n")
        line = _progress_line(ev)
        if line:
            say(line)

    with (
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


def _scenario_or_scene(scenario: str) -> tuple[str | None, Scene | None]:
    """A scenario file is sent inline (as `scene`), anything else as a name: requests
    take names only, so that a service never opens a file a caller chose."""
    path = Path(scenario)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        return None, load_scene(scenario)
    return scenario, None


def _cmd_solve(args: argparse.Namespace) -> int:
    try:
        with stop_on_signals():
            name, scene = _scenario_or_scene(args.scenario)
            req = RunRequest(
                scenario=name,
                scene=scene,
                robot=args.robot,
                horizon=args.horizon,
                baseline=args.baseline,
                seed=args.seed,
                time_limit_s=args.time_limit,
                move_prob=args.move_prob,
                grasp_fail_prob=args.grasp_fail_prob,
                perception_noise=args.perception_noise,
                grasps_from_above=args.grasps_from_above,
                realtime=args.realtime,
                speculate=args.speculate,
            )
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
            ) as stack,
            open_session(stack.bus) as session,
        ):
            stack.wait_ready(Client(session, stack.namespace))
            keys = f"; API keys in {keys_file}" if keys_file else ""
            print(
                f"rhtamp serving: http://127.0.0.1:{args.port}  (logs in {stack.log_dir}"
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
    s.add_argument("scenario", help="a scenario file or name, e.g. clutter_table/15/problem_0")
    s.add_argument("--robot", choices=["panda", "ur5", "husky_ur5"])
    s.add_argument("--horizon", type=parse_horizon, default=4, help="1..N or inf (default 4)")
    s.add_argument("--baseline", action="store_true", help="plan everything first, then execute")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--time-limit", type=float, default=600.0, help="seconds (default 600)")
    s.add_argument("--move-prob", type=float, help="chance an object moves after each action")
    s.add_argument("--grasp-fail-prob", type=float, help="chance a grasp fails")
    s.add_argument("--perception-noise", type=float, help="std dev of perceived positions, m")
    s.add_argument(
        "--grasps-from-above", choices=GRASPS_FROM_ABOVE_CHOICES, default="last_resort",
        help="beyond the paper: steep grasps of a cylinder's top when every side grasp is "
        "blocked; as a last resort (default: when the run would fail otherwise), always or never",
    )
    s.add_argument(
        "--realtime", action="store_true",
        help="execute at the robot's own speed, so wall time is what a real cell would see",
    )
    s.add_argument(
        "--speculate", action="store_true",
        help="check the next window and plan its motion while the robot moves",
    )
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
    sub.add_parser(
        "bench", help="run a benchmark grid and report it like the paper (rhtamp bench --help)"
    )
    args = ap.parse_args(argv)
    code: int = args.func(args)
    return code


if __name__ == "__main__":
    sys.exit(main())
