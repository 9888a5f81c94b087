"""Client retries: one policy for REST (tenacity, in the SDK) and gRPC (grpc-core's retryPolicy).

Retried: the server is overloaded or unavailable (``Overloaded``: 429 / RESOURCE_EXHAUSTED;
``Unavailable``: 503 / UNAVAILABLE / connection refused). Wait before attempt n+1: full jitter over
``min(max_backoff_s, initial_backoff_s * multiplier**n)``, and never less than the server's
Retry-After (REST; gRPC servers send ``grpc-retry-pushback-ms``, which grpc-core honours). A
Retry-After is itself spread over up to 25 % past it: clients refused at the same moment would
otherwise all return at the same moment (a herd that overflows the queue, then leaves it idle).
"""

from __future__ import annotations

import ipaddress
import json
import random
import socket
from collections.abc import Sequence
from dataclasses import dataclass

from tenacity import AsyncRetrying, RetryCallState, Retrying, retry_if_exception_type, stop_after_attempt

from m2occ.client.errors import Overloaded, Unavailable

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


# Target schemes grpc-core resolves itself (its naming doc): passed through unchanged.
GRPC_SCHEMES = ("ipv4:", "ipv6:", "dns:", "unix:", "unix-abstract:", "vsock:")
# what every --grpc flag takes (m2occ predict, fleet-sim): the forms grpc_target accepts
GRPC_HELP = ("gRPC instead of REST: host:port; several, comma-separated (each call balanced over them); or a grpc-core "
             "target: dns:///name:port (re-resolved, e.g. a Kubernetes headless Service), ipv4:a:port,b:port, "
             "ipv6:[a]:port, unix:PATH")


def grpc_target(targets: str | Sequence[str]) -> tuple[str, bool]:
    """(the channel's target, whether to balance) for ``targets``.

    * a target in grpc-core's own syntax (``ipv4:127.0.0.1:A,127.0.0.1:B``, ``ipv6:[::1]:A,[::1]:B``,
      ``dns:///m2occ-headless.ns.svc:50051``, ``unix:/run/m2occ.sock``): passed through unchanged, balanced when it
      can name several addresses (an address list, or a DNS name: a Kubernetes headless Service's pods);
    * one ``host:port``: as it is (grpc-core resolves the name, to IPv4 and IPv6 alike);
    * several, as a list or comma-separated ``host:port``: one ``ipv4:`` or ``ipv6:`` address list, round robin over
      them. Literal addresses are kept; a name is resolved once, here (``dns:///name:port`` re-resolves). grpc-core's
      address lists hold one family, so a list mixing IPv4 and IPv6 is refused.

    * a list of grpc-core targets (``["dns:///a:50051", "ipv4:10.0.0.6:50051"]``): their addresses as one list, as
      above (each ``dns:`` name resolved once, here; a ``unix:`` target cannot join a list).

    A target that is none of these raises ``ValueError`` naming it (never a socket error)."""
    if not isinstance(targets, str):
        targets = [t for item in targets for t in _addresses_of(item)] if len(targets) > 1 else list(targets)
        if len(targets) == 1:
            targets = targets[0]
    if isinstance(targets, str) and targets.strip().startswith(GRPC_SCHEMES):
        target = targets.strip()
        scheme, _, rest = target.partition(":")
        if scheme in ("ipv4", "ipv6"):
            addrs = [a.strip() for a in rest.split(",")]
            for a in addrs:
                _literal(a, scheme, target)
            return target, len(addrs) > 1
        if not rest.strip("/"):
            raise ValueError(f"grpc: {target!r} names no address")
        return target, scheme == "dns"
    items = [t.strip() for t in (targets.split(",") if isinstance(targets, str) else targets) if t.strip()]
    if not items:
        raise ValueError("grpc: give host:port, several of them, or a grpc-core target (ipv4:, ipv6:, dns:, unix:)")
    for t in items:
        _host_port(t)
    if len(items) == 1:
        return items[0], False
    resolved = [_address(t) for t in items]
    families = {fam for fam, _ in resolved}
    if len(families) > 1:
        raise ValueError(f"grpc: {','.join(items)!r} mixes IPv4 and IPv6 addresses; grpc-core balances over one family")
    return f"{families.pop()}:" + ",".join(a for _, a in resolved), True


def _addresses_of(item: str) -> list[str]:
    """The ``host:port`` entries one member of a list of targets stands for: itself, an ``ipv4:``/``ipv6:`` list's
    addresses, or a ``dns:`` target's name (``dns:host:port``, ``dns:///host:port``, ``dns://authority/host:port``)."""
    item = item.strip()
    if not item.startswith(GRPC_SCHEMES):
        return [item]
    scheme, _, rest = item.partition(":")
    if scheme in ("ipv4", "ipv6"):
        addrs = [a.strip() for a in rest.split(",")]
        for a in addrs:
            _literal(a, scheme, item)
        return addrs
    if scheme == "dns":
        name = rest.split("/", 3)[-1] if rest.startswith("//") else rest
        if not name:
            raise ValueError(f"grpc: {item!r} names no address")
        return [name]
    raise ValueError(f"grpc: {item!r}: a {scheme}: target cannot be balanced with others; give it alone")


def _host_port(target: str) -> tuple[str, int]:
    """(host, port) of ``host:port`` or ``[v6]:port``; ``ValueError`` naming ``target`` otherwise."""
    host, sep, port = target.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"grpc: {target!r} is not host:port")
    if host.startswith("[") != host.endswith("]"):
        raise ValueError(f"grpc: {target!r} is not host:port")
    return host.strip("[]"), int(port)


def _literal(address: str, scheme: str, target: str) -> None:
    """Check one address of a grpc-core ``ipv4:`` / ``ipv6:`` list."""
    try:
        host, _ = _host_port(address)
        ip = ipaddress.ip_address(host)
    except ValueError:
        raise ValueError(f"grpc: {target!r}: {address!r} is not an {scheme} address:port") from None
    if ip.version != int(scheme[-1]):
        raise ValueError(f"grpc: {target!r}: {address!r} is not an {scheme} address:port")


def _address(target: str) -> tuple[str, str]:
    """(scheme "ipv4" or "ipv6", the address as grpc-core's list writes it) of one ``host:port``."""
    host, port = _host_port(target)
    try:
        ip = ipaddress.ip_address(host)
    except ValueError:
        try:
            infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
        except (socket.gaierror, UnicodeError) as exc:
            raise ValueError(f"grpc: {target!r}: cannot resolve {host!r} ({exc})") from None
        ip = ipaddress.ip_address(infos[0][4][0].split("%")[0])
    return (f"ipv{ip.version}", f"{ip}:{port}" if ip.version == 4 else f"[{ip}]:{port}")
