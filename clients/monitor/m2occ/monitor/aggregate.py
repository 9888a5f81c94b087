"""Fleet state from events: per-vehicle, per-camera dropout over sliding windows, alert levels, instances.

Input (JSON dicts, as published by ``m2occ.service.events``): batches of the fleet frame stream (``on_batch``: one
per Zenoh sample of ``fleet/frames/<partition>/<instance>``, one record per request with the list of its
missing cameras), single frame records (``on_frame``: tools and tests), ``health`` messages and instance
liveliness (up / down). Recent frames with missing views are kept as the recent-dropouts feed.

Levels per (vehicle, camera), over the last ``window`` frames of that vehicle:
* ERROR — missing in every one of them (and at least ``min_frames`` frames seen);
* WARN  — missing in more than ``warn_share`` of them;
* OK    — otherwise.
A vehicle with no frame for ``stale_s`` seconds is STALE (whatever its cameras said). The vehicle's
level is its worst camera's. Rates over the last ``rate_window_s`` seconds are reported too
(frames per second and per-camera missing share, in one-second bins). Instances: up while their
liveliness token is alive; their health level turns STALE when no health message came for ``stale_s``.
Everything is a pure function of the events and the clock passed in, so it is tested without Zenoh.

Delivery accounting. Events come through Zenoh advanced subscribers (``m2occ.monitor.zenoh_io``), which fetch
the cached past when the monitor starts and recover gaps after an outage, so a frame can arrive twice or late.
Every frame of the stream is numbered by its publisher: a *source* is one (service instance, boot, partition)
and numbers its frames 0, 1, 2, ... (``m2occ.service.events``). From that numbering alone:
* **duplicates**: a number of a source received again (history and live, a recovery) is counted once;
* **lost**: numbers between a source's lowest and highest received that never arrived, summed per publishing
  instance (``m2occ_monitor_frames_lost{source=...}``): exact, whatever the clients' ``frame_id``s are
  (timestamps, hex tokens, UUIDs, the same id twice) — a frame id is the client's and is shown, never parsed.
  A gap closed later by a recovery is no longer lost. A restarted service is a new boot, numbered from 0.
* **recovered**: frames whose batch arrived more than ``recovered_after_s`` after it was published (history
  or gap recovery rather than live delivery);
* **zenoh_missed**: samples (batches) Zenoh itself reported unrecoverable; their frames also show as lost once a
  later batch of the source arrives, so the two are reported side by side, never added;
* **backlog_dropped**: samples this monitor could not take in (its bounded backlog was full); their frames
  show as lost too.
* **rejected**: samples on a fleet key of the wrong shape (``batch_problem``: not a batch, wrong types, a frame
  that is not a record), or whose new vehicle ids would take the monitor past ``max_vehicles``; they change
  nothing else. A batch whose numbers were already seen (history and live, a replay) is not rejected but
  ``duplicates``: recovery sends earlier numbers of a boot on purpose, and either way nothing is counted twice.
A record without numbering (``on_frame`` without ``seq``) is always counted as new.

Cost: each frame is O(1) (the window's per-camera counts and the rate window's bins are kept up to date as
frames come and go); a snapshot or ``/metrics`` is one pass over the vehicles, never a rescan of their windows.
Memory per vehicle (measured by ``tests/bench/bench_monitor.py``): the window's ``window`` small ints, per-camera
counts, and at most ``rate_window_s`` one-second bins — ~10 KiB for a vehicle sending every second, bounded
whatever its rate. Sources are bounded too (``max_sources``, the least recently heard from settled first), and so are the
vehicles (``max_vehicles``): whoever publishes cannot grow the monitor without bound.
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict, deque
from dataclasses import dataclass
from functools import lru_cache

from m2occ.proto.vocab import LEVELS, NUSCENES_CAMERAS

__all__ = ["LEVELS", "NUSCENES_CAMERAS", "FleetState", "Seen", "Thresholds"]

MAX_CAMERAS = 64  # distinct camera names the monitor tracks (a mask bit each); more are counted, not tracked


@dataclass
class Thresholds:
    window: int = 50
    warn_share: float = 0.2
    min_frames: int = 5
    stale_s: float = 10.0
    rate_window_s: float = 60.0
    recovered_after_s: float = 1.0


class Seen:
    """The distinct integers seen of a sequence that mostly arrives in order, in bounded memory: the span
    ``[lo, top]`` settled, plus the numbers seen above it. ``add`` says whether ``n`` is new.

    A gap that stays open (a frame really lost) would keep every later number in ``above``; once more than
    ``max_pending`` wait there, the oldest gap is settled as lost (``skipped``) and the span moves past it,
    so a number of that gap arriving later still is taken for a duplicate."""

    __slots__ = ("above", "hi", "lo", "max_pending", "skipped", "top")

    def __init__(self, max_pending: int = 4096) -> None:
        self.lo: int | None = None
        self.top = -1  # every number in [lo, top] has been seen, but the ``skipped`` ones
        self.above: set[int] = set()
        self.hi = -1
        self.skipped = 0
        self.max_pending = max_pending

    def add(self, n: int) -> bool:
        if n == self.top + 1 and not self.above and self.lo is not None:  # the common case: the next one
            self.top = self.hi = n
            return True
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


@lru_cache(maxsize=4096)
def _bits(mask: int) -> tuple[int, ...]:
    """The set bits of ``mask``, lowest first."""
    return tuple(i for i in range(mask.bit_length()) if mask >> i & 1)


class _Vehicle:
    """One vehicle's counts, kept up to date frame by frame (no window is ever rescanned)."""

    __slots__ = ("bins", "cams", "last_seen", "missing_total", "rate_counts", "rate_n", "total", "win", "window")

    def __init__(self, cams: int, n_cams: int) -> None:
        self.window: deque[int] = deque()  # missing-camera masks of the last ``window`` frames
        self.win = [0] * n_cams  # per camera: frames of the window it is missing in
        self.missing_total = [0] * n_cams  # per camera: frames it was missing in, since the start
        self.total = 0
        self.last_seen = 0.0
        self.cams = cams  # mask of the cameras this vehicle has (the rig's, plus any seen missing)
        self.bins: deque[list[int]] = deque()  # [second, frames, missing per camera...] within the rate window
        self.rate_n = 0
        self.rate_counts = [0] * n_cams

    def grow(self, n_cams: int) -> None:
        for counts in (self.win, self.missing_total, self.rate_counts):
            counts.extend([0] * (n_cams - len(counts)))

    def add(self, mask: int, now: float, window: int, rate_window_s: float) -> None:
        if len(self.window) >= window:
            for b in _bits(self.window.popleft()):
                self.win[b] -= 1
        self.window.append(mask)
        self.total += 1
        self.last_seen = now
        sec = int(now)
        if not self.bins or self.bins[-1][0] < sec:
            self.bins.append([sec, 0])
        last = self.bins[-1]
        last[1] += 1
        self.rate_n += 1
        for b in _bits(mask):
            self.win[b] += 1
            self.missing_total[b] += 1
            self.rate_counts[b] += 1
            if len(last) <= b + 2:
                last.extend([0] * (b + 3 - len(last)))
            last[b + 2] += 1
        self.cams |= mask
        self.expire(now, rate_window_s)

    def expire(self, now: float, rate_window_s: float) -> None:
        """Drop the rate window's bins older than ``rate_window_s``."""
        cut = now - rate_window_s
        while self.bins and self.bins[0][0] + 1 <= cut:
            old = self.bins.popleft()
            self.rate_n -= old[1]
            for b, k in enumerate(old[2:]):
                self.rate_counts[b] -= k


