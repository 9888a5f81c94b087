"""MMR's reconstruction error split by region of the missing view.

For each val scene and each camera v, v is masked, the backbone runs on every view (the true features of v are the
target), and MMR reconstructs v from its neighbours' edge strips. Per FPN level, the squared error per feature
column is normalised by the variance of v's true features (as ``m2occ.model.network.mmr.mmr_loss``: 1.0 = no better than
the view's mean feature) and averaged over three regions of v's map:

* ``left`` / ``right``: the columns the left / right neighbour also sees (the strips MMR is given, their widths
  from the calibration: ``m2occ.model.network.rig.Rig.overlap_columns``, scaled to the level);
* ``interior``: the columns no other camera sees.

Beside MMR's error, ``copy``: the error of using the neighbour's strip itself as the reconstruction of those columns
(what the decoder starts from) — whether the strips carry the missing view's content at all. Also the share of the
view's columns the strips cover. Writes a JSON and a Markdown table, and a picture of one reconstructed coarse map
beside the real one (the first 3 principal components of the channels as RGB).

    .venv/bin/python scripts/mmr_regions.py --checkpoint model/checkpoints/m2occ-small.safetensors \\
        --data data-cache/synth2 --scenes 20 --out results/synth-small/mmr_regions

Over training steps (``--over-steps RUN``): every snapshot a run kept (``m2occ train --keep-every N``:
RUN/snapshots/step-*.safetensors) and its final weights, measured the same way; writes OUT/over_steps.json, .md
and .png: per step, the error in the strips and in the interior averaged over the six views, beside the copy's.
A step already in OUT/over_steps.json is kept, not measured again, so a run that moves between machines (its
snapshots left behind, ``train_shipped.sh``'s PARK) is measured snapshot by snapshot as it goes.

    .venv/bin/python scripts/mmr_regions.py --over-steps runs/warm2400-mmr-both-skip \\
        --data data-cache/synth2 --scenes 20 --out results/synth-small/mmr_regions/warm2400-mmr-both-skip
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_images
from m2occ.model.data.provenance import recorded_path
from m2occ.model.inference import checkpoint
from m2occ.model.network.m2occ import neighbour_table

REPO = Path(__file__).resolve().parents[1]

REGIONS = ("left", "interior", "right")


def column_errors(recon: torch.Tensor, true: torch.Tensor) -> torch.Tensor:
    """recon, true [C, h, w] -> normalised squared error per column [w]."""
    var = true.var().clamp(min=1e-6)
    return (recon - true).pow(2).mean(dim=(0, 1)) / var


def region_means(err: torch.Tensor, wl: int, wr: int) -> dict[str, float]:
    """Mean of per-column errors ``err`` [w] over the left strip (wl columns), the right strip and the rest."""
    w = err.numel()
    out = {"left": float(err[:wl].mean()) if wl else float("nan"),
           "right": float(err[w - wr:].mean()) if wr else float("nan"),
           "interior": float(err[wl:w - wr].mean())}
    return out


@torch.no_grad()
def measure(ckpt: str, data: str, scenes: int) -> tuple[dict, dict]:
    loaded = checkpoint.load(ckpt)
    model, cfg = loaded.model, loaded.config
    if model.mmr is None:
        raise SystemExit(f"{ckpt}: variant {loaded.variant} has no MMR")
    infos = load_infos(Path(data) / "infos_val.pkl", data)[:scenes]
    ds = OccupancyDataset(infos, cfg)
    cams = list(cfg.camera_names)
    n = len(cams)
    strides = list(cfg.fpn_strides)
    coarse = strides[-1]
    acc: dict[str, dict[str, list[float]]] = {c: {f"{k}_{r}": [] for k in ("mmr", "copy") for r in REGIONS}
                                              for c in cams}
    share: dict[str, float] = {}
    picture = None
    for i in range(len(ds)):
        sample = ds[i]
        images = normalize_images(sample["images"]).unsqueeze(0)
        l2i = sample["lidar2img"]
        feats = [f.view(1, n, *f.shape[1:]) for f in model.backbone(images.flatten(0, 1))]
        table = neighbour_table(l2i, cfg.image_size, coarse)
        for v, cam in enumerate(cams):
            present = torch.ones(1, n, dtype=torch.bool)
            present[0, v] = False
            masked = [f.clone() for f in feats]
            for f in masked:
                f[0, v] = 0
            _, _, flat, recons = model.mmr(masked, present, [table])
            assert flat.tolist() == [v]
            wl_c, wr_c = table.w_left[v], table.w_right[v]
            for level, (r, f) in enumerate(zip(recons, feats, strict=True)):
                scale = coarse // strides[level]
                wl, wr = wl_c * scale, wr_c * scale
                true = f[0, v]
                err = column_errors(r[0], true)
                for reg, x in region_means(err, wl, wr).items():
                    acc[cam][f"mmr_{reg}"].append(x)
                # the neighbours' strips themselves as the reconstruction of the overlap columns
                copy = torch.zeros_like(true)
                left, right = f[0, table.left[v]], f[0, table.right[v]]
                w = true.shape[-1]
                if wl:
                    copy[..., :wl] = left[..., w - wl:]
                if wr:
                    copy[..., w - wr:] = right[..., :wr]
                cerr = column_errors(copy, true)
                reg = region_means(cerr, wl, wr)
                acc[cam]["copy_left"].append(reg["left"])
                acc[cam]["copy_right"].append(reg["right"])
                acc[cam]["copy_interior"].append(float("nan"))
                if level == len(strides) - 1:
                    share[cam] = (wl + wr) / w
            if picture is None and cam == "CAM_BACK":
                picture = (feats[-1][0, v].clone(), recons[-1][0].clone(), wl_c, wr_c)
    table_out = {cam: {k: float(np.nanmean(vals)) if not all(np.isnan(vals)) else None for k, vals in d.items()}
                 | {"strip_share": share[cam]} for cam, d in acc.items()}
    return {"checkpoint": recorded_path(ckpt), "sha256": loaded.sha256, "variant": loaded.variant, "scenes": len(ds),
            "levels": strides, "per_camera": table_out}, {"picture": picture}


def pca_rgb(maps: list[torch.Tensor]) -> list[np.ndarray]:
    """[C, h, w] maps -> RGB [h, w, 3] from the first 3 principal components of their channels (shared basis)."""
    x = torch.cat([m.flatten(1).T for m in maps])  # [sum h*w, C]
    mean = x.mean(0)
    _, _, vt = torch.linalg.svd(x - mean, full_matrices=False)
    out = []
    proj_all = (x - mean) @ vt[:3].T
    lo, hi = proj_all.min(0).values, proj_all.max(0).values
    for m in maps:
        p = ((m.flatten(1).T - mean) @ vt[:3].T - lo) / (hi - lo).clamp(min=1e-6)
        out.append(p.reshape(m.shape[1], m.shape[2], 3).clamp(0, 1).numpy())
    return out


def summary(res: dict) -> dict[str, float]:
    """One checkpoint's measurement averaged over the views: MMR's error in the strips (left and right pooled) and
    in the interior, and the copy's in the strips."""
    def mean(keys: tuple[str, ...]) -> float:
        vals = [d[k] for d in res["per_camera"].values() for k in keys if d[k] is not None]
        return float(np.mean(vals))

    return {"mmr_strips": mean(("mmr_left", "mmr_right")), "mmr_interior": mean(("mmr_interior",)),
            "copy_strips": mean(("copy_left", "copy_right"))}


