"""The Zenoh side of the wire contract, shared by the service and the fleet monitor.

Key expressions (prefix default ``m2occ``): ``svc/<instance>/alive`` (liveliness), ``svc/<instance>/health``
(periodic JSON + queryable), ``fleet/<vehicle>/views`` (one event per request with missing views, for whoever
watches one vehicle) and ``fleet/frames/<partition>/<instance>`` (the frame stream fleet monitors count: every
request, batched per partition of the vehicle ids, numbered by the publishing boot). A vehicle's partition is
``partition_of(vehicle, partitions)``: a stable hash (CRC-32 of the id's UTF-8 bytes, modulo the partition
count), so any process in any language finds the same one, and a monitor shard subscribes to its partitions'
keys only (``shard_partitions``). A fleet event of a traced request carries the field
``TRACE_ID``: the W3C trace id (32 lowercase hex) of the request's OpenTelemetry trace; absent when the
service does not trace. ``zenoh_config`` builds the session config both
ends use: explicit endpoints, multicast scouting off unless asked, and in client mode a router that is
retried forever instead of failing the open.
"""

from __future__ import annotations

import json
import re
import zlib
from dataclasses import dataclass

TRACE_ID = "trace_id"  # the fleet events' field naming the request's trace (W3C trace id, 32 lowercase hex)

_CHUNK = re.compile(r"^[A-Za-z0-9_.\-]{1,128}$")


def safe_chunk(value: str) -> bool:
    """Whether ``value`` can be one key chunk without widening the key space (no '/', '*', '$', '?', '#')."""
    return bool(_CHUNK.match(value)) and value not in (".", "..")


def as_chunk(value: str) -> str:
    """``value`` made one key chunk (the rule ``safe_chunk`` checks): other characters become '_', at most 128;
    "." and ".." (and an empty value) become '_' too."""
    chunk = re.sub(r"[^A-Za-z0-9_.\-]", "_", value)[:128]
    return chunk if safe_chunk(chunk) else "_" * max(1, len(chunk))


def alive_key(prefix: str, instance: str) -> str:
    return f"{prefix}/svc/{instance}/alive"


def health_key(prefix: str, instance: str) -> str:
    return f"{prefix}/svc/{instance}/health"


def views_key(prefix: str, vehicle: str) -> str:
    return f"{prefix}/fleet/{vehicle}/views"


def frames_key(prefix: str, partition: int | str, instance: str) -> str:
    """The frame stream of one partition from one service instance (``ANY`` for either: a pattern)."""
    return f"{prefix}/fleet/frames/{partition}/{instance}"


PARTITIONS = 16  # the default number of partitions of the fleet's frame stream (service and monitor must agree)


def partition_of(vehicle: str, partitions: int = PARTITIONS) -> int:
    """The partition of ``vehicle``'s frames: CRC-32 of its UTF-8 bytes modulo ``partitions``."""
    return zlib.crc32(vehicle.encode("utf-8")) % partitions


def shard_partitions(shard: int, shards: int, partitions: int = PARTITIONS) -> list[int]:
    """The partitions monitor shard ``shard`` of ``shards`` follows: those congruent to it modulo ``shards``."""
    if not 0 <= shard < shards <= partitions:
        raise ValueError(f"shard {shard}/{shards} needs 0 <= shard < shards <= partitions ({partitions})")
    return list(range(shard, partitions, shards))


ANY = "*"  # one key chunk, any value: alive_key(prefix, ANY) is the pattern of every instance's token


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


# ---- who may do what under the prefix: the roles the router's access control is written from -----------------
#
# Zenoh's access control (on the router, ``access_control`` in its config) sees each message as it enters the router
# from a client (``ingress``) or leaves it for one (``egress``). A role is a set of allow rules over both flows; the
# router's default is deny, so a message no role allows is dropped at the router. Subjects are certificate common
# names (the clients' mTLS certificates), so a role follows whoever holds a certificate the fleet's CA issued for it.
#
#   instance  (m2occ serve)    sends: put (frame batches, views events, health), reply (its caches, health),
#                              declare_queryable (its caches, health), liveliness_token (alive, its publishers')
#                              receives: query and declare_subscriber on its own keys (a monitor asking, following)
#   monitor   (m2occ monitor)  sends: declare_subscriber, query (history, recovery, health), liveliness
#                              subscriber / query / token (its subscribers' detection)
#                              receives: put, reply, liveliness_token, declare_queryable on the fleet's keys
#
# No role may subscribe to what an instance sends and also send it: an instance cannot read another's frames, a
# monitor cannot forge a batch or a health sample, a certificate with no role reaches nothing under the prefix.
# The ROS 2 diagnostics (``--ros2-diagnostics``: rmw_zenoh's keys ``<domain>/diagnostics/**`` and liveliness
# ``@ros2_lv/<domain>/**``) follow the same split: both roles publish there (instances their own status, monitors the
# fleet's), and ``ros2-reader`` certificates (ROS 2 tools on the router) may only read them.

