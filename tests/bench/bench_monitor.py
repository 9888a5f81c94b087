"""Benchmark: how many fleet frames per second one `m2occ monitor` takes in with nothing lost.

Processes, all on this machine (loopback only): the Zenoh router of deploy/zenoh/, one publisher process that
drives INSTANCES service instances through the service's own events layer (``m2occ.service.events.EventPublisher``,
each with its own Zenoh session, as separate ``m2occ serve`` processes would publish: 2 cores cannot run the
inferences themselves), and the monitor(s) as real ``m2occ monitor`` processes in client mode. VEHICLES vehicles
each send RATE frames/s for SECONDS s; every frame goes to the next instance in turn (a round-robin balancer:
every instance sees every vehicle). After the publisher ends, the monitors' ``/api/fleet`` is polled until
their counts stop changing. Reported per row: frames published, counted (summed over the shards), lost as the
monitors count it, backlog drops, the rate the monitors kept up with, the monitor's resident memory per vehicle,
and what a ``/metrics`` scrape and a full snapshot cost at that fleet size.

    .venv/bin/python -m tests.bench.bench_monitor                      # the table of results/monitor/README.md
    .venv/bin/python -m tests.bench.bench_monitor --rows 10000x1 --shards 2 --seconds 20
    .venv/bin/python -m tests.bench.bench_monitor --json out.json
    .venv/bin/python -m tests.bench.bench_monitor --rows 10000x2 --transport both   # TLS + ACL against plain tcp
    .venv/bin/python -m tests.bench.bench_monitor --rows 10000x2 --transport both --acl-instances 1000  # 1,000 identities

--transport: ``tls`` (default) runs the router with its shipped config (mutual TLS, the access control), the
monitors and the publisher with their roles' certificates (made by deploy/zenoh/make_certs.py for the run);
``plain`` the lab's plain tcp router without access control; ``both`` runs every row both ways, one after the
other, and reports the TLS + ACL ingest rate as a share of plain's.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import httpx

from tests.integration.server_helpers import free_port

REPO = Path(__file__).resolve().parents[2]

ROWS = ["100x20", "1000x2", "1000x10", "10000x1", "5000x3", "10000x2"]


def publisher(args: argparse.Namespace) -> None:
    """The publisher process: INSTANCES EventPublishers fed round-robin at the fleet's rate; prints a JSON line."""
    from m2occ.service.events import EventConfig, EventPublisher
    from m2occ.service.metrics import Metrics

    tls = None
    if args.certs:
        from tests.integration.zenoh_fleet import INSTANCE_CN, FleetPKI

        tls = FleetPKI(Path(args.certs), Path(args.certs)).tls(INSTANCE_CN)
    pubs = [EventPublisher(EventConfig(mode="client", connect=[args.router], instance=f"m2occ-serve-{i}", tls=tls),
                           Metrics(), lambda: {"level": "OK"}) for i in range(args.instances)]
    for p in pubs:
        p.start()
    deadline = time.monotonic() + 30
    while not all(p.connected for p in pubs) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(args.settle)  # the monitors' subscriptions reach the router
    vehicles = [f"veh-{v:05d}" for v in range(args.vehicles)]
    total = int(args.vehicles * args.rate * args.seconds)
    tick = 0.01
    t0 = time.monotonic()
    sent = 0
    while sent < total:
        due = min(total, int((time.monotonic() - t0) * args.vehicles * args.rate) + 1)
        while sent < due:
            v = vehicles[sent % args.vehicles]
            # frame ids as a real fleet writes them: a timestamp, never parsed by the monitor
            record = {"vehicle": v, "frame_id": f"{v}-{1765780000000000 + sent * 500_000}",
                      "timestamp_us": 1765780000000000 + sent, "missing": ["CAM_BACK"] if sent % 7 == 0 else []}
            if record["missing"]:
                record.update(reconstructed=["CAM_BACK"], level="WARN", request_id=f"{sent:032x}")
            pubs[sent % args.instances].publish_record(record)
            sent += 1
        time.sleep(tick)
    elapsed = time.monotonic() - t0
    time.sleep(1.0)  # the last batches leave
    dropped = sum(p.metrics.events_dropped._value.get() for p in pubs)
    published = sum(p.metrics.events_published._value.get() for p in pubs)
    for p in pubs:
        p.close()
    print(json.dumps({"sent": sent, "published": published, "dropped": dropped, "elapsed_s": elapsed}), flush=True)


