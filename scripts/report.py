"""The results README of the synthetic benchmark: the warm-started comparison (jobs A–G, one schedule), the paper's
Table I layout, the targets with their numbers, the plot, the CAM_BACK strip, the loss curves and the recipes.

    .venv/bin/python scripts/report.py [RESULTS_DIR] [DATA_DIR] [RUNS_DIR] [--steps 2400]
    # defaults: results/synth-small data-cache/synth2 runs, the shipped pair's steps

Reads RESULTS_DIR/warm<STEPS>/<job>/results.json (``scripts/train_shipped.sh``; jobs that have not finished are
left out, a parked one listed with its step, and rows finished on another schedule named; a job's folder may be
its strip-skip variant, ``<job>-skip``). Every result is stored once, in its row's folder. For the schedule of the
shipped pair (the steps in model/checkpoints/m2occ-small.json: ``warm2400``) it writes RESULTS_DIR/README.md,
points the stable paths of docs/architecture.md (RESULTS_DIR/{baseline,mmr_fmm}/, RESULTS_DIR/ablation/<variant>/)
at the pair's and the ablation variants' row folders (relative links, never copies; a variant the shipped schedule
has no row for has none, so no stable path mixes two schedules), rewrites the project README's results table
between its markers (``README_BEGIN`` / ``README_END``; a test checks it is what this script writes), and, with
DATA_DIR and RUNS_DIR, draws the strip (val sample 0, CAM_BACK missing) and copies the loss curves; for any other
schedule (``warm600``, shipped before) it writes RESULTS_DIR/warm<STEPS>/README.md with the same tables and
touches nothing else. ``RESULTS_DIR/reading.md``, when present, is the hand-written reading of the numbers,
appended verbatim. Also writes ``RESULTS_DIR/comparison.json`` (``write_comparison``): every finished row of every
schedule (``warm<STEPS>/``) machine-readable.

Rows are named by what they are (``JOBS``); the letters A–G are the tables' shorthand for them.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from m2occ.model.evaluation.evaluate import plot_missing
from m2occ.model.network.config import CLASS_NAMES
from m2occ.model.training.train import median_step_s

REPO = Path(__file__).resolve().parents[1]

# (job, letter, what it is, the ablation variant it stands for), in the order the rows were trained
JOBS = [("baseline", "A", "baseline, continued on full views", "baseline"),
        ("mmr_fmm-both", "B", "M²-Occ (MMR + FMM), recipe both", "mmr_fmm"),
        ("mmr-both", "C", "MMR only, recipe both", "mmr"),
        ("mmr_fmm-split", "D", "M²-Occ, recipe split (the authors')", None),
        ("mmr_fmm-rvm", "E", "M²-Occ, recipe rvm", None),
        ("mmr_fmm_multi-both", "F", "M²-Occ multi-prototype FMM, recipe both", "mmr_fmm_multi"),
        ("baseline_rvm-both", "G", "baseline with masking (no MMR), recipe both", "baseline_rvm")]
LETTER = {j: ltr for j, ltr, _, _ in JOBS}
RESULT_FILES = ("results.json", "results.md", "results.csv", "iou_vs_missing.png", "training.json", "losses.csv")


def shipped_steps() -> int:
    """The schedule (training steps) of the shipped M²-Occ, from its sidecar."""
    return int(json.loads((REPO / "model" / "checkpoints" / "m2occ-small.json").read_text())["training"]["steps"])


def job_folders(sched: Path, job: str, marker: str = "results.json") -> list[str]:
    """The folders of ``job`` in ``sched`` that hold ``marker`` (finished: results.json; parked: state.json):
    ``job`` itself and ``job-skip``, the same row trained with MMR's strip skip (``train_shipped.sh``'s ``+skip``;
    the long rows)."""
    return [f for f in (job, f"{job}-skip") if (sched / f / marker).is_file()]


NAN = float("nan")


def with_skip(what: str, folder: str) -> str:
    """A row's description, saying so when its folder is the strip-skip variant (``job_folders``)."""
    return f"{what}, MMR strip skip" if folder.endswith("-skip") else what


