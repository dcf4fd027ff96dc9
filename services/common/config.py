"""Bus settings: one place that turns environment and flags into a Zenoh config.

Environment variables (flags override the first four):
  RHTAMP_ZENOH_MODE      peer | client | router           (default: peer)
  RHTAMP_ZENOH_CONNECT   comma-separated endpoints, e.g. tls/router:7447 or tcp/router:7447
  RHTAMP_ZENOH_LISTEN    comma-separated endpoints, e.g. tls/0.0.0.0:7447
  RHTAMP_NAMESPACE       key prefix that keeps deployments and tests apart (default: rhtamp)
  RHTAMP_ZENOH_CONNECT_TIMEOUT_MS
                         how long a client tries to reach its router before `open` fails
                         (default 15000; -1 retries forever). Bounded on purpose: a refused
                         password looks like an unreachable router, and must not hang.
Security (see docs/decisions/0001-bus-security.md):
  RHTAMP_SECRETS         a folder made by `python -m services.common.bus_secrets`
                         (DIR/<principal>): fills the CA, user and password file below from
                         it, and for the router's folder its certificate, key and users file.
                         The variables below, when set, win over it.
  RHTAMP_ZENOH_CA        client: the root CA file that signed the router's certificate
  RHTAMP_ZENOH_USER      client: the user name to log in with
  RHTAMP_ZENOH_PASSWORD_FILE
                         client: a file holding the password (the password itself never
                         travels in the environment)
  RHTAMP_ZENOH_CERT      router: its TLS certificate (PEM)
  RHTAMP_ZENOH_KEY       router: its TLS private key (PEM)
  RHTAMP_ZENOH_USERS_FILE
                         router: `user:password` lines; with it, logins are required and the
                         router enforces the access control built from proto.keys
  RHTAMP_ZENOH_ACCESS_CONTROL
                         router: on | off (default on; off only to debug a users-file router)
Multicast scouting is always off: peers are connected explicitly, which is what works
in containers and keeps concurrent test runs from finding each other. Plain `tcp/`
configs with none of the security settings work as before (local runs and tests).
"""

from __future__ import annotations

import argparse
import json
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

import zenoh

Mode = Literal["peer", "client", "router"]
_NS_RE = re.compile(r"^[A-Za-z0-9_\-]+(/[A-Za-z0-9_\-]+)*$")
DEFAULT_CONNECT_TIMEOUT_MS = 15_000

# The files of a secrets folder (services.common.bus_secrets writes them).
CA_FILE, USER_FILE, PASSWORD_FILE = "ca.pem", "user", "password"
CERT_FILE, KEY_FILE, USERS_FILE = "cert.pem", "key.pem", "users.txt"


def _split(value: str | None) -> list[str]:
    return [v.strip() for v in (value or "").split(",") if v.strip()]


def _tls(endpoints: list[str]) -> list[str]:
    return [e for e in endpoints if e.startswith("tls/")]


