"""Health and missing-view events over Eclipse Zenoh (1.x), published from a background thread.

Key expressions, under the prefix (default ``m2occ``):

* ``<prefix>/svc/<instance>/alive``   liveliness token while the server runs.
* ``<prefix>/svc/<instance>/health``  health JSON every ``health_period_s`` (level OK/WARN/ERROR/STALE as ROS
  diagnostics, model, uptime, requests, errors, queue depth, p50/p99 latency); the same answered on
  demand by a queryable on that key.
* ``<prefix>/fleet/frames/<partition>/<instance>``   the frame stream fleet monitors count: one record per
  request (vehicle, frame_id, timestamp_us, missing; with missing views also reconstructed, level, request_id;
  ``trace_id`` when traced), batched per partition of the vehicle ids (``m2occ.proto.keys.partition_of``, default
  16 partitions) every ``batch_s`` (50 ms) or ``max_batch`` (64) records, whichever comes first. A batch is
  ``{"instance", "boot", "partition", "partitions", "seq", "frames": [...]}``: ``boot`` is random per process
  start and ``seq`` the number, in this boot and partition, of the batch's first frame (the frames are
  ``seq``, ``seq + 1``, ...). So what a monitor lost is exactly the gaps in a boot's numbering, whatever the
  clients' ``frame_id``s look like (timestamps, hex tokens, UUIDs, repeats: never parsed).
* ``<prefix>/fleet/<vehicle>/views``   one event per request with missing views (the batch record plus
  ``instance``), a plain put for whoever watches one vehicle. Monitors do not need it (the stream has it), and
  a put nobody subscribes to is not sent (Zenoh's write-side filtering). A full request publishes none.
With tracing on (``m2occ.service.tracing``) each request's record carries ``trace_id`` (``m2occ.proto.keys.TRACE_ID``),
so a monitor can link a dropout to the request's trace; the put of its batch is an ``event publish`` span of it.

All payloads are JSON with the Zenoh encoding ``application/json``. Requests never wait for Zenoh:
``publish_reply`` only puts onto a bounded queue (a full queue drops and counts); the thread opens the
session (retrying while no router answers), batches and publishes.

**Why per-instance partition publishers** (measured by ``tests/bench/bench_monitor.py``,
``results/monitor/README.md``): a stateless instance behind a balancer sees every vehicle, and one zenoh-ext
advanced publisher per vehicle (what this module did before) makes the monitor follow thousands of them,
which it cannot (docs/architecture.md ("Events over Zenoh"): 1,900 samples/s, 18 % delivered, from 2,000 advanced
publishers); their caches
churned once a fleet outgrew ``max_vehicles``. Now an instance holds at most ``partitions`` advanced
publishers whatever the fleet's size, a monitor follows ``partitions x instances`` of them, batching divides
the samples by the records a batch holds, and the partition in the key is what monitor shards split the fleet
by (``m2occ monitor --shard i/n`` subscribes to its partitions' keys only).

Nothing is lost to a router outage or a monitor restart within the cache's bound: each partition's publisher
is a Zenoh *advanced publisher* (``zenoh.ext``): it keeps its last ``cache_samples`` batches
(``--events-cache``), numbers them, announces itself (publisher detection) and sends a heartbeat with its
last sequence number every ``heartbeat_s``, so an advanced subscriber (the monitor) notices a gap, asks this
cache for what it missed, and a monitor that starts late asks it for the cached past. So a batch is
published (into the cache) even while no router or peer is connected; what is certainly lost is counted, in
frames, in ``m2occ_events_dropped_total``: the queue full, no session at all, or, during a disconnection,
batches pushed out of a partition's cache before anyone could fetch them (as this thread sees the link, checked
every 0.5 s: within that much of the fleet's frames of the truth at either end of an outage; the monitor's
count, from the numbering, is exact). Bounds: the cache holds at most
``partitions x cache_samples`` batches of at most ``max_batch`` records (~250 bytes of JSON each), so the
defaults (16 x 256 x 64) bound it at ~65 MiB under a full load and far less at an instance's real rate
(~10 frames/s: one record a batch). How long an outage the cache bridges depends on the load: at 10
frames/s an instance's 16 partitions hold ~400 s; at 2,500 frames/s (the benchmark's) ~13 s.
The monitor also learns what a killed instance had published only from what reached it: frames still in the
cache of an instance SIGKILLed during an outage are gone without a trace anyone could count.
Vehicle ids are validated by the request schema (letters, digits, ``_-.``), and checked again here, so a
request cannot publish outside its key space. ``close`` flushes the pending batches, undeclares everything and
closes the session within a bounded time.

ROS 2 (``ros2_diagnostics``, off by default): on the same session, a ``diagnostic_msgs/msg/DiagnosticArray``
on ``/diagnostics`` every second, exactly as rmw_zenoh writes it (``m2occ.fleet.ros2``), with one status per
instance: name ``m2occ/<instance>``, hardware_id the instance, the health level, and values model, sha256,
requests, errors, queue depth, p50/p99 latency and the missing views per camera in the last minute. A node
``m2occ_<instance>`` and its publisher appear in the ROS 2 graph (liveliness tokens) while the server runs.
Without a router or ROS 2 peer it costs a counter (``m2occ_ros2_dropped_total``), like our own events.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import queue
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from m2occ.fleet.zenoh import ZenohTLS, plain_endpoints, zenoh_config
from m2occ.proto.keys import PARTITIONS, TRACE_ID, alive_key, frames_key, health_key, partition_of, safe_chunk, views_key
from m2occ.service.messages import Reply
from m2occ.service.metrics import Metrics
from m2occ.service.tracing import publish_span

log = logging.getLogger("m2occ.events")


@dataclass
class EventConfig:
    enabled: bool = True
    mode: str = "peer"
    connect: list[str] = field(default_factory=list)
    listen: list[str] = field(default_factory=list)
    prefix: str = "m2occ"
    instance: str = "m2occ"
    health_period_s: float = 2.0
    queue_size: int = 8192  # records waiting for the event thread (~1 s of a fleet's frames on one instance)
    multicast_scouting: bool = False
    ros2_diagnostics: bool = False
    ros2_domain: int = 0
    ros2_period_s: float = 1.0
    missing_window_s: float = 60.0
    cache_samples: int = 256  # batches kept per partition; see the bound in the module docstring
    partitions: int = PARTITIONS  # of the vehicle ids; the monitors' --partitions must be the same
    batch_s: float = 0.05  # a record waits at most this long for its batch
    max_batch: int = 64  # records per batch at most (a full batch leaves at once)
    heartbeat_s: float = 1.0
    tls: ZenohTLS | None = None  # mutual TLS on tls/ endpoints (the fleet's router takes nothing else)


def frame_record(reply: Reply) -> dict:
    """One request's record of the frame stream (and, with ``instance``, its views event)."""
    p = reply.prediction
    rec: dict[str, Any] = {"vehicle": reply.request.vehicle_id or "unknown", "frame_id": reply.request.frame_id,
                           "timestamp_us": reply.request.timestamp_us, "missing": p.missing}
    if p.missing:
        rec.update(reconstructed=p.reconstructed, level="ERROR" if len(p.missing) >= len(p.views) - 1 else "WARN",
                   request_id=reply.request_id)
    if reply.trace_id:
        rec[TRACE_ID] = reply.trace_id
    return rec


