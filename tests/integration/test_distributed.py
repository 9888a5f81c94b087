"""Data-parallel training under torchrun (gloo, CPU), mixed precision, DataLoader workers — on the tiny config.

Why the tolerances: K processes compute the same global batch's loss exactly (per-sample means, FMM sums
reduced over ranks), so the first-step loss agrees to float32 rounding (1e-3 relative is generous). The
gradients differ only in the order float32 sums are taken (DDP's all-reduce of two halves vs one
autograd sum), ~1e-7 relative; Adam divides each update by sqrt(v), so a parameter whose gradient is
~0 can move by up to lr per step either way. After n steps every parameter therefore agrees to within
n * lr (the bound we assert), and the bulk of them (the median) far closer.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from m2occ.model.data import synth
from m2occ.model.data.nuscenes import OccupancyDataset, load_infos
from m2occ.model.inference import checkpoint
from m2occ.model.jobs.distributed import Context
from m2occ.model.network.config import get_config
from m2occ.model.training.train import StepBatches, parse_rvm

pytestmark = pytest.mark.timeout(900)
LR = 5e-4


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("ddpdata")
    synth.generate(d, 8, "train", width=128, height=72, workers=1, progress=False)
    return d


def _train(data: Path, out: Path, steps: int, nproc: int = 1, *extra: str) -> subprocess.CompletedProcess:
    args = ["train", "--config", "tiny", "--variant", "mmr_fmm", "--data", str(data), "--out", str(out),
            "--steps", str(steps), "--batch-size", "2", "--lr", str(LR), "--backbone-lr-mult", "1.0", "--warmup", "100",
            "--threads", "1", "--device", "cpu", "--no-progress", *extra]
    if nproc == 1:
        cmd = [sys.executable, "-m", "m2occ.cli", *args]
    else:
        cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc-per-node={nproc}", "-m",
               "m2occ.cli", *args]
    out_ = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert out_.returncode == 0, out_.stderr[-4000:]
    return out_


def _losses(out: Path) -> list[dict]:
    return list(csv.DictReader(open(out / "losses.csv")))


def _params(out: Path) -> dict[str, torch.Tensor]:
    return {k: v.float() for k, v in checkpoint.load(out / "model.safetensors").model.state_dict().items()
            if v.is_floating_point()}


def _agree(a: dict, b: dict, steps: int) -> tuple[float, float]:
    diffs = torch.cat([(a[k] - b[k]).abs().flatten() for k in a])
    return float(diffs.max()), float(diffs.median())


def test_two_processes_train_the_one_process_model(data, tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    _train(data, one, 3)
    _train(data, two, 3, 2)
    l1, l2 = _losses(one), _losses(two)
    assert len(l2) == 3  # rank 0 alone wrote: one row per step, no duplicates
    assert abs(float(l1[0]["loss"]) - float(l2[0]["loss"])) <= 1e-3 * float(l1[0]["loss"])
    worst, median = _agree(_params(one), _params(two), 3)
    print(f"3 steps, 1 vs 2 processes: max |dparam| {worst:.2e} (bound {3 * LR:.1e}), median {median:.1e}")
    assert worst <= 3 * LR and median < 1e-6
    rec = json.loads((two / "model.json").read_text())["training"]
    assert rec["world_size"] == 2 and rec["steps"] == 3
    assert sorted(p.name for p in two.iterdir()) == ["loss_curve.png", "losses.csv", "model.json", "model.safetensors",
                                                     "state.json", "state.safetensors"]


def test_a_two_process_run_resumes_in_one_process(data, tmp_path):
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    _train(data, straight, 4)
    _train(data, resumed, 2, 2)
    _train(data, resumed, 4)  # continues the 2-process state in one process
    rows = _losses(resumed)
    assert [int(r["step"]) for r in rows] == [1, 2, 3, 4]
    assert json.loads((resumed / "model.json").read_text())["training"]["world_size"] == 1
    worst, median = _agree(_params(straight), _params(resumed), 4)
    assert worst <= 4 * LR and median < 1e-6


def test_bf16_autocast_on_cpu_runs_and_stays_close_to_fp32(data, tmp_path):
    fp32, bf16 = tmp_path / "fp32", tmp_path / "bf16"
    _train(data, fp32, 1)
    _train(data, bf16, 1, 1, "--amp", "bf16")
    a, b = float(_losses(fp32)[0]["loss"]), float(_losses(bf16)[0]["loss"])
    print(f"first-step loss fp32 {a:.4f} vs bf16 {b:.4f}")
    assert abs(a - b) <= 0.02 * a
    assert json.loads((bf16 / "model.json").read_text())["training"]["amp"] == "bf16"


def test_the_dataloader_gives_the_batches_of_the_loop(data):
    cfg = get_config("tiny")
    infos = load_infos(data / "infos_train.pkl", data)
    probs = parse_rvm("0:0.2,1:0.35,2:0.2,3:0.1,4:0.1,5:0.05", 6)
    for ctx in (Context(1, 0, 0), Context(2, 1, 1)):
        loop = StepBatches(OccupancyDataset(infos, cfg, cache=True), range(3, 9), 2, ctx, probs, 6, 0)
        loader = torch.utils.data.DataLoader(StepBatches(OccupancyDataset(infos, cfg), range(3, 9), 2, ctx, probs, 6, 0),
                                             batch_size=None, num_workers=2)
        for i, item in enumerate(loader):
            ref = loop[i]
            assert item["step"] == ref["step"] == 3 + i
            for k in ("images", "lidar2img", "labels", "mask"):
                assert torch.equal(item[k], ref[k]), k
    # rank 1 of 2 holds the second half of each step's global batch
    whole = StepBatches(OccupancyDataset(infos, cfg), range(5, 6), 2, Context(1, 0, 0), probs, 6, 0)[0]
    half = StepBatches(OccupancyDataset(infos, cfg), range(5, 6), 2, Context(2, 1, 1), probs, 6, 0)[0]
    assert torch.equal(whole["labels"][1:], half["labels"]) and torch.equal(whole["mask"][1:], half["mask"])
    assert np.all(whole["images"][1:].numpy() == half["images"].numpy())


def test_the_gpu_check_script_runs(tmp_path):
    """scripts/gpu_check.py end to end (on the tiny config and the CPU here; on a GPU with the paper config)."""
    out = tmp_path / "g.json"
    run = subprocess.run([sys.executable, str(Path(__file__).resolve().parents[2] / "scripts" / "gpu_check.py"),
                          "--config", "tiny", "--device", "cpu", "--quick", "--out", str(out)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    rep = json.loads(out.read_text())
    assert rep["train"]["ms_per_step"] > 0
    assert {(r["model"], r["missing"]) for r in rep["inference"]} == {(m, k) for m in ("SurroundOcc", "M²-Occ")
                                                                      for k in range(6)}
