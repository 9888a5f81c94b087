"""The missing-view evaluation protocol of the paper (§IV), and its tables and plot.

Settings: ``full``; ``missing:<CAM>`` for each camera (single missing view); ``dropout:<k>`` for
k = 1..5 random missing views, the k views of sample i drawn from ``default_rng([k, i, seed])`` so
every model sees the same masks; and ``dropout:<N>`` (N = 6 on nuScenes), every camera missing:
what the learned prior alone gets, the floor every other number should be read against (the
service refuses such a frame; this is an evaluation setting only). Protocols: ``full`` (just full),
``single`` (full + each camera), ``dropout`` (full + k = 1..5 + N), ``paper`` (all of them),
``ablation`` (full, missing:CAM_BACK, dropout:3 and dropout:N: the settings of the ablation table).

``m2occ eval --checkpoint C --data D --protocol P --out DIR`` writes DIR/results.json (docs/architecture.md,
"Stable Python and CLI surface"),
DIR/results.md (the paper's Table I layout: IoU, mIoU and the 16 per-class IoUs per setting),
DIR/results.csv and DIR/iou_vs_missing.png (IoU and mIoU against the number of missing views, one
line per variant, for this run and any ``--compare`` result folders).

The backbone features of a sample's present views do not depend on which other views are missing,
so each sample runs the backbone once on all its views and every setting reuses them; the rest of
the network runs per setting. This gives exactly the numbers of running each setting on its own.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from m2occ.model.data.atomic import atomic_write_text
from m2occ.model.data.nuscenes import OccupancyDataset, SampleInfo, load_infos, normalize_sample
from m2occ.model.data.provenance import recorded_path
from m2occ.model.errors import ConfigError
from m2occ.model.inference import checkpoint
from m2occ.model.inference.autoselect import make_runtime
from m2occ.model.inference.capabilities import resolve_precision
from m2occ.model.inference.checkpoint import int8_for, load_accuracy
from m2occ.model.inference.runtime import Runtime
from m2occ.model.jobs import distributed
from m2occ.model.network.config import CLASS_NAMES, PROTOCOLS, ModelConfig
from m2occ.model.network.m2occ import M2Occ
from m2occ.model.network.metrics import OccupancyMetrics

PAPER_ORDER = ("full", "missing", "dropout")


@dataclass(frozen=True)
class Setting:
    """One evaluation setting; its name is what tables, plots and output folders show. The constructors below are
    the one place a setting's name is written, ``from_dict`` the one place one is read back."""

    name: str
    kind: str  # "full" | "missing" | "dropout" | "drop" (a fixed set of cameras, m2occ score --drop A,B)
    camera: str | None = None  # "missing": the camera
    k: int = 0  # "dropout": how many random views; "drop": how many cameras
    cameras: tuple[str, ...] = ()  # "drop": the cameras missing in every sample

    @staticmethod
    def full() -> Setting:
        return Setting("full", "full")

    @staticmethod
    def missing(camera: str) -> Setting:
        return Setting(f"missing:{camera}", "missing", camera=camera)

    @staticmethod
    def dropout(k: int) -> Setting:
        return Setting(f"dropout:{k}", "dropout", k=k)

    @staticmethod
    def drop(cameras: list[str] | tuple[str, ...]) -> Setting:
        return Setting("drop:" + "+".join(cameras), "drop", k=len(cameras), cameras=tuple(cameras))

    @staticmethod
    def from_dict(d: dict) -> Setting:
        """A setting as a shard's index stores it (its fields); an index written before ``cameras`` existed names
        a drop's cameras in its name only."""
        cameras = tuple(d.get("cameras") or (d["name"].split(":", 1)[1].split("+") if d["kind"] == "drop" else ()))
        return Setting(d["name"], d["kind"], d.get("camera"), int(d.get("k", 0)), cameras)

    @property
    def named_missing(self) -> list[str]:
        """The cameras the setting itself takes away ([] for full views and random dropout)."""
        return [self.camera] if self.kind == "missing" else list(self.cameras)


