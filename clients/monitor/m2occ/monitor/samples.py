"""What the monitor accepts from the fleet's keys: every sample checked against what the service can send.

A sample that fails a check is a ``Rejection`` with its reason (a short label: ``size``, ``depth``, ``json``,
``type``, ``range``, ``name``, ``key``) and a detail; it changes nothing but the rejection counts. Nothing a payload
holds can raise out of ``parse``: a parser error of any kind (``RecursionError`` from deep nesting included) is a
rejection. What passes is rebuilt from the known fields only, so an unknown field is dropped, never kept.

The bounds are the sender's (``m2occ.service.events``): names in the key-chunk alphabet the service enforces on
vehicle ids and instances (``m2occ.proto.keys.safe_chunk``: letters, digits, ``_ - .``, 1-128 characters), camera
names in the same alphabet (1-64), ``boot`` too (the service's is 8 hex digits; 1-32), ``seq`` non-negative below
2^53, ``timestamp_us`` (the client's) any 64-bit integer, a client's ``frame_id`` cut to 256 characters,
``partition`` below ``partitions`` (at most ``MAX_PARTITIONS``), at most ``MAX_BATCH_FRAMES`` records a batch and
``MAX_SAMPLE_BYTES`` a sample.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from m2occ.proto.keys import MAX_PARTITIONS, TRACE_ID, safe_chunk
from m2occ.proto.vocab import LEVELS

MAX_SAMPLE_BYTES = 256 * 1024  # a batch of 64 records is ~20 KiB; a health sample ~2 KiB
MAX_BATCH_FRAMES = 4096  # the service sends at most 64 (EventsConfig.max_batch)
MAX_SEQ = 2**53  # a boot's frame numbers (counted from 0; 2^53 is ~285 years at a million a second)
MAX_SEQ_JUMP = 10_000_000  # one batch may skip at most this many numbers of its source: an hour's outage at
#                            2,500 frames/s (an instance of a 10,000-vehicle fleet) is 9 million
MAX_TIMESTAMP_US = 2**63 - 1
MAX_CAMERAS_A_RECORD = 64
MAX_FRAME_ID = 256  # a client's frame id, shown, never parsed
MAX_HEALTH_FIELDS = 64
REASONS = ("size", "depth", "json", "type", "range", "name", "key", "jump", "vehicles", "error")

_TRACE = re.compile(r"^[0-9a-f]{32}$")


@dataclass(frozen=True)
class Rejection:
    reason: str  # one of REASONS: the label of m2occ_monitor_rejections_total
    detail: str


def _no_constant(name: str) -> None:
    """NaN and Infinity are no JSON: the service never sends them, and the monitor's own pages could not carry them."""
    raise ValueError(f"{name} is not a JSON number")


def parse(payload: bytes, max_bytes: int = MAX_SAMPLE_BYTES) -> dict | Rejection:
    """The JSON object a sample holds, or why not. Never raises."""
    if len(payload) > max_bytes:
        return Rejection("size", f"{len(payload)} bytes (at most {max_bytes})")
    try:
        value = json.loads(payload, parse_constant=_no_constant)
    except RecursionError:
        return Rejection("depth", "nested too deeply to parse")
    except Exception as exc:  # ValueError, UnicodeDecodeError, MemoryError: whatever the bytes make the parser do
        return Rejection("json", f"not JSON ({type(exc).__name__})")
    if not isinstance(value, dict):
        return Rejection("type", f"a JSON {type(value).__name__}, not an object")
    return value


