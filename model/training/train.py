"""Training: ``m2occ train --config small --data DIR --variant V --out DIR``.

AdamW (lr 2e-4, backbone x0.1, weight decay 0.01), linear warm-up then cosine decay, gradient
clipping at 35, the SurroundOcc losses on every output plus the MMR loss, and Random View Masking
(RVM): each sample drops k views, k drawn from a configurable distribution that includes k = 0.
``--recipe`` says what the occupancy head trains on (``m2occ.model.network.config.RECIPES``, ``M2Occ.forward``):
``rvm`` the masked (+ reconstructed) views; ``split`` the full views, the masks feeding only MMR and its
loss (the authors' recipe, with ``--rvm 1:1`` their one view per sample); ``both`` the full views and the
masked copy, their occupancy losses averaged, one backbone pass shared (the results README compares them).
``baseline`` trains on full views only (the paper's SurroundOcc baseline); every other variant uses
RVM (``baseline_rvm`` is the baseline network trained with RVM, which the paper never separates).

Resumable: ``OUT/state.safetensors`` + ``OUT/state.json`` (model, optimiser moments, step) are
written every ``--save-every`` steps and at the end, and when the run is stopped: by ``--max-minutes``, or by
SIGTERM / SIGINT (a pre-empted pod, an ended session, Ctrl-C), which finish the step in progress, save and exit
0 (``stop_signals``; a second signal acts as it would have); a rerun with the same ``--out`` continues from
there. The sample order and the masks are a pure function of (seed, step) (``StepBatches``), so a
resumed run draws what the uninterrupted one would have. Losses go to ``OUT/losses.csv`` and
``OUT/loss_curve.png``; the final weights to ``OUT/model.safetensors`` (+ sidecar JSON with the training
record).

Data-parallel (``torchrun --nproc-per-node K $(which m2occ) train ...``, see ``m2occ.model.jobs.distributed``): the
model is wrapped in DistributedDataParallel; the global ``--batch-size`` is split across ranks, rank r
taking positions [r*B/K, (r+1)*B/K) of each step's global batch, so every world size (and a resume at
another world size) sees the same global batches and masks. Decisions that make K processes train the
one-process model:
* no batch statistics anywhere: GroupNorm in the backbone and the 3D blocks (no SyncBatchNorm needed);
* the losses are means over *samples* (each sample's SurroundOcc loss and MMR loss, then the batch
  mean), so a batch split across ranks gives the same loss and, with DDP's gradient averaging, the same
  gradient;
* FMM's EMA update reduces the per-class feature sums over all ranks (``m2occ.model.network.fmm``), so the prototypes
  stay identical and equal to one process's; DDP does not broadcast buffers;
* rank 0 alone writes checkpoints, losses.csv and plots; logged values are averaged over ranks; the
  ``--max-minutes`` stop is shared: once any rank is past it, every rank stops at the same step.
Devices and precision: ``--device cpu|cuda|auto``, ``--amp bf16|fp16|off`` (autocast; fp16 adds a
GradScaler), cudnn.benchmark on CUDA. ``--compile``: inductor on the backbone, the lifting and the 3D head
(``compile_parts``), the lifting on a fixed number of camera slots (``M2Occ.forward``'s ``slots``: the most
cameras that see one voxel in any batch so far, ``views_per_voxel``), so a step's shapes do not depend on the
data; MMR, FMM's prototype update and the losses stay eager (MMR decodes the missing views only, the update
keeps the labelled voxels). The same training up to float rounding (tested); whether it pays is
``tests/bench/bench_train.py --compile``. Loading: ``--workers N`` decodes images and labels in DataLoader
workers (pinned memory on CUDA, persistent workers, prefetch); ``0`` loads in the loop with a cache.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import json
import math
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from safetensors.torch import load_file, save_file
from tqdm import tqdm

from m2occ.model.data.atomic import atomic_write, atomic_write_json
from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_sample
from m2occ.model.data.provenance import recorded_path
from m2occ.model.errors import ConfigError
from m2occ.model.inference import checkpoint
from m2occ.model.inference.capabilities import cpu_model
from m2occ.model.jobs import distributed
from m2occ.model.jobs.options import AMP_MODES, FMM_INITS, TrainOptions
from m2occ.model.network.config import NUM_CLASSES, RECIPES, ModelConfig, get_config, variant_config
from m2occ.model.network.lifting import views_per_voxel
from m2occ.model.network.losses import class_weights_from_counts, occupancy_loss
from m2occ.model.network.m2occ import M2Occ
from m2occ.model.training.warm_start import InitReport, fmm_class_means, load_matching


def parse_rvm(spec: str, n_cams: int) -> np.ndarray:
    """'k:p,k:p,...' -> probabilities over k = 0..n_cams-1 (normalised)."""
    probs = np.zeros(n_cams)
    try:
        for part in spec.split(","):
            k, p = part.split(":")
            if not 0 <= int(k) < n_cams:
                raise ValueError
            probs[int(k)] = float(p)
    except ValueError as exc:
        raise ConfigError("rvm", f"expected 'k:p,...' with 0 <= k < {n_cams}, got {spec!r}") from exc
    if probs.sum() <= 0 or (probs < 0).any():
        raise ConfigError("rvm", "probabilities must be >= 0 and not all 0")
    return probs / probs.sum()


def view_masks(step: int, batch: int, n_cams: int, probs: np.ndarray | None, seed: int) -> torch.Tensor:
    """[B, N] bool masks for one step (True = present); all True when ``probs`` is None (no RVM)."""
    mask = torch.ones(batch, n_cams, dtype=torch.bool)
    if probs is None:
        return mask
    rng = np.random.default_rng([seed, step, 1])
    for b in range(batch):
        k = int(rng.choice(len(probs), p=probs))
        mask[b, rng.permutation(n_cams)[:k]] = False
    return mask


def batch_indices(step: int, batch: int, n: int, seed: int) -> list[int]:
    """Sample indices of one step: epoch-wise permutations, a pure function of (seed, step)."""
    out = []
    for j in range(batch):
        pos = step * batch + j
        epoch, i = divmod(pos, n)
        out.append(int(np.random.default_rng([seed, epoch, 2]).permutation(n)[i]))
    return out


def lr_factor(step: int, total: int, warmup: int) -> float:
    if step < warmup:
        return (step + 1) / warmup
    progress = (step - warmup) / max(1, total - warmup)
    return 0.5 * (1 + math.cos(math.pi * min(1.0, progress)))


def make_optimizer(model: M2Occ, opts: TrainOptions) -> torch.optim.AdamW:
    backbone = [p for p in model.backbone.parameters() if p.requires_grad]
    ids = {id(p) for p in backbone}
    rest = [p for p in model.parameters() if p.requires_grad and id(p) not in ids]
    return torch.optim.AdamW(
        [{"params": backbone, "lr": opts.lr * opts.backbone_lr_mult, "base_lr": opts.lr * opts.backbone_lr_mult},
         {"params": rest, "lr": opts.lr, "base_lr": opts.lr}],
        lr=opts.lr, weight_decay=opts.weight_decay,
    )


def _save_state(out: Path, model: M2Occ, opt: torch.optim.Optimizer, step: int, elapsed: float, amp: str) -> None:
    tensors = {f"model.{k}": v.detach().contiguous() for k, v in model.state_dict().items()}
    for pid, st in opt.state_dict()["state"].items():
        for k, v in st.items():
            if torch.is_tensor(v):
                tensors[f"opt.{pid}.{k}"] = v.detach().contiguous() if v.dim() else v.reshape(1)
    atomic_write(out / "state.safetensors", lambda tmp: save_file(tensors, str(tmp)))
    atomic_write_json(out / "state.json", {"step": step, "elapsed_s": elapsed, "amp": amp})


def _load_state(out: Path, model: M2Occ, opt: torch.optim.Optimizer, amp: str) -> tuple[int, float]:
    """Resume from OUT/state.*: (step, elapsed seconds). A run resumes in the precision it started in (a state
    from before the precision was recorded resumes in any): a run carried to a CPU that picks another one would
    otherwise train the rest of its schedule differently from its start, unseen in its record."""
    meta = json.loads((out / "state.json").read_text())
    if meta.get("amp", amp) != amp:
        raise ConfigError("amp", f"{out} was trained with --amp {meta['amp']} up to step {meta['step']}; resume it "
                          f"with --amp {meta['amp']} (asked: {amp})")
    tensors = load_file(str(out / "state.safetensors"))
    model.load_state_dict({k[6:]: v for k, v in tensors.items() if k.startswith("model.")})
    sd = opt.state_dict()
    state: dict[int, dict] = {}
    for k, v in tensors.items():
        if k.startswith("opt."):
            _, pid, name = k.split(".", 2)
            state.setdefault(int(pid), {})[name] = v.reshape(()) if name == "step" else v
    sd["state"] = state
    opt.load_state_dict(sd)
    return int(meta["step"]), float(meta["elapsed_s"])


def snapshot(model: M2Occ, out: Path, opts: TrainOptions, step: int) -> Path:
    """``--keep-every``: the weights at ``step`` as OUT/snapshots/step-NNNNNN.safetensors, a checkpoint like the
    final one (its sidecar's ``training`` says the step), so anything that reads a checkpoint can follow a
    quantity over training (``scripts/mmr_regions.py --over-steps``)."""
    path = out / "snapshots" / f"step-{step:06d}.safetensors"
    checkpoint.save(model, path, opts.variant, {"training": {"config": opts.config, "variant": opts.variant,
                                                             "steps": step, "target_steps": opts.steps,
                                                             "snapshot": True}})
    return path


def median_step_s(csv_path: Path) -> float | None:
    """The median time of one step, from losses.csv's cumulative ``seconds``: what a step costs, unlike the run's
    wall time, which also counts the time a paused (SIGSTOP) or throttled run sat idle. None under two rows."""
    with open(csv_path, newline="") as f:
        seconds = [float(r["seconds"]) for r in csv.DictReader(f)]
    steps = [b - a for a, b in zip(seconds, seconds[1:], strict=False)]
    return round(float(np.median(steps)), 3) if steps else None


def plot_losses(csv_path: Path, png_path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    steps = [int(r["step"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    for key in ("loss", "occ", "mmr"):
        vals = [float(r[key]) for r in rows]
        if any(v > 0 for v in vals):
            w = max(1, len(vals) // 50)
            smooth = np.convolve(vals, np.ones(w) / w, mode="valid")
            ax.plot(steps[w - 1:], smooth, label=key)
    ax.set_xlabel("step")
    ax.set_ylabel("loss")
    ax.set_yscale("log")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(csv_path.parent.name)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    plt.close(fig)


def label_counts(ds: OccupancyDataset, limit: int = 200) -> torch.Tensor:
    counts = torch.zeros(NUM_CLASSES, dtype=torch.float64)
    for i in range(min(len(ds), limit)):
        lab = ds[i]["labels"].long().flatten()
        lab = lab[lab != 255]
        counts += torch.bincount(lab, minlength=NUM_CLASSES).double()
    return counts


class StepBatches(torch.utils.data.Dataset):
    """Item i = this rank's share of step ``steps[i]``'s global batch (a pure function of seed and step).

    Returns uint8 images [b, N, 3, H, W], lidar2img [b, N, 4, 4], labels [b, X, Y, Z], mask [b, N] (True =
    present) with b = batch / world_size, and the step. The same object serves the in-loop path and the
    DataLoader workers, so both give the very same batches.
    """

    def __init__(self, ds: OccupancyDataset, steps: range, batch: int, ctx: distributed.Context,
                 probs: np.ndarray | None, n_cams: int, seed: int) -> None:
        if batch % ctx.world_size:
            raise ConfigError("batch_size", f"the global batch {batch} must divide into {ctx.world_size} ranks")
        self.ds, self.steps, self.batch, self.ctx = ds, steps, batch, ctx
        self.probs, self.n_cams, self.seed = probs, n_cams, seed
        self.local = batch // ctx.world_size

    def __len__(self) -> int:
        return len(self.steps)

    def __getitem__(self, i: int) -> dict:
        step = self.steps[i]
        lo, hi = self.ctx.rank * self.local, (self.ctx.rank + 1) * self.local
        idx = batch_indices(step, self.batch, len(self.ds), self.seed)[lo:hi]
        mask = view_masks(step, self.batch, self.n_cams, self.probs, self.seed)[lo:hi]
        samples = [self.ds[j] for j in idx]
        return {"step": step, "mask": mask, "images": torch.stack([s["images"] for s in samples]),
                "lidar2img": torch.stack([s["lidar2img"] for s in samples]),
                "labels": torch.stack([s["labels"] for s in samples])}


def batches(ds: OccupancyDataset, steps: range, opts: TrainOptions, ctx: distributed.Context, probs, n_cams: int,
            device: torch.device, workers: int):
    """The local batches of ``steps``: in the loop (``workers == 0``) or from a DataLoader."""
    items = StepBatches(ds, steps, opts.batch_size, ctx, probs, n_cams, opts.seed)
    if workers == 0:
        return (items[i] for i in range(len(items)))
    return iter(torch.utils.data.DataLoader(items, batch_size=None, shuffle=False, num_workers=workers,
                                            pin_memory=device.type == "cuda", persistent_workers=True,
                                            prefetch_factor=2))


def sample_losses(outs: dict, labels: torch.Tensor, weights: torch.Tensor | None) -> torch.Tensor:
    """The SurroundOcc loss of each sample [b] (means over samples split across ranks exactly).

    Averaged over the decoded copies of the batch (``outs["supervised"]``: the full and the masked views
    under the "both" recipe), so every recipe's loss has the scale of one copy's.
    """
    copies = outs["supervised"]
    return torch.stack([
        sum(occupancy_loss([o[i:i + 1].float() for o in c], labels[i:i + 1], weights)[0] for c in copies) / len(copies)
        for i in range(labels.shape[0])])


def _warm_start(model: M2Occ, opts: TrainOptions, ds: OccupancyDataset) -> InitReport:
    """``--init``: the init's matching tensors, then FMM prototypes it lacks per ``--fmm-init``."""
    if opts.fmm_init not in FMM_INITS:
        raise ConfigError("--fmm-init", f"must be one of {', '.join(FMM_INITS)}, got {opts.fmm_init!r}")
    report = load_matching(model, opts.init)
    if opts.fmm_init == "class-means" and report.fmm_prototypes == "zero":
        n = min(opts.fmm_init_scenes, len(ds))
        samples = [ds[i] for i in range(n)]
        batches = [{"images": normalize_sample(s)[None], "lidar2img": s["lidar2img"][None],
                    "labels": s["labels"][None]} for s in samples]
        report.fmm_prototypes = f"class-means ({fmm_class_means(model, batches)} scenes)"
    return report


def _init_record(out: Path) -> dict | None:
    """The init record of a resumed warm-started run (OUT/init.json), or None when it started fresh."""
    path = out / "init.json"
    if not path.is_file():
        return None
    d = json.loads(path.read_text())
    return InitReport(**d).summary()


def compile_parts(model: M2Occ) -> None:
    """``--compile``: torch.compile (inductor) the backbone, each volume encoder and the head, in place (the
    state dict keeps its names, so checkpoints and resumes are those of an eager run). Each compiles at its
    first call; a shape it has not seen (the backbone over another number of present views under the ``rvm``
    recipe) compiles again, dynamic from the second."""
    model.backbone.compile()
    for enc in model.encoders:
        enc.compile()
    model.head.compile()


@contextlib.contextmanager
def stop_signals() -> Iterator[list[int]]:
    """SIGTERM and SIGINT, while training, ask the run to stop after the step in progress (saved and resumable,
    as ``--max-minutes`` stops): the yielded list receives the signal. The first one restores the handlers that
    were there, so a second acts as it would have (Ctrl-C twice interrupts at once). Outside the main thread
    (no handlers can be set there) the list stays empty."""
    got: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield got
        return
    signals = (signal.SIGTERM, signal.SIGINT)
    before = {s: signal.getsignal(s) for s in signals}

    def restore() -> None:
        for s, h in before.items():
            signal.signal(s, h)

    def handler(signum: int, _frame: object) -> None:
        got.append(signum)
        restore()

    for s in signals:
        signal.signal(s, handler)
    try:
        yield got
    finally:
        restore()


def _autocast(device: torch.device, amp: str):
    if amp == "off":
        return contextlib.nullcontext()
    return torch.autocast(device_type=device.type, dtype=torch.bfloat16 if amp == "bf16" else torch.float16)


def train(opts: TrainOptions) -> Path:
    if opts.amp not in AMP_MODES:
        raise ConfigError("amp", f"must be one of {', '.join(AMP_MODES)}, got {opts.amp!r}")
    ctx = distributed.context()
    device = distributed.device_for(opts.device, ctx)
    if opts.threads:
        torch.set_num_threads(opts.threads)
    if device.type == "cuda":
        torch.backends.cudnn.benchmark = True  # fixed input sizes: let cuDNN pick its fastest kernels once
    workers = opts.workers if opts.workers >= 0 else (4 if device.type == "cuda" else 0)
    distributed.init(ctx, device)
    try:
        with stop_signals() as signalled:
            return _train(opts, ctx, device, workers, signalled)
    finally:
        distributed.shutdown(ctx)


@dataclass
class Stepper:
    """What a training step needs besides its batch: built once per run (``m2occ train``), and by the GPU check and
    the training benchmark, so that they measure the step that trains."""

    net: torch.nn.Module  # the model, or its DistributedDataParallel wrapper
    model: M2Occ
    opt: torch.optim.Optimizer  # make_optimizer's
    scaler: torch.amp.GradScaler  # enabled for fp16 only
    recipe: str  # RECIPES
    weights: torch.Tensor | None  # class weights of the occupancy loss (--class-weights)
    clip: float  # gradient norm clip
    amp: str  # AMP_MODES
    device: torch.device

    @staticmethod
    def for_model(model: M2Occ, opts: TrainOptions, device: torch.device, recipe: str | None = None) -> Stepper:
        """A one-process stepper of ``opts``' optimiser, clip and precision (the run builds its own: DDP, resume)."""
        return Stepper(model, model, make_optimizer(model, opts), torch.amp.GradScaler(device.type, enabled=opts.amp == "fp16"),
                       recipe or opts.recipe, None, opts.clip, opts.amp, device)


def training_step(st: Stepper, images: torch.Tensor, lidar2img: torch.Tensor, labels: torch.Tensor,
                  mask: torch.Tensor, slots: int = 0) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The one training step: forward under autocast, the SurroundOcc losses + the MMR loss, backward, clip, AdamW.

    On the device: images normalised [B, N, 3, H, W], lidar2img [B, N, 4, 4], labels uint8 [B, X, Y, Z], mask [B, N]
    bool (True = present); ``slots`` as ``M2Occ.forward``'s (--compile). Returns (loss, occupancy loss, MMR loss) of
    the batch, before the update. The learning rate is the caller's (``lr_factor`` per step).
    """
    assert images.dim() == 5 and mask.shape == images.shape[:2], f"images {tuple(images.shape)} mask {tuple(mask.shape)}"
    with _autocast(st.device, st.amp):
        outs = st.net(images, lidar2img, mask, labels=labels, recipe=st.recipe, slots=slots)
    occ = sample_losses(outs, labels, st.weights).mean()
    mmr = outs["mmr_loss_per_sample"].float().mean() * st.model.cfg.mmr.loss_weight
    loss = occ + mmr
    st.opt.zero_grad(set_to_none=True)
    st.scaler.scale(loss).backward()
    st.scaler.unscale_(st.opt)
    torch.nn.utils.clip_grad_norm_(st.model.parameters(), st.clip)
    st.scaler.step(st.opt)
    st.scaler.update()
    return loss, occ, mmr


@dataclass
class _Run:
    """A run as ``_start_run`` sets it up: the data, the model and optimiser (resumed or warm-started), where it is."""

    cfg: ModelConfig
    ds: OccupancyDataset
    model: M2Occ
    opt: torch.optim.AdamW
    probs: np.ndarray | None  # the RVM distribution (None: full views only)
    recipe: str
    weights: torch.Tensor | None
    step: int
    elapsed: float
    init_record: dict | None
    out: Path
    data: Path


def _start_run(opts: TrainOptions, ctx: distributed.Context, device: torch.device, workers: int) -> _Run:
    cfg: ModelConfig = variant_config(get_config(opts.config), opts.variant)
    if opts.mmr_strip_skip:
        cfg = dataclasses.replace(cfg, mmr=dataclasses.replace(cfg.mmr, strip_skip=True))
    out = Path(opts.out)
    data = Path(opts.data)
    infos = load_infos(data / f"infos_{opts.split}.pkl", data)
    ds = OccupancyDataset(infos, cfg, cache=workers == 0)  # workers load (and decode) each time
    torch.manual_seed(opts.seed)
    model = M2Occ(cfg)
    opt = make_optimizer(model, opts)
    probs = None if opts.variant == "baseline" else parse_rvm(opts.rvm, len(cfg.camera_names))
    if opts.recipe not in RECIPES:
        raise ConfigError("recipe", f"must be one of {', '.join(RECIPES)}, got {opts.recipe!r}")
    recipe = "rvm" if probs is None else opts.recipe  # without masking every recipe is plain full-view training
    weights = class_weights_from_counts(label_counts(ds)).to(device) if opts.class_weights else None
    step, elapsed = 0, 0.0
    resuming = (out / "state.json").is_file()
    # A warm start is checked (and refused) before the run writes anything; a resumed run's weights come from
    # its own state, and its init record from OUT/init.json.
    init = _warm_start(model, opts, ds) if opts.init and not resuming else None
    if ctx.is_main:
        out.mkdir(parents=True, exist_ok=True)
        if init is not None:
            atomic_write_json(out / "init.json", init.to_json(), indent=1)
            for line in init.lines():
                print(line, flush=True)
    init_record = init.summary() if init is not None else _init_record(out)
    if resuming:
        step, elapsed = _load_state(out, model, opt, opts.amp)
    model.to(device)
    for st in opt.state.values():  # optimiser moments follow the parameters to the device
        for k, v in st.items():
            if torch.is_tensor(v) and k != "step":
                st[k] = v.to(device)
    return _Run(cfg, ds, model, opt, probs, recipe, weights, step, elapsed, init_record, out, data)


LOSS_FIELDS = ["step", "lr", "loss", "occ", "mmr", "seconds"]


def _open_loss_log(csv_path: Path, step: int):
    """OUT/losses.csv for appending (rank 0): new, or cut back to the resumed ``step`` (rows after the last save)."""
    if step == 0 or not csv_path.is_file():
        with open(csv_path, "w", newline="") as f:
            csv.writer(f).writerow(LOSS_FIELDS)
    else:
        with open(csv_path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if int(r["step"]) <= step]
        with open(csv_path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=LOSS_FIELDS)
            w.writeheader()
            w.writerows(rows)
    return open(csv_path, "a", newline="")  # noqa: SIM115 - closed by _train when the run ends


def _train(opts: TrainOptions, ctx: distributed.Context, device: torch.device, workers: int,
           signalled: list[int]) -> Path:
    run = _start_run(opts, ctx, device, workers)
    cfg, model, step = run.cfg, run.model, run.step
    if opts.compile:
        compile_parts(model)
    slots = 0  # --compile: the lifting's camera slots, the most any batch so far needs (never fewer: no recompile)
    net = model
    if ctx.distributed:
        net = torch.nn.parallel.DistributedDataParallel(
            model, device_ids=[device] if device.type == "cuda" else None, broadcast_buffers=False,
            find_unused_parameters=cfg.use_mmr)  # MMR idles on a rank whose local batch masks no view
    st = Stepper(net, model, run.opt, torch.amp.GradScaler(device.type, enabled=opts.amp == "fp16"), run.recipe,
                 run.weights, opts.clip, opts.amp, device)
    csv_path = run.out / "losses.csv"
    log_f = _open_loss_log(csv_path, step) if ctx.is_main else None
    writer = csv.writer(log_f) if log_f is not None else None
    model.train()
    bar = tqdm(total=opts.steps, initial=step, desc=f"train {opts.variant}", unit="step",
               disable=not (opts.progress and ctx.is_main))
    t_start = time.perf_counter() - run.elapsed
    stopped_early = False
    try:
        for item in batches(run.ds, range(step, opts.steps), opts, ctx, run.probs, len(cfg.camera_names), device,
                            workers):
            over = bool(signalled) or (bool(opts.max_minutes) and time.perf_counter() - t_start > opts.max_minutes * 60)
            if distributed.mean([float(over)], ctx, device)[0] > 0:  # every rank stops at the same step
                stopped_early = True
                if signalled and ctx.is_main:
                    print(f"{signal.Signals(signalled[0]).name}: stopping at step {step}, saving it; rerun to continue",
                          flush=True)
                break
            f = lr_factor(step, opts.steps, opts.warmup)
            for g in run.opt.param_groups:
                g["lr"] = g["base_lr"] * f
            if opts.compile:
                # on the host copy: voxel_centers are built on the CPU, and a GPU run would sync here anyway
                slots = max(slots, views_per_voxel(cfg.pc_range, cfg.volume_sizes, item["lidar2img"], cfg.image_size))
            losses = training_step(st, normalize_sample(item, device),
                                   item["lidar2img"].to(device, non_blocking=True),
                                   item["labels"].to(device, non_blocking=True), item["mask"].to(device), slots)
            step += 1
            lv, ov, mv = distributed.mean([x.item() for x in losses], ctx, device)
            if writer is not None:
                writer.writerow([step, f"{opts.lr * f:.3e}", f"{lv:.5f}", f"{ov:.5f}", f"{mv:.5f}",
                                 f"{time.perf_counter() - t_start:.1f}"])
                log_f.flush()
            bar.update()
            bar.set_postfix(loss=f"{lv:.3f}", mmr=f"{mv:.3f}")
            if step % opts.save_every == 0 and step < opts.steps and ctx.is_main:
                _save_state(run.out, model, run.opt, step, time.perf_counter() - t_start, opts.amp)
            if opts.keep_every and step % opts.keep_every == 0 and ctx.is_main:
                snapshot(model, run.out, opts, step)
    finally:
        bar.close()
        if log_f is not None:
            log_f.close()
    return _finish(opts, run, ctx, device, workers, step, time.perf_counter() - t_start, stopped_early)


def _finish(opts: TrainOptions, run: _Run, ctx: distributed.Context, device: torch.device, workers: int, step: int,
            wall: float, stopped_early: bool) -> Path:
    """Save the state and the weights with their training record (rank 0); every rank waits for it."""
    path = run.out / "model.safetensors"
    if ctx.is_main:
        csv_path = run.out / "losses.csv"
        _save_state(run.out, run.model, run.opt, step, wall, opts.amp)
        plot_losses(csv_path, run.out / "loss_curve.png")
        record = {
            "training": {
                "config": opts.config, "variant": opts.variant, "steps": step, "target_steps": opts.steps,
                "stopped_early": stopped_early, "batch_size": opts.batch_size, "lr": opts.lr,
                "backbone_lr_mult": opts.backbone_lr_mult, "rvm": opts.rvm if run.probs is not None else None,
                "recipe": run.recipe, "warmup": opts.warmup, "init": run.init_record,
                "mmr_strip_skip": opts.mmr_strip_skip, "compile": opts.compile,
                "data": recorded_path(run.data), "data_size": len(run.ds), "seed": opts.seed,
                "wall_time_s": round(wall, 1), "median_step_s": median_step_s(csv_path),
                "world_size": ctx.world_size, "device": device.type, "amp": opts.amp, "workers": workers,
                "hardware": f"{cpu_model() if device.type == 'cpu' else torch.cuda.get_device_name(device)}, "
                            f"{torch.get_num_threads()} torch threads"
                            f" x {ctx.world_size} process(es)",
            }
        }
        run.model.eval()
        checkpoint.save(run.model.cpu(), path, opts.variant, record)
    distributed.barrier(ctx)
    return path
