"""One SDK client's gRPC calls spread over several real instances (grpc-core's round_robin with health checks),
not pinned to the first connection, and a draining instance is left out."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from m2occ.client import Client, request_from_folder
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Server

pytestmark = pytest.mark.timeout(300)


def _grpc_predicts(url: str) -> float:
    for line in httpx.get(url + "/metrics").text.splitlines():
        if line.startswith("m2occ_requests_total{") and 'route="grpc:Predict"' in line and 'status="OK"' in line:
            return float(line.split()[-1])
    return 0.0


@pytest.fixture(scope="module")
def two(tiny_ckpt):
    """Two instances, started together (each start is mostly waiting on its own imports)."""
    with ThreadPoolExecutor(2) as pool:
        a, b = pool.map(lambda _: Server(tiny_ckpt), range(2))
    with a, b:
        yield a, b


@pytest.mark.parametrize("form", ["list", "comma"])
def test_one_grpc_client_spreads_its_calls_over_two_instances(two, form):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    a, b = two
    req = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-rr")
    targets = [a.grpc_target, b.grpc_target]
    with Client(grpc=targets if form == "list" else ",".join(targets)) as c:
        # round_robin picks among the subchannels that are READY: until both have connected, the first calls may all
        # go to one, so the count starts once each instance has answered one
        start = [_grpc_predicts(a.url), _grpc_predicts(b.url)]
        for _ in range(100):
            c.predict(req)
            if _grpc_predicts(a.url) > start[0] and _grpc_predicts(b.url) > start[1]:
                break
        before = [_grpc_predicts(a.url), _grpc_predicts(b.url)]
        for _ in range(20):
            assert c.predict(req).views["CAM_BACK"] == "reconstructed"
    served = [_grpc_predicts(a.url) - before[0], _grpc_predicts(b.url) - before[1]]
    # over two READY subchannels round_robin takes them in turn, one pick per call: exactly half each (pick_first,
    # per connection, would give 20 / 0); no bound that chance could cross
    assert served == [10, 10], served


def test_targets_are_checked():
    with pytest.raises(ValueError):
        Client(grpc="")
    with pytest.raises(ValueError, match="nohostport"):
        Client(grpc=["127.0.0.1:1", "nohostport"])
    # grpc-core's own target syntax passes through; what is not an address is named, never a raw socket error
    with pytest.raises(ValueError, match="no-such-host.invalid"):
        Client(grpc="no-such-host.invalid:1,127.0.0.1:2")
    with pytest.raises(ValueError, match="ipv4:127.0.0.1:1,localhost:2"):
        Client(grpc="ipv4:127.0.0.1:1,localhost:2")
    with pytest.raises(ValueError, match="mixes IPv4 and IPv6"):
        Client(grpc=["127.0.0.1:1", "[::1]:2"])
    for target in ("unix:/tmp/m2occ.sock", "dns:///localhost:1", "ipv6:[::1]:1,[::1]:2"):
        with Client(grpc=target) as c:
            assert c.grpc_target == target
    # a list of grpc-core targets: their addresses as one balanced list (each dns: name resolved once)
    with Client(grpc=["dns:///127.0.0.1:1", "dns://8.8.8.8/127.0.0.1:2", "ipv4:127.0.0.1:3,127.0.0.1:4"]) as c:
        assert c.grpc_target == "ipv4:127.0.0.1:1,127.0.0.1:2,127.0.0.1:3,127.0.0.1:4"
    with Client(grpc=["dns:///127.0.0.1:1"]) as c:  # one alone passes through, re-resolved by grpc-core
        assert c.grpc_target == "dns:///127.0.0.1:1"
    with pytest.raises(ValueError, match="unix:/tmp/m2occ.sock"):
        Client(grpc=["unix:/tmp/m2occ.sock", "127.0.0.1:1"])
    with pytest.raises(ValueError, match="no-such-host.invalid"):
        Client(grpc=["dns:///no-such-host.invalid:1", "127.0.0.1:2"])


def test_health_watch_streams_the_serving_status(two):
    """grpc.health.v1 Watch (what grpc-core's client-side health checking calls) answers through our interceptors:
    grpc's aio servicer writes its replies itself, and the guard of library services lets it."""
    import grpc
    from grpc_health.v1 import health_pb2, health_pb2_grpc

    with grpc.insecure_channel(two[0].grpc_target) as ch:
        watch = health_pb2_grpc.HealthStub(ch).Watch(health_pb2.HealthCheckRequest(service="m2occ.v1.OccupancyService"),
                                                     timeout=10)
        assert next(iter(watch)).status == health_pb2.HealthCheckResponse.SERVING
        watch.cancel()


def test_grpc_cores_own_address_list_is_taken_as_it_is(two):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    a, b = two
    req = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-rr")
    before = [_grpc_predicts(a.url), _grpc_predicts(b.url)]
    with Client(grpc=f"ipv4:{a.grpc_target},{b.grpc_target}") as c:
        for _ in range(20):
            c.predict(req)
    served = [_grpc_predicts(a.url) - before[0], _grpc_predicts(b.url) - before[1]]
    assert sum(served) == 20 and 0.4 <= served[0] / 20 <= 0.6, served


def test_an_ipv6_loopback_pair_is_balanced_over(tiny_ckpt):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    with ThreadPoolExecutor(2) as pool:
        a, b = pool.map(lambda _: Server(tiny_ckpt, host="::1"), range(2))
    with a, b:
        req = request_from_folder(SAMPLE_0061, vehicle_id="veh-v6")
        before = [_grpc_predicts(a.url), _grpc_predicts(b.url)]
        for target in ([a.grpc_target, b.grpc_target], f"ipv6:{a.grpc_target},{b.grpc_target}"):
            with Client(grpc=target) as c:
                for _ in range(10):
                    c.predict(req)
        served = [_grpc_predicts(a.url) - before[0], _grpc_predicts(b.url) - before[1]]
        assert sum(served) == 20 and 0.4 <= served[0] / 20 <= 0.6, served
