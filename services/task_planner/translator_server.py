"""The warm translator's server (translator.py starts it as a script; never imported).

It imports Fast Downward's translator once, then for each request (a JSON line on
stdin) forks a child that runs the translator's `__main__` on the request's arguments
in the request's directory, and answers with two JSON lines: the child's pid as soon
as it runs, its exit code when it ends. The child starts from the state the imports
left, which no translation has touched, so each translation runs as in a new process.
"""

import json
import os
import resource
import runpy
import sys
import traceback

import fast_downward.translate.main  # noqa: F401 - imported once, for every child


def _child(request: dict[str, object]) -> None:
    code = 1
    try:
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


def main() -> None:
    out = sys.stdout
    for line in sys.stdin:
        request = json.loads(line)
        pid = os.fork()
        if pid == 0:
            _child(request)
        out.write(json.dumps({"pid": pid}) + "\n")
        out.flush()
        _, status = os.waitpid(pid, 0)
        out.write(json.dumps({"exit": os.waitstatus_to_exitcode(status)}) + "\n")
        out.flush()


if __name__ == "__main__":
    main()
