"""``POST /v1/occupancy`` and ``GET /v1/model``: our REST API (JSON, multipart/form-data or protobuf).

Admission (413 / 429 / 503) happened in ``m2occ.service.admission`` before this handler runs; the token is
checked by the router's dependency; errors become responses in ``m2occ.service.app``'s exception handlers.
The body is parsed in the engine's prep pool, not here on the event loop.
"""

from __future__ import annotations

import json
import logging
from typing import Any

from fastapi import APIRouter, Depends, Request
from fastapi.responses import JSONResponse, Response
from starlette.datastructures import UploadFile

from m2occ.service import wire
from m2occ.service.auth import require_token
from m2occ.service.errors import BadRequest, UnsupportedMediaType
from m2occ.service.routers.common import deadline_s, engine_of, error_responses, read_body, ticket_of
from m2occ.service.schemas import FRAME_NOTE, ModelInfoJSON, PredictRequestJSON, PredictResponseJSON

log = logging.getLogger("m2occ.service")
router = APIRouter(dependencies=[Depends(require_token)], tags=["occupancy"])
PROTOBUF = wire.PROTOBUF
MEDIA = ("application/json", "multipart/form-data", PROTOBUF)

REQUEST_BODY = {
    "required": True,
    "content": {
        "application/json": {"schema": {"$ref": "#/components/schemas/PredictRequestJSON"}},
        "multipart/form-data": {
            "schema": {
                "type": "object",
                "required": ["request"],
                "properties": {"request": {"type": "string", "description": "the JSON request, images omitted"}},
                "additionalProperties": {"type": "string", "format": "binary",
                                         "description": "one JPEG/PNG part per camera, named by the camera"},
            }
        },
        PROTOBUF: {"schema": {"type": "string", "format": "binary", "description": "m2occ.v1.PredictRequest"}},
    },
}
PREDICT_RESPONSES: dict[int | str, Any] = {
    200: {"description": "the grid (JSON, or m2occ.v1.PredictResponse with Accept: application/x-protobuf)",
          "content": {PROTOBUF: {"schema": {"type": "string", "format": "binary",
                                            "description": "m2occ.v1.PredictResponse"}}}},
    **error_responses(400, 401, 413, 415, 422, 429, 503, 504),
}
# Schemas the hand-written request body refers to (added to the document's components by m2occ.service.app).
EXTRA_SCHEMAS = (PredictRequestJSON,)


async def _multipart(request: Request, body: bytes) -> tuple[Any, dict[str, bytes]]:
    # Re-wrap the already size-checked body so Starlette's parser reads it from memory.
    async def receive() -> dict:
        return {"type": "http.request", "body": body, "more_body": False}

    sub = Request(request.scope, receive)
    try:
        form = await sub.form(max_files=64, max_fields=64, max_part_size=len(body) + 1)
    except Exception as exc:  # starlette raises its own MultiPartException / ValueError
        raise BadRequest(f"malformed multipart body ({exc})", "body") from exc
    images: dict[str, bytes] = {}
    meta: Any = None
    for key, value in form.multi_items():
        if key == "request":
            text = await value.read() if isinstance(value, UploadFile) else value
            try:
                meta = json.loads(text)
            except (json.JSONDecodeError, UnicodeDecodeError) as exc:
                raise BadRequest(f"part 'request' is not valid JSON ({exc})", "request") from exc
        elif isinstance(value, UploadFile):
            if key in images:
                raise BadRequest(f"image part {key!r} given twice", f"files.{key}")
            images[key] = await value.read()
        else:
            raise BadRequest(f"form field {key!r} is not a file part", f"files.{key}")
    if meta is None:
        raise BadRequest("multipart body needs a JSON part named 'request'", "request")
    return meta, images


@router.post(
    "/v1/occupancy",
    summary="Predict the occupancy grid of one frame from the cameras it has",
    description="Send any subset of the rig's cameras (JSON with base64 images, multipart/form-data, or the "
    "m2occ.v1.PredictRequest protobuf). A camera without image, or not listed, is missing and is reconstructed "
    "by MMR. Reply: JSON (or protobuf with Accept: application/x-protobuf) with the encoded grid and per-view "
    f"status. {FRAME_NOTE} Headers: X-Request-Id (echoed), X-Deadline-Ms (504 once passed).",
    openapi_extra={"requestBody": REQUEST_BODY},
    response_model=PredictResponseJSON,
    responses=PREDICT_RESPONSES,
)
async def predict(request: Request) -> Response:
    engine = engine_of(request)
    ticket = ticket_of(request)
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype not in MEDIA:
        raise UnsupportedMediaType(f"content-type {ctype or '(none)'} is not {', '.join(MEDIA)}")
    deadline = deadline_s(request.headers.get("x-deadline-ms"))
    body = await read_body(request, engine.settings.max_body_bytes, "/v1/occupancy")
    if ctype == "application/json":
        def parse():
            return wire.parse_json(wire.loads_json(body))
    elif ctype == PROTOBUF:
        def parse():
            return wire.parse_proto(wire.parse_proto_bytes(body))
    else:
        meta, images = await _multipart(request, body)

        def parse():
            return wire.parse_json(meta, images)
    reply = await engine.run(ticket, parse, request.state.request_id, deadline,
                             request.scope.get("state", {}).get("client", ""))
    headers = {"x-request-id": reply.request_id}
    if PROTOBUF in request.headers.get("accept", ""):
        return Response(wire.reply_proto(reply).SerializeToString(), media_type=PROTOBUF, headers=headers)
    return JSONResponse(wire.reply_json(reply), headers=headers)


@router.get("/v1/model", summary="The served model: name, sha256, classes, rig, grid", response_model=ModelInfoJSON,
            responses=error_responses(401, 503))
async def model_info(request: Request) -> Response:
    engine = engine_of(request)
    engine.check_ready()
    return JSONResponse({**engine.model_info, "specialised": engine.predictor.specialised()})
