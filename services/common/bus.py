"""Typed request/reply over Zenoh: serving a service's methods and calling them.

A reply carries either the method's reply model (`Query.reply`) or an `ErrorInfo`
(`Query.reply_err`), both JSON with the schema named in the encoding.
"""

from __future__ import annotations

import itertools
import logging
import os
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from typing import Any, TypeVar

import zenoh
from pydantic import BaseModel, ValidationError

from proto.keys import METHODS, Method, alive_key, alive_pattern, parse_alive_key, schema_name
from proto.messages import ErrorCode, ErrorInfo, Message, Ping, Pong

log = logging.getLogger("rhtamp.bus")

R = TypeVar("R", bound=Message)
Handler = Callable[[Any], Message]


class ServiceError(Exception):
    """A typed failure that crosses the bus as an `ErrorInfo`."""

    def __init__(self, code: ErrorCode, message: str, field: str | None = None) -> None:
        super().__init__(f"{code}: {message}")
        self.code: ErrorCode = code
        self.message = message
        self.field = field

    def info(self) -> ErrorInfo:
        return ErrorInfo(code=self.code, message=self.message, field=self.field)

    @classmethod
    def from_info(cls, info: ErrorInfo) -> ServiceError:
        return cls(info.code, info.message, info.field)


class InstanceGone(ServiceError):
    """The one instance a call was pinned to is no longer alive: whatever it held (a
    simulator's world, an executive's run) is gone with it, so waiting cannot help."""

    def __init__(self, service: str, instance: str) -> None:
        super().__init__("unavailable", f"{service}/{instance} is gone")
        self.service, self.instance = service, instance


def encoding_for(model: type[BaseModel]) -> zenoh.Encoding:
    return zenoh.Encoding.APPLICATION_JSON.with_schema(schema_name(model))


def validation_error(exc: ValidationError) -> ServiceError:
    first = exc.errors()[0]
    where = ".".join(str(x) for x in first["loc"]) or None
    msg = f"{where}: {first['msg']}" if where else first["msg"]
    if exc.error_count() > 1:
        msg += f" (and {exc.error_count() - 1} more)"
    return ServiceError("invalid_request", msg, where)


# ---------------------------------------------------------------- serving


class Server:
    """Declares one complete queryable per method plus a liveliness token.

    Zenoh invokes callbacks on its own threads, which must never block; each query is
    handed to a worker pool, and the worker replies and then drops the query. `ping`
    has a thread of its own, so a health check is answered while every worker is busy
    (docs/decisions/0032-ping-beside-the-work.md).
    """

    def __init__(
        self,
        session: zenoh.Session,
        namespace: str,
        service: str,
        instance: str,
        handlers: dict[str, Handler],
        workers: int = 4,
    ) -> None:
        methods = METHODS[service]
        missing = set(methods) - set(handlers) - {"ping"}
        if missing:
            raise ValueError(f"handlers: no handler for {sorted(missing)}")
        self.service, self.instance = service, instance
        self._handlers = dict(handlers)
        pong = Pong(service=service, instance=instance, pid=os.getpid())
        self._handlers.setdefault("ping", lambda _req: pong)
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix=service)
        self._ping_pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"{service}-ping")
        self._queryables = []
        for m in methods.values():
            q = session.declare_queryable(
                m.key(namespace, instance), self._dispatcher(m), complete=True
            )
            self._queryables.append(q)
        # Declared last: an instance is only advertised once it can answer.
        self._token = session.liveliness().declare_token(alive_key(namespace, service, instance))

    def _dispatcher(self, m: Method) -> Callable[[zenoh.Query], None]:
        pool = self._ping_pool if m.name == "ping" else self._pool

        def dispatch(query: zenoh.Query) -> None:
            pool.submit(self._answer, m, query)

        return dispatch

    def _answer(self, m: Method, query: zenoh.Query) -> None:
        with query:
            try:
                raw = query.payload.to_bytes() if query.payload is not None else b""
                try:
                    req = m.request.model_validate_json(raw or b"{}")
                except ValidationError as exc:
                    raise validation_error(exc) from None
                reply = self._handlers[m.name](req)
                if not isinstance(reply, m.reply):
                    raise ServiceError(
                        "internal",
                        f"{m.name} returned {type(reply).__name__}, not {m.reply.__name__}",
                    )
                query.reply(query.key_expr, reply.model_dump_json(), encoding=encoding_for(m.reply))
            except ServiceError as exc:
                query.reply_err(exc.info().model_dump_json(), encoding=encoding_for(ErrorInfo))
            except (ValueError, KeyError) as exc:
                err = ServiceError("invalid_request", str(exc))
                query.reply_err(err.info().model_dump_json(), encoding=encoding_for(ErrorInfo))
            except Exception as exc:  # a bug must not take the service down
                log.exception("%s/%s failed", self.service, m.name)
                err = ServiceError("internal", f"{type(exc).__name__}: {exc}")
                query.reply_err(err.info().model_dump_json(), encoding=encoding_for(ErrorInfo))

    def close(self) -> None:
        self._token.undeclare()
        for q in self._queryables:
            q.undeclare()
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._ping_pool.shutdown(wait=True, cancel_futures=True)


