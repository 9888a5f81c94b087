"""gRPC front end (grpc.aio): ``m2occ.v1.OccupancyService``, ``inference.GRPCInferenceService`` (OIP v2),
``grpc.health.v1`` and server reflection, on the same engine and error mapping as REST.

Cross-cutting concerns are interceptors, each written once (outermost first):
* ``ErrorsInterceptor`` — maps any exception of our services' handlers through ``m2occ.service.errors.classify``
  to a gRPC status (details ``"<field>: <message>"``; trailing metadata ``m2occ-field``, ``x-request-id``,
  and on RESOURCE_EXHAUSTED ``retry-after`` (s) and ``grpc-retry-pushback-ms``, which grpc-core's
  retry policy honours); records the request's metrics (``Metrics.observe``) and, for inference calls,
  the engine's health counters;
* ``AuthInterceptor`` (``m2occ.service.auth``) — the bearer token;
* ``AdmissionInterceptor`` — for Predict and ModelInfer, refuses at once (RESOURCE_EXHAUSTED, or
  UNAVAILABLE while not ready) with a handler that does not even deserialize the request, when the
  engine has no room; otherwise the ticket is taken as the call starts and released when it ends.
The gRPC deadline of a call is the request's deadline. ``PredictStream`` admits and answers each request
in order; a bad request ends the stream with its status, naming its index (``requests[3].cameras[0]...``).
"""

from __future__ import annotations

import contextlib
import contextvars
import inspect
import logging
import time

import grpc
from grpc_health.v1 import health, health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection

from m2occ.proto.oip import grpc_predict_v2_pb2 as oip
from m2occ.proto.oip import grpc_predict_v2_pb2_grpc as oip_grpc
from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.v1 import occupancy_pb2_grpc as pb_grpc
from m2occ.service import SERVER_NAME, SERVER_VERSION, wire
from m2occ.service.auth import AuthInterceptor, grpc_client_identity
from m2occ.service.engine import Engine, Ticket
from m2occ.service.errors import NotFound, NotReady, classify, retry_after_s
from m2occ.service.grpc_plumbing import (
    Undecodable,
    behaviour,
    decoded,
    decoded_stream,
    raising_handler,
    rebuild,
    tolerant_deserializer,
)

log = logging.getLogger("m2occ.service")
SERVICE_NAME = pb.DESCRIPTOR.services_by_name["OccupancyService"].full_name
OIP_SERVICE = oip.DESCRIPTOR.services_by_name["GRPCInferenceService"].full_name
OURS = (f"/{SERVICE_NAME}/", f"/{OIP_SERVICE}/")
ADMITTED = frozenset({f"/{SERVICE_NAME}/Predict", f"/{OIP_SERVICE}/ModelInfer"})
INFERENCE = ADMITTED | {f"/{SERVICE_NAME}/PredictStream"}

_REQUEST_ID: contextvars.ContextVar[str] = contextvars.ContextVar("m2occ_request_id", default="")
_TICKET: contextvars.ContextVar[Ticket | None] = contextvars.ContextVar("m2occ_ticket", default=None)


def _prefixed(exc: BaseException, prefix: str) -> BaseException:
    if prefix and hasattr(exc, "field"):
        exc.field = prefix + exc.field if exc.field else prefix.rstrip(".")
    return exc


# ---- interceptors ----------------------------------------------------------------------------------------
class ErrorsInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def _abort(self, context: grpc.aio.ServicerContext, exc: BaseException, route: str) -> str:
        rid = _REQUEST_ID.get()
        c = self.engine.report(exc, route, rid, grpc_client_identity(context), grpc_status=True)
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
        if handler is None:
            return handler
        route = "grpc:" + method.rsplit("/", 1)[1]
        if not method.startswith(OURS):
            return self._decode_guard(handler, route)
        md = dict(details.invocation_metadata or ())
        engine = self.engine
        inference = method in INFERENCE

        def finish(t: float, status: str) -> None:
            dt = time.perf_counter() - t
            engine.metrics.observe(route, status, dt)
            if inference:
                engine.record(status == "OK", dt)

        # Messages are decoded without raising (an undecodable one is a BadRequest of its own call, mapped below).
        des = tolerant_deserializer(handler.request_deserializer)
        streaming_in = handler.request_streaming

        def checked(request):
            return decoded_stream(request) if streaming_in else decoded(request)

        @contextlib.asynccontextmanager
        async def guarded(context):
            """The call's request id, its status and time observed, and an error aborted as its status."""
            _REQUEST_ID.set(wire.new_request_id(md.get("x-request-id", "")))
            t, status = time.perf_counter(), "OK"
            try:
                yield
            except Exception as exc:
                status = classify(exc).grpc.name
                await self._abort(context, exc, route)  # raises: the call ends with that status
            finally:
                finish(t, status)

        inner = behaviour(handler)
        if handler.response_streaming:
            async def stream(request, context):
                async with guarded(context):
                    async for item in inner(checked(request), context):
                        yield item

            return rebuild(handler, stream, deserializer=des)

        async def unary(request, context):
            async with guarded(context):
                return await inner(checked(request), context)

        return rebuild(handler, unary, deserializer=des)

    def _decode_guard(self, handler: grpc.RpcMethodHandler, route: str) -> grpc.RpcMethodHandler:
        """The library services (health, reflection): their behaviour unchanged, except that an undecodable
        message is INVALID_ARGUMENT (counted, logged at the bounded rate) instead of UNKNOWN + traceback."""
        des = tolerant_deserializer(handler.request_deserializer)
        if des is None:
            return handler
        inner = behaviour(handler)

        async def refuse(context, bad: Undecodable) -> None:
            self.engine.metrics.observe(route, grpc.StatusCode.INVALID_ARGUMENT.name, 0.0)
            await self._abort(context, bad.error(), route)

        async def checked_stream(requests, context):
            async for r in requests:
                if isinstance(r, Undecodable):
                    await refuse(context, r)  # abort raises inside the library's own loop
                yield r

        async def replies(result):
            # a library servicer may write its replies itself (grpc's aio health Watch: ``await context.write``)
            # instead of yielding them: a coroutine then, awaited, not iterated
            if inspect.isawaitable(result):
                await result
                return
            async for item in result:
                yield item

        if handler.request_streaming:
            if handler.response_streaming:
                async def stream_stream(requests, context):
                    async for item in replies(inner(checked_stream(requests, context), context)):
                        yield item

                return rebuild(handler, stream_stream, deserializer=des)

            async def stream_unary(requests, context):
                return await inner(checked_stream(requests, context), context)

            return rebuild(handler, stream_unary, deserializer=des)
        if handler.response_streaming:
            async def unary_stream(request, context):
                if isinstance(request, Undecodable):
                    await refuse(context, request)
                async for item in replies(inner(request, context)):
                    yield item

            return rebuild(handler, unary_stream, deserializer=des)

        async def unary_unary(request, context):
            if isinstance(request, Undecodable):
                await refuse(context, request)
            return await inner(request, context)

        return rebuild(handler, unary_unary, deserializer=des)


class AdmissionInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def intercept_service(self, continuation, details: grpc.HandlerCallDetails):
        handler = await continuation(details)
        if handler is None or details.method not in ADMITTED:
            return handler
        engine = self.engine
        # Decided on the call's headers: a refusal never deserializes (or even waits for) the request body.
        refusal = engine.refusal()
        if refusal is not None:
            return raising_handler(handler, refusal)
        inner = behaviour(handler)

        async def admitted(request, context):
            ticket = engine.admit(ready_checked=True)  # once the message is in (a call without one holds nothing)
            _TICKET.set(ticket)
            try:
                return await inner(request, context)
            finally:
                ticket.release_unless_submitted()

        return rebuild(handler, admitted)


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
                                      context.time_remaining(), grpc_client_identity(context))
        return wire.reply_proto(reply)

    async def PredictStream(self, request_iterator, context: grpc.aio.ServicerContext):
        i = 0
        async for request in request_iterator:
            try:
                ticket = self.engine.admit()
                reply = await self.engine.run(ticket, lambda r=request: wire.parse_proto(r), _REQUEST_ID.get(),
                                              context.time_remaining(), grpc_client_identity(context))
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
        return oip.ServerMetadataResponse(name=SERVER_NAME, version=SERVER_VERSION, extensions=wire.OIP_EXTENSIONS)

    async def ModelMetadata(self, request: oip.ModelMetadataRequest, context) -> oip.ModelMetadataResponse:
        meta = wire.oip_model_metadata(wire.oip_model(self.engine, request.name, request.version))
        T = oip.ModelMetadataResponse.TensorMetadata
        return oip.ModelMetadataResponse(name=meta["name"], versions=meta["versions"], platform=meta["platform"],
                                         inputs=[T(**t) for t in meta["inputs"]], outputs=[T(**t) for t in meta["outputs"]])

    async def ModelInfer(self, request: oip.ModelInferRequest, context) -> oip.ModelInferResponse:
        m = wire.oip_model(self.engine, request.model_name, request.model_version, admitted=True)
        reply = await self.engine.run(_ticket(), lambda: wire.parse_oip_grpc(m, request), _REQUEST_ID.get(),
                                      context.time_remaining(), grpc_client_identity(context))
        return wire.reply_oip_grpc(reply)


def grpc_options(st) -> list[tuple[str, int]]:
    """Channel arguments of the server (``st``: ``m2occ.service.settings.Settings``): message size limits, and the
    bounds on connections that the HTTP side has in ``m2occ.service.http_protocol`` (a connection must finish its
    handshake within the header timeout; idle connections close; old ones are asked to reconnect, with the
    drain time as grace; keepalive pings find dead peers). 0 in a setting means "never", as grpc-core has it
    (INT_MAX)."""
    def ms(seconds: float) -> int:
        return int(seconds * 1000) if seconds > 0 else 2**31 - 1

    return [
        ("grpc.max_receive_message_length", st.max_body_bytes),  # the REST body limit applies to messages too
        ("grpc.max_send_message_length", 64 * 1024 * 1024),
        ("grpc.server_handshake_timeout_ms", ms(st.http_header_timeout)),
        ("grpc.max_connection_idle_ms", ms(st.grpc_max_connection_idle_s)),
        ("grpc.max_connection_age_ms", ms(st.grpc_max_connection_age_s)),
        ("grpc.max_connection_age_grace_ms", ms(st.drain_seconds)),
        ("grpc.keepalive_time_ms", ms(st.grpc_keepalive_s)),
        ("grpc.keepalive_timeout_ms", 20_000),
        ("grpc.http2.min_ping_interval_without_data_ms", 10_000),  # clients may ping every 10 s, not flood
    ]


def create_grpc_server(engine: Engine, outer: list | None = None) -> tuple[grpc.aio.Server, health.aio.HealthServicer]:
    """The gRPC server; ``outer``: interceptors to run before ours (the tracing one, ``m2occ.service.tracing``)."""
    st = engine.settings
    server = grpc.aio.server(
        interceptors=[*(outer or []), ErrorsInterceptor(engine), AuthInterceptor(st.auth_token, st.allowed_clients),
                      AdmissionInterceptor(engine)],
        options=grpc_options(st))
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
