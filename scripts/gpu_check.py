"""The GPU check: the ``paper`` config at 1600x900-class input — a few AMP training steps, then the paper's Table IV.

    python scripts/gpu_check.py --out gpu_check.json                 # on a CUDA machine (under 10 min on one H100)
    python scripts/gpu_check.py --config tiny --device cpu --quick   # a smoke run of the script itself

1. Training: ``--train-steps`` steps of the full M²-Occ (MMR + FMM), the step ``m2occ train`` runs
   (``m2occ.model.training.train.training_step``: its losses, clipping, optimiser and recipe at the trainer's defaults),
   with ``--amp`` autocast on random images and labels at the paper's sizes (928x1600 input, 200x200x16 grid),
   batch 1, random view masking; reports ms per step and peak memory.
2. Inference (Table IV of the paper): baseline (SurroundOcc) vs M²-Occ for 0..5 missing views, median
   latency over ``--repeats`` runs after warm-up, and peak memory, in fp32 and with the AMP dtype. The
   paper reports 0.50 s for the baseline and 0.77 s -> 1.25 s for 1 -> 5 missing views (it reconstructs
   them one by one; we reconstruct all missing views in one batched pass).
3. Runtimes (the runtimes table, on CUDA): M²-Occ through ``m2occ.model.inference.runtime`` — eager and compile (inductor on the
   static graph) in fp32 and bf16, eager in fp16 autocast, and TensorRT (torch-tensorrt on the static graph)
   when it is installed — at 0 and 3 missing views, latency and the ratio to fp32 eager, argmax agreement.
Everything is written to ``--out`` (JSON) and printed as Markdown.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _sync(device) -> None:
    import torch

    if device.type == "cuda":
        torch.cuda.synchronize(device)


def _peak_mb(device) -> float | None:
    import torch

    return torch.cuda.max_memory_allocated(device) / 2**20 if device.type == "cuda" else None


def _reset_peak(device) -> None:
    import torch

    if device.type == "cuda":
        torch.cuda.empty_cache()
        torch.cuda.reset_peak_memory_stats(device)


def _args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default="paper")
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--amp", default="bf16", choices=["bf16", "fp16"])
    ap.add_argument("--train-steps", type=int, default=6)
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--quick", action="store_true",
                    help="1 training step, 2 repeats, runtimes at k = 0 only (a smoke test)")
    ap.add_argument("--out", default="gpu_check.json")
    args = ap.parse_args()
    if args.quick:
        args.train_steps, args.repeats = 1, 2
    return args


def train_steps(args: argparse.Namespace, base_cfg, device, images, l2i, g) -> dict:
    """``--train-steps`` steps of ``m2occ train``'s own step (``m2occ.model.training.train.training_step``: its losses,
    clipping, optimiser and masking recipe at the trainer's defaults) on the full M²-Occ, batch 1."""
    import torch

    from m2occ.model.jobs.options import TrainOptions
    from m2occ.model.network.config import variant_config
    from m2occ.model.network.m2occ import M2Occ
    from m2occ.model.training.train import Stepper, parse_rvm, training_step, view_masks

    cfg = variant_config(base_cfg, "mmr_fmm")
    n = len(cfg.camera_names)
    torch.manual_seed(0)
    model = M2Occ(cfg).to(device).train()
    opts = TrainOptions(config=args.config, amp=args.amp, batch_size=1)
    st = Stepper.for_model(model, opts, device)
    labels = torch.randint(0, 17, (1, *cfg.grid_size), generator=g).to(torch.uint8).to(device)
    probs = parse_rvm(opts.rvm, n)  # the trainer's default Random View Masking
    _reset_peak(device)
    times = []
    for step in range(args.train_steps + 1):
        mask = view_masks(step, 1, n, probs, 0).to(device)
        _sync(device)
        t = time.perf_counter()
        loss, _, _ = training_step(st, images, l2i, labels, mask)
        _sync(device)
        if step:  # the first step pays for cuDNN's autotuning
            times.append(time.perf_counter() - t)
    return {"steps": args.train_steps, "recipe": st.recipe, "ms_per_step": statistics.median(times) * 1e3,
            "peak_memory_mb": _peak_mb(device), "last_loss": float(loss)}


