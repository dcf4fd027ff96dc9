"""Running Fast Downward (the translator and search bundled in the `up-fast-downward`
wheel) on PDDL text.

Each call gets its own temporary directory, so concurrent calls never share the
translator's `output.sas` or the `sas_plan` file. The search runs in its own process
group, killed on timeout, as is a translation that runs past it.

Neither outlives the planner process: the search is started by util-linux's `setpriv
--pdeathsig KILL` (an exec, ~1 ms, where a `preexec_fn` could deadlock this threaded
process), so the kernel kills it when the planner thread that started it exits, which
that thread does not do before the search ends (it waits for it) unless the whole
process dies. The translator server ends with the planner on its own
(translator_server.py).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.util
import os
import re
import resource
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from services.task_planner.translator import TranslatorError, warm_translator

# The FF configuration of Fast Downward: greedy best-first on the FF heuristic with
# FF's helpful actions as preferred operators.
SEARCH = "lazy_greedy([ff()], preferred=[ff()])"

# A guard for a shared machine; these problems need a few tens of MB.
MEMORY_BYTES = 4 * 1024**3

# Exit codes, from the bundled driver/returncodes.py (Fast Downward 24.x and later):
# 10 translate unsolvable, 11 search unsolvable (proved), 12 search gave up without
# proof (incomplete search), 13 unsolvable within the cost bound. All mean "no plan".
UNSOLVABLE_CODES = frozenset({10, 11, 12, 13})
# 0 success; 1-3 a plan was found before running out of memory and/or time.
PLAN_FOUND_CODES = frozenset({0, 1, 2, 3})
# 21/23/24: a component hit its own time limit (not set here, but mapped if it happens).
TIMEOUT_CODES = frozenset({21, 23, 24})

Status = Literal["solved", "unsolvable", "timeout"]

_STEP = re.compile(r"\(\s*([^\s()]+)((?:\s+[^\s()]+)*)\s*\)\Z")


class DownwardError(RuntimeError):
    """Fast Downward failed without an answer (bad input, crash, out of memory)."""


@dataclass(frozen=True)
class PlanStep:
    """One plan step as Fast Downward prints it: lowercase PDDL names."""

    name: str
    args: tuple[str, ...]


@dataclass(frozen=True)
class DownwardResult:
    status: Status
    plan: list[PlanStep]
    elapsed_s: float  # wall time of the driver: translator plus search
    exit_code: int | None  # None when the call was killed on timeout
    stdout: str
    stderr: str


@functools.cache
def driver_path() -> Path:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise DownwardError("the up-fast-downward package is not installed")
    for location in spec.submodule_search_locations:
        path = Path(location) / "downward" / "fast-downward.py"
        if path.is_file():
            return path
    raise DownwardError("up-fast-downward has no downward/fast-downward.py driver")


def parse_plan(text: str) -> list[PlanStep]:
    """The steps of a `sas_plan` file: one `(name arg ...)` a line, `;` comments."""
    steps: list[PlanStep] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith(";"):
            continue
        m = _STEP.match(line)
        if m is None:
            raise DownwardError(f"sas_plan line {lineno}: cannot parse {raw!r}")
        steps.append(PlanStep(m.group(1).lower(), tuple(a.lower() for a in m.group(2).split())))
    return steps


def _kill_group(proc: subprocess.Popen[str]) -> None:
    with contextlib.suppress(ProcessLookupError):  # the group may have exited already
        os.killpg(proc.pid, signal.SIGKILL)


def _tail(text: str, lines: int = 15) -> str:
    return "\n".join(text.strip().splitlines()[-lines:])


@functools.cache
def _die_with_parent() -> list[str]:
    """The prefix that gives a command PR_SET_PDEATHSIG=SIGKILL ([] without setpriv:
    then only a write to the planner's closed pipe stops an orphaned search)."""
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "KILL", "--"] if setpriv else []


def search_path() -> Path:
    """The search binary the driver would run (its release build)."""
    path = driver_path().parent / "builds" / "release" / "bin" / "downward"
    if not path.is_file():
        raise DownwardError(f"up-fast-downward has no search binary at {path}")
    return path


def run(domain: str, problem: str, timeout_s: float, search: str = SEARCH) -> DownwardResult:
    """Solve one PDDL problem with `search` (the FF configuration unless a domain names
    its own) within `timeout_s` wall seconds.

    The two components are run as the driver runs them (the translator, then the
    search binary on its output, each within `MEMORY_BYTES`), without the driver: the
    translator by the process's warm server (translator.py), the search directly.
    """
    if not timeout_s > 0:
        raise ValueError(f"timeout_s: must be > 0, got {timeout_s}")
    with tempfile.TemporaryDirectory(prefix="rhtamp-fd-") as tmp:
        work = Path(tmp)
        domain_file, problem_file = work / "domain.pddl", work / "problem.pddl"
        plan_file, sas_file, log = work / "sas_plan", work / "output.sas", work / "translate.log"
        domain_file.write_text(domain)
        problem_file.write_text(problem)
        start = time.perf_counter()
        try:
            code = warm_translator().translate(
                work,
                [str(domain_file), str(problem_file), "--sas-file", str(sas_file)],
                log,
                MEMORY_BYTES,
                timeout_s,
            )
        except TranslatorError as exc:
            raise DownwardError(f"Fast Downward's translator: {exc}") from exc
        translated = log.read_text(errors="replace") if log.is_file() else ""
        if code is None:
            return DownwardResult("timeout", [], time.perf_counter() - start, None, translated, "")
        if code != 0:
            if code in TIMEOUT_CODES:
                return DownwardResult("timeout", [], time.perf_counter() - start, code,
                                      translated, "")
            raise DownwardError(
                f"Fast Downward's translator exited with code {code}:\n{_tail(translated)}"
            )
        return _search(work, sas_file, plan_file, start, timeout_s, translated, search)


def _search(
    work: Path, sas_file: Path, plan_file: Path, start: float, timeout_s: float,
    translated: str, search: str,
) -> DownwardResult:
    remaining = max(0.05, timeout_s - (time.perf_counter() - start))
    cmd = [*_die_with_parent(), str(search_path()), "--search", search,
           "--internal-plan-file", str(plan_file)]
    with open(sas_file, "rb") as task:
        proc = subprocess.Popen(
            cmd,
            cwd=work,
            stdin=task,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
        )
        # Set from outside: a preexec_fn is not safe in this threaded process. The
        # search reads its task before it allocates much.
        with contextlib.suppress(ProcessLookupError, OSError):
            resource.prlimit(proc.pid, resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
        try:
            stdout, stderr = proc.communicate(timeout=remaining)
        except subprocess.TimeoutExpired:
            _kill_group(proc)
            stdout, stderr = proc.communicate()
            return DownwardResult("timeout", [], time.perf_counter() - start, None,
                                  translated + stdout, stderr)
        except BaseException:
            _kill_group(proc)
            proc.wait()
            raise
    elapsed = time.perf_counter() - start
    code = proc.returncode
    stdout = translated + stdout
    if code in PLAN_FOUND_CODES and plan_file.is_file():
        plan = parse_plan(plan_file.read_text())
        return DownwardResult("solved", plan, elapsed, code, stdout, stderr)
    if code in UNSOLVABLE_CODES:
        return DownwardResult("unsolvable", [], elapsed, code, stdout, stderr)
    if code in TIMEOUT_CODES:
        return DownwardResult("timeout", [], elapsed, code, stdout, stderr)
    raise DownwardError(
        f"Fast Downward exited with code {code}:\n{_tail(stdout)}\n{_tail(stderr)}".rstrip()
    )
