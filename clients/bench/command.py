"""`rhtamp bench`: run a benchmark grid on one local deployment; `rhtamp bench report`.

Exit codes: 0 the grid ran to the end (failing trials are results, not errors),
2 bad arguments, 3 the deployment broke and the bench stopped, 130 interrupted (143
by SIGTERM). The file keeps every finished trial; the same command again resumes.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from pathlib import Path

import httpx

from clients.bench.deployment import Layout, StackSubmitter
from clients.bench.grid import (
    DEFAULT_MODES,
    PAPER_TIME_LIMIT_S,
    Overrides,
    Trial,
    expand,
    expand_scenarios,
    instance_index,
    parse_instances,
)
from clients.bench.report import write_report
from clients.bench.rest import RestSubmitter
from clients.bench.runner import (
    BenchAborted,
    latest,
    load_records,
    pending,
    run_trials,
)
from clients.rest_client import RestError, api_key, checked_url
from clients.run_flags import add_condition_flags
from clients.supervisor import Interrupted, stop_on_signals
from proto.messages import GRASPS_FROM_ABOVE_CHOICES
from services.common.scenarios import ScenarioError

# Measured on 2 cores, the 15-cylinder static grid (docs/results/layouts.md).
DEFAULT_WORKERS = 2
DEFAULT_REPLICAS = 2


def _csv(text: str) -> list[str]:
    return [t.strip() for t in text.split(",") if t.strip()]


def _sizes(text: str) -> list[int]:
    try:
        return [int(t) for t in _csv(text)]
    except ValueError:
        raise argparse.ArgumentTypeError(f"sizes: {text!r} is not a list like 15,20") from None


def run_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="rhtamp bench",
        description="Run a grid (scenarios x robots x modes x trials) on one local "
        "deployment and write one JSON line per trial, then a Markdown report. "
        "`rhtamp bench report FILE` writes the report of an existing file.",
    )
    ap.add_argument(
        "scenarios",
        nargs="*",
        help="names, files or globs under scenarios/, e.g. 'clutter_table/*/problem_*'",
    )
    ap.add_argument("--sizes", type=_sizes, default=[], help="clutter sizes, e.g. 15,20")
    ap.add_argument("--instances", type=parse_instances, help="keep problem_K for K in e.g. 0-4")
    ap.add_argument("--robots", type=_csv, default=["panda"], help="e.g. panda,ur5")
    ap.add_argument(
        "--modes",
        type=_csv,
        default=list(DEFAULT_MODES),
        help="horizons and/or baseline (default 2,4,6,8,inf,baseline)",
    )
    ap.add_argument(
        "--trials", type=int, default=1, help="seeds per cell in changing scenes (default 1)"
    )
    ap.add_argument("--seed", type=int, default=0, help="seed of trial 0 (trial t: seed+t)")
    add_condition_flags(ap)
    ap.add_argument(
        "--grasps-from-above", choices=GRASPS_FROM_ABOVE_CHOICES,
        help="when grasps beyond the paper's are used (default: the request's, last_resort); "
        "best in an --out of its own",
    )
    ap.add_argument(
        "--time-limit",
        type=float,
        default=PAPER_TIME_LIMIT_S,
        help="per-trial bound in s (default 600, the paper's)",
    )
    ap.add_argument(
        "--workers", type=int, default=DEFAULT_WORKERS, help="trials at once (default 2)"
    )
    ap.add_argument(
        "--replicas",
        type=int,
        default=DEFAULT_REPLICAS,
        help="reasoner and motion-planner processes (default 2)",
    )
    ap.add_argument(
        "--out", type=Path, default=Path("bench.jsonl"), help="results file (appended, resumable)"
    )
    ap.add_argument(
        "--url", help="run on this deployment's gateway over REST instead of a local stack "
        "(--replicas and --log-dir are then the deployment's own)",
    )
    ap.add_argument("--key-file", type=Path, help="its API key (default: RHTAMP_API_KEY)")
    ap.add_argument("--report", type=Path, help="Markdown report (default: --out with .md)")
    ap.add_argument("--no-report", action="store_true", help="write only the JSONL")
    ap.add_argument("--no-charts", action="store_true", help="no PNG charts")
    ap.add_argument("--retry-failed", action="store_true", help="run failed trials again too")
    ap.add_argument("--dry-run", action="store_true", help="list the trials and stop")
    ap.add_argument("--log-dir", type=Path, help="service logs (default .cache/logs/<ns>)")
    return ap


def report_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="rhtamp bench report", description="Write the Markdown report of a results file."
    )
    ap.add_argument("file", type=Path, help="a JSONL results file")
    ap.add_argument("--out", type=Path, help="Markdown file (default: FILE with .md)")
    ap.add_argument("--no-charts", action="store_true", help="no PNG charts")
    return ap


def _report(argv: list[str]) -> int:
    args = report_parser().parse_args(argv)
    try:
        md = write_report(args.file, args.out, with_charts=not args.no_charts)
    except ValueError as exc:
        print(f"rhtamp bench report: {exc}", file=sys.stderr)
        return 2
    print(md)
    return 0


def _run(argv: list[str]) -> int:
    args = run_parser().parse_args(argv)
    try:
        names = expand_scenarios(args.scenarios, args.sizes)
        if args.instances is not None:
            names = [n for n in names if instance_index(n) in args.instances]
            if not names:
                raise ValueError("instances: no scenario left after the filter")
        overrides = Overrides(
            args.move_prob,
            args.grasp_fail_prob,
            args.perception_noise,
            args.grasps_from_above,
            args.realtime,
            args.speculate,
            args.dock_noise,
        )
        trials = expand(
            names,
            robots=args.robots,
            modes=args.modes,
            trials=args.trials,
            base_seed=args.seed,
            overrides=overrides,
            time_limit_s=args.time_limit,
        )
        layout = Layout(workers=args.workers, replicas=args.replicas)
        remote = None if args.url is None else (checked_url(args.url), api_key(args.key_file))
    except (ValueError, ScenarioError) as exc:
        print(f"rhtamp bench: {exc}", file=sys.stderr)
        return 2
    if args.dry_run:
        for t in trials:
            print(f"{t.scenario} {t.robot} {t.mode} seed {t.seed} ({t.benchmark})")
        print(f"{len(trials)} trials", file=sys.stderr)
        return 0
    command = "rhtamp bench " + " ".join(shlex.quote(a) for a in argv)
    code = run_grid(trials, args.out, layout, command, args.retry_failed, args.log_dir, remote)
    return _final_report(args, code)


def run_grid(
    trials: list[Trial],
    out: Path,
    layout: Layout,
    command: str,
    retry_failed: bool = False,
    log_dir: Path | None = None,
    remote: tuple[str, str] | None = None,
) -> int:
    """Run what `out` does not hold yet on one local deployment (or on the running one
    at `remote`, its URL and API key); the bench's exit code."""
    todo = pending(trials, latest(load_records(out)), retry_failed)
    if not todo:
        print(f"rhtamp bench: all {len(trials)} trials are in {out}", file=sys.stderr)
        return 0
    print(f"rhtamp bench: {command}", file=sys.stderr, flush=True)
    t0 = time.monotonic()
    try:
        # `kill` stops the bench as Ctrl-C does: the deployment is shut down, not orphaned.
        with stop_on_signals(), _deployment(layout, log_dir, remote) as submitter:
            where = (
                f"at {submitter.url}"
                if isinstance(submitter, RestSubmitter)
                else f"up in {time.monotonic() - t0:.1f} s (replicas "
                f"{submitter.stack.replicas}; logs in {submitter.stack.log_dir})"
            )
            print(f"rhtamp bench: deployment {where}", file=sys.stderr, flush=True)
            summary = run_trials(
                trials, out, submitter.submit, workers=layout.workers, retry_failed=retry_failed
            )
        print(
            f"rhtamp bench: ran {summary.ran} trial(s) ({summary.succeeded} succeeded, "
            f"{summary.skipped} skipped) in {summary.wall_s:.1f} s; "
            f"{time.monotonic() - t0:.1f} s with start-up and shut-down",
            file=sys.stderr,
        )
    except BenchAborted as exc:
        print(f"rhtamp bench: stopped: {exc}", file=sys.stderr)
        return 3
    except KeyboardInterrupt as exc:
        print(
            f"rhtamp bench: interrupted; finished trials are in {out} "
            "(the same command resumes)",
            file=sys.stderr,
        )
        return exc.exit_code if isinstance(exc, Interrupted) else 130  # 143 for SIGTERM
    except (TimeoutError, RuntimeError, RestError, httpx.HTTPError) as exc:
        print(f"rhtamp bench: deployment failed: {exc}", file=sys.stderr)
        return 3
    return 0


def _deployment(
    layout: Layout, log_dir: Path | None, remote: tuple[str, str] | None
) -> StackSubmitter | RestSubmitter:
    return StackSubmitter(layout, log_dir=log_dir) if remote is None else RestSubmitter(*remote)


def _final_report(args: argparse.Namespace, code: int) -> int:
    if not args.no_report and args.out.exists() and load_records(args.out):
        md = write_report(args.out, args.report, with_charts=not args.no_charts)
        print(f"rhtamp bench: report in {md}", file=sys.stderr)
    return code


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
    if args[:1] == ["report"]:
        return _report(args[1:])
    if args[:1] == ["ik"]:
        from clients.bench.ik import main as ik_main

        return ik_main(args[1:])
    if args[:1] == ["plan"]:
        from clients.bench.plan import main as plan_main

        return plan_main(args[1:])
    return _run(args)
