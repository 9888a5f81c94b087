"""Zenoh subscriptions feeding a ``FleetState``: the fleet frame stream, instance health, liveliness (with history).

The frame stream and health come through Zenoh *advanced subscribers* (``zenoh.ext``), the counterpart of the
service's advanced publishers (``m2occ.service.events``): on start each asks the publishers' caches for their past
(``HistoryConfig``, late publishers too), and it follows their heartbeats to notice a gap and fetch what it
missed (``RecoveryConfig``), e.g. after a router outage. Samples Zenoh reports unrecoverable are counted
(``FleetState.on_miss``); duplicates and late (recovered) deliveries are sorted out by ``FleetState``.

**Shards.** ``shard=(i, n)`` follows only the partitions ``m2occ.proto.keys.shard_partitions(i, n, partitions)`` of the
frame stream (one subscription per partition key, ``<prefix>/fleet/frames/<p>/*``): n monitors behind a Zenoh
router split a fleet between them, each vehicle counted by exactly one (its partition is a hash of its id), and
Prometheus adds their ``/metrics`` up. Every shard still follows every instance's health and liveliness.

**Ingest off the callback.** Zenoh calls the callback on its own threads; the callback only appends the raw
payload to a bounded backlog (``backlog`` samples; a full backlog drops the sample and counts it,
``FleetState.on_backlog_full``, and its frames show as lost), and one worker thread parses and aggregates,
so a slow moment of the aggregate (a snapshot of thousands of vehicles) never stalls Zenoh's threads.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from collections import deque
from concurrent.futures import ThreadPoolExecutor

from m2occ.fleet.zenoh import ZenohTLS, zenoh_config
from m2occ.monitor.aggregate import FleetState
from m2occ.proto.keys import ANY, PARTITIONS, alive_key, frames_key, health_key, shard_partitions

log = logging.getLogger("m2occ.monitor")

PAST_QUERY_TIMEOUT_S = 30.0


def _json(payload: bytes) -> dict | None:
    try:
        d = json.loads(payload)
        return d if isinstance(d, dict) else None
    except (ValueError, UnicodeDecodeError):
        return None


class ZenohFeed:
    """Opens a session and keeps ``state`` up to date until ``close``."""

    def __init__(self, state: FleetState, prefix: str = "m2occ", mode: str = "peer", connect: list[str] | None = None,
                 listen: list[str] | None = None, shard: tuple[int, int] = (0, 1), partitions: int = PARTITIONS,
                 backlog: int = 100_000, tls: ZenohTLS | None = None) -> None:
        import zenoh
        import zenoh.ext as zx

        self.state = state
        self.prefix = prefix
        self.partitions = partitions
        shard_parts = shard_partitions(shard[0], shard[1], partitions)  # checks the shard before anything opens
        self.max_backlog = backlog
        self._backlog: deque[tuple[bytes, float | None]] = deque()
        self._wake = threading.Event()
        self._closed = threading.Event()
        self._fetched: set[tuple[str, str, int]] = set()  # sources whose cached past this feed has asked for
        self._warned_partitions = False
        self._fetcher = ThreadPoolExecutor(max_workers=1, thread_name_prefix="m2occ-monitor-past")
        self._worker = threading.Thread(target=self._drain, name="m2occ-monitor-ingest", daemon=True)
        self._worker.start()
        self.session = zenoh.open(zenoh_config(mode, connect or [], listen or [], tls=tls))
        s = self.session

        def advanced(key: str, callback, count_misses: bool = True):
            sub = zx.declare_advanced_subscriber(
                s, key, callback, history=zx.HistoryConfig(detect_late_publishers=True),
                recovery=zx.RecoveryConfig(heartbeat=True), subscriber_detection=True)
            if count_misses:
                self._listeners.append(sub.sample_miss_listener(lambda miss: self.state.on_miss(miss.nb)))
            return sub

        self._listeners: list = []
        frame_keys = [frames_key(prefix, ANY, ANY)] if shard[1] == 1 else [frames_key(prefix, p, ANY)
                                                                            for p in shard_parts]
        self._subs = [
            *(advanced(k, self._on_frames) for k in frame_keys),
            # health is state, not events: the service caches only the latest, so an outage's older ones are
            # skipped on purpose and not counted as missed
            advanced(health_key(prefix, ANY), self._on_health, count_misses=False),
            s.liveliness().declare_subscriber(alive_key(prefix, ANY), self._on_alive, history=True),
        ]

    # -- Zenoh's threads: enqueue only -------------------------------------------------------------------
    def _on_frames(self, sample) -> None:
        if len(self._backlog) >= self.max_backlog:
            self.state.on_backlog_full()
            return
        ts = sample.timestamp
        self._backlog.append((sample.payload.to_bytes(), ts.get_time().timestamp() if ts is not None else None))
        self._wake.set()

    def _on_health(self, sample) -> None:
        d = _json(sample.payload.to_bytes())
        if d is not None:
            self.state.on_health(self._instance_of(str(sample.key_expr)), d)

    def _on_alive(self, sample) -> None:
        import zenoh

        self.state.on_alive(self._instance_of(str(sample.key_expr)), sample.kind == zenoh.SampleKind.PUT)

    @staticmethod
    def _instance_of(key: str) -> str:
        parts = key.split("/")
        return parts[-2] if len(parts) >= 2 else key

    # -- the worker: parse and aggregate -----------------------------------------------------------------
    def _drain(self) -> None:
        while not self._closed.is_set():
            self._wake.wait(0.2)
            self._wake.clear()
            while self._backlog:
                payload, published = self._backlog.popleft()
                batch = _json(payload)
                if batch is None:
                    self.state.on_rejected()
                    continue
                self.state.on_batch(batch, now=time.time(), published=published)
                self._first_of_source(batch)

    def _first_of_source(self, batch: dict) -> None:
        """On a source's first batch: check its partition count, and fetch its cached past (``_fetch_past``)."""
        inst, boot, part = batch.get("instance"), batch.get("boot"), batch.get("partition")
        if not isinstance(inst, str) or not isinstance(part, int):
            return
        source = (inst, str(boot), part)
        if source in self._fetched:
            return
        self._fetched.add(source)
        if batch.get("partitions") != self.partitions and not self._warned_partitions:
            self._warned_partitions = True
            log.error("instance %s publishes %s partitions, this monitor expects %s: shards do not split the fleet "
                      "as configured (set the monitors' --partitions to the services' --events-partitions)",
                      inst, batch.get("partitions"), self.partitions)
        self._fetcher.submit(self._fetch_past, frames_key(self.prefix, part, inst))

    def _fetch_past(self, key: str) -> None:
        """Ask the publisher of ``key`` for everything its cache holds.

        The advanced subscriber's own history query can lose this race: when a publisher's live sample reaches
        it before the publisher's liveliness token (a monitor that starts during a router outage, then both
        arrive at once), zenoh-ext delivers the live sample and then drops every older one its history query
        returns. So the first batch of each source triggers this query of the same cache (its queryable,
        ``<key>/@adv/**``); what was already delivered is a duplicate and counted once (``FleetState``)."""
        import zenoh

        try:
            replies = self.session.get(f"{key}/@adv/**", consolidation=zenoh.ConsolidationMode.NONE,
                                       accept_replies=zenoh.ReplyKeyExpr.ANY, timeout=PAST_QUERY_TIMEOUT_S)
            for reply in replies:
                if reply.ok is not None:
                    self._on_frames(reply.ok)
        except Exception:  # a closed session at shutdown: nothing more to fetch
            return

    def backlog(self) -> int:
        """Samples waiting for the worker."""
        return len(self._backlog)

    def close(self) -> None:
        self._fetcher.shutdown(wait=False, cancel_futures=True)
        for sub in [*self._listeners, *self._subs]:
            try:
                sub.undeclare()
            except Exception:  # best effort at exit
                pass
        self.session.close()
        self._closed.set()
        self._wake.set()
        self._worker.join(5)