def over_steps(run: Path, data: str, scenes: int, out: Path) -> None:
    """``--over-steps``: the run's snapshots and final weights, one row per training step (module docstring).

    Rows already in OUT/over_steps.json for this run (by name) and scene count are kept and their steps not
    measured again unless a snapshot of that step is here with another file (its sha256 differs): a long run
    spans machines, and a snapshot measured on one need not travel to the next."""
    ckpts = sorted((run / "snapshots").glob("step-*.safetensors"))
    if (run / "model.safetensors").is_file():
        ckpts.append(run / "model.safetensors")
    rows: dict[int, dict] = {}
    known = out / "over_steps.json"
    if known.is_file():
        prev = json.loads(known.read_text())
        if Path(prev["run"]).name == run.name and prev["scenes"] == scenes:
            rows = {int(k): v for k, v in prev["steps"].items()}
    if not ckpts and not rows:
        raise SystemExit(f"{run}: no snapshots/step-*.safetensors nor model.safetensors (train with --keep-every)")
    for ckpt in ckpts:
        step = int(checkpoint.read_sidecar(ckpt)["training"]["steps"])
        sha = checkpoint.sha256_file(ckpt)
        final = ckpt.name == "model.safetensors"  # its file differs from the snapshot of the same step (sidecar)
        if step in rows and (final or rows[step].get("sha256") in (sha, None)):
            continue  # measured before, or as the snapshot of the run's last step
        rows[step] = {**summary(measure(str(ckpt), data, scenes)[0]), "sha256": sha}
        print(f"step {step}: " + ", ".join(f"{k} {v:.3f}" for k, v in rows[step].items() if k != "sha256"), flush=True)
    out.mkdir(parents=True, exist_ok=True)
    (out / "over_steps.json").write_text(json.dumps({"run": run.name, "scenes": scenes,
                                                    "steps": {str(k): v for k, v in sorted(rows.items())}}, indent=1))
    lines = [f"MMR's normalised error over training ({run.name}, {scenes} val scenes, the six views averaged, FPN levels "
             "averaged; `copy` = the neighbours' strips themselves).", "",
             "| step | MMR strips | MMR interior | copy strips |", "|---|---|---|---|"]
    lines += [f"| {step} | {r['mmr_strips']:.3f} | {r['mmr_interior']:.3f} | {r['copy_strips']:.3f} |"
              for step, r in sorted(rows.items())]
    (out / "over_steps.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = sorted(rows)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for key, label in (("mmr_strips", "MMR, overlap strips"), ("mmr_interior", "MMR, interior"),
                       ("copy_strips", "copy of the strips")):
        ax.plot(steps, [rows[s][key] for s in steps], marker="o", label=label)
    ax.axhline(0.5, color="grey", ls=":", lw=1)
    ax.set_xlabel("training step")
    ax.set_ylabel("normalised error (1 = the view's mean)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(run.name, fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "over_steps.png", dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=str(REPO / "model" / "checkpoints" / "m2occ-small.safetensors"))
    ap.add_argument("--over-steps", metavar="RUN", help="measure every snapshot of this run folder instead")
    ap.add_argument("--data", default="data-cache/synth2")
    ap.add_argument("--scenes", type=int, default=20)
    ap.add_argument("--out", default="results/synth-small/mmr_regions")
    args = ap.parse_args()
    torch.set_num_threads(1)
    if args.over_steps:
        over_steps(Path(args.over_steps), args.data, args.scenes, Path(args.out))
        return
    res, extra = measure(args.checkpoint, args.data, args.scenes)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "regions.json").write_text(json.dumps(res, indent=1))
    lines = [f"MMR's normalised error by region of the missing view ({res['variant']}, sha256 {res['sha256'][:12]}, "
             f"{res['scenes']} val scenes, averaged over FPN levels {res['levels']}); `copy` = the neighbour's strip "
             "itself as the reconstruction of those columns.", "",
             "| missing view | strips' share of columns | MMR left strip | MMR interior | MMR right strip | "
             "copy left | copy right |", "|---|---|---|---|---|---|---|"]

    def f(x: float | None) -> str:
        return "–" if x is None else f"{x:.3f}"

    for cam, d in res["per_camera"].items():
        lines.append(f"| {cam} | {d['strip_share']:.0%} | {f(d['mmr_left'])} | {f(d['mmr_interior'])} | "
                     f"{f(d['mmr_right'])} | {f(d['copy_left'])} | {f(d['copy_right'])} |")
    (out / "regions.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if extra["picture"] is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        true, recon, wl, wr = extra["picture"]
        rgb = pca_rgb([true, recon])
        fig, axes = plt.subplots(1, 2, figsize=(9, 3))
        for ax, img, title in zip(axes, rgb, ("CAM_BACK: real features (coarse level)", "MMR's reconstruction"),
                                  strict=True):
            ax.imshow(img, interpolation="nearest")
            ax.set_title(title, fontsize=9)
            w = img.shape[1]
            for x in ([wl - 0.5] if wl else []) + ([w - wr - 0.5] if wr else []):
                ax.axvline(x, color="white", lw=1, ls="--")
            ax.set_xticks([])
            ax.set_yticks([])
        fig.suptitle("dashed: the neighbours' overlap strips (left | interior | right); PCA of the channels as RGB",
                     fontsize=8)
        fig.tight_layout()
        fig.savefig(out / "cam_back_features.png", dpi=110)
        print(f"wrote {out}/regions.json, regions.md, cam_back_features.png")


if __name__ == "__main__":
    main()
