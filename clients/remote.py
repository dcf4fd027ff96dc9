"""`rhtamp submit` and `rhtamp watch`: a run on a remote deployment, over its REST API.

    rhtamp submit clutter_table/15/problem_0 --url http://cell:8000 --watch
    rhtamp watch 3f2a9c1b7d4e --url http://cell:8000

The API key comes from RHTAMP_API_KEY, or --key-file (a file holding `key` or
`name:key`, such as the .cache/api-keys that `rhtamp serve` makes); never from the
command line, where other users of the machine could read it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import httpx
from pydantic import ValidationError

from clients.live_view import RunDisplay
from clients.rest_client import RestClient, RestError, api_key
from clients.run_flags import add_run_flags, run_request
from proto.runs import RunRecord
from services.common.scenarios import ScenarioError

# Exit codes: 0 the run succeeded (or was queued, without --watch), 1 it ended
# otherwise, 2 the command or the call was refused, 3 the gateway could not be reached.
UNREACHABLE = 3


def add_remote_commands(sub: Any) -> None:
    """The `submit` and `watch` subcommands, on the CLI's subparsers."""
    s = sub.add_parser("submit", help="submit a problem to a deployment's REST API")
    add_run_flags(s)
    _add_connection(s)
    s.add_argument("--watch", action="store_true", help="follow the run to its end")
    s.set_defaults(func=_cmd_submit)
    w = sub.add_parser("watch", help="follow a run of a deployment to its end")
    w.add_argument("run_id", help="the run's id, as `submit` printed it")
    _add_connection(w)
    w.set_defaults(func=_cmd_watch)


def _add_connection(p: argparse.ArgumentParser) -> None:
    p.add_argument("--url", required=True, help="the gateway, e.g. http://127.0.0.1:8000")
    p.add_argument("--key-file", type=Path, help="a file holding the API key (key or name:key)")
    p.add_argument("--json", action="store_true", help="print the final record as JSON")


def _cmd_submit(args: argparse.Namespace) -> int:
    try:
        request = run_request(args)
        with RestClient(args.url, api_key(args.key_file)) as api:
            record = api.submit(request)
            if not args.watch:
                _print_record(record, args.json, f"submitted {record.id} ({record.status})")
                return 0
            if not args.json:
                print(f"submitted {record.id}", flush=True)
            return _follow(api, record.id, args.json)
    except (ValidationError, ScenarioError, ValueError) as exc:
        return _refused("submit", exc)
    except RestError as exc:
        return _refused("submit", exc)
    except httpx.HTTPError as exc:
        print(f"rhtamp submit: {args.url} not reachable: {exc}", file=sys.stderr)
        return UNREACHABLE


def _cmd_watch(args: argparse.Namespace) -> int:
    try:
        with RestClient(args.url, api_key(args.key_file)) as api:
            return _follow(api, args.run_id, args.json)
    except (ValueError, RestError) as exc:
        return _refused("watch", exc)
    except httpx.HTTPError as exc:
        print(f"rhtamp watch: {args.url} not reachable: {exc}", file=sys.stderr)
        return UNREACHABLE


def _follow(api: RestClient, run_id: str, as_json: bool) -> int:
    with RunDisplay(quiet=as_json) as display:
        for ev in api.events(run_id):
            display.show(ev)
    record = api.get(run_id)
    _print_record(record, as_json, f"{record.id}: {record.status}")
    return 0 if record.status == "succeeded" else 1


def _print_record(record: RunRecord, as_json: bool, headline: str) -> None:
    if as_json:
        print(json.dumps(record.model_dump(mode="json")))
        return
    print(headline)
    if record.result is not None:
        r, t = record.result, record.result.timing
        print(f"  {r.message}; {len(r.actions)} actions, {r.replans} replans")
        print(
            f"  planning {t.planning_s:.1f} s, robot {t.execution_s:.1f} s, "
            f"idle {t.robot_idle_s:.1f} s, wall {t.wall_s:.1f} s"
        )


def _refused(command: str, exc: Exception) -> int:
    print(f"rhtamp {command}: {exc}", file=sys.stderr)
    return 2
