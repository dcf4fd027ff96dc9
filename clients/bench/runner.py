"""Running trials: one local deployment, trials submitted to its executive over the bus.

`run_trials` is the scheduler (resumption, parallel workers, the JSONL file, progress);
`StackSubmitter` is the real way to run one trial: `StartRun` to the executive, then
the run's `run_finished` event. Keeping them apart lets the scheduler be tested
without a deployment.
"""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from pydantic import BaseModel, ConfigDict, ValidationError

from clients.bench.grid import Trial, trial_key
from clients.bench.progress import Progress
from proto.runs import RunResult


class TrialRecord(BaseModel):
    """One line of a results file."""

    model_config = ConfigDict(extra="ignore")

    benchmark: str
    scenario: str
    family: str
    size: int
    static: bool
    robot: str
    mode: str
    trial: int
    seed: int
    move_prob: float | None = None
    grasp_fail_prob: float | None = None
    perception_noise: float | None = None
    dock_noise: float | None = None  # a mobile base's docking error (Overrides)
    grasps_from_above: str | None = None  # the override, if any (Overrides)
    realtime: bool = False  # execution paced at the robot's speed (Overrides)
    speculate: bool = False  # the next window worked out while the robot moves (Overrides)
    time_limit_s: float
    status: str
    message: str = ""
    actions: int = 0
    action_list: list[str] = []
    replans: int = 0
    iterations: int = 0
    perturbations: int = 0
    grasp_failures: int = 0
    mismatches: int = 0  # observations that differed from the prediction
    used_grasps_from_above: bool = False  # RunResult.grasps_from_above
    task_planning_s: float = 0.0
    reasoning_s: float = 0.0
    motion_planning_s: float = 0.0
    execution_s: float = 0.0
    planning_s: float = 0.0
    total_s: float = 0.0  # planning + execution: the paper's "total time"
    wall_s: float = 0.0  # the run's wall time inside the executive
    robot_idle_s: float = 0.0  # the robot waiting between actions (Timing.robot_idle_s)
    discarded_s: float = 0.0  # planning done ahead and thrown away (Timing.discarded_s)
    ahead_taken: int = 0  # look-aheads used (RunResult.ahead_taken)
    ahead_dropped: int = 0
    bench_s: float = 0.0  # submit to final event, as the bench saw it
    unavailable_events: int = 0  # the run waited for a missing service this many times
    run_id: str = ""
    started_at: float = 0.0  # unix time
    finished_at: float = 0.0
    code_version: str = ""  # the commit the trial ran (see code_version())
    deployment: str = ""  # the gateway a remote trial ran on (rhtamp bench --url)

    @property
    def key(self) -> str:
        return trial_key(
            self.scenario,
            self.robot,
            self.mode,
            self.seed,
            self.move_prob,
            self.grasp_fail_prob,
            self.perception_noise,
            self.grasps_from_above,
            self.realtime,
            self.speculate,
            self.dock_noise,
        )

    @property
    def succeeded(self) -> bool:
        return self.status == "succeeded"


def record_for(
    trial: Trial,
    result: RunResult,
    started_at: float,
    finished_at: float,
    bench_s: float,
    unavailable_events: int = 0,
    code_version: str = "",
) -> TrialRecord:
    t = result.timing
    planning = t.task_planning_s + t.reasoning_s + t.motion_planning_s
    return TrialRecord(
        benchmark=trial.benchmark,
        scenario=trial.scenario,
        family=trial.family,
        size=trial.size,
        static=trial.static,
        robot=trial.robot,
        mode=trial.mode,
        trial=trial.trial,
        seed=trial.seed,
        move_prob=trial.overrides.move_prob,
        grasp_fail_prob=trial.overrides.grasp_fail_prob,
        perception_noise=trial.overrides.perception_noise,
        dock_noise=trial.overrides.dock_noise,
        grasps_from_above=trial.overrides.grasps_from_above,
        realtime=trial.overrides.realtime,
        speculate=trial.overrides.speculate,
        time_limit_s=trial.time_limit_s,
        status=result.status,
        message=result.message,
        actions=len(result.actions),
        action_list=list(result.actions),
        replans=result.replans,
        iterations=result.iterations,
        perturbations=result.perturbations,
        grasp_failures=result.grasp_failures,
        mismatches=result.mismatches,
        used_grasps_from_above=result.grasps_from_above,
        task_planning_s=t.task_planning_s,
        reasoning_s=t.reasoning_s,
        motion_planning_s=t.motion_planning_s,
        execution_s=t.execution_s,
        planning_s=planning,
        total_s=planning + t.execution_s,
        wall_s=t.wall_s,
        robot_idle_s=t.robot_idle_s,
        discarded_s=t.discarded_s,
        ahead_taken=result.ahead_taken,
        ahead_dropped=result.ahead_dropped,
        bench_s=bench_s,
        unavailable_events=unavailable_events,
        run_id=result.run_id,
        started_at=started_at,
        finished_at=finished_at,
        code_version=code_version,
    )


