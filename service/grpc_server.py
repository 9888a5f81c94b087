"""gRPC front end (grpc.aio): ``m2occ.v1.OccupancyService``, ``inference.GRPCInferenceService`` (OIP v2),
``grpc.health.v1`` and server reflection, on the same engine and error mapping as REST.

Cross-cutting concerns are interceptors, each written once (outermost first):
* ``ErrorsInterceptor`` — maps any exception of our services' handlers through ``service.errors.classify``
  to a gRPC status (details ``"<field>: <message>"``; trailing metadata ``m2occ-field``, ``x-request-id``,
  and on RESOURCE_EXHAUSTED ``retry-after`` (s) and ``grpc-retry-pushback-ms``, which grpc-core's
  retry policy honours); records the request's metrics (``Metrics.observe``) and, for inference calls,
  the engine's health counters;
* ``AuthInterceptor`` (``service.auth``) — the bearer token;
* ``AdmissionInterceptor`` — for Predict and ModelInfer, refuses at once (RESOURCE_EXHAUSTED, or
  UNAVAILABLE while not ready) with a handler that does not even deserialize the request, when the
  engine has no room; otherwise the ticket is taken as the call starts and released when it ends.
The gRPC deadline of a call is the request's deadline. ``PredictStream`` admits and answers each request
in order; a bad request ends the stream with its status, naming its index (``requests[3].cameras[0]...``).
"""

from __future__ import annotations

import contextvars
import logging
import time

import grpc
from grpc_health.v1 import health, health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection
from m2occ.oip import grpc_predict_v2_pb2 as oip
from m2occ.oip import grpc_predict_v2_pb2_grpc as oip_grpc
from m2occ.v1 import occupancy_pb2 as pb
from m2occ.v1 import occupancy_pb2_grpc as pb_grpc

from service import wire
from service.auth import AuthInterceptor
from service.engine import Engine, Ticket
from service.errors import NotFound, NotReady, classify, retry_after_s

log = logging.getLogger("m2occ.service")
SERVICE_NAME = pb.DESCRIPTOR.services_by_name["OccupancyService"].full_name
OIP_SERVICE = oip.DESCRIPTOR.services_by_name["GRPCInferenceService"].full_name
OURS = (f"/{SERVICE_NAME}/", f"/{OIP_SERVICE}/")
ADMITTED = frozenset({f"/{SERVICE_NAME}/Predict", f"/{OIP_SERVICE}/ModelInfer"})
INFERENCE = ADMITTED | {f"/{SERVICE_NAME}/PredictStream"}

_REQUEST_ID: contextvars.ContextVar[str] = contextvars.ContextVar("m2occ_request_id", default="")
_TICKET: contextvars.ContextVar[Ticket | None] = contextvars.ContextVar("m2occ_ticket", default=None)


# ---- handler plumbing ------------------------------------------------------------------------------------
def _rebuild(handler: grpc.RpcMethodHandler, behaviour, raw_request: bool = False) -> grpc.RpcMethodHandler:
    """``handler`` with another behaviour of the same kind (and no request parsing when ``raw_request``)."""
    des = None if raw_request else handler.request_deserializer
    ser = handler.response_serializer
    if handler.unary_unary:
        return grpc.unary_unary_rpc_method_handler(behaviour, des, ser)
    if handler.unary_stream:
        return grpc.unary_stream_rpc_method_handler(behaviour, des, ser)
    if handler.stream_unary:
        return grpc.stream_unary_rpc_method_handler(behaviour, des, ser)
    return grpc.stream_stream_rpc_method_handler(behaviour, des, ser)


def _behaviour(handler: grpc.RpcMethodHandler):
    return handler.unary_unary or handler.unary_stream or handler.stream_unary or handler.stream_stream


def raising_handler(handler: grpc.RpcMethodHandler, exc: BaseException) -> grpc.RpcMethodHandler:
    """A handler of ``handler``'s kind that refuses with ``exc`` without reading the request."""
    if handler.response_streaming:
        async def refuse_stream(request, context):
            raise exc
            yield  # pragma: no cover - makes this an async generator

        return _rebuild(handler, refuse_stream, raw_request=True)

    async def refuse(request, context):
        raise exc

    return _rebuild(handler, refuse, raw_request=True)


