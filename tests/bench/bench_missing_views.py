"""Benchmark: latency as cameras go missing (k = 0, 1, 3, 5), for every runtime x precision and for the variants.

Default: the shipped checkpoint on the real nuScenes frame (``real_frame``), every runtime x precision
this machine runs (``runnable_here``; compile with --compile) and ``auto/auto`` (what ``m2occ serve`` serves),
each in a fresh process of its own (as the service runs one runtime; no other runtime's threads beside it), k
interleaved in rounds inside it (median of --repeats after a warm-up). The missing views are the first k of
CAM_FRONT_LEFT, CAM_BACK, CAM_BACK_RIGHT, CAM_FRONT, CAM_BACK_LEFT. Reported per row and k: latency, its ratio to
the row's own k = 0 (the cost should fall with the views missing) and the speed-up over fp32 eager at that k; then
the k = 0 and k = 1 frames of each row split into backbone, MMR, decoder, conversions and glue (``StageClock``).
Reported, never asserted; the CPU is printed.

--variants: the older table, SurroundOcc baseline vs M²-Occ in eager with random weights at k = 0..5, each
(variant, k) in a fresh subprocess so that peak RSS is its own; missing views the first k cameras of a fixed
random permutation (seed 0).

    .venv/bin/python -m tests.bench.bench_missing_views [--repeats 7] [--threads 2] [--json F] [--compile]
    .venv/bin/python -m tests.bench.bench_missing_views --variants --config small [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

CHILD = r"""
import json, resource, sys, time, torch
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.m2occ import M2Occ
from m2occ.model.network.rig import Rig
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


RUNTIME_CHILD = r"""
import json, sys, time, torch
from tests.bench.bench_missing_views import StageClock, previous_stages
from tests.bench.real_frame import bench_inputs, runtime_for
runtime, precision, repeats, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
order = ("CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_RIGHT", "CAM_FRONT", "CAM_BACK_LEFT")
p, images, l2i, _ = bench_inputs("", 0, threads)
names = list(p.cfg.camera_names)
ks = (0, 1, 3, 5)
masks = []
for k in ks:
    m = torch.ones(1, len(names), dtype=torch.bool)
    for cam in order[:k]:
        m[0, names.index(cam)] = False
    masks.append(m)
rt = runtime_for(p, runtime, precision, threads)
previous = previous_stages(rt, threads)  # the same graphs as served before MMR was one (None: nothing to compare)
new = getattr(rt, "stages", None)
clock = StageClock(rt)
for m in masks:
    rt.run(images, l2i, m, False)
times = [[] for _ in ks]
before = [[] for _ in ks]
parts = [[] for _ in ks]
for _ in range(repeats):
    for i, m in enumerate(masks):
        clock.reset()
        t = time.perf_counter(); rt.run(images, l2i, m, False); total = (time.perf_counter() - t) * 1e3
        times[i].append(total)
        parts[i].append(clock.parts(total))
        if previous is not None:  # interleaved with the current pipeline: the machine's drift hits both alike
            rt.stages = previous
            t = time.perf_counter(); rt.run(images, l2i, m, False); before[i].append((time.perf_counter() - t) * 1e3)
            rt.stages = new
def med(xs):
    return sorted(xs)[len(xs) // 2]
row = {"runtime": rt.name, "precision": rt.precision, "ms": {str(k): med(ts) for k, ts in zip(ks, times)},
       "parts": {str(k): {n: med([d[n] for d in ds]) for n in ds[0]} for k, ds in zip(ks, parts)}}
if previous is not None:
    row["ms_previous"] = {str(k): med(ts) for k, ts in zip(ks, before)}
print(json.dumps(row))
"""


