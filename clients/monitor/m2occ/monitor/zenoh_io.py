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
payload and its key to a bounded backlog (``backlog`` samples; a full backlog drops the sample and counts it,
``FleetState.on_backlog_full``, and its frames show as lost), and one worker thread parses and aggregates,
so a slow moment of the aggregate (a snapshot of thousands of vehicles) never stalls Zenoh's threads.

**Nothing a sample holds stops the ingest.** Every sample is checked (``m2occ.monitor.samples``); whatever fails,
however it fails, is a rejection counted with its reason, and the first of each reason is logged. Should the
worker die anyway, it is started again and counted (``restarts``, ``m2occ_monitor_ingest_restarts_total``), and
the monitor reports not ready until it runs (``problem``).
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from concurrent.futures import ThreadPoolExecutor

from m2occ.fleet.zenoh import ZenohTLS, zenoh_config
from m2occ.monitor import samples
from m2occ.monitor.aggregate import FleetState
from m2occ.monitor.samples import Rejection
from m2occ.proto.keys import ANY, PARTITIONS, alive_key, frames_key, health_key, shard_partitions

log = logging.getLogger("m2occ.monitor")

PAST_QUERY_TIMEOUT_S = 30.0


class LinkStatus:
    """Why the router's mutual-TLS link cannot open, while it cannot (``probe``), for ``/readyz`` and the log."""

    def __init__(self) -> None:
        self.problem: str | None = None

    def probe(self, endpoints: list[str], tls: ZenohTLS) -> None:
        """Say at error level why a ``tls/`` endpoint's link cannot open (``m2occ.fleet.tls_check.report_links``):
        Zenoh itself only retries, reporting a refused handshake as a timeout."""
        from m2occ.fleet.tls_check import report_links

        self.problem = report_links(endpoints, tls, log)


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
        self._backlog: deque[tuple[str, bytes, float | None]] = deque()  # (key, payload, published)
        self.restarts = 0  # ingest workers started again after one died
        self._logged: set[str] = set()  # rejection reasons already logged
        self._wake = threading.Event()
        self._closed = threading.Event()
        self._fetched: set[tuple[str, str, int]] = set()  # sources whose cached past this feed has asked for
        self._warned_partitions = False
        self._fetcher = ThreadPoolExecutor(max_workers=1, thread_name_prefix="m2occ-monitor-past")
        self._worker = self._start_worker()
        self.session = zenoh.open(zenoh_config(mode, connect or [], listen or [], tls=tls))
        s = self.session

        def advanced(key: str, callback, count_misses: bool = True):
            sub = zx.declare_advanced_subscriber(
                s, key, callback, history=zx.HistoryConfig(detect_late_publishers=True),
                recovery=zx.RecoveryConfig(heartbeat=True), subscriber_detection=False)  # no token: see zenoh_acl
            if count_misses:
                self._listeners.append(sub.sample_miss_listener(lambda miss: self.state.on_miss(miss.nb)))
            return sub

        self._listeners: list = []
        self.mode = mode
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
        self._backlog.append((str(sample.key_expr), sample.payload.to_bytes(),
                              ts.get_time().timestamp() if ts is not None else None))
        self._wake.set()

    def _on_health(self, sample) -> None:
        try:
            d = samples.parse(sample.payload.to_bytes())
            checked = d if isinstance(d, Rejection) else samples.health(d)
        except Exception as exc:  # never out of Zenoh's callback
            checked = Rejection("error", f"{type(exc).__name__} checking a health sample")
        if isinstance(checked, Rejection):
            self._rejected(str(sample.key_expr), checked)
        else:
            self.state.on_health(self._instance_of(str(sample.key_expr)), checked)

    def _on_alive(self, sample) -> None:
        import zenoh

        self.state.on_alive(self._instance_of(str(sample.key_expr)), sample.kind == zenoh.SampleKind.PUT)

    @staticmethod
    def _instance_of(key: str) -> str:
        parts = key.split("/")
        return parts[-2] if len(parts) >= 2 else key

    # -- the worker: parse and aggregate -----------------------------------------------------------------
    def _start_worker(self) -> threading.Thread:
        worker = threading.Thread(target=self._supervise, name="m2occ-monitor-ingest", daemon=True)
        worker.start()
        return worker

    def _supervise(self) -> None:
        """Run the ingest until close; a worker that dies (an error outside any one sample's checks) is started
        again, counted and logged."""
        while not self._closed.is_set():
            try:
                self._drain()
            except BaseException:  # noqa: BLE001 - the ingest must go on whatever one pass raised
                self.restarts += 1
                log.exception("monitor ingest failed; started again (restart %d)", self.restarts)
                time.sleep(0.1)

    def _drain(self) -> None:
        while not self._closed.is_set():
            self._wake.wait(0.2)
            self._wake.clear()
            while self._backlog:
                key, payload, published = self._backlog.popleft()
                try:
                    self._ingest(key, payload, published)
                except Exception as exc:  # a check that raised instead of saying why: the sample's fault
                    if "error" not in self._logged:  # and a bug of the checks: its traceback, once
                        log.exception("checking a sample on %s raised", key[:200])
                    self._rejected(key, Rejection("error", f"{type(exc).__name__} while checking"))

    def _ingest(self, key: str, payload: bytes, published: float | None) -> None:
        batch = samples.parse(payload)
        if isinstance(batch, Rejection):
            self._rejected(key, batch)
            return
        problem = self.state.on_batch(batch, now=time.time(), published=published, key=self._source_of(key))
        if problem is not None:
            self._log_rejection(key, problem)
            return
        self._first_of_source(batch)

    def _source_of(self, key: str) -> tuple[int, str] | None:
        """(partition, instance) of a frame-stream key ``<prefix>/fleet/frames/<p>/<instance>`` (None: a reply of
        another key, the history of ``<key>/@adv/...``: its own source fields are checked)."""
        parts = key[len(self.prefix) + 1:].split("/") if key.startswith(self.prefix + "/") else []
        if len(parts) >= 4 and parts[:2] == ["fleet", "frames"] and parts[2].isdigit():
            return int(parts[2]), parts[3]
        return None

    def _rejected(self, key: str, rejection: Rejection) -> None:
        self.state.on_rejected(rejection.reason)
        self._log_rejection(key, rejection)

    def _log_rejection(self, key: str, rejection: Rejection) -> None:
        if rejection.reason not in self._logged:  # the first of each reason; the counts say the rest
            self._logged.add(rejection.reason)
            log.warning("rejected a sample on %s (%s: %s); further %s rejections are only counted",
                        key[:200], rejection.reason, rejection.detail, rejection.reason)

    def metrics(self, link: LinkStatus | None = None) -> list:
        """The feed's own metric families: ingest restarts, and whether it is ready."""
        from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily

        return [CounterMetricFamily("m2occ_monitor_ingest_restarts", "Ingest workers started again after one died",
                                    value=self.restarts),
                GaugeMetricFamily("m2occ_monitor_ready", "1 when the monitor is ready (its ingest running)",
                                  value=0 if self.problem(link) else 1)]

    def problem(self, link: LinkStatus | None = None) -> str | None:
        """Why the feed is not ready, or None: its ingest worker not running, or (in client mode) no router connected,
        with the reason ``link`` found."""
        if not self._worker.is_alive() and not self._closed.is_set():
            return "the ingest worker is not running"
        if self.mode == "client" and not self._closed.is_set() and not list(self.session.info.routers_zid()):
            return f"zenoh: no router connected ({(link and link.problem) or 'connecting'})"
        return None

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
