"""Fleet events only from the fleet: the shipped router config (mutual TLS, access control by role) in a real router
process, a real ``m2occ serve`` and a real monitor feed with their certificates, and clients that must get nothing:
no certificate, another CA's, a certificate without a role, a monitor that tries to publish, an instance that tries
to read. Certificates are made by deploy/zenoh/make_certs.py. Loopback only."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import httpx
import pytest
import zenoh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from prometheus_client.parser import text_string_to_metric_families

from m2occ.fleet.zenoh import ZenohTLS, zenoh_config
from m2occ.monitor.aggregate import FleetState, Thresholds
from m2occ.monitor.fleet_sim import simulate
from m2occ.monitor.zenoh_io import ZenohFeed
from m2occ.proto.keys import alive_key, frames_key, health_key
from tests.integration.server_helpers import Server, free_port, http_ok, start_process, stop_processes, wait_for
from tests.integration.zenoh_fleet import (
    INSTANCE_CN,
    MONITOR_CN,
    OWN_INSTANCE_CN,
    expired,
    kill,
    make_pki,
    start_router,
    tls_env,
    tls_flags,
)

pytestmark = pytest.mark.timeout(300)


@pytest.fixture(scope="module")
def pki(tmp_path_factory):
    return make_pki(tmp_path_factory.mktemp("zenoh-pki"))


class Fleet:
    """The router, one service instance and one monitor feed, each with its role's certificate."""

    def __init__(self, ckpt, pki) -> None:
        self.pki = pki
        self.ep = f"tls/127.0.0.1:{free_port()}"
        self.router = start_router(self.ep, pki)
        self.server = Server(ckpt, "--zenoh-mode", "client", "--zenoh-connect", self.ep, "--instance", "m2occ-serve-tls",
                             zenoh=True, env=pki.env(INSTANCE_CN))
        self.state = FleetState(Thresholds(stale_s=30.0))
        self.feed = ZenohFeed(self.state, mode="client", connect=[self.ep], tls=pki.tls(MONITOR_CN))
        wait_for(lambda: self.state.snapshot()["instances"].get("m2occ-serve-tls", {}).get("up"), 60)

    def send(self, vehicles: int = 2, frames: int = 3) -> dict:
        """Real requests through fleet-sim; {vehicle: frames answered}."""
        stats = simulate({"url": self.server.url}, vehicles=vehicles, rate=10.0, duration=frames / 10.0)
        assert stats.errors == {} and stats.ok == stats.sent and stats.ok > 0, stats.summary()
        return {v: c["ok"] for v, c in stats.vehicles.items()}

    def counts(self) -> dict:
        return {vid: v["frames_total"] for vid, v in self.state.snapshot()["vehicles"].items()}

    def wait_counted(self, sent: dict, before: dict | None = None, timeout: float = 60) -> dict:
        """Wait until the monitor counts every frame of ``sent`` ({vehicle: frames}) on top of ``before`` (its
        counts when they were sent); its counts."""
        before = before or {}
        try:
            wait_for(lambda: all(self.counts().get(v) == before.get(v, 0) + n for v, n in sent.items()), timeout)
        except AssertionError:
            snap = self.state.snapshot()
            raise AssertionError(f"sent {sent}, counted {self.counts()}, delivery {snap['delivery']}") from None
        return self.counts()

    def close(self) -> None:
        self.feed.close()
        self.server.kill()
        kill(self.router)


@pytest.fixture(scope="module")
def fleet(tiny_ckpt, pki):
    f = Fleet(tiny_ckpt, pki)
    yield f
    f.close()


def _open(ep: str, tls: ZenohTLS | None, conf_edit=None):
    """A client session of ``ep``, waited on until the router has it."""
    conf = zenoh_config("client", [ep], [], tls=tls)
    if conf_edit:
        conf_edit(conf)
    s = zenoh.open(conf)
    wait_for(lambda: list(s.info.routers_zid()), 30)
    return s


def _refused(ep: str, conf) -> None:
    conf.insert_json5("connect/timeout_ms", "3000")
    conf.insert_json5("connect/exit_on_failure", "true")
    with pytest.raises(zenoh.ZError):
        zenoh.open(conf).close()


