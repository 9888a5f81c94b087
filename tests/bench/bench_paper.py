"""Benchmark: the ``paper`` config (SurroundOcc's network at 1600x900) served on this CPU.

Starts a real ``m2occ serve --checkpoint C`` on 127.0.0.1 with its defaults (``--runtime auto``), times the start to
``/readyz`` 200, then sends the real nuScenes frame (../shared/data, 1600x900) with k = 0, 1 and 3 views missing
(CAM_FRONT_LEFT, CAM_BACK, CAM_BACK_RIGHT in that order) and reports the server's own inference time per k (after
one untimed frame), the runtime it serves, auto's timing table from ``/v1/model`` (each candidate's full frame against
eager's, in one process), and the server process's peak resident memory (VmHWM).

``--checkpoint`` is a converted SurroundOcc checkpoint (``m2occ convert surroundocc surroundocc.pth --out C``). Without
one, a paper-config checkpoint of random weights is written first, marked as a conversion marks it (MMR untrained):
the latency of this network does not depend on its weights.

    .venv/bin/python -m tests.bench.bench_paper [--checkpoint C] [--threads 2] [--repeat 1] [--runtime openvino]
        [--cache DIR] [--restarts N]

``--restarts N`` then starts the server N more times on the same cache and times each to ready (a warm restart:
auto's choice, the exported graphs and OpenVINO's compiled models all cached), with its first full frame.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
MISSING = ("CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_RIGHT")


def random_paper_checkpoint(folder: Path) -> Path:
    from m2occ.model.inference import checkpoint
    from m2occ.model.network.config import get_config
    from m2occ.model.network.m2occ import M2Occ

    path = folder / "paper-random.safetensors"
    checkpoint.save(M2Occ(get_config("paper")).eval(), path, "mmr_fmm", {"untrained": ["mmr"]})
    return path


def peak_rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def phases(stderr_lines: list[str], t0: float) -> str:
    """Where a start's time to ready went, from the server's JSON log: to its ports (imports, settings), to the
    runtime chosen (checkpoint loaded, graphs read and compiled or loaded from the cache), then the warm-up frame."""
    import json
    from datetime import datetime

    at: dict[str, float] = {}
    for line in stderr_lines:
        try:
            rec = json.loads(line)
        except ValueError:
            continue
        if rec.get("msg") in ("listening", "runtime chosen", "model ready"):
            at.setdefault(rec["msg"], datetime.fromisoformat(rec["ts"].replace("Z", "+00:00")).timestamp() - t0)
    if len(at) < 3:
        return "phases: not in the log"
    return (f"ports {at['listening']:.1f} s, runtime {at['runtime chosen'] - at['listening']:.1f} s, "
            f"warm-up {at['model ready'] - at['runtime chosen']:.1f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=1, help="timed frames per k (default 1: a frame takes minutes)")
    ap.add_argument("--runtime", default="auto", help="M2OCC_RUNTIME of the server (default auto; e.g. openvino: the "
                    "staged graphs, DCN as ONNX DeformConv)")
    ap.add_argument("--precision", default="auto")
    ap.add_argument("--cache", default=None, help="M2OCC_CACHE_DIR of the server (default: a new one, a cold start); "
                    "e.g. the cache m2occ convert filled (auto's choice, graphs, compiled models)")
    ap.add_argument("--restarts", type=int, default=1,
                    help="start the server again this many times on the same cache, and time each to ready (warm)")
    args = ap.parse_args()
    import httpx

    from m2occ.client import Client, request_from_folder
    from m2occ.model.inference.autoselect import timing_markdown
    from m2occ.model.inference.capabilities import cpu_model
    from tests.bench.real_frame import SAMPLE
    from tests.integration.server_helpers import Server

    with tempfile.TemporaryDirectory() as tmp:
        ckpt = Path(args.checkpoint) if args.checkpoint else random_paper_checkpoint(Path(tmp))
        env = {"M2OCC_RUNTIME": args.runtime, "M2OCC_PRECISION": args.precision,
               "M2OCC_CACHE_DIR": args.cache or str(Path(tmp) / "cache")}
        t, wall = time.perf_counter(), time.time()
        with Server(ckpt, "--threads", str(args.threads), env=env, wait_ready=False) as s:
            s.wait_ready(timeout=1800)
            ready_s = time.perf_counter() - t
            print(f"  first start {phases(s.stderr_lines, wall)}", file=sys.stderr)
            m = httpx.get(s.url + "/v1/model").json()
            print(f"  ready in {ready_s:.1f} s, serving {m['runtime']}/{m['precision']}", file=sys.stderr)
            choice = m.get("runtime_choice") or {}
            rows = []
            with Client(s.url, timeout=1800) as c:
                c.predict(request_from_folder(SAMPLE))  # untimed
                for k in (0, 1, 3):
                    ms = []
                    for _ in range(args.repeat):
                        res = c.predict(request_from_folder(SAMPLE, drop=list(MISSING[:k])))
                        ms.append(res.timing_ms["inference"])
                    rows.append((k, sorted(ms)[len(ms) // 2]))
                    print(f"  k={k}: {rows[-1][1] / 1e3:.1f} s", file=sys.stderr)
            peak = peak_rss_mib(s.proc.pid)
        warm = []
        for _ in range(args.restarts):  # the same cache: what a restarted instance finds
            t, wall = time.perf_counter(), time.time()
            with Server(ckpt, "--threads", str(args.threads), env=env, wait_ready=False) as s:
                s.wait_ready(timeout=1800)
                warm.append(time.perf_counter() - t)
                print(f"  restart {phases(s.stderr_lines, wall)}", file=sys.stderr)
                with Client(s.url, timeout=1800) as c:
                    first = c.predict(request_from_folder(SAMPLE)).timing_ms["inference"] / 1e3
                how = httpx.get(s.url + "/v1/model").json().get("runtime_choice", {}).get("how")
            print(f"  restart: ready in {warm[-1]:.1f} s ({how}), its first full frame {first:.1f} s", file=sys.stderr)
    print(f"\n{cpu_model()}, {args.threads} threads; paper config, serves {m['runtime']}/{m['precision']}; "
          f"time to ready {ready_s:.1f} s; peak resident memory {peak / 1024:.2f} GiB\n")
    if choice.get("table"):
        how = "measured in this server" if choice["how"] == "measured" else f"{choice['how']}: an earlier process's"
        print(f"auto's timing at this start ({how}; every candidate in one process):\n")
        print(timing_markdown(choice["table"], (m["runtime"], m["precision"])))
    if warm:
        print(f"restarts on the same cache: ready in {', '.join(f'{w:.1f}' for w in warm)} s\n")
    print("| missing views k | server inference s | latency(k) / latency(0) |")
    print("|---|---|---|")
    for k, ms in rows:
        print(f"| {k} | {ms / 1e3:.1f} | {ms / rows[0][1]:.2f} |")


if __name__ == "__main__":
    main()
