"""Fleet events that lose nothing: real ``m2occ serve``, real ``m2occ fleet-sim`` traffic, the real router process of
deploy/zenoh/ with its shipped config (mutual TLS, the access control; SIGKILLed and restarted), and monitors on real
Zenoh sessions (client mode, their roles' certificates, loopback only)."""

from __future__ import annotations

import threading
import time

import pytest

from m2occ.monitor.aggregate import FleetState, Thresholds
from m2occ.monitor.fleet_sim import simulate
from m2occ.monitor.zenoh_io import ZenohFeed
from tests.integration.server_helpers import Server, free_port, metric, wait_for
from tests.integration.zenoh_fleet import INSTANCE_CN, MONITOR_CN, kill, make_pki, start_router

pytestmark = [pytest.mark.timeout(400), pytest.mark.slow]


@pytest.fixture(scope="module")
def pki(tmp_path_factory):
    return make_pki(tmp_path_factory.mktemp("zenoh-pki"))


def _ep() -> str:
    return f"tls/127.0.0.1:{free_port()}"


class Monitor:
    """A monitor's state and feed, opened in a thread (a client session may wait for its router)."""

    def __init__(self, ep: str, pki) -> None:
        self.state = FleetState(Thresholds(stale_s=5.0))
        self.feed: ZenohFeed | None = None
        self._t = threading.Thread(target=self._open, args=(ep, pki), daemon=True)
        self._t.start()

    def _open(self, ep: str, pki) -> None:
        self.feed = ZenohFeed(self.state, mode="client", connect=[ep], tls=pki.tls(MONITOR_CN))

    def counts(self) -> dict:
        snap = self.state.snapshot()
        return {vid: {"ok": v["frames_total"],
                      "missing": {c: x["missing_total"] for c, x in v["cameras"].items() if x["missing_total"]}}
                for vid, v in snap["vehicles"].items()}

    def close(self) -> None:
        self._t.join(60)
        if self.feed is not None:
            self.feed.close()


def _wait_counts(monitor: Monitor, sent: dict, name: str, timeout: float = 60) -> None:
    """Wait until ``monitor`` counts exactly what fleet-sim answered; else fail naming the vehicles that differ."""
    try:
        wait_for(lambda: monitor.counts() == sent, timeout, step=0.5)
    except AssertionError:
        got = monitor.counts()
        diff = {v: {"sent": sent.get(v), "counted": got.get(v)} for v in set(sent) | set(got) if sent.get(v) != got.get(v)}
        delivery = monitor.state.snapshot()["delivery"]
        raise AssertionError(f"{name} monitor after {timeout} s: {diff}; delivery {delivery}") from None


def _run_sim(target: dict, out: dict, **kw) -> threading.Thread:
    def go() -> None:
        out["stats"] = simulate(target, **kw)

    t = threading.Thread(target=go, daemon=True)
    t.start()
    return t


def test_router_outage_and_late_monitor_lose_nothing(tiny_ckpt, pki):
    """4 vehicles x 5 frames/s for 60 s; the router SIGKILLed at 20 s and restarted 15 s later; a second monitor
    started at 30 s (during the outage). Cache bound: 400 samples per vehicle and key >= the 300 frames a vehicle
    sends in the run, so the late monitor can be given everything."""
    ep = _ep()
    router = start_router(ep, pki)
    s = Server(tiny_ckpt, "--zenoh-mode", "client", "--zenoh-connect", ep, "--instance", "m2occ-serve-d",
               "--events-cache", "400", "--queue-size", "16", zenoh=True, env=pki.env(INSTANCE_CN))
    early = Monitor(ep, pki)
    late = None
    try:
        wait_for(lambda: s.url and early.state.snapshot()["instances"].get("m2occ-serve-d", {}).get("up"), 30)
        out: dict = {}
        t0 = time.monotonic()
        sim = _run_sim({"url": s.url}, out, vehicles=4, rate=5.0, duration=60.0)
        wait_for(lambda: time.monotonic() - t0 >= 20, 30, step=0.2)
        kill(router)
        # The page shows the outage: every vehicle goes STALE while the router is gone.
        wait_for(lambda: (v := early.state.snapshot()["vehicles"]) and all(x["level"] == "STALE" for x in v.values()),
                 14, step=0.2)
        wait_for(lambda: time.monotonic() - t0 >= 30, 30, step=0.2)
        late = Monitor(ep, pki)
        wait_for(lambda: time.monotonic() - t0 >= 35, 30, step=0.2)
        router = start_router(ep, pki)
        sim.join(120)
        stats = out["stats"]
        # every frame answered. The rate reached depends on the machine (20 frames/s asked, 6.6-8 on a busy 2-core
        # one) and is not what this test checks; the floor only makes sure frames flowed before, during and after
        # the 15 s outage (2 frames/s over the run). It was 400, and a run at 6.6 frames/s failed on it.
        assert stats.errors == {} and stats.ok == stats.sent and stats.ok >= 120, stats.summary()
        sent = stats.vehicles
        print(f"fleet-sim: {stats.ok} frames answered in 60 s ({stats.ok / 60:.1f}/s), "
              f"{stats.summary()['p50_ms']} ms p50")  # shown with pytest -s: the rate this machine reached
        _wait_counts(early, sent, "early")
        _wait_counts(late, sent, "late")
        for m in (early, late):
            d = m.state.snapshot()["delivery"]
            assert d["lost"] == 0 and d["zenoh_missed"] == 0, d
        assert early.state.snapshot()["delivery"]["recovered"] >= 15 * 4  # the outage's frames came late
        assert all(v["level"] != "STALE" for v in early.state.snapshot()["vehicles"].values())
    finally:
        s.kill()
        early.close()
        if late is not None:
            late.close()
        kill(router)


