"""Benchmark: an hour of steady load on one real ``m2occ serve`` (the soak). Not run in CI.

One instance (the shipped default model and runtime unless told otherwise) with events on: it publishes over
Zenoh on a loopback endpoint to a real ``m2occ monitor``. CLIENTS SDK clients (half REST, half gRPC) each send
the real nuScenes sample at RATE requests/s on a fixed schedule (a late request goes at once; none are skipped),
the missing views cycling through none, CAM_BACK, and three cameras, for MINUTES minutes; then it ends by itself.
Each minute it samples the server process: resident memory, open file descriptors, threads; and the minute's
client latencies (p50 / p99) and errors. Written to OUT (default results/soak/): soak.json (every minute),
README.md (the table, the targets and whether each held, the CPU), soak.png (the plot).

The default load (0.4 requests/s) is about a quarter of what one 2-core instance serves (~0.65 s per
inference on a Zen 1 EPYC): a soak measures what steady use leaks, not a queue that grows.

Targets: 0 errors; RSS growth after the first 5 minutes <= 5 %; fds and threads flat; p99 of the last
10 minutes <= 1.2x the first 10.

    .venv/bin/python -m tests.bench.bench_soak                       # 60 minutes, 4 clients at 0.1 req/s each
    .venv/bin/python -m tests.bench.bench_soak --minutes 3 --out /tmp/soak
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import psutil

from m2occ.client import Client, request_from_folder
from m2occ.proto.v1 import occupancy_pb2 as pb
from tests.integration.server_helpers import Server, free_port, start_monitor, stop_processes

REPO = Path(__file__).resolve().parents[2]

SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"
DROPS = ([], ["CAM_BACK"], ["CAM_BACK", "CAM_FRONT_LEFT", "CAM_BACK_RIGHT"])


@dataclass
class Minute:
    """What the clients saw in one minute: latencies (s) of answered calls and the errors."""

    latencies: list[float] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)


@dataclass
class Soak:
    stop: threading.Event = field(default_factory=threading.Event)
    minutes: dict[int, Minute] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)
    t0: float = 0.0

    def record(self, latency: float | None, error: str = "") -> None:
        m = int((time.monotonic() - self.t0) // 60)
        with self.lock:
            got = self.minutes.setdefault(m, Minute())
            if error:
                got.errors.append(error)
            else:
                got.latencies.append(latency or 0.0)


def _client(soak: Soak, make: callable, rate: float, offset: float, requests: list[pb.PredictRequest]) -> None:
    with make() as c:
        n = 0
        start = soak.t0 + offset
        while not soak.stop.is_set():
            due = start + n / rate
            wait = due - time.monotonic()
            if wait > 0 and soak.stop.wait(wait):
                break
            t = time.perf_counter()
            try:
                c.predict(requests[n % len(requests)])
                soak.record(time.perf_counter() - t)
            except Exception as exc:  # counted: every error is the soak's finding
                soak.record(None, repr(exc)[:200])
            n += 1


def _quantile(xs: list[float], q: float) -> float:
    if not xs:
        return float("nan")
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def _sample(proc: psutil.Process) -> dict:
    with proc.oneshot():
        return {"rss_mib": proc.memory_info().rss / 2**20, "fds": proc.num_fds(), "threads": proc.num_threads()}


def _verdicts(rows: list[dict]) -> list[tuple[str, str, bool]]:
    """(target, measured, held) for the soak's targets."""
    errors = sum(r["errors"] for r in rows)
    late = [r for r in rows if r["minute"] >= 5] or rows
    growth = (max(r["rss_mib"] for r in late) / late[0]["rss_mib"] - 1) * 100
    first = [x for r in rows[:10] for x in r["_lat"]]
    last = [x for r in rows[-10:] for x in r["_lat"]]
    p99_ratio = _quantile(last, 0.99) / _quantile(first, 0.99)
    fds = (min(r["fds"] for r in late), max(r["fds"] for r in late))
    threads = (min(r["threads"] for r in late), max(r["threads"] for r in late))
    return [("0 errors", str(errors), errors == 0),
            ("RSS growth after minute 5 <= 5 %", f"{growth:+.1f} %", growth <= 5.0),
            ("fds flat after minute 5", f"{fds[0]}..{fds[1]}", fds[1] - fds[0] <= 4),
            ("threads flat after minute 5", f"{threads[0]}..{threads[1]}", threads[1] - threads[0] <= 2),
            ("p99 last 10 min <= 1.2x first 10", f"{p99_ratio:.2f}x", p99_ratio <= 1.2)]


