"""How should the FMM prototypes of a warm-started M²-Occ start: at zero, or at the class means? Measured.

Loads the init (a trained baseline) into an ``mmr_fmm`` model twice: prototypes at zero (FMM is the
identity) and at the full-view class means of ``--fit`` training scenes (``m2occ.model.training.warm_start.fmm_class_means``).
Reports, for each, the SurroundOcc loss and IoU / mIoU (full view, eval mode) on ``--scenes`` val scenes,
i.e. where each start puts the run at step 0:

    .venv/bin/python scripts/fmm_init_check.py --init runs/init/surroundocc-small-1200.safetensors \\
        --data data-cache/synth2 --out results/synth-small/warm600/fmm_init.md
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_images
from m2occ.model.inference import checkpoint
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.losses import occupancy_loss
from m2occ.model.network.m2occ import M2Occ
from m2occ.model.network.metrics import OccupancyMetrics
from m2occ.model.training.warm_start import fmm_class_means, load_matching


def _batch(sample: dict) -> dict[str, torch.Tensor]:
    return {"images": normalize_images(sample["images"][None]), "lidar2img": sample["lidar2img"][None],
            "labels": sample["labels"][None]}


@torch.no_grad()
def _score(model: M2Occ, samples: list[dict]) -> dict[str, float]:
    model.eval()
    metrics, losses = OccupancyMetrics(), []
    for s in samples:
        b = _batch(s)
        mask = torch.ones(1, b["images"].shape[1], dtype=torch.bool)
        out = model(b["images"], b["lidar2img"], mask)
        losses.append(float(occupancy_loss([o.float() for o in out["aux_logits"]], b["labels"], None)[0]))
        metrics.update(out["logits"][0].argmax(0), s["labels"])
    r = metrics.compute()
    return {"loss": sum(losses) / len(losses), "iou": r["iou"], "miou": r["miou"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--init", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--fit", type=int, default=8, help="training scenes of the class-means pass")
    ap.add_argument("--scenes", type=int, default=32, help="val scenes scored")
    ap.add_argument("--out", required=True, help="Markdown report (a .json beside it)")
    args = ap.parse_args()
    torch.set_num_threads(2)
    cfg = variant_config(get_config(checkpoint.load(args.init).config.name), "mmr_fmm")  # FMM where training puts it
    data = Path(args.data)
    train = OccupancyDataset(load_infos(data / "infos_train.pkl", data)[: args.fit], cfg)
    val = OccupancyDataset(load_infos(data / "infos_val.pkl", data)[: args.scenes], cfg)
    val_samples = [val[i] for i in range(len(val))]
    rows = {}
    for start in ("zero", "class-means"):
        torch.manual_seed(0)
        model = M2Occ(cfg)
        load_matching(model, args.init)
        if start == "class-means":
            fmm_class_means(model, [_batch(train[i]) for i in range(len(train))])
        rows[start] = _score(model, val_samples)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    lines = [f"# FMM prototypes at the warm start: zero vs class means ({args.fit} training scenes)", "",
             f"Init `{args.init}` loaded into `mmr_fmm`; full view, eval mode, {len(val_samples)} val scenes "
             "(`scripts/fmm_init_check.py`). Zero prototypes make FMM the identity: that row is the init itself.",
             "", "| prototypes at step 0 | SurroundOcc loss | IoU | mIoU |", "|---|---|---|---|"]
    lines += [f"| {k} | {v['loss']:.4f} | {v['iou']:.2f} | {v['miou']:.2f} |" for k, v in rows.items()]
    out.write_text("\n".join(lines) + "\n")
    out.with_suffix(".json").write_text(json.dumps(rows, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