@dataclass
class _Instance:
    up: bool = False
    since: float = 0.0
    last_health: float = 0.0
    health: dict | None = None


MAX_BATCH_FRAMES = 4096  # frames in one sample at most (the service sends <= 64)


def _count_ok(v: object) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


def batch_problem(batch: object) -> str | None:
    """What is wrong with a frame-stream sample, or None: a JSON object with ``frames`` a non-empty list (at most
    ``MAX_BATCH_FRAMES``) of records, each with a string ``vehicle`` (1..128 characters) and ``missing`` a list of
    camera names; numbered (``seq``) samples name their source (``instance``, ``boot`` strings, ``partition``) with
    non-negative integers."""
    if not isinstance(batch, dict):
        return "not an object"
    frames = batch.get("frames")
    if not isinstance(frames, list) or not 0 < len(frames) <= MAX_BATCH_FRAMES:
        return "frames is not a list of 1..4096 records"
    seq = batch.get("seq")
    if seq is not None:
        if not _count_ok(seq) or not _count_ok(batch.get("partition")):
            return "seq and partition must be non-negative integers"
        if not all(isinstance(batch.get(k), str) and 0 < len(batch[k]) <= 128 for k in ("instance", "boot")):
            return "instance and boot must be strings"
    for rec in frames:
        if not isinstance(rec, dict):
            return "a frame is not an object"
        vehicle, missing = rec.get("vehicle"), rec.get("missing", [])
        if not isinstance(vehicle, str) or not 0 < len(vehicle) <= 128:
            return "a frame's vehicle is not a string"
        if not isinstance(missing, list) or len(missing) > 64 or not all(isinstance(c, str) for c in missing):
            return "a frame's missing is not a list of camera names"
    return None