def settings_for(protocol: str, cameras: list[str]) -> list[Setting]:
    if protocol not in PROTOCOLS:
        raise ConfigError("protocol", f"unknown protocol {protocol!r}; choose one of {list(PROTOCOLS)}")
    out = [Setting.full()]
    if protocol == "ablation":
        back = "CAM_BACK" if "CAM_BACK" in cameras else cameras[len(cameras) // 2]
        return out + [Setting.missing(back), Setting.dropout(3), Setting.dropout(len(cameras))]
    if protocol in ("paper", "single"):
        out += [Setting.missing(c) for c in cameras]
    if protocol in ("paper", "dropout"):
        out += [Setting.dropout(k) for k in range(1, min(5, len(cameras) - 1) + 1)]
        out.append(Setting.dropout(len(cameras)))
    return out


def setting_mask(setting: Setting, cameras: list[str], sample_index: int, seed: int = 0) -> torch.Tensor:
    """[N] bool, True = present, for one sample under one setting (deterministic)."""
    mask = torch.ones(len(cameras), dtype=torch.bool)
    if setting.kind in ("missing", "drop"):
        for c in setting.named_missing:
            mask[cameras.index(c)] = False
    elif setting.kind == "dropout":
        rng = np.random.default_rng([setting.k, sample_index, seed])
        mask[torch.from_numpy(rng.permutation(len(cameras))[: setting.k])] = False
    return mask


def masked_samples(ds: OccupancyDataset, settings: list[Setting], seed: int = 0, desc: str = "eval",
                   progress: bool = True) -> Iterator[tuple[int, dict, list[torch.Tensor]]]:
    """The one evaluation loop (``m2occ eval``, ``m2occ accuracy``, the scripts): each sample ``i`` of ``ds`` (with
    its labels: a sample without any is refused by name) and its view mask [N] under each setting."""
    cams = list(ds.cfg.camera_names)
    for i in tqdm(range(len(ds)), desc=desc, unit="sample", disable=not progress):
        sample = ds[i]
        if "labels" not in sample:
            raise ConfigError("data", f"sample {sample['token']} has no occupancy labels to evaluate against")
        yield i, sample, [setting_mask(s, cams, i, seed) for s in settings]


@torch.inference_mode()
def predict_settings_full(
    model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, masks: list[torch.Tensor]
) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """(labels [X, Y, Z] uint8, reconstructed [N] bool) for one sample under each view mask [N].

    images [N, 3, H, W] normalised; lidar2img [N, 4, 4]. Runs the backbone once on all views and
    reuses its output (a view's features depend on that view's pixels alone). The inputs go to the
    model's device; the results come back on the CPU.
    """
    device = next(model.parameters()).device
    images, lidar2img = images.to(device), lidar2img.to(device)
    feats_all = [f.unsqueeze(0) for f in model.backbone(images)]  # per level [1, N, C, h, w]
    outs = []
    for m in masks:
        out = model(images.unsqueeze(0), lidar2img.unsqueeze(0), m.to(device).unsqueeze(0), features=feats_all)
        outs.append((out["logits"][0].argmax(0).to(torch.uint8).cpu(), out["reconstructed"][0].cpu()))
    return outs


def predict_settings(
    model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, masks: list[torch.Tensor]
) -> list[torch.Tensor]:
    """Labels [X, Y, Z] uint8 for one sample under each view mask [N] (``predict_settings_full`` without views)."""
    return [labels for labels, _ in predict_settings_full(model, images, lidar2img, masks)]


def predict_settings_runtime(
    rt: Runtime, images: torch.Tensor, lidar2img: torch.Tensor, masks: list[torch.Tensor],
    extent: torch.Tensor | None = None
) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """``predict_settings_full`` through a ``m2occ.model.inference.runtime`` runtime (each mask a whole forward pass).

    images uint8 [N, 3, H, W]; lidar2img [N, 4, 4]; masks [N] bool each; extent [N, 2] where the config pads.
    """
    outs = []
    for m in masks:
        out = rt.run(images.unsqueeze(0), lidar2img.unsqueeze(0), m.unsqueeze(0), False, extent)
        outs.append((out.labels, torch.tensor(out.reconstructed)))
    return outs


SamplePredict = Callable[[dict, list[torch.Tensor]], list[tuple[torch.Tensor, torch.Tensor]]]


def sample_predictor(
    loaded: checkpoint.LoadedCheckpoint, device: str, runtime: str = "eager", precision: str = "fp32",
    int8_ir: Path | None = None,
) -> tuple[SamplePredict, str, str]:
    """((sample, masks) -> (labels [X, Y, Z] uint8, reconstructed [N] bool) per mask, runtime, precision).

    ``device`` as ``m2occ.model.jobs.distributed.DEVICES``. fp32 eager shares one backbone pass across a sample's masks
    (``predict_settings_full``); any other runtime or precision runs each mask through ``m2occ.model.inference.runtime``
    (what the service would serve; "auto" measures as ``m2occ serve`` does, within the checkpoint's accuracy
    record). ``int8_ir``: the quantised graph (default: the one beside the checkpoint, if any).
    """
    dev = distributed.device_for(device, distributed.Context())
    model = loaded.model.to(dev).eval()
    resolve_precision(precision)  # a bad name is refused here, before any model work
    if (runtime, precision) == ("eager", "fp32"):
        return (lambda sample, masks: predict_settings_full(model, normalize_sample(sample),
                                                            sample["lidar2img"], masks)), "eager", "fp32"
    int8 = int8_ir if int8_ir is not None else int8_for(loaded.path, loaded.sha256)
    rt, _ = make_runtime(model, dev, runtime, precision, int8_ir=int8,
                         accuracy=load_accuracy(loaded.path, loaded.sha256), sha256=loaded.sha256,
                         wait_specialised=True)  # the graphs the service serves once it has specialised
    return ((lambda sample, masks: predict_settings_runtime(rt, sample["images"], sample["lidar2img"], masks,
                                                            sample.get("extent"))),
            rt.name, rt.precision)


def check_scenes(cfg: ModelConfig, data: Path, split: str, limit: int) -> tuple[list[dict], list[torch.Tensor]]:
    """The first ``limit`` samples of ``data``'s ``split`` and the ablation protocol's view masks [N] (of sample 0):
    what an exported or quantised graph is checked against eager on."""
    ds = OccupancyDataset(load_infos(data / f"infos_{split}.pkl", data)[:limit], cfg)
    cams = list(cfg.camera_names)
    return [ds[i] for i in range(len(ds))], [setting_mask(s, cams, 0) for s in settings_for("ablation", cams)]


def strip_grids(info: SampleInfo, checkpoints: list[Path], missing: set[str]) -> list[tuple[str, np.ndarray]]:
    """(caption, labels [X, Y, Z]) for a comparison strip of one sample: its ground truth (where it has labels),
    then each checkpoint's prediction (fp32 eager) with ``missing`` cameras taken away."""
    grids = []
    for ck in checkpoints:
        loaded = checkpoint.load(ck)
        sample = OccupancyDataset([info], loaded.config)[0]
        if not grids and "labels" in sample:
            grids.append(("ground truth", sample["labels"].numpy()))
        mask = torch.tensor([c not in missing for c in loaded.config.camera_names])
        pred = predict_settings(loaded.model, normalize_sample(sample), sample["lidar2img"], [mask])[0]
        grids.append((loaded.variant + (f" ({', '.join(sorted(missing))} missing)" if missing else ""), pred.numpy()))
    return grids


def evaluate(
    ckpt_path: str | Path,
    data: str | Path,
    protocol: str = "paper",
    split: str = "val",
    limit: int = 0,
    seed: int = 0,
    progress: bool = True,
    device: str = "auto",
    runtime: str = "eager",
    precision: str = "fp32",
) -> dict:
    """Run the protocol on ``device`` (``m2occ.model.jobs.distributed.DEVICES``) in ``runtime`` at ``precision``
    (``m2occ.model.inference.runtime``); returns the results dict of docs/architecture.md, "Stable Python and CLI
    surface" (with the runtime and precision)."""
    loaded = checkpoint.load(ckpt_path)
    cfg = loaded.config
    predict, runtime_used, precision_used = sample_predictor(loaded, device, runtime, precision)
    data = Path(data)
    infos = load_infos(data / f"infos_{split}.pkl", data)
    if limit:
        infos = infos[:limit]
    ds = OccupancyDataset(infos, cfg)
    settings = settings_for(protocol, list(cfg.camera_names))
    metrics = {s.name: OccupancyMetrics() for s in settings}
    for _, sample, masks in masked_samples(ds, settings, seed, f"eval {loaded.variant}", progress):
        for s, (p, _) in zip(settings, predict(sample, masks), strict=True):
            metrics[s.name].update(p, sample["labels"])
    res = results_dict(str(ckpt_path), str(data), loaded.variant, loaded.sha256, settings, metrics, cfg)
    res["runtime"], res["precision"] = runtime_used, precision_used
    return res


def results_dict(
    ckpt: str, data: str, variant: str, sha: str, settings: list[Setting], metrics: dict[str, OccupancyMetrics],
    cfg: ModelConfig,
) -> dict:
    rows = []
    for s in settings:
        r = metrics[s.name].compute()
        rows.append({"name": s.name, "missing": s.named_missing, "k": 1 if s.kind == "missing" else s.k, **r,
                     "counts": metrics[s.name].state()})
    return {"checkpoint": recorded_path(ckpt), "data": recorded_path(data), "variant": variant, "sha256": sha,
            "config": cfg.name,
            "grid": list(cfg.grid_size), "settings": rows}


def _fmt(x: float) -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2f}"


