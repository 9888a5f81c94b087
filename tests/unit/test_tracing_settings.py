"""When the service traces: the standard OTEL_* variables decide (service.tracing)."""

import pytest

from service.tracing import TracingError, enabled_by_env, setup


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
