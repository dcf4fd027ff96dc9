"""The warm translator's server (translator.py starts it as a script; never imported).

It imports Fast Downward's translator once, then for each request (a JSON line on
stdin) forks a child that runs the translator's `__main__` on the request's arguments
in the request's directory, and answers with two JSON lines: the child's pid as soon
as it runs, its exit code when it ends. The child starts from the state the imports
left, which no translation has touched, so each translation runs as in a new process.

Neither the server nor a translation outlives the task planner, however it ends: the
server takes the end of its input (the planner's pipe, closed by the kernel when the
planner dies, even by SIGKILL) as the order to kill the translation in progress and
exit, and watches for it while a translation runs; each translation child has
PR_SET_PDEATHSIG set to SIGKILL, so it dies with the server. The server itself does not
use PDEATHSIG: that fires when the planner's *thread* that started it exits, and the
server outlives the call that started it.
"""

import ctypes
import json
import os
import resource
import runpy
import select
import signal
import sys
import traceback

import fast_downward.translate.main  # noqa: F401 - imported once, for every child

PR_SET_PDEATHSIG = 1
_LIBC = ctypes.CDLL(None, use_errno=True)


def _die_with(parent: int) -> None:
    """SIGKILL when `parent` (this process's parent, single-threaded) exits."""
    if _LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_PDEATHSIG)")
    if os.getppid() != parent:  # it died before the prctl
        os._exit(1)


def _child(request: dict[str, object], parent: int) -> None:
    code = 1
    try:
        _die_with(parent)
        os.chdir(str(request["cwd"]))
        null = os.open(os.devnull, os.O_RDONLY)
        log = os.open(str(request["log"]), os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(null, 0)
        os.dup2(log, 1)
        os.dup2(log, 2)
        memory = int(str(request["memory_bytes"]))
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        sys.argv = ["translate", *(str(a) for a in list(request["args"]))]  # type: ignore[call-overload]
        runpy.run_module("fast_downward.translate", run_name="__main__", alter_sys=True)
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:
        traceback.print_exc()
        code = 1
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)


class _Input:
    """Request lines from stdin, read unbuffered so that `select` sees what is pending."""

    def __init__(self) -> None:
        self.fd = sys.stdin.fileno()
        self.buffer = b""
        self.closed = False

    def fill(self) -> None:
        chunk = os.read(self.fd, 65536)
        self.closed = not chunk
        self.buffer += chunk

    def line(self) -> bytes | None:
        """The next line, or None at the end of the input."""
        while b"\n" not in self.buffer:
            if self.closed:
                return None
            self.fill()
        line, self.buffer = self.buffer.split(b"\n", 1)
        return line


def _wait(pid: int, requests: _Input) -> int | None:
    """The exit status of translation `pid`; None if the input ended first (the
    planner is gone), the translation then killed."""
    try:
        pidfd = os.pidfd_open(pid)
    except OSError:  # a kernel before 5.3: look every 10 ms instead
        pidfd = -1
    try:
        while True:
            watched = [requests.fd] if pidfd < 0 else [pidfd, requests.fd]
            ready, _, _ = select.select(watched, [], [], None if pidfd >= 0 else 0.01)
            if requests.fd in ready:
                # The planner writes nothing while it waits for an answer: a readable
                # input is its end (or a request, kept for later).
                requests.fill()
                if requests.closed:
                    os.kill(pid, signal.SIGKILL)
                    os.waitpid(pid, 0)
                    return None
            if pidfd >= 0 and pidfd not in ready:
                continue
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return status
    finally:
        if pidfd >= 0:
            os.close(pidfd)


def main() -> None:
    out = sys.stdout
    requests = _Input()
    me = os.getpid()
    while (line := requests.line()) is not None:
        request = json.loads(line)
        pid = os.fork()
        if pid == 0:
            _child(request, me)
        out.write(json.dumps({"pid": pid}) + "\n")
        out.flush()
        status = _wait(pid, requests)
        if status is None:
            return
        out.write(json.dumps({"exit": os.waitstatus_to_exitcode(status)}) + "\n")
        out.flush()


if __name__ == "__main__":
    main()
