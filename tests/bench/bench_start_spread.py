"""Benchmark: the default runtime's latency from one start to the next (``--starts`` fresh servers, default 10).

Every start is a real ``m2occ serve`` with its defaults (``auto`` runtime and precision, the compute budget of
the process: its affinity and cgroup quota; Zenoh off, which publishes off the inference thread) on the shipped
model, on 127.0.0.1; beside them a fp32 eager server. The starts share one cache folder, as a user's restarts
share theirs: the first start measures and caches ``auto``'s choice, later ones read it (``--cold``: a fresh
folder per start, so every start measures). Each start is made after the previous one's final graphs serve
(``/v1/model`` ``specialised``), so no start's background compile runs beside another's.

Two ways to measure (the request: the real nuScenes frame with the first k of ``BENCH_MISSING`` missing, for
each k of ``--ks``; the time: the server-reported inference ms; per server and k the median over ``--rounds``):
* default, all together: the N started servers and the eager one stay up (idle between turns), and each round
  visits every one of them in turn, a turn being one untimed full frame (the previous server's threads may
  still be spinning) then one timed frame per k. The host's drift (on a shared host a core's clock follows its
  neighbours' load) then hits every start alike, and the spread over starts is the processes' own.
* ``--one-at-a-time``: each start with its own eager server, measured and stopped before the next start; the
  spread then holds the host's drift too, and eager's spread is the machine's own.
Reported per start: the runtime served, how it was chosen, time to ready and to the final graphs, the median
per k and the speed-up over eager; then over the starts the spread (max / min) of every column.

``--compile-overlap``: what a request pays while the background compile runs (the first seconds after ready),
in one process: the shipped model's int8 OpenVINO runtime with an empty compiled-model cache, full frames back
to back before the compile and while it runs, the compile's thread at each priority (normal, niceness 19,
``SCHED_IDLE``, which ``m2occ.model.inference.runtime.spare_time_priority`` gives it), each in a fresh process;
20 frames before it and 20 after it (the static graphs then) frame the frames during it.

Reported, never asserted; the CPU is printed.

    .venv/bin/python -m tests.bench.bench_start_spread [--starts 10] [--rounds 15] [--ks 0 1] [--cold]
        [--one-at-a-time] [--json F]
    .venv/bin/python -m tests.bench.bench_start_spread --compile-overlap
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

AUTO = {"M2OCC_RUNTIME": "auto", "M2OCC_PRECISION": "auto"}
EAGER = {"M2OCC_RUNTIME": "eager", "M2OCC_PRECISION": "fp32"}


def start(stack: contextlib.ExitStack, env: dict, cache: Path, threads: int) -> tuple[object, dict]:
    """A server (stopped when ``stack`` closes) once its final graphs serve, and what it says about itself."""
    import httpx

    from tests.integration.server_helpers import Server, wait_for

    t0 = time.perf_counter()
    server = stack.enter_context(Server(None, "--threads", str(threads), env={**env, "M2OCC_CACHE_DIR": str(cache)}))
    ready_s = time.perf_counter() - t0
    wait_for(lambda: httpx.get(server.url + "/v1/model").json()["specialised"], 300, 0.2)
    info = httpx.get(server.url + "/v1/model").json()
    choice = info.get("runtime_choice") or {}
    return server, {"serves": f"{info['runtime']}/{info['precision']}", "how": choice.get("how", ""),
                    "ready_s": round(ready_s, 1), "final_graphs_s": round(time.perf_counter() - t0, 1)}


def measure(servers: list, ks: list[int], rounds: int) -> list[dict[int, float]]:
    """Per server, per k the median inference ms over ``rounds`` rounds in which the servers take turns."""
    from m2occ.client import Client, request_from_folder
    from tests.bench.real_frame import BENCH_MISSING, SAMPLE

    frames = {k: request_from_folder(SAMPLE, drop=list(BENCH_MISSING[:k]), vehicle_id="bench") for k in ks}
    full = request_from_folder(SAMPLE, vehicle_id="bench")
    clients = [Client(s.url, retry=None) for s in servers]
    ms: list[dict[int, list[float]]] = [{k: [] for k in ks} for _ in servers]
    for _ in range(rounds):
        for client, per_k in zip(clients, ms, strict=True):
            client.predict(full)
            for k in ks:
                per_k[k].append(client.predict(frames[k]).timing_ms["inference"])
    for client in clients:
        client.close()
    return [{k: statistics.median(v) for k, v in per_k.items()} for per_k in ms]


def row(info: dict, default: dict[int, float], eager: dict[int, float]) -> dict:
    return {**info, "default_ms": {k: round(v, 1) for k, v in default.items()},
            "eager_ms": {k: round(v, 1) for k, v in eager.items()},
            "speedup": {k: round(eager[k] / default[k], 2) for k in default}}


def together(args: argparse.Namespace, tmp: Path) -> list[dict]:
    with contextlib.ExitStack() as stack:
        eager, _ = start(stack, EAGER, tmp / "eager", args.threads)
        servers, infos = [], []
        for i in range(args.starts):
            server, info = start(stack, AUTO, tmp / (str(i) if args.cold else "shared"), args.threads)
            servers.append(server)
            infos.append(info)
            print(f"  start {i + 1}/{args.starts}: {info}", file=sys.stderr)
        medians = measure([eager, *servers], args.ks, args.rounds)
    return [row(info, m, medians[0]) for info, m in zip(infos, medians[1:], strict=True)]


def one_at_a_time(args: argparse.Namespace, tmp: Path) -> list[dict]:
    rows = []
    for i in range(args.starts):
        with contextlib.ExitStack() as stack:
            server, info = start(stack, AUTO, tmp / (str(i) if args.cold else "shared"), args.threads)
            eager, _ = start(stack, EAGER, tmp / "eager", args.threads)
            default_ms, eager_ms = measure([server, eager], args.ks, args.rounds)
        rows.append(row(info, default_ms, eager_ms))
        print(f"  start {i + 1}/{args.starts}: {rows[-1]}", file=sys.stderr)
    return rows


def overlap_child(priority: str, cache: Path) -> dict:
    """In this process: frames before and during ``specialise`` run in a thread at ``priority``."""
    import threading

    from m2occ.model.inference.checkpoint import int8_for
    from m2occ.model.inference.runtime import build_runtime, spare_time_priority
    from tests.bench.real_frame import bench_inputs

    p, images, l2i, mask = bench_inputs("", 0, 2)
    rt = build_runtime(p.model, "cpu", "openvino", "int8", 2, int8_for(p.loaded.path, p.sha256), None, cache)

    def frame_ms() -> float:
        t = time.perf_counter()
        rt.run(images, l2i, mask, False)
        return (time.perf_counter() - t) * 1e3

    for _ in range(3):
        frame_ms()
    before = [frame_ms() for _ in range(20)]

    def compile_all() -> None:
        if priority == "SCHED_IDLE":
            spare_time_priority()
        elif priority == "nice 19":
            os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 19)
        rt.stages.specialise()

    t0 = time.perf_counter()
    thread = threading.Thread(target=compile_all)
    thread.start()
    during = []
    while thread.is_alive():
        during.append(frame_ms())
    compile_s = time.perf_counter() - t0
    after = [frame_ms() for _ in range(20)]  # the static graphs now: the same or faster
    return {"priority": priority, "before_ms": statistics.median(before), "during_ms": statistics.median(during),
            "during_max_ms": max(during), "frames_during": len(during), "after_ms": statistics.median(after),
            "compile_s": compile_s}


def compile_overlap() -> None:
    from m2occ.model.inference.capabilities import cpu_model

    rows = []
    for priority in ("normal", "nice 19", "SCHED_IDLE"):
        with tempfile.TemporaryDirectory(prefix="m2occ-ovcache-") as cache:
            out = subprocess.run([sys.executable, "-m", "tests.bench.bench_start_spread", "--overlap-child", priority,
                                  cache], capture_output=True, text=True, check=True)
        rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
        print(f"  {rows[-1]}", file=sys.stderr)
    print(f"\n{cpu_model()}; int8 OpenVINO, full frames back to back, an empty compiled-model cache\n")
    print("| compile thread's priority | frame ms before | during (median) | max during | frames during | after | "
          "during / before | compile s |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['priority']} | {r['before_ms']:.0f} | {r['during_ms']:.0f} | {r['during_max_ms']:.0f} | "
              f"{r['frames_during']} | {r['after_ms']:.0f} | {r['during_ms'] / r['before_ms']:.2f} | "
              f"{r['compile_s']:.1f} |")


def spread(xs: list[float]) -> float:
    return max(xs) / min(xs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--starts", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=15, help="timed rounds (default 15)")
    ap.add_argument("--ks", type=int, nargs="+", default=[0, 1], help="numbers of missing views (default 0 1)")
    ap.add_argument("--threads", type=int, default=0, help="--threads of every server (default 0: the budget)")
    ap.add_argument("--cold", action="store_true", help="a fresh cache folder per start (auto measures each time)")
    ap.add_argument("--one-at-a-time", action="store_true",
                    help="each start measured alone beside its own eager server (the host's drift included)")
    ap.add_argument("--json", type=Path, default=None, help="also write the rows here")
    ap.add_argument("--compile-overlap", action="store_true",
                    help="instead: frames during the background compile at each priority of its thread")
    ap.add_argument("--overlap-child", nargs=2, metavar=("PRIORITY", "CACHE"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.overlap_child:
        print(json.dumps(overlap_child(args.overlap_child[0], Path(args.overlap_child[1]))))
        return
    if args.compile_overlap:
        compile_overlap()
        return

    from m2occ.model.inference.capabilities import cpu_budget, cpu_model

    with tempfile.TemporaryDirectory(prefix="m2occ-spread-") as tmp:
        rows = (one_at_a_time if args.one_at_a_time else together)(args, Path(tmp))
    ks = args.ks
    how = "one at a time, each beside its own eager server" if args.one_at_a_time else "all up together, in turns"
    print(f"\n{cpu_model()}, compute budget {cpu_budget()} cores, --threads {args.threads}; {args.starts} starts "
          f"measured {how}; {args.rounds} rounds; {'a fresh' if args.cold else 'one shared'} cache folder\n")
    head = " | ".join([*(f"default k={k} ms" for k in ks), *(f"eager k={k} ms" for k in ks),
                       *(f"x eager k={k}" for k in ks)])
    print(f"| start | serves | how | ready s | final graphs s | {head} |")
    print("|---" * (5 + 3 * len(ks)) + "|")
    for i, r in enumerate(rows, 1):
        cells = [*(f"{r['default_ms'][k]:.0f}" for k in ks), *(f"{r['eager_ms'][k]:.0f}" for k in ks),
                 *(f"{r['speedup'][k]:.2f}x" for k in ks)]
        print(f"| {i} | {r['serves']} | {r['how']} | {r['ready_s']} | {r['final_graphs_s']} | {' | '.join(cells)} |")
    cells = [*(f"{spread([r['default_ms'][k] for r in rows]):.3f}" for k in ks),
             *(f"{spread([r['eager_ms'][k] for r in rows]):.3f}" for k in ks),
             *(f"min {min(r['speedup'][k] for r in rows):.2f}x" for k in ks)]
    print(f"| spread (max / min) | | | | | {' | '.join(cells)} |")
    if args.json:
        args.json.write_text(json.dumps({"cpu": cpu_model(), "budget": cpu_budget(),
                                         "args": {**vars(args), "json": str(args.json)}, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
