"""Run records and their events, in SQLite so they outlive the process.

The store is also the queue: a run `queued` here waits for an executive, oldest first,
and survives a restart of the gateway. Events are stored in `seq` order only: an event
is added when it is the next one of its run, so a stored history has no holes.
"""

from __future__ import annotations

import logging
import sqlite3
import threading
import time
from pathlib import Path

from pydantic import ValidationError

from proto.runs import RunEvent, RunRecord, RunRequest, RunResult, RunStatus

log = logging.getLogger("rhtamp.gateway")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
  id TEXT PRIMARY KEY, status TEXT NOT NULL, request TEXT NOT NULL,
  result TEXT, created_at REAL NOT NULL);
CREATE TABLE IF NOT EXISTS events (
  run_id TEXT NOT NULL, seq INTEGER NOT NULL, body TEXT NOT NULL,
  PRIMARY KEY (run_id, seq));
"""
# Columns added since the first schema; an older file gains them on open (no data lost).
_ADDED = {"owner": "TEXT", "executive": "TEXT", "started_at": "REAL"}
_COLUMNS = "id, status, request, result, created_at, owner, executive"

FINAL: frozenset[str] = frozenset({"succeeded", "failed", "cancelled"})


class RunStore:
    def __init__(self, path: str) -> None:
        if path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(path, check_same_thread=False, isolation_level=None)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.executescript(_SCHEMA)
        have = {row[1] for row in self._db.execute("PRAGMA table_info(runs)")}
        for name, kind in _ADDED.items():
            if name not in have:
                self._db.execute(f"ALTER TABLE runs ADD COLUMN {name} {kind}")
        self._db.execute("CREATE INDEX IF NOT EXISTS runs_status ON runs (status, created_at)")
        self._lock = threading.Lock()

    def close(self) -> None:
        with self._lock:
            self._db.close()

    # ------------------------------------------------------------ records

    def create(self, run_id: str, request: RunRequest, owner: str | None) -> RunRecord:
        rec = RunRecord(
            id=run_id, status="queued", request=request, created_at=time.time(), owner=owner
        )
        with self._lock:
            self._db.execute(
                "INSERT INTO runs (id, status, request, created_at, owner) VALUES (?, ?, ?, ?, ?)",
                (run_id, rec.status, request.model_dump_json(), rec.created_at, owner),
            )
        return rec

    def _record(self, row: tuple[object, ...]) -> RunRecord | None:
        try:
            return RunRecord(
                id=str(row[0]),
                status=row[1],  # validated by the model
                request=RunRequest.model_validate_json(str(row[2])),
                result=RunResult.model_validate_json(str(row[3])) if row[3] else None,
                created_at=float(str(row[4])),
                owner=None if row[5] is None else str(row[5]),
                executive=None if row[6] is None else str(row[6]),
            )
        except (ValidationError, ValueError, TypeError) as exc:
            # Kept in the file, left out of answers: one bad row must not break a list.
            log.warning("run %s: stored record unreadable (%s)", row[0], type(exc).__name__)
            return None

    def get(self, run_id: str) -> RunRecord | None:
        with self._lock:
            row = self._db.execute(
                f"SELECT {_COLUMNS} FROM runs WHERE id = ?", (run_id,)
            ).fetchone()
        rec = self._record(row) if row is not None else None
        if rec is not None and rec.status == "queued":
            rec.queue_position = self.queue_position(run_id)
        return rec

    def recent(self, limit: int = 100, owner: str | None = None) -> list[RunRecord]:
        """The newest runs, all of them, or only `owner`'s."""
        where, args = ("WHERE owner = ?", [owner]) if owner is not None else ("", [])
        # One lock for both reads: the list is one snapshot, so a run shown queued has
        # its place and no run is counted both before and after it started.
        with self._lock:
            rows = self._db.execute(
                f"SELECT {_COLUMNS} FROM runs {where} ORDER BY created_at DESC, rowid DESC "
                "LIMIT ?",
                (*args, limit),
            ).fetchall()
            positions = {run_id: i + 1 for i, run_id in enumerate(self._queued_locked())}
        out = []
        for row in rows:
            rec = self._record(row)
            if rec is not None:
                rec.queue_position = positions.get(rec.id)
                out.append(rec)
        return out

    def queued(self) -> list[str]:
        """Queued runs, the next to start first."""
        with self._lock:
            return self._queued_locked()

    def _queued_locked(self) -> list[str]:
        rows = self._db.execute(
            "SELECT id FROM runs WHERE status = 'queued' ORDER BY created_at, rowid"
        ).fetchall()
        return [str(r[0]) for r in rows]

    def queue_position(self, run_id: str) -> int | None:
        ids = self.queued()
        return ids.index(run_id) + 1 if run_id in ids else None

    def running(self) -> list[tuple[str, str | None, float | None]]:
        """(run id, executive, started_at) of every run that is running."""
        with self._lock:
            rows = self._db.execute(
                "SELECT id, executive, started_at FROM runs WHERE status = 'running'"
            ).fetchall()
        return [(str(r[0]), r[1], r[2]) for r in rows]

    def set_running(self, run_id: str, executive: str, started_at: float) -> bool:
        """A queued run accepted by `executive`; False if it was no longer queued."""
        with self._lock:
            cur = self._db.execute(
                "UPDATE runs SET status = 'running', executive = ?, started_at = ? "
                "WHERE id = ? AND status = 'queued'",
                (executive, started_at, run_id),
            )
        return cur.rowcount == 1

    def finish(self, run_id: str, result: RunResult) -> bool:
        """Make the run final with `result`; a final run is never changed again."""
        with self._lock:
            cur = self._db.execute(
                "UPDATE runs SET status = ?, result = ? WHERE id = ? AND status NOT IN "
                "('succeeded', 'failed', 'cancelled')",
                (result.status, result.model_dump_json(), run_id),
            )
        return cur.rowcount == 1

    def status(self, run_id: str) -> RunStatus | None:
        with self._lock:
            row = self._db.execute("SELECT status FROM runs WHERE id = ?", (run_id,)).fetchone()
        return row[0] if row else None

    def request_of(self, run_id: str) -> RunRequest | None:
        rec = self.get(run_id)
        return rec.request if rec else None

    # ------------------------------------------------------------ events

    def last_seq(self, run_id: str) -> int:
        with self._lock:
            row = self._db.execute(
                "SELECT MAX(seq) FROM events WHERE run_id = ?", (run_id,)
            ).fetchone()
        return int(row[0]) if row and row[0] is not None else 0

    def append_events(self, run_id: str, events: list[RunEvent]) -> int:
        """Store the events that continue the run's history without a gap; the count."""
        stored = 0
        with self._lock:
            row = self._db.execute(
                "SELECT MAX(seq) FROM events WHERE run_id = ?", (run_id,)
            ).fetchone()
            last = int(row[0]) if row and row[0] is not None else 0
            for ev in sorted(events, key=lambda e: e.seq):
                if ev.run_id != run_id or ev.seq != last + 1:
                    continue
                self._db.execute(
                    "INSERT INTO events (run_id, seq, body) VALUES (?, ?, ?)",
                    (run_id, ev.seq, ev.model_dump_json()),
                )
                last = ev.seq
                stored += 1
        return stored

    def events(self, run_id: str, after: int = 0) -> list[RunEvent]:
        with self._lock:
            rows = self._db.execute(
                "SELECT body FROM events WHERE run_id = ? AND seq > ? ORDER BY seq",
                (run_id, after),
            ).fetchall()
        out = []
        for r in rows:
            try:
                out.append(RunEvent.model_validate_json(r[0]))
            except ValidationError:
                log.warning("run %s: a stored event is unreadable", run_id)
        return out
