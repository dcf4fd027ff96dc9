"""API keys: `Authorization: Bearer KEY`; a run belongs to the key that submitted it.

Keys are kept only as SHA-256 digests and compared in constant time, so neither the
process's memory dump nor response timing gives a key away.
"""

from __future__ import annotations

import hashlib
import hmac
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from services.gateway.errors import ApiError

ADMIN = "admin"
_NAME_RE = re.compile(r"^[A-Za-z0-9_.\-]{1,64}$")
MIN_KEY_LENGTH = 16


@dataclass(frozen=True)
class Principal:
    name: str

    @property
    def admin(self) -> bool:
        return self.name == ADMIN

    def may_see(self, owner: str | None) -> bool:
        return self.admin or owner == self.name


def _digest(key: str) -> bytes:
    return hashlib.sha256(key.encode()).digest()


class ApiKeys:
    def __init__(self, pairs: dict[str, str]) -> None:
        if not pairs:
            raise ValueError(
                "api keys: none configured; set RHTAMP_API_KEYS (name:key,...) or "
                "RHTAMP_API_KEYS_FILE"
            )
        self._by_digest = {_digest(key): name for name, key in pairs.items()}

    @classmethod
    def parse(cls, text: str, source: str = "RHTAMP_API_KEYS") -> ApiKeys:
        """`name:key` entries separated by commas or new lines (# starts a comment)."""
        pairs: dict[str, str] = {}
        entries = [e.split("#", 1)[0].strip() for e in re.split(r"[,\n]", text)]
        for n, entry in enumerate(e for e in entries if e):
            name, sep, key = entry.partition(":")
            name, key = name.strip(), key.strip()
            if not sep or not _NAME_RE.match(name):
                raise ValueError(f"{source}: entry {n + 1} is not name:key")
            if len(key) < MIN_KEY_LENGTH:
                raise ValueError(f"{source}: key of {name!r} is shorter than {MIN_KEY_LENGTH}")
            if name in pairs:
                raise ValueError(f"{source}: {name!r} is given twice")
            pairs[name] = key
        return cls(pairs)

    @classmethod
    def load(cls, inline: str, file: str | None) -> ApiKeys:
        text = inline
        source = "RHTAMP_API_KEYS"
        if file:
            text = "\n".join([inline, Path(file).read_text()])
            source = f"RHTAMP_API_KEYS and {file}" if inline.strip() else file
        return cls.parse(text, source)

    def who(self, key: str) -> str | None:
        d = _digest(key)
        found = None
        for known, name in self._by_digest.items():
            if hmac.compare_digest(known, d):
                found = name
        return found


# Declared for OpenAPI (the schema shows the bearer scheme); checked below, so a
# missing key gets this API's error body rather than FastAPI's own.
_bearer = HTTPBearer(auto_error=False, description="an API key of this gateway")


def principal(
    request: Request,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> Principal:
    """The caller, from its bearer key; 401 without a valid one."""
    keys: ApiKeys = request.app.state.api_keys
    if credentials is None or not credentials.credentials.strip():
        raise ApiError(401, ["header", "authorization"], "an API key is needed", "unauthorized")
    name = keys.who(credentials.credentials.strip())
    if name is None:
        raise ApiError(401, ["header", "authorization"], "unknown API key", "unauthorized")
    return Principal(name)
