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
* **lost**: numbers between a source's first and highest received that never arrived, summed per publishing
  instance (``m2occ_monitor_frames_lost{source=...}``): exact, whatever the clients' ``frame_id``s are
  (timestamps, hex tokens, UUIDs, the same id twice) — a frame id is the client's and is shown, never parsed.
  A gap closed later by a recovery is no longer lost. A restarted service is a new boot, numbered from 0.
* **recovered**: frames whose batch arrived more than ``recovered_after_s`` after it was published (history
  or gap recovery rather than live delivery);
* **zenoh_missed**: samples (batches) Zenoh itself reported unrecoverable; their frames also show as lost once a
  later batch of the source arrives, so the two are reported side by side, never added;
* **backlog_dropped**: samples this monitor could not take in (its bounded backlog was full); their frames
  show as lost too.
* **rejected**: samples that fail a check of ``m2occ.monitor.samples`` (size, nesting depth, JSON, types, ranges,
  names, unknown fields dropped), a batch on the key of another instance or partition than its own (``key``), one
  that jumps its source's numbering by more than ``MAX_SEQ_JUMP`` (``jump``), or whose new vehicle ids would take
  the monitor past ``max_vehicles`` (``vehicles``); counted per reason (``rejections``), they change nothing else.
* **numbers going backwards**: a number below the first one received of its source is that source's past
  (history and gap recovery deliver earlier numbers on purpose): counted once as a frame if new, a duplicate
  otherwise, and never a loss: losses are counted only between the first number received and the highest, so no
  sample can make the monitor count frames that were never sent.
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