def inference_rows(args: argparse.Namespace, base_cfg, device, images, l2i) -> list[dict]:
    """Table IV: baseline vs M²-Occ latency and peak memory at 0..5 missing views, fp32 and the AMP dtype."""
    import torch

    from m2occ.model.network.config import variant_config
    from m2occ.model.network.m2occ import M2Occ

    dtype = torch.bfloat16 if args.amp == "bf16" else torch.float16
    n = len(base_cfg.camera_names)
    rows = []
    for variant in ("baseline", "mmr_fmm"):
        torch.manual_seed(0)
        net = M2Occ(variant_config(base_cfg, variant)).to(device).eval()
        for precision in ("fp32", args.amp):
            for k in range(0, min(5, n - 1) + 1):
                mask = torch.ones(1, n, dtype=torch.bool, device=device)
                mask[0, [3, 4, 5, 1, 2][:k]] = False  # CAM_BACK first, then its neighbours
                ctx = torch.autocast(device_type=device.type, dtype=dtype) if precision != "fp32" else torch.no_grad()
                with torch.inference_mode(), ctx:
                    for _ in range(2):
                        net(images, l2i, mask)
                    _reset_peak(device)
                    ts = []
                    for _ in range(args.repeats):
                        _sync(device)
                        t = time.perf_counter()
                        net(images, l2i, mask)
                        _sync(device)
                        ts.append(time.perf_counter() - t)
                rows.append({"model": "SurroundOcc" if variant == "baseline" else "M²-Occ", "precision": precision,
                             "missing": k, "latency_ms": statistics.median(ts) * 1e3, "peak_memory_mb": _peak_mb(device)})
        del net
    return rows


def print_report(report: dict, args: argparse.Namespace) -> None:
    h, w = report["input"]
    print(f"\n{report['device']}, config {args.config} ({h}x{w} input, grid {report['grid']}), torch {report['torch']}\n")
    tr = report["train"]
    mem = f"{tr['peak_memory_mb']:.0f} MB" if tr["peak_memory_mb"] is not None else "n/a"
    print(f"training ({args.amp} autocast, batch 1, recipe {tr['recipe']}): {tr['ms_per_step']:.0f} ms/step, "
          f"peak {mem}\n")
    print("| model | precision | missing views | latency ms | peak memory MB |")
    print("|---|---|---|---|---|")
    for r in report["inference"]:
        m = f"{r['peak_memory_mb']:.0f}" if r["peak_memory_mb"] is not None else "n/a"
        print(f"| {r['model']} | {r['precision']} | {r['missing']} | {r['latency_ms']:.1f} | {m} |")
    print("\n| runtime | precision | missing views | latency ms | vs fp32 eager | argmax agreement |")
    print("|---|---|---|---|---|---|")
    for r in report["runtimes"]:
        if "error" in r:
            print(f"| {r['runtime']} | {r['precision']} | {r['missing']} | {r['error']} | | |")
        else:
            print(f"| {r['runtime']} | {r['precision']} | {r['missing']} | {r['latency_ms']:.1f} | "
                  f"{r['speedup']:.2f}x | {100 * r['agreement']:.2f} % |")
    print(f"\nwrote {args.out}")


def main() -> None:
    args = _args()
    import torch

    from m2occ.model.network.config import get_config
    from m2occ.model.network.rig import Rig

    if args.device == "cuda" and not torch.cuda.is_available():
        sys.exit("gpu_check: no CUDA device here (run it on a GPU machine, or --device cpu --config tiny --quick)")
    device = torch.device(args.device)
    if device.type == "cuda":
        torch.backends.cudnn.benchmark = True
    base_cfg = get_config(args.config)
    h, w = base_cfg.image_size
    n = len(base_cfg.camera_names)
    l2i = Rig.nuscenes().lidar2img((h, w)).unsqueeze(0).to(device)
    g = torch.Generator(device="cpu").manual_seed(0)
    images = torch.randn(1, n, 3, h, w, generator=g).to(device)
    report: dict = {"config": args.config, "input": [h, w], "grid": list(base_cfg.grid_size), "amp": args.amp,
                    "device": torch.cuda.get_device_name(device) if device.type == "cuda" else platform.processor(),
                    "torch": torch.__version__}
    report["train"] = train_steps(args, base_cfg, device, images, l2i, g)
    report["inference"] = inference_rows(args, base_cfg, device, images, l2i)
    # --quick (the smoke run in CI): k = 0 only and compile at fp32 only: inductor compiles the stage graphs
    # (the backbone with a dynamic number of views) once, which is the path under test; bf16 is the same code
    report["runtimes"] = runtime_table(base_cfg, device, images, l2i, args.repeats, (0,) if args.quick else (0, 3),
                                       skip=(("compile", "bf16"),) if args.quick else ())
    Path(args.out).write_text(json.dumps(report, indent=1) + "\n")
    print_report(report, args)


