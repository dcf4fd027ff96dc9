"""Fast Downward's translator kept warm: one server process per planner process.

Why: a call of the Fast Downward driver starts three processes, two of them Python
(the driver, then the translator), and the translator's interpreter start and imports
cost more than its work (docs/decisions/0006-fast-downward-without-driver.md). The
server (translator_server.py) has imported the translator once and
forks a child per task, so each translation still runs in a process of its own, from
the state the imports left, with the fixed hash seed that keeps its output the same.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import os
import select
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

SERVER = Path(__file__).with_name("translator_server.py")
# How long (s) a server may take to start a task before it is taken for broken.
SERVER_PATIENCE_S = 30.0


class TranslatorError(RuntimeError):
    """The server could not be started or stopped answering."""


class WarmTranslator:
    """A translator server, started on first use; calls are taken one at a time."""

    def __init__(self) -> None:
        self._proc: subprocess.Popen[bytes] | None = None
        self._buffer = b""
        self._lock = threading.Lock()

    def translate(
        self, cwd: Path, args: list[str], log: Path, memory_bytes: int, timeout_s: float
    ) -> int | None:
        """Runs the translator on `args` in `cwd` (its output in `log`); its exit code,
        or None when it was killed for running past `timeout_s`."""
        request = {"cwd": str(cwd), "args": args, "log": str(log), "memory_bytes": memory_bytes}
        with self._lock:
            for attempt in (1, 2):
                try:
                    return self._call(request, time.monotonic() + timeout_s)
                except TranslatorError:
                    # A server that died (killed from outside, out of memory) is started
                    # afresh once; a second failure is reported.
                    self._stop()
                    if attempt == 2:
                        raise
        raise AssertionError("unreachable")

    def close(self) -> None:
        with self._lock:
            self._stop()

    # ---------------------------------------------------------------- private

    def _server(self) -> subprocess.Popen[bytes]:
        if self._proc is not None and self._proc.poll() is not None:
            self._stop()  # it ended: its pipes are closed before a new one starts
        if self._proc is None:
            self._buffer = b""
            try:
                self._proc = subprocess.Popen(
                    # -P: the script's own directory (this package) is not put on the path.
                    [sys.executable, "-P", "-u", str(SERVER)],
                    stdin=subprocess.PIPE,
                    stdout=subprocess.PIPE,
                    stderr=subprocess.DEVNULL,
                    env={**os.environ, "PYTHONHASHSEED": "0"},
                    start_new_session=True,
                )
            except OSError as exc:
                raise TranslatorError(f"cannot start the translator server: {exc}") from exc
        return self._proc

    def _call(self, request: dict[str, Any], deadline: float) -> int | None:
        proc = self._server()
        assert proc.stdin is not None
        try:
            proc.stdin.write((json.dumps(request) + "\n").encode())
            proc.stdin.flush()
        except OSError as exc:
            raise TranslatorError(f"the translator server is gone: {exc}") from exc
        try:
            # Not bound by the task's deadline: the answer comes as soon as the server
            # has forked (once it has started: its imports take ~0.2 s).
            pid = int(self._read(proc, time.monotonic() + SERVER_PATIENCE_S)["pid"])
        except TimeoutError as exc:
            raise TranslatorError("the translator server did not start the task") from exc
        try:
            answer = self._read(proc, deadline)
        except TimeoutError:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
            self._read(proc, None)  # the server reports the killed child's end
            return None
        return int(answer["exit"])

    def _read(self, proc: subprocess.Popen[bytes], deadline: float | None) -> dict[str, Any]:
        """The server's next JSON line; TimeoutError past `deadline`."""
        assert proc.stdout is not None
        fd = proc.stdout.fileno()
        while b"\n" not in self._buffer:
            wait = None if deadline is None else max(0.0, deadline - time.monotonic())
            ready, _, _ = select.select([fd], [], [], wait)
            if not ready:
                raise TimeoutError
            chunk = os.read(fd, 65536)
            if not chunk:
                raise TranslatorError("the translator server closed its output")
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        try:
            answer = json.loads(line)
        except json.JSONDecodeError as exc:
            raise TranslatorError(f"the translator server said {line!r}") from exc
        if not isinstance(answer, dict):
            raise TranslatorError(f"the translator server said {line!r}")
        return answer

    def _stop(self) -> None:
        proc, self._proc = self._proc, None
        if proc is None:
            return
        with contextlib.suppress(OSError):  # a dead server's pipe may be broken
            if proc.stdin is not None:
                proc.stdin.close()  # the server ends at the end of its input
        try:
            proc.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()


_TRANSLATOR = WarmTranslator()
atexit.register(_TRANSLATOR.close)


def warm_translator() -> WarmTranslator:
    """The process's translator server (one per process; started on first use)."""
    return _TRANSLATOR