def _f(x: float) -> str:
    return "—" if x != x else f"{x:.2f}"


def _by(res: dict) -> dict:
    return {s["name"]: s for s in res["settings"]}


def _met(ok: bool) -> str:
    return "**met**" if ok else "**missed**"


def targets(a: dict, b: dict, c: dict | None) -> list[str]:
    """The warm-started comparison's targets, met or missed, from A (continued baseline), B (M²-Occ) and C (MMR
    only)."""
    out = []
    di, dm = b["full"]["iou"] - a["full"]["iou"], b["full"]["miou"] - a["full"]["miou"]
    out.append(f"* Full view: M²-Occ {b['full']['iou']:.2f} / {b['full']['miou']:.2f} vs the continued baseline "
               f"{a['full']['iou']:.2f} / {a['full']['miou']:.2f} IoU / mIoU (Δ {di:+.2f} / {dm:+.2f}; target within "
               f"0.5 on both): {_met(di >= -0.5 and dm >= -0.5)}.")
    full, back = a["full"]["iou"], a["missing:CAM_BACK"]["iou"]
    lost = full - back
    rec = (b["missing:CAM_BACK"]["iou"] - back) / lost if lost > 0 else float("nan")
    out.append(f"* CAM_BACK missing: the baseline loses {lost:.2f} IoU; M²-Occ recovers {100 * rec:.0f} % of it "
               f"({b['missing:CAM_BACK']['iou']:.2f} vs {back:.2f}; target ≥ 60 %, the paper 58 %): {_met(rec >= 0.6)}.")
    missing = [n for n in a if n != "full" and n in b]
    worse = [f"{n} ({b[n]['miou'] - a[n]['miou']:+.2f})" for n in missing if b[n]["miou"] < a[n]["miou"]]
    out.append(f"* mIoU ≥ the baseline's in every setting with a view missing: {_met(not worse)}"
               + (f" (below in {', '.join(worse)})" if worse else "") + ".")
    adv = [b[f"dropout:{k}"]["iou"] - a[f"dropout:{k}"]["iou"] for k in range(1, 6)]
    grows = all(y > x for x, y in zip(adv, adv[1:], strict=False))
    out.append("* IoU advantage by k (M²-Occ − baseline): " + ", ".join(f"k={k}: {d:+.2f}" for k, d in
                                                                        enumerate(adv, start=1))
               + f"; grows with k: {_met(grows)}; at k = 5 ≥ +10: {_met(adv[4] >= 10)}.")
    if c is not None:
        f0, f3 = b["full"]["miou"] - c["full"]["miou"], b["dropout:3"]["miou"] - c["dropout:3"]["miou"]
        out.append(f"* FMM earns its place (B − C): {f0:+.2f} mIoU on full view (target ≥ 0), {f3:+.2f} at k = 3 "
                   f"(target ≥ +0.3): {_met(f0 >= 0 and f3 >= 0.3)}.")
    return out


def mmr_gain(c: dict, g: dict) -> list[str]:
    """The targets of MMR's own gain over masking alone (C − G, the same masked training without MMR):
    ≥ +1.0 IoU at k = 3 and ≥ +0.5 mIoU at k = 5, met or missed, and C − G at every k both were scored at."""
    i3 = c["dropout:3"]["iou"] - g["dropout:3"]["iou"]
    m5 = c["dropout:5"]["miou"] - g["dropout:5"]["miou"]
    ks = [n for n in ("full", *(f"dropout:{k}" for k in range(1, 7))) if n in c and n in g]
    return [f"* MMR's own gain over masking alone (C − G): {i3:+.2f} IoU at k = 3 (target ≥ +1.0): {_met(i3 >= 1.0)}; "
            f"{m5:+.2f} mIoU at k = 5 (target ≥ +0.5): {_met(m5 >= 0.5)}.",
            "* C − G IoU / mIoU by setting: " + ", ".join(
                f"{n} {c[n]['iou'] - g[n]['iou']:+.2f} / {c[n]['miou'] - g[n]['miou']:+.2f}" for n in ks) + "."]


