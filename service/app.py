"""REST front end (FastAPI): the same engine and error mapping as gRPC.

Routes: ``POST /v1/occupancy`` (JSON, multipart/form-data, or application/x-protobuf; reply JSON or
protobuf by ``Accept``), ``GET /v1/model``, ``GET /healthz`` (liveness), ``GET /readyz`` (model
loaded and warmed up), ``GET /metrics`` (Prometheus), OpenAPI at ``/docs``, and the Open Inference
Protocol probes ``/v2/health/live``, ``/v2/health/ready``, ``/v2``, ``/v2/models/m2occ``.

Headers: ``Authorization: Bearer <token>`` when the server has a token (probes, health and metrics
stay open, so orchestrators need no secret); ``X-Request-Id`` (echoed; generated when absent);
``X-Deadline-Ms`` (a per-request deadline, 504 when passed). Errors are JSON
``{"error": {"code", "field", "message"}, "request_id"}`` with 4xx codes for bad input.
"""

from __future__ import annotations

import hmac
import json
import logging
import time
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, PlainTextResponse, Response
from m2occ.codec import ENCODINGS
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException as StarletteHTTPException

from model.errors import InputError
from service.errors import BadRequest, PayloadTooLarge, Unauthorized, UnsupportedMediaType, classify, error_body
from service.inference import Engine
from service.schemas import (
    FRAME_NOTE,
    PredictRequestJSON,
    PredictResponseJSON,
    new_request_id,
    parse_json,
    parse_proto,
    parse_proto_bytes,
    reply_to_json,
    reply_to_proto,
)

log = logging.getLogger("m2occ.service")
PROTOBUF = "application/x-protobuf"
MODEL_NAME = "m2occ"

_REQUEST_BODY = {
    "required": True,
    "content": {
        "application/json": {"schema": PredictRequestJSON.model_json_schema(ref_template="#/components/schemas/{model}")},
        "multipart/form-data": {
            "schema": {
                "type": "object",
                "required": ["request"],
                "properties": {
                    "request": {"type": "string", "description": "the JSON request, images omitted"},
                },
                "additionalProperties": {"type": "string", "format": "binary",
                                         "description": "one JPEG/PNG part per camera, named by the camera"},
            }
        },
        PROTOBUF: {"schema": {"type": "string", "format": "binary", "description": "m2occ.v1.PredictRequest"}},
    },
}


def check_token(expected: str | None, authorization: str | None) -> None:
    """Constant-time bearer check; no token configured = open."""
    if not expected:
        return
    given = ""
    if authorization and authorization.lower().startswith("bearer "):
        given = authorization[7:].strip()
    if not hmac.compare_digest(given.encode(), expected.encode()):
        raise Unauthorized("missing or wrong bearer token", "authorization")


async def read_body(request: Request, limit: int) -> bytes:
    length = request.headers.get("content-length")
    if length is not None:
        try:
            if int(length) > limit:
                raise PayloadTooLarge(f"body of {length} bytes is over the limit of {limit}", "body")
        except ValueError:
            raise BadRequest("content-length is not a number", "content-length") from None
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise PayloadTooLarge(f"body is over the limit of {limit} bytes", "body")
        chunks.append(chunk)
    return b"".join(chunks)


async def _multipart(request: Request, body: bytes, max_pixels: int):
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
    return lambda: parse_json(meta, max_pixels, images)


