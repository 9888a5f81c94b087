"""Benchmark: training steps per second on this machine — per recipe, this code vs an earlier commit; and
1 process vs torchrun 2 x 1 thread, in-loop vs workers.

``--recipes``: the warm-started step of each recipe (baseline, mmr_fmm @ rvm / split / both), bf16
where the CPU computes it, fp32 elsewhere, batch 2, 2 threads, this working tree against ``--before`` (a
commit, checked out in a temporary git worktree), runs interleaved (before, after, before, after) so that
the machine's drift hits both; the step time is the median over the runs of each run's mean step after
``--skip``. Ratios before/after are reported, never asserted.

    .venv/bin/python -m tests.bench.bench_train --recipes [--before e1e4943] [--steps 12] [--rounds 2]

``--compile``: the shipped recipe (``mmr_fmm @ both``, MMR strip skip, warm-started from the
shipped baseline), eager against ``m2occ train --compile`` (inductor on the backbone, lifting and head, the
lifting on static camera slots), interleaved runs of this working tree; the step time after ``--skip`` (the
compiled runs' first steps compile), the first step's time (compilation) and the loss of the last step of
each (the same training up to float rounding). Both in the precision ``train_shipped.sh`` picks on this CPU
(bf16 autocast with AVX512-BF16 / AMX, fp32 elsewhere); where that is bf16, an fp32 eager row as well.

    .venv/bin/python -m tests.bench.bench_train --compile [--steps 14] [--rounds 2]

One synthetic dataset, one config (default ``small``), the same global batch (2) and schedule for every
row; each row trains ``--steps`` steps from scratch and its rate is taken from losses.csv, leaving out the
first ``--skip`` steps (start-up, first decode of the images). Rows:
* 1 process, ``--threads`` torch threads, in-loop loading (cached after the first epoch);
* 1 process, DataLoader with ``--workers`` workers (decoding every step, in the workers);
* torchrun, 2 processes x 1 thread each, in-loop loading (the global batch split 1 + 1).

    .venv/bin/python -m tests.bench.bench_train [--config small] [--steps 20] [--scenes 24]
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _rate(out: Path, skip: int) -> float:
    rows = list(csv.DictReader(open(out / "losses.csv")))
    t0, t1 = float(rows[skip - 1]["seconds"]), float(rows[-1]["seconds"])
    return (len(rows) - skip) / (t1 - t0)


def _train_cmd(variant: str, recipe: str, data: Path, steps: int, amp: str, init: Path, out: Path,
               extra: list[str] | None = None) -> list[str]:
    """One warm-started `small` training run of the comparisons: batch 2, 2 threads, on the CPU, no saves."""
    return [sys.executable, "-m", "m2occ.cli", "train", "--config", "small", "--variant", variant, "--recipe", recipe,
            "--data", str(data), "--steps", str(steps), "--batch-size", "2", "--threads", "2", "--amp", amp, "--device",
            "cpu", "--no-progress", "--save-every", "100000", "--init", str(init), "--out", str(out), *(extra or [])]


RECIPES = (("baseline", "rvm"), ("mmr_fmm", "rvm"), ("mmr_fmm", "split"), ("mmr_fmm", "both"))


def _step_s(out: Path, skip: int) -> float:
    return 1 / _rate(out, skip)


def recipes(args: argparse.Namespace) -> None:
    """Per recipe: this working tree vs ``args.before`` (module docstring)."""
    import statistics

    from m2occ.model.data import synth
    from m2occ.model.inference.capabilities import bf16_native, cpu_model

    tmp = Path(tempfile.mkdtemp(prefix="m2occ-bench-recipes-"))
    synth.generate(tmp / "data", args.scenes, "train", workers=2, progress=False)
    before = tmp / "before"
    subprocess.run(["git", "worktree", "add", "--detach", str(before), args.before], cwd=REPO, check=True,
                   capture_output=True)
    amp = "bf16" if bf16_native("cpu") else "off"
    init = REPO / "model" / "checkpoints" / "surroundocc-small.safetensors"
    try:
        times: dict[tuple[str, str, str], list[float]] = {}
        for r in range(args.rounds):
            for variant, recipe in RECIPES:
                for which, root in (("before", before), ("after", REPO)):
                    out = tmp / f"{which}-{variant}-{recipe}-{r}"
                    cmd = _train_cmd(variant, recipe, tmp / "data", args.steps, amp, init, out)
                    env = {**__import__("os").environ, "PYTHONPATH": str(root), "OMP_NUM_THREADS": "2"}
                    subprocess.run(cmd, check=True, capture_output=True, cwd=root, env=env)
                    times.setdefault((variant, recipe, which), []).append(_step_s(out, args.skip))
                    print(f"  {which} {variant}@{recipe}: {times[(variant, recipe, which)][-1]:.3f} s/step",
                          file=sys.stderr)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(before)], cwd=REPO, capture_output=True)
    print(f"\n{cpu_model()}, 2 threads, amp {amp}, batch 2, {args.steps} steps ({args.skip} left out), median of "
          f"{args.rounds} interleaved runs; before = {args.before}\n")
    print("| recipe | before s/step | after s/step | speed-up |")
    print("|---|---|---|---|")
    for variant, recipe in RECIPES:
        b = statistics.median(times[(variant, recipe, "before")])
        a = statistics.median(times[(variant, recipe, "after")])
        print(f"| {variant} @ {recipe} | {b:.3f} | {a:.3f} | {b / a:.2f}x |")


def step_flops(data: Path) -> tuple[float, float]:
    """(all, convolution) FLOPs of one shipped-recipe training step (``training_step``: forward, backward and the
    update, batch 2, two views masked; ``torch.utils.flop_counter``): the work a faster step must do in less time."""
    import dataclasses

    import torch
    from torch.utils.flop_counter import FlopCounterMode

    from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_images
    from m2occ.model.jobs.options import TrainOptions
    from m2occ.model.network.config import get_config, variant_config
    from m2occ.model.network.m2occ import M2Occ
    from m2occ.model.training.train import Stepper, training_step

    cfg = variant_config(get_config("small"), "mmr_fmm")
    cfg = dataclasses.replace(cfg, mmr=dataclasses.replace(cfg.mmr, strip_skip=True))
    ds = OccupancyDataset(load_infos(data / "infos_train.pkl", data)[:2], cfg, cache=False)
    s = [ds[0], ds[1]]
    mask = torch.ones(2, 6, dtype=torch.bool)
    mask[0, 3] = mask[1, 1] = False
    model = M2Occ(cfg).train()
    st = Stepper.for_model(model, TrainOptions(recipe="both"), torch.device("cpu"))
    labels = torch.stack([x["labels"] for x in s])
    counter = FlopCounterMode(display=False)
    with counter:  # m2occ train's own step (the optimiser's update is a rounding error of it)
        training_step(st, normalize_images(torch.stack([x["images"] for x in s])),
                      torch.stack([x["lidar2img"] for x in s]), labels, mask)
    conv = sum(v for k, v in counter.get_flop_counts()["Global"].items() if "conv" in str(k))
    return float(counter.get_total_flops()), float(conv)


def compiled(args: argparse.Namespace) -> None:
    """The shipped recipe, eager vs ``--compile``, this working tree (module docstring)."""
    import statistics

    from m2occ.model.data import synth
    from m2occ.model.inference.capabilities import bf16_native, cpu_model

    tmp = Path(tempfile.mkdtemp(prefix="m2occ-bench-compile-"))
    synth.generate(tmp / "data", args.scenes, "train", workers=2, progress=False)
    amp = "bf16" if bf16_native("cpu") else "off"
    init = REPO / "model" / "checkpoints" / "surroundocc-small.safetensors"
    # (row, amp, compile): the first row is today's step (the precision train_shipped.sh picks on this CPU); where
    # that is bf16, the fp32 eager step is a row too, so the table shows what the precision alone gives.
    sides = [("eager", amp, False), ("compile", amp, True)] + ([("eager fp32", "off", False)] if amp != "off" else [])
    rows: dict[str, list[tuple[float, float, float]]] = {name: [] for name, _, _ in sides}
    for r in range(args.rounds):
        for name, side_amp, comp in sides:
            out = tmp / f"{name.replace(' ', '-')}-{r}"
            cmd = _train_cmd("mmr_fmm", "both", tmp / "data", args.steps, side_amp, init, out,
                             ["--mmr-strip-skip", *(["--compile"] if comp else [])])
            subprocess.run(cmd, check=True, capture_output=True, cwd=REPO, env={**os.environ, "OMP_NUM_THREADS": "2"})
            losses = list(csv.DictReader(open(out / "losses.csv")))
            rows[name].append((_step_s(out, args.skip), float(losses[0]["seconds"]), float(losses[-1]["loss"])))
            print(f"  {name}: {rows[name][-1][0]:.3f} s/step, first step {rows[name][-1][1]:.0f} s", file=sys.stderr)
    print(f"\n{cpu_model()}, 2 threads, amp {amp} (unless the row says), batch 2, mmr_fmm @ both (+ strip skip), "
          f"{args.steps} steps ({args.skip} left out), median of {args.rounds} interleaved runs\n")
    flops, conv = step_flops(tmp / "data")
    base = statistics.median(t[0] for t in rows["eager"])
    print(f"A step is {flops / 1e9:.1f} GFLOP, {100 * conv / flops:.0f} % of it convolutions; 1.5x faster than "
          f"eager needs {1.5 * flops / 1e9 / base:.0f} GFLOPS sustained.\n")
    print("| step | amp | s/step | GFLOPS | first step s | last loss | speed-up |")
    print("|---|---|---|---|---|---|---|")
    for name, side_amp, _ in sides:
        runs = rows[name]
        step = statistics.median(t[0] for t in runs)
        print(f"| {name} | {side_amp} | {step:.3f} | {flops / 1e9 / step:.0f} | {statistics.median(t[1] for t in runs):.0f} | "
              f"{runs[-1][2]:.4f} | {base / step:.2f}x |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--recipes", action="store_true", help="per recipe, this code vs --before")
    ap.add_argument("--compile", action="store_true", help="the shipped recipe, eager vs --compile")
    ap.add_argument("--before", default="e1e4943", help="the commit to compare with (--recipes)")
    ap.add_argument("--rounds", type=int, default=2, help="interleaved runs per recipe and side (--recipes)")
    ap.add_argument("--config", default="small")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--skip", type=int, default=4)
    ap.add_argument("--scenes", type=int, default=24)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    if args.recipes:
        recipes(args)
        return
    if args.compile:
        compiled(args)
        return

    from m2occ.model.data import synth

    tmp = Path(tempfile.mkdtemp(prefix="m2occ-bench-train-"))
    synth.generate(tmp / "data", args.scenes, "train", workers=2, progress=False)
    common = ["train", "--config", args.config, "--variant", "mmr_fmm", "--data", str(tmp / "data"), "--steps",
              str(args.steps), "--batch-size", "2", "--lr", "5e-4", "--backbone-lr-mult", "1.0", "--device", "cpu",
              "--no-progress", "--save-every", "100000"]
    rows = [
        (f"1 process x {args.threads} threads, in-loop loading", [sys.executable, "-m", "m2occ.cli", *common,
                                                                  "--threads", str(args.threads), "--workers", "0"]),
        (f"1 process x {args.threads} threads, {args.workers} DataLoader workers",
         [sys.executable, "-m", "m2occ.cli", *common, "--threads", str(args.threads), "--workers", str(args.workers)]),
        ("torchrun 2 processes x 1 thread, in-loop loading",
         [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node=2", "-m", "m2occ.cli",
          *common, "--threads", "1", "--workers", "0"]),
    ]
    results = []
    for i, (name, cmd) in enumerate(rows):
        out = tmp / f"run{i}"
        subprocess.run([*cmd, "--out", str(out)], check=True, capture_output=True, env={"OMP_NUM_THREADS": "1"}
                       if "torchrun" in name else None)
        results.append((name, _rate(out, args.skip)))
    base = results[0][1]
    print(f"\nconfig {args.config}, global batch 2, {args.steps} steps ({args.skip} left out), {args.scenes} scenes\n")
    print("| setup | steps/s | / 1 process in-loop |")
    print("|---|---|---|")
    for name, r in results:
        print(f"| {name} | {r:.3f} | {r / base:.2f} |")


if __name__ == "__main__":
    main()