# What decides a trial: a commit that changes none of these (docs, results, tests)
# runs the same code, so its trials belong to the same set.
CODE_PATHS = ("proto", "services", "clients", "scenarios", "pyproject.toml")


def code_version(where: Path | None = None) -> str:
    """The commit the code the bench runs last changed in (`<sha>-dirty` with
    uncommitted changes to it), so each results line says what produced it and a set
    run across docs-only commits still names one commit; "" outside a git checkout."""
    where = where or Path(__file__).resolve().parent
    try:
        top = subprocess.run(
            ["git", "rev-parse", "--show-toplevel"],
            cwd=where, capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()
        sha = subprocess.run(
            ["git", "log", "-1", "--format=%H", "--", *CODE_PATHS],
            cwd=top, capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()[:12]
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", *CODE_PATHS],
            cwd=top, capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""
    return f"{sha}-dirty" if dirty else sha


# ---------------------------------------------------------------- the results file


def load_records(path: Path, warn: TextIO | None = None) -> list[TrialRecord]:
    """Every readable record of a JSONL file, in file order (a torn last line is skipped)."""
    if not path.exists():
        return []
    out: list[TrialRecord] = []
    bad = 0
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        try:
            out.append(TrialRecord.model_validate_json(line))
        except ValidationError:
            bad += 1
    if bad and warn is not None:
        print(f"rhtamp bench: {path}: skipped {bad} unreadable line(s)", file=warn)
    return out


def latest(records: Iterable[TrialRecord]) -> dict[str, TrialRecord]:
    """The last record of each trial: a re-run supersedes what came before."""
    out: dict[str, TrialRecord] = {}
    for r in records:
        out[r.key] = r
    return out


class JsonlWriter:
    """Appends one record per line, flushed at once, safe across worker threads."""

    def __init__(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        # A run killed mid-write leaves a torn line; start ours on a fresh one.
        if path.exists() and path.stat().st_size > 0:
            with path.open("rb") as f:
                f.seek(-1, 2)
                torn = f.read(1) != b"\n"
            if torn:
                with path.open("a") as f:
                    f.write("\n")
        self._path = path
        self._lock = threading.Lock()

    def write(self, record: TrialRecord) -> None:
        line = record.model_dump_json() + "\n"
        with self._lock, self._path.open("a") as f:
            f.write(line)
            f.flush()


# ---------------------------------------------------------------- scheduling


Submit = Callable[[Trial], TrialRecord]


class BenchAborted(RuntimeError):
    """The deployment broke (a service process exited); later trials would mean nothing."""


@dataclass(frozen=True)
class Summary:
    total: int  # trials in the grid
    skipped: int  # already in the file
    ran: int
    succeeded: int  # of those run now
    wall_s: float


def label_of(trial: Trial) -> str:
    return f"{trial.scenario} {trial.robot} {trial.mode} seed {trial.seed}"


def pending(
    trials: Iterable[Trial], done: dict[str, TrialRecord], retry_failed: bool = False
) -> list[Trial]:
    """The trials still to run: not in `done`, or (with retry_failed) there but failed."""
    out = []
    for t in trials:
        r = done.get(t.key)
        if r is None or (retry_failed and not r.succeeded):
            out.append(t)
    return out


def run_trials(
    trials: list[Trial],
    out: Path,
    submit: Submit,
    workers: int = 1,
    stream: TextIO = sys.stderr,
    retry_failed: bool = False,
    heartbeat_s: float = 60.0,
) -> Summary:
    """Run what `out` does not hold yet, `workers` at a time, appending each result."""
    if workers < 1:
        raise ValueError(f"workers: {workers} must be >= 1")
    todo = pending(trials, latest(load_records(out, warn=stream)), retry_failed)
    skipped = len(trials) - len(todo)
    print(
        f"rhtamp bench: {len(trials)} trials, {skipped} already in {out}, {len(todo)} to run"
        f" with {workers} worker(s)",
        file=stream,
        flush=True,
    )
    writer = JsonlWriter(out)
    progress = Progress(len(todo), stream, heartbeat_s)
    t0 = time.monotonic()
    succeeded = 0

    def one(trial: Trial) -> TrialRecord:
        progress.started(label_of(trial))
        return submit(trial)

    queue = iter(todo)
    running: dict[Future[TrialRecord], Trial] = {}
    pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="bench")
    try:
        # Submitted one by one as slots free up, so an abort leaves nothing queued.
        for trial in queue:
            running[pool.submit(one, trial)] = trial
            if len(running) >= workers:
                break
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                trial = running.pop(fut)
                record = fut.result()  # BenchAborted propagates
                writer.write(record)
                succeeded += record.succeeded
                progress.finished(label_of(trial), record)
                nxt = next(queue, None)
                if nxt is not None:
                    running[pool.submit(one, nxt)] = nxt
    finally:
        # Not waiting: on an abort or Ctrl-C the trials in flight end when their
        # submitter closes, and the caller should not sit through them.
        pool.shutdown(wait=False, cancel_futures=True)
        progress.close()
    return Summary(len(trials), skipped, len(todo), succeeded, time.monotonic() - t0)
