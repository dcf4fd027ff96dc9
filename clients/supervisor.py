"""The lifetime of the processes a local deployment starts: none outlives its parent.

Three guarantees, each for a way the parent can go:

* The parent is SIGKILLed (or crashes): every child is started through a two-line
  wrapper (`pdeathsig_argv`) that sets `PR_SET_PDEATHSIG` to SIGKILL and then execs the
  real command, so the kernel kills the child when its parent goes. SIGKILL, not
  SIGTERM: the parent that would escalate a hanging shutdown is gone, so only a signal
  that cannot hang is safe. The wrapper (not a `preexec_fn`) is used because
  `preexec_fn` may deadlock in a threaded parent, and zenoh makes every client
  threaded. The wrapper checks its parent is still the one that started it after the
  prctl, which closes the race of a parent dying between fork and prctl.
* The parent is stopped by a signal (`timeout`, a CI runner, systemd, Ctrl-C):
  `stop_on_signals` turns SIGTERM and SIGINT into `Interrupted`, so the `with` blocks
  that own a deployment unwind and stop it (`Supervisor.stop`: SIGTERM, a bounded
  wait, then SIGKILL).
* A child dies while the parent lives: with `restart=True` (`rhtamp serve`) it is
  started again after a backoff (1 s, doubling to 30 s, reset once a process has stayed
  up for a minute), like compose's `restart: unless-stopped`.

PDEATHSIG fires when the *thread* that forked the child exits, not the process. So a
`Supervisor` must start (and restart) its processes from a thread that lives as long
as they should: the main thread, in every command here. `poll()` does the restarts in
the caller's thread for that reason; there is deliberately no background thread.
"""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType

# Run by `python -I -S -c`: no site, no user paths; argv is parent pid, signal, command.
# prctl(PR_SET_PDEATHSIG = 1, sig); the setting survives the exec that follows.
_PDEATHSIG_EXEC = (
    "import ctypes,os,sys\n"
    "libc=ctypes.CDLL(None,use_errno=True)\n"
    "if libc.prctl(1,int(sys.argv[2]),0,0,0)!=0:\n"
    " sys.exit('rhtamp: prctl(PR_SET_PDEATHSIG) failed, errno %d'%ctypes.get_errno())\n"
    "if os.getppid()!=int(sys.argv[1]):os._exit(1)\n"
    "os.execv(sys.argv[3],sys.argv[3:])\n"
)

BACKOFF_FIRST_S = 1.0
BACKOFF_MAX_S = 30.0
STABLE_AFTER_S = 60.0  # a process up this long starts its backoff from the beginning again


def pdeathsig_argv(argv: list[str], sig: int = signal.SIGKILL) -> list[str]:
    """`argv` run so that it gets `sig` when the calling thread of this process exits.

    `argv[0]` must be an absolute path (it is exec'd without a PATH search)."""
    return [sys.executable, "-I", "-S", "-c", _PDEATHSIG_EXEC, str(os.getpid()), str(int(sig)),
            *argv]


def describe_exit(code: int) -> str:
    if code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exited with code {code}"


# ---------------------------------------------------------------- signals


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived: unwind, stopping what was started, and exit 128+signal."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        return 128 + self.signum  # 130 for SIGINT, 143 for SIGTERM


class _Signals:
    """The state of `stop_on_signals` (signal handlers only ever run in the main thread)."""

    active = False
    raised = False  # Interrupted was raised: later signals are ignored
    held = 0  # inside `signals_held`: a signal is kept for the end of the block
    pending: int | None = None


def _on_signal(signum: int, _frame: FrameType | None) -> None:
    if _Signals.raised:
        return
    if _Signals.held:
        _Signals.pending = _Signals.pending or signum
        return
    _Signals.raised = True
    raise Interrupted(signum)


