"""schemathesis against the gateway's own OpenAPI schema, in process on the ASGI app:
every operation with generated valid and invalid inputs. No answer may be a server
error, and every answer must match the schema (a documented status, its body, its
content type). Refusing wrong types and values is asserted field by field in
test_gateway.py; schemathesis' negative-data check is left out because it also wants
unknown query parameters and headers refused, which this API ignores, as most do."""

from __future__ import annotations

from pathlib import Path

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from services.gateway.app import create_app
from services.gateway.auth import ApiKeys
from services.gateway.keeper import RunKeeper
from services.gateway.settings import GatewaySettings
from services.gateway.store import RunStore
from tests.unit.test_gateway import ALICE, KEYS, Executives

_DB = Path(".cache") / "schemathesis" / "runs.sqlite3"
_DB.parent.mkdir(parents=True, exist_ok=True)
_DB.unlink(missing_ok=True)
_SETTINGS = GatewaySettings(database=str(_DB), api_keys=KEYS, sse_poll_s=0.01)
_STORE = RunStore(_SETTINGS.database)
_BACKEND = Executives()
_KEEPER = RunKeeper(_STORE, _BACKEND, _SETTINGS)
APP = create_app(_SETTINGS, _BACKEND, _STORE, _KEEPER, ApiKeys.parse(KEYS))

schema = schemathesis.openapi.from_asgi("/openapi.json", APP).exclude(
    path_regex=r"/events$"  # an endless stream for a running run
)

CHECKS = (
    not_a_server_error,
    status_code_conformance,
    content_type_conformance,
    response_schema_conformance,
)


@schema.parametrize()
@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
def test_the_gateway_keeps_to_its_schema(case: schemathesis.Case) -> None:
    case.call_and_validate(headers={"Authorization": f"Bearer {ALICE}"}, checks=CHECKS)