class PreviousStages:
    """The staged pipeline as it was served before MMR became a stage graph, for an A/B in one process: the
    OpenVINO backbone as one graph with a dynamic batch, MMR in torch fp32 between the graphs, the same decoder."""

    def __init__(self, rt, threads: int) -> None:
        from m2occ.model.inference.capabilities import openvino_core
        from m2occ.model.inference.runtime import OV_HINTS
        from m2occ.model.inference.stages import TorchStages

        self.current = rt.stages
        self._torch = TorchStages(rt.model)
        self._bb = None
        if hasattr(self.current, "requests"):  # OpenVINO: its backbone graph compiled once, dynamic
            config = {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY",
                      "INFERENCE_PRECISION_HINT": OV_HINTS[rt.precision]}
            bb = openvino_core().compile_model(str(rt.graphs["backbone"]), "CPU", config)
            self._bb = (bb, bb.create_infer_request())

    def backbone(self, images, extent):
        if self._bb is None:
            return self.current.backbone(images, extent)
        import numpy as np
        import torch

        bb, req = self._bb
        res = req.infer({"images": images.numpy()})
        return [torch.from_numpy(np.array(res[o])) for o in bb.outputs]

    def mmr(self, feats, present, table, targets):
        return self._torch.mmr(feats, present, table, targets)

    def decoder(self, feats, lidar2img, usable):
        return self.current.decoder(feats, lidar2img, usable)


def previous_stages(rt, threads: int) -> PreviousStages | None:
    """``PreviousStages`` for a graph runtime whose model has MMR (torch.compile excluded: nothing to compare)."""
    if getattr(rt, "stages", None) is None or rt.model.mmr is None or rt.name == "compile":
        return None
    return PreviousStages(rt, threads)

PARTS = ("backbone", "mmr", "decoder", "conversions", "glue")


class StageClock:
    """Per part of one frame, the wall time it took (ms), for the k = 1 breakdown.

    A graph runtime (``GraphRuntime``): each stage call of its ``Stages`` is timed; for OpenVINO the infer calls are
    timed too, so that a stage's time splits into the graph itself and the conversions around it (numpy feeds, output
    copies); ``glue`` is the rest of the frame (the backbone's views scattered into the camera slots, the neighbour
    table, masks). Eager: forward hooks on the backbone and MMR; ``decoder`` is the rest of the forward (lifting, FMM,
    the 3D decoder). Wraps the runtime's objects in place (a benchmark's process serves nothing else).
    """

    def __init__(self, rt) -> None:
        self.spent: dict[str, float] = {}
        self._active = ""
        stages = getattr(rt, "stages", None)
        if stages is None:
            self._hook(rt.model)
            self.kind = "eager"
            return
        self.kind = "graph"
        for name in ("backbone", "mmr", "decoder"):
            setattr(stages, name, self._timed(name, getattr(stages, name)))
        if hasattr(stages, "_run"):  # OpenVINOStages: the infer calls themselves
            stages._run = self._timed("infer", stages._run)

    def _timed(self, name: str, fn):
        def timed(*args, **kwargs):
            outer, self._active = self._active, name
            key = name if name != "infer" else f"infer:{outer}"
            t = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                self.spent[key] = self.spent.get(key, 0.0) + (time.perf_counter() - t) * 1e3
                self._active = outer
        return timed

    def _hook(self, model) -> None:
        for name in ("backbone", "mmr"):
            mod = getattr(model, name)
            if mod is None:
                continue
            mod.register_forward_pre_hook(lambda _m, _a, n=name: self.spent.__setitem__(f"start:{n}", time.perf_counter()))
            mod.register_forward_hook(lambda _m, _a, _o, n=name: self.spent.__setitem__(
                n, self.spent.get(n, 0.0) + (time.perf_counter() - self.spent[f"start:{n}"]) * 1e3))

    def reset(self) -> None:
        self.spent.clear()

    def parts(self, total_ms: float) -> dict[str, float]:
        """{part: ms} of the frame just run (``PARTS``), summing to ``total_ms``."""
        bb, mmr = self.spent.get("backbone", 0.0), self.spent.get("mmr", 0.0)
        if self.kind == "eager":
            return {"backbone": bb, "mmr": mmr, "decoder": total_ms - bb - mmr, "conversions": 0.0, "glue": 0.0}
        out = {}
        for stage in ("backbone", "mmr", "decoder"):  # a stage's graph alone where the infer calls were timed
            out[stage] = self.spent.get(f"infer:{stage}", self.spent.get(stage, 0.0))
        calls = sum(self.spent.get(stage, 0.0) for stage in ("backbone", "mmr", "decoder"))
        out["conversions"] = calls - sum(out.values())
        out["glue"] = total_ms - calls
        return out