def _plot(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = [r["minute"] + 1 for r in rows]
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.4))
    ax[0].plot(m, [r["p50_ms"] for r in rows], label="p50")
    ax[0].plot(m, [r["p99_ms"] for r in rows], label="p99")
    ax[0].set(title="client latency (ms)", xlabel="minute")
    ax[0].legend()
    ax[1].plot(m, [r["rss_mib"] for r in rows])
    ax[1].set(title="server RSS (MiB)", xlabel="minute")
    ax[2].plot(m, [r["fds"] for r in rows], label="fds")
    ax[2].plot(m, [r["threads"] for r in rows], label="threads")
    ax[2].set(title="server fds and threads", xlabel="minute")
    ax[2].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--minutes", type=int, default=60)
    ap.add_argument("--clients", type=int, default=4, help="SDK clients, half REST and half gRPC (default 4)")
    ap.add_argument("--rate", type=float, default=0.1, help="requests/s per client (default 0.1)")
    ap.add_argument("--checkpoint", default=None, help="default: the shipped model")
    ap.add_argument("--runtime", default="auto")
    ap.add_argument("--precision", default="auto")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path, default=REPO / "results" / "soak")
    args = ap.parse_args()
    if args.minutes < 1 or args.clients < 1 or args.rate <= 0:
        ap.error("--minutes and --clients must be >= 1 and --rate > 0")
    args.out.mkdir(parents=True, exist_ok=True)
    requests = []
    for i, drop in enumerate(DROPS):
        r = request_from_folder(SAMPLE, drop=drop, vehicle_id=f"veh-soak-{i}")
        requests.append(r)

    zport, mport = free_port(), free_port()
    env = {"M2OCC_RUNTIME": args.runtime, "M2OCC_PRECISION": args.precision}
    ckpt = Path(args.checkpoint) if args.checkpoint else None
    with Server(ckpt, "--threads", str(args.threads), "--zenoh-listen", f"tcp/127.0.0.1:{zport}",
                "--instance", "svc-soak", zenoh=True, env=env, wait_ready=False) as server:
        server.wait_ready(timeout=900)  # auto times its candidates at start: minutes on 2 busy cores
        monitor = start_monitor(zport, mport, Path(tempfile.mkdtemp(prefix="m2occ-soak-")) / "monitor.log")
        proc = psutil.Process(server.proc.pid)
        with Client(url=server.url) as c:
            model = c.model_info()
        soak = Soak(t0=time.monotonic())
        makers = [(lambda: Client(url=server.url)) if i % 2 == 0 else (lambda: Client(grpc=server.grpc_target))
                  for i in range(args.clients)]
        threads = [threading.Thread(target=_client, args=(soak, mk, args.rate, i / (args.rate * args.clients), requests),
                                    daemon=True) for i, mk in enumerate(makers)]
        for t in threads:
            t.start()
        rows: list[dict] = []
        try:
            for minute in range(args.minutes):
                end = soak.t0 + 60 * (minute + 1)
                while time.monotonic() < end:
                    time.sleep(min(1.0, max(0.0, end - time.monotonic())))
                if server.proc.poll() is not None:
                    raise SystemExit(f"the server exited ({server.proc.returncode}) in minute {minute + 1}")
                with soak.lock:
                    got = soak.minutes.get(minute, Minute())
                    lat = list(got.latencies)
                row = {"minute": minute, "answered": len(lat), "errors": len(got.errors),
                       "p50_ms": _quantile(lat, 0.5) * 1e3, "p99_ms": _quantile(lat, 0.99) * 1e3, **_sample(proc),
                       "_lat": lat, "first_error": got.errors[0] if got.errors else ""}
                rows.append(row)
                print(f"minute {minute + 1:>3}/{args.minutes}: {row['answered']} answered, {row['errors']} errors, "
                      f"p50 {row['p50_ms']:.0f} ms, p99 {row['p99_ms']:.0f} ms, RSS {row['rss_mib']:.0f} MiB, "
                      f"fds {row['fds']}, threads {row['threads']}", flush=True)
        finally:
            soak.stop.set()
            for t in threads:
                t.join(30)
            stop_processes(monitor)
        rc = server.terminate()

    verdicts = _verdicts(rows)
    cpu = platform.processor() or platform.machine()
    try:  # the name and, where it is as vague as "AMD EPYC", the family and model that tell the generation
        info = dict(line.split(":", 1) for line in Path("/proc/cpuinfo").read_text().split("\n\n")[0].splitlines()
                    if ":" in line)
        info = {k.strip(): v.strip() for k, v in info.items()}
        cpu = f"{info['model name']} (family {info['cpu family']} model {info['model']})"
    except (OSError, KeyError):
        pass
    record = {"cpu": cpu, "cores": psutil.cpu_count(), "minutes": args.minutes, "clients": args.clients,
              "rate_per_client": args.rate, "model": model.get("name"), "runtime": model.get("runtime"),
              "precision": model.get("precision"), "server_exit": rc,
              "rows": [{k: v for k, v in r.items() if k != "_lat"} for r in rows],
              "targets": [{"target": t, "measured": m, "held": h} for t, m, h in verdicts]}
    (args.out / "soak.json").write_text(json.dumps(record, indent=1))
    _plot(rows, args.out / "soak.png")
    every = max(1, len(rows) // 12)
    lines = [f"# Soak: {args.minutes} minutes of steady load on one instance",
             "",
             f"CPU: **{cpu}**, {psutil.cpu_count()} cores. Model {model.get('name')} on {model.get('runtime')} / "
             f"{model.get('precision')}, {args.threads} threads; {args.clients} SDK clients (half REST, half gRPC), "
             f"{args.rate} requests/s each on a fixed schedule, missing views cycling none / CAM_BACK / three "
             f"cameras (the real nuScenes sample); events on (Zenoh to a real `m2occ monitor`). Server exit code on "
             f"SIGTERM at the end: {rc}.",
             "",
             "    .venv/bin/python -m tests.bench.bench_soak --minutes " + str(args.minutes),
             "",
             "| target | measured | held |", "|---|---|---|",
             *[f"| {t} | {m} | {'yes' if h else '**no**'} |" for t, m, h in verdicts],
             "",
             f"Every {every}. minute (all in soak.json):",
             "",
             "| minute | answered | errors | p50 ms | p99 ms | RSS MiB | fds | threads |",
             "|---|---|---|---|---|---|---|---|",
             *[f"| {r['minute'] + 1} | {r['answered']} | {r['errors']} | {r['p50_ms']:.0f} | {r['p99_ms']:.0f} | "
               f"{r['rss_mib']:.0f} | {r['fds']} | {r['threads']} |" for r in rows
               if r["minute"] % every == 0 or r is rows[-1]],
             "",
             "![latency, memory, fds and threads per minute](soak.png)", ""]
    (args.out / "README.md").write_text("\n".join(lines))
    print("\n".join(f"{t}: {m} ({'held' if h else 'NOT held'})" for t, m, h in verdicts))
    print(f"wrote {args.out}/soak.json, README.md, soak.png; median of p50: "
          f"{statistics.median(r['p50_ms'] for r in rows):.0f} ms")


if __name__ == "__main__":
    main()
