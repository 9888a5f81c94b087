"""ROS 2 ``/diagnostics`` exactly as rmw_zenoh (Jazzy / Rolling) writes it, on a plain Zenoh session.

So a ROS 2 user running ``RMW_IMPLEMENTATION=rmw_zenoh_cpp ros2 topic echo /diagnostics`` against the same
Zenoh router sees our service and fleet monitor as ordinary ``diagnostic_msgs/msg/DiagnosticArray``
publishers, with no bridge and no ROS 2 installation on our side. Each detail follows rmw_zenoh's source
(``rmw_zenoh_cpp/src/detail``):

* **data key** (``TopicInfo``): ``<domain>/<topic without leading '/'>/<DDS type name>/<type hash>`` =
  ``0/diagnostics/diagnostic_msgs::msg::dds_::DiagnosticArray_/RIHS01_<sha256>``;
* **payload**: the message in CDR with its little-endian encapsulation header, serialized by ``rosbags``
  (which also computes the RIHS01 type hash from the message definitions);
* **attachment** (``AttachmentData::serialize_to_zbytes``): zenoh-ext serialization of the sequence number
  (int64, from 1), the source timestamp (int64 ns since the epoch) and the publisher's gid
  (``std::array<uint8_t, 16>``, which zenoh-ext writes as a length-prefixed sequence);
* **liveliness tokens** (``liveliness::Entity``): the node
  ``@ros2_lv/<domain>/<zid>/<nid>/<nid>/NN/<enclave>/<namespace>/<node>`` and its publisher
  ``@ros2_lv/<domain>/<zid>/<nid>/<eid>/MP/<enclave>/<namespace>/<node>/<topic>/<type>/<hash>/<qos>``, names
  mangled ('/' -> '%'), the QoS written relative to the default profile (all fields default: ``::,:,:,:,,``),
  declared while the publisher lives, gone with the session (or the process).

Status levels are ROS's: OK 0, WARN 1, ERROR 2, STALE 3 (``m2occ.proto.vocab.LEVELS`` in that order).
"""

from __future__ import annotations

import hashlib
import os
import re
import time
from dataclasses import dataclass, field
from functools import lru_cache

from m2occ.proto.vocab import LEVELS

DOMAIN_DEFAULT = 0
TOPIC = "/diagnostics"
ROS_TYPE = "diagnostic_msgs/msg/DiagnosticArray"
DDS_TYPE = "diagnostic_msgs::msg::dds_::DiagnosticArray_"
ADMIN_SPACE = "@ros2_lv"
DEFAULT_QOS = "::,:,:,:,,"  # every policy at rmw_zenoh's default (reliable, volatile, keep last 10)
LEVEL_CODE = {name: i for i, name in enumerate(LEVELS)}


def domain_from_env() -> int:
    """``ROS_DOMAIN_ID`` as ROS 2 reads it: unset or empty is 0; ``ValueError`` when it is not a number."""
    value = os.environ.get("ROS_DOMAIN_ID", "")
    if not value:
        return DOMAIN_DEFAULT
    if not value.isdigit():
        raise ValueError(f"must be a number, got {value!r}")
    return int(value)


def resolve_domain(given: int | None) -> int:
    """The ROS 2 domain of the service and the monitor alike: ``given`` (the --ros2-domain flag) else
    ``ROS_DOMAIN_ID`` else 0. A bad value is a ``UsageError`` naming its source (one line and exit 2
    from ``m2occ``), never a silent fallback to domain 0."""
    from m2occ.proto.errors import UsageError

    if given is None:
        try:
            given = domain_from_env()
        except ValueError as exc:
            raise UsageError("ROS_DOMAIN_ID", str(exc)) from None
        source = "ROS_DOMAIN_ID"
    else:
        source = "--ros2-domain"
    if not 0 <= given <= 232:
        raise UsageError(source, f"a ROS 2 domain id is 0..232, got {given}")
    return given


@dataclass
class Status:
    """One ``diagnostic_msgs/msg/DiagnosticStatus``; ``level`` is a name of ``m2occ.proto.vocab.LEVELS``."""

    name: str
    hardware_id: str
    level: str
    message: str
    values: dict[str, str] = field(default_factory=dict)


@lru_cache(maxsize=1)
def _typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


@lru_cache(maxsize=1)
def type_hash() -> str:
    """``RIHS01_<hex>`` of diagnostic_msgs/msg/DiagnosticArray (ROS 2's type description hash)."""
    return _typestore().hash_rihs01(ROS_TYPE)


def mangle(name: str) -> str:
    return name.replace("/", "%")


def node_name(raw: str) -> str:
    """A valid ROS 2 node name from any id (letters, digits, '_', not starting with a digit)."""
    out = re.sub(r"[^A-Za-z0-9_]", "_", raw) or "m2occ"
    return out if not out[0].isdigit() else "_" + out


