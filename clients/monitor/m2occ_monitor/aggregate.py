"""Fleet state from events: per-vehicle, per-camera dropout over sliding windows, alert levels, instances.

Input (JSON dicts, as published by ``service.events``): ``frame`` heartbeats (one per request, with the
list of missing cameras), ``views`` events (requests with missing views; kept as the recent-events
feed), ``health`` messages and instance liveliness (up / down).

Levels per (vehicle, camera), over the last ``window`` frames of that vehicle:
* ERROR — missing in every one of them (and at least ``min_frames`` frames seen);
* WARN  — missing in more than ``warn_share`` of them;
* OK    — otherwise.
A vehicle with no frame for ``stale_s`` seconds is STALE (whatever its cameras said). The vehicle's
level is its worst camera's. Rates over the last ``rate_window_s`` seconds are reported too
(frames per second and per-camera missing share). Instances: up while their liveliness token is
alive; their health level turns STALE when no health message came for ``stale_s``.
Everything is a pure function of the events and the clock passed in, so it is tested without Zenoh.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass, field

from m2occ.vocab import LEVELS, NUSCENES_CAMERAS

__all__ = ["LEVELS", "NUSCENES_CAMERAS", "FleetState", "Thresholds"]


@dataclass
class Thresholds:
    window: int = 50
    warn_share: float = 0.2
    min_frames: int = 5
    stale_s: float = 10.0
    rate_window_s: float = 60.0


@dataclass
class _Vehicle:
    frames: deque = field(default_factory=deque)  # (t, frozenset(missing))
    timed: deque = field(default_factory=deque)  # (t, frozenset(missing)) within rate_window_s
    total_frames: int = 0
    missing_total: dict = field(default_factory=dict)  # camera -> count since start
    last_seen: float = 0.0
    cameras: set = field(default_factory=set)


@dataclass
class _Instance:
    up: bool = False
    since: float = 0.0
    health: dict = field(default_factory=dict)
    last_health: float = 0.0


class FleetState:
    def __init__(self, thresholds: Thresholds | None = None, cameras: tuple[str, ...] = NUSCENES_CAMERAS,
                 recent: int = 50) -> None:
        self.t = thresholds or Thresholds()
        self.default_cameras = cameras
        self.vehicles: dict[str, _Vehicle] = {}
        self.instances: dict[str, _Instance] = {}
        self.recent: deque = deque(maxlen=recent)
        self.lock = threading.Lock()
        self.version = 0

    # -- inputs ---------------------------------------------------------------------------------------
    def on_frame(self, event: dict, now: float | None = None) -> None:
        now = time.time() if now is None else now
        vid = str(event.get("vehicle", "unknown"))
        missing = frozenset(str(c) for c in event.get("missing", []))
        with self.lock:
            v = self.vehicles.setdefault(vid, _Vehicle(cameras=set(self.default_cameras)))
            v.frames.append((now, missing))
            while len(v.frames) > self.t.window:
                v.frames.popleft()
            v.timed.append((now, missing))
            v.total_frames += 1
            for c in missing:
                v.missing_total[c] = v.missing_total.get(c, 0) + 1
                v.cameras.add(c)
            v.last_seen = now
            self.version += 1

    def on_views(self, event: dict, now: float | None = None) -> None:
        now = time.time() if now is None else now
        with self.lock:
            self.recent.appendleft({"t": now, **event})
            self.version += 1

    def on_health(self, instance: str, health: dict, now: float | None = None) -> None:
        now = time.time() if now is None else now
        with self.lock:
            inst = self.instances.setdefault(instance, _Instance())
            inst.health = dict(health)
            inst.last_health = now
            self.version += 1

    def on_alive(self, instance: str, up: bool, now: float | None = None) -> None:
        now = time.time() if now is None else now
        with self.lock:
            inst = self.instances.setdefault(instance, _Instance())
            if inst.up != up or inst.since == 0.0:
                inst.since = now
            inst.up = up
            self.version += 1

    # -- output ---------------------------------------------------------------------------------------
    def camera_level(self, missing_in: int, frames: int) -> str:
        if frames >= self.t.min_frames and missing_in == frames:
            return "ERROR"
        if frames and missing_in / frames > self.t.warn_share:
            return "WARN"
        return "OK"

    def snapshot(self, now: float | None = None) -> dict:
        now = time.time() if now is None else now
        with self.lock:
            vehicles = {}
            for vid, v in sorted(self.vehicles.items()):
                while v.timed and now - v.timed[0][0] > self.t.rate_window_s:
                    v.timed.popleft()
                n = len(v.frames)
                last = v.frames[-1][1] if v.frames else frozenset()
                cams = {}
                for c in sorted(v.cameras, key=_camera_order):
                    k = sum(1 for _, m in v.frames if c in m)
                    kt = sum(1 for _, m in v.timed if c in m)
                    cams[c] = {"level": self.camera_level(k, n), "missing_now": c in last, "missing_in_window": k,
                               "share": k / n if n else 0.0,
                               "share_rate_window": kt / len(v.timed) if v.timed else 0.0,
                               "missing_total": v.missing_total.get(c, 0)}
                stale = now - v.last_seen > self.t.stale_s
                worst = max((LEVELS.index(c["level"]) for c in cams.values()), default=0)
                vehicles[vid] = {
                    "level": "STALE" if stale else LEVELS[worst],
                    "last_seen_s_ago": round(now - v.last_seen, 2),
                    "frames_in_window": n,
                    "frames_total": v.total_frames,
                    "fps": round(len(v.timed) / self.t.rate_window_s, 3),
                    "cameras": cams,
                }
            instances = {}
            for iid, inst in sorted(self.instances.items()):
                level = inst.health.get("level", "OK") if inst.health else "OK"
                if inst.up and inst.last_health and now - inst.last_health > self.t.stale_s:
                    level = "STALE"
                instances[iid] = {"up": inst.up, "since_s_ago": round(now - inst.since, 2), "level": level,
                                  "health": inst.health}
            return {"time": now, "thresholds": self.t.__dict__, "vehicles": vehicles, "instances": instances,
                    "recent": list(self.recent)}


def _camera_order(c: str) -> tuple:
    return (NUSCENES_CAMERAS.index(c), c) if c in NUSCENES_CAMERAS else (99, c)