@dataclass
class _Partition:
    """One partition's batch being filled, its publisher, and what its cache holds while disconnected."""

    publisher: Any = None
    records: list = field(default_factory=list)
    traces: list = field(default_factory=list)  # the traced records' contexts: their publish spans
    due: float = 0.0  # monotonic time the batch must leave by
    next_seq: int = 0  # number of the next frame published in this boot and partition
    held: deque = field(default_factory=deque)  # sizes of the batches put while disconnected (still cached)


class EventPublisher:
    def __init__(self, cfg: EventConfig, metrics: Metrics, health: Callable[[], dict], tracer: Any = None) -> None:
        self.cfg = cfg
        self.tracer = tracer  # OpenTelemetry (tracing on): each put is a span of the request's trace
        self.metrics = metrics
        self.health = health
        self._q: queue.Queue = queue.Queue(maxsize=cfg.queue_size)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.session = None
        self.connected = False
        self._missing: deque[tuple[float, tuple[str, ...]]] = deque()  # (monotonic t, missing cameras), last minute
        self._missing_lock = threading.Lock()
        self.boot = os.urandom(4).hex()

    # -- request path (any thread): never blocks ------------------------------------------------------
    def publish_reply(self, reply: Reply) -> None:
        if reply.prediction.missing and self.cfg.ros2_diagnostics:
            with self._missing_lock:
                self._missing.append((time.monotonic(), tuple(reply.prediction.missing)))
        self.publish_record(frame_record(reply), reply.trace)

    def publish_record(self, record: dict, trace: Any = None) -> None:
        """Queue one frame record (``frame_record``) for its partition's next batch; never blocks."""
        if not safe_chunk(record["vehicle"]):
            self.metrics.events_dropped.inc()
            return
        try:
            self._q.put_nowait((record, trace))
        except queue.Full:
            self.metrics.events_dropped.inc()

    # -- lifecycle ------------------------------------------------------------------------------------
    def start(self) -> None:
        if not self.cfg.enabled:
            return
        cfg = self.cfg
        plain = plain_endpoints([*cfg.connect, *cfg.listen])
        if plain:  # a lab's choice, said where an operator looks: the fleet's router takes mutual TLS only
            log.warning("zenoh: plain endpoints: the fleet's events go unencrypted and unauthenticated",
                        extra={"endpoints": plain})
        self._thread = threading.Thread(target=self._run, name="m2occ-events", daemon=True)
        self._thread.start()

    def close(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)

    def _open(self):
        import zenoh

        cfg = self.cfg
        while not self._stop.is_set():
            try:
                return zenoh.open(zenoh_config(cfg.mode, cfg.connect, cfg.listen, cfg.multicast_scouting,
                                               timestamping=True, tls=cfg.tls))
            except Exception as exc:  # zenoh.ZError: no router yet; keep the service running and retry
                log.warning("zenoh open failed; retrying", extra={"error": str(exc)})
                self._drain_as_dropped()
                self._stop.wait(1.0)
        return None

    def _drain_as_dropped(self) -> None:
        while True:
            try:
                self._q.get_nowait()
            except queue.Empty:
                return
            self.metrics.events_dropped.inc()

    def missing_last_window(self) -> dict[str, int]:
        """Missing views per camera over the last ``missing_window_s`` seconds."""
        cut = time.monotonic() - self.cfg.missing_window_s
        counts: dict[str, int] = {}
        with self._missing_lock:
            while self._missing and self._missing[0][0] < cut:
                self._missing.popleft()
            for _, cams in self._missing:
                for c in cams:
                    counts[c] = counts.get(c, 0) + 1
        return counts

    def ros2_status(self):
        """This instance's DiagnosticStatus (``m2occ.fleet.ros2.Status``) from its health."""
        from m2occ.fleet.ros2 import Status

        h = self.health()
        values = {"model": h.get("model", ""), "sha256": h.get("sha256", ""), "requests": h.get("requests", 0),
                  "errors": h.get("errors", 0), "queue_depth": h.get("queue_depth", 0),
                  "latency_p50_ms": h.get("latency_p50_ms"), "latency_p99_ms": h.get("latency_p99_ms")}
        for cam, n in sorted(self.missing_last_window().items()):
            values[f"missing_last_minute/{cam}"] = n
        ready = "ready" if h.get("ready") else "not ready"
        return Status(f"m2occ/{self.cfg.instance}", self.cfg.instance, h.get("level", "STALE"),
                      f"{ready}, {h.get('requests', 0)} requests, queue {h.get('queue_depth', 0)}",
                      {k: "" if v is None else str(v) for k, v in values.items()})

    def _is_connected(self, session) -> bool:
        info = session.info
        return bool(list(info.routers_zid()) or list(info.peers_zid()))

    def _run(self) -> None:
        import zenoh

        session = self._open()
        if session is None:
            return
        self.session = session
        cfg = self.cfg
        hkey = health_key(cfg.prefix, cfg.instance)
        json_enc = zenoh.Encoding.APPLICATION_JSON
        token = session.liveliness().declare_token(alive_key(cfg.prefix, cfg.instance))

        def answer(query) -> None:
            query.reply(hkey, json.dumps(self.health()), encoding=json_enc)

        queryable = session.declare_queryable(hkey, answer)
        health_pub = self._advanced(session, hkey, 1)  # a late monitor gets the last health at once
        diag = None
        if cfg.ros2_diagnostics:
            from m2occ.fleet.ros2 import DiagnosticsPublisher

            diag = DiagnosticsPublisher(session, f"m2occ_{cfg.instance}", cfg.ros2_domain)
        next_diag = 0.0
        parts = [_Partition() for _ in range(cfg.partitions)]
        next_health = 0.0
        last_check = 0.0
        try:
            while not self._stop.is_set():
                now = time.monotonic()
                if now - last_check > 0.5:
                    self.connected = self._is_connected(session)
                    if self.connected:
                        for part in parts:
                            part.held.clear()
                    last_check = now
                if now >= next_health:
                    health_pub.put(json.dumps(self.health()))
                    next_health = now + cfg.health_period_s
                if diag is not None and now >= next_diag:
                    if self.connected:
                        diag.publish([self.ros2_status()])
                    else:
                        self.metrics.ros2_dropped.inc()
                    next_diag = now + cfg.ros2_period_s
                due = min((p.due for p in parts if p.records), default=now + 0.1)
                try:
                    item = self._q.get(timeout=max(0.0, min(0.1, due - now)))
                except queue.Empty:
                    item = None
                while item is not None:  # take what is queued in one go: a busy instance fills its batches
                    self._add(session, parts, *item)
                    try:
                        item = self._q.get_nowait()
                    except queue.Empty:
                        item = None
                now = time.monotonic()
                for i, part in enumerate(parts):
                    if part.records and (part.due <= now or len(part.records) >= cfg.max_batch):
                        self._flush(session, i, part)
        except Exception:
            log.exception("event thread failed")
        finally:
            for i, part in enumerate(parts):
                if part.records:
                    _quiet(lambda i=i, part=part: self._flush(session, i, part))
                if part.publisher is not None:
                    _quiet(part.publisher.undeclare)
            if diag is not None:
                _quiet(diag.close)
            _quiet(health_pub.undeclare)
            _quiet(queryable.undeclare)
            _quiet(token.undeclare)
            _quiet(session.close)
            self.session = None
            self._drain_as_dropped()

    def _add(self, session, parts: list[_Partition], record: dict, trace: Any) -> None:
        """One record into its partition's batch (a full batch leaves at once); its views event put now."""
        cfg = self.cfg
        i = partition_of(record["vehicle"], cfg.partitions)
        part = parts[i]
        if not part.records:
            part.due = time.monotonic() + cfg.batch_s
        part.records.append(record)
        if trace is not None and self.tracer is not None:
            part.traces.append(trace)
        if record["missing"]:
            import zenoh

            session.put(views_key(cfg.prefix, record["vehicle"]), json.dumps({**record, "instance": cfg.instance}),
                        encoding=zenoh.Encoding.APPLICATION_JSON)
        if len(part.records) >= cfg.max_batch:
            self._flush(session, i, part)

    def _flush(self, session, index: int, part: _Partition) -> None:
        """Publish partition ``index``'s batch on its advanced publisher (declared on first use)."""
        cfg = self.cfg
        key = frames_key(cfg.prefix, index, cfg.instance)
        if part.publisher is None:
            part.publisher = self._advanced(session, key, cfg.cache_samples)
        n = len(part.records)
        batch = {"instance": cfg.instance, "boot": self.boot, "partition": index, "partitions": cfg.partitions,
                 "seq": part.next_seq, "frames": part.records}
        with contextlib.ExitStack() as spans:
            for trace in part.traces:
                spans.enter_context(publish_span(self.tracer, trace, key))
            part.publisher.put(json.dumps(batch))
        part.next_seq += n
        part.records, part.traces = [], []
        self.metrics.events_published.inc(n)
        if not self.connected:  # no subscriber can have it yet: it lives in the cache until one asks
            part.held.append(n)
            if len(part.held) > cfg.cache_samples:  # it pushed an older, never fetched batch out
                self.metrics.events_dropped.inc(part.held.popleft())

    def _advanced(self, session, key: str, cache: int):
        """An advanced publisher on ``key``: a cache of ``cache`` samples, sequence numbers, heartbeats."""
        import zenoh
        import zenoh.ext as zx

        return zx.declare_advanced_publisher(
            session, key, encoding=zenoh.Encoding.APPLICATION_JSON, cache=zx.CacheConfig(cache),
            sample_miss_detection=zx.MissDetectionConfig(heartbeat=self.cfg.heartbeat_s), publisher_detection=True)


def _quiet(fn: Callable[[], object]) -> None:
    try:
        fn()
    except Exception:  # closing best-effort at shutdown
        pass