def data_key(domain: int) -> str:
    return f"{domain}/{TOPIC.strip('/')}/{DDS_TYPE}/{type_hash()}"


def data_key_pattern(domain: int) -> str:
    return f"{domain}/{TOPIC.strip('/')}/**"


def node_token(domain: int, zid: str, nid: int, node: str, namespace: str = "/", enclave: str = "/") -> str:
    return f"{ADMIN_SPACE}/{domain}/{zid}/{nid}/{nid}/NN/{mangle(enclave)}/{mangle(namespace)}/{mangle(node)}"


def publisher_token(domain: int, zid: str, nid: int, eid: int, node: str, namespace: str = "/",
                    enclave: str = "/") -> str:
    return (f"{ADMIN_SPACE}/{domain}/{zid}/{nid}/{eid}/MP/{mangle(enclave)}/{mangle(namespace)}/{mangle(node)}/"
            f"{mangle(TOPIC)}/{DDS_TYPE}/{type_hash()}/{DEFAULT_QOS}")


def gid_of(token: str) -> bytes:
    """The publisher's 16-byte gid, a hash of its liveliness key as rmw_zenoh's is (subscribers use it as an id)."""
    return hashlib.blake2b(token.encode(), digest_size=16).digest()


def attachment(sequence: int, timestamp_ns: int, gid: bytes) -> bytes:
    from zenoh.ext import Int64, z_serialize

    assert len(gid) == 16, "RMW_GID_STORAGE_SIZE is 16"
    return z_serialize((Int64(sequence), Int64(timestamp_ns), gid)).to_bytes()


def parse_attachment(data: bytes) -> tuple[int, int, bytes]:
    """(sequence number, source timestamp ns, gid) of an rmw_zenoh attachment."""
    import zenoh
    from zenoh.ext import Int64, z_deserialize

    seq, ts, gid = z_deserialize(tuple[Int64, Int64, bytes], zenoh.ZBytes(data))
    return int(seq), int(ts), bytes(gid)


def encode_array(statuses: list[Status], stamp_ns: int) -> bytes:
    """CDR (little-endian encapsulation) of a DiagnosticArray holding ``statuses``."""
    ts = _typestore()
    t = ts.types
    header = t["std_msgs/msg/Header"](stamp=t["builtin_interfaces/msg/Time"](sec=stamp_ns // 1_000_000_000,
                                                                          nanosec=stamp_ns % 1_000_000_000),
                                      frame_id="")
    kv, st = t["diagnostic_msgs/msg/KeyValue"], t["diagnostic_msgs/msg/DiagnosticStatus"]
    msg = t[ROS_TYPE](header=header, status=[
        st(level=LEVEL_CODE[s.level], name=s.name, message=s.message, hardware_id=s.hardware_id,
           values=[kv(key=k, value=str(v)) for k, v in s.values.items()]) for s in statuses])
    return bytes(ts.serialize_cdr(msg, ROS_TYPE))


def decode_array(payload: bytes):
    """The DiagnosticArray of a payload (rosbags message object)."""
    return _typestore().deserialize_cdr(payload, ROS_TYPE)


class DiagnosticsPublisher:
    """A ROS 2 node with one ``/diagnostics`` publisher on an open Zenoh session (rmw_zenoh's wire format).

    ``publish`` never blocks and never raises: a failed put (no session, closed router) is counted in
    ``failed``, as our own events are.
    """

    def __init__(self, session, node: str, domain: int = DOMAIN_DEFAULT, node_id: int = 0) -> None:
        self.session = session
        self.domain = domain
        self.node = node_name(node)
        zid = str(session.zid())
        self.node_key = node_token(domain, zid, node_id, self.node)
        self.publisher_key = publisher_token(domain, zid, node_id, node_id + 1, self.node)
        self.gid = gid_of(self.publisher_key)
        self.sequence = 0
        self.sent = 0
        self.failed = 0
        self._publisher = session.declare_publisher(data_key(domain))
        self._tokens = [session.liveliness().declare_token(self.node_key),
                        session.liveliness().declare_token(self.publisher_key)]

    def publish(self, statuses: list[Status]) -> None:
        now = time.time_ns()
        self.sequence += 1
        try:
            self._publisher.put(encode_array(statuses, now), attachment=attachment(self.sequence, now, self.gid))
            self.sent += 1
        except Exception:  # a closed session or router: counted, never raised into the caller
            self.failed += 1

    def close(self) -> None:
        for t in self._tokens:
            try:
                t.undeclare()
            except Exception:  # best effort at exit; the session's close removes them too
                pass
        try:
            self._publisher.undeclare()
        except Exception:
            pass
