"""Benchmark: latency and peak memory for k = 0..5 missing views, SurroundOcc baseline vs M²-Occ.

Every (variant, k) runs in a fresh subprocess so that peak RSS is its own. Reported, not asserted:
ratios are to the full-view baseline of the same run. Missing views are the first k cameras of a fixed
random permutation (seed 0), the same for both variants.

    .venv/bin/python tests/bench/bench_missing_views.py --config small [--repeats 5] [--threads 2]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

CHILD = r"""
import json, resource, sys, time, torch
from model.network.config import get_config, variant_config
from model.network.m2occ import M2Occ
from model.network.rig import Rig
cfg_name, variant, device = sys.argv[1], sys.argv[2], sys.argv[6]
k, repeats, threads = int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
torch.set_num_threads(threads)
torch.manual_seed(0)
cfg = variant_config(get_config(cfg_name), variant)
model = M2Occ(cfg).eval().to(device)
n = len(cfg.camera_names)
images = torch.randn(1, n, 3, *cfg.image_size, device=device)
l2i = Rig.nuscenes().lidar2img(cfg.image_size).unsqueeze(0).to(device)
order = torch.randperm(n, generator=torch.Generator().manual_seed(0))
mask = torch.ones(1, n, dtype=torch.bool, device=device)
mask[0, order[:k]] = False
def sync():
    if device == "cuda":
        torch.cuda.synchronize()
with torch.inference_mode():
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    if device == "cuda":
        torch.cuda.reset_peak_memory_stats()
    model(images, l2i, mask); sync()
    times = []
    for _ in range(repeats):
        t = time.perf_counter(); model(images, l2i, mask); sync(); times.append(time.perf_counter() - t)
peak_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
gpu_peak = torch.cuda.max_memory_allocated() / 2**20 if device == "cuda" else 0.0
times.sort()
print(json.dumps({"median_s": times[len(times)//2], "min_s": times[0], "peak_rss_mb": peak_rss / 1024,
                  "inference_rss_mb": (peak_rss - rss0) / 1024, "gpu_peak_mb": gpu_peak}))
"""


def run(cfg: str, variant: str, k: int, repeats: int, threads: int, device: str) -> dict:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, cfg, variant, str(k), str(repeats), str(threads), device],
        capture_output=True, text=True, check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default="small")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--json", help="also write the rows here")
    args = ap.parse_args()
    rows = []
    for variant in ("baseline", "mmr_fmm"):
        for k in range(6):
            r = run(args.config, variant, k, args.repeats, args.threads, args.device)
            r.update(variant=variant, k=k)
            rows.append(r)
            print(f"  {variant:9s} k={k}: {r['median_s'] * 1000:7.1f} ms", file=sys.stderr)
    base0 = next(r for r in rows if r["variant"] == "baseline" and r["k"] == 0)
    own0 = {v: next(r for r in rows if r["variant"] == v and r["k"] == 0) for v in ("baseline", "mmr_fmm")}
    mem_key = "gpu_peak_mb" if args.device == "cuda" else "peak_rss_mb"
    print(f"\nconfig {args.config}, device {args.device}, {args.threads} threads, median of {args.repeats}\n")
    print(f"| variant | k missing | latency ms | / baseline k=0 | / own k=0 | peak mem MB ({mem_key}) | mem / baseline k=0 |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['variant']} | {r['k']} | {r['median_s'] * 1000:.1f} | {r['median_s'] / base0['median_s']:.2f} | "
            f"{r['median_s'] / own0[r['variant']]['median_s']:.2f} | {r[mem_key]:.0f} | "
            f"{r[mem_key] / base0[mem_key]:.3f} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
