"""Links to one run's live 3D view: the gateway signs `run id + expiry` with a secret it
shares with the viewer, for a caller allowed to see that run; the viewer shows a run
only to a browser holding a valid link. Nothing else is trusted: the run id a browser
asks for is the one inside the signature (docs/decisions/0034-viewer-console-replays.md).
"""

from __future__ import annotations

import base64
import hashlib
import hmac
import os
import re
import secrets
from pathlib import Path

from proto.messages import RUN_ID_PATTERN

VIEW_SECRET_FILE = "view-secret"
# Long enough to watch a long run; a link that leaks stops working after this.
VIEW_TOKEN_TTL_S = 12 * 3600
_RUN_ID = re.compile(RUN_ID_PATTERN)
_MIN_SECRET_BYTES = 32


class ViewTokenError(ValueError):
    pass


def load_secret(path: str | Path) -> bytes:
    raw = Path(path).read_bytes().strip()
    if len(raw) < _MIN_SECRET_BYTES:
        raise ValueError(f"view secret: {path} holds under {_MIN_SECRET_BYTES} bytes")
    return raw


def ensure_secret_file(path: Path, value: bytes | None = None) -> bytes:
    """The secret in `path`: kept if there is one and no `value` is given, else written
    (with `value`, or a fresh one when the file is missing)."""
    if path.exists() and (value is None or path.read_bytes().strip() == value):
        return load_secret(path)
    secret = value or secrets.token_urlsafe(48).encode()
    path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    tmp = path.with_name(f".{path.name}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)  # never readable by others
    with os.fdopen(fd, "wb") as f:
        f.write(secret + b"\n")
    os.replace(tmp, path)
    return secret


def _signature(secret: bytes, body: str) -> str:
    mac = hmac.new(secret, body.encode(), hashlib.sha256).digest()
    return base64.urlsafe_b64encode(mac).rstrip(b"=").decode()


def issue(secret: bytes, run_id: str, now: float, ttl_s: float = VIEW_TOKEN_TTL_S) -> str:
    if not _RUN_ID.match(run_id):
        raise ViewTokenError("run_id: not a run id")
    body = f"{run_id}.{int(now + ttl_s)}"
    return f"{body}.{_signature(secret, body)}"


def verify(secret: bytes, token: str, now: float) -> str:
    """The run id a token grants; ViewTokenError if it is forged, malformed or old."""
    parts = token.split(".")
    if len(token) > 200 or len(parts) != 3:
        raise ViewTokenError("token: malformed")
    run_id, expires, signature = parts
    if not _RUN_ID.match(run_id) or not expires.isdigit():
        raise ViewTokenError("token: malformed")
    if not hmac.compare_digest(signature, _signature(secret, f"{run_id}.{expires}")):
        raise ViewTokenError("token: not signed by this deployment")
    if int(expires) < now:
        raise ViewTokenError("token: expired")
    return run_id
