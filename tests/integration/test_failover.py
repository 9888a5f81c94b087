"""Failover behind the shipped balancer: two real instances behind Debian's HAProxy running
deploy/haproxy/haproxy.cfg as shipped, two REST and two gRPC SDK clients calling back to back; one instance is
SIGKILLed while it runs requests and restarted, then the other is rolled (SIGTERM: it drains, exits 0, restarts).
Every call is answered, counted per phase, and each instance's share of the calls (REST and gRPC) is printed and
checked: one gRPC connection's calls are balanced per call, not per connection."""

from __future__ import annotations

import json
import shutil
import threading
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import httpx
import pytest

from m2occ.client import Client, request_from_folder
from m2occ.proto.v1 import occupancy_pb2 as pb
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Balancer, Server, free_port, wait_for

HAPROXY = shutil.which("haproxy")
pytestmark = [pytest.mark.timeout(240),
              pytest.mark.skipif(HAPROXY is None, reason="Debian's haproxy is missing (scripts/setup.sh installs it)")]

TRANSPORTS = ("rest", "grpc")


@dataclass
class Load:
    """What the clients did: answered calls and failures, by the phase they were sent in."""

    phase: str = "both"
    stop: threading.Event = field(default_factory=threading.Event)
    answered: list[tuple[str, str, str]] = field(default_factory=list)  # (phase, transport, request id)
    failed: list[tuple[str, str, str]] = field(default_factory=list)  # (phase, transport, error)

    def count(self, phase: str, transport: str) -> int:
        return sum(1 for p, t, _ in list(self.answered) if p == phase and t == transport)

    def wait(self, phase: str, calls: int, timeout: float = 60) -> None:
        """Until ``calls`` of each transport sent in ``phase`` were answered."""
        wait_for(lambda: all(self.count(phase, t) >= calls for t in TRANSPORTS) or bool(self.failed), timeout)


def _with_id(base: pb.PredictRequest, request_id: str) -> pb.PredictRequest:
    req = pb.PredictRequest()
    req.CopyFrom(base)
    req.request_id = request_id
    return req


def _client(lb: Balancer, transport: str) -> Client:
    return Client(url=lb.url) if transport == "rest" else Client(grpc=lb.grpc_target)


def _calls(load: Load, transport: str, index: int, client: Client, base: pb.PredictRequest) -> None:
    n = 0
    while not load.stop.is_set():
        req = _with_id(base, f"{transport}{index}-{n}")
        n += 1
        phase = load.phase
        try:
            if client.predict(req).views["CAM_BACK"] != "reconstructed":
                raise AssertionError("CAM_BACK not reconstructed")
            load.answered.append((phase, transport, req.request_id))
        except Exception as exc:  # every failure is the test's finding: it is counted, not raised in this thread
            load.failed.append((phase, transport, repr(exc)))


def _answers(server: Server) -> Counter[str]:
    """Request ids the instance answered (its access lines)."""
    lines = [json.loads(x) for x in list(server.stderr_lines) if x.startswith("{")]
    return Counter(x["request_id"] for x in lines if x.get("msg") == "predicted")


def _in_flight(server: Server) -> bool:
    try:
        text = httpx.get(server.url + "/metrics", timeout=2).text
    except httpx.HTTPError:
        return False
    return any(line.startswith("m2occ_queue_depth ") and float(line.split()[1]) >= 1 for line in text.splitlines())


