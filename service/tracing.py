"""OpenTelemetry traces of the service: off unless an OTLP endpoint is configured by the standard variables.

On when ``OTEL_EXPORTER_OTLP_TRACES_ENDPOINT`` or ``OTEL_EXPORTER_OTLP_ENDPOINT`` is set (and neither
``OTEL_SDK_DISABLED=true`` nor ``OTEL_TRACES_EXPORTER=none``); every other ``OTEL_*`` variable (headers, TLS,
timeout, ``OTEL_SERVICE_NAME``, ``OTEL_RESOURCE_ATTRIBUTES``, ``OTEL_TRACES_SAMPLER``, the batch processor's
``OTEL_BSP_*``) is read by the SDK itself. The resource defaults to service.name ``m2occ-serve``, the server's
version and its instance id; what the operator sets wins. Export is OTLP over gRPC (``OTEL_EXPORTER_OTLP_PROTOCOL`` other than
``grpc`` is refused at start-up with one line, not silently ignored).

What a trace holds, per request (REST through the FastAPI instrumentation, gRPC through its aio server
interceptor; both accept a client's W3C ``traceparent``):

* the server span (``POST /v1/occupancy``, ``/m2occ.v1.OccupancyService/Predict``, ...) with attributes
  ``m2occ.model``, ``m2occ.runtime``, ``m2occ.precision``, ``m2occ.vehicle_id``, ``m2occ.frame_id``,
  ``m2occ.request_id`` and ``m2occ.views.present`` / ``missing`` / ``reconstructed`` (camera names);
* its children, in order: ``parse``, ``decode`` (the images), ``admission wait`` (admitted, waiting for the
  inference thread), ``preprocess``, ``forward``, ``postprocess``, ``encode`` (the grid), and ``event publish``
  (the Zenoh put of the frame / views event, on the publisher thread, often after the server span ended).

Never in a span: image bytes, tokens or headers (the instrumentations capture no header unless the
``OTEL_INSTRUMENTATION_HTTP_CAPTURE_HEADERS_*`` variables ask, and ``authorization`` is always sanitised).
The stage spans are written from the stage timestamps once the inference is done (one call per span), so
the request path pays nothing for them while it runs; with tracing off ``Engine.tracer`` is None and the
engine skips all of it.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from m2occ.proto.vocab import PRESENT

log = logging.getLogger("m2occ.service")

TRACER_NAME = "m2occ.service"
EXCLUDED_URLS = "healthz,readyz,metrics"  # probes and scrapes: one per second each, nobody follows them


class TracingError(ValueError):
    """A tracing setting the service cannot honour (one line at start-up)."""


def enabled_by_env(env: Mapping[str, str] = os.environ) -> bool:
    """Whether the ``OTEL_*`` variables ask for traces (an endpoint, not disabled)."""
    if env.get("OTEL_SDK_DISABLED", "").strip().lower() == "true":
        return False
    if env.get("OTEL_TRACES_EXPORTER", "otlp").strip().lower() == "none":
        return False
    return bool(env.get("OTEL_EXPORTER_OTLP_TRACES_ENDPOINT") or env.get("OTEL_EXPORTER_OTLP_ENDPOINT"))


@dataclass
class Tracing:
    """The service's tracer provider (None: tracing off) and what it instruments."""

    provider: Any = None  # opentelemetry.sdk.trace.TracerProvider

    @property
    def tracer(self) -> Any:
        return self.provider.get_tracer(TRACER_NAME) if self.provider is not None else None

    def instrument_app(self, app: Any) -> None:
        if self.provider is None:
            return
        from opentelemetry.instrumentation.fastapi import FastAPIInstrumentor

        FastAPIInstrumentor.instrument_app(app, tracer_provider=self.provider, excluded_urls=EXCLUDED_URLS,
                                           exclude_spans=["receive", "send"])

    def grpc_interceptors(self) -> list:
        """The OTel aio server interceptor, to run outermost (so refusals and errors are traced too)."""
        if self.provider is None:
            return []
        from opentelemetry.instrumentation.grpc import aio_server_interceptor

        return [aio_server_interceptor(tracer_provider=self.provider)]

    def shutdown(self) -> None:
        """Flush what is batched (bounded by the exporter's timeout) and stop."""
        if self.provider is not None:
            self.provider.shutdown()


