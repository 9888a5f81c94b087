"""Benchmark: every runtime x precision of ``m2occ.model.inference.runtime``, k = 0 and 3 missing views, on a real frame.

Latency: every runtime of a k is built in one process and timed in interleaved rounds (median of
--repeats after a warm-up), so the drift of a shared machine hits all alike; ratios are to fp32 eager of
those same rounds (reported, never asserted). Peak RSS, build time and argmax agreement with fp32 eager:
each row once more in a fresh subprocess, so that its memory is its own. The frame
is the first nuScenes sample of ../shared/data (its six JPEGs and calibration); the k = 3 missing views
are CAM_FRONT_LEFT, CAM_BACK, CAM_BACK_RIGHT. Also reports each row's argmax agreement with fp32 eager.

    .venv/bin/python -m tests.bench.bench_runtimes [--checkpoint C] [--threads 2] [--repeats 7] [--json F]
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
from tests.bench.real_frame import bench_inputs, runtime_for
ckpt, runtime, precision, k, repeats, threads, ref = sys.argv[1:8]
k, repeats, threads = int(k), int(repeats), int(threads)
p, images, l2i, mask = bench_inputs(ckpt, k, threads)
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t = time.perf_counter()
rt = runtime_for(p, runtime, precision, threads)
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
from tests.bench.real_frame import bench_inputs, runtime_for
ckpt, rows, k, repeats, threads = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
p, images, l2i, mask = bench_inputs(ckpt, k, threads)
rts = [runtime_for(p, r, q, threads) for r, q in rows]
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
    ap.add_argument("--cases", default="",
                    help="runtime/precision list (default: every pair this machine runs for the checkpoint, compile "
                    "only with --compile, plus auto/auto: what the service's default serves)")
    ap.add_argument("--compile", action="store_true", help="include compile (inductor: minutes to build cold)")
    ap.add_argument("--json", help="also write the rows here")
    args = ap.parse_args()
    import tempfile

    from m2occ.model.inference import checkpoint
    from m2occ.model.inference.capabilities import cpu_model, runnable_here
    from m2occ.model.inference.checkpoint import int8_for
    from m2occ.model.predictor import default_checkpoint

    ck = args.checkpoint or default_checkpoint()
    here = runnable_here("cpu", int8_for(ck, checkpoint.verify(ck)[1]))
    if args.cases:
        cases = [tuple(c.split("/")) for c in args.cases.split(",")]
    else:
        cases = [c for c in here if args.compile or c[0] != "compile"] + [("auto", "auto")]
    cases = [("eager", "fp32")] + [c for c in cases if c != ("eager", "fp32")]
    print(f"CPU: {cpu_model()}; runnable here: {', '.join(f'{r}/{q}' for r, q in here)}", file=sys.stderr)
    rows = []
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
            for r, (asked_rt, asked_prec) in zip(k_rows, cases, strict=True):
                r["asked"] = f"{asked_rt}/{asked_prec}"
            good = [r for r in k_rows if "error" not in r]
            asked = [tuple(r["asked"].split("/")) for r in good]
            for row, ms in zip(good, interleaved(args.checkpoint, asked, k, args.repeats, args.threads), strict=True):
                row["median_ms"] = ms
                print(f"  {row['asked']} ({row['runtime']}/{row['precision']}) k={k}: {ms:.0f} ms", file=sys.stderr)
            rows += k_rows
    print(f"\n{args.threads} threads, median of {args.repeats} interleaved rounds, real nuScenes frame; ratios to fp32 "
          "eager at the same k\n")
    print("| asked | runtime | precision | k | latency ms | speed-up vs fp32 eager | peak RSS MB | build s | "
          "argmax agreement |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if "error" in r:
            print(f"| {r['asked']} | {r['runtime']} | {r['precision']} | {r['k']} | error: {r['error']} | | | | |")
            continue
        base = next(b for b in rows if b["k"] == r["k"] and b.get("runtime") == "eager" and b.get("precision") == "fp32")
        print(f"| {r['asked']} | {r['runtime']} | {r['precision']} | {r['k']} | {r['median_ms']:.0f} | "
              f"{base['median_ms'] / r['median_ms']:.2f}x | {r['peak_rss_mb']:.0f} | {r['build_s']:.1f} | "
              f"{100 * r['agreement']:.2f} % |")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