def _prefixed(exc: BaseException, prefix: str) -> BaseException:
    if prefix and hasattr(exc, "field"):
        exc.field = prefix + exc.field if exc.field else prefix.rstrip(".")
    return exc


# ---- interceptors ----------------------------------------------------------------------------------------
class ErrorsInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def _abort(self, context: grpc.aio.ServicerContext, exc: BaseException) -> str:
        c = classify(exc)
        rid = _REQUEST_ID.get()
        if c.http >= 500 and c.http != 503:
            log.exception("grpc request failed", extra={"request_id": rid}, exc_info=exc)
        md = [("m2occ-field", c.field), ("x-request-id", rid)]
        wait = retry_after_s(exc)
        if c.grpc == grpc.StatusCode.RESOURCE_EXHAUSTED and wait is not None:
            md += [("retry-after", str(wait)), ("grpc-retry-pushback-ms", str(int(wait * 1000)))]
        context.set_trailing_metadata(tuple(md))
        await context.abort(c.grpc, f"{c.field}: {c.message}" if c.field else c.message)
        return c.grpc.name  # not reached: abort raises

    async def intercept_service(self, continuation, details: grpc.HandlerCallDetails):
        handler = await continuation(details)
        method = details.method
        if handler is None or not method.startswith(OURS):
            return handler
        route = "grpc:" + method.rsplit("/", 1)[1]
        md = dict(details.invocation_metadata or ())
        engine = self.engine
        inference = method in INFERENCE

        def finish(t: float, status: str) -> None:
            dt = time.perf_counter() - t
            engine.metrics.observe(route, status, dt)
            if inference:
                engine.record(status == "OK", dt)

        if handler.response_streaming:
            inner_stream = _behaviour(handler)

            async def stream(request, context):
                _REQUEST_ID.set(wire.new_request_id(md.get("x-request-id", "")[:128]))
                t, status = time.perf_counter(), "OK"
                try:
                    async for item in inner_stream(request, context):
                        yield item
                except Exception as exc:
                    status = classify(exc).grpc.name
                    await self._abort(context, exc)
                finally:
                    finish(t, status)

            return _rebuild(handler, stream)
        inner = _behaviour(handler)

        async def unary(request, context):
            _REQUEST_ID.set(wire.new_request_id(md.get("x-request-id", "")[:128]))
            t, status = time.perf_counter(), "OK"
            try:
                return await inner(request, context)
            except Exception as exc:
                status = classify(exc).grpc.name
                await self._abort(context, exc)
            finally:
                finish(t, status)

        return _rebuild(handler, unary)


class AdmissionInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def intercept_service(self, continuation, details: grpc.HandlerCallDetails):
        handler = await continuation(details)
        if handler is None or details.method not in ADMITTED:
            return handler
        engine = self.engine
        # Decided on the call's headers: a refusal never deserializes (or even waits for) the request body.
        if not engine.ready:
            return raising_handler(handler, NotReady(engine.not_ready_reason()))
        if engine.inflight >= engine.settings.queue_size:
            engine.metrics.rejected.labels("overloaded").inc()
            return raising_handler(handler, engine.overloaded())
        inner = _behaviour(handler)

        async def admitted(request, context):
            ticket = engine.admit(ready_checked=True)  # once the message is in (a call without one holds nothing)
            _TICKET.set(ticket)
            try:
                return await inner(request, context)
            finally:
                ticket.release_unless_submitted()

        return _rebuild(handler, admitted)


# ---- servicers -------------------------------------------------------------------------------------------
def _ticket() -> Ticket:
    ticket = _TICKET.get()
    assert ticket is not None, "admitted methods run behind AdmissionInterceptor"
    return ticket


