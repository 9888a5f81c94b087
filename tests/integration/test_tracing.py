"""OpenTelemetry traces end to end: a real ``m2occ serve`` exports OTLP to a real OTLP/gRPC receiver (the
collector's TraceService from ``opentelemetry-proto``, run here on 127.0.0.1); the SDK sends the caller's
``traceparent``; the request's Zenoh frame event names the trace."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import zenoh
from opentelemetry import trace
from opentelemetry.trace import NonRecordingSpan, SpanContext, TraceFlags

import m2occ.monitor
from m2occ.client import Client, request_from_folder
from m2occ.fleet.zenoh import zenoh_config
from m2occ.monitor.aggregate import FleetState, Thresholds
from m2occ.proto.keys import TRACE_ID
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Server, free_port, otlp_value, start_otlp_receiver, wait_for

pytestmark = pytest.mark.timeout(300)

STAGES = ["parse", "decode", "admission wait", "preprocess", "forward", "postprocess", "encode"]
SERVER_KIND = 2  # opentelemetry.proto.trace.v1.Span.SPAN_KIND_SERVER


def _attrs(span) -> dict:
    return {a.key: otlp_value(a.value) for a in span.attributes}


@pytest.fixture(scope="module")
def receiver():
    rec, server, port = start_otlp_receiver()
    yield rec, port
    server.stop(0)


@pytest.fixture(scope="module")
def traced(tiny_ckpt, receiver):
    _, port = receiver
    zport = free_port()
    env = {"OTEL_EXPORTER_OTLP_ENDPOINT": f"http://127.0.0.1:{port}", "OTEL_EXPORTER_OTLP_INSECURE": "true",
           "OTEL_BSP_SCHEDULE_DELAY": "50", "OTEL_SERVICE_NAME": "m2occ-test"}
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{zport}", "--instance", "svc-tr", zenoh=True,
                env=env) as s:
        yield s, zport


@pytest.fixture(scope="module")
def back_request():
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    return request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-tr", frame_id="frame-tr")


def _call_in_trace(fn, trace_id: int, span_id: int):
    """``fn()`` inside a caller's span (as an instrumented application would have one): the SDK sends it."""
    ctx = SpanContext(trace_id=trace_id, span_id=span_id, is_remote=False, trace_flags=TraceFlags(TraceFlags.SAMPLED))
    with trace.use_span(NonRecordingSpan(ctx)):
        return fn()


def _check_trace(spans: list, span_id: int, server_name: str) -> None:
    by_name = {s.name: s for s in spans}
    server = next(s for s in spans if s.kind == SERVER_KIND)
    assert server.name == server_name
    assert server.parent_span_id == span_id.to_bytes(8, "big")  # joined the caller's trace, under its span
    for name in [*STAGES, "event publish"]:
        assert name in by_name, (name, sorted(by_name))
        assert by_name[name].parent_span_id == server.span_id, name
    starts = [by_name[n].start_time_unix_nano for n in STAGES]
    assert starts == sorted(starts)  # the stages in the order they ran
    assert server.start_time_unix_nano <= starts[0] and by_name["encode"].end_time_unix_nano <= server.end_time_unix_nano
    a = _attrs(server)
    assert a["m2occ.views.missing"] == ["CAM_BACK"] and a["m2occ.views.reconstructed"] == ["CAM_BACK"]
    assert "CAM_FRONT" in a["m2occ.views.present"] and a["m2occ.vehicle_id"] == "veh-tr"
    assert a["m2occ.runtime"] == "eager" and a["m2occ.precision"] == "fp32" and a["m2occ.model"]
    # the put of the frame-stream batch that carries this request's record
    assert _attrs(by_name["event publish"])["messaging.destination.name"].startswith("m2occ/fleet/frames/")
    for s in spans:  # no image data, no token, no header in any span
        for key, value in _attrs(s).items():
            assert len(str(value)) < 512, key
            assert "Bearer" not in str(value) and "authorization" not in key.lower()


@pytest.mark.parametrize("transport", ["rest", "grpc"])
def test_a_request_is_one_trace_from_the_callers_span_to_its_zenoh_event(traced, receiver, back_request, transport):
    s, zport = traced
    rec, _ = receiver
    trace_id, span_id = (0x5EED << 64) + (1 if transport == "rest" else 2), 0xC0FFEE + len(transport)
    frames: list = []
    sub_session = zenoh.open(zenoh_config("peer", [f"tcp/127.0.0.1:{zport}"], []))
    sub = sub_session.declare_subscriber("m2occ/fleet/veh-tr/views", lambda x: frames.append(json.loads(x.payload.to_string())))
    try:
        kw = {"grpc": s.grpc_target} if transport == "grpc" else {"url": s.url}
        with Client(**kw) as c:
            c.predict(back_request)  # until our subscription has reached the service
            wait_for(lambda: bool(frames), 15)
            frames.clear()
            _call_in_trace(lambda: c.predict(back_request), trace_id, span_id)
        wait_for(lambda: any(f.get(TRACE_ID) == f"{trace_id:032x}" for f in frames), 15)
        # every span in: the stages end (and may be exported) before the server span, which ends with the response
        wait_for(lambda: {"event publish", *STAGES} <= {x.name for x in rec.of_trace(trace_id)}
                 and any(x.kind == SERVER_KIND for x in rec.of_trace(trace_id)), 20)
        name = "POST /v1/occupancy" if transport == "rest" else "/m2occ.v1.OccupancyService/Predict"
        _check_trace(rec.of_trace(trace_id), span_id, name)
        with rec.lock:
            resource = next(r for r, sp in rec.spans if sp.trace_id == trace_id.to_bytes(16, "big"))
        assert resource["service.name"] == "m2occ-test" and resource["service.instance.id"] == "svc-tr"
    finally:
        sub.undeclare()
        sub_session.close()


def test_the_monitor_lists_a_dropout_with_its_trace():
    state = FleetState(Thresholds())
    event = {"vehicle": "veh-tr", "frame_id": "f1", "missing": ["CAM_BACK"], "reconstructed": ["CAM_BACK"],
             "request_id": "r1", TRACE_ID: "ab" * 16}
    state.on_batch({"instance": "svc-tr", "boot": "b", "partition": 0, "seq": 0, "frames": [event]}, now=1.0)
    recent = state.snapshot()["recent"][0]
    assert recent[TRACE_ID] == "ab" * 16 and recent["request_id"] == "r1"
    page = (Path(m2occ.monitor.__file__).parent / "index.html").read_text()
    assert "e.trace_id" in page  # the page's recent-events table shows it


def test_a_request_without_a_callers_span_starts_its_own_trace(traced, receiver, back_request):
    s, _ = traced
    rec, _ = receiver
    before = {sp.trace_id for _, sp in rec.spans}
    with Client(s.url) as c:
        c.predict(back_request)
    wait_for(lambda: any(sp.kind == SERVER_KIND and sp.trace_id not in before and not sp.parent_span_id
                         for _, sp in list(rec.spans)), 20)


def test_probes_and_scrapes_are_not_traced(traced, receiver):
    s, _ = traced
    rec, _ = receiver
    import httpx

    for path in ("/healthz", "/readyz", "/metrics"):
        assert httpx.get(s.url + path).status_code == 200
    with Client(s.url) as c:  # a request after them: once its spans are in, theirs would be too
        c.model_info()
    wait_for(lambda: any(sp.name == "GET /v1/model" for _, sp in list(rec.spans)), 20)
    assert not [sp.name for _, sp in rec.spans if any(p in sp.name for p in ("healthz", "readyz", "metrics"))]
