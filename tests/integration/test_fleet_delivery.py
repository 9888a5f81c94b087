"""Fleet events that lose nothing: real ``m2occ serve``, real ``m2occ fleet-sim`` traffic, the real router process of
deploy/zenoh/ (SIGKILLed and restarted), and monitors on real Zenoh sessions (client mode, loopback only)."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from m2occ_monitor.aggregate import FleetState, Thresholds
from m2occ_monitor.fleet_sim import simulate
from m2occ_monitor.zenoh_io import ZenohFeed

from tests.integration.server_helpers import Server, free_port, wait_for

pytestmark = [pytest.mark.timeout(400), pytest.mark.slow]
ROUTER = Path(__file__).resolve().parents[2] / "deploy" / "zenoh" / "router.py"


def start_router(endpoint: str) -> subprocess.Popen:
    p = subprocess.Popen([sys.executable, str(ROUTER), "--listen", endpoint], stdout=subprocess.PIPE, text=True)
    assert "up" in p.stdout.readline()
    return p


def kill(p: subprocess.Popen) -> None:
    p.kill()  # SIGKILL: no goodbye to anyone
    p.wait()


class Monitor:
    """A monitor's state and feed, opened in a thread (a client session may wait for its router)."""

    def __init__(self, ep: str) -> None:
        self.state = FleetState(Thresholds(stale_s=5.0))
        self.feed: ZenohFeed | None = None
        self._t = threading.Thread(target=self._open, args=(ep,), daemon=True)
        self._t.start()

    def _open(self, ep: str) -> None:
        self.feed = ZenohFeed(self.state, mode="client", connect=[ep])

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


def test_router_outage_and_late_monitor_lose_nothing(tiny_ckpt):
    """4 vehicles x 5 frames/s for 60 s; the router SIGKILLed at 20 s and restarted 15 s later; a second monitor
    started at 30 s (during the outage). Cache bound: 400 samples per vehicle and key >= the 300 frames a vehicle
    sends in the run, so the late monitor can be given everything."""
    ep = f"tcp/127.0.0.1:{free_port()}"
    router = start_router(ep)
    s = Server(tiny_ckpt, "--zenoh-mode", "client", "--zenoh-connect", ep, "--instance", "svc-d",
               "--events-cache", "400", "--queue-size", "16", zenoh=True)
    early = Monitor(ep)
    late = None
    try:
        wait_for(lambda: s.url and early.state.snapshot()["instances"].get("svc-d", {}).get("up"), 30)
        out: dict = {}
        t0 = time.monotonic()
        sim = _run_sim({"url": s.url}, out, vehicles=4, rate=5.0, duration=60.0)
        wait_for(lambda: time.monotonic() - t0 >= 20, 30, step=0.2)
        kill(router)
        # The page shows the outage: every vehicle goes STALE while the router is gone.
        wait_for(lambda: (v := early.state.snapshot()["vehicles"]) and all(x["level"] == "STALE" for x in v.values()),
                 14, step=0.2)
        wait_for(lambda: time.monotonic() - t0 >= 30, 30, step=0.2)
        late = Monitor(ep)
        wait_for(lambda: time.monotonic() - t0 >= 35, 30, step=0.2)
        router = start_router(ep)
        sim.join(120)
        stats = out["stats"]
        # every frame answered (the rate reached depends on the machine: 20 frames/s asked, ~8 on a busy 2-core one)
        assert stats.errors == {} and stats.ok == stats.sent and stats.ok >= 400, stats.summary()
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


def test_a_killed_service_takes_its_cache_and_the_monitor_counts_the_gap(tiny_ckpt):
    """During a router outage the service caches its events; SIGKILLed before the router returns, they die with
    it. The monitor counts them as lost (gaps in the vehicles' frame numbers), not silently."""
    ep = f"tcp/127.0.0.1:{free_port()}"
    http, grpc_port = free_port(), free_port()
    args = ("--zenoh-mode", "client", "--zenoh-connect", ep, "--http-port", str(http), "--grpc-port", str(grpc_port))
    router = start_router(ep)
    s = Server(tiny_ckpt, *args, "--instance", "svc-k", zenoh=True)
    mon = Monitor(ep)
    s2 = None
    try:
        wait_for(lambda: mon.state.snapshot()["instances"].get("svc-k", {}).get("up"), 30)
        out: dict = {}
        sim = _run_sim({"url": s.url}, out, vehicles=2, rate=5.0, duration=24.0)
        wait_for(lambda: (v := mon.counts()) and min(x["ok"] for x in v.values()) >= 10, 30, step=0.1)
        kill(router)
        wait_for(lambda: all(x["level"] == "STALE" for x in mon.state.snapshot()["vehicles"].values()), 14, step=0.2)
        s.kill()  # SIGKILL, its cache of the outage's events with it
        s2 = Server(tiny_ckpt, *args, "--instance", "svc-k2", zenoh=True)
        router = start_router(ep)
        sim.join(120)
        stats = out["stats"]

        history: list[int] = []

        def settled() -> bool:  # fleet-sim has ended: wait until nothing more arrives (recovery done) for 3 s
            history.append(sum(v["frames_total"] for v in mon.state.snapshot()["vehicles"].values()))
            return len(history) > 6 and len(set(history[-7:])) == 1
        wait_for(settled, 90, step=0.5)
        snap = mon.state.snapshot()
        lost = snap["delivery"]["lost"]
        assert lost >= 2 * 5, snap["delivery"]  # >= 1 s of 2 vehicles' frames died with the cache
        seen = sum(v["frames_total"] for v in snap["vehicles"].values())
        assert seen < stats.ok  # answered frames are missing from the monitor ...
        assert seen + lost <= stats.sent  # ... and each one it lacks is counted (failed requests are gaps too)
        assert snap["instances"]["svc-k2"]["up"] and not snap["instances"]["svc-k"]["up"]
    finally:
        s.kill()
        if s2 is not None:
            s2.kill()
        mon.close()
        kill(router)