class FleetState:
    def __init__(self, thresholds: Thresholds | None = None, cameras: tuple[str, ...] = NUSCENES_CAMERAS,
                 recent: int = 50, max_sources: int = 4096, max_vehicles: int = 200_000) -> None:
        self.t = thresholds or Thresholds()
        self.vehicles: dict[str, _Vehicle] = {}
        self.camera_names: list[str] = []
        self._camera_bit: dict[str, int] = {}
        self._masks: dict[tuple, int] = {}
        for c in cameras:
            self._bit(c)
        self.default_mask = (1 << len(self.camera_names)) - 1
        self.instances: dict[str, _Instance] = {}
        self.recent: deque = deque(maxlen=recent)  # (t, record, instance) of recent frames with missing views
        self.lock = threading.Lock()
        self.version = 0
        self.recovered = 0
        self.duplicates = 0
        self.zenoh_missed = 0
        self.backlog_dropped = 0
        self.untracked_cameras = 0
        self.rejected = 0
        self.max_sources = max_sources
        self.max_vehicles = max_vehicles
        self.sources: OrderedDict[tuple[str, str, int], Seen] = OrderedDict()  # least recently heard first
        self.settled_lost: dict[str, int] = {}  # lost frames of sources no longer tracked, per instance

    # -- cameras ----------------------------------------------------------------------------------------
    def _bit(self, camera: str) -> int | None:
        bit = self._camera_bit.get(camera)
        if bit is None and len(self.camera_names) < MAX_CAMERAS:
            bit = self._camera_bit[camera] = len(self.camera_names)
            self.camera_names.append(camera)
            for v in self.vehicles.values():
                v.grow(len(self.camera_names))
        return bit

    def _mask(self, missing: object) -> int:
        """The camera mask of a record's ``missing`` list (call with the lock held)."""
        if not missing:
            return 0
        key = tuple(missing) if isinstance(missing, list) else (missing,)
        try:
            mask = self._masks.get(key)
        except TypeError:  # a malformed record (a list of lists, ...): its names as text
            key = tuple(str(c) for c in key)
            mask = self._masks.get(key)
        if mask is None:
            mask = 0
            for c in key:
                bit = self._bit(str(c))
                if bit is None:
                    self.untracked_cameras += 1
                else:
                    mask |= 1 << bit
            if len(self._masks) < 4096:
                self._masks[key] = mask
        return mask

    # -- inputs ---------------------------------------------------------------------------------------
    def on_batch(self, batch: dict, now: float | None = None, published: float | None = None) -> None:
        """One sample of the frame stream: ``{"instance", "boot", "partition", "seq", "frames": [...]}``;
        ``published`` (epoch s) is when the service published it, if the sample says. A sample of the wrong shape
        (``batch_problem``) is counted in ``rejected`` and changes nothing else."""
        now = time.time() if now is None else now
        if batch_problem(batch) is not None:
            self.on_rejected()
            return
        frames = batch["frames"]
        instance, boot, part, seq = batch.get("instance"), batch.get("boot"), batch.get("partition"), batch.get("seq")
        numbered = seq is not None
        late = published is not None and now - published > self.t.recovered_after_s
        with self.lock:
            if len(self.vehicles) + len(frames) > self.max_vehicles:  # near the bound: which ids would be new
                new = {str(r["vehicle"]) for r in frames} - self.vehicles.keys()
                if len(self.vehicles) + len(new) > self.max_vehicles:  # a flood of made-up vehicle ids
                    self.rejected += 1
                    self.version += 1
                    return
            seen = self._source(str(instance), str(boot), part) if numbered else None
            for i, rec in enumerate(frames):
                if seen is not None and not seen.add(seq + i):
                    self.duplicates += 1
                else:
                    self._count(rec, now, late, instance)
            self.version += 1

    def on_frame(self, event: dict, now: float | None = None, published: float | None = None) -> None:
        """One frame record; numbered (deduplicated, gaps counted) when it names ``instance``, ``boot``, ``seq``
        (and ``partition``, default 0) as a batch of one would."""
        self.on_batch({"instance": event.get("instance"), "boot": event.get("boot"),
                       "partition": event.get("partition", 0), "seq": event.get("seq"), "frames": [event]},
                      now, published)

    def _source(self, instance: str, boot: str, partition: int) -> Seen:
        key = (instance, boot, partition)
        seen = self.sources.get(key)
        if seen is None:
            seen = self.sources[key] = Seen()
            while len(self.sources) > self.max_sources:  # the least recently heard from is settled
                (inst, _, _), old = self.sources.popitem(last=False)
                self.settled_lost[inst] = self.settled_lost.get(inst, 0) + old.missing
        else:
            self.sources.move_to_end(key)
        return seen

    def _count(self, rec: dict, now: float, late: bool, instance: object) -> None:
        vid = str(rec.get("vehicle", "unknown"))
        mask = self._mask(rec.get("missing"))
        v = self.vehicles.get(vid)
        if v is None:
            v = self.vehicles[vid] = _Vehicle(self.default_mask, len(self.camera_names))
        v.add(mask, now, self.t.window, self.t.rate_window_s)
        if late:
            self.recovered += 1
        if mask:
            self.recent.append((now, rec, instance))

    def on_miss(self, count: int) -> None:
        """Zenoh reported ``count`` samples it could not recover."""
        with self.lock:
            self.zenoh_missed += count
            self.version += 1

    def on_rejected(self) -> None:
        """A sample of the wrong shape (not a JSON object, not a batch, wrong types: ``batch_problem``)."""
        with self.lock:
            self.rejected += 1
            self.version += 1

    def on_backlog_full(self) -> None:
        """The feed dropped a sample: its backlog was full."""
        with self.lock:
            self.backlog_dropped += 1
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

    def lost_by_source(self) -> dict[str, int]:
        """Frames known to exist (by their publisher's numbering) and never received, per publishing instance."""
        with self.lock:
            out = dict(self.settled_lost)
            for (inst, _, _), seen in self.sources.items():
                out[inst] = out.get(inst, 0) + seen.missing
            return out

    def _camera_order(self) -> list[int]:
        return sorted(range(len(self.camera_names)), key=lambda b: _camera_order(self.camera_names[b]))

    def _vehicle_view(self, v: _Vehicle, now: float, order: list[int]) -> dict:
        v.expire(now, self.t.rate_window_s)
        n = len(v.window)
        last = v.window[-1] if n else 0
        cams = {}
        worst = 0
        for b in order:
            if not v.cams >> b & 1:
                continue
            k, kt = v.win[b], v.rate_counts[b]
            level = self.camera_level(k, n)
            worst = max(worst, LEVELS.index(level))
            cams[self.camera_names[b]] = {
                "level": level, "missing_now": bool(last >> b & 1), "missing_in_window": k, "share": k / n if n else 0.0,
                "share_rate_window": kt / v.rate_n if v.rate_n else 0.0, "missing_total": v.missing_total[b]}
        stale = now - v.last_seen > self.t.stale_s
        return {"level": "STALE" if stale else LEVELS[worst], "last_seen_s_ago": round(now - v.last_seen, 2),
                "frames_in_window": n, "frames_total": v.total, "fps": round(v.rate_n / self.t.rate_window_s, 3),
                "cameras": cams}

    def snapshot(self, now: float | None = None, limit: int | None = None) -> dict:
        """The aggregate. ``limit``: only that many vehicles, the worst first (ERROR, WARN, STALE, OK; then by id),
        for pages that cannot show a whole fleet; ``summary`` counts every vehicle by level either way."""
        now = time.time() if now is None else now
        lost = self.lost_by_source()
        with self.lock:
            order = self._camera_order()
            views = {vid: self._vehicle_view(v, now, order) for vid, v in self.vehicles.items()}
            levels = dict.fromkeys(LEVELS, 0)
            for x in views.values():
                levels[x["level"]] += 1
            rank = {"ERROR": 0, "WARN": 1, "STALE": 2, "OK": 3}
            if limit is None:
                ids = sorted(views)
            else:
                ids = sorted(views, key=lambda vid: (rank[views[vid]["level"]], vid))[:max(0, limit)]
            vehicles = {vid: views[vid] for vid in ids}
            instances = {}
            for iid, inst in sorted(self.instances.items()):
                level = inst.health.get("level", "OK") if inst.health else "OK"
                if inst.up and inst.last_health and now - inst.last_health > self.t.stale_s:
                    level = "STALE"
                instances[iid] = {"up": inst.up, "since_s_ago": round(now - inst.since, 2), "level": level,
                                  "health": inst.health or {}}
            recent = [{"t": t, **rec, "instance": inst} for t, rec, inst in reversed(self.recent)]
            delivery = {"recovered": self.recovered, "lost": sum(lost.values()), "duplicates": self.duplicates,
                        "zenoh_missed": self.zenoh_missed, "backlog_dropped": self.backlog_dropped,
                        "rejected": self.rejected, "lost_by_source": lost}
            return {"time": now, "thresholds": self.t.__dict__, "vehicles": vehicles, "instances": instances,
                    "recent": recent, "delivery": delivery,
                    "summary": {"vehicles": len(views), "levels": levels, "shown": len(vehicles),
                                "frames": sum(v.total for v in self.vehicles.values())}}

    def metrics_text(self, now: float | None = None) -> str:
        """The aggregate in the Prometheus text format (the monitor's ``/metrics``), one pass over the vehicles."""
        now = time.time() if now is None else now
        lost = self.lost_by_source()
        with self.lock:
            order = self._camera_order()
            frames, missing = [], []
            for vid, v in sorted(self.vehicles.items()):
                frames.append(f'm2occ_monitor_frames_total{{vehicle="{vid}"}} {v.total}')
                missing += [f'm2occ_monitor_missing_total{{vehicle="{vid}",camera="{self.camera_names[b]}"}} '
                            f"{v.missing_total[b]}" for b in order if v.cams >> b & 1]
            counters = {"recovered": self.recovered, "duplicates": self.duplicates, "zenoh_missed": self.zenoh_missed,
                        "backlog_dropped": self.backlog_dropped, "rejected": self.rejected}
        lines = [
            "# HELP m2occ_monitor_frames_total Distinct frames received per vehicle",
            "# TYPE m2occ_monitor_frames_total counter", *frames,
            "# HELP m2occ_monitor_frames_lost Frames known to exist (their publisher's numbering) and never received, "
            "per publishing service instance",
            "# TYPE m2occ_monitor_frames_lost gauge",
            *(f'm2occ_monitor_frames_lost{{source="{s}"}} {n}' for s, n in sorted(lost.items())),
            "# HELP m2occ_monitor_missing_total Frames with the camera missing, per vehicle",
            "# TYPE m2occ_monitor_missing_total counter", *missing,
        ]
        for name, help_ in (("recovered", "Frames received late (cache history or gap recovery)"),
                            ("duplicates", "Frames received twice and counted once"),
                            ("zenoh_missed", "Samples Zenoh reported unrecoverable"),
                            ("backlog_dropped", "Samples dropped because the monitor's backlog was full"),
                            ("rejected", "Samples of the wrong shape on a fleet key, ignored")):
            lines += [f"# HELP m2occ_monitor_{name}_total {help_}", f"# TYPE m2occ_monitor_{name}_total counter",
                      f"m2occ_monitor_{name}_total {counters[name]}"]
        return "\n".join(lines) + "\n"


def _camera_order(c: str) -> tuple:
    return (NUSCENES_CAMERAS.index(c), c) if c in NUSCENES_CAMERAS else (99, c)
