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

from m2occ.keys import ANY, alive_key, frame_key, health_key, views_key, zenoh_config

from m2occ_monitor.aggregate import FleetState

log = logging.getLogger("m2occ.monitor")


def _json(sample) -> dict | None:
    try:
        d = json.loads(sample.payload.to_string())
        return d if isinstance(d, dict) else None
    except (ValueError, UnicodeDecodeError):
        return None


HISTORY_QUERY_TIMEOUT_MS = 60_000


class ZenohFeed:
    """Opens a session and keeps ``state`` up to date until ``close``."""

    def __init__(self, state: FleetState, prefix: str = "m2occ", mode: str = "peer", connect: list[str] | None = None,
                 listen: list[str] | None = None) -> None:
        import zenoh

        self.state = state
        self.prefix = prefix
        import zenoh.ext as zx

        cfg = zenoh_config(mode, connect or [], listen or [])
        # History and recovery are queries to the services' caches; a busy service (or a router that just came
        # back to every publisher at once) can answer after Zenoh's default 10 s, and a timed-out history query
        # is not retried: the monitor would silently miss a vehicle's past. Wait longer instead.
        cfg.insert_json5("queries_default_timeout", str(HISTORY_QUERY_TIMEOUT_MS))
        self.session = zenoh.open(cfg)
        s = self.session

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
        for sub in [*self._listeners, *self._subs]:
            try:
                sub.undeclare()
            except Exception:  # best effort at exit
                pass
        self.session.close()
