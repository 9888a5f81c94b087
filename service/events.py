"""Health and missing-view events over Eclipse Zenoh (1.x), published from a background thread.

Key expressions, under the prefix (default ``m2occ``):

* ``<prefix>/svc/<instance>/alive``   liveliness token while the server runs.
* ``<prefix>/svc/<instance>/health``  health JSON every ``health_period_s`` (level OK/WARN/ERROR/STALE as ROS
  diagnostics, model, uptime, requests, errors, queue depth, p50/p99 latency); the same answered on
  demand by a queryable on that key.
* ``<prefix>/fleet/<vehicle>/views``   one event per request with missing views: vehicle, frame_id,
  timestamp_us, missing, reconstructed, level, instance, request_id. A full request publishes none.
  With tracing on (``service.tracing``) both fleet events also carry ``trace_id`` (``m2occ.keys.TRACE_ID``),
  so a monitor can link a dropout to the request's trace; each put is an ``event publish`` span of it.
* ``<prefix>/fleet/<vehicle>/frame``   one small heartbeat per request (vehicle, frame_id, timestamp_us,
  missing, instance). Without it a monitor could not tell "all cameras fine" from "vehicle gone", nor
  compute the share of frames a camera is missing in; it is not in DESIGN §8, which is silent on that.

All payloads are JSON with the Zenoh encoding ``application/json``. Requests never wait for Zenoh:
``publish_reply`` only puts onto a bounded queue (a full queue drops and counts); the thread opens the
session (retrying while no router answers) and publishes.

Nothing is lost to a router outage or a monitor restart within the cache's bound: the fleet keys and the
health key are published with Zenoh's *advanced publishers* (``zenoh.ext``): each key keeps its last
``cache_samples`` samples (``--events-cache``), numbers them, announces itself (publisher detection) and
sends a heartbeat with its last sequence number every ``heartbeat_s``, so an advanced subscriber (the
monitor) notices a gap, asks this cache for what it missed, and a monitor that starts late asks it for the
cached past. So a sample is published (into the cache) even while no router or peer is connected; what
is certainly lost is counted in ``m2occ_events_dropped_total``: the queue full, no session at all, or,
during a disconnection, samples pushed out of a key's cache before anyone could fetch them. Bounds:
at most ``max_vehicles`` vehicles keep publishers (least recently used first out; its cache with it),
so the cache holds at most ``2 * max_vehicles * cache_samples`` samples; each costs ~580 bytes of resident
memory (payload ~180-280 bytes of JSON plus Zenoh's sample; ``tests/bench/bench_events.py``), so the
defaults (256 vehicles x 2 keys x 256 samples) bound it at ~75 MiB.
Each fleet sample also carries ``boot`` (random per process start) and ``seq`` (this boot's count of frames
published, per vehicle), so a monitor can tell a restarted service from a gap. Vehicle ids are validated by the request schema
(letters, digits, ``_-.``), and checked again here, so a request cannot publish outside its key space.
``close`` undeclares everything and closes the session within a bounded time.

ROS 2 (``ros2_diagnostics``, off by default): on the same session, a ``diagnostic_msgs/msg/DiagnosticArray``
on ``/diagnostics`` every second, exactly as rmw_zenoh writes it (``m2occ.ros2``), with one status per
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
from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from m2occ.keys import TRACE_ID, alive_key, frame_key, health_key, safe_chunk, views_key, zenoh_config

from service.engine import Reply
from service.metrics import Metrics
from service.tracing import publish_span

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
    queue_size: int = 1024
    multicast_scouting: bool = False
    ros2_diagnostics: bool = False
    ros2_domain: int = 0
    ros2_period_s: float = 1.0
    missing_window_s: float = 60.0
    cache_samples: int = 256  # per key (vehicle x frame/views); see the bound in the module docstring
    max_vehicles: int = 256  # one instance serves ~10 frames/s: far fewer vehicles publish at once
    heartbeat_s: float = 1.0


def views_event(reply: Reply, instance: str) -> dict:
    p = reply.prediction
    missing = p.missing
    recon = p.reconstructed
    level = "ERROR" if len(missing) >= len(p.views) - 1 else "WARN"
    return {"vehicle": reply.request.vehicle_id, "frame_id": reply.request.frame_id,
            "timestamp_us": reply.request.timestamp_us, "missing": missing, "reconstructed": recon,
            "level": level, "instance": instance, "request_id": reply.request_id}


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
        self._seq: dict[str, int] = {}  # vehicle -> frames published by this boot (touched by the request path)
        self._seq_lock = threading.Lock()

    # -- request path (any thread): never blocks ------------------------------------------------------
    def publish_reply(self, reply: Reply) -> None:
        if reply.prediction.missing and self.cfg.ros2_diagnostics:
            with self._missing_lock:
                self._missing.append((time.monotonic(), tuple(reply.prediction.missing)))
        vid = reply.request.vehicle_id or "unknown"
        if not safe_chunk(vid):
            self.metrics.events_dropped.inc()
            return
        with self._seq_lock:
            seq = self._seq[vid] = self._seq.get(vid, -1) + 1
        tag = {"instance": self.cfg.instance, "boot": self.boot, "seq": seq}
        if reply.trace_id:
            tag[TRACE_ID] = reply.trace_id
        items = [(frame_key(self.cfg.prefix, vid), {"vehicle": vid, "frame_id": reply.request.frame_id,
                                          "timestamp_us": reply.request.timestamp_us,
                                          "missing": reply.prediction.missing, **tag})]
        if reply.prediction.missing:
            ev = views_event(reply, self.cfg.instance)
            ev.update(vehicle=vid, **tag)
            items.append((views_key(self.cfg.prefix, vid), ev))
        for key, payload in items:
            try:
                self._q.put_nowait((key, payload, reply.trace))
            except queue.Full:
                self.metrics.events_dropped.inc()

    # -- lifecycle ------------------------------------------------------------------------------------
    def start(self) -> None:
        if not self.cfg.enabled:
            return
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
                                               timestamping=True))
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
        """This instance's DiagnosticStatus (``m2occ.ros2.Status``) from its health."""
        from m2occ.ros2 import Status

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
            from m2occ.ros2 import DiagnosticsPublisher

            diag = DiagnosticsPublisher(session, f"m2occ_{cfg.instance}", cfg.ros2_domain)
        next_diag = 0.0
        pubs: OrderedDict[str, object] = OrderedDict()  # least recently used first
        held: dict[str, int] = {}  # samples put on each key while disconnected (the cache must hold them)
        next_health = 0.0
        last_check, connected = 0.0, False
        try:
            while not self._stop.is_set():
                now = time.monotonic()
                if now - last_check > 0.5:
                    connected = self._is_connected(session)
                    if connected:
                        held.clear()
                    self.connected = connected
                    last_check = now
                if now >= next_health:
                    health_pub.put(json.dumps(self.health()))
                    next_health = now + cfg.health_period_s
                if diag is not None and now >= next_diag:
                    if connected:
                        diag.publish([self.ros2_status()])
                    else:
                        self.metrics.ros2_dropped.inc()
                    next_diag = now + cfg.ros2_period_s
                try:
                    key, payload, trace = self._q.get(timeout=0.1)
                except queue.Empty:
                    continue
                pub = pubs.get(key)
                if pub is None:
                    while len(pubs) >= 2 * cfg.max_vehicles:  # bounded: the least recently used vehicle goes
                        _, old = pubs.popitem(last=False)
                        _quiet(old.undeclare)
                    pub = pubs[key] = self._advanced(session, key, cfg.cache_samples)
                pubs.move_to_end(key)
                traced = trace is not None and self.tracer is not None
                with publish_span(self.tracer, trace, key) if traced else contextlib.nullcontext():
                    pub.put(json.dumps(payload))
                self.metrics.events_published.inc()
                if not connected:  # no subscriber can have it yet: it lives in the cache until one asks
                    held[key] = held.get(key, 0) + 1
                    if held[key] > cfg.cache_samples:  # it pushed an older, never fetched sample out
                        self.metrics.events_dropped.inc()
        except Exception:
            log.exception("event thread failed")
        finally:
            for p in pubs.values():
                _quiet(p.undeclare)
            if diag is not None:
                _quiet(diag.close)
            _quiet(health_pub.undeclare)
            _quiet(queryable.undeclare)
            _quiet(token.undeclare)
            _quiet(session.close)
            self.session = None
            self._drain_as_dropped()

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
