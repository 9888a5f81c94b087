"""Zenoh events and the fleet monitor: real Zenoh sessions on 127.0.0.1 (multicast scouting off, explicit tcp)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import httpx
import pytest
import zenoh

from m2occ.client import Client, request_from_folder
from m2occ.fleet.zenoh import zenoh_config
from m2occ.monitor.aggregate import FleetState, Thresholds
from m2occ.monitor.web import make_server
from m2occ.monitor.zenoh_io import ZenohFeed
from m2occ.proto.keys import TRACE_ID, frames_key, partition_of
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Server, free_port, wait_for

pytestmark = pytest.mark.timeout(300)


def warm_up(client, req, arrived, timeout: float = 15) -> None:
    """Send ``req`` until ``arrived()``: a new subscription has propagated (a condition, not a sleep)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        client.predict(req)
        if wait_for_or_none(arrived, 0.5):
            return
    raise AssertionError("events never reached the subscriber")


def wait_for_or_none(cond, timeout: float, step: float = 0.02) -> float | None:
    try:
        return wait_for(cond, timeout, step)
    except AssertionError:
        return None


@pytest.fixture(scope="module")
def ckpt(tiny_ckpt):
    return tiny_ckpt


@pytest.fixture(scope="module")
def requests_():
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    back = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-7", frame_id="frame-1")
    full = request_from_folder(SAMPLE_0061, vehicle_id="veh-7", frame_id="frame-2")
    return back, full


def test_missing_view_event_reaches_a_subscriber_and_full_requests_publish_none(ckpt, requests_):
    back, full = requests_
    port = free_port()
    warm = type(back)()
    warm.CopyFrom(back)
    warm.frame_id = "warm-up"  # its events may still arrive after the warm-up ends: they are told apart by frame
    with Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-ev", zenoh=True) as s:
        sub_session = zenoh.open(zenoh_config("peer", [f"tcp/127.0.0.1:{port}"], []))
        views: list = []

        def ours(samples: list) -> list:
            return [x for x in samples if json.loads(x.payload.to_string())["frame_id"] != "warm-up"]

        def records() -> list[dict]:  # the frame stream's records of this test's requests, in order
            out = [r for b in list(batches) for r in json.loads(b.payload.to_string())["frames"]]
            return [r for r in out if r["frame_id"] != "warm-up"]

        batches: list = []
        subs = [sub_session.declare_subscriber("m2occ/fleet/*/views", lambda x: views.append(x)),
                sub_session.declare_subscriber("m2occ/fleet/frames/*/*", lambda x: batches.append(x))]
        try:
            with Client(s.url) as c:
                warm_up(c, warm, lambda: bool(views) and bool(batches))  # until our subscriptions reached the service
                c.predict(back)
                wait_for(lambda: len(ours(views)) == 1 and len(records()) == 1, 10)
                c.predict(full)
                third = type(back)()
                third.CopyFrom(back)
                third.frame_id = "frame-3"
                c.predict(third)
                # Events leave one publisher in order: once frame-3's views event is in, a views event of the
                # full request (frame-2) would have arrived before it.
                wait_for(lambda: len(ours(views)) == 2 and len(records()) == 3, 10)
            views = ours(views)
            assert [json.loads(v.payload.to_string())["frame_id"] for v in views] == ["frame-1", "frame-3"]
            ev = views[0]
            assert str(ev.key_expr) == "m2occ/fleet/veh-7/views"
            assert str(ev.encoding) == "application/json"
            body = json.loads(ev.payload.to_string())
            assert body["vehicle"] == "veh-7" and body["frame_id"] == "frame-1"
            assert body["missing"] == ["CAM_BACK"] and body["reconstructed"] == ["CAM_BACK"]
            assert body["level"] == "WARN" and body["instance"] == "svc-ev"
            assert body["timestamp_us"] == back.timestamp_us and body["request_id"]
            # the frame stream: every request, on its partition's key, numbered by this boot
            recs = records()
            assert [r["frame_id"] for r in recs] == ["frame-1", "frame-2", "frame-3"]
            assert recs[1]["missing"] == [] and "request_id" not in recs[1]
            last = json.loads(batches[-1].payload.to_string())
            assert str(batches[-1].key_expr) == f"m2occ/fleet/frames/{partition_of('veh-7')}/svc-ev"
            assert last["instance"] == "svc-ev" and last["partition"] == partition_of("veh-7")
            assert last["partitions"] == 16 and isinstance(last["seq"], int) and len(last["boot"]) == 8
            assert TRACE_ID not in body  # tracing off: no trace to name (tests/integration/test_tracing.py)
            # health: periodic and on demand
            replies = list(sub_session.get("m2occ/svc/svc-ev/health", timeout=5))
            health = json.loads(replies[0].ok.payload.to_string())
            assert health["level"] == "OK" and health["requests"] >= 2 and "latency_p99_ms" in health
        finally:
            for x in subs:
                x.undeclare()
            sub_session.close()


