"""Why can the baseline score more with no camera (``dropout:6``) than with one (``dropout:5``)? Measured by region.

For each val scene the protocol's ``dropout:5`` mask leaves one camera; its frustum splits the grid into the
voxels it sees and the rest. IoU / mIoU are computed for k = 5 and k = 6 on each region separately (ground
truth outside the region set to ignore). If the unseen region scores lower at k = 5 than with no camera at
all, the one camera's features change predictions far outside what it sees (the decoder mixes the volume:
3D convolutions and GroupNorm statistics over the whole grid), which is the effect behind the inversion.

    .venv/bin/python scripts/dropout_floor.py --checkpoint runs/warm600-baseline/model.safetensors \\
        --data data-cache/synth2 --scenes 50 --out results/synth-small/warm600/dropout_floor.md
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_images
from m2occ.model.evaluation.evaluate import Setting, masked_samples, predict_settings
from m2occ.model.inference import checkpoint
from m2occ.model.network.lifting import project_points, voxel_centers
from m2occ.model.network.metrics import OccupancyMetrics


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--scenes", type=int, default=50)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    torch.set_num_threads(2)
    loaded = checkpoint.load(args.checkpoint)
    cfg = loaded.config
    model = loaded.model.eval()
    data = Path(args.data)
    ds = OccupancyDataset(load_infos(data / "infos_val.pkl", data)[: args.scenes], cfg)
    k5, k6 = Setting.dropout(5), Setting.dropout(6)
    centers = voxel_centers(cfg.pc_range, cfg.grid_size)
    m = {(k, region): OccupancyMetrics() for k in (5, 6) for region in ("seen", "unseen", "all")}
    seen_share = []
    for _, s, masks in masked_samples(ds, [k5, k6], desc="dropout floor"):
        _, hit = project_points(centers, s["lidar2img"].unsqueeze(0), cfg.image_size)  # [1, N, V]
        seen = hit[0, masks[0]].any(0).view(cfg.grid_size)  # the one remaining camera's frustum
        seen_share.append(float(seen.float().mean()))
        preds = predict_settings(model, normalize_images(s["images"]), s["lidar2img"], masks)
        for k, pred in zip((5, 6), preds, strict=True):
            for region, keep in (("seen", seen), ("unseen", ~seen), ("all", torch.ones_like(seen))):
                gt = s["labels"].clone()
                gt[~keep] = 255
                m[(k, region)].update(pred, gt)
    res = {f"k{k}-{region}": v.compute() for (k, region), v in m.items()}
    lines = [f"# dropout:5 vs dropout:6 by region ({Path(args.checkpoint).parent.name}, {len(ds)} val scenes)", "",
             "The one camera `dropout:5` leaves sees "
             f"{100 * sum(seen_share) / len(seen_share):.0f} % of the grid's voxels on average "
             "(`scripts/dropout_floor.py`).", "",
             "| region | k = 5 IoU | k = 6 IoU | k = 5 mIoU | k = 6 mIoU |", "|---|---|---|---|---|"]
    for region in ("seen", "unseen", "all"):
        a, b = res[f"k5-{region}"], res[f"k6-{region}"]
        lines.append(f"| {region} by the remaining camera | {a['iou']:.2f} | {b['iou']:.2f} | {a['miou']:.2f} | "
                     f"{b['miou']:.2f} |")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n")
    out.with_suffix(".json").write_text(json.dumps({k: {"iou": v["iou"], "miou": v["miou"]} for k, v in res.items()},
                                                   indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