def write_reports(results: dict, out: str | Path, compare: list[dict] | None = None) -> list[str]:
    """results.json, results.md (Table I layout), results.csv and, where the settings make a curve (the full views
    or a ``dropout:k`` setting were scored), the IoU-vs-missing-views plot; returns the names written."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    clean = json.loads(json.dumps(results, allow_nan=True))
    atomic_write_text(out / "results.json", json.dumps(clean, indent=1, allow_nan=True) + "\n")
    classes = list(CLASS_NAMES[1:])
    header = ["setting", "IoU", "mIoU", *classes]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(header)
    for r in results["settings"]:
        w.writerow([r["name"], f"{r['iou']:.4f}", f"{r['miou']:.4f}", *[f"{r['per_class'][c]:.4f}" for c in classes]])
    atomic_write_text(out / "results.csv", buf.getvalue())
    lines = [f"# {results['variant']} on {results['data']}", "",
             f"checkpoint `{results['checkpoint']}` (sha256 {results['sha256'][:12]}…), grid {results['grid']}", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in results["settings"]:
        lines.append("| " + " | ".join([r["name"], _fmt(r["iou"]), _fmt(r["miou"]),
                                        *[_fmt(r["per_class"][c]) for c in classes]]) + " |")
    atomic_write_text(out / "results.md", "\n".join(lines) + "\n")
    written = ["results.json", "results.md", "results.csv"]
    curves = [r for r in [results, *(compare or [])] if curve(r)[0]]
    if curves:  # a --drop run (one named setting) has no k axis to draw
        plot_missing(out / "iou_vs_missing.png", curves)
        written.append("iou_vs_missing.png")
    return written


def curve(results: dict) -> tuple[list[int], list[float], list[float]]:
    """(k, IoU, mIoU) for k = 0 (``full``) and every ``dropout:k`` setting present (k = N: no camera at all);
    empty lists where neither was scored (``--drop`` names its cameras: no k axis)."""
    by = {r["name"]: r for r in results["settings"]}
    points = [by[name] for name in ["full", *(f"dropout:{k}" for k in range(1, 17))] if name in by]
    ks = [0 if r["name"] == "full" else int(r["name"].split(":")[1]) for r in points]
    return ks, [r["iou"] for r in points], [r["miou"] for r in points]


def plot_missing(path: Path, all_results: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for res in all_results:
        ks, ious, mious = curve(res)
        axes[0].plot(ks, ious, marker="o", label=res["variant"])
        axes[1].plot(ks, mious, marker="o", label=res["variant"])
    for ax, name in zip(axes, ("IoU", "mIoU"), strict=True):
        ax.set_xlabel("number of missing views k")
        ax.set_ylabel(f"{name} (%)")
        ax.grid(alpha=0.3)
        ax.legend()
        ax.set_title(f"{name} vs missing views")
    # once for both panels: one long label per panel overlaps its neighbour's
    fig.supxlabel("the last point of a curve: no camera at all (what the learned prior alone predicts)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