@contextlib.contextmanager
def stop_on_signals() -> Iterator[None]:
    """SIGTERM and SIGINT raise `Interrupted` in the main thread, once.

    Later signals are ignored while the block unwinds: the shutdown they would cut
    short is bounded anyway (`Supervisor.stop` escalates to SIGKILL), and cutting it
    short is what would leave processes behind until PDEATHSIG. Outside the main
    thread this does nothing (only the main thread may set handlers)."""
    if threading.current_thread() is not threading.main_thread() or _Signals.active:
        yield
        return
    sigs = (signal.SIGINT, signal.SIGTERM)
    previous = {s: signal.signal(s, _on_signal) for s in sigs}
    _Signals.active, _Signals.raised, _Signals.pending = True, False, None
    try:
        yield
    finally:
        _Signals.active = False
        for s, h in previous.items():
            signal.signal(s, h)


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Within `stop_on_signals`, a signal during the block is raised at its end instead
    of in the middle (a stop sequence is not cut short); elsewhere a no-op."""
    _Signals.held += 1
    try:
        yield
    finally:
        _Signals.held -= 1
        if not _Signals.held:
            signum, _Signals.pending = _Signals.pending, None
            if signum is not None and _Signals.active and not _Signals.raised:
                _Signals.raised = True
                raise Interrupted(signum)


# ---------------------------------------------------------------- supervision


@dataclass
class _Child:
    name: str
    argv: list[str]
    env: dict[str, str]
    log: Path
    proc: subprocess.Popen[bytes] | None = None
    started_at: float = 0.0
    restarts: int = 0
    quick_failures: int = 0  # exits in a row, each before STABLE_AFTER_S
    restart_at: float | None = None  # monotonic time of a restart that is due
    reported: bool = False  # its last exit has been logged
    stopped: bool = field(default=False)  # stopped on purpose: never restarted


class Supervisor:
    """Named processes, each with its log file; stopped in a given order, restarted
    (with `restart=True`) when they exit on their own.

    Start and `poll()` from the main thread (see the module's note on PDEATHSIG)."""

    def __init__(
        self,
        restart: bool = False,
        notify: Callable[[str], None] | None = None,
        backoff_first_s: float = BACKOFF_FIRST_S,
        backoff_max_s: float = BACKOFF_MAX_S,
        stable_after_s: float = STABLE_AFTER_S,
    ) -> None:
        self.restart = restart
        self._notify = notify or (lambda _msg: None)
        self._first, self._max, self._stable = backoff_first_s, backoff_max_s, stable_after_s
        self._children: dict[str, _Child] = {}
        self._stopping = False
        self._thread: int | None = None  # the thread every child is started from

    # ------------------------------------------------------------ queries

    def names(self) -> list[str]:
        return list(self._children)

    def pid(self, name: str) -> int | None:
        child = self._children.get(name)
        return None if child is None or child.proc is None else child.proc.pid

    def exited(self) -> list[str]:
        """Processes not running now (a restart may be due), by name."""
        return sorted(
            n for n, c in self._children.items()
            if not c.stopped and (c.proc is None or c.proc.poll() is not None)
        )

    # ------------------------------------------------------------ starting

    def start(self, name: str, argv: list[str], env: dict[str, str], log: Path) -> None:
        """Start `argv` as `name`, its output appended to `log`."""
        if name in self._children and not self._children[name].stopped:
            raise ValueError(f"{name}: already started")
        child = _Child(name, argv, env, log)
        self._children[name] = child
        self._spawn(child)

    def _spawn(self, child: _Child) -> None:
        me = threading.get_ident()
        if self._thread is not None and self._thread != me:
            # Its PDEATHSIG would fire when this thread ends, not when the process does.
            raise RuntimeError(f"{child.name}: start children from one long-lived thread")
        self._thread = me
        child.log.parent.mkdir(parents=True, exist_ok=True)
        # Held: a signal in the middle of Popen would leave a child nobody tracks.
        with signals_held(), open(child.log, "ab") as log:
            child.proc = subprocess.Popen(
                pdeathsig_argv(child.argv),
                stdout=log,
                stderr=subprocess.STDOUT,
                env=child.env,
                # Its own session: a Ctrl-C in the terminal reaches only the parent,
                # which stops the processes in order (services first, router last).
                start_new_session=True,
            )
            child.started_at = time.monotonic()
            child.restart_at = None
            child.reported = False

    def _log(self, child: _Child, text: str) -> None:
        stamp = time.strftime("%Y-%m-%d %H:%M:%S")
        with contextlib.suppress(OSError), open(child.log, "a") as f:
            f.write(f"--- {stamp} rhtamp supervisor: {text} ---\n")
        self._notify(f"{child.name}: {text}")

    # ------------------------------------------------------------ restarting

    def poll(self) -> None:
        """Notice exits and, with `restart`, start again what is due. Cheap; call often."""
        now = time.monotonic()
        for child in self._children.values():
            if self._stopping or child.stopped or child.proc is None:
                continue
            code = child.proc.poll()
            if code is None:
                continue
            if not child.reported:
                child.reported = True
                up = now - child.started_at
                child.quick_failures = 0 if up >= self._stable else child.quick_failures + 1
                what = f"pid {child.proc.pid} {describe_exit(code)} after {up:.1f} s"
                if not self.restart:
                    self._log(child, what)
                    continue
                delay = min(self._max, self._first * 2 ** max(0, child.quick_failures - 1))
                child.restart_at = now + delay
                self._log(child, f"{what}; restarting in {delay:.0f} s")
            if self.restart and child.restart_at is not None and now >= child.restart_at:
                child.restarts += 1
                self._spawn(child)
                assert child.proc is not None
                self._log(child, f"restarted as pid {child.proc.pid} (restart {child.restarts})")

    def run(self, stop: threading.Event, period_s: float = 0.2) -> None:
        """`poll()` until `stop` is set (or an exception such as `Interrupted`)."""
        while not stop.wait(period_s):
            self.poll()

    # ------------------------------------------------------------ stopping

    def stop(self, names: list[str], timeout_s: float = 10.0, kill_wait_s: float = 5.0) -> None:
        """Stop `names` together: SIGTERM, up to `timeout_s` for them to end, then SIGKILL."""
        procs = []
        for name in names:
            child = self._children.get(name)
            if child is None or child.stopped:
                continue
            child.stopped = True
            if child.proc is not None and child.proc.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    child.proc.send_signal(signal.SIGTERM)
                procs.append(child.proc)
        deadline = time.monotonic() + timeout_s
        for proc in procs:
            try:
                proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    proc.kill()
        for proc in procs:
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(timeout=kill_wait_s)

    def stop_all(self, last: tuple[str, ...] = (), timeout_s: float = 10.0) -> None:
        """Stop every process, those in `last` after all the others (in that order)."""
        self._stopping = True
        first = [n for n in self._children if n not in last]
        with signals_held():
            self.stop(first, timeout_s)
            for name in last:
                self.stop([name], timeout_s)
