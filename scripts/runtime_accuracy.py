"""The accuracy bound of every runtime x precision (issue 17): the paper protocol, each against fp32 eager.

For every val scene and every setting of ``m2occ eval --protocol paper`` the candidate runtimes and fp32
eager predict the same frame; reported per candidate: IoU and mIoU per setting, their largest difference
from fp32 eager over the settings (the bound: within 0.2), and the argmax agreement over all voxels of all
settings (the bound: >= 99.5 %). Writes OUT/accuracy.json and OUT/accuracy.md.

    .venv/bin/python scripts/runtime_accuracy.py [--checkpoint C] --data data-cache/synth2 --limit 40 \\
        --out results/runtimes [--candidates eager/bf16,compile/fp32,openvino/fp32,onnxruntime/fp32]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from model import checkpoint  # noqa: E402
from model.data.nuscenes import OccupancyDataset, load_infos  # noqa: E402
from model.evaluate import results_dict, sample_predictor, setting_mask, settings_for  # noqa: E402
from model.metrics import OccupancyMetrics  # noqa: E402
from model.predictor import default_checkpoint  # noqa: E402

DEFAULT = "eager/bf16,compile/fp32,compile/bf16,openvino/fp32,onnxruntime/fp32"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--data", required=True)
    ap.add_argument("--limit", type=int, default=40)
    ap.add_argument("--out", required=True)
    ap.add_argument("--candidates", default=DEFAULT, help=f"runtime/precision list (default {DEFAULT})")
    args = ap.parse_args()
    ck_path = Path(args.checkpoint) if args.checkpoint else default_checkpoint()
    loaded = checkpoint.load(ck_path)
    cfg = loaded.config
    infos = load_infos(Path(args.data) / "infos_val.pkl", Path(args.data))[: args.limit]
    ds = OccupancyDataset(infos, cfg)
    cams = list(cfg.camera_names)
    settings = settings_for("paper", cams)
    runs = {"eager/fp32": sample_predictor(loaded, "cpu", "eager", "fp32")[0]}
    for c in args.candidates.split(","):
        runtime, precision = c.split("/")
        runs[c] = sample_predictor(loaded, "cpu", runtime, precision)[0]
    metrics = {c: {s.name: OccupancyMetrics() for s in settings} for c in runs}
    equal = dict.fromkeys(runs, 0)
    total = 0
    for i in tqdm(range(len(ds)), desc="runtime accuracy", unit="scene"):
        sample = ds[i]
        masks = [setting_mask(s, cams, i) for s in settings]
        ref = None
        for c, predict in runs.items():
            preds = [labels for labels, _ in predict(sample, masks)]
            if ref is None:
                ref = preds
                total += sum(p.numel() for p in preds)
            equal[c] += sum(int((p == r).sum()) for p, r in zip(preds, ref, strict=True))
            for s, p in zip(settings, preds, strict=True):
                metrics[c][s.name].update(p, sample["labels"])
    rows = {}
    for c in runs:
        res = results_dict(str(ck_path), args.data, loaded.variant, loaded.sha256, settings, metrics[c], cfg)
        rows[c] = {"agreement": equal[c] / total, "settings": {r["name"]: {"iou": r["iou"], "miou": r["miou"]}
                                                                for r in res["settings"]}}
    base = rows["eager/fp32"]["settings"]
    for r in rows.values():
        r["max_abs_diou"] = max(abs(v["iou"] - base[k]["iou"]) for k, v in r["settings"].items())
        r["max_abs_dmiou"] = max(abs(v["miou"] - base[k]["miou"]) for k, v in r["settings"].items())
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "accuracy.json").write_text(json.dumps({"checkpoint": ck_path.name, "sha256": loaded.sha256,
                                                   "scenes": len(ds), "data": args.data, "rows": rows}, indent=1))
    lines = [f"# Accuracy of each runtime x precision against fp32 eager ({ck_path.name}, {len(ds)} val scenes of "
             f"`{args.data}`, paper protocol: {len(settings)} settings)", "",
             "Bound (issue 17): IoU and mIoU within 0.2 of fp32 eager in every setting, argmax agreement >= 99.5 %.",
             "", "| runtime/precision | argmax agreement | max abs dIoU | max abs dmIoU | full IoU / mIoU | "
             "missing:CAM_BACK IoU / mIoU | dropout:3 IoU / mIoU | within bound |", "|---|---|---|---|---|---|---|---|"]
    for c, r in rows.items():
        s = r["settings"]
        ok = r["agreement"] >= 0.995 and r["max_abs_diou"] <= 0.2 and r["max_abs_dmiou"] <= 0.2
        lines.append(f"| {c} | {100 * r['agreement']:.3f} % | {r['max_abs_diou']:.3f} | {r['max_abs_dmiou']:.3f} | "
                     f"{s['full']['iou']:.2f} / {s['full']['miou']:.2f} | {s['missing:CAM_BACK']['iou']:.2f} / "
                     f"{s['missing:CAM_BACK']['miou']:.2f} | {s['dropout:3']['iou']:.2f} / {s['dropout:3']['miou']:.2f}"
                     f" | {'yes' if ok else 'no'} |")
    (out / "accuracy.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    torch.set_num_threads(2)
    main()