def _settle(fleet: Fleet) -> dict:
    """Send real frames after whatever the test did, and wait until the monitor counted them:
    anything the router let through before them has reached the monitor by then (one link, one order)."""
    before = fleet.counts()
    return fleet.wait_counted(fleet.send(vehicles=1, frames=2), before)


def test_an_instance_and_a_monitor_with_their_certificates_count_every_frame(fleet):
    before = fleet.counts()
    fleet.wait_counted(fleet.send(vehicles=3, frames=4), before)
    delivery = fleet.state.snapshot()["delivery"]
    assert delivery["lost"] == 0 and delivery["zenoh_missed"] == 0, delivery
    assert "m2occ-serve-tls" in fleet.state.snapshot()["instances"]  # its liveliness and health reached the monitor


def test_a_client_without_a_certificate_or_from_another_ca_is_refused_at_the_link(fleet):
    pki = fleet.pki
    no_cert = zenoh_config("client", [fleet.ep], [])
    no_cert.insert_json5("transport/link/tls/root_ca_certificate", json.dumps(str(pki.fleet / "ca.pem")))
    _refused(fleet.ep, no_cert)
    _refused(fleet.ep, zenoh_config("client", [fleet.ep], [], tls=pki.tls(MONITOR_CN, pki.other)))
    plain = f"tcp/127.0.0.1:{fleet.ep.rsplit(':', 1)[1]}"  # the same port without TLS: no Zenoh session either
    _refused(plain, zenoh_config("client", [plain], []))


def test_a_certificate_without_a_role_reaches_nothing_under_the_prefix(fleet):
    nobody = _open(fleet.ep, fleet.pki.tls("nobody"))
    got: list = []
    try:
        # remote samples only: its own put below reaches its own subscriber inside the session, no router involved
        sub = nobody.declare_subscriber(frames_key("m2occ", "*", "*"), got.append, allowed_origin=zenoh.Locality.REMOTE)
        forged = {"instance": "m2occ-serve-tls", "boot": "f0f0f0f0", "partition": 0, "partitions": 16, "seq": 0,
                  "frames": [{"vehicle": "forged-1", "frame_id": "x", "timestamp_us": 0, "missing": ["CAM_BACK"]}]}
        nobody.put(frames_key("m2occ", 0, "m2occ-serve-tls"), json.dumps(forged))
        nobody.put(health_key("m2occ", "svc-forged"), json.dumps({"level": "OK"}))
        token = nobody.liveliness().declare_token(alive_key("m2occ", "svc-forged"))
        counts = _settle(fleet)
        assert "forged-1" not in counts  # the forged batch never reached the monitor
        assert "svc-forged" not in fleet.state.snapshot()["instances"]  # nor its liveliness token, nor its health
        assert got == []  # and its subscription received none of the real frames
        token.undeclare()
        sub.undeclare()
    finally:
        nobody.close()


def test_a_monitor_cannot_publish_and_an_instance_cannot_read_the_fleet(fleet):
    monitor = _open(fleet.ep, fleet.pki.tls(MONITOR_CN))
    instance = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    read: list = []
    try:
        sub = instance.declare_subscriber(frames_key("m2occ", "*", "*"), read.append,
                                          allowed_origin=zenoh.Locality.REMOTE)
        forged = {"instance": "m2occ-serve-tls", "boot": "e1e1e1e1", "partition": 1, "partitions": 16, "seq": 0,
                  "frames": [{"vehicle": "forged-2", "frame_id": "y", "timestamp_us": 0, "missing": []}]}
        monitor.put(frames_key("m2occ", 1, "m2occ-serve-tls"), json.dumps(forged))
        counts = _settle(fleet)
        assert "forged-2" not in counts  # a monitor's put is dropped at the router
        assert read == []  # an instance's certificate reads no other instance's frames
        cache = f"{frames_key('m2occ', '*', 'm2occ-serve-tls')}/@adv/**"
        replies = list(instance.get(cache, accept_replies=zenoh.ReplyKeyExpr.ANY, timeout=3.0))
        assert [r for r in replies if r.ok is not None] == []  # nor its cache
        # the positive control: the same query from a monitor's certificate is answered by the cache
        answered = list(monitor.get(cache, accept_replies=zenoh.ReplyKeyExpr.ANY, timeout=3.0))
        assert [r for r in answered if r.ok is not None], "the cache answers a monitor: the check above can fail"
        sub.undeclare()
    finally:
        monitor.close()
        instance.close()


