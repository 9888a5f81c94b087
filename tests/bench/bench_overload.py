"""Benchmark: goodput under overload. 1 client, then 16 clients that ignore Retry-After, then 16 that honour it.

The same real frame (the nuScenes sample, CAM_BACK missing, ~1 MB of JSON) against one server (subprocess on
127.0.0.1, queue 4). Each phase runs for ``--seconds``; reported per phase: goodput (200s per second), the
ratio to the 1-client rate (replies that arrive after the phase's end are not counted: a client still retrying
then is not steady state), the p50/p99 latency of the admitted (200) requests, refusals (429) and server
errors (5xx; the goal is 0). The goals: >= 80 % of the 1-client goodput with 16 clients ignoring
Retry-After, >= 95 % with clients honouring it (the SDK's default retry policy).

    .venv/bin/python -m tests.bench.bench_overload [--checkpoint C] [--seconds 30] [--clients 16] [--threads 2]
                                                   [--io-nice N] [--event-loop L]

The clients run in this process (threads; the HTTP work releases the GIL), so on a 2-core machine they
share the CPU with the server: the numbers include that cost, as a co-located fleet would.
"""

from __future__ import annotations

import argparse
import json
import statistics
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"


def _proc_cpu_s(pid: int) -> float:
    """User + system CPU seconds of process ``pid`` (all its threads), from /proc."""
    import os

    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def phase(url: str, body: bytes, clients: int, seconds: float, honour: bool, server_pid: int | None = None) -> dict:
    import httpx

    from m2occ.client import Client, request_from_folder

    stop = time.monotonic() + seconds
    lock = threading.Lock()
    stats = {"ok": 0, "refused": 0, "server_errors": 0, "other": 0, "latencies": []}
    req = request_from_folder(SAMPLE, drop=["CAM_BACK"], vehicle_id="bench") if honour else None

    def drive(call) -> None:
        """Call ``call() -> HTTP status`` until the phase ends; count what returned inside it."""
        while time.monotonic() < stop:
            t = time.perf_counter()
            code = call()
            dt = time.perf_counter() - t
            if time.monotonic() > stop:
                break  # finished after the phase: not steady state, not counted
            with lock:
                if code == 200:
                    stats["ok"] += 1
                    stats["latencies"].append(dt)
                elif code == 429:
                    stats["refused"] += 1
                elif code >= 500:
                    stats["server_errors"] += 1
                else:
                    stats["other"] += 1

    def aggressive() -> None:  # the raw frame again at once, whatever the answer
        with httpx.Client(timeout=120) as c:
            def post() -> int:
                try:
                    return c.post(url + "/v1/occupancy", content=body,
                                  headers={"content-type": "application/json"}).status_code
                except httpx.HTTPError:
                    return -1

            drive(post)

    def polite() -> None:  # the SDK, retrying with backoff and honouring Retry-After; a give-up is "other"
        from m2occ.client import M2OccClientError, RetryPolicy

        with Client(url, timeout=120, retry=RetryPolicy(attempts=50, initial_backoff_s=0.1, max_backoff_s=2.0)) as c:
            def predict() -> int:
                try:
                    c.predict(req)
                    return 200
                except M2OccClientError:
                    return -1

            drive(predict)

    t0 = time.monotonic()
    cpu0, srv0 = time.process_time(), _proc_cpu_s(server_pid) if server_pid else 0.0
    at_stop: dict[str, float] = {}  # both CPU counters when the phase ends, before the tail of late replies

    def sample() -> None:
        at_stop["client"] = time.process_time()
        at_stop["server"] = _proc_cpu_s(server_pid) if server_pid else float("nan")

    timer = threading.Timer(max(0.0, stop - time.monotonic()), sample)
    timer.start()
    threads = [threading.Thread(target=polite if honour else aggressive) for _ in range(clients)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    timer.join()
    wall = time.monotonic() - t0
    client_cpu = at_stop["client"] - cpu0
    server_cpu = at_stop["server"] - srv0
    lat = sorted(stats.pop("latencies"))
    return {**stats, "wall_s": wall, "goodput": stats["ok"] / seconds, "client_cpu_s": client_cpu,
            "server_cpu_s": server_cpu,
            "p50_ms": statistics.median(lat) * 1e3 if lat else None,
            "p99_ms": lat[int(0.99 * (len(lat) - 1))] * 1e3 if lat else None}


def refusal_cost(body: bytes, n: int = 2000) -> tuple[float, float]:
    """Server CPU per refusal, in process: (µs with admission on the headers, µs if the body were read and parsed).

    The app's whole middleware stack runs (request id, metrics, admission) against a full queue, with the
    body offered in 64 KiB chunks as uvicorn would deliver it; single-threaded, so wall time = CPU time.
    """
    import asyncio
    import json as _json

    from m2occ.service.app import create_app
    from m2occ.service.engine import Engine
    from m2occ.service.settings import Settings

    engine = Engine(Settings(queue_size=1))
    engine.ready = True
    engine.predictor = object()  # admission only looks at readiness; nothing reaches the model
    engine.inflight = 1  # the queue is full
    app = create_app(engine)
    chunks = [body[i:i + 65536] for i in range(0, len(body), 65536)]
    scope = {"type": "http", "method": "POST", "path": "/v1/occupancy", "raw_path": b"/v1/occupancy",
             "query_string": b"", "http_version": "1.1", "scheme": "http", "server": ("127.0.0.1", 80),
             "client": ("127.0.0.1", 1), "root_path": "",
             "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]}

    async def one(read: bool) -> int:
        pending = list(chunks)
        status = {}

        async def receive():
            part = pending.pop(0) if pending else b""
            return {"type": "http.request", "body": part, "more_body": bool(pending)}

        async def send(message):
            if message["type"] == "http.response.start":
                status["code"] = message["status"]

        if read:  # what a server that reads before deciding pays on top
            data = b""
            while pending:
                data += (await receive())["body"]
            _json.loads(data)
        await app(dict(scope), receive, send)
        return status["code"]

    async def run(read: bool) -> float:
        assert await one(read) == 429
        t = time.perf_counter()
        for _ in range(n):
            await one(read)
        return (time.perf_counter() - t) / n * 1e6

    return asyncio.run(run(False)), asyncio.run(run(True))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--seconds", type=float, default=30)
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--io-nice", type=int, default=None, help="the server's --io-nice (default: its own default)")
    ap.add_argument("--event-loop", choices=["uvloop", "asyncio"], default=None,
                    help="the server's --event-loop (default: its own default)")
    args = ap.parse_args()

    from m2occ.client import request_from_folder
    from m2occ.client.request import to_json
    from m2occ.model.predictor import default_checkpoint
    from tests.integration.server_helpers import Server

    ckpt = Path(args.checkpoint) if args.checkpoint else default_checkpoint()
    body = json.dumps(to_json(request_from_folder(SAMPLE, drop=["CAM_BACK"], vehicle_id="bench"))).encode()
    on_headers, read_first = refusal_cost(body, 200 if args.seconds < 5 else 2000)
    print(f"\nserver CPU per refusal of a {len(body)}-byte request (in process): {on_headers:.0f} µs deciding on the "
          f"headers, vs {read_first:.0f} µs reading and parsing the body first ({read_first / on_headers:.0f}x)")
    rows = []
    extra = (("--io-nice", str(args.io_nice)) if args.io_nice is not None else ()) + \
        (("--event-loop", args.event_loop) if args.event_loop else ())
    with Server(ckpt, "--threads", str(args.threads), "--queue-size", "4", *extra) as server:
        phase(server.url, body, 1, 3, honour=False)  # warm-up
        for name, clients, honour in (("1 client", 1, False), (f"{args.clients} clients ignoring Retry-After",
                                                                args.clients, False),
                                      (f"{args.clients} clients honouring Retry-After (SDK)", args.clients, True)):
            rows.append((name, phase(server.url, body, clients, args.seconds, honour, server.proc.pid)))
    base = rows[0][1]["goodput"]
    print(f"\ncheckpoint {ckpt.name}, {args.threads} torch threads, queue 4, body {len(body)} bytes, "
          f"{args.seconds:.0f} s per phase\n")
    print("| phase | goodput (200/s) | / 1 client | p50 ms | p99 ms | 429 | 5xx | other | server CPU s | client CPU s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, r in rows:
        p50 = f"{r['p50_ms']:.0f}" if r["p50_ms"] is not None else "—"
        p99 = f"{r['p99_ms']:.0f}" if r["p99_ms"] is not None else "—"
        print(f"| {name} | {r['goodput']:.2f} | {r['goodput'] / base:.2f} | {p50} | {p99} | {r['refused']} | "
              f"{r['server_errors']} | {r['other']} | {r['server_cpu_s']:.1f} | {r['client_cpu_s']:.1f} |")
    one = rows[0][1]
    per_frame = one["server_cpu_s"] / max(one["ok"], 1)
    for name, r in rows[1:]:
        if r["refused"]:
            extra = (r["server_cpu_s"] - per_frame * r["ok"]) / r["refused"]
            print(f"\n{name}: server CPU beyond the frames it served = {1e3 * extra:.2f} ms per refusal "
                  f"(socket reads of the unread bodies included; an estimate that takes a frame to cost what it "
                  f"cost in the 1-client phase, so it is noisy, and can come out below 0, when that cost varies)")


if __name__ == "__main__":
    main()