def test_kill_and_roll_behind_the_shipped_balancer(tiny_ckpt, tmp_path, capsys):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    ports = {f"{n}_{k}": free_port() for n in "ab" for k in ("rest", "grpc")}

    def start(name: str) -> Server:  # the same ports on every start: the balancer's configuration names them
        return Server(tiny_ckpt, "--http-port", str(ports[f"{name}_rest"]), "--grpc-port", str(ports[f"{name}_grpc"]),
                      "--instance", f"svc-{name}", "--drain-seconds", "20")

    base = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-failover")
    with ThreadPoolExecutor(2) as pool:
        a, b = pool.map(start, "ab")
    instances = [("a", a), ("b", b)]  # every process that ran, with the instance it was
    load = Load()
    try:
        with Balancer(HAPROXY, ports, tmp_path / "haproxy.log") as lb:
            lb.wait_state("m2occ-a", "UP")
            lb.wait_state("m2occ-b", "UP")
            # one client alone, one call at a time: per call, not per connection (a gRPC channel is one connection)
            for t in TRANSPORTS:
                with _client(lb, t) as one:
                    for n in range(20):
                        one.predict(_with_id(base, f"alone-{t}-{n}"))
            ids = [f"alone-{t}-{n}" for t in TRANSPORTS for n in range(20)]
            wait_for(lambda: sum((_answers(a) + _answers(b))[r] for r in ids) == len(ids), 10)  # log lines read
            alone = {t: sum(_answers(a)[f"alone-{t}-{n}"] for n in range(20)) for t in TRANSPORTS}
            clients = [(t, i, _client(lb, t))
                       for t in TRANSPORTS for i in range(2)]
            threads = [threading.Thread(target=_calls, args=(load, t, i, c, base), daemon=True) for t, i, c in clients]
            for th in threads:
                th.start()
            load.wait("both", 10)

            wait_for(lambda: _in_flight(a), 20)  # killed while it runs a request
            a.kill()
            load.phase = "a killed"
            load.wait("a killed", 4)
            a = start("a")
            instances.append(("a", a))
            lb.wait_state("m2occ-a", "UP")
            load.phase = "a back"
            load.wait("a back", 4)

            load.phase = "b rolling"
            t_roll = time.perf_counter()
            assert b.terminate() == 0  # drained: its in-flight requests finished, then it exited cleanly
            roll_exit = time.perf_counter() - t_roll
            b = start("b")
            instances.append(("b", b))
            lb.wait_state("m2occ-b", "UP")
            roll_up = time.perf_counter() - t_roll
            load.phase = "both again"
            load.wait("both again", 10)
            load.stop.set()
            for th in threads:
                th.join(60)
            for _, _, c in clients:
                c.close()
    finally:
        load.stop.set()
        for _, s in instances:
            s.kill()

    served_by: dict[str, str] = {}
    answers: Counter[str] = Counter()
    for name, s in instances:
        got = _answers(s)
        answers.update(got)
        served_by.update({rid: name for rid in got})
    table = ["phase        transport  answered  failed  served by a / b"]
    for phase in ("both", "a killed", "a back", "b rolling", "both again"):
        for t in TRANSPORTS:
            rids = [r for p, tt, r in load.answered if p == phase and tt == t]
            on_a = sum(1 for r in rids if served_by.get(r) == "a")
            fails = sum(1 for p, tt, _ in load.failed if p == phase and tt == t)
            table.append(f"{phase:<12} {t:<9} {len(rids):>9} {fails:>7}  {on_a} / {len(rids) - on_a}")
    with capsys.disabled():
        print("\nfailover behind deploy/haproxy/haproxy.cfg:\n" + "\n".join(table)
              + f"\none client alone, 20 calls: served by a: REST {alone['rest']}, gRPC {alone['grpc']}"
              + f"\nrolling b: SIGTERM to exit {roll_exit:.1f} s, to UP behind the balancer again {roll_up:.1f} s")

    assert load.failed == [], load.failed[:5]
    sent = [r for _, _, r in load.answered]
    assert all(answers[r] >= 1 for r in sent)  # every answer the clients got came from an instance's access line
    # at most one repeat per client: a request the killed instance ran to its access line but never sent back
    assert sum(n - 1 for n in answers.values() if n > 1) <= len(clients), [r for r, n in answers.items() if n > 1]
    # Balanced per call, checked exactly rather than by a share (a share of a few dozen calls crosses any bound now
    # and then: it follows how fast each instance happens to run). The shipped balancer is leastconn: a request goes
    # to the UP server with the fewest requests in flight, ties to the one that has waited longest (HAProxy
    # requeues a server behind the others of its count when its request ends). So one client calling back to back
    # alternates a, b, a, b over its one connection: exactly 10 of 20 on each (per connection would give 20 / 0).
    assert alone == {t: 10 for t in TRANSPORTS}, alone
    # With several clients, a server is picked twice in a row only while the other is busy with a request of its
    # own, so in a phase of >= 10 calls a transport (seconds of tiny-model requests of ~0.1 s) both serve. How
    # many each serves depends on their speed, which is printed above, not asserted.
    for t in TRANSPORTS:
        for phase in ("both", "both again"):
            rids = [r for p, tt, r in load.answered if tt == t and p == phase]
            on = Counter(served_by.get(r) for r in rids)
            assert len(rids) >= 10 and on["a"] >= 1 and on["b"] >= 1, (t, phase, on)
    assert all(load.count("a killed", t) >= 4 for t in TRANSPORTS)  # B alone carried the load
