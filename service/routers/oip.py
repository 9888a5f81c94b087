"""The Open Inference Protocol v2 over REST (KServe / Triton), for the one model ``m2occ``.

Health (``/v2/health/live``, ``/v2/health/ready``), server metadata (``/v2``), model metadata and
readiness (``/v2/models/m2occ[/versions/V][/ready]``) and inference (``POST .../infer``) with the
tensors the model metadata declares: ``images`` UINT8 [N, 3, H, W] at the model's input size,
``lidar2img`` FP32 [N, 4, 4] for that size, ``view_mask`` BOOL [N] -> ``labels`` UINT8 [X, Y, Z] and
``confidence`` UINT8 [X, Y, Z]. Tensors come as JSON ``data`` or with the binary tensor data extension
(``Inference-Header-Content-Length``; ``binary_data_size`` / ``binary_data`` / ``binary_data_output``
parameters). Errors are ``{"error": "<message>"}`` with the HTTP status the error maps to. Inference
goes through the same admission, engine, metrics and Zenoh events as ``/v1/occupancy``.
"""

from __future__ import annotations

from fastapi import APIRouter, Depends, Path, Request
from fastapi.responses import JSONResponse, Response

from m2occ.service import SERVER_NAME, SERVER_VERSION, wire
from m2occ.service.auth import require_token
from m2occ.service.routers.common import deadline_s, engine_of, error_responses, read_body, ticket_of
from m2occ.service.schemas import OIPInferRequest, OIPInferResponse, OIPLive, OIPModelMetadata, OIPReady, OIPServerMetadata

router = APIRouter(tags=["open inference protocol v2"])
ModelName = Path(description="the model's name: this server serves 'm2occ'", examples=["m2occ"])
OCTET = "application/octet-stream"
HEADER = "inference-header-content-length"


@router.get("/v2/health/live", summary="OIP: server liveness", response_model=OIPLive)
async def live() -> Response:
    return JSONResponse({"live": True})


@router.get("/v2/health/ready", summary="OIP: server readiness", response_model=OIPReady,
            responses={503: {"model": OIPReady, "description": "not ready yet (loading) or shutting down"}})
async def ready(request: Request) -> Response:
    ok = engine_of(request).ready
    return JSONResponse({"ready": ok}, status_code=200 if ok else 503)


@router.get("/v2", summary="OIP: server metadata", response_model=OIPServerMetadata)
async def server_metadata() -> Response:
    return JSONResponse({"name": SERVER_NAME, "version": SERVER_VERSION, "extensions": list(wire.OIP_EXTENSIONS)})


@router.get("/v2/models/{name}", summary="OIP: model metadata (input and output tensors)",
            response_model=OIPModelMetadata, responses=error_responses(404, 503, oip=True))
@router.get("/v2/models/{name}/versions/{version}", summary="OIP: model metadata of one version",
            response_model=OIPModelMetadata, responses=error_responses(404, 503, oip=True))
async def model_metadata(request: Request, name: str = ModelName, version: str | None = None) -> Response:
    return JSONResponse(wire.oip_model_metadata(wire.oip_model(engine_of(request), name, version)))


@router.get("/v2/models/{name}/ready", summary="OIP: model readiness", response_model=OIPReady,
            responses=error_responses(404, 503, oip=True))
@router.get("/v2/models/{name}/versions/{version}/ready", summary="OIP: model readiness of one version",
            response_model=OIPReady, responses=error_responses(404, 503, oip=True))
async def model_ready(request: Request, name: str = ModelName, version: str | None = None) -> Response:
    wire.oip_model(engine_of(request), name, version)
    return JSONResponse({"name": name, "ready": True})


INFER_BODY = {
    "required": True,
    "content": {
        "application/json": {"schema": {"$ref": "#/components/schemas/OIPInferRequest"}},
        OCTET: {"schema": {"type": "string", "format": "binary",
                           "description": "binary tensor data extension: the JSON request (its length in the "
                           "Inference-Header-Content-Length header) followed by the tensors' bytes"}},
    },
}
INFER_RESPONSES = {
    200: {"description": "outputs as JSON, or JSON + binary outputs (Inference-Header-Content-Length)",
          "content": {OCTET: {"schema": {"type": "string", "format": "binary"}}}},
    **error_responses(400, 401, 404, 413, 422, 429, 503, 504, oip=True),
}
EXTRA_SCHEMAS = (OIPInferRequest,)


@router.post("/v2/models/{name}/infer", summary="OIP: inference", dependencies=[Depends(require_token)],
             openapi_extra={"requestBody": INFER_BODY}, response_model=OIPInferResponse, responses=INFER_RESPONSES)
@router.post("/v2/models/{name}/versions/{version}/infer", summary="OIP: inference on one version",
             dependencies=[Depends(require_token)], openapi_extra={"requestBody": INFER_BODY},
             response_model=OIPInferResponse, responses=INFER_RESPONSES)
async def infer(request: Request, name: str = ModelName, version: str | None = None) -> Response:
    engine = engine_of(request)
    ticket = ticket_of(request)
    m = wire.oip_model(engine, name, version, admitted=True)
    deadline = deadline_s(request.headers.get("x-deadline-ms"))
    body = await read_body(request, engine.settings.max_body_bytes, "/v2/infer")
    header = request.headers.get(HEADER)
    reply = await engine.run(ticket, lambda: wire.parse_oip_rest(m, body, header), request.state.request_id,
                             deadline, request.scope.get("state", {}).get("client", ""))
    data, json_length = wire.reply_oip_rest(reply)
    if json_length is None:
        return Response(data, media_type="application/json")
    return Response(data, media_type=OCTET, headers={HEADER: str(json_length)})
