"""`rhtamp bench plan MANIFEST`: the result sets of `docs/results/`, one command each.

A manifest names sets; a set is a list of grids (the options of `rhtamp bench`) run
into one results file, `<manifest folder>/<set>.jsonl`, with its report beside it.
Every record of a set must come from one commit (the one the code last changed in,
`runner.code_version`): a set begun on other code stops with both commits named,
so a table never mixes code (docs/decisions/0023-results-on-one-commit.md).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from clients.bench.command import DEFAULT_REPLICAS, DEFAULT_WORKERS, run_grid
from clients.bench.deployment import Layout
from clients.bench.grid import PAPER_TIME_LIMIT_S, Overrides, Trial, expand, expand_scenarios
from clients.bench.report import write_report
from clients.bench.runner import code_version, load_records
from services.common.scenarios import ScenarioError


class Grid(BaseModel):
    """One `rhtamp bench` grid: the same options, by the same names."""

    model_config = ConfigDict(extra="forbid", strict=True)

    scenarios: list[str] = Field(min_length=1)
    robots: list[str] = Field(min_length=1)
    modes: list[int | Literal["inf", "baseline"]] = Field(min_length=1)
    trials: int = Field(default=1, ge=1)
    seed: int = 0
    move_prob: float | None = None
    grasp_fail_prob: float | None = None
    perception_noise: float | None = None
    dock_noise: float | None = None
    grasps_from_above: Literal["never", "last_resort", "always"] | None = None
    realtime: bool = False
    speculate: bool = False
    time_limit: float = PAPER_TIME_LIMIT_S


class ResultSet(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    title: str
    grids: list[Grid] = Field(min_length=1)
    workers: int = Field(default=DEFAULT_WORKERS, ge=1)
    replicas: int = Field(default=DEFAULT_REPLICAS, ge=1)


class Manifest(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    sets: dict[str, ResultSet] = Field(min_length=1)


def load_manifest(path: Path) -> Manifest:
    try:
        return Manifest.model_validate(yaml.safe_load(path.read_text()))
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: {exc}") from None
    except ValidationError as exc:
        where = "; ".join(
            f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in exc.errors()
        )
        raise ValueError(f"{path}: {where}") from None


def set_trials(result_set: ResultSet) -> list[Trial]:
    """Every trial of the set's grids, in grid order; a trial in two grids runs once."""
    out: dict[str, Trial] = {}
    for g in result_set.grids:
        overrides = Overrides(
            g.move_prob, g.grasp_fail_prob, g.perception_noise, g.grasps_from_above,
            g.realtime, g.speculate, g.dock_noise,
        )
        for t in expand(
            expand_scenarios(g.scenarios),
            robots=g.robots,
            modes=[str(m) for m in g.modes],
            trials=g.trials,
            base_seed=g.seed,
            overrides=overrides,
            time_limit_s=g.time_limit,
        ):
            out.setdefault(t.key, t)
    return list(out.values())


def foreign_commits(results: Path, version: str) -> list[str]:
    """The commits other than `version` that records of `results` name."""
    return sorted({r.code_version for r in load_records(results)} - {version})


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="rhtamp bench plan",
        description="Run result sets of a manifest, each into <set>.jsonl beside the "
        "manifest with its report; resumable; every record of a set from one commit.",
    )
    ap.add_argument("manifest", type=Path, help="e.g. docs/results/plan.yaml")
    ap.add_argument("--set", dest="sets", action="append", help="only this set (repeatable)")
    ap.add_argument("--dry-run", action="store_true", help="count the trials and stop")
    ap.add_argument("--no-charts", action="store_true", help="no PNG charts")
    ap.add_argument("--log-dir", type=Path, help="service logs (default .cache/logs/<ns>)")
    ap.add_argument("--workers", type=int, help="trials at once, instead of the set's")
    return ap


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    try:
        manifest = load_manifest(args.manifest)
        names = args.sets or list(manifest.sets)
        unknown = [n for n in names if n not in manifest.sets]
        if unknown:
            raise ValueError(f"set: {unknown} not in {sorted(manifest.sets)}")
        planned = {n: set_trials(manifest.sets[n]) for n in names}
    except (ValueError, ScenarioError) as exc:
        print(f"rhtamp bench plan: {exc}", file=sys.stderr)
        return 2
    version = code_version()
    folder = args.manifest.parent
    for name, trials in planned.items():
        print(f"{name}: {len(trials)} trials -> {folder / name}.jsonl", file=sys.stderr)
    if args.dry_run:
        return 0
    if not version or version.endswith("-dirty"):
        print(
            f"rhtamp bench plan: the code is {version or 'not a git checkout'}; a result "
            "set names the commit it ran, so commit first",
            file=sys.stderr,
        )
        return 2
    for name, trials in planned.items():
        out = folder / f"{name}.jsonl"
        others = foreign_commits(out, version)
        if others:
            print(
                f"rhtamp bench plan: {out} holds records of {', '.join(others)}, and the "
                f"code is {version}: finish the set on that commit (a git worktree of "
                "it), or delete the file to run the set anew (git keeps the old one)",
                file=sys.stderr,
            )
            return 2
        s = manifest.sets[name]
        command = f"rhtamp bench plan {args.manifest} --set {name}"
        layout = Layout(workers=args.workers or s.workers, replicas=s.replicas)
        code = run_grid(trials, out, layout, command, log_dir=args.log_dir)
        if out.exists() and load_records(out):
            write_report(out, with_charts=not args.no_charts)
        if code:
            return code
    return 0