def reports(a: dict, b: dict) -> list[str]:
    """What the comparison shows beside the targets: the paper's own comparison (B − A) and the no-camera prior."""
    share = a["dropout:6"]["iou"] / a["full"]["iou"]
    return [f"* M²-Occ's gain over the plain baseline at k = 3 (B − A, the paper's comparison): "
            f"{b['dropout:3']['iou'] - a['dropout:3']['iou']:+.2f} IoU, "
            f"{b['dropout:3']['miou'] - a['dropout:3']['miou']:+.2f} mIoU.",
            f"* The no-camera prior's share of the full view (A): {a['dropout:6']['iou']:.2f} / {a['full']['iou']:.2f}"
            f" = {100 * share:.0f} % (a property of the benchmark, not a target)."]


README = REPO / "README.md"
README_BEGIN = "<!-- results table: written by scripts/report.py from results/synth-small; do not edit -->"
README_END = "<!-- end of the results table -->"
# the README's rows: (setting, its label)
README_ROWS = [("full", "full"), ("missing:CAM_BACK", "CAM_BACK missing"), ("missing:CAM_FRONT", "CAM_FRONT missing"),
               ("dropout:1", "k = 1 random missing"), ("dropout:3", "k = 3"), ("dropout:5", "k = 5"),
               ("dropout:6", "k = 6 (no camera: the prior alone)")]


def readme_table(a: dict, b: dict) -> list[str]:
    """The README's results table from rows A (the baseline) and B (M²-Occ), settings by name (``_by``)."""
    lines = ["| setting | SurroundOcc (baseline) IoU | mIoU | M²-Occ (MMR + FMM) IoU | mIoU |", "|---|---|---|---|---|"]
    for name, label in README_ROWS:
        if name in a and name in b:
            lines.append(f"| {label} | {_f(a[name]['iou'])} | {_f(a[name]['miou'])} | {_f(b[name]['iou'])} | "
                         f"{_f(b[name]['miou'])} |")
    return lines


def with_readme_table(text: str, table: list[str]) -> str:
    """``text`` (the README) with the lines between its markers replaced by ``table``."""
    head, sep, rest = text.partition(README_BEGIN)
    if not sep or README_END not in rest:
        raise SystemExit(f"report.py: the README has no {README_BEGIN!r} ... {README_END!r} markers")
    return head + README_BEGIN + "\n" + "\n".join(table) + "\n" + README_END + rest.split(README_END, 1)[1]


def link_stable_paths(root: Path, warm: Path, folder: dict[str, str]) -> None:
    """The stable paths of docs/architecture.md's stable surface (``root/{baseline,mmr_fmm}``, ``root/ablation/<variant>``)
    as links
    to the shipped schedule's rows, never copies; a variant the schedule has no row for loses its link (no stable
    path mixes two schedules)."""
    for j, _, _, variant in JOBS:
        if variant is None:
            continue
        dests = [root / "ablation" / variant] + ([root / variant] if variant in ("baseline", "mmr_fmm") else [])
        for dest in dests:
            if dest.is_symlink() or dest.is_file():
                dest.unlink()
            elif dest.is_dir():
                shutil.rmtree(dest)
            if j in folder:
                dest.parent.mkdir(parents=True, exist_ok=True)
                dest.symlink_to(os.path.relpath(warm / folder[j], dest.parent), target_is_directory=True)
            else:
                print(f"no {dest}: no row on {warm.name}")


