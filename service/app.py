"""The REST front end (FastAPI): routers per area on one engine; cross-cutting concerns written once.

Routers (``m2occ.service.routers``): ``occupancy`` (``POST /v1/occupancy``, ``GET /v1/model``), ``probes``
(``/healthz``, ``/readyz``, ``/metrics``), ``oip`` (the Open Inference Protocol v2 under ``/v2``).
Once for every route:
* ``ObserveMiddleware`` — request id (``X-Request-Id``, echoed or generated), metrics
  (``Metrics.observe``) and, for inference routes, the engine's health counters;
* ``AdmissionMiddleware`` (``m2occ.service.admission``) — 413 / 429 / 503 on the headers, before any body;
* the token (``m2occ.service.auth.require_token``) as a router dependency;
* error mapping: the exception handlers below turn every error into the body its area specifies
  (``m2occ.service.errors.rest_error_response``): ours under /v1 and the probes, OIP's ``{"error"}`` under
  /v2; 405s carry ``Allow``; an unexpected error is a logged 500 with a JSON body, never a bare page.
The OpenAPI document (``/openapi.json``, ``/docs``) is completed with the schemas the hand-written
request bodies refer to, so every ``$ref`` resolves.
"""

from __future__ import annotations

import logging
import time

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import JSONResponse, Response
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from m2occ.model.errors import InputError, M2OccError
from m2occ.proto.codec import CodecError
from m2occ.service import SERVER_VERSION
from m2occ.service.admission import ADMITTED_PATHS, AdmissionMiddleware
from m2occ.service.auth import ClientAllowList
from m2occ.service.engine import Engine
from m2occ.service.errors import ServiceError, rest_error_response
from m2occ.service.routers import occupancy, oip, probes
from m2occ.service.schemas import FRAME_NOTE
from m2occ.service.wire import new_request_id

log = logging.getLogger("m2occ.service")


class ObserveMiddleware:
    """Request id, metrics and health counters for every HTTP request (refusals included)."""

    def __init__(self, app: ASGIApp, engine: Engine) -> None:
        self.app = app
        self.engine = engine

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        given = dict(scope["headers"]).get(b"x-request-id", b"").decode("latin-1")
        rid = new_request_id(given)
        scope.setdefault("state", {})["request_id"] = rid
        t = time.perf_counter()
        status = {"code": 500}

        async def send_wrapper(message: Message) -> None:
            if message["type"] == "http.response.start":
                status["code"] = message["status"]
                headers = list(message.get("headers", []))
                if not any(k.lower() == b"x-request-id" for k, _ in headers):
                    headers.append((b"x-request-id", rid.encode("latin-1")))
                message = {**message, "headers": headers}
            await send(message)

        try:
            await self.app(scope, receive, send_wrapper)
        finally:
            dt = time.perf_counter() - t
            route = scope.get("route")
            path = getattr(route, "path", None) or ("admission" if ADMITTED_PATHS.match(scope["path"]) else "unmatched")
            self.engine.metrics.observe(path, str(status["code"]), dt)
            if scope["method"] == "POST" and ADMITTED_PATHS.match(scope["path"]):
                self.engine.record(status["code"] < 400, dt)


def _openapi(app: FastAPI) -> dict:
    if app.openapi_schema:
        return app.openapi_schema
    doc = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
    schemas = doc.setdefault("components", {}).setdefault("schemas", {})
    for model in (*occupancy.EXTRA_SCHEMAS, *oip.EXTRA_SCHEMAS):
        js = model.model_json_schema(ref_template="#/components/schemas/{model}")
        for name, sub in js.pop("$defs", {}).items():
            schemas.setdefault(name, sub)
        schemas.setdefault(model.__name__, js)
    app.openapi_schema = doc
    return doc


def create_app(engine: Engine) -> FastAPI:
    app = FastAPI(
        title="M²-Occ Serve",
        version=SERVER_VERSION,
        description="3D semantic occupancy from surround-view cameras that keeps working when cameras fail. "
        + FRAME_NOTE,
    )
    app.state.engine = engine
    app.include_router(occupancy.router)
    app.include_router(probes.router)
    app.include_router(oip.router)
    app.add_middleware(AdmissionMiddleware, engine=engine)
    app.add_middleware(ClientAllowList, allowed=engine.settings.allowed_clients)  # before admission takes a ticket
    app.add_middleware(ObserveMiddleware, engine=engine)  # added last = outermost
    app.openapi = lambda: _openapi(app)

    def respond(request: Request, exc: BaseException) -> Response:
        rid = getattr(request.state, "request_id", "")
        request.app.state.engine.report(exc, request.url.path, rid, request.scope.get("state", {}).get("client", ""))
        return rest_error_response(exc, request.url.path, rid)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> Response:
        err = exc.errors()[0] if exc.errors() else {"loc": ("body",), "msg": "invalid"}
        field = ".".join(str(x) for x in err.get("loc", ()) if x != "body") or "body"
        return respond(request, InputError(field, err.get("msg", "invalid")))

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> Response:
        rid = getattr(request.state, "request_id", "")
        headers = dict(exc.headers or {})  # 405's Allow among them
        if request.url.path.startswith("/v2"):
            body = {"error": str(exc.detail)}
        else:
            body = {"error": {"code": f"http_{exc.status_code}", "field": "", "message": str(exc.detail)},
                    "request_id": rid}
        return JSONResponse(body, status_code=exc.status_code, headers=headers)

    async def _typed(request: Request, exc: Exception) -> Response:
        return respond(request, exc)

    for cls in (ServiceError, M2OccError, CodecError):  # answered inside the middleware stack (metrics see them)
        app.add_exception_handler(cls, _typed)
    app.add_exception_handler(Exception, _typed)  # anything else: a logged 500 with a JSON body

    return app