def test_the_service_refuses_half_its_zenoh_tls_settings_and_tls_endpoints_without_them(tiny_ckpt, pki, tmp_path):
    from m2occ.cli import main

    env = pki.env(INSTANCE_CN)
    lone = {"M2OCC_ZENOH_TLS_CERT": env["M2OCC_ZENOH_TLS_CERT"]}
    with pytest.MonkeyPatch.context() as mp:
        for k, v in lone.items():
            mp.setenv(k, v)
        assert main(["serve", "--checkpoint", str(tiny_ckpt)]) == 2
    assert main(["serve", "--checkpoint", str(tiny_ckpt), "--zenoh-connect", "tls/127.0.0.1:1"]) == 2
    assert main(["monitor", "--connect", "tls/127.0.0.1:1", "--no-tui"]) == 2
    assert main(["monitor", "--connect", "tls/127.0.0.1:1", "--no-tui", "--zenoh-tls-root-ca", str(tmp_path / "x"),
                 "--zenoh-tls-cert", env["M2OCC_ZENOH_TLS_CERT"], "--zenoh-tls-key", env["M2OCC_ZENOH_TLS_KEY"]]) == 2


def test_a_flood_from_one_publisher_cannot_grow_the_monitor_beyond_its_bounds(fleet):
    """A source the access control lets through (an instance certificate) floods a frame key with made-up vehicles:
    the monitor holds at most its backlog of samples and its bound of vehicles, and counts what it turned away."""
    state = FleetState(Thresholds(), max_vehicles=100)
    feed = ZenohFeed(state, mode="client", connect=[fleet.ep], tls=fleet.pki.tls(MONITOR_CN), backlog=50)
    flooder = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        wait_for(lambda: "m2occ-serve-tls" in state.snapshot()["instances"], 60)
        # BLOCK: every sample reaches the monitor (Zenoh's default drops under congestion, uncounted by anyone)
        pub = flooder.declare_publisher(frames_key("m2occ", 2, "m2occ-serve-flood"),
                                        congestion_control=zenoh.CongestionControl.BLOCK)
        peak = 0
        for i in range(3000):
            pub.put(json.dumps({"instance": "m2occ-serve-flood", "boot": "00000001", "partition": 2, "partitions": 16,
                                "seq": i, "frames": [{"vehicle": f"made-up-{i}", "missing": []}]}))
            peak = max(peak, feed.backlog())
        wait_for(lambda: state.snapshot()["delivery"]["rejected"] + state.snapshot()["delivery"]["backlog_dropped"]
                 + len(state.vehicles) >= 3000, 60)
        assert peak <= 50 and len(state.vehicles) <= 100
        d = state.snapshot()["delivery"]
        assert d["rejected"] + d["backlog_dropped"] >= 2900, d
    finally:
        flooder.close()
        feed.close()


def test_ros2_diagnostics_keys_follow_the_same_split(fleet):
    """Instances publish ROS 2 diagnostics, ``ros2-reader`` certificates read them and nothing else, and neither a
    reader nor a certificate without a role can publish there."""
    from m2occ.fleet.ros2 import data_key
    from tests.integration.zenoh_fleet import ROS2_READER_CN

    instance = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    reader = _open(fleet.ep, fleet.pki.tls(ROS2_READER_CN))
    nobody = _open(fleet.ep, fleet.pki.tls("nobody"))
    got: dict[str, list] = {"reader": [], "nobody": []}
    try:
        subs = [s.declare_subscriber("*/diagnostics/**", got[n].append, allowed_origin=zenoh.Locality.REMOTE)
                for n, s in (("reader", reader), ("nobody", nobody))]
        key = data_key(0)
        wait_for(lambda: (instance.put(key, b"from-instance"), bool(got["reader"]))[1], 30, step=0.2)
        for s, payload in ((reader, b"from-reader"), (nobody, b"from-nobody")):
            s.put(key, payload)
        instance.put(key, b"last")  # after the forged ones on the same router: once it is here, they would be too
        wait_for(lambda: any(x.payload.to_bytes() == b"last" for x in got["reader"]), 30)
        assert {x.payload.to_bytes() for x in got["reader"]} == {b"from-instance", b"last"}
        assert got["nobody"] == []
        for sub in subs:
            sub.undeclare()
    finally:
        for s in (instance, reader, nobody):
            s.close()