@dataclass(frozen=True)
class BusConfig:
    mode: Mode = "peer"
    connect: list[str] = field(default_factory=list)
    listen: list[str] = field(default_factory=list)
    namespace: str = "rhtamp"
    # Client side: trust this CA, log in as `user` with the password in `password_file`.
    tls_ca: str | None = None
    user: str | None = None
    password_file: str | None = None
    # Router side: serve TLS with this certificate and key, accept the logins of
    # `users_file`, and then enforce the registry's access control (unless turned off).
    tls_cert: str | None = None
    tls_key: str | None = None
    users_file: str | None = None
    access_control: bool = True
    connect_timeout_ms: int = DEFAULT_CONNECT_TIMEOUT_MS

    def __post_init__(self) -> None:
        if self.mode not in ("peer", "client", "router"):
            raise ValueError(f"mode: {self.mode!r} is not one of peer, client, router")
        if not _NS_RE.match(self.namespace):
            raise ValueError(f"namespace: {self.namespace!r} must be key chunks of [A-Za-z0-9_-]")
        if (self.user is None) != (self.password_file is None):
            raise ValueError("user: a login needs both a user and a password file")
        if (self.tls_cert is None) != (self.tls_key is None):
            raise ValueError("tls_cert: a TLS listener needs both a certificate and its key")
        if self.connect_timeout_ms < -1:
            raise ValueError("connect_timeout_ms: must be -1 (forever) or a duration in ms")

    def with_secrets(self, folder: str | Path) -> BusConfig:
        """This config with the credentials of a secrets folder (one principal's, or the
        router's, as made by services.common.bus_secrets)."""
        d = Path(folder)
        if not d.is_dir():
            raise ValueError(f"secrets: {d} is not a folder (make it with `make secrets`)")

        def has(name: str) -> str | None:
            return str(d / name) if (d / name).is_file() else None

        user = (d / USER_FILE).read_text().strip() if has(USER_FILE) else None
        if has(CA_FILE) is None:
            raise ValueError(f"secrets: {d} has no {CA_FILE}")
        return replace(
            self,
            tls_ca=has(CA_FILE),
            user=user,
            password_file=has(PASSWORD_FILE) if user else None,
            tls_cert=has(CERT_FILE) if has(KEY_FILE) else None,
            tls_key=has(KEY_FILE) if has(CERT_FILE) else None,
            users_file=has(USERS_FILE),
        )

    @classmethod
    def from_env(cls, env: dict[str, str] | None = None) -> BusConfig:
        e = os.environ if env is None else env

        def get(name: str) -> str | None:
            return e.get(name) or None  # an empty value means unset

        mode = e.get("RHTAMP_ZENOH_MODE", "peer")
        timeout = get("RHTAMP_ZENOH_CONNECT_TIMEOUT_MS")
        acl = (get("RHTAMP_ZENOH_ACCESS_CONTROL") or "on").lower()
        if acl not in ("on", "off"):
            raise ValueError(f"RHTAMP_ZENOH_ACCESS_CONTROL: {acl!r} is not on or off")
        base = cls(
            mode=mode,  # type: ignore[arg-type]  # checked in __post_init__
            namespace=e.get("RHTAMP_NAMESPACE", "rhtamp"),
            access_control=acl == "on",
            connect_timeout_ms=int(timeout) if timeout else DEFAULT_CONNECT_TIMEOUT_MS,
        )
        folder = get("RHTAMP_SECRETS")
        if folder:
            base = base.with_secrets(folder)
        return replace(
            base,
            connect=_split(e.get("RHTAMP_ZENOH_CONNECT")),
            listen=_split(e.get("RHTAMP_ZENOH_LISTEN")),
            tls_ca=get("RHTAMP_ZENOH_CA") or base.tls_ca,
            user=get("RHTAMP_ZENOH_USER") or base.user,
            password_file=get("RHTAMP_ZENOH_PASSWORD_FILE") or base.password_file,
            tls_cert=get("RHTAMP_ZENOH_CERT") or base.tls_cert,
            tls_key=get("RHTAMP_ZENOH_KEY") or base.tls_key,
            users_file=get("RHTAMP_ZENOH_USERS_FILE") or base.users_file,
        )

    @staticmethod
    def add_arguments(parser: argparse.ArgumentParser) -> None:
        g = parser.add_argument_group("bus")
        g.add_argument("--mode", choices=["peer", "client", "router"], help="Zenoh mode")
        g.add_argument("--connect", action="append", help="endpoint to connect to (repeatable)")
        g.add_argument("--listen", action="append", help="endpoint to listen on (repeatable)")
        g.add_argument("--namespace", help="key prefix (default rhtamp)")

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> BusConfig:
        base = cls.from_env()
        return replace(
            base,
            mode=args.mode or base.mode,
            connect=args.connect or base.connect,
            listen=args.listen or base.listen,
            namespace=args.namespace or base.namespace,
        )

    def env(self) -> dict[str, str]:
        """The environment that gives a child process this config. Every key is set,
        empty when unused, so nothing inherited from the parent's own environment (an
        RHTAMP_SECRETS of another principal, say) leaks into the child's config."""
        return {
            "RHTAMP_ZENOH_MODE": self.mode,
            "RHTAMP_ZENOH_CONNECT": ",".join(self.connect),
            "RHTAMP_ZENOH_LISTEN": ",".join(self.listen),
            "RHTAMP_NAMESPACE": self.namespace,
            "RHTAMP_ZENOH_CONNECT_TIMEOUT_MS": str(self.connect_timeout_ms),
            "RHTAMP_SECRETS": "",
            "RHTAMP_ZENOH_CA": self.tls_ca or "",
            "RHTAMP_ZENOH_USER": self.user or "",
            "RHTAMP_ZENOH_PASSWORD_FILE": self.password_file or "",
            "RHTAMP_ZENOH_CERT": self.tls_cert or "",
            "RHTAMP_ZENOH_KEY": self.tls_key or "",
            "RHTAMP_ZENOH_USERS_FILE": self.users_file or "",
            "RHTAMP_ZENOH_ACCESS_CONTROL": "on" if self.access_control else "off",
        }

    def _password(self) -> str:
        assert self.password_file is not None
        try:
            password = Path(self.password_file).read_text().strip()
        except OSError as exc:
            raise ValueError(f"password_file: cannot read {self.password_file}: {exc}") from None
        if not password:
            raise ValueError(f"password_file: {self.password_file} is empty")
        return password

    def zenoh_config(self) -> zenoh.Config:
        conf = zenoh.Config()
        conf.insert_json5("mode", json.dumps(self.mode))
        conf.insert_json5("connect/endpoints", json.dumps(self.connect))
        conf.insert_json5("listen/endpoints", json.dumps(self.listen))
        conf.insert_json5("scouting/multicast/enabled", "false")
        if self.mode == "client":
            # Services may start before the router: keep trying, but not forever, so a
            # refused login ends in an error instead of a silent hang.
            conf.insert_json5("connect/timeout_ms", json.dumps(self.connect_timeout_ms))
            conf.insert_json5("connect/exit_on_failure", "true")
        # Checked here rather than at construction, so `BusConfig(...).with_secrets(d)`
        # can name a tls/ endpoint before it has its files.
        if _tls(self.connect) and self.tls_ca is None:
            raise ValueError(
                f"tls_ca: connecting to {_tls(self.connect)[0]} needs the root CA that signed "
                "the router's certificate (RHTAMP_ZENOH_CA or RHTAMP_SECRETS)"
            )
        if _tls(self.listen) and self.tls_cert is None:
            raise ValueError(
                f"tls_cert: listening on {_tls(self.listen)[0]} needs a certificate and key "
                "(RHTAMP_ZENOH_CERT and RHTAMP_ZENOH_KEY, or RHTAMP_SECRETS)"
            )
        for path in (self.tls_ca, self.tls_cert, self.tls_key, self.users_file):
            if path is not None and not Path(path).is_file():
                raise ValueError(f"secrets: {path} does not exist (make it with `make secrets`)")
        if self.tls_ca is not None:
            conf.insert_json5("transport/link/tls/root_ca_certificate", json.dumps(self.tls_ca))
        if self.tls_cert is not None:
            conf.insert_json5("transport/link/tls/listen_certificate", json.dumps(self.tls_cert))
            conf.insert_json5("transport/link/tls/listen_private_key", json.dumps(self.tls_key))
        if self.user is not None:
            conf.insert_json5("transport/auth/usrpwd/user", json.dumps(self.user))
            conf.insert_json5("transport/auth/usrpwd/password", json.dumps(self._password()))
        if self.users_file is not None:
            conf.insert_json5("transport/auth/usrpwd/dictionary_file", json.dumps(self.users_file))
        return conf

    def describe(self) -> str:
        who = f" as {self.user!r}" if self.user else ""
        if self.mode == "client":
            return f"a client session to {', '.join(self.connect) or '(no endpoint)'}{who}"
        parts = [f"a {self.mode} session"]
        if self.listen:
            parts.append(f"listening on {', '.join(self.listen)}")
        if self.connect:
            parts.append(f"connecting to {', '.join(self.connect)}{who}")
        return " ".join(parts)


