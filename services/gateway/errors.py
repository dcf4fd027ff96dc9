"""One error body for every status the API answers, and the handlers that make it so.

`{"detail": [{"loc": [...], "msg": "...", "type": "..."}]}`: FastAPI's own 422 shape,
kept for every error (401 to 503) so a client parses one thing. No input is echoed
back and no server detail (paths, stack traces) ever reaches a client.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel
from starlette.exceptions import HTTPException as StarletteHTTPException

log = logging.getLogger("rhtamp.gateway")


class ErrorItem(BaseModel):
    loc: list[str | int]
    msg: str
    type: str


class ErrorBody(BaseModel):
    detail: list[ErrorItem]


class ApiError(Exception):
    def __init__(
        self,
        status: int,
        loc: list[str | int],
        msg: str,
        type_: str,
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__(msg)
        self.status, self.headers = status, headers
        self.item = ErrorItem(loc=loc, msg=msg, type=type_)


_DESCRIPTIONS = {
    400: "the body could not be read as JSON",
    401: "no API key, or an unknown one",
    404: "no such run among the caller's",
    409: "the run is already final",
    413: "the request body is too large",
    422: "the request is invalid; `loc` names the field",
    429: "the queue is full; retry after `Retry-After` seconds",
    503: "no executive could be reached",
}


def responses(*codes: int) -> dict[int | str, dict[str, Any]]:
    """OpenAPI entries for these statuses, all with the one error body."""
    return {c: {"model": ErrorBody, "description": _DESCRIPTIONS[c]} for c in codes}


def _body(
    status: int, items: list[ErrorItem], headers: Mapping[str, str] | None = None
) -> JSONResponse:
    return JSONResponse(
        ErrorBody(detail=items).model_dump(mode="json"),
        status_code=status,
        headers=dict(headers) if headers else None,
    )


def _loc(raw: Any) -> list[str | int]:
    return [x if isinstance(x, int) else str(x) for x in raw]


def install(app: FastAPI) -> None:
    @app.exception_handler(ApiError)
    async def _api_error(_req: Request, exc: ApiError) -> JSONResponse:
        return _body(exc.status, [exc.item], exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _invalid(_req: Request, exc: RequestValidationError) -> JSONResponse:
        items = []
        for e in exc.errors()[:20]:
            # The message only: pydantic's `input` and `ctx` may echo the whole body.
            items.append(ErrorItem(loc=_loc(e.get("loc", [])), msg=str(e["msg"]), type=e["type"]))
        return _body(422, items or [ErrorItem(loc=["body"], msg="invalid", type="invalid")])

    @app.exception_handler(StarletteHTTPException)
    async def _http(_req: Request, exc: StarletteHTTPException) -> JSONResponse:
        msg = exc.detail if isinstance(exc.detail, str) else "error"
        kind = {404: "not_found", 405: "method_not_allowed"}.get(exc.status_code, "http_error")
        return _body(exc.status_code, [ErrorItem(loc=[], msg=msg, type=kind)], exc.headers)

    @app.exception_handler(Exception)
    async def _internal(_req: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error")
        return _body(500, [ErrorItem(loc=[], msg="internal error", type="internal")])
