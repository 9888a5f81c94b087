"""Client retries: one policy for REST (tenacity, in the SDK) and gRPC (grpc-core's retryPolicy).

Retried: the server is overloaded or unavailable (``Overloaded``: 429 / RESOURCE_EXHAUSTED;
``Unavailable``: 503 / UNAVAILABLE / connection refused). Wait before attempt n+1: full jitter over
``min(max_backoff_s, initial_backoff_s * multiplier**n)``, and never less than the server's
Retry-After (REST; gRPC servers send ``grpc-retry-pushback-ms``, which grpc-core honours). A
Retry-After is itself spread over up to 25 % past it: clients refused at the same moment would
otherwise all return at the same moment (a herd that overflows the queue, then leaves it idle).
"""

from __future__ import annotations

import json
import random
import socket
from collections.abc import Sequence
from dataclasses import dataclass

from tenacity import AsyncRetrying, RetryCallState, Retrying, retry_if_exception_type, stop_after_attempt

from m2occ_client.errors import Overloaded, Unavailable

RETRYABLE = (Overloaded, Unavailable)
GRPC_SERVICES = ("m2occ.v1.OccupancyService", "inference.GRPCInferenceService")
_GRPC_MAX_ATTEMPTS = 5  # grpc-core caps maxAttempts at 5


@dataclass(frozen=True)
class RetryPolicy:
    """``attempts`` counts the first try (1 = no retries)."""

    attempts: int = 5
    initial_backoff_s: float = 0.1
    max_backoff_s: float = 5.0
    multiplier: float = 2.0

    def __post_init__(self) -> None:
        if self.attempts < 1:
            raise ValueError("attempts must be >= 1")
        if not 0 < self.initial_backoff_s <= self.max_backoff_s:
            raise ValueError("need 0 < initial_backoff_s <= max_backoff_s")

    def backoff(self, retry_number: int, retry_after_s: float = 0.0) -> float:
        """Seconds to wait before retry ``retry_number`` (0 = the first retry)."""
        cap = min(self.max_backoff_s, self.initial_backoff_s * self.multiplier**retry_number)
        return max(random.uniform(0.0, cap), retry_after_s * random.uniform(1.0, 1.25))


DEFAULT_RETRY = RetryPolicy()
SCORING_RETRY = RetryPolicy(attempts=8, max_backoff_s=10.0)  # batch jobs: patient, a failed sample is costly


def _wait(policy: RetryPolicy):
    def wait(state: RetryCallState) -> float:
        exc = state.outcome.exception() if state.outcome else None
        return policy.backoff(state.attempt_number - 1, float(getattr(exc, "retry_after_s", 0.0) or 0.0))

    return wait


def retrying(policy: RetryPolicy | None) -> Retrying:
    """``for attempt in retrying(p): with attempt: ...`` (one attempt when ``policy`` is None)."""
    p = policy or RetryPolicy(attempts=1)
    return Retrying(stop=stop_after_attempt(p.attempts), wait=_wait(p), retry=retry_if_exception_type(RETRYABLE),
                    reraise=True)


def async_retrying(policy: RetryPolicy | None) -> AsyncRetrying:
    p = policy or RetryPolicy(attempts=1)
    return AsyncRetrying(stop=stop_after_attempt(p.attempts), wait=_wait(p), retry=retry_if_exception_type(RETRYABLE),
                         reraise=True)


def grpc_service_config(policy: RetryPolicy) -> dict:
    return {"methodConfig": [{
        "name": [{"service": s} for s in GRPC_SERVICES],
        "retryPolicy": {
            "maxAttempts": min(policy.attempts, _GRPC_MAX_ATTEMPTS),
            "initialBackoff": f"{policy.initial_backoff_s}s",
            "maxBackoff": f"{policy.max_backoff_s}s",
            "backoffMultiplier": policy.multiplier,
            "retryableStatusCodes": ["RESOURCE_EXHAUSTED", "UNAVAILABLE"],
        },
    }]}


BALANCED = {"loadBalancingConfig": [{"round_robin": {}}],
            # grpc-core asks each address's grpc.health.v1 service and sends calls only to SERVING ones (a draining
            # or loading instance says NOT_SERVING)
            "healthCheckConfig": {"serviceName": GRPC_SERVICES[0]}}


def grpc_channel_options(policy: RetryPolicy | None, balanced: bool = False) -> list[tuple[str, object]]:
    """Channel options: the retry service config, retry buffers big enough for camera frames, and with ``balanced``
    (several addresses) grpc-core's ``round_robin`` over the healthy ones: calls, not the connection, are spread."""
    config: dict = dict(BALANCED) if balanced else {}
    if policy is None or policy.attempts <= 1:
        opts: list[tuple[str, object]] = [("grpc.enable_retries", 0)]
    else:
        config.update(grpc_service_config(policy))
        opts = [
            ("grpc.enable_retries", 1),
            # grpc-core only retries a call whose messages fit its retry buffer (256 KiB by default): six JPEGs do not.
            ("grpc.per_rpc_retry_buffer_size", 64 * 1024 * 1024),
            ("grpc.retry_buffer_size", 256 * 1024 * 1024),
        ]
    if config:
        opts.append(("grpc.service_config", json.dumps(config)))
    return opts


def grpc_target(targets: str | Sequence[str]) -> tuple[str, bool]:
    """(the channel's target, whether to balance) for ``targets``: one ``host:port``; several, as a list or
    comma-separated (each host resolved to its IPv4 address: one ``ipv4:`` target, round robin over them); or a
    name grpc-core resolves to several addresses (``dns:///m2occ-headless.ns.svc:50051``, a Kubernetes headless
    Service: round robin over its pods)."""
    items = [t.strip() for t in (targets.split(",") if isinstance(targets, str) else targets) if t.strip()]
    if not items:
        raise ValueError("grpc: give host:port, several of them, or dns:///name:port")
    if len(items) == 1:
        return items[0], items[0].startswith("dns:")
    addrs = []
    for t in items:
        host, sep, port = t.rpartition(":")
        if not sep or not port.isdigit():
            raise ValueError(f"grpc: {t!r} is not host:port")
        addrs.append(f"{socket.gethostbyname(host)}:{port}")
    return "ipv4:" + ",".join(addrs), True
