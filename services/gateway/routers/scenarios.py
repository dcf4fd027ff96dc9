"""/v1/scenarios: the names a submission may give as `scenario` (what the console lists)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends
from pydantic import BaseModel

from services.common.scenarios import scenario_names
from services.gateway.auth import Principal, principal
from services.gateway.errors import responses

router = APIRouter(prefix="/v1/scenarios", tags=["scenarios"])


class ScenarioList(BaseModel):
    scenarios: list[str]


@router.get("", response_model=ScenarioList, responses=responses(401))
def list_scenarios(_who: Annotated[Principal, Depends(principal)]) -> ScenarioList:
    """The scenarios of this deployment's folder, by name."""
    return ScenarioList(scenarios=scenario_names())