def state_kib_per_vehicle(vehicles: int, rate: float, seconds: float = 70.0) -> float:
    """The aggregate's own memory per vehicle (tracemalloc) once the windows and the rate window are full:
    ``vehicles`` vehicles at ``rate`` frames/s for ``seconds`` of simulated time, every 7th frame missing CAM_BACK."""
    import tracemalloc

    from m2occ.monitor.aggregate import FleetState

    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    st = FleetState()
    n = int(seconds * rate)
    for k in range(n):
        now = 1000.0 + k / rate
        st.on_batch({"instance": "svc-0", "boot": "b", "partition": 0, "seq": k * vehicles,
                     "frames": [{"vehicle": f"veh-{v:05d}", "frame_id": f"f{k}", "missing": ["CAM_BACK"] if k % 7 == 0
                                 else []} for v in range(vehicles)]}, now=now)
    used = tracemalloc.get_traced_memory()[0] - base
    tracemalloc.stop()
    return round(used / vehicles / 1024, 2)


def _rss_kib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def _start_monitor(router: str, shard: str, pki) -> tuple[subprocess.Popen, str]:
    from tests.integration.zenoh_fleet import MONITOR_CN

    port = free_port()
    tls = pki.flags(MONITOR_CN) if pki is not None else []
    p = subprocess.Popen([str(REPO / ".venv" / "bin" / "m2occ"), "monitor", "--mode", "client", "--connect", router,
                          "--no-tui", "--http-port", str(port), "--shard", shard, *tls], stdout=subprocess.PIPE,
                         text=True)
    assert "m2occ monitor" in p.stdout.readline()
    return p, f"http://127.0.0.1:{port}"


def acl_config(identities: int, folder: Path) -> Path:
    """The shipped router.json5 with its access control written for ``identities`` instance certificates: the
    shipped ones (m2occ-a, m2occ-b, the pool m2occ-serve) and made-up ones up to the count (one rule set each)."""
    from m2occ.monitor.zenoh_acl import recorded_command, render, replace_block

    shipped = (REPO / "deploy" / "zenoh" / "router.json5").read_text()
    args = recorded_command(shipped)
    roles, role = {}, None
    for a in args:
        if a.startswith("--"):
            role = a[2:-1]
            roles[role] = []
        else:
            roles[role].append(a)
    roles["instance"] += [f"m2occ-bench-{i}" for i in range(max(0, identities - len(roles["instance"])))]
    out = folder / f"router-{identities}.json5"
    out.write_text(replace_block(shipped, render("m2occ", roles), str(out)))
    return out


