"""The Zenoh key space of the wire contract, shared by the service and the fleet monitor.

Key expressions (prefix default ``m2occ``): ``svc/<instance>/alive`` (liveliness), ``svc/<instance>/health``
(periodic JSON + queryable), ``fleet/<vehicle>/views`` (one event per request with missing views, for whoever
watches one vehicle) and ``fleet/frames/<partition>/<instance>`` (the frame stream fleet monitors count: every
request, batched per partition of the vehicle ids, numbered by the publishing boot). A vehicle's partition is
``partition_of(vehicle, partitions)``: a stable hash (CRC-32 of the id's UTF-8 bytes, modulo the partition
count), so any process in any language finds the same one, and a monitor shard subscribes to its partitions'
keys only (``shard_partitions``). A fleet event of a traced request carries the field
``TRACE_ID``: the W3C trace id (32 lowercase hex) of the request's OpenTelemetry trace; absent when the
service does not trace. The session itself (``m2occ.fleet.zenoh``) and who may use which keys
(``m2occ.monitor.zenoh_acl``) are built from these builders elsewhere.
"""

from __future__ import annotations

import re
import zlib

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
MAX_PARTITIONS = 1024  # the most a service may publish (--events-partitions) and a monitor accepts


def partition_of(vehicle: str, partitions: int = PARTITIONS) -> int:
    """The partition of ``vehicle``'s frames: CRC-32 of its UTF-8 bytes modulo ``partitions``."""
    return zlib.crc32(vehicle.encode("utf-8")) % partitions


def shard_partitions(shard: int, shards: int, partitions: int = PARTITIONS) -> list[int]:
    """The partitions monitor shard ``shard`` of ``shards`` follows: those congruent to it modulo ``shards``."""
    if not 0 <= shard < shards <= partitions:
        raise ValueError(f"shard {shard}/{shards} needs 0 <= shard < shards <= partitions ({partitions})")
    return list(range(shard, partitions, shards))


ANY = "*"  # one key chunk, any value: alive_key(prefix, ANY) is the pattern of every instance's token