INSTANCE, MONITOR, ROS2_READER = "instance", "monitor", "ros2-reader"
ROLES = (INSTANCE, MONITOR, ROS2_READER)
ADVANCED = "@adv/**"  # zenoh-ext's advanced publishers and subscribers: caches, heartbeats, detection tokens
ROS2_DATA = "*/diagnostics/**"  # rmw_zenoh's /diagnostics data keys, any domain (``m2occ.ros2.data_key``)
ROS2_TOKENS = "@ros2_lv/*/**"  # rmw_zenoh's graph tokens, any domain (``m2occ.ros2`` liveliness keys)


def fleet_key_exprs(prefix: str) -> dict[str, tuple[str, ...]]:
    """Every key expression the fleet's traffic is on, by what it carries: ``published`` (what instances put and
    answer for, with their advanced publishers' own keys), ``tokens`` (instances' liveliness)."""
    streams = (frames_key(prefix, ANY, ANY), health_key(prefix, ANY))
    published = (*streams, views_key(prefix, ANY), *(f"{k}/{ADVANCED}" for k in streams))
    return {"published": published, "tokens": (alive_key(prefix, ANY),)}


def role_rules(prefix: str) -> dict[str, list[dict]]:
    """{role: its allow rules} in the router's ``access_control`` rule form (``id`` prefixed with the role)."""
    keys = fleet_key_exprs(prefix)
    fleet = [*keys["published"], *keys["tokens"]]
    ros2 = [ROS2_DATA, ROS2_TOKENS]

    def rule(role: str, name: str, flow: str, messages: list[str], key_exprs: list[str]) -> dict:
        return {"id": f"{role}-{name}", "permission": "allow", "flows": [flow], "messages": messages,
                "key_exprs": key_exprs}

    return {
        INSTANCE: [
            rule(INSTANCE, "sends", "ingress", ["put", "reply", "declare_queryable", "liveliness_token"], fleet),
            rule(INSTANCE, "is-asked", "egress", ["query", "declare_subscriber", "liveliness_token"],
                 list(keys["published"])),
            rule(INSTANCE, "ros2-sends", "ingress", ["put", "liveliness_token"], ros2),
        ],
        MONITOR: [
            rule(MONITOR, "asks", "ingress", ["declare_subscriber", "query", "declare_liveliness_subscriber",
                                              "liveliness_query", "liveliness_token"], fleet),
            rule(MONITOR, "receives", "egress", ["put", "reply", "liveliness_token", "declare_queryable"], fleet),
            rule(MONITOR, "ros2-sends", "ingress", ["put", "liveliness_token"], ros2),
        ],
        ROS2_READER: [
            rule(ROS2_READER, "asks", "ingress", ["declare_subscriber", "declare_liveliness_subscriber",
                                                  "liveliness_query"], ros2),
            rule(ROS2_READER, "receives", "egress", ["put", "liveliness_token"], ros2),
        ],
    }


def access_control(prefix: str, subjects: dict[str, list[str]]) -> dict:
    """The router's ``access_control`` block: deny by default, each role's rules for the certificate common names
    ``subjects[role]`` (a role without names is left out). ``UsageError`` on an unknown role or a bad name."""
    from m2occ.errors import UsageError

    unknown = sorted(set(subjects) - set(ROLES))
    if unknown:
        raise UsageError("role", f"unknown roles {unknown}; the roles are {list(ROLES)}")
    taken: dict[str, str] = {}
    for role, names in subjects.items():
        for cn in names:
            if not cn or cn != cn.strip() or any(c in cn for c in "\"\\\n"):
                raise UsageError(f"--{role}s", f"{cn!r} is not a certificate common name")
            if taken.setdefault(cn, role) != role:  # one certificate, two roles: both would apply
                raise UsageError(f"--{role}s", f"{cn!r} is also given the role {taken[cn]}: one role per certificate")
    rules = role_rules(prefix)
    used = [r for r in ROLES if subjects.get(r)]
    return {
        "enabled": True,
        "default_permission": "deny",
        "rules": [r for role in used for r in rules[role]],
        "subjects": [{"id": role, "cert_common_names": list(subjects[role])} for role in used],
        "policies": [{"id": role, "rules": [r["id"] for r in rules[role]], "subjects": [role]} for role in used],
    }