def _int(value: object, lo: int, hi: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and lo <= value <= hi


def _name(value: object, most: int = 128) -> bool:
    return isinstance(value, str) and len(value) <= most and safe_chunk(value)


def _cameras(value: object) -> bool:
    return isinstance(value, list) and len(value) <= MAX_CAMERAS_A_RECORD and all(_name(c, 64) for c in value)


def record(rec: object) -> dict | Rejection:
    """One frame record, rebuilt from its known fields."""
    if not isinstance(rec, dict):
        return Rejection("type", "a frame is not an object")
    if not _name(rec.get("vehicle")):
        return Rejection("name", "a frame's vehicle is not 1-128 of letters, digits, '_', '-', '.'")
    out: dict = {"vehicle": rec["vehicle"], "missing": rec.get("missing", [])}
    if not _cameras(out["missing"]):
        return Rejection("name", "a frame's missing is not a list of camera names")
    frame_id = rec.get("frame_id", "")
    if not isinstance(frame_id, str):
        return Rejection("type", "a frame's frame_id is not text")
    # the client's own text, passed on by the service as it came: shown (JSON-escaped), never parsed or used as a
    # label, so it is cut to its bound rather than refused (one client's odd id must not drop a batch of others)
    out["frame_id"] = frame_id[:MAX_FRAME_ID]
    if "timestamp_us" in rec:
        if not _int(rec["timestamp_us"], -MAX_TIMESTAMP_US - 1, MAX_TIMESTAMP_US):
            return Rejection("range", "a frame's timestamp_us is not a 64-bit integer")
        out["timestamp_us"] = rec["timestamp_us"]
    if "reconstructed" in rec:
        if not _cameras(rec["reconstructed"]):
            return Rejection("name", "a frame's reconstructed is not a list of camera names")
        out["reconstructed"] = rec["reconstructed"]
    if "level" in rec:
        if rec["level"] not in LEVELS:
            return Rejection("name", f"a frame's level is not one of {list(LEVELS)}")
        out["level"] = rec["level"]
    if "request_id" in rec:
        if not _name(rec["request_id"]):
            return Rejection("name", "a frame's request_id is not a key chunk")
        out["request_id"] = rec["request_id"]
    if TRACE_ID in rec:
        if not isinstance(rec[TRACE_ID], str) or not _TRACE.match(rec[TRACE_ID]):
            return Rejection("name", f"a frame's {TRACE_ID} is not 32 lowercase hex digits")
        out[TRACE_ID] = rec[TRACE_ID]
    return out


def batch(value: dict) -> dict | Rejection:
    """A frame-stream sample: ``frames`` (1..MAX_BATCH_FRAMES records) and, when numbered (``seq``), its source
    (``instance``, ``boot``, ``partition`` below ``partitions``). Rebuilt from the known fields."""
    frames = value.get("frames")
    if not isinstance(frames, list) or not 0 < len(frames) <= MAX_BATCH_FRAMES:
        return Rejection("type", f"frames is not a list of 1..{MAX_BATCH_FRAMES} records")
    out: dict = {}
    if value.get("seq") is not None:
        if not _int(value["seq"], 0, MAX_SEQ - len(frames)):
            return Rejection("range", "seq is not an integer in [0, 2^53)")
        partitions = value.get("partitions", MAX_PARTITIONS)
        if not _int(partitions, 1, MAX_PARTITIONS):
            return Rejection("range", f"partitions is not an integer in [1, {MAX_PARTITIONS}]")
        if not _int(value.get("partition"), 0, partitions - 1):
            return Rejection("range", "partition is not an integer below partitions")
        if not _name(value.get("instance")):
            return Rejection("name", "instance is not 1-128 of letters, digits, '_', '-', '.'")
        if not _name(value.get("boot"), 32):
            return Rejection("name", "boot is not 1-32 of letters, digits, '_', '-', '.'")
        out = {k: value[k] for k in ("instance", "boot", "partition", "seq")}
        if "partitions" in value:
            out["partitions"] = partitions
    records = []
    for rec in frames:
        checked = record(rec)
        if isinstance(checked, Rejection):
            return checked
        records.append(checked)
    out["frames"] = records
    return out


def health(value: dict) -> dict | Rejection:
    """A health sample: at most ``MAX_HEALTH_FIELDS`` fields named in the key alphabet, each a number, a bool, short
    text, or a flat list or object of those (per-camera counts); ``level`` one of ``LEVELS``."""
    if len(value) > MAX_HEALTH_FIELDS:
        return Rejection("size", f"{len(value)} fields (at most {MAX_HEALTH_FIELDS})")
    if "level" in value and value["level"] not in LEVELS:
        return Rejection("name", f"level is not one of {list(LEVELS)}")

    def scalar(v: object) -> bool:  # a count is a 64-bit integer, a time or a share a float (never NaN: parse)
        return (v is None or isinstance(v, bool | float) or (isinstance(v, str) and len(v) <= 256)
                or (isinstance(v, int) and -MAX_TIMESTAMP_US - 1 <= v <= MAX_TIMESTAMP_US))

    for k, v in value.items():
        if not _name(k, 64):
            return Rejection("name", "a field name is not a key chunk")
        flat = isinstance(v, list | dict) and len(v) <= MAX_CAMERAS_A_RECORD and all(
            scalar(x) for x in (v.values() if isinstance(v, dict) else v)) and (
            not isinstance(v, dict) or all(_name(x, 64) for x in v))
        if not (scalar(v) or flat):
            return Rejection("type", f"field {k!r} is not a number, text or a flat list or object of them")
    return value