def setup(instance: str, env: Mapping[str, str] = os.environ) -> Tracing:
    """``Tracing`` from the ``OTEL_*`` variables; off (``Tracing()``) unless an endpoint is configured."""
    if not enabled_by_env(env):
        return Tracing()
    protocol = (env.get("OTEL_EXPORTER_OTLP_TRACES_PROTOCOL") or env.get("OTEL_EXPORTER_OTLP_PROTOCOL") or "grpc")
    if protocol.strip().lower() != "grpc":
        raise TracingError(f"OTEL_EXPORTER_OTLP_PROTOCOL: {protocol!r} is not supported; this service exports "
                           "OTLP over gRPC (unset it or set it to grpc)")
    from opentelemetry.exporter.otlp.proto.grpc.trace_exporter import OTLPSpanExporter
    from opentelemetry.sdk.resources import OTELResourceDetector, Resource
    from opentelemetry.sdk.trace import TracerProvider
    from opentelemetry.sdk.trace.export import BatchSpanProcessor

    from m2occ.service import SERVER_VERSION

    # Our defaults, then what the operator set (OTEL_RESOURCE_ATTRIBUTES, OTEL_SERVICE_NAME) over them: merge's
    # argument wins, and Resource.create would otherwise let our defaults override the operator's.
    ours = Resource({"service.name": "m2occ-serve", "service.version": SERVER_VERSION, "service.instance.id": instance})
    resource = Resource.create(ours.merge(OTELResourceDetector().detect()).attributes)
    provider = TracerProvider(resource=resource)
    provider.add_span_processor(BatchSpanProcessor(OTLPSpanExporter()))
    log.info("tracing on", extra={"endpoint": env.get("OTEL_EXPORTER_OTLP_TRACES_ENDPOINT")
                                  or env.get("OTEL_EXPORTER_OTLP_ENDPOINT")})
    return Tracing(provider)


def trace_id_hex(span_context: Any) -> str:
    """The W3C trace id (32 lowercase hex) of a valid span context, else ''."""
    return format(span_context.trace_id, "032x") if span_context is not None and span_context.is_valid else ""


# The stage spans between the boundaries ``Engine`` records: (name, index of its start, index of its end) in
# [prepare start, parsed, decoded, inference thread took it, predicted, encoded]; preprocess / forward /
# postprocess split [3, 4] by the predictor's own timings.
_STAGES = (("parse", 0, 1), ("decode", 1, 2), ("admission wait", 2, 3))


def write_request_spans(tracer: Any, parent: Any, reply: Any, perf_stamps: list[float]) -> str:
    """The stage spans of one request under ``parent`` (an OTel context) and the request's attributes on the
    server span; returns the trace id (hex). ``perf_stamps``: the six boundaries above, ``time.perf_counter``."""
    from opentelemetry import trace

    assert len(perf_stamps) == 6, perf_stamps
    # ``time.perf_counter`` (what the engine times its stages with) to ns since the epoch (what spans carry),
    # taken now: the wall clock is slewed or stepped by NTP against the monotonic one, and an offset taken once at
    # import drifts (20 ms seen on a CI machine, which put the stages before their own server span).
    epoch_ns = time.time_ns() - round(time.perf_counter() * 1e9)
    stamps = [epoch_ns + round(s * 1e9) for s in perf_stamps]
    server = trace.get_current_span(parent)
    pred, model = reply.prediction, reply.model
    present = [v.name for v in pred.views if v.status == PRESENT]
    server.set_attributes({
        "m2occ.model": model.get("name", ""), "m2occ.runtime": model.get("runtime", ""),
        "m2occ.precision": model.get("precision", ""), "m2occ.request_id": reply.request_id,
        "m2occ.vehicle_id": reply.request.vehicle_id, "m2occ.frame_id": reply.request.frame_id,
        "m2occ.views.present": present, "m2occ.views.missing": pred.missing,
        "m2occ.views.reconstructed": pred.reconstructed,
    })

    def span(name: str, start: int, end: int) -> None:
        tracer.start_span(name, context=parent, start_time=start).end(end_time=max(start, end))

    for name, a, b in _STAGES:
        span(name, stamps[a], stamps[b])
    t = stamps[3]
    for name, key in (("preprocess", "preprocess"), ("forward", "inference"), ("postprocess", "postprocess")):
        d = int(pred.timings.get(key, 0.0) * 1e6)
        span(name, t, min(t + d, stamps[4]))
        t = min(t + d, stamps[4])
    span("encode", stamps[4], stamps[5])
    return trace_id_hex(server.get_span_context())


def publish_span(tracer: Any, parent: Any, key: str) -> Any:
    """A context manager: the ``event publish`` span of one Zenoh put, child of the request's server span."""
    return tracer.start_as_current_span("event publish", context=parent,
                                        attributes={"messaging.system": "zenoh", "messaging.destination.name": key})