@contextmanager
def serve(
    session: zenoh.Session,
    namespace: str,
    service: str,
    instance: str,
    handlers: dict[str, Handler],
    workers: int = 4,
) -> Iterator[Server]:
    server = Server(session, namespace, service, instance, handlers, workers)
    try:
        yield server
    finally:
        server.close()


# ---------------------------------------------------------------- calling


class Client:
    """Calls registered methods, choosing among live instances on the caller's side.

    Zenoh's `get` does not load-balance between queryables, so every instance has its
    own key; instances are found through liveliness and picked round-robin. A call
    waits up to its timeout for an instance to exist, then fails with `unavailable`.
    """

    def __init__(self, session: zenoh.Session, namespace: str) -> None:
        self._session = session
        self._ns = namespace
        self._rr = itertools.count()
        self._lock = threading.Lock()

    def instances(self, service: str, timeout_s: float = 1.0) -> list[str]:
        replies = self._session.liveliness().get(
            alive_pattern(self._ns, service), timeout=timeout_s
        )
        found = set()
        for reply in replies:
            if reply.ok is not None:
                svc, inst = parse_alive_key(str(reply.ok.key_expr))
                if svc == service:
                    found.add(inst)
        return sorted(found)

    def alive(self, timeout_s: float = 1.0) -> dict[str, list[str]]:
        replies = self._session.liveliness().get(alive_pattern(self._ns), timeout=timeout_s)
        out: dict[str, set[str]] = {}
        for reply in replies:
            if reply.ok is not None:
                svc, inst = parse_alive_key(str(reply.ok.key_expr))
                out.setdefault(svc, set()).add(inst)
        return {k: sorted(v) for k, v in sorted(out.items())}

    def _pick(self, instances: list[str]) -> list[str]:
        if not instances:
            return []
        with self._lock:
            start = next(self._rr) % len(instances)
        return instances[start:] + instances[:start]

    def call(
        self,
        service: str,
        name: str,
        request: Message,
        reply_type: type[R],
        *,
        timeout_s: float | None = None,
        instance: str | None = None,
        discovery_s: float | None = None,
    ) -> R:
        """`discovery_s` bounds the wait for a live instance (default: the whole timeout),
        so a caller with its own retry policy can hear of an outage early."""
        m = METHODS[service][name]
        if not isinstance(request, m.request) or not issubclass(m.reply, reply_type):
            raise TypeError(f"{service}/{name} takes {m.request.__name__} -> {m.reply.__name__}")
        timeout = m.timeout_s if timeout_s is None else timeout_s
        deadline = time.monotonic() + timeout
        give_up = deadline if discovery_s is None else time.monotonic() + discovery_s
        payload = request.model_dump_json()
        tried: list[str] = []
        while True:
            live = [instance] if instance else self._pick(self.instances(service))
            if not live and time.monotonic() >= give_up:
                break
            for inst in live:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    break
                result = self._get(m, inst, payload, remaining)
                if result is not None:
                    return result  # type: ignore[return-value]
                tried.append(inst)
                if instance is not None and instance not in self.instances(service):
                    # A get ends with no reply when its queryable's process dies.
                    raise InstanceGone(service, instance)
            if time.monotonic() >= deadline:
                break
            time.sleep(min(0.2, max(0.0, deadline - time.monotonic())))
        detail = f"no reply from {sorted(set(tried))}" if tried else "no live instance"
        raise ServiceError("unavailable", f"{service}/{name}: {detail} within {timeout:.1f} s")

    def _get(self, m: Method, inst: str, payload: str, timeout: float) -> Message | None:
        replies = self._session.get(
            m.key(self._ns, inst),
            payload=payload,
            encoding=encoding_for(m.request),
            timeout=timeout,
        )
        for reply in replies:
            if reply.ok is not None:
                try:
                    return m.reply.model_validate_json(reply.ok.payload.to_bytes())
                except ValidationError as exc:
                    raise ServiceError(
                        "internal", f"bad {m.reply.__name__} from {inst}: {exc}"
                    ) from None
            err = reply.err
            if err is not None:
                raw = err.payload.to_bytes()
                try:
                    info = ErrorInfo.model_validate_json(raw)
                except ValidationError:
                    # Zenoh's own errors (e.g. a query timeout) are plain text.
                    text = raw.decode(errors="replace")
                    code: ErrorCode = "timeout" if "timeout" in text.lower() else "internal"
                    raise ServiceError(code, f"{m.service}/{m.name} on {inst}: {text}") from None
                raise ServiceError.from_info(info)
        return None

    def ping(self, service: str, timeout_s: float = 2.0) -> Pong:
        return self.call(service, "ping", Ping(), Pong, timeout_s=timeout_s)