def test_hostile_samples_from_an_instance_certificate_are_rejected_and_counting_goes_on(fleet):
    """The corpus of hostile samples, put through the real router by a certificate the access control lets
    publish: each is rejected with a reason, nothing else changes, and the legitimate instance is still counted."""
    from tests.monitor_corpus import HOSTILE

    before = _settle(fleet)
    rejected = fleet.state.snapshot()["delivery"]["rejected"]
    hostile = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        # BLOCK: Zenoh's default drops a sample under congestion (the 300 KB one is fragmented), and then the count
        # never comes (it failed so once in CI)
        pub = hostile.declare_publisher(frames_key("m2occ", 0, "m2occ-serve-a"),
                                        congestion_control=zenoh.CongestionControl.BLOCK)
        for payload in HOSTILE.values():
            pub.put(payload)
        wait_for(lambda: fleet.state.snapshot()["delivery"]["rejected"] >= rejected + len(HOSTILE), 60)
    finally:
        hostile.close()
    snap = fleet.state.snapshot()
    assert snap["delivery"]["rejected"] == rejected + len(HOSTILE)
    assert {v: n for v, n in fleet.counts().items()} == before  # not one frame counted from them
    assert fleet.feed.restarts == 0 and fleet.feed.problem() is None
    after = _settle(fleet)  # and the instance's real frames are counted as before
    assert sum(after.values()) > sum(before.values())
    assert any(f.name == "m2occ_monitor_rejections" for f in text_string_to_metric_families(fleet.state.metrics_text()))


def test_a_batch_on_another_instances_key_is_rejected(fleet):
    """A certificate that may publish puts a batch naming one instance on another's key: rejected (``key``)."""
    before = _settle(fleet)
    key_rejections = fleet.state.rejections["key"]
    forger = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        forger.put(frames_key("m2occ", 0, "m2occ-serve-tls"), json.dumps(
            {"instance": "m2occ-serve-other", "boot": "00000001", "partition": 0, "partitions": 16, "seq": 0,
             "frames": [{"vehicle": "veh-forged", "missing": ["CAM_FRONT"]}]}))
        wait_for(lambda: fleet.state.rejections["key"] > key_rejections, 30)
    finally:
        forger.close()
    assert "veh-forged" not in fleet.counts() and _settle(fleet).keys() >= before.keys()


def test_an_ingest_worker_that_dies_is_started_again_and_counted(fleet):
    """Whatever kills the ingest worker outside any one sample's checks (here a SystemExit in its pass), it is
    started again, counted in ``restarts`` and ``m2occ_monitor_ingest_restarts_total``, and counting goes on."""
    feed = fleet.feed
    original = feed._ingest

    def dies_once(*args):
        feed._ingest = original
        raise SystemExit("the ingest died")

    restarts = feed.restarts
    feed._ingest = dies_once
    poker = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        poker.put(frames_key("m2occ", 0, "m2occ-serve-poke"), b"x")
        wait_for(lambda: feed.restarts == restarts + 1, 30)
    finally:
        feed._ingest = original
        poker.close()
    families = {f.name: f for f in text_string_to_metric_families(fleet.state.metrics_text(feed.metrics()))}
    assert families["m2occ_monitor_ingest_restarts"].samples[0].value == restarts + 1
    assert families["m2occ_monitor_ready"].samples[0].value == 1 and feed.problem() is None
    _settle(fleet)  # counting goes on


def _other_ca(pki) -> ZenohTLS:
    """A complete set of another fleet's files: its CA, and a certificate it issued with the monitor's name."""
    o = pki.other
    return ZenohTLS(str(o / "ca.pem"), str(o / f"{MONITOR_CN}.pem"), str(o / f"{MONITOR_CN}-key.pem"))


