"""When the service traces: the standard OTEL_* variables decide (m2occ.service.tracing)."""

import pytest

from m2occ.service.tracing import TracingError, enabled_by_env, setup


@pytest.mark.parametrize(("env", "on"), [
    ({}, False),
    ({"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:4317"}, True),
    ({"OTEL_EXPORTER_OTLP_TRACES_ENDPOINT": "http://127.0.0.1:4317"}, True),
    ({"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:4317", "OTEL_SDK_DISABLED": "true"}, False),
    ({"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:4317", "OTEL_TRACES_EXPORTER": "none"}, False),
    ({"OTEL_SERVICE_NAME": "x"}, False),  # a name is not an endpoint
])
def test_tracing_is_on_only_with_an_endpoint_and_not_disabled(env, on):
    assert enabled_by_env(env) is on
    tracing = setup("inst", env)
    assert (tracing.provider is not None) is on and (tracing.tracer is not None) is on
    tracing.shutdown()


def test_an_unsupported_protocol_is_refused_naming_the_variable():
    with pytest.raises(TracingError, match="OTEL_EXPORTER_OTLP_PROTOCOL: 'http/protobuf'"):
        setup("inst", {"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:4318", "OTEL_EXPORTER_OTLP_PROTOCOL": "http/protobuf"})


def test_the_sdk_sends_the_callers_span_and_nothing_without_one_or_without_opentelemetry():
    import subprocess
    import sys

    from opentelemetry import trace
    from opentelemetry.trace import NonRecordingSpan, SpanContext, TraceFlags

    from m2occ.client.client import trace_context

    assert trace_context() == {}  # no active span: nothing to join
    ctx = SpanContext(trace_id=0xABC, span_id=0xDEF, is_remote=False, trace_flags=TraceFlags(TraceFlags.SAMPLED))
    with trace.use_span(NonRecordingSpan(ctx)):
        assert trace_context()["traceparent"] == f"00-{0xABC:032x}-{0xDEF:016x}-01"
    code = ("import sys; sys.modules['opentelemetry'] = None; from m2occ.client.client import trace_context; "
            "assert trace_context() == {}")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_the_operators_resource_attributes_win_over_our_defaults(monkeypatch):
    env = {"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:4317"}
    monkeypatch.setenv("OTEL_RESOURCE_ATTRIBUTES", "service.name=fleet-a,deployment.environment=prod")
    tracing = setup("inst-1", env)
    attrs = tracing.provider.resource.attributes
    assert attrs["service.name"] == "fleet-a" and attrs["deployment.environment"] == "prod"
    assert attrs["service.instance.id"] == "inst-1"
    tracing.shutdown()
    monkeypatch.delenv("OTEL_RESOURCE_ATTRIBUTES")
    tracing = setup("inst-1", env)
    assert tracing.provider.resource.attributes["service.name"] == "m2occ-serve"
    tracing.shutdown()