def runtime_rows(repeats: int, threads: int, compile_too: bool) -> list[dict]:
    """One row per runtime x precision runnable here (+ auto/auto), each measured in its own process."""
    from m2occ.model.inference.capabilities import runnable_here
    from m2occ.model.inference.checkpoint import int8_for, verify
    from m2occ.model.predictor import default_checkpoint

    ck = default_checkpoint()
    here = [(r, p) for r, p in runnable_here("cpu", int8_for(ck, verify(ck)[1])) if compile_too or r != "compile"]
    rows = []
    for runtime, precision in [*here, ("auto", "auto")]:
        out = subprocess.run([sys.executable, "-c", RUNTIME_CHILD, runtime, precision, str(repeats), str(threads)],
                             capture_output=True, text=True, check=True, cwd=ROOT)
        row = json.loads(out.stdout.strip().splitlines()[-1])
        row["asked"] = f"{runtime}/{precision}"
        rows.append(row)
        print(f"  {row['asked']:18s} -> {row['runtime']}/{row['precision']}: "
              + ", ".join(f"k={k} {v:.0f} ms" for k, v in row["ms"].items()), file=sys.stderr)
    return rows


def print_runtime_table(rows: list[dict], threads: int, repeats: int) -> None:
    from m2occ.model.inference.capabilities import cpu_model

    eager = next(r for r in rows if r["asked"] == "eager/fp32")["ms"]
    ks = list(eager)
    print(f"\nCPU {cpu_model()}, {threads} threads, shipped checkpoint, real nuScenes frame, median of {repeats}\n")
    print("| asked | runs | " + " | ".join(f"k={k} ms" for k in ks) + " | " + " | ".join(f"k={k}/k=0" for k in ks[1:])
          + " | " + " | ".join(f"vs eager k={k}" for k in ks) + " |")
    print("|---|---|" + "---|" * (3 * len(ks) - 1))
    for r in rows:
        ms = r["ms"]
        print(f"| {r['asked']} | {r['runtime']}/{r['precision']} | " + " | ".join(f"{ms[k]:.0f}" for k in ks) + " | "
              + " | ".join(f"{ms[k] / ms[ks[0]]:.2f}" for k in ks[1:]) + " | "
              + " | ".join(f"{eager[k] / ms[k]:.2f}x" for k in ks) + " |")
    prev = [r for r in rows if "ms_previous" in r]
    if prev:
        print("\nBefore (MMR in torch between the graphs, one dynamic backbone graph) and after, interleaved in the "
              "same process (ms)\n")
        print("| runs | " + " | ".join(f"k={k} before | after" for k in ks) + " | before k=1/k=0 | after |")
        print("|---|" + "---|---|" * len(ks) + "---|---|")
        for r in prev:
            b, a = r["ms_previous"], r["ms"]
            print(f"| {r['runtime']}/{r['precision']} | " + " | ".join(f"{b[k]:.0f} | {a[k]:.0f}" for k in ks)
                  + f" | {b['1'] / b['0']:.2f} | {a['1'] / a['0']:.2f} |")
    print("\nWhere k = 1 spends its time against k = 0 (ms, medians per part; conversions: numpy feeds and output "
          "copies around the graphs; glue: the rest of the frame)\n")
    print("| runs | k | total | " + " | ".join(PARTS) + " |")
    print("|---|---|---|" + "---|" * len(PARTS))
    for r in rows:
        for k in ("0", "1"):
            parts = r.get("parts", {}).get(k)
            if parts:
                print(f"| {r['runtime']}/{r['precision']} | {k} | {r['ms'][k]:.1f} | "
                      + " | ".join(f"{parts[n]:.1f}" for n in PARTS) + " |")


def run(cfg: str, variant: str, k: int, repeats: int, threads: int, device: str) -> dict:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, cfg, variant, str(k), str(repeats), str(threads), device],
        capture_output=True, text=True, check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default="small", help="--variants: the config (default small)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--json", help="also write the rows here")
    ap.add_argument("--variants", action="store_true", help="the eager baseline-vs-M2Occ table instead")
    ap.add_argument("--compile", action="store_true", help="also time torch.compile (minutes to build)")
    args = ap.parse_args()
    if not args.variants:
        repeats = max(args.repeats, 3)
        rows = runtime_rows(repeats, args.threads, args.compile)
        print_runtime_table(rows, args.threads, repeats)
        if args.json:
            Path(args.json).write_text(json.dumps(rows, indent=1))
        return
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
