"""The fleet's Zenoh session config, one builder for both ends (the service and the monitor).

``zenoh_config`` gives explicit endpoints, multicast scouting off unless asked, in client mode a router that is
retried forever instead of failing the open, and mutual TLS on ``tls/`` endpoints (``ZenohTLS``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass


@dataclass(frozen=True)
class ZenohTLS:
    """One end's mTLS material for Zenoh links: the fleet's CA (the other end's certificate must chain to it) and
    this end's certificate and private key (PEM files; the certificate's common name is its role's subject in
    the router's access control, ``access_control``). Used for every ``tls/`` endpoint, connecting and listening."""

    root_ca: str
    cert: str
    key: str


SECURE_SCHEMES = ("tls", "quic")  # Zenoh link protocols that encrypt and authenticate (with ``ZenohTLS``)


def secure_endpoints(endpoints: list[str]) -> list[str]:
    """The endpoints among ``endpoints`` that need ``ZenohTLS`` (``tls/``, ``quic/``)."""
    return [e for e in endpoints if e.split("/", 1)[0] in SECURE_SCHEMES]


def plain_endpoints(endpoints: list[str]) -> list[str]:
    """The endpoints among ``endpoints`` that carry the fleet's events in the clear (``tcp/``, ``udp/``, ...); no
    endpoint at all is Zenoh's default listener, plain tcp too."""
    if not endpoints:
        return ["zenoh's default"]
    return [e for e in endpoints if e not in secure_endpoints(endpoints)]


def zenoh_config(mode: str, connect: list[str], listen: list[str], multicast: bool = False,
                 timestamping: bool = False, tls: ZenohTLS | None = None):
    """``timestamping``: stamp every sample published (the service's fleet events: a monitor tells a recovered
    sample from a live one by its age). ``tls``: mutual TLS on the ``tls/`` endpoints (the other end's certificate
    checked against ``tls.root_ca``, this end's presented)."""
    import zenoh  # only the ends that talk Zenoh need it installed

    c = zenoh.Config()
    if timestamping:
        c.insert_json5("timestamping/enabled", "true")
    c.insert_json5("mode", json.dumps(mode))
    c.insert_json5("scouting/multicast/enabled", "true" if multicast else "false")
    if connect:
        c.insert_json5("connect/endpoints", json.dumps(connect))
    if listen:
        c.insert_json5("listen/endpoints", json.dumps(listen))
    if mode == "client":
        c.insert_json5("connect/timeout_ms", "-1")
        c.insert_json5("connect/exit_on_failure", "false")
    if tls is not None:
        c.insert_json5("transport/link/tls/root_ca_certificate", json.dumps(tls.root_ca))
        for side in ("connect", "listen"):
            c.insert_json5(f"transport/link/tls/{side}_certificate", json.dumps(tls.cert))
            c.insert_json5(f"transport/link/tls/{side}_private_key", json.dumps(tls.key))
        c.insert_json5("transport/link/tls/enable_mtls", "true")
    return c
