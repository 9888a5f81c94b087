"""Benchmark: start to ready, and SIGTERM to exit, of ``m2occ serve`` per runtime, idle and with both cores busy.

Each row starts a real server on 127.0.0.1 (the shipped model unless --checkpoint) with the runtime named, times the
start to ``/readyz`` 200, serves the real nuScenes frame once, sends SIGTERM and times it to the ``stopped`` log line
(the drain) and to the process's end, and reads its exit status. "busy" runs the same with two CPU-bound processes
beside it (niced 10, as a compiler or an ``m2occ eval`` on the node would be). Targets: SIGTERM to exit <= 1 s after
the drain idle, <= 3 s busy, exit 0 (before the process ended itself: 13 s idle, 65-102 s busy, on a Zen 3).

    .venv/bin/python -m tests.bench.bench_exit [--checkpoint C] [--threads 2] [--runtimes eager,openvino,auto]
"""

from __future__ import annotations

import argparse
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SPIN = "import os; os.nice(10)\nwhile True: pass"
# The two ways a process can end after its command returned: the console script's (m2occ.cli.run: os._exit once
# flushed), and the interpreter's own finalisation (how every command ended before).
ENDINGS = ("run", "finalise")  # the values of --endings


def one(ckpt: Path | None, runtime: str, threads: int, cache: str, ending: str) -> tuple[float, float, float, int]:
    """(start to ready s, SIGTERM to stopped line s, stopped line to exit s, exit status)."""
    import httpx

    from m2occ.client import Client, request_from_folder
    from tests.bench.real_frame import SAMPLE
    from tests.integration.server_helpers import FINALISE_LAUNCHER, Server

    precision = "auto" if runtime == "auto" else "fp32"
    env = {"M2OCC_RUNTIME": runtime, "M2OCC_PRECISION": precision, "M2OCC_CACHE_DIR": cache}
    t = time.perf_counter()
    with Server(ckpt, "--threads", str(threads), env=env, wait_ready=False,
                launcher=FINALISE_LAUNCHER if ending == "finalise" else None) as s:
        s.wait_ready(timeout=600)
        ready = time.perf_counter() - t
        httpx.get(s.url + "/v1/model")
        with Client(s.url, timeout=600) as c:
            c.predict(request_from_folder(SAMPLE, drop=["CAM_BACK"]))
        t0 = time.perf_counter()
        s.proc.send_signal(signal.SIGTERM)
        stopped = None
        while s.proc.poll() is None:
            if stopped is None and any('"stopped"' in line for line in s.stderr_lines):
                stopped = time.perf_counter()
            time.sleep(0.01)
        end = time.perf_counter()
        stopped = stopped or end
        return ready, stopped - t0, end - stopped, s.proc.returncode


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runtimes", default="eager,openvino,onnxruntime,auto")
    ap.add_argument("--endings", default=",".join(ENDINGS), help="run (os._exit once flushed, the console script's) "
                    "and/or finalise (the interpreter's own end, as before)")
    args = ap.parse_args()
    from m2occ.model.inference.capabilities import cpu_model

    ckpt = Path(args.checkpoint) if args.checkpoint else None
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        for load in ("idle", "busy"):
            spinners = [subprocess.Popen([sys.executable, "-c", SPIN]) for _ in range(2)] if load == "busy" else []
            try:
                for runtime in args.runtimes.split(","):
                    for ending in args.endings.split(","):
                        r = one(ckpt, runtime, args.threads, cache, ending)
                        rows.append((runtime, ending, load, *r))
                        print(f"  {runtime} {ending} {load}: ready {r[0]:.1f} s, drain {r[1]:.2f} s, exit "
                              f"{r[2]:.2f} s after it, status {r[3]}", file=sys.stderr)
            finally:
                for p in spinners:
                    p.kill()
                    p.wait()
    print(f"\n{cpu_model()}, {args.threads} threads\n")
    print("| runtime | ending | machine | start to ready s | SIGTERM to stopped s | stopped to exit s | exit status |")
    print("|---|---|---|---|---|---|---|")
    for runtime, ending, load, ready, drain, tail, code in rows:
        print(f"| {runtime} | {ending} | {load} | {ready:.1f} | {drain:.2f} | {tail:.2f} | {code} |")


if __name__ == "__main__":
    main()
