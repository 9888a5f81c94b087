"""Zenoh subscriptions feeding a ``FleetState``: fleet frames and views, instance health, liveliness (with history)."""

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


class ZenohFeed:
    """Opens a session and keeps ``state`` up to date until ``close``."""

    def __init__(self, state: FleetState, prefix: str = "m2occ", mode: str = "peer", connect: list[str] | None = None,
                 listen: list[str] | None = None) -> None:
        import zenoh

        self.state = state
        self.prefix = prefix
        self.session = zenoh.open(zenoh_config(mode, connect or [], listen or []))
        s = self.session
        self._subs = [
            s.declare_subscriber(frame_key(prefix, ANY), self._on_frame),
            s.declare_subscriber(views_key(prefix, ANY), self._on_views),
            s.declare_subscriber(health_key(prefix, ANY), self._on_health),
            s.liveliness().declare_subscriber(alive_key(prefix, ANY), self._on_alive, history=True),
        ]

    def _instance_of(self, key: str) -> str:
        parts = key.split("/")
        return parts[-2] if len(parts) >= 2 else key

    def _on_frame(self, sample) -> None:
        d = _json(sample)
        if d is not None:
            self.state.on_frame(d)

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
        for sub in self._subs:
            try:
                sub.undeclare()
            except Exception:  # best effort at exit
                pass
        self.session.close()
