"""Zenoh subscriptions feeding a ``FleetState``: fleet frames and views, instance health, liveliness (with history).

Frames, views and health come through Zenoh *advanced subscribers* (``zenoh.ext``), the counterpart of the
service's advanced publishers (``service.events``): on start each asks the publishers' caches for their past
(``HistoryConfig``, late publishers too), and it follows their heartbeats to notice a gap and fetch what it
missed (``RecoveryConfig``), e.g. after a router outage. Samples Zenoh reports unrecoverable are counted
(``FleetState.on_miss``); duplicates and late (recovered) deliveries are sorted out by ``FleetState``.
"""

from __future__ import annotations

import json
import logging
from concurrent.futures import ThreadPoolExecutor

from m2occ.keys import ANY, alive_key, frame_key, health_key, safe_chunk, views_key, zenoh_config

from m2occ_monitor.aggregate import FleetState

log = logging.getLogger("m2occ.monitor")


def _json(sample) -> dict | None:
    try:
        d = json.loads(sample.payload.to_string())
        return d if isinstance(d, dict) else None
    except (ValueError, UnicodeDecodeError):
        return None


PAST_QUERY_TIMEOUT_S = 30.0


class ZenohFeed:
    """Opens a session and keeps ``state`` up to date until ``close``."""

    def __init__(self, state: FleetState, prefix: str = "m2occ", mode: str = "peer", connect: list[str] | None = None,
                 listen: list[str] | None = None) -> None:
        import zenoh

        self.state = state
        self.prefix = prefix
        import zenoh.ext as zx

        self.session = zenoh.open(zenoh_config(mode, connect or [], listen or []))
        s = self.session
        self._fetched: set[str] = set()  # vehicles whose cached past this feed has asked for
        self._fetcher = ThreadPoolExecutor(max_workers=1, thread_name_prefix="m2occ-monitor-past")

        def advanced(key: str, callback, count_misses: bool = True):
            sub = zx.declare_advanced_subscriber(
                s, key, callback, history=zx.HistoryConfig(detect_late_publishers=True),
                recovery=zx.RecoveryConfig(heartbeat=True), subscriber_detection=True)
            if count_misses:
                self._listeners.append(sub.sample_miss_listener(lambda miss: self.state.on_miss(miss.nb)))
            return sub

        self._listeners: list = []
        self._subs = [
            advanced(frame_key(prefix, ANY), self._on_frame),
            advanced(views_key(prefix, ANY), self._on_views),
            # health is state, not events: the service caches only the latest, so an outage's older ones are
            # skipped on purpose and not counted as missed
            advanced(health_key(prefix, ANY), self._on_health, count_misses=False),
            s.liveliness().declare_subscriber(alive_key(prefix, ANY), self._on_alive, history=True),
        ]

    def _instance_of(self, key: str) -> str:
        parts = key.split("/")
        return parts[-2] if len(parts) >= 2 else key

    def _on_frame(self, sample) -> None:
        d = _json(sample)
        if d is not None:
            ts = sample.timestamp
            self.state.on_frame(d, published=ts.get_time().timestamp() if ts is not None else None)
            vid = str(d.get("vehicle", ""))
            if vid and vid not in self._fetched and safe_chunk(vid):
                self._fetched.add(vid)
                self._fetcher.submit(self._fetch_past, vid)

    def _fetch_past(self, vid: str) -> None:
        """Ask the services' caches for everything they hold of vehicle ``vid`` (frame and views events).

        The advanced subscriber's own history query can lose this race: when a vehicle's live sample reaches
        it before the publisher's liveliness token (a monitor that starts during a router outage, then both
        arrive at once), zenoh-ext delivers the live sample and then drops every older one its history
        query returns. So the first frame of each vehicle triggers this query of the same caches (their queryable,
        ``<key>/@adv/**``); what was already delivered is a duplicate and counted once
        (``FleetState``: the service boot's sequence numbers)."""
        import zenoh

        for key, handle in ((frame_key(self.prefix, vid), self._on_frame), (views_key(self.prefix, vid), self._on_views)):
            try:
                replies = self.session.get(f"{key}/@adv/**", consolidation=zenoh.ConsolidationMode.NONE,
                                           accept_replies=zenoh.ReplyKeyExpr.ANY, timeout=PAST_QUERY_TIMEOUT_S)
                for reply in replies:
                    if reply.ok is not None:
                        handle(reply.ok)
            except Exception:  # a closed session at shutdown: nothing more to fetch
                return

    def _on_views(self, sample) -> None:
        d = _json(sample)
        if d is not None:
            self.state.on_views(d)

    def _on_health(self, sample) -> None:
        d = _json(sample)
        if d is not None:
            self.state.on_health(self._instance_of(str(sample.key_expr)), d)

    def _on_alive(self, sample) -> None:
        import zenoh

        self.state.on_alive(self._instance_of(str(sample.key_expr)), sample.kind == zenoh.SampleKind.PUT)

    def close(self) -> None:
        self._fetcher.shutdown(wait=False, cancel_futures=True)
        for sub in [*self._listeners, *self._subs]:
            try:
                sub.undeclare()
            except Exception:  # best effort at exit
                pass
        self.session.close()
