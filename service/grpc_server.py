"""gRPC front end (grpc.aio): ``m2occ.v1.OccupancyService`` + ``grpc.health.v1`` + server reflection.

Same engine, same error mapping as REST (``service.errors.classify``). Status details are
``"<field>: <message>"`` and the field is also sent as trailing metadata ``m2occ-field``. The bearer
token, when configured, is read from the ``authorization`` metadata ("Bearer <token>"); health and
reflection stay open. The gRPC deadline of a call is the request's deadline. ``PredictStream``
answers each request in order; a bad request ends the stream with its status, naming its index.
"""

from __future__ import annotations

import logging
import time

import grpc
from grpc_health.v1 import health, health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection
from m2occ.v1 import occupancy_pb2 as pb
from m2occ.v1 import occupancy_pb2_grpc as pb_grpc

from service.app import check_token
from service.errors import NotReady, classify
from service.inference import Engine
from service.schemas import model_info_proto, new_request_id, parse_proto, reply_to_proto

log = logging.getLogger("m2occ.service")
SERVICE_NAME = pb.DESCRIPTOR.services_by_name["OccupancyService"].full_name


class OccupancyServicer(pb_grpc.OccupancyServiceServicer):
    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    async def _abort(self, context: grpc.aio.ServicerContext, exc: BaseException, rid: str, prefix: str = "") -> None:
        c = classify(exc)
        field = prefix + c.field if c.field else prefix.rstrip(".")
        if c.http >= 500:
            log.exception("grpc request failed", extra={"request_id": rid}, exc_info=exc)
        md = [("m2occ-field", field), ("x-request-id", rid)]
        if c.http == 429:
            md.append(("retry-after", str(getattr(exc, "retry_after_s", 1))))
        context.set_trailing_metadata(tuple(md))
        await context.abort(c.grpc, f"{field}: {c.message}" if field else c.message)

    async def _one(self, request: pb.PredictRequest, context: grpc.aio.ServicerContext, prefix: str = "") -> pb.PredictResponse:
        md = dict(context.invocation_metadata() or ())
        rid = new_request_id(request.request_id or md.get("x-request-id", ""))
        t = time.perf_counter()
        ok = False
        try:
            check_token(self.engine.settings.auth_token, md.get("authorization"))
            remaining = context.time_remaining()
            mp = self.engine.settings.max_image_pixels
            reply = await self.engine.run(lambda: parse_proto(request, mp), rid, remaining)
            ok = True
            self.engine.metrics.requests.labels("grpc:Predict", "OK").inc()
            return reply_to_proto(reply)
        except Exception as exc:
            self.engine.metrics.requests.labels("grpc:Predict", classify(exc).grpc.name).inc()
            await self._abort(context, exc, rid, prefix)
            raise  # abort raises; this line is not reached
        finally:
            dt = time.perf_counter() - t
            self.engine.record(ok, dt)
            self.engine.metrics.latency.labels("grpc:Predict").observe(dt)

    async def Predict(self, request: pb.PredictRequest, context: grpc.aio.ServicerContext) -> pb.PredictResponse:
        return await self._one(request, context)

    async def PredictStream(self, request_iterator, context: grpc.aio.ServicerContext):
        i = 0
        async for request in request_iterator:
            yield await self._one(request, context, prefix=f"requests[{i}].")
            i += 1

    async def GetModelInfo(self, request: pb.GetModelInfoRequest, context: grpc.aio.ServicerContext) -> pb.ModelInfo:
        md = dict(context.invocation_metadata() or ())
        try:
            check_token(self.engine.settings.auth_token, md.get("authorization"))
            if not self.engine.ready:
                raise NotReady("the model is still loading")
        except Exception as exc:
            await self._abort(context, exc, new_request_id(""))
        return model_info_proto(self.engine.model_info)


def create_grpc_server(engine: Engine) -> tuple[grpc.aio.Server, health.aio.HealthServicer]:
    # The body limit of REST applies to gRPC messages too (bigger ones get RESOURCE_EXHAUSTED).
    server = grpc.aio.server(options=[("grpc.max_receive_message_length", engine.settings.max_body_bytes),
                                      ("grpc.max_send_message_length", 64 * 1024 * 1024)])
    pb_grpc.add_OccupancyServiceServicer_to_server(OccupancyServicer(engine), server)
    health_servicer = health.aio.HealthServicer()
    health_pb2_grpc.add_HealthServicer_to_server(health_servicer, server)
    reflection.enable_server_reflection(
        (SERVICE_NAME, health_pb2.DESCRIPTOR.services_by_name["Health"].full_name, reflection.SERVICE_NAME), server
    )
    return server, health_servicer


async def set_serving(health_servicer: health.aio.HealthServicer, serving: bool) -> None:
    status = health_pb2.HealthCheckResponse.SERVING if serving else health_pb2.HealthCheckResponse.NOT_SERVING
    for name in ("", SERVICE_NAME):
        await health_servicer.set(name, status)
