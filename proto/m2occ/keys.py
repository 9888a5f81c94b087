"""The Zenoh side of the wire contract, shared by the service and the fleet monitor.

Key expressions (prefix default ``m2occ``): ``svc/<instance>/alive`` (liveliness), ``svc/<instance>/health``
(periodic JSON + queryable), ``fleet/<vehicle>/views`` (requests with missing views) and
``fleet/<vehicle>/frame`` (one heartbeat per request). A fleet event of a traced request carries the field
``TRACE_ID``: the W3C trace id (32 lowercase hex) of the request's OpenTelemetry trace; absent when the
service does not trace. ``zenoh_config`` builds the session config both
ends use: explicit endpoints, multicast scouting off unless asked, and in client mode a router that is
retried forever instead of failing the open.
"""

from __future__ import annotations

import json
import re

TRACE_ID = "trace_id"  # the fleet events' field naming the request's trace (W3C trace id, 32 lowercase hex)

_CHUNK = re.compile(r"^[A-Za-z0-9_.\-]{1,128}$")


def safe_chunk(value: str) -> bool:
    """Whether ``value`` can be one key chunk without widening the key space (no '/', '*', '$', '?', '#')."""
    return bool(_CHUNK.match(value)) and value not in (".", "..")


def alive_key(prefix: str, instance: str) -> str:
    return f"{prefix}/svc/{instance}/alive"


def health_key(prefix: str, instance: str) -> str:
    return f"{prefix}/svc/{instance}/health"


def views_key(prefix: str, vehicle: str) -> str:
    return f"{prefix}/fleet/{vehicle}/views"


def frame_key(prefix: str, vehicle: str) -> str:
    return f"{prefix}/fleet/{vehicle}/frame"


ANY = "*"  # one key chunk, any value: alive_key(prefix, ANY) is the pattern of every instance's token


def zenoh_config(mode: str, connect: list[str], listen: list[str], multicast: bool = False,
                 timestamping: bool = False):
    """``timestamping``: stamp every sample published (the service's fleet events: a monitor tells a recovered
    sample from a live one by its age)."""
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
    return c