def runtime_table(cfg, device, images, l2i, repeats: int, missing: tuple[int, ...] = (0, 3),
                  skip: tuple[tuple[str, str], ...] = ()) -> list[dict]:
    """Latency of every runtime x precision (but those in ``skip``) for M²-Occ (random weights) on ``device`` with
    each number of missing views in ``missing``; ratios to fp32 eager."""
    import torch

    from m2occ.model.data.nuscenes import normalize_images
    from m2occ.model.inference.autoselect import make_runtime
    from m2occ.model.inference.export import GraphModel, graph_slots, nominal_table
    from m2occ.model.network.config import variant_config
    from m2occ.model.network.m2occ import M2Occ

    torch.manual_seed(0)
    net = M2Occ(variant_config(cfg, "mmr_fmm")).to(device).eval()
    n = len(cfg.camera_names)
    frame = (images.clamp(-2, 2) * 60 + 128).to(torch.uint8)  # any uint8 frame: the check is speed and agreement
    l2i_cpu = l2i.cpu()

    def timed(run) -> tuple[float, torch.Tensor]:
        for _ in range(2):
            out = run()
        ts = []
        for _ in range(repeats):
            _sync(device)
            t = time.perf_counter()
            out = run()
            _sync(device)
            ts.append(time.perf_counter() - t)
        return statistics.median(ts) * 1e3, out

    rows, ref = [], {}
    cases = [c for c in (("eager", "fp32"), ("eager", "bf16"), ("eager", "fp16"), ("compile", "fp32"),
                         ("compile", "bf16"), ("tensorrt", "fp16")) if c not in skip]
    for k in missing:
        mask = torch.ones(1, n, dtype=torch.bool)
        mask[0, [3, 4, 5][:k]] = False
        for runtime, precision in cases:
            row = {"runtime": runtime, "precision": precision, "missing": k}
            try:
                if runtime == "tensorrt":
                    import torch_tensorrt  # noqa: F401  (a GPU machine may not have it)

                    graph = GraphModel(net, graph_slots(net))
                    table = nominal_table(net).to(device)
                    args_ = (frame.cpu().to(device), l2i_cpu.to(device), mask.to(device), table)
                    trt = torch_tensorrt.compile(graph, ir="dynamo", inputs=list(args_),
                                                 enabled_precisions={torch.float16})
                    ms, out = timed(lambda: trt(*args_)[0][0].cpu())  # noqa: B023
                elif precision == "fp16":
                    def run(m=mask):
                        with torch.inference_mode(), torch.autocast(device.type, torch.float16):
                            x = normalize_images(frame.to(device))
                            return net(x, l2i, m.to(device))["logits"][0].argmax(0).to(torch.uint8).cpu()
                    ms, out = timed(run)
                else:
                    rt, _ = make_runtime(net, str(device), runtime, precision)
                    ms, out = timed(lambda rt=rt: rt.run(frame.cpu(), l2i_cpu, mask, False).labels)  # noqa: B023
            except Exception as exc:  # a runtime this machine lacks is a row that says so, not a failed check
                row["error"] = f"{type(exc).__name__}: {str(exc).splitlines()[0][:120] if str(exc) else ''}"
                rows.append(row)
                continue
            if (runtime, precision) == ("eager", "fp32"):
                ref[k] = (ms, out)
            row.update(latency_ms=ms, speedup=ref[k][0] / ms, agreement=float((out == ref[k][1]).float().mean()))
            rows.append(row)
    return rows


if __name__ == "__main__":
    main()