def create_app(engine: Engine) -> FastAPI:
    settings = engine.settings
    app = FastAPI(
        title="M²-Occ Serve",
        version="0.1.0",
        description="3D semantic occupancy from surround-view cameras that keeps working when cameras fail. "
        + FRAME_NOTE,
    )
    metrics = engine.metrics

    def rid_of(request: Request) -> str:
        return getattr(request.state, "request_id", "") or new_request_id(request.headers.get("x-request-id", ""))

    def error_response(exc: BaseException, request: Request) -> Response:
        c = classify(exc)
        rid = rid_of(request)
        if c.http >= 500:
            log.exception("request failed", extra={"request_id": rid}, exc_info=exc)
        else:
            log.info("request refused", extra={"request_id": rid, "status": c.http, "field": c.field,
                                                "reason": c.message})
        headers = {"x-request-id": rid}
        if c.http == 429:
            headers["retry-after"] = str(getattr(exc, "retry_after_s", 1))
        if c.http == 401:
            headers["www-authenticate"] = "Bearer"
        return JSONResponse(error_body(c, rid), status_code=c.http, headers=headers)

    @app.middleware("http")
    async def observe(request: Request, call_next):
        request.state.request_id = new_request_id(request.headers.get("x-request-id", "")[:128])
        t = time.perf_counter()
        try:
            response = await call_next(request)
        except Exception as exc:  # anything unexpected still gets a JSON error, never a bare 500 page
            response = error_response(exc, request)
        dt = time.perf_counter() - t
        route = request.scope.get("route")
        path = getattr(route, "path", "unmatched")
        metrics.requests.labels(path, str(response.status_code)).inc()
        metrics.latency.labels(path).observe(dt)
        response.headers.setdefault("x-request-id", request.state.request_id)
        return response

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> Response:
        err = exc.errors()[0] if exc.errors() else {"loc": ("body",), "msg": "invalid"}
        field = ".".join(str(x) for x in err.get("loc", ()) if x != "body") or "body"
        return error_response(InputError(field, err.get("msg", "invalid")), request)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> Response:
        rid = rid_of(request)
        body = {"error": {"code": "http_" + str(exc.status_code), "field": "", "message": str(exc.detail)},
                "request_id": rid}
        return JSONResponse(body, status_code=exc.status_code, headers={"x-request-id": rid})

    @app.post(
        "/v1/occupancy",
        summary="Predict the occupancy grid of one frame from the cameras it has",
        description="Send any subset of the rig's cameras (JSON with base64 images, multipart/form-data, or the "
        "m2occ.v1.PredictRequest protobuf). A camera without image, or not listed, is missing and is reconstructed "
        "by MMR. Reply: JSON (or protobuf with Accept: application/x-protobuf) with the encoded grid and per-view "
        f"status. {FRAME_NOTE} Encodings: {list(ENCODINGS)}.",
        openapi_extra={"requestBody": _REQUEST_BODY},
        response_model=PredictResponseJSON,
        responses={400: {}, 401: {}, 413: {}, 415: {}, 422: {}, 429: {}, 503: {}, 504: {}},
    )
    async def predict(request: Request) -> Response:
        t = time.perf_counter()
        rid = rid_of(request)
        ok = False
        try:
            check_token(settings.auth_token, request.headers.get("authorization"))
            ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
            if ctype not in ("application/json", "multipart/form-data", PROTOBUF):
                raise UnsupportedMediaType(
                    f"content-type {ctype or '(none)'} is not application/json, multipart/form-data or {PROTOBUF}"
                )
            deadline = _deadline(request.headers.get("x-deadline-ms"))
            body = await read_body(request, settings.max_body_bytes)
            mp = settings.max_image_pixels
            if ctype == "application/json":
                try:
                    data = json.loads(body)
                except (json.JSONDecodeError, UnicodeDecodeError) as exc:
                    raise BadRequest(f"body is not valid JSON ({exc})", "body") from exc

                def parse():
                    return parse_json(data, mp)
            elif ctype == PROTOBUF:
                msg = parse_proto_bytes(body)

                def parse():
                    return parse_proto(msg, mp)
            else:
                parse = await _multipart(request, body, mp)
            reply = await engine.run(parse, rid, deadline)
            ok = True
            headers = {"x-request-id": reply.request_id}
            log.info("predicted", extra={"request_id": reply.request_id, "vehicle_id": reply.request.vehicle_id,
                                          "missing": reply.prediction.missing,
                                          "ms": round((time.perf_counter() - t) * 1e3, 1)})
            if PROTOBUF in request.headers.get("accept", ""):
                return Response(reply_to_proto(reply).SerializeToString(), media_type=PROTOBUF, headers=headers)
            return JSONResponse(reply_to_json(reply), headers=headers)
        except Exception as exc:
            return error_response(exc, request)
        finally:
            engine.record(ok, time.perf_counter() - t)

    @app.get("/v1/model", summary="The served model: name, sha256, classes, rig, grid")
    async def model_info(request: Request) -> Response:
        try:
            check_token(settings.auth_token, request.headers.get("authorization"))
        except Unauthorized as exc:
            return error_response(exc, request)
        if not engine.ready:
            return JSONResponse({"ready": False, "error": engine.load_error}, status_code=503)
        return JSONResponse(engine.model_info)

    @app.get("/healthz", summary="Liveness: the process answers (also while an inference runs)")
    async def healthz() -> Response:
        return JSONResponse({"status": "ok", **engine.health()})

    @app.get("/readyz", summary="Readiness: the model is loaded and warmed up")
    async def readyz() -> Response:
        h = engine.health()
        return JSONResponse({"ready": engine.ready, **h}, status_code=200 if engine.ready else 503)

    @app.get("/metrics", summary="Prometheus metrics")
    async def metrics_route() -> Response:
        return PlainTextResponse(metrics.render(), media_type="text/plain; version=0.0.4")

    @app.get("/v2/health/live", summary="Open Inference Protocol: liveness")
    async def v2_live() -> Response:
        return JSONResponse({"live": True})

    @app.get("/v2/health/ready", summary="Open Inference Protocol: readiness")
    async def v2_ready() -> Response:
        return JSONResponse({"ready": engine.ready}, status_code=200 if engine.ready else 503)

    @app.get("/v2", summary="Open Inference Protocol: server metadata")
    async def v2_meta() -> Response:
        return JSONResponse({"name": "m2occ-serve", "version": "0.1.0", "extensions": []})

    @app.get("/v2/models/" + MODEL_NAME, summary="Open Inference Protocol: model metadata")
    async def v2_model() -> Response:
        m = engine.model_info
        n = len(m.get("camera_names", [])) or 6
        h, w = (m.get("image_size") or [0, 0])
        return JSONResponse({
            "name": MODEL_NAME, "versions": [m.get("sha256", "")[:12]], "platform": "pytorch",
            "inputs": [{"name": "images", "datatype": "UINT8", "shape": [n, 3, h, w]},
                       {"name": "lidar2img", "datatype": "FP32", "shape": [n, 4, 4]},
                       {"name": "view_mask", "datatype": "BOOL", "shape": [n]}],
            "outputs": [{"name": "labels", "datatype": "UINT8", "shape": m.get("grid_shape", [])}],
        }, status_code=200 if engine.ready else 503)

    return app


def _deadline(value: str | None) -> float | None:
    if value is None or value == "":
        return None
    try:
        ms = float(value)
    except ValueError:
        raise BadRequest("x-deadline-ms must be a number of milliseconds", "x-deadline-ms") from None
    if not ms > 0 or ms != ms:
        raise BadRequest("x-deadline-ms must be > 0", "x-deadline-ms")
    return ms / 1e3
