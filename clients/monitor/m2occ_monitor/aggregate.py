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

Delivery accounting (the events come through Zenoh advanced subscribers, ``m2occ_monitor.zenoh_io``, which
fetch the cached past when the monitor starts and recover gaps after an outage, so a frame can arrive twice
or late):
* **duplicates** (the same event delivered twice, e.g. history and live) are counted once: an event is
  known by the publishing service boot's sequence number (``boot``/``seq``, ``service.events``), or, from a
  service without them, by the number its ``frame_id`` ends in; a client that sends the same frame twice
  makes two events, and both count;
* **recovered**: frames that arrived more than ``recovered_after_s`` after they were published (history or
  gap recovery rather than live delivery);
* **lost**: frames the monitor has not seen although a later frame of the same vehicle shows they exist —
  gaps in the vehicle's frame numbers (which also shows what a restarted service's cache took with it,
  and frames its clients could not deliver at all), else gaps in a service boot's sequence; plus
  ``zenoh_missed``, samples Zenoh itself reported unrecoverable.
"""

from __future__ import annotations

import re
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
    recovered_after_s: float = 1.0


_NUMBER = re.compile(r"(\d+)$")


class Seen:
    """The distinct integers seen of a sequence that mostly arrives in order, in bounded memory: the span
    ``[lo, top]`` settled, plus the numbers seen above it. ``add`` says whether ``n`` is new.

    A gap that stays open (a frame really lost) would keep every later number in ``above``; once more than
    ``max_pending`` wait there, the oldest gap is settled as lost (``skipped``) and the span moves past it,
    so a number of that gap arriving later still is taken for a duplicate."""

    def __init__(self, max_pending: int = 4096) -> None:
        self.lo: int | None = None
        self.top = -1  # every number in [lo, top] has been seen, but the ``skipped`` ones
        self.above: set[int] = set()
        self.hi = -1
        self.skipped = 0
        self.max_pending = max_pending

    def add(self, n: int) -> bool:
        if self.lo is None:
            self.lo, self.top, self.hi = n, n, n
            return True
        if n < self.lo:  # earlier than anything seen (history arriving after live samples)
            self.above.update(range(self.lo, self.top + 1))
            self.lo, self.top = n, n
        elif n <= self.top or n in self.above:
            return False
        else:
            self.above.add(n)
        self._advance()
        while len(self.above) > self.max_pending:  # settle the oldest gap as lost
            nxt = min(self.above)
            self.skipped += nxt - self.top - 1
            self.top = nxt
            self.above.discard(nxt)
            self._advance()
        self.hi = max(self.hi, n)
        return True

    def _advance(self) -> None:
        while self.top + 1 in self.above:
            self.top += 1
            self.above.discard(self.top)

    @property
    def count(self) -> int:
        return 0 if self.lo is None else self.top - self.lo + 1 - self.skipped + len(self.above)

    @property
    def missing(self) -> int:
        """Numbers between the lowest and the highest seen that have not been seen."""
        return 0 if self.lo is None else self.hi - self.lo + 1 - self.count


@dataclass
class _Vehicle:
    frames: deque = field(default_factory=deque)  # (t, frozenset(missing))
    timed: deque = field(default_factory=deque)  # (t, frozenset(missing)) within rate_window_s
    total_frames: int = 0
    missing_total: dict = field(default_factory=dict)  # camera -> count since start
    last_seen: float = 0.0
    cameras: set = field(default_factory=set)
    numbered: Seen = field(default_factory=Seen)  # by the frame_id's trailing number
    boots: dict = field(default_factory=dict)  # service boot -> Seen of its sequence numbers
    recent_views: deque = field(default_factory=lambda: deque(maxlen=512))

    def first_time(self, event: dict) -> bool:
        """Whether this frame event is new (False for the same event delivered twice)."""
        m = _NUMBER.search(str(event.get("frame_id", "")))
        if "boot" in event and isinstance(event.get("seq"), int):  # the publishing boot's own numbering: exact
            new = self.boots.setdefault(str(event["boot"]), Seen()).add(event["seq"])
            if new and m:
                self.numbered.add(int(m.group(1)))
            return new
        if m:  # an older service without boot/seq: the frame number is all there is
            return self.numbered.add(int(m.group(1)))
        return True  # nothing to tell a duplicate by

    @property
    def lost(self) -> int:
        if self.numbered.lo is not None:
            return self.numbered.missing
        return sum(b.missing for b in self.boots.values())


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
        self.recovered = 0
        self.duplicates = 0
        self.zenoh_missed = 0

    def _vehicle(self, vid: str) -> _Vehicle:
        """The state of vehicle ``vid``, made on its first event (call with the lock held)."""
        return self.vehicles.setdefault(vid, _Vehicle(cameras=set(self.default_cameras)))

    # -- inputs ---------------------------------------------------------------------------------------
    def on_frame(self, event: dict, now: float | None = None, published: float | None = None) -> None:
        """A frame heartbeat; ``published`` (epoch s) is when the service published it, if the sample says."""
        now = time.time() if now is None else now
        vid = str(event.get("vehicle", "unknown"))
        missing = frozenset(str(c) for c in event.get("missing", []))
        with self.lock:
            v = self._vehicle(vid)
            if not v.first_time(event):
                self.duplicates += 1
                return
            if published is not None and now - published > self.t.recovered_after_s:
                self.recovered += 1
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
        vid = str(event.get("vehicle", "unknown"))
        key = (event.get("frame_id"), event.get("boot"), event.get("seq"))
        with self.lock:
            v = self._vehicle(vid)
            if key in v.recent_views:  # delivered twice (history + live)
                return
            v.recent_views.append(key)
            self.recent.appendleft({"t": now, **event})
            self.version += 1

    def on_miss(self, count: int) -> None:
        """Zenoh reported ``count`` samples it could not recover."""
        with self.lock:
            self.zenoh_missed += count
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
                    "frames_lost": v.lost,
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
            delivery = {"recovered": self.recovered, "lost": sum(v["frames_lost"] for v in vehicles.values()),
                        "duplicates": self.duplicates, "zenoh_missed": self.zenoh_missed}
            return {"time": now, "thresholds": self.t.__dict__, "vehicles": vehicles, "instances": instances,
                    "recent": list(self.recent), "delivery": delivery}

    def metrics_text(self, now: float | None = None) -> str:
        """The aggregate in the Prometheus text format (the monitor's ``/metrics``)."""
        snap = self.snapshot(now)
        d = snap["delivery"]
        lines = [
            "# HELP m2occ_monitor_frames_total Distinct frames received per vehicle", "# TYPE m2occ_monitor_frames_total counter",
            *(f'm2occ_monitor_frames_total{{vehicle="{v}"}} {x["frames_total"]}' for v, x in snap["vehicles"].items()),
            "# HELP m2occ_monitor_frames_lost Frames known to exist (by frame number or sequence) and never received",
            "# TYPE m2occ_monitor_frames_lost gauge",
            *(f'm2occ_monitor_frames_lost{{vehicle="{v}"}} {x["frames_lost"]}' for v, x in snap["vehicles"].items()),
            "# HELP m2occ_monitor_missing_total Frames with the camera missing, per vehicle",
            "# TYPE m2occ_monitor_missing_total counter",
            *(f'm2occ_monitor_missing_total{{vehicle="{v}",camera="{c}"}} {cam["missing_total"]}'
              for v, x in snap["vehicles"].items() for c, cam in x["cameras"].items()),
        ]
        for name, help_ in (("recovered", "Frames received late (cache history or gap recovery)"),
                            ("duplicates", "Frames received twice and counted once"),
                            ("zenoh_missed", "Samples Zenoh reported unrecoverable")):
            lines += [f"# HELP m2occ_monitor_{name}_total {help_}", f"# TYPE m2occ_monitor_{name}_total counter",
                      f"m2occ_monitor_{name}_total {d[name]}"]
        return "\n".join(lines) + "\n"


def _camera_order(c: str) -> tuple:
    return (NUSCENES_CAMERAS.index(c), c) if c in NUSCENES_CAMERAS else (99, c)