def load_rows(warm: Path) -> tuple[dict[str, str], dict[str, dict], dict[str, dict]]:
    """The schedule's finished rows: (job -> its folder, job -> results, job -> training record)."""
    # each row from its folder: the job's own, else its strip-skip variant's (the first of job_folders)
    folder = {j: fs[0] for j, *_ in JOBS if (fs := job_folders(warm, j))}
    res = {j: json.loads((warm / f / "results.json").read_text()) for j, f in folder.items()}
    rec = {j: json.loads((warm / f / "training.json").read_text()) for j, f in folder.items()
           if (warm / f / "training.json").is_file()}
    for j, r in rec.items():  # rows trained before the record had it: from their losses.csv
        if r.get("median_step_s") is None and (warm / folder[j] / "losses.csv").is_file():
            r["median_step_s"] = median_step_s(warm / folder[j] / "losses.csv")
    return folder, res, rec


def header(root: Path, warm: Path, steps: int, shipped: bool, folder: dict, rec: dict) -> list[str]:
    """The schedule, and one line per job: finished, parked, or finished on another schedule."""
    t = next(iter(rec.values()), {})
    init = (t.get("init") or {})
    lines = ["# Results on the synthetic benchmark v2 (`small` config, 2 CPU cores): the warm-started comparison", "",
             "Every row starts from one trained SurroundOcc baseline (`surroundocc-small` as shipped before: 1,200 steps "
             f"on full views from scratch; sha256 `{init.get('sha256', '?')[:12]}`, `m2occ train --init`) and "
             f"continues **{steps} steps on one schedule**: batch 2, AdamW lr {t.get('lr', 2e-4):g} with the "
             f"backbone ×{t.get('backbone_lr_mult', 0.1):g}, {t.get('warmup', 50)} warm-up steps, cosine to 0, "
             f"{t.get('amp', 'bf16')} autocast; the baseline continues too, on full views (row A), and is what every "
             "other row is compared with. FMM prototypes start at zero "
             f"(`{'' if shipped else '../'}warm600/fmm_init.md`). Protocol: `m2occ eval "
             "--protocol paper` (fp32 eager) on the same 200 val scenes for every model; `dropout:6` is no camera "
             "at all. Benchmark statistics: `stats_val.md`. How every number here was made: "
             "`scripts/train_shipped.sh`.", "",
             "| job | what | steps | train wall s | median s/step | eval wall s | hardware |",
             "|---|---|---|---|---|---|---|"]
    for j, ltr, what, _ in JOBS:
        if j in folder:
            r = rec.get(j, {})
            lines.append(f"| {ltr} `{folder[j]}` | {with_skip(what, folder[j])} | {r.get('steps', '?')} | "
                         f"{r.get('wall_time_s', '?')} | {r.get('median_step_s', '?')} | {r.get('eval_wall_time_s', '?')} | "
                         f"{r.get('hardware', '?')} |")
        elif parked := job_folders(warm / "parked", j, "state.json"):
            step = json.loads((warm / "parked" / parked[0] / "state.json").read_text())["step"]
            lines.append(f"| {ltr} `{parked[0]}` | {with_skip(what, parked[0])} | in progress: {step} (parked) | | | | |")
    elsewhere = [f"{LETTER[j]} ({', '.join(f'`{d.name}/`' for d in others)})" for j, *_ in JOBS if j not in folder
                 and (others := [d for d in schedules(root) if d != warm and job_folders(d, j)])]
    return lines + ["", "Rows not listed have not finished on this schedule (or were not run on it)"
                    + (f"; finished on another schedule: {', '.join(elsewhere)}." if elsewhere else ".")]