def test_monitor_aggregates_a_scripted_sequence():
    st = FleetState(Thresholds(window=10, warn_share=0.2, min_frames=5, stale_s=5.0, rate_window_s=60))
    t0 = 1000.0
    for i in range(10):
        missing = ["CAM_BACK"] + (["CAM_FRONT"] if i in (3, 7) else []) + (["CAM_FRONT_LEFT"] if i == 9 else [])
        st.on_frame({"vehicle": "a", "missing": missing}, now=t0 + i)
        st.on_frame({"vehicle": "b", "missing": []}, now=t0 + i)
    st.on_frame({"vehicle": "c", "missing": ["CAM_BACK"]}, now=t0)
    snap = st.snapshot(now=t0 + 9.5)
    a = snap["vehicles"]["a"]
    assert a["cameras"]["CAM_BACK"] == {**a["cameras"]["CAM_BACK"], "level": "ERROR", "missing_in_window": 10,
                                        "share": 1.0}
    assert a["cameras"]["CAM_FRONT"]["share"] == pytest.approx(0.2) and a["cameras"]["CAM_FRONT"]["level"] == "OK"
    assert a["cameras"]["CAM_FRONT_LEFT"]["level"] == "OK" and a["cameras"]["CAM_FRONT_LEFT"]["missing_now"]
    assert a["level"] == "ERROR" and a["frames_total"] == 10
    assert snap["vehicles"]["b"]["level"] == "OK"
    assert snap["vehicles"]["c"]["level"] == "STALE"  # last frame 9.5 s ago
    # one more CAM_FRONT drop: 3 of the last 10 > 20 % -> WARN; the window slides
    st.on_frame({"vehicle": "a", "missing": ["CAM_FRONT"]}, now=t0 + 10)
    snap = st.snapshot(now=t0 + 10)
    assert snap["vehicles"]["a"]["cameras"]["CAM_FRONT"]["level"] == "WARN"
    assert snap["vehicles"]["a"]["cameras"]["CAM_BACK"]["level"] == "WARN"  # 9 of 10 now
    assert snap["vehicles"]["a"]["cameras"]["CAM_BACK"]["missing_total"] == 10
    # instances
    st.on_alive("svc-1", True, now=t0)
    st.on_health("svc-1", {"level": "OK", "requests": 3}, now=t0)
    assert st.snapshot(now=t0 + 1)["instances"]["svc-1"]["level"] == "OK"
    assert st.snapshot(now=t0 + 6)["instances"]["svc-1"]["level"] == "STALE"
    st.on_alive("svc-1", False, now=t0 + 7)
    assert st.snapshot(now=t0 + 7)["instances"]["svc-1"]["up"] is False


def _monitor_feed(port_or_eps, mode="peer"):
    state = FleetState(Thresholds(stale_s=30))
    eps = port_or_eps if isinstance(port_or_eps, list) else [f"tcp/127.0.0.1:{port_or_eps}"]
    return state, ZenohFeed(state, mode=mode, connect=eps)