class OccupancyServicer(pb_grpc.OccupancyServiceServicer):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def Predict(self, request: pb.PredictRequest, context: grpc.aio.ServicerContext) -> pb.PredictResponse:
        reply = await self.engine.run(_ticket(), lambda: wire.parse_proto(request), _REQUEST_ID.get(),
                                      context.time_remaining())
        return wire.reply_proto(reply)

    async def PredictStream(self, request_iterator, context: grpc.aio.ServicerContext):
        i = 0
        async for request in request_iterator:
            try:
                ticket = self.engine.admit()
                reply = await self.engine.run(ticket, lambda r=request: wire.parse_proto(r), _REQUEST_ID.get(),
                                              context.time_remaining())
            except Exception as exc:
                raise _prefixed(exc, f"requests[{i}].") from None
            yield wire.reply_proto(reply)
            i += 1

    async def GetModelInfo(self, request: pb.GetModelInfoRequest, context: grpc.aio.ServicerContext) -> pb.ModelInfo:
        self.engine.check_ready()
        return wire.model_info_proto(self.engine.model_info)


class InferenceServicer(oip_grpc.GRPCInferenceServiceServicer):
    """The Open Inference Protocol v2 over gRPC, for the one model ``m2occ``."""

    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def ServerLive(self, request, context) -> oip.ServerLiveResponse:
        return oip.ServerLiveResponse(live=True)

    async def ServerReady(self, request, context) -> oip.ServerReadyResponse:
        return oip.ServerReadyResponse(ready=self.engine.ready)

    async def ModelReady(self, request: oip.ModelReadyRequest, context) -> oip.ModelReadyResponse:
        try:
            wire.oip_model(self.engine, request.name, request.version)
        except (NotFound, NotReady):
            return oip.ModelReadyResponse(ready=False)
        return oip.ModelReadyResponse(ready=True)

    async def ServerMetadata(self, request, context) -> oip.ServerMetadataResponse:
        from service.app import SERVER_NAME, SERVER_VERSION

        return oip.ServerMetadataResponse(name=SERVER_NAME, version=SERVER_VERSION, extensions=wire.OIP_EXTENSIONS)

    async def ModelMetadata(self, request: oip.ModelMetadataRequest, context) -> oip.ModelMetadataResponse:
        meta = wire.oip_model_metadata(wire.oip_model(self.engine, request.name, request.version))
        T = oip.ModelMetadataResponse.TensorMetadata
        return oip.ModelMetadataResponse(name=meta["name"], versions=meta["versions"], platform=meta["platform"],
                                         inputs=[T(**t) for t in meta["inputs"]], outputs=[T(**t) for t in meta["outputs"]])

    async def ModelInfer(self, request: oip.ModelInferRequest, context) -> oip.ModelInferResponse:
        m = wire.oip_model(self.engine, request.model_name, request.model_version, admitted=True)
        wanted: list[str] = []

        def parse():
            req, outs = wire.parse_oip_grpc(m, request)
            wanted.extend(outs)
            return req

        reply = await self.engine.run(_ticket(), parse, _REQUEST_ID.get(), context.time_remaining())
        return wire.reply_oip_grpc(reply, wanted, request.id)


def create_grpc_server(engine: Engine) -> tuple[grpc.aio.Server, health.aio.HealthServicer]:
    # The body limit of REST applies to gRPC messages too (bigger ones get RESOURCE_EXHAUSTED).
    server = grpc.aio.server(
        interceptors=[ErrorsInterceptor(engine), AuthInterceptor(engine.settings.auth_token),
                      AdmissionInterceptor(engine)],
        options=[("grpc.max_receive_message_length", engine.settings.max_body_bytes),
                 ("grpc.max_send_message_length", 64 * 1024 * 1024)])
    pb_grpc.add_OccupancyServiceServicer_to_server(OccupancyServicer(engine), server)
    oip_grpc.add_GRPCInferenceServiceServicer_to_server(InferenceServicer(engine), server)
    health_servicer = health.aio.HealthServicer()
    health_pb2_grpc.add_HealthServicer_to_server(health_servicer, server)
    reflection.enable_server_reflection(
        (SERVICE_NAME, OIP_SERVICE, health_pb2.DESCRIPTOR.services_by_name["Health"].full_name, reflection.SERVICE_NAME),
        server,
    )
    return server, health_servicer


async def set_serving(health_servicer: health.aio.HealthServicer, serving: bool) -> None:
    status = health_pb2.HealthCheckResponse.SERVING if serving else health_pb2.HealthCheckResponse.NOT_SERVING
    for name in ("", SERVICE_NAME, OIP_SERVICE):
        await health_servicer.set(name, status)