@pytest.mark.parametrize("command", ["monitor", "serve"])
def test_an_expired_certificate_is_one_line_naming_it_and_exit_2(fleet, tmp_path, tiny_ckpt, command):
    tls = expired(fleet.pki, f"{command}-expired", tmp_path)
    args = (["monitor", "--no-tui", "--http-port", "0", "--mode", "client", "--connect", fleet.ep, *tls_flags(tls)]
            if command == "monitor" else ["serve", "--checkpoint", str(tiny_ckpt), "--zenoh-mode", "client",
                                          "--zenoh-connect", fleet.ep])
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", *args], capture_output=True, text=True, timeout=10,
                         env={**os.environ, **(tls_env(tls) if command == "serve" else {})})
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2 and len(lines) == 1 and "expired" in lines[0] and tls.cert in lines[0], out.stderr
    # the positive control: the same command line with a valid certificate of the same CA gets past the check
    good = fleet.pki.tls(MONITOR_CN if command == "monitor" else INSTANCE_CN)
    from m2occ.fleet.tls_check import file_problem

    assert file_problem(good) is None


def test_a_monitor_with_another_cas_certificate_opens_its_port_and_says_why_it_is_not_ready(fleet, tmp_path):
    log_path = tmp_path / "monitor.log"
    port = free_port()
    proc = start_process([sys.executable, "-m", "m2occ.cli", "monitor", "--no-tui", "--http-port", str(port),
                          "--mode", "client", "--connect", fleet.ep, *tls_flags(_other_ca(fleet.pki))], log_path)
    try:
        t0 = time.monotonic()
        wait_for(lambda: "cannot open the link" in log_path.read_text(), 10)
        ready = httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2)
        assert time.monotonic() - t0 < 10
        assert ready.status_code == 503 and "wrong CA" in ready.json()["problem"], ready.text
        line = next(x for x in log_path.read_text().splitlines() if "cannot open the link" in x)
        assert fleet.ep in line and "CN=m2occ-monitor" in line and "wrong CA" in line, line
    finally:
        stop_processes(proc)
    # the positive control: the fleet's own monitor certificate is ready behind the same router
    port = free_port()
    proc = start_process([sys.executable, "-m", "m2occ.cli", "monitor", "--no-tui", "--http-port", str(port),
                          "--mode", "client", "--connect", fleet.ep, *tls_flags(fleet.pki.tls(MONITOR_CN))],
                         tmp_path / "good.log")
    try:
        wait_for(lambda: http_ok(f"http://127.0.0.1:{port}/readyz"), 30)
    finally:
        stop_processes(proc)
    assert "cannot open the link" not in (tmp_path / "good.log").read_text()


def test_a_service_with_another_cas_certificate_logs_why_its_events_cannot_go(fleet, tiny_ckpt):
    other = _other_ca(fleet.pki)
    with Server(tiny_ckpt, "--zenoh-mode", "client", "--zenoh-connect", fleet.ep, zenoh=True, wait_ready=False,
                env=tls_env(other)) as s:
        wait_for(lambda: any("cannot open the link" in x for x in s.stderr_lines), 10)
        line = next(x for x in s.stderr_lines if "cannot open the link" in x)
        assert fleet.ep in line and "CN=m2occ-monitor" in line and "wrong CA" in line, line


def _forged(instance: str, vehicle: str, seq: int = 0) -> str:
    return json.dumps({"instance": instance, "boot": "0f0f0f0f", "partition": 0, "partitions": 16, "seq": seq,
                       "frames": [{"vehicle": vehicle, "missing": ["CAM_FRONT"]}]})


