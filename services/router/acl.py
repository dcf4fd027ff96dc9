"""The router's access control, built from the key registry (proto.keys) for one namespace.

Who may do what is written down once, in proto.keys (PRINCIPALS, METHODS' callers,
the publishers and subscribers of events and frames, RUN_CLIENTS); this module only
translates it into Zenoh's `access_control` config. Everything not allowed here is denied.

Flows are seen from the router: `ingress` is what a principal sends in, `egress` what
the router hands out to it. A message crosses two faces, so it needs both: a query
needs `query` ingress from the caller and `query` egress to the queryable; its reply
needs `reply` ingress from the queryable and `reply` egress to the caller; an event
needs `put` ingress from the executive and `put` egress to each subscriber; a
liveliness answer or change needs `liveliness_token` egress to whoever asked. A caller
is also told of the queryables it may call, and the executive of the subscribers of its
events (`declare_queryable` / `declare_subscriber` egress): plain get and put work
without, but a querier's or publisher's matching status stays false.

The message kinds the 1.10 router accepts (any other name fails its config): put,
delete, declare_subscriber, query, declare_queryable, reply, liveliness_token,
declare_liveliness_subscriber, liveliness_query.
"""

from __future__ import annotations

import json
from typing import Any, Literal

import zenoh

from proto.keys import (
    EVENT_PUBLISHERS,
    EVENT_SUBSCRIBERS,
    FRAME_PUBLISHERS,
    FRAME_SUBSCRIBERS,
    METHODS,
    PRINCIPALS,
    RUN_CLIENTS,
    SERVICES,
)
from services.common.config import BusConfig

Flow = Literal["ingress", "egress"]
MESSAGE_KINDS = (
    "put",
    "delete",
    "declare_subscriber",
    "query",
    "declare_queryable",
    "reply",
    "liveliness_token",
    "declare_liveliness_subscriber",
    "liveliness_query",
)
# Services that declare a hold token per run they own (executive runs, simulator worlds).
HOLDERS = frozenset({"executive", "simulator"})


def observers() -> frozenset[str]:
    """Who discovers instances through liveliness: every caller of a method other than
    a ping (a health check pings its own instance by name and needs no discovery)."""
    found = set(RUN_CLIENTS)
    for methods in METHODS.values():
        for m in methods.values():
            if m.name != "ping":
                found |= m.callers
    return frozenset(found)


class _Rules:
    def __init__(self, principal: str) -> None:
        self.principal = principal
        self.rules: list[dict[str, Any]] = []

    def allow(self, what: str, flow: Flow, messages: list[str], keys: list[str]) -> None:
        if not keys:
            return
        self.rules.append(
            {
                "id": f"{self.principal}/{what}/{flow}",
                "permission": "allow",
                "flows": [flow],
                "messages": messages,
                "key_exprs": sorted(set(keys)),
            }
        )


# The put-only keys: (rule name, key under the namespace, who puts, who subscribes).
TOPICS = (
    ("events", "run/*/events", EVENT_PUBLISHERS, EVENT_SUBSCRIBERS),
    ("frames", "run/*/world", FRAME_PUBLISHERS, FRAME_SUBSCRIBERS),
)


def _service_of(principal: str) -> str | None:
    return principal if principal in SERVICES else None


def rules_for(namespace: str, principal: str) -> list[dict[str, Any]]:
    """The allow rules of one principal in `namespace`."""
    ns = namespace
    r = _Rules(principal)
    service = _service_of(principal)
    if service is not None:
        own = [f"{ns}/alive/{service}/*"]
        if service in HOLDERS:
            own.append(f"{ns}/hold/{service}/*/*")
        r.allow("tokens", "ingress", ["liveliness_token"], own)
        served = [m.key(ns, "*") for m in METHODS[service].values()]
        r.allow("serve", "ingress", ["declare_queryable", "reply"], served)
        r.allow("serve", "egress", ["query"], served)
    called = [
        m.key(ns, "*")
        for methods in METHODS.values()
        for m in methods.values()
        if principal in m.callers or (m.service == service and m.name == "ping")
    ]
    r.allow("call", "ingress", ["query"], called)
    r.allow("call", "egress", ["reply", "declare_queryable"], called)
    for name, pattern, publishers, subscribers in TOPICS:
        keys = [f"{ns}/{pattern}"]
        if principal in publishers:
            r.allow(f"publish-{name}", "ingress", ["put"], keys)
            r.allow(f"publish-{name}", "egress", ["declare_subscriber"], keys)
        if principal in subscribers:
            r.allow(f"subscribe-{name}", "ingress", ["declare_subscriber"], keys)
            r.allow(f"subscribe-{name}", "egress", ["put"], keys)
    if principal in observers():
        watched = [f"{ns}/alive/**", f"{ns}/hold/**"]
        r.allow(
            "observe", "ingress", ["liveliness_query", "declare_liveliness_subscriber"], watched
        )
        r.allow("observe", "egress", ["liveliness_token"], watched)
    return r.rules


def access_control(namespace: str) -> dict[str, Any]:
    """The router's `access_control` section: default deny, one subject per principal
    (matched by its login name), one policy giving it its own rules."""
    rules: list[dict[str, Any]] = []
    subjects: list[dict[str, Any]] = []
    policies: list[dict[str, Any]] = []
    for principal in PRINCIPALS:
        mine = rules_for(namespace, principal)
        if not mine:
            continue
        rules.extend(mine)
        subjects.append({"id": principal, "usernames": [principal]})
        policies.append(
            {"id": principal, "rules": [x["id"] for x in mine], "subjects": [principal]}
        )
    return {
        "enabled": True,
        "default_permission": "deny",
        "rules": rules,
        "subjects": subjects,
        "policies": policies,
    }


def router_config(config: BusConfig) -> zenoh.Config:
    """The router's Zenoh config: `config`'s, plus the access control when it accepts
    logins (a users file) and access control is not turned off."""
    conf = config.zenoh_config()
    if config.users_file is not None and config.access_control:
        conf.insert_json5("access_control", json.dumps(access_control(config.namespace)))
    return conf
