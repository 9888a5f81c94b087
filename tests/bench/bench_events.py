"""Benchmark: what Zenoh advanced publishers cost the service, measured in one run.

1. Publishing cost per event: the same real frame and views payloads put through a plain Zenoh publisher
   (what the service used before) and through the advanced publisher the service uses now (cache, sequence
   numbers, heartbeats, publisher detection), with a live subscriber on loopback; ratio advanced / plain.
   The request path itself only enqueues (``EventPublisher.publish_reply``); its cost is reported too.
2. Memory: a fresh process fills the caches of VEHICLES advanced publishers (two keys each, CACHE samples each)
   and reports its resident memory growth per cached sample: the primitive the service's partition caches are
   made of (``m2occ.service.events`` bounds them by partitions x cache x batch). What a fleet costs the monitor, and
   why the service no longer keeps a publisher per vehicle: ``tests/bench/bench_monitor.py``.

    .venv/bin/python -m tests.bench.bench_events [--events 3000] [--vehicles 1024] [--cache 256]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

FRAME = {"vehicle": "veh-0001", "frame_id": "veh-0001-123456", "timestamp_us": 1765780000000000,
         "missing": ["CAM_BACK"], "instance": "m2occ-7d9f8c-abcde", "boot": "1a2b3c4d", "seq": 123456}
VIEWS = {**FRAME, "reconstructed": ["CAM_BACK"], "level": "WARN", "request_id": "0123456789abcdef0123456789abcdef"}

FILL = r"""
import json, sys, zenoh, zenoh.ext as zx
from m2occ.fleet.zenoh import zenoh_config
vehicles, cache, frame, views = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
s = zenoh.open(zenoh_config("peer", [], [], timestamping=True))
def rss():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
base = rss()
pubs = []
for v in range(vehicles):
    for kind, payload in (("frame", frame), ("views", views)):
        p = zx.declare_advanced_publisher(s, f"bench/fleet/veh-{v}/{kind}", encoding=zenoh.Encoding.APPLICATION_JSON,
                                          cache=zx.CacheConfig(cache),
                                          sample_miss_detection=zx.MissDetectionConfig(heartbeat=1.0),
                                          publisher_detection=True)
        for _ in range(cache + 1):
            p.put(payload)
        pubs.append(p)
print(json.dumps({"base": base, "full": rss()}))
"""


def _rate(pub, payloads: list[str], n: int) -> float:
    t = time.perf_counter()
    for i in range(n):
        pub.put(payloads[i % 2])
    return (time.perf_counter() - t) / n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--events", type=int, default=3000)
    ap.add_argument("--vehicles", type=int, default=1024)
    ap.add_argument("--cache", type=int, default=256)
    args = ap.parse_args()

    import zenoh
    import zenoh.ext as zx

    from m2occ.fleet.zenoh import zenoh_config
    from tests.integration.server_helpers import free_port

    ep = f"tcp/127.0.0.1:{free_port()}"
    pub_s = zenoh.open(zenoh_config("peer", [], [ep], timestamping=True))
    sub_s = zenoh.open(zenoh_config("peer", [ep], []))
    got = [0]
    sub = zx.declare_advanced_subscriber(sub_s, "bench/**", lambda s: got.__setitem__(0, got[0] + 1),
                                         history=zx.HistoryConfig(detect_late_publishers=True),
                                         recovery=zx.RecoveryConfig(heartbeat=True))
    payloads = [json.dumps(FRAME), json.dumps(VIEWS)]
    plain = pub_s.declare_publisher("bench/plain", encoding=zenoh.Encoding.APPLICATION_JSON)
    adv = zx.declare_advanced_publisher(pub_s, "bench/advanced", encoding=zenoh.Encoding.APPLICATION_JSON,
                                        cache=zx.CacheConfig(args.cache),
                                        sample_miss_detection=zx.MissDetectionConfig(heartbeat=1.0),
                                        publisher_detection=True)
    time.sleep(1.0)  # let the subscription propagate so both publishers really send
    times = {"plain": [], "advanced": []}
    for _ in range(3):  # interleaved rounds: both see the same machine
        times["plain"].append(_rate(plain, payloads, args.events))
        times["advanced"].append(_rate(adv, payloads, args.events))
    best = {k: min(v) for k, v in times.items()}

    from m2occ.service.events import EventConfig, EventPublisher
    from m2occ.service.metrics import Metrics

    class _Reply:  # the shape publish_reply reads
        class request:  # noqa: N801
            vehicle_id, frame_id, timestamp_us = "veh-0001", "veh-0001-1", 1

        class prediction:  # noqa: N801
            missing, reconstructed, views = ["CAM_BACK"], ["CAM_BACK"], [0] * 6

        request_id, trace_id, trace = "r", "", None

    ev = EventPublisher(EventConfig(enabled=False, queue_size=10 * args.events), Metrics(), dict)
    t = time.perf_counter()
    for _ in range(args.events):
        ev.publish_reply(_Reply)
    enqueue = (time.perf_counter() - t) / args.events
    print(f"per event: plain publisher {best['plain'] * 1e6:.1f} us, advanced {best['advanced'] * 1e6:.1f} us "
          f"(ratio {best['advanced'] / best['plain']:.2f}, events thread); request path enqueue "
          f"{enqueue * 1e6:.1f} us per request (its frame record), received {got[0]}")
    for x in (sub, plain, adv):
        x.undeclare()
    pub_s.close()
    sub_s.close()

    out = subprocess.run([sys.executable, "-c", FILL, str(args.vehicles), str(args.cache), payloads[0], payloads[1]],
                         capture_output=True, text=True, check=True, cwd=REPO)
    r = json.loads(out.stdout.strip().splitlines()[-1])
    samples = 2 * args.vehicles * args.cache
    grown = r["full"] - r["base"]
    print(f"memory: {args.vehicles} vehicles x 2 keys x {args.cache} samples = {samples} cached samples: "
          f"RSS +{grown / 2**20:.1f} MiB ({grown / samples:.0f} bytes per sample; payloads "
          f"{len(payloads[0])} / {len(payloads[1])} bytes)")


if __name__ == "__main__":
    main()