def test_a_monitor_fetches_a_sources_cached_past_itself(ckpt, requests_):
    """The monitor's own query of a publisher's cache (``ZenohFeed._fetch_past``, the answer to zenoh-ext's
    history race): on a state that has seen nothing, it brings every cached frame, once."""
    back, _ = requests_
    port = free_port()
    with Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-past", zenoh=True) as s:
        with Client(s.url) as c:
            for i in range(5):
                req = type(back)()
                req.CopyFrom(back)
                req.vehicle_id, req.frame_id = "veh-past", f"veh-past-{i}"
                c.predict(req)
        state, feed = _monitor_feed(port)
        try:
            wait_for(lambda: state.snapshot()["vehicles"].get("veh-past", {}).get("frames_total") == 5, 20)
            fresh = FleetState(Thresholds(stale_s=30))
            feed.state = fresh  # as if the subscriber's own history had been dropped
            key = frames_key("m2occ", partition_of("veh-past"), "svc-past")
            feed._fetch_past(key)
            wait_for(lambda: fresh.snapshot()["vehicles"].get("veh-past", {}).get("frames_total") == 5, 10)
            fresh_vehicle = fresh.snapshot()["vehicles"]["veh-past"]
            assert fresh_vehicle["cameras"]["CAM_BACK"]["missing_total"] == 5
            assert len([e for e in fresh.snapshot()["recent"] if e["vehicle"] == "veh-past"]) == 5
            feed._fetch_past(key)  # asked again: all duplicates, counted once
            wait_for(lambda: fresh.duplicates >= 5 and feed.backlog() == 0, 10)
            assert fresh.snapshot()["vehicles"]["veh-past"]["frames_total"] == 5
        finally:
            feed.close()


@pytest.mark.parametrize("how", ["SIGKILL", "SIGTERM"])
def test_monitor_sees_a_dead_service(ckpt, how):
    """The liveliness token goes with the process; how fast is measured by tests/bench/bench_events.py."""
    port = free_port()
    s = Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", f"svc-{how}",
               zenoh=True)
    state, feed = _monitor_feed(port)
    try:
        wait_for(lambda: state.snapshot()["instances"].get(f"svc-{how}", {}).get("up"), 15)
        if how == "SIGKILL":
            s.proc.kill()
        else:
            assert s.terminate() == 0
        wait_for(lambda: not state.snapshot()["instances"][f"svc-{how}"]["up"], 15)
    finally:
        s.kill()
        feed.close()


def test_liveliness_history_shows_instances_up_before_the_monitor(ckpt):
    port = free_port()
    with Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-early",
                zenoh=True):
        probe = zenoh.open(zenoh_config("peer", [f"tcp/127.0.0.1:{port}"], []))
        try:  # the token is declared (a liveliness query sees it) before the monitor starts
            wait_for(lambda: bool(list(probe.liveliness().get("m2occ/svc/svc-early/alive", timeout=1))), 15)
        finally:
            probe.close()
        state, feed = _monitor_feed(port)
        try:
            wait_for(lambda: state.snapshot()["instances"].get("svc-early", {}).get("up"), 10)
        finally:
            feed.close()


ROUTER = r"""
import json, sys, time, zenoh
c = zenoh.Config()
c.insert_json5("mode", '"router"')
c.insert_json5("listen/endpoints", json.dumps([sys.argv[1]]))
c.insert_json5("scouting/multicast/enabled", "false")
s = zenoh.open(c)
print("router up", flush=True)
while True:
    time.sleep(1)
"""


def start_router(endpoint: str) -> subprocess.Popen:
    p = subprocess.Popen([sys.executable, "-c", ROUTER, endpoint], stdout=subprocess.PIPE, text=True)
    assert "router up" in p.stdout.readline()
    return p


def _dropped(url: str) -> float:
    for line in httpx.get(url + "/metrics").text.splitlines():
        if line.startswith("m2occ_events_dropped_total"):
            return float(line.split()[-1])
    return 0.0


def test_router_loss_costs_no_request_and_no_event(ckpt, requests_):
    """Requests succeed while the router is gone; their events wait in the service's cache (nothing dropped) and
    reach the monitor once the router is back (exact counts under load: test_fleet_delivery.py)."""
    back, _ = requests_
    ep = f"tcp/127.0.0.1:{free_port()}"
    router = start_router(ep)
    s = Server(ckpt, "--zenoh-mode", "client", "--zenoh-connect", ep, "--instance", "svc-r",
               zenoh=True)
    state, feed = _monitor_feed([ep], mode="client")
    try:
        wait_for(lambda: state.snapshot()["instances"].get("svc-r", {}).get("up"), 15)
        with Client(s.url) as c:
            c.predict(back)
            wait_for(lambda: "veh-7" in state.snapshot()["vehicles"], 10)
            n_before = state.snapshot()["vehicles"]["veh-7"]["frames_total"]
            router.kill()
            router.wait()
            for _ in range(3):
                c.predict(back)  # requests keep succeeding (an error here fails the test)
            router = start_router(ep)
            wait_for(lambda: state.snapshot()["vehicles"]["veh-7"]["frames_total"] >= n_before + 3, 30, step=0.2)
            assert _dropped(s.url) == 0
    finally:
        s.kill()
        feed.close()
        router.kill()