from m2occ.monitor import samples
from m2occ.monitor.samples import Rejection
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

    ``lo`` is the first number received. Numbers below it (the source's past, from history or recovery) are kept
    apart in ``below`` (at most ``max_pending``; beyond, they are taken for duplicates) and never make a gap: what
    was before the first number received is not known to be lost. A gap that stays open above (a frame really
    lost) would keep every later number in ``above``; once more than ``max_pending`` wait there, the oldest gap is
    settled as lost (``skipped``) and the span moves past it, so a number of that gap arriving later still is
    taken for a duplicate."""

    __slots__ = ("above", "below", "hi", "lo", "max_pending", "skipped", "top")

    def __init__(self, max_pending: int = 4096) -> None:
        self.lo: int | None = None
        self.top = -1  # every number in [lo, top] has been seen, but the ``skipped`` ones
        self.above: set[int] = set()
        self.below: set[int] = set()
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
        if n < self.lo:  # the source's past (history arriving after live samples): new once, never a gap
            if n in self.below or len(self.below) >= self.max_pending:
                return False
            self.below.add(n)
            return True
        if n <= self.top or n in self.above:
            return False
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
        if self.lo is None:
            return 0
        return self.top - self.lo + 1 - self.skipped + len(self.above) + len(self.below)

    @property
    def missing(self) -> int:
        """Numbers between the first received and the highest seen that have not been seen."""
        return 0 if self.lo is None else self.hi - self.lo + 1 - (self.count - len(self.below))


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
        self.rejections: dict[str, int] = dict.fromkeys(samples.REASONS, 0)  # rejected, by reason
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

    def _mask(self, missing: list[str]) -> int:
        """The camera mask of a checked record's ``missing`` list of names (call with the lock held)."""
        if not missing:
            return 0
        key = tuple(missing)
        mask = self._masks.get(key)
        if mask is None:
            mask = 0
            for c in key:
                bit = self._bit(c)
                if bit is None:
                    self.untracked_cameras += 1
                else:
                    mask |= 1 << bit
            if len(self._masks) < 4096:
                self._masks[key] = mask
        return mask

    # -- inputs ---------------------------------------------------------------------------------------
    def on_batch(self, batch: object, now: float | None = None, published: float | None = None,
                 key: tuple[int, str] | None = None) -> Rejection | None:
        """One sample of the frame stream: ``{"instance", "boot", "partition", "seq", "frames": [...]}``;
        ``published`` (epoch s) is when the service published it, if the sample says; ``key`` the (partition,
        instance) of the key it came on, which must be the batch's own. A sample that fails a check is counted in
        ``rejected`` (and ``rejections`` by reason), changes nothing else, and is returned."""
        now = time.time() if now is None else now
        checked = samples.batch(batch) if isinstance(batch, dict) else Rejection("type", "not an object")
        if not isinstance(checked, Rejection) and key is not None and (
                (checked.get("partition"), checked.get("instance")) != key):
            checked = Rejection("key", f"a batch of {checked.get('instance')!r} partition {checked.get('partition')!r} "
                                f"on the key of {key[1]!r} partition {key[0]}")
        if isinstance(checked, Rejection):
            self.on_rejected(checked.reason)
            return checked
        frames = checked["frames"]
        instance, seq = checked.get("instance"), checked.get("seq")
        late = published is not None and now - published > self.t.recovered_after_s
        with self.lock:
            problem = self._bound_problem(checked)
            if problem is not None:
                self._reject(problem.reason)
                return problem
            seen = self._source(instance, checked["boot"], checked["partition"]) if seq is not None else None
            for i, rec in enumerate(frames):
                if seen is not None and not seen.add(seq + i):
                    self.duplicates += 1
                else:
                    self._count(rec, now, late, instance)
            self.version += 1
        return None

    def _bound_problem(self, checked: dict) -> Rejection | None:
        """A checked batch the monitor still refuses (call with the lock held): one that jumps its source's
        numbering by more than ``MAX_SEQ_JUMP``, or whose new vehicles would pass ``max_vehicles``."""
        seq, frames = checked.get("seq"), checked["frames"]
        if seq is not None:
            seen = self.sources.get((checked["instance"], checked["boot"], checked["partition"]))
            if seen is not None and seen.hi >= 0 and seq - seen.hi > samples.MAX_SEQ_JUMP:
                return Rejection("jump", f"seq {seq} after {seen.hi}: more than {samples.MAX_SEQ_JUMP} ahead")
        if len(self.vehicles) + len(frames) > self.max_vehicles:  # near the bound: which ids would be new
            new = {r["vehicle"] for r in frames} - self.vehicles.keys()
            if len(self.vehicles) + len(new) > self.max_vehicles:  # a flood of made-up vehicle ids
                return Rejection("vehicles", f"{len(new)} new vehicles past the bound of {self.max_vehicles}")
        return None

    def on_frame(self, event: dict, now: float | None = None, published: float | None = None) -> None:
        """One frame record; numbered (deduplicated, gaps counted) when it names ``instance``, ``boot``, ``seq``
        (and ``partition``, default 0) as a batch of one would."""
        self.on_batch({"instance": event.get("instance"), "boot": event.get("boot"),
                       "partition": event.get("partition", 0), "seq": event.get("seq"), "frames": [event]},
                      now, published)

    def _source(self, instance: str, boot: str, partition: int) -> Seen:  # call with the lock held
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
        vid = rec["vehicle"]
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

    def on_rejected(self, reason: str = "type") -> None:
        """A sample that failed a check (``m2occ.monitor.samples``), for ``reason`` (one of ``samples.REASONS``)."""
        with self.lock:
            self._reject(reason)

    def _reject(self, reason: str) -> None:
        self.rejected += 1
        self.rejections[reason] = self.rejections.get(reason, 0) + 1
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
                        "rejected": self.rejected, "rejected_by_reason": dict(self.rejections),
                        "lost_by_source": lost}
            return {"time": now, "thresholds": self.t.__dict__, "vehicles": vehicles, "instances": instances,
                    "recent": recent, "delivery": delivery,
                    "summary": {"vehicles": len(views), "levels": levels, "shown": len(vehicles),
                                "frames": sum(v.total for v in self.vehicles.values())}}

    def metrics(self) -> list:
        """The aggregate as Prometheus metric families (prometheus_client's, which escape every label value), one
        pass over the vehicles: what the monitor's ``/metrics`` serves (``metrics_text``)."""
        from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily

        lost = self.lost_by_source()
        frames = CounterMetricFamily("m2occ_monitor_frames", "Distinct frames received per vehicle", labels=["vehicle"])
        missing = CounterMetricFamily("m2occ_monitor_missing", "Frames with the camera missing, per vehicle",
                                      labels=["vehicle", "camera"])
        lost_f = GaugeMetricFamily("m2occ_monitor_frames_lost", "Frames known to exist (their publisher's numbering) "
                                   "and never received, per publishing service instance", labels=["source"])
        for s, n in sorted(lost.items()):
            lost_f.add_metric([s], n)
        by_reason = CounterMetricFamily("m2occ_monitor_rejections", "Samples rejected, by the check they failed",
                                        labels=["reason"])
        with self.lock:
            order = self._camera_order()
            for vid, v in sorted(self.vehicles.items()):
                frames.add_metric([vid], v.total)
                for b in order:
                    if v.cams >> b & 1:
                        missing.add_metric([vid, self.camera_names[b]], v.missing_total[b])
            for reason, n in sorted(self.rejections.items()):
                by_reason.add_metric([reason], n)
            counters = {"recovered": self.recovered, "duplicates": self.duplicates, "zenoh_missed": self.zenoh_missed,
                        "backlog_dropped": self.backlog_dropped, "rejected": self.rejected}
        families = [frames, lost_f, missing, by_reason]
        for name, help_ in (("recovered", "Frames received late (cache history or gap recovery)"),
                            ("duplicates", "Frames received twice and counted once"),
                            ("zenoh_missed", "Samples Zenoh reported unrecoverable"),
                            ("backlog_dropped", "Samples dropped because the monitor's backlog was full"),
                            ("rejected", "Samples on a fleet key that failed a check, ignored")):
            families.append(CounterMetricFamily(f"m2occ_monitor_{name}", help_, value=counters[name]))
        return families

    def metrics_text(self, extra: list | None = None) -> str:
        """The Prometheus text exposition of ``metrics()`` (and ``extra`` families), written by prometheus_client."""
        from prometheus_client import CollectorRegistry, generate_latest

        families = [*self.metrics(), *(extra or [])]

        class _Collector:
            def collect(self):
                return families

        registry = CollectorRegistry(auto_describe=False)
        registry.register(_Collector())
        return generate_latest(registry).decode()


def _camera_order(c: str) -> tuple:
    return (NUSCENES_CAMERAS.index(c), c) if c in NUSCENES_CAMERAS else (99, c)