def run_row(vehicles: int, rate: float, seconds: float, shards: int, instances: int, pki=None,
            config: Path | None = None) -> dict:
    """One row; ``pki`` (``tests.integration.zenoh_fleet.FleetPKI``): the shipped TLS + ACL router (``config``:
    another access control, ``acl_config``), else plain tcp."""
    from tests.integration.zenoh_fleet import start_router

    router_ep = f"{'tls' if pki is not None else 'tcp'}/127.0.0.1:{free_port()}"
    t_router = time.perf_counter()
    router = start_router(router_ep, pki, config if pki is not None else None)
    router_start_s = time.perf_counter() - t_router
    monitors = [_start_monitor(router_ep, f"{i}/{shards}", pki) for i in range(shards)]
    try:
        time.sleep(1.0)
        rss0 = [_rss_kib(m.pid) for m, _ in monitors]
        certs = ["--certs", str(pki.fleet)] if pki is not None else []
        pub = subprocess.run([sys.executable, "-m", "tests.bench.bench_monitor", "--role", "publisher", "--router",
                              router_ep, "--vehicles", str(vehicles), "--rate", str(rate), "--seconds", str(seconds),
                              "--instances", str(instances), *certs], capture_output=True, text=True,
                             timeout=seconds + 120, cwd=REPO)
        if pub.returncode != 0:
            raise RuntimeError(pub.stderr[-2000:])
        sent = json.loads(pub.stdout.strip().splitlines()[-1])
        t_end = time.monotonic()
        history: list[int] = []
        while True:  # until the monitors' counts stop changing for 3 s (or 60 s pass)
            snaps = [httpx.get(f"{url}/api/fleet", params={"limit": 0}, timeout=60).json() for _, url in monitors]
            history.append(sum(s["summary"]["frames"] for s in snaps))
            if (len(history) > 6 and len(set(history[-7:])) == 1) or time.monotonic() - t_end > 60:
                break
            time.sleep(0.5)
        drain_s = time.monotonic() - t_end
        rss1 = [_rss_kib(m.pid) for m, _ in monitors]
        t = time.perf_counter()
        metrics = httpx.get(f"{monitors[0][1]}/metrics", timeout=60).text
        metrics_ms = (time.perf_counter() - t) * 1000
        t = time.perf_counter()
        httpx.get(f"{monitors[0][1]}/api/fleet", timeout=60)
        snapshot_ms = (time.perf_counter() - t) * 1000
        counted = history[-1]
        lost = sum(s["delivery"]["lost"] for s in snaps)
        per_shard = [s["summary"]["frames"] for s in snaps]
        row = {"vehicles": vehicles, "rate_hz": rate, "frames_per_s": vehicles * rate, "seconds": seconds,
               "shards": shards, "instances": instances, "published": sent["published"],
               "publisher_dropped": sent["dropped"], "counted": counted, "per_shard": per_shard,
               "lost_reported": lost, "backlog_dropped": sum(s["delivery"]["backlog_dropped"] for s in snaps),
               "zenoh_missed": sum(s["delivery"]["zenoh_missed"] for s in snaps),
               "vehicles_seen": sum(s["summary"]["vehicles"] for s in snaps),
               "publish_s": round(sent["elapsed_s"], 2), "drain_after_s": round(drain_s - 3.5, 1),
               "ingest_fps": round(counted / (sent["elapsed_s"] + max(0.0, drain_s - 3.5)), 0),
               "rss_kib_per_vehicle": round(sum(b - a for a, b in zip(rss0, rss1, strict=True)) / vehicles, 2),
               "metrics_ms": round(metrics_ms, 1), "metrics_kib": round(len(metrics) / 1024, 1),
               "snapshot_ms": round(snapshot_ms, 1)}
        row["complete"] = row["counted"] == row["published"] and row["publisher_dropped"] == 0
        row["transport"] = "tls+acl" if pki is not None else "plain"
        row["router_start_s"] = round(router_start_s, 2)
        return row
    finally:
        for m, _ in monitors:
            m.terminate()
            m.wait(10)
        router.terminate()
        router.wait(10)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--role", default="bench", choices=["bench", "publisher"])
    ap.add_argument("--router")
    ap.add_argument("--vehicles", type=int, default=1000)
    ap.add_argument("--rate", type=float, default=1.0)
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--instances", type=int, default=4)
    ap.add_argument("--settle", type=float, default=2.0)
    ap.add_argument("--rows", nargs="*", default=ROWS, help="VEHICLESxRATE rows")
    ap.add_argument("--shards", type=int, default=1)
    ap.add_argument("--json", help="also write the rows here")
    ap.add_argument("--transport", default="tls", choices=["tls", "plain", "both"])
    ap.add_argument("--acl-instances", type=int, default=0,
                    help="write the router's access control for this many instance certificates, one rule set each "
                    "(default: the shipped router.json5 as it is)")
    ap.add_argument("--certs", help=argparse.SUPPRESS)  # the publisher role: the fleet's certificate folder
    args = ap.parse_args()
    if args.role == "publisher":
        publisher(args)
        return
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    print(f"CPU: {cpu}, {os.cpu_count()} cores; {args.instances} instances, {args.shards} monitor shard(s), "
          f"{args.seconds:g} s per row")
    import tempfile

    from tests.integration.zenoh_fleet import make_pki

    tmp = tempfile.TemporaryDirectory(prefix="m2occ-bench-pki-")
    pki = make_pki(Path(tmp.name)) if args.transport != "plain" else None
    transports = {"tls": [pki], "plain": [None], "both": [pki, None]}[args.transport]
    config = acl_config(args.acl_instances, Path(tmp.name)) if args.acl_instances else None
    print("| transport | vehicles | Hz each | frames/s | published | counted | lost reported | backlog drops | complete | "
          "ingest frames/s | RSS KiB / vehicle | /metrics ms (KiB) | snapshot ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for spec in args.rows:
        v, r = spec.split("x")
        for t in transports:
            row = run_row(int(v), float(r), args.seconds, args.shards, args.instances, t, config)
            rows.append(row)
            shards = "" if args.shards == 1 else f" ({' + '.join(map(str, row['per_shard']))})"
            print(f"| {row['transport']} | {row['vehicles']} | {row['rate_hz']:g} | {row['frames_per_s']:g} | "
                  f"{row['published']} | {row['counted']}{shards} | {row['lost_reported']} | {row['backlog_dropped']} | "
                  f"{'yes' if row['complete'] else 'NO'} | {row['ingest_fps']:g} | {row['rss_kib_per_vehicle']} | "
                  f"{row['metrics_ms']} ({row['metrics_kib']}) | {row['snapshot_ms']} |", flush=True)
        if args.transport == "both":
            tls_row, plain_row = rows[-2], rows[-1]
            print(f"  {spec}: TLS + ACL ({args.acl_instances or 'shipped'} instance identities) ingest "
                  f"{tls_row['ingest_fps']:g} frames/s = {100 * tls_row['ingest_fps'] / max(plain_row['ingest_fps'], 1):.0f} "
                  f"% of plain tcp's; router ready in {tls_row['router_start_s']} s (plain "
                  f"{plain_row['router_start_s']} s)", flush=True)
    state = {f"{v}x{r:g}": state_kib_per_vehicle(v, r) for v, r in ((1000, 1.0), (1000, 12.0))}
    print("aggregate memory per vehicle (tracemalloc, windows full, 70 s simulated): "
          + ", ".join(f"{k} Hz: {x} KiB" for k, x in state.items()))
    if args.json:
        Path(args.json).write_text(json.dumps({"cpu": cpu, "rows": rows, "state_kib_per_vehicle": state}, indent=1))


if __name__ == "__main__":
    main()
