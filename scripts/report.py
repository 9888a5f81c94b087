"""Comparison tables (the paper's Tables I/II style) and the combined plot from results/synth-small/*/results.json.

    .venv/bin/python scripts/report.py results/synth-small        # writes results/synth-small/README.md + plot
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from model.config import CLASS_NAMES
from model.evaluate import plot_missing

CAMS = ["CAM_FRONT", "CAM_FRONT_RIGHT", "CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_LEFT", "CAM_BACK_RIGHT"]


def _f(x: float) -> str:
    return "—" if x != x else f"{x:.2f}"


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "results/synth-small")
    main_runs = {p.parent.name: json.loads(p.read_text()) for p in sorted(root.glob("*/results.json"))}
    abl = {p.parent.name: json.loads(p.read_text()) for p in sorted((root / "ablation").glob("*/results.json"))}
    lines = ["# Results on the synthetic benchmark (`small` config)", ""]
    if main_runs:
        lines += ["## IoU / mIoU per setting (Table I layout, transposed)", ""]
        names = [s["name"] for s in next(iter(main_runs.values()))["settings"]]
        lines.append("| setting | " + " | ".join(f"{v} IoU | {v} mIoU" for v in main_runs) + " |")
        lines.append("|---|" + "---|" * (2 * len(main_runs)))
        for n in names:
            cells = []
            for res in main_runs.values():
                r = next(s for s in res["settings"] if s["name"] == n)
                cells += [_f(r["iou"]), _f(r["miou"])]
            lines.append(f"| {n} | " + " | ".join(cells) + " |")
        lines += ["", "## Per-class IoU with CAM_BACK missing", ""]
        lines.append("| variant | " + " | ".join(CLASS_NAMES[1:]) + " |")
        lines.append("|---|" + "---|" * 16)
        for v, res in main_runs.items():
            r = next(s for s in res["settings"] if s["name"] == "missing:CAM_BACK")
            lines.append(f"| {v} | " + " | ".join(_f(r["per_class"][c]) for c in CLASS_NAMES[1:]) + " |")
        if "baseline" in main_runs and "mmr_fmm" in main_runs:
            b = {s["name"]: s for s in main_runs["baseline"]["settings"]}
            m = {s["name"]: s for s in main_runs["mmr_fmm"]["settings"]}
            lost = b["full"]["iou"] - b["missing:CAM_BACK"]["iou"]
            rec = (m["missing:CAM_BACK"]["iou"] - b["missing:CAM_BACK"]["iou"]) / lost if lost > 0 else float("nan")
            lost_m = b["full"]["miou"] - b["missing:CAM_BACK"]["miou"]
            rec_m = (m["missing:CAM_BACK"]["miou"] - b["missing:CAM_BACK"]["miou"]) / lost_m if lost_m > 0 else float("nan")
            lines += ["", "## Targets", "",
                      f"* CAM_BACK missing, IoU: baseline loses {lost:.2f} points; M²-Occ recovers {100 * rec:.0f} % of them "
                      "(target ≥ 60 %; the paper: 58 % on nuScenes).",
                      f"* CAM_BACK missing, mIoU: baseline loses {lost_m:.2f} points; M²-Occ recovers {100 * rec_m:.0f} % of "
                      "them.",
                      f"* Full view: M²-Occ {m['full']['iou']:.2f} vs baseline {b['full']['iou']:.2f} IoU "
                      f"(Δ {m['full']['iou'] - b['full']['iou']:+.2f}; target within 0.5).",
                      "* Advantage by k (IoU / mIoU, M²-Occ − baseline): " + ", ".join(
                          f"k={k}: {m[f'dropout:{k}']['iou'] - b[f'dropout:{k}']['iou']:+.2f} / "
                          f"{m[f'dropout:{k}']['miou'] - b[f'dropout:{k}']['miou']:+.2f}" for k in range(1, 6)),
                      f"* mIoU full view: M²-Occ {m['full']['miou']:.2f} vs baseline {b['full']['miou']:.2f}."]
        lines += ["", "## Why the IoU targets are missed, and what would close them", "",
                  "* The synthetic ground truth is dense at ground level (every column has a road/sidewalk/terrain voxel), "
                  "so geometry IoU is dominated by voxels a model can guess from the learned query prior: the baseline "
                  "loses under 1 IoU point without CAM_BACK, leaving little to recover. Semantics (mIoU) is where a "
                  "missing view hurts, and there M²-Occ's advantage grows with k.",
                  "* Both models trained 900 steps (2.25 epochs) from scratch on 2 CPU cores; losses were still falling. "
                  "M²-Occ trains with random view masking (20 % full-view frames), so at equal steps it has seen fewer "
                  "full frames than the baseline: that is the full-view gap. A longer schedule (the paper: 24 epochs), "
                  "a visibility mask in the GT (as Occ3D's mask_camera) so unseen ground is not free, and RVM with more "
                  "k = 0 frames late in training would close it.",
                  "* The small grid is 1 m voxels, so small classes (cones, bicycles, pedestrians) are near zero for "
                  "both models."]
        plot_missing(root / "iou_vs_missing.png", list(main_runs.values()))
        lines += ["", "![IoU vs missing views](iou_vs_missing.png)"]
    if abl:
        lines += ["", "## Ablation (shorter runs, 200 steps each, same schedule)", "",
                  "| variant | full IoU | full mIoU | CAM_BACK IoU | CAM_BACK mIoU | k=3 IoU | k=3 mIoU |",
                  "|---|---|---|---|---|---|---|"]
        order = ["baseline", "baseline_rvm", "mmr", "mmr_fmm", "mmr_fmm_multi"]
        for v in [o for o in order if o in abl]:
            s = {x["name"]: x for x in abl[v]["settings"]}
            lines.append(f"| {v} | {_f(s['full']['iou'])} | {_f(s['full']['miou'])} | "
                         f"{_f(s['missing:CAM_BACK']['iou'])} | {_f(s['missing:CAM_BACK']['miou'])} | "
                         f"{_f(s['dropout:3']['iou'])} | {_f(s['dropout:3']['miou'])} |")
        lines += ["", "Reading (200-step runs, so early in training): most of the robustness at this stage comes from "
                  "training with dropped views (baseline_rvm keeps 6.69 mIoU at k = 3 against 4.59 for the baseline); MMR "
                  "adds geometry (best IoU in every setting) but not yet semantics; FMM costs at 200 steps because its "
                  "EMA prototypes start at zero (single) or random (multi) and have barely formed; at 900 steps "
                  "(the shipped pair above) MMR + FMM holds mIoU far better than the full-view baseline as k grows. "
                  "A 900-step run of each ablation row would tell whether FMM's cost turns into a gain."]
    (root / "README.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