def tables(res: dict, by: dict, folder: dict, out_dir: Path) -> list[str]:
    """Table I (transposed) of rows A, B, C and G, the per-class table, the plot, and every row's ablation line."""
    shown = [j for j in ("baseline", "mmr_fmm-both", "mmr-both", "baseline_rvm-both") if j in res]
    if not shown:
        return []
    names = [s["name"] for s in res[shown[0]]["settings"]]
    lines = ["", "## IoU / mIoU per setting (Table I layout, transposed)", "",
             "| setting | " + " | ".join(f"{LETTER[j]} IoU | {LETTER[j]} mIoU" for j in shown) + " |",
             "|---|" + "---|" * (2 * len(shown))]
    for n in names:
        lines.append(f"| {n} | " + " | ".join(_f(by[j][n][m]) for j in shown for m in ("iou", "miou")) + " |")
    lines += ["", "## Per-class IoU with CAM_BACK missing", "",
              "| job | " + " | ".join(CLASS_NAMES[1:]) + " |", "|---|" + "---|" * 16]
    for j in shown:
        per_class = by[j].get("missing:CAM_BACK", {}).get("per_class", {})
        lines.append(f"| {LETTER[j]} | " + " | ".join(_f(per_class.get(c, NAN)) for c in CLASS_NAMES[1:]) + " |")
    plot_missing(out_dir / "iou_vs_missing.png", [res[j] for j, *_ in JOBS if j in res])
    lines += ["", "![IoU and mIoU against the number of missing views](iou_vs_missing.png)"]
    lines += ["", "## Ablation and recipes (this schedule's rows)", "",
              "| job | full IoU | full mIoU | CAM_BACK IoU | CAM_BACK mIoU | k=3 IoU | k=3 mIoU | k=5 IoU | k=6 IoU |",
              "|---|---|---|---|---|---|---|---|---|"]
    cells = [(n, m) for n in ("full", "missing:CAM_BACK", "dropout:3") for m in ("iou", "miou")]
    cells += [("dropout:5", "iou"), ("dropout:6", "iou")]
    for j, ltr, what, _ in JOBS:
        if j in res:
            lines.append(f"| {ltr} {with_skip(what, folder[j])} | "
                         + " | ".join(_f(by[j].get(n, {}).get(m, NAN)) for n, m in cells) + " |")
    return lines


def verdicts(by: dict) -> list[str]:
    a, b, c, g = (by.get(j) for j in ("baseline", "mmr_fmm-both", "mmr-both", "baseline_rvm-both"))
    lines = []
    if a is not None and b is not None:
        lines += ["", "## Targets of the warm-started comparison, from the numbers above", "", *targets(a, b, c)]
    if c is not None and g is not None:
        lines += ["", "## MMR against masking alone (its own targets), from the numbers above", "", *mmr_gain(c, g)]
    if a is not None and b is not None:
        lines += ["", "Reported without a target:", "", *reports(a, b)]
    return lines