def test_an_instance_cannot_publish_announce_or_answer_as_another(fleet):
    """The certificate of instance m2occ-a (an identity of its own in the shipped router.json5) speaking under the
    keys of m2occ-serve-tls: its batch, its liveliness token and its answers to the monitor's cache query are
    dropped at the router. The positive control: the same calls under its own keys reach the monitor."""
    rejected = fleet.state.snapshot()["delivery"]["rejected"]
    a = _open(fleet.ep, fleet.pki.tls(OWN_INSTANCE_CN))
    try:
        a.put(frames_key("m2occ", 0, "m2occ-serve-tls"), _forged("m2occ-serve-tls", "veh-as-other"))
        ghost = a.liveliness().declare_token(alive_key("m2occ", "m2occ-serve-ghost"))
        forged_reply = _forged("m2occ-serve-tls", "veh-forged-reply")
        queryable = a.declare_queryable(f"{frames_key('m2occ', '*', 'm2occ-serve-tls')}/@adv/**",
                                        lambda q: q.reply(frames_key("m2occ", 0, "m2occ-serve-tls"), forged_reply))
        monitor = _open(fleet.ep, fleet.pki.tls(MONITOR_CN))
        try:
            replies = list(monitor.get(f"{frames_key('m2occ', '*', 'm2occ-serve-tls')}/@adv/**",
                                       accept_replies=zenoh.ReplyKeyExpr.ANY, timeout=3.0))
        finally:
            monitor.close()
        assert not [r for r in replies if r.ok is not None and b"veh-forged-reply" in r.ok.payload.to_bytes()]
        # its own keys: counted and listed (so the drops above are the access control's)
        a.put(frames_key("m2occ", 0, OWN_INSTANCE_CN), _forged(OWN_INSTANCE_CN, "veh-of-a"))
        own = a.liveliness().declare_token(alive_key("m2occ", OWN_INSTANCE_CN))
        wait_for(lambda: "veh-of-a" in fleet.counts()
                 and fleet.state.snapshot()["instances"].get(OWN_INSTANCE_CN, {}).get("up"), 30)
        _settle(fleet)
        counts, instances = fleet.counts(), fleet.state.snapshot()["instances"]
        assert "veh-as-other" not in counts and "veh-forged-reply" not in counts
        assert "m2occ-serve-ghost" not in instances
        assert fleet.state.snapshot()["delivery"]["rejected"] == rejected  # dropped at the router, not here
        for x in (ghost, queryable, own):
            x.undeclare()
    finally:
        a.close()


def test_a_monitor_certificate_cannot_announce_an_instance(fleet):
    monitor = _open(fleet.ep, fleet.pki.tls(MONITOR_CN))
    pool = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        ghost = monitor.liveliness().declare_token(alive_key("m2occ", "m2occ-serve-ghost2"))
        real = pool.liveliness().declare_token(alive_key("m2occ", "m2occ-serve-real"))  # the positive control
        wait_for(lambda: fleet.state.snapshot()["instances"].get("m2occ-serve-real", {}).get("up"), 30)
        _settle(fleet)
        assert "m2occ-serve-ghost2" not in fleet.state.snapshot()["instances"]
        ghost.undeclare()
        real.undeclare()
    finally:
        monitor.close()
        pool.close()


_JSON = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=20),
                     lambda kids: st.lists(kids, max_size=4) | st.dictionaries(st.text(max_size=8), kids, max_size=4),
                     max_leaves=20)


@settings(max_examples=3, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.lists(st.one_of(
    _JSON.map(lambda v: json.dumps(v).encode()),  # any JSON
    st.binary(max_size=200),  # any bytes
    st.fixed_dictionaries({"instance": st.just("m2occ-serve-fuzz"), "boot": st.text(max_size=10), "partition": _JSON,
                           "seq": _JSON, "frames": _JSON}).map(lambda v: json.dumps(v).encode()),  # batch-shaped
), min_size=40, max_size=40))
def test_fuzzed_samples_through_the_router_never_stop_the_monitor(fleet, payloads):
    """Generated payloads on an instance's key, through the real router: each is rejected or (rarely, when it is a
    valid batch) counted; the ingest never stops, every scrape parses, and the legitimate instance is still counted."""
    restarts = fleet.feed.restarts
    before = fleet.state.snapshot()["delivery"]
    fuzzer = _open(fleet.ep, fleet.pki.tls(INSTANCE_CN))
    try:
        pub = fuzzer.declare_publisher(frames_key("m2occ", 0, "m2occ-serve-fuzz"),
                                       congestion_control=zenoh.CongestionControl.BLOCK)
        for payload in payloads:
            pub.put(payload)
        _settle(fleet)  # one link, one order: every fuzzed sample was taken in before the real frames
    finally:
        fuzzer.close()
    after = fleet.state.snapshot()["delivery"]
    assert after["rejected"] > before["rejected"] and fleet.feed.restarts == restarts
    assert fleet.state.rejections["error"] == 0  # no check raised instead of saying why
    list(text_string_to_metric_families(fleet.state.metrics_text(fleet.feed.metrics())))
