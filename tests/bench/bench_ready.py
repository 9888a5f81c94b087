"""Benchmark: time to ready of ``m2occ serve`` with its defaults (``auto``), cold and warm cache, vs fp32 eager.

Each row starts a real server on 127.0.0.1 (the shipped model unless --checkpoint), times from the process
start to ``/readyz`` answering 200, reads what it serves from ``/v1/model`` and stops it. Rows, in order:
fp32 eager (``--runtime eager --precision fp32``); auto with an empty cache folder (cold: every candidate is
built and timed, graphs exported); auto again with that folder (warm: the cached choice, the cached graph,
OpenVINO's compiled-model cache). Target: warm <= 10 s; cold is reported.

    .venv/bin/python -m tests.bench.bench_ready [--checkpoint C] [--threads 2]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    import httpx

    from m2occ.model.inference.capabilities import cpu_model
    from tests.integration.server_helpers import Server

    ckpt = Path(args.checkpoint) if args.checkpoint else None
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        for name, env in (("eager fp32", {"M2OCC_RUNTIME": "eager", "M2OCC_PRECISION": "fp32"}),
                          ("auto, cold cache", {"M2OCC_RUNTIME": "auto", "M2OCC_PRECISION": "auto"}),
                          ("auto, warm cache", {"M2OCC_RUNTIME": "auto", "M2OCC_PRECISION": "auto"})):
            t = time.perf_counter()
            with Server(ckpt, "--threads", str(args.threads), env={**env, "M2OCC_CACHE_DIR": cache}) as s:
                ready_s = time.perf_counter() - t
                m = httpx.get(s.url + "/v1/model").json()
            choice = m.get("runtime_choice") or {}
            rows.append((name, ready_s, f"{m['runtime']}/{m['precision']}", choice.get("how", ""),
                         choice.get("seconds", 0.0)))
            print(f"  {name}: ready in {ready_s:.1f} s", file=sys.stderr)
    print(f"\n{cpu_model()}, {args.threads} threads\n")
    print("| start | time to ready s | serves | how chosen | choosing s |")
    print("|---|---|---|---|---|")
    for name, ready_s, serves, how, sel_s in rows:
        print(f"| {name} | {ready_s:.1f} | {serves} | {how} | {sel_s:.1f} |")


if __name__ == "__main__":
    main()
