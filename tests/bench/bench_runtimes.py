"""Benchmark: every runtime x precision of ``model.runtime``, k = 0 and 3 missing views, on a real frame.

Latency: every runtime of a k is built in one process and timed in interleaved rounds (median of
--repeats after a warm-up), so the drift of a shared machine hits all alike; ratios are to fp32 eager of
those same rounds (reported, never asserted). Peak RSS, build time and argmax agreement with fp32 eager:
each row once more in a fresh subprocess, so that its memory is its own. The frame
is the first nuScenes sample of ../shared/data (its six JPEGs and calibration); the k = 3 missing views
are CAM_FRONT_LEFT, CAM_BACK, CAM_BACK_RIGHT. Also reports each row's argmax agreement with fp32 eager.

    .venv/bin/python tests/bench/bench_runtimes.py [--checkpoint C] [--threads 2] [--repeats 7] [--json F]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

CHILD = r"""
import json, resource, sys, time, torch, numpy as np
from model.runtime import make_runtime
from tests.bench.real_frame import bench_inputs
ckpt, runtime, precision, k, repeats, threads, ref = sys.argv[1:8]
k, repeats, threads = int(k), int(repeats), int(threads)
p, images, l2i, mask = bench_inputs(ckpt, k, threads)
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t = time.perf_counter()
rt = make_runtime(p.model, runtime=runtime, precision=precision, threads=threads)
build_s = time.perf_counter() - t
out = rt.run(images, l2i, mask, False)
times = []
for _ in range(repeats):
    t = time.perf_counter(); out = rt.run(images, l2i, mask, False); times.append(time.perf_counter() - t)
times.sort()
labels = out.labels.numpy()
agree = float((np.load(ref) == labels).mean()) if ref else 1.0
print(json.dumps({"runtime": rt.name, "precision": rt.precision, "median_ms": times[len(times) // 2] * 1e3,
                  "min_ms": times[0] * 1e3, "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "build_s": build_s, "agreement": agree}))
if not ref:
    np.save(sys.argv[8], labels)
"""


INTERLEAVED = r"""
import json, sys, time
from model.runtime import make_runtime
from tests.bench.real_frame import bench_inputs
ckpt, rows, k, repeats, threads = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
p, images, l2i, mask = bench_inputs(ckpt, k, threads)
rts = [make_runtime(p.model, runtime=r, precision=q, threads=threads) for r, q in rows]
for rt in rts:
    rt.run(images, l2i, mask, False); rt.run(images, l2i, mask, False)
times = [[] for _ in rts]
for _ in range(repeats):
    for i, rt in enumerate(rts):
        t = time.perf_counter(); rt.run(images, l2i, mask, False); times[i].append(time.perf_counter() - t)
print(json.dumps([sorted(ts)[len(ts) // 2] * 1e3 for ts in times]))
"""


def interleaved(ckpt: str, rows: list[tuple[str, str]], k: int, repeats: int, threads: int) -> list[float]:
    out = subprocess.run([sys.executable, "-c", INTERLEAVED, ckpt, json.dumps(rows), str(k), str(repeats),
                          str(threads)], capture_output=True, text=True, cwd=ROOT, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run(ckpt: str, runtime: str, precision: str, k: int, repeats: int, threads: int, ref: str, save: str) -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, ckpt, runtime, precision, str(k), str(repeats), str(threads),
                          ref, save], capture_output=True, text=True, cwd=ROOT)
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else f"exit {out.returncode}"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default="", help="default: the shipped default model")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--runtimes", default="eager,compile,openvino,onnxruntime")
    ap.add_argument("--precisions", default="fp32,bf16")
    ap.add_argument("--json", help="also write the rows here")
    args = ap.parse_args()
    import tempfile

    rows = []
    cases = [("eager", "fp32")] + [(r, q) for r in args.runtimes.split(",") for q in args.precisions.split(",")
                                   if (r, q) != ("eager", "fp32") and not (q == "bf16" and r in ("openvino",
                                                                                                 "onnxruntime"))]
    with tempfile.TemporaryDirectory() as tmp:
        for k in (0, 3):
            ref = str(Path(tmp) / f"ref{k}.npy")
            base = run(args.checkpoint, "eager", "fp32", k, 1, args.threads, "", ref)
            base.update(k=k)
            k_rows = [base]
            for runtime, precision in cases[1:]:
                r = run(args.checkpoint, runtime, precision, k, 1, args.threads, ref, "")
                r.setdefault("runtime", runtime)
                r.setdefault("precision", precision)
                r.update(k=k)
                k_rows.append(r)
            ok = [(r["runtime"], r["precision"]) for r in k_rows if "error" not in r]
            for (runtime, precision), ms in zip(ok, interleaved(args.checkpoint, ok, k, args.repeats, args.threads),
                                                strict=True):
                row = next(r for r in k_rows if (r["runtime"], r["precision"]) == (runtime, precision))
                row["median_ms"] = ms
                print(f"  {runtime}/{precision} k={k}: {ms:.0f} ms", file=sys.stderr)
            rows += k_rows
    print(f"\n{args.threads} threads, median of {args.repeats} interleaved rounds, real nuScenes frame; ratios to fp32 "
          "eager at the same k\n")
    print("| runtime | precision | k | latency ms | speed-up vs fp32 eager | peak RSS MB | build s | argmax agreement |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        if "error" in r:
            print(f"| {r['runtime']} | {r['precision']} | {r['k']} | error: {r['error']} | | | | |")
            continue
        base = next(b for b in rows if b["k"] == r["k"] and b.get("runtime") == "eager" and b.get("precision") == "fp32")
        print(f"| {r['runtime']} | {r['precision']} | {r['k']} | {r['median_ms']:.0f} | "
              f"{base['median_ms'] / r['median_ms']:.2f}x | {r['peak_rss_mb']:.0f} | {r['build_s']:.1f} | "
              f"{100 * r['agreement']:.2f} % |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