class BusOpenError(RuntimeError):
    """`zenoh.open` failed: one message naming the endpoint and the likely causes."""


def open_session(config: BusConfig, zenoh_config: zenoh.Config | None = None) -> zenoh.Session:
    """`zenoh.open` with a failure that says what to check. Use it as `with
    open_session(cfg) as session:`. `zenoh_config` overrides the one built from `config`
    (the router adds its access control to it)."""
    conf = config.zenoh_config() if zenoh_config is None else zenoh_config
    try:
        return zenoh.open(conf)
    except zenoh.ZError as exc:
        if config.mode == "client":
            waited = (
                f" within {config.connect_timeout_ms / 1000:.1f} s"
                if config.connect_timeout_ms >= 0
                else ""
            )
            causes = [
                "the router is down or unreachable at that address",
                "the endpoint's protocol does not match the router's (tls/ against tcp/)",
            ]
            if _tls(config.connect):
                causes.append(
                    f"the router's certificate was refused (is {config.tls_ca} the CA that "
                    "signed it, and does its SAN name the host dialled?)"
                )
            if config.user is not None:
                causes.append(
                    f"the router refused the login of {config.user!r} (does "
                    f"{config.password_file} match the router's users file?)"
                )
            else:
                causes.append("the router requires a login and none was given")
            msg = (
                f"could not open {config.describe()}{waited}; likely causes: "
                + "; ".join(causes)
                + f". Zenoh said: {exc}"
            )
        else:
            msg = (
                f"could not open {config.describe()}: the port may be in use, or the "
                f"certificate, key or users file unreadable. Zenoh said: {exc}"
            )
        raise BusOpenError(msg) from None
