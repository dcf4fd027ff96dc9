"""POST /v1/scenes/parse: a scene file's text (YAML or JSON) read and checked against
the scene schema, answered as the JSON scene a submission takes inline. The console
uploads scene files through it; the CLI reads them itself."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, Request
from pydantic import ValidationError

from proto.scene import Scene
from services.common.scenarios import ScenarioError, read_scene_text
from services.gateway.auth import Principal, principal
from services.gateway.errors import ApiError, responses

router = APIRouter(prefix="/v1/scenes", tags=["scenes"])

_BODY: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "content": {
            "application/yaml": {"schema": {"type": "string"}},
            "text/plain": {"schema": {"type": "string"}},
        },
    }
}


@router.post(
    "/parse", response_model=Scene, responses=responses(401, 413, 422), openapi_extra=_BODY
)
async def parse_scene(request: Request, _who: Annotated[Principal, Depends(principal)]) -> Scene:
    """The scene of a YAML or JSON file, checked; 422 names what is wrong."""
    raw = await request.body()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ApiError(422, ["body"], "scene: not UTF-8 text", "invalid_scene") from None
    try:
        data = read_scene_text(text)
    except ScenarioError as exc:
        raise ApiError(422, ["body"], str(exc), "invalid_scene") from None
    try:
        return Scene.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        loc: list[str | int] = ["body"]
        loc += [x if isinstance(x, int) else str(x) for x in first["loc"]]
        raise ApiError(422, loc, str(first["msg"]), "invalid_scene") from None