def shipped_pictures(root: Path, data: Path, runs: Path, steps: int, folder: dict) -> list[str]:
    """The shipped schedule's loss curves and CAM_BACK strip (drawn when the runs are here), and the reading."""
    lines = []
    for j in ("mmr_fmm-both", "baseline"):
        png = runs / f"warm{steps}-{folder[j]}" / "loss_curve.png" if j in folder else None
        if png is not None and png.is_file():
            shutil.copyfile(png, root / f"loss_curve_{j}.png")
    if (root / "loss_curve_mmr_fmm-both.png").is_file():
        lines += ["", "## The losses while training M²-Occ (B)", "",
                  "`mmr` is the normalised reconstruction error (1 = no better than the mean feature; weight 1.0), "
                  "`occ` the SurroundOcc loss, `loss` their sum:", "", "![loss curves](loss_curve_mmr_fmm-both.png)"]
    ckpts = [runs / f"warm{steps}-{folder.get(j, j)}" / "model.safetensors" for j in ("baseline", "mmr_fmm-both")]
    if all(c.is_file() for c in ckpts) and (data / "infos_val.pkl").is_file():
        subprocess.run([sys.executable, "-m", "m2occ.cli", "render", "--strip", "--data", str(data), "--index", "0",
                        "--missing", "CAM_BACK", "--checkpoints", *map(str, ckpts), "--out",
                        str(root / "strip_cam_back_missing.png")], check=True)
    if (root / "strip_cam_back_missing.png").is_file():  # drawn now, or by the session that had the runs
        lines += ["", "## CAM_BACK missing: cameras, ground truth (255 = not observed, drawn empty), A, B",
                  "", "![CAM_BACK missing](strip_cam_back_missing.png)"]
    if (data / "stats_val.md").is_file():
        shutil.copyfile(data / "stats_val.md", root / "stats_val.md")
    if (root / "reading.md").is_file():
        lines += ["", (root / "reading.md").read_text().strip()]
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root", nargs="?", default="results/synth-small")
    ap.add_argument("data", nargs="?", default="data-cache/synth2")
    ap.add_argument("runs", nargs="?", default="runs")
    ap.add_argument("--steps", type=int, default=None, help="the schedule (default: the shipped pair's)")
    ap.add_argument("--readme", default=str(README), help="the README whose results table is rewritten (shipped)")
    args = ap.parse_args()
    shipped_n = shipped_steps()
    steps = shipped_n if args.steps is None else args.steps
    root, data, runs = Path(args.root), Path(args.data), Path(args.runs)
    warm = root / f"warm{steps}"
    shipped = steps == shipped_n
    folder, res, rec = load_rows(warm)
    by = {j: _by(r) for j, r in res.items()}  # each row's settings by name
    lines = header(root, warm, steps, shipped, folder, rec) + tables(res, by, folder, root if shipped else warm)
    lines += verdicts(by)
    if not shipped:  # another schedule's tables and targets, beside its rows; the stable paths are the shipped's
        lines += ["", f"The shipped pair is trained on another schedule ({shipped_n} steps): its tables, and the "
                  "reading of every schedule's numbers (`reading.md`), are in `../README.md`."]
        (warm / "README.md").write_text("\n".join(lines) + "\n")
    else:
        link_stable_paths(root, warm, folder)
        lines += shipped_pictures(root, data, runs, steps, folder)
        (root / "README.md").write_text("\n".join(lines) + "\n")
        if "baseline" in by and "mmr_fmm-both" in by and Path(args.readme).is_file():
            readme = Path(args.readme)
            readme.write_text(with_readme_table(readme.read_text(), readme_table(by["baseline"], by["mmr_fmm-both"])))
    print("\n".join(lines))
    write_comparison(root)


def schedules(root: Path) -> list[Path]:
    """The schedule folders ``root/warm<STEPS>``, shortest schedule first."""
    return sorted((d for d in root.glob("warm*") if d.is_dir() and d.name[4:].isdigit()), key=lambda d: int(d.name[4:]))


def write_comparison(root: Path) -> Path:
    """``root/comparison.json``: per schedule folder ``warm<STEPS>`` and finished job, the row letter, job, variant,
    recipe, init (sha256), steps, precision of the training, MMR's strip skip, and every setting's IoU / mIoU."""
    rows = []
    for sched in schedules(root):
        for j, ltr, what, _ in JOBS:
            for f in job_folders(sched, j):
                res = json.loads((sched / f / "results.json").read_text())
                rec_path = sched / f / "training.json"
                rec = json.loads(rec_path.read_text()) if rec_path.is_file() else {}
                rows.append({"schedule": sched.name, "row": ltr, "job": f, "what": what, "variant": res.get("variant"),
                             "recipe": rec.get("recipe"), "init_sha256": (rec.get("init") or {}).get("sha256"),
                             "steps": rec.get("steps"), "amp": rec.get("amp"), "lr": rec.get("lr"),
                             "strip_skip": rec.get("mmr_strip_skip", False),
                             "settings": {r["name"]: {"iou": r["iou"], "miou": r["miou"]} for r in res["settings"]}})
    out = root / "comparison.json"
    out.write_text(json.dumps({"rows": rows}, indent=1) + "\n")
    return out


if __name__ == "__main__":
    main()
