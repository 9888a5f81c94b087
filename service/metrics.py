"""Prometheus metrics of one service instance (its own registry, so several servers can share a process).

``observe`` is the one place a finished request is counted, for REST (``m2occ.service.app``'s middleware)
and gRPC (``m2occ.service.grpc_server``'s interceptor) alike: route (``/v1/occupancy``, ``grpc:Predict``),
status (HTTP code or gRPC status name) and latency.
"""

from __future__ import annotations

from collections.abc import Callable

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest

REJECT_REASONS = ("overloaded", "deadline", "too_large")  # m2occ_rejected_total's reasons
LATENCY_BUCKETS = (0.01, 0.025, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.5, 5.0, 10.0)


class Metrics:
    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        r = self.registry
        self.requests = Counter("m2occ_requests_total", "Requests by route and status", ["route", "status"],
                                registry=r)
        self.latency = Histogram("m2occ_request_latency_seconds", "End-to-end request latency", ["route"],
                                 buckets=LATENCY_BUCKETS, registry=r)
        self.inference = Histogram("m2occ_inference_seconds", "Model inference time per frame",
                                   buckets=LATENCY_BUCKETS, registry=r)
        self.queue_depth = Gauge("m2occ_queue_depth", "Requests admitted and not finished", registry=r)
        # 1 while the instance takes new work (model loaded, not draining); the engine binds it (``bind_ready``)
        self.ready = Gauge("m2occ_ready", "1 while the instance is ready for new requests, else 0", registry=r)
        # 1 for the model this instance serves, labelled with what runs it (set once loaded; the dashboard's
        # "runtime in use")
        self.model_info = Gauge("m2occ_model_info", "The served model and the runtime and precision it runs in",
                                ["model", "variant", "runtime", "precision"], registry=r)
        self.missing = Counter("m2occ_missing_views_total", "Missing views by camera", ["camera"], registry=r)
        self.reconstructed = Counter("m2occ_reconstructed_views_total", "Views reconstructed by MMR", ["camera"],
                                     registry=r)
        self.rejected = Counter("m2occ_rejected_total", "Requests refused before inference", ["reason"], registry=r)
        for reason in REJECT_REASONS:  # every series from the start, at 0: a rate over it is 0, not "no data"
            self.rejected.labels(reason)
        self.body_bytes = Counter("m2occ_request_body_bytes_total", "Request body bytes the server read", ["route"],
                                  registry=r)
        self.events_published = Counter("m2occ_events_published_total", "Zenoh events published", registry=r)
        self.ros2_dropped = Counter("m2occ_ros2_dropped_total", "ROS 2 diagnostics not sent (no router or peer)",
                                    registry=r)
        self.http_timeouts = Counter("m2occ_http_read_timeouts_total",
                                     "HTTP connections closed for not sending headers or body in time", ["phase"],
                                     registry=r)
        self.events_dropped = Counter(
            "m2occ_events_dropped_total",
            "Zenoh events certainly lost (queue full, no session, or pushed out of a cache while disconnected)",
            registry=r)

        # the live Foxglove viewer (m2occ.service.foxglove_live): frames per viewer sent or dropped (a full viewer
        # queue drops its oldest), and the viewers connected
        self.foxglove_frames = Counter("m2occ_foxglove_frames_total", "Frames for Foxglove viewers, per viewer",
                                       ["outcome"], registry=r)
        for outcome in ("sent", "dropped"):
            self.foxglove_frames.labels(outcome)
        self.foxglove_viewers = Gauge("m2occ_foxglove_viewers", "Foxglove viewers connected", registry=r)

    def bind_ready(self, ready: Callable[[], bool]) -> None:
        """``m2occ_ready`` reads ``ready()`` at every scrape."""
        self.ready.set_function(lambda: float(ready()))

    def observe(self, route: str, status: str, seconds: float) -> None:
        self.requests.labels(route, status).inc()
        self.latency.labels(route).observe(seconds)

    def render(self) -> bytes:
        return generate_latest(self.registry)

    def reject(self, reason: str) -> None:
        """Count one request refused before inference, for one of ``REJECT_REASONS`` (the one list of them)."""
        assert reason in REJECT_REASONS, f"unknown refusal reason {reason!r}"
        self.rejected.labels(reason).inc()