def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(_chromium() is None, reason="Debian's chromium is not installed (scripts/setup.sh installs it)")
def test_web_page_in_headless_chromium_shows_cam_back_missing(ckpt, requests_, tmp_path):
    back, _ = requests_
    port = free_port()
    with Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-web",
                zenoh=True) as s:
        state, feed = _monitor_feed(port)
        web = make_server(state, "127.0.0.1", 0)
        threading.Thread(target=web.serve_forever, daemon=True).start()
        try:
            with Client(s.url) as c:
                warm_up(c, back, lambda: "veh-7" in state.snapshot()["vehicles"])
                for _ in range(3):
                    c.predict(back)
            wait_for(lambda: state.snapshot()["vehicles"].get("veh-7", {}).get("frames_total", 0) >= 4, 10)
            url = f"http://127.0.0.1:{web.server_address[1]}/?max_s=2"
            profile = tempfile.mkdtemp(dir=tmp_path)
            cmd = [_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                   "--disable-background-networking", "--disable-component-update", "--disable-sync",
                   f"--user-data-dir={profile}", "--virtual-time-budget=4000", "--dump-dom", url]
            out = subprocess.run(cmd, capture_output=True, text=True, timeout=90)
            dom = out.stdout
            assert 'data-vehicle="veh-7"' in dom, out.stderr[-2000:]
            assert 'data-camera="CAM_BACK" data-level="WARN" data-state="missing"' in dom or \
                'data-camera="CAM_BACK" data-level="ERROR" data-state="missing"' in dom, dom[:3000]
            assert 'data-camera="CAM_FRONT" data-level="OK" data-state="present"' in dom
            assert 'data-instance="svc-web" data-up="true"' in dom
            shot = tmp_path / "monitor.png"
            subprocess.run([*cmd[:-2], f"--screenshot={shot}", "--window-size=1100,800", url], capture_output=True,
                           timeout=90)
            assert not shot.exists() or shot.stat().st_size > 1000
        finally:
            web.shutdown()
            feed.close()


def test_fleet_sim_drives_the_whole_loop(ckpt):
    from m2occ.client.request import make_request
    from m2occ.monitor.fleet_sim import simulate, synthetic_cameras

    port = free_port()
    with Server(ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-sim",
                zenoh=True) as s:
        state, feed = _monitor_feed(port)
        try:
            with Client(s.url) as c:
                warm_up(c, make_request(list(synthetic_cameras(0)), vehicle_id="warm-up", rig="nuscenes"),
                        lambda: "warm-up" in state.snapshot()["vehicles"])
            stats = simulate({"url": s.url}, vehicles=4, rate=2.0, duration=4.0)
            assert stats.ok == stats.sent > 8 and not stats.errors
            wait_for(lambda: len(state.snapshot()["vehicles"]) == 5, 10)
            snap = state.snapshot()["vehicles"]
            assert snap["veh-0"]["level"] == "OK"
            assert snap["veh-3"]["cameras"]["CAM_BACK"]["share"] == 1.0
            assert snap["veh-3"]["cameras"]["CAM_BACK_LEFT"]["share"] == 1.0
            assert snap["veh-1"]["cameras"]["CAM_BACK"]["share"] > 0.4
        finally:
            feed.close()


def test_vehicle_ids_cannot_escape_the_key_space(ckpt, requests_):
    import copy

    back, _ = requests_
    with Server(ckpt) as s, Client(s.url) as c:
        for bad in ("a/b", "veh/**", "$*", "x?y", "..", "a b"):
            req = copy.deepcopy(back)
            req.vehicle_id = bad
            with pytest.raises(Exception) as e:
                c.predict(req)
            assert getattr(e.value, "field", "") == "vehicle_id"

