"""The results README of the synthetic benchmark: tables (the paper's Tables I/II style), the targets of issue 9
with their numbers, the plot, the CAM_BACK strip and the MMR loss curve.

    .venv/bin/python scripts/report.py [RESULTS_DIR] [DATA_DIR] [RUNS_DIR]
    # defaults: results/synth-small data-cache/synth2 runs

Reads RESULTS_DIR/{baseline,mmr_fmm}/results.json (paper protocol) and RESULTS_DIR/ablation/<variant>/results.json;
with DATA_DIR and RUNS_DIR also draws the strip (val sample 0, CAM_BACK missing) and copies the loss curves.
``RESULTS_DIR/reading.md``, when present, is the hand-written reading of the numbers, appended verbatim.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from model.config import CLASS_NAMES  # noqa: E402
from model.evaluate import plot_missing  # noqa: E402

CAMS = ["CAM_FRONT", "CAM_FRONT_RIGHT", "CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_LEFT", "CAM_BACK_RIGHT"]
ABLATION = ["baseline", "baseline_rvm", "mmr", "mmr_fmm", "mmr_fmm_multi"]


def _f(x: float) -> str:
    return "—" if x != x else f"{x:.2f}"


def _by(res: dict) -> dict:
    return {s["name"]: s for s in res["settings"]}


def _met(ok: bool) -> str:
    return "**met**" if ok else "**missed**"


def targets(b: dict, m: dict, abl: dict) -> list[str]:
    out = []
    full, floor, back = b["full"]["iou"], b["dropout:6"]["iou"], b["missing:CAM_BACK"]["iou"]
    out.append(f"* The benchmark makes cameras matter — the baseline's `dropout:6` (no camera) IoU is "
               f"{floor:.2f} = {100 * floor / full:.0f} % of its full-view {full:.2f} (target ≤ 40 %): "
               f"{_met(floor <= 0.4 * full)}.")
    lost = full - back
    out.append(f"* Without CAM_BACK the baseline loses {lost:.2f} IoU = {100 * lost / full:.1f} % (target ≥ 15 %; "
               f"nuScenes: 26 %): {_met(lost >= 0.15 * full)}.")
    rec = (m["missing:CAM_BACK"]["iou"] - back) / lost if lost > 0 else float("nan")
    out.append(f"* M²-Occ recovers {100 * rec:.0f} % of the IoU the baseline loses without CAM_BACK "
               f"({m['missing:CAM_BACK']['iou']:.2f} vs {back:.2f}; target ≥ 60 %, the paper 58 %): {_met(rec >= 0.6)}.")
    d = m["full"]["iou"] - full
    out.append(f"* Full view: M²-Occ {m['full']['iou']:.2f} vs baseline {full:.2f} IoU (Δ {d:+.2f}; target within "
               f"0.5): {_met(abs(d) <= 0.5 or d > 0)}.")
    worse = [n for n in b if n in m and m[n]["miou"] < b[n]["miou"]]
    out.append(f"* mIoU never below the baseline in any setting: {_met(not worse)}"
               + (f" (below in {', '.join(worse)})" if worse else "") + ".")
    adv = [m[f"dropout:{k}"]["iou"] - b[f"dropout:{k}"]["iou"] for k in range(1, 7)]
    grows = all(y >= x - 0.05 for x, y in zip(adv[:5], adv[1:5], strict=False))
    out.append("* IoU advantage by k (M²-Occ − baseline): " + ", ".join(f"k={k}: {a:+.2f}" for k, a in
                                                                        enumerate(adv, start=1))
               + f"; grows with k (1..5): {_met(grows)}.")
    if "baseline_rvm" in abl and "mmr_fmm" in abl:
        r, f = _by(abl["baseline_rvm"]), _by(abl["mmr_fmm"])
        gain = f["dropout:3"]["iou"] - r["dropout:3"]["iou"]
        out.append(f"* MMR + FMM vs RVM alone at k = 3 (same schedule): {f['dropout:3']['iou']:.2f} vs "
                   f"{r['dropout:3']['iou']:.2f} IoU ({gain:+.2f}; target ≥ +1, the paper +1.4 for MMR): "
                   f"{_met(gain >= 1.0)}.")
    return out


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "results/synth-small")
    data = Path(sys.argv[2]) if len(sys.argv) > 2 else Path("data-cache/synth2")
    runs = Path(sys.argv[3]) if len(sys.argv) > 3 else Path("runs")
    main_runs = {v: json.loads((root / v / "results.json").read_text()) for v in ("baseline", "mmr_fmm")
                 if (root / v / "results.json").is_file()}
    abl = {v: json.loads((root / "ablation" / v / "results.json").read_text()) for v in ABLATION
           if (root / "ablation" / v / "results.json").is_file()}
    lines = ["# Results on the synthetic benchmark v2 (`small` config, 2 CPU cores)", "",
             "Benchmark v2 (`m2occ synth`): surface labels with Occ3D's camera visibility mask, varied layouts, sloped "
             "and rolling ground, a tilted rig (statistics: `stats_val.md`). Protocol: `m2occ eval --protocol paper` on "
             "the same 200 val scenes for every model; `dropout:6` is no camera at all, what the learned prior alone "
             "gets. How every number here was made: `scripts/train_shipped.sh`.", ""]
    if main_runs:
        names = [s["name"] for s in next(iter(main_runs.values()))["settings"]]
        lines += ["## IoU / mIoU per setting (Table I layout, transposed)", "",
                  "| setting | " + " | ".join(f"{v} IoU | {v} mIoU" for v in main_runs) + " |",
                  "|---|" + "---|" * (2 * len(main_runs))]
        for n in names:
            cells = []
            for res in main_runs.values():
                r = _by(res)[n]
                cells += [_f(r["iou"]), _f(r["miou"])]
            lines.append(f"| {n} | " + " | ".join(cells) + " |")
        lines += ["", "## Per-class IoU with CAM_BACK missing", "",
                  "| variant | " + " | ".join(CLASS_NAMES[1:]) + " |", "|---|" + "---|" * 16]
        for v, res in main_runs.items():
            r = _by(res)["missing:CAM_BACK"]
            lines.append(f"| {v} | " + " | ".join(_f(r["per_class"][c]) for c in CLASS_NAMES[1:]) + " |")
        plot_missing(root / "iou_vs_missing.png", list(main_runs.values()))
        lines += ["", "![IoU and mIoU against the number of missing views](iou_vs_missing.png)"]
    if abl:
        lines += ["", "## Ablation (all five variants, one schedule)", "",
                  "| variant | full IoU | full mIoU | CAM_BACK IoU | CAM_BACK mIoU | k=3 IoU | k=3 mIoU | k=6 IoU |",
                  "|---|---|---|---|---|---|---|---|"]
        for v in [o for o in ABLATION if o in abl]:
            s = _by(abl[v])
            lines.append(f"| {v} | {_f(s['full']['iou'])} | {_f(s['full']['miou'])} | "
                         f"{_f(s['missing:CAM_BACK']['iou'])} | {_f(s['missing:CAM_BACK']['miou'])} | "
                         f"{_f(s['dropout:3']['iou'])} | {_f(s['dropout:3']['miou'])} | {_f(s['dropout:6']['iou'])} |")
    if "baseline" in main_runs and "mmr_fmm" in main_runs:
        lines += ["", "## Targets (issue 9), from the numbers above", "",
                  *targets(_by(main_runs["baseline"]), _by(main_runs["mmr_fmm"]), abl)]
    if (runs / "small-mmr_fmm" / "loss_curve.png").is_file():
        shutil.copyfile(runs / "small-mmr_fmm" / "loss_curve.png", root / "loss_curve_mmr_fmm.png")
        lines += ["", "## The MMR loss while training M²-Occ", "",
                  "`mmr` is the normalised reconstruction error (1 = no better than the mean feature; weight 1.0), "
                  "`occ` the SurroundOcc loss, `loss` their sum:", "", "![loss curves](loss_curve_mmr_fmm.png)"]
    ckpts = [runs / f"small-{v}" / "model.safetensors" for v in ("baseline", "mmr_fmm")]
    if all(c.is_file() for c in ckpts) and (data / "infos_val.pkl").is_file():
        subprocess.run([sys.executable, "-m", "m2occ.cli", "render", "--strip", "--data", str(data), "--index", "0",
                        "--missing", "CAM_BACK", "--checkpoints", *map(str, ckpts), "--out",
                        str(root / "strip_cam_back_missing.png")], check=True)
        lines += ["", "## CAM_BACK missing: cameras, ground truth (255 = not observed, drawn empty), baseline, M²-Occ",
                  "", "![CAM_BACK missing](strip_cam_back_missing.png)"]
    if (data / "stats_val.md").is_file():
        shutil.copyfile(data / "stats_val.md", root / "stats_val.md")
    if (root / "reading.md").is_file():
        lines += ["", (root / "reading.md").read_text().strip()]
    (root / "README.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