def _settled(monitor: Monitor, timeout: float = 90) -> dict:
    """Wait until the monitor's frame count has not changed for 3 s (recovery done); its snapshot."""
    history: list[int] = []

    def quiet() -> bool:
        history.append(monitor.state.snapshot(limit=0)["summary"]["frames"])
        return len(history) > 6 and len(set(history[-7:])) == 1

    wait_for(quiet, timeout, step=0.5)
    return monitor.state.snapshot()


def test_frames_pushed_out_of_a_small_cache_during_an_outage_are_counted_exactly(tiny_ckpt, pki):
    """A cache of 2 batches per partition and an 8 s router outage under load: most of the outage's frames are
    really gone. The monitor counts exactly those (published and never received: gaps in the service boot's own
    numbering, not frame ids), nothing twice, and the service's own count of what it pushed out agrees."""
    ep = _ep()
    router = start_router(ep, pki)
    s = Server(tiny_ckpt, "--zenoh-mode", "client", "--zenoh-connect", ep, "--instance", "m2occ-serve-c",
               "--events-cache", "2", zenoh=True, env=pki.env(INSTANCE_CN))
    mon = Monitor(ep, pki)
    try:
        wait_for(lambda: s.url and mon.state.snapshot()["instances"].get("m2occ-serve-c", {}).get("up"), 30)
        out: dict = {}
        sim = _run_sim({"url": s.url}, out, vehicles=2, rate=5.0, duration=30.0)
        wait_for(lambda: (v := mon.counts()) and min(x["ok"] for x in v.values()) >= 10, 30, step=0.1)
        kill(router)
        wait_for(lambda: all(x["level"] == "STALE" for x in mon.state.snapshot()["vehicles"].values()), 14, step=0.2)
        t_out = time.monotonic()
        wait_for(lambda: time.monotonic() - t_out >= 8, 20, step=0.2)
        router = start_router(ep, pki)
        sim.join(120)
        stats = out["stats"]
        assert stats.errors == {} and stats.ok == stats.sent, stats.summary()
        snap = _settled(mon)
        counted = sum(v["frames_total"] for v in snap["vehicles"].values())
        lost = snap["delivery"]["lost"]
        print(f"answered {stats.ok}, counted {counted}, lost {lost}, service dropped "
              f"{metric(s.url, 'm2occ_events_dropped_total', 0.0)}")
        assert lost >= 20, snap["delivery"]  # the outage's frames beyond the cache are gone ...
        assert counted + lost == stats.ok  # ... and exactly those are counted, each once
        assert snap["delivery"]["lost_by_source"] == {"m2occ-serve-c": lost}
        dropped = metric(s.url, "m2occ_events_dropped_total", 0.0)
        # the service's own count is the outage as its link check saw it (every 0.5 s, so up to ~0.5 s of the
        # fleet's 10 frames/s early or late at either end); the monitor's is exact
        assert dropped > 0 and abs(dropped - lost) <= 10, (dropped, lost)
    finally:
        s.kill()
        mon.close()
        kill(router)


def test_two_monitor_shards_behind_a_router_split_a_fleet_exactly(pki):
    """2,000 vehicles x 5 frames through 2 instances' events layer (round robin, as a balancer spreads a fleet),
    2 monitor shards behind the router: each vehicle is counted by exactly the shard of its partition, and the
    shards' counts add up to what was published, nothing lost."""
    from m2occ.proto.keys import partition_of, shard_partitions
    from m2occ.service.events import EventConfig, EventPublisher
    from m2occ.service.metrics import Metrics

    ep = _ep()
    router = start_router(ep, pki)
    shards = [FleetState(), FleetState()]
    feeds = [ZenohFeed(st, mode="client", connect=[ep], shard=(i, 2), tls=pki.tls(MONITOR_CN))
             for i, st in enumerate(shards)]
    pubs = [EventPublisher(EventConfig(mode="client", connect=[ep], instance=f"m2occ-serve-{i}", tls=pki.tls(INSTANCE_CN)),
                           Metrics(),
                           lambda: {"level": "OK"}) for i in range(2)]
    try:
        for p in pubs:
            p.start()
        wait_for(lambda: all(st.snapshot()["instances"].get(f"m2occ-serve-{i}", {}).get("up") for st in shards for i in (0, 1)),
                 20)
        vehicles = [f"veh-{v:04d}" for v in range(2000)]
        n = 0
        for k in range(5):
            for v in vehicles:
                pubs[n % 2].publish_record({"vehicle": v, "frame_id": f"{v}-{k}", "timestamp_us": n,
                                            "missing": ["CAM_BACK"] if k == 0 else []})
                n += 1
        wait_for(lambda: sum(st.snapshot(limit=0)["summary"]["frames"] for st in shards) >= n, 60, step=0.5)
        snaps = [st.snapshot() for st in shards]
        assert [sum(x["frames_total"] for x in sn["vehicles"].values()) for sn in snaps] == \
            [5 * sum(partition_of(v) in shard_partitions(i, 2) for v in vehicles) for i in range(2)]
        assert sum(len(sn["vehicles"]) for sn in snaps) == 2000
        assert not set(snaps[0]["vehicles"]) & set(snaps[1]["vehicles"])
        for i, sn in enumerate(snaps):
            assert all(partition_of(v) % 2 == i for v in sn["vehicles"])
            assert all(x["cameras"]["CAM_BACK"]["missing_total"] == 1 for x in sn["vehicles"].values())
            assert sn["delivery"]["lost"] == 0 and sn["delivery"]["backlog_dropped"] == 0
        assert sum(p.metrics.events_published._value.get() for p in pubs) == n
    finally:
        for p in pubs:
            p.close()
        for f in feeds:
            f.close()
        kill(router)
