"""The world frames of each run and the replays made of them, in the gateway's SQLite
file (tables of their own beside the run store's), so a replay can be made after the
run, and after a restart of the gateway.

A frame is kept only while its run is running here (the recorder checks), at most
`max_frames` per run, each compressed; a replay is built once and then served as stored.
"""

from __future__ import annotations

import logging
import sqlite3
import threading
import zlib
from collections.abc import Sequence
from pathlib import Path

from pydantic import ValidationError

from proto.messages import WorldFrame

log = logging.getLogger("rhtamp.gateway")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS frames (
  run_id TEXT NOT NULL, seq INTEGER NOT NULL, body BLOB NOT NULL,
  PRIMARY KEY (run_id, seq));
CREATE TABLE IF NOT EXISTS replays (run_id TEXT PRIMARY KEY, html BLOB NOT NULL);
"""


class FrameStore:
    def __init__(self, path: str, max_frames: int) -> None:
        if path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self.max_frames = max_frames
        self._db = sqlite3.connect(
            path, check_same_thread=False, isolation_level=None, timeout=30.0
        )
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.executescript(_SCHEMA)
        self._lock = threading.Lock()
        self._counts: dict[str, int] = {}

    def close(self) -> None:
        with self._lock:
            self._db.close()

    def _count_locked(self, run_id: str) -> int:
        if run_id not in self._counts:
            row = self._db.execute(
                "SELECT COUNT(*) FROM frames WHERE run_id = ?", (run_id,)
            ).fetchone()
            self._counts[run_id] = int(row[0])
        return self._counts[run_id]

    def add(self, frames: Sequence[WorldFrame]) -> int:
        """Store frames (a repeated seq is kept once); how many were new."""
        stored = 0
        with self._lock:
            self._db.execute("BEGIN")
            try:
                for f in frames:
                    if self._count_locked(f.run_id) >= self.max_frames:
                        continue
                    body = zlib.compress(f.model_dump_json().encode(), 6)
                    cur = self._db.execute(
                        "INSERT OR IGNORE INTO frames (run_id, seq, body) VALUES (?, ?, ?)",
                        (f.run_id, f.seq, body),
                    )
                    if cur.rowcount:
                        self._counts[f.run_id] += 1
                        stored += 1
                self._db.execute("COMMIT")
            except BaseException:
                self._db.execute("ROLLBACK")
                self._counts.clear()
                raise
        return stored

    def count(self, run_id: str) -> int:
        with self._lock:
            return self._count_locked(run_id)

    def frames(self, run_id: str) -> list[WorldFrame]:
        with self._lock:
            rows = self._db.execute(
                "SELECT body FROM frames WHERE run_id = ? ORDER BY seq", (run_id,)
            ).fetchall()
        out = []
        for (body,) in rows:
            try:
                out.append(WorldFrame.model_validate_json(zlib.decompress(body)))
            except (ValidationError, zlib.error):
                log.warning("run %s: a stored frame is unreadable", run_id)
        return out

    def replay(self, run_id: str) -> str | None:
        with self._lock:
            row = self._db.execute(
                "SELECT html FROM replays WHERE run_id = ?", (run_id,)
            ).fetchone()
        return zlib.decompress(row[0]).decode() if row else None

    def put_replay(self, run_id: str, html: str) -> None:
        with self._lock:
            self._db.execute(
                "INSERT OR REPLACE INTO replays (run_id, html) VALUES (?, ?)",
                (run_id, zlib.compress(html.encode(), 6)),
            )
