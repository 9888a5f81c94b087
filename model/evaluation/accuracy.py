"""``m2occ accuracy``: the accuracy of every runtime x precision against fp32 eager, stored beside the checkpoint.

Two kinds of record, both read by ``m2occ.model.inference.autoselect.within_bound``:

* **With labels** (``measure``, ``m2occ accuracy --data``): the paper protocol on >= 50 val scenes, below.
* **Without labels** (``measure_against_eager``, ``m2occ accuracy --frames``, written by ``m2occ convert``: a
  converted checkpoint has no dataset of its own): on real frames (default the shipped demo frame), each in the
  settings ``auto`` times (``TRAFFIC_MIX``: the full frame, CAM_BACK missing, three missing), fp32 eager's grid is
  the labels and each candidate's grid is scored against it: IoU and mIoU (100 = eager's answer) per setting, the
  lowest over the settings, and the argmax agreement. A candidate qualifies when both lowest are >= 100 -
  ``EAGER_BOUND``: the same 0.2 points as the labelled bound, which it implies (a candidate whose grid is within x
  IoU points of eager's cannot move IoU against any labels by much more than that), measured on the path the
  service serves (``Predictor.predict``: the images padded and normalised as the runtime does).

For every val scene and every setting of the paper protocol (``m2occ.model.evaluation.evaluate``) fp32 eager and each
candidate predict the same frame; per candidate the record holds IoU and mIoU per setting, their largest
absolute difference from fp32 eager over the settings, and the argmax agreement over all voxels (reported,
not bounded: on voxels whose 17 logits are near ties a reduced precision flips many argmaxes at no cost to
the metrics). The bound ``m2occ.model.inference.autoselect`` applies: |dIoU| and |dmIoU| <= 0.2 in every setting, on
>= 50 scenes. The record is ``CHECKPOINT.accuracy.json`` (``m2occ.model.inference.checkpoint.accuracy_path``); measuring
again with other candidates adds their rows to a record of the same weights and scenes. A Markdown table
of it can be written too (``--report``).

    m2occ accuracy --checkpoint model/checkpoints/m2occ-small.safetensors --data data-cache/synth2 --scenes 50
"""

from __future__ import annotations

from pathlib import Path

from m2occ.model.data.atomic import atomic_write_text
from m2occ.model.data.nuscenes import OccupancyDataset, load_infos
from m2occ.model.data.provenance import recorded_path
from m2occ.model.evaluation.evaluate import masked_samples, results_dict, sample_predictor, settings_for
from m2occ.model.inference import checkpoint
from m2occ.model.inference.autoselect import BENCH_MISSING, BOUND, EAGER_BOUND, TRAFFIC_MIX, within_bound
from m2occ.model.inference.capabilities import cpu_flags, cpu_model, runnable_here, versions
from m2occ.model.inference.checkpoint import int8_for, int8_sha256
from m2occ.model.network.metrics import OccupancyMetrics

FLAGS_OF_NOTE = ("avx2", "avx512f", "avx512_bf16", "avx512_vnni", "avx_vnni", "amx_bf16", "amx_int8")


def default_candidates(device: str, int8_ir: Path | None) -> list[str]:
    """Every runtime/precision runnable here but fp32 eager (the reference) and compile (minutes to build)."""
    return [f"{r}/{p}" for r, p in runnable_here(device, int8_ir) if r != "compile" and (r, p) != ("eager", "fp32")]


def measure(ckpt: str | Path, data: str | Path, scenes: int = 50, candidates: list[str] | None = None,
            split: str = "val", progress: bool = True) -> dict:
    """The accuracy record of ``ckpt`` (module docstring) on the first ``scenes`` scenes of ``data``'s ``split``."""
    ckpt = Path(ckpt)
    loaded = checkpoint.load(ckpt)
    cfg = loaded.config
    int8_ir = int8_for(ckpt, loaded.sha256)
    names = candidates if candidates is not None else default_candidates("cpu", int8_ir)
    data = Path(data)
    infos = load_infos(data / f"infos_{split}.pkl", data)[:scenes]
    ds = OccupancyDataset(infos, cfg)
    cams = list(cfg.camera_names)
    settings = settings_for("paper", cams)
    runs = {"eager/fp32": sample_predictor(loaded, "cpu", "eager", "fp32", int8_ir)[0]}
    for c in names:
        runtime, precision = c.split("/")
        runs[c] = sample_predictor(loaded, "cpu", runtime, precision, int8_ir)[0]
    metrics = {c: {s.name: OccupancyMetrics() for s in settings} for c in runs}
    equal = dict.fromkeys(runs, 0)
    total = 0
    for _, sample, masks in masked_samples(ds, settings, desc="accuracy", progress=progress):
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
        res = results_dict(str(ckpt), str(data), loaded.variant, loaded.sha256, settings, metrics[c], cfg)
        rows[c] = {"agreement": equal[c] / max(total, 1),
                   "settings": {r["name"]: {"iou": r["iou"], "miou": r["miou"]} for r in res["settings"]}}
    base = rows["eager/fp32"]["settings"]
    for c, r in rows.items():
        r["max_abs_diou"] = max(abs(v["iou"] - base[k]["iou"]) for k, v in r["settings"].items())
        r["max_abs_dmiou"] = max(abs(v["miou"] - base[k]["miou"]) for k, v in r["settings"].items())
        if c.endswith("/int8") and int8_ir is not None:
            r["int8_sha256"] = int8_sha256(int8_ir)
    flags = cpu_flags()
    return {"checkpoint": ckpt.name, "sha256": loaded.sha256, "data": recorded_path(data), "split": split,
            "scenes": len(ds), "protocol": "paper", "settings": len(settings), "bound": BOUND,
            "reference": "eager/fp32",
            "measured_on": {"cpu": cpu_model(), "flags": [f for f in FLAGS_OF_NOTE if f in flags],
                            "versions": versions()},
            "rows": rows}


def markdown(record: dict) -> str:
    """The record as a Markdown table (one row per runtime/precision)."""
    if record.get("against") == "eager/fp32":
        return markdown_against_eager(record)
    lines = [f"# Accuracy of each runtime x precision against fp32 eager ({record['checkpoint']}, "
             f"{record['scenes']} {record['split']} scenes of `{record['data']}`, paper protocol: "
             f"{record['settings']} settings)", "",
             f"Measured on {record['measured_on']['cpu']} ({', '.join(record['measured_on']['flags'])}). Bound: IoU "
             f"and mIoU within {record['bound']} of fp32 eager in every setting; argmax agreement reported.", "",
             "| runtime/precision | max abs dIoU | max abs dmIoU | argmax agreement | full IoU / mIoU | "
             "missing:CAM_BACK IoU / mIoU | dropout:3 IoU / mIoU | within bound |",
             "|---|---|---|---|---|---|---|---|"]
    for c, r in record["rows"].items():
        s = r["settings"]
        runtime, precision = c.split("/")
        ok = within_bound(record, runtime, precision, r.get("int8_sha256"))
        lines.append(f"| {c} | {r['max_abs_diou']:.3f} | {r['max_abs_dmiou']:.3f} | {100 * r['agreement']:.2f} % | "
                     f"{s['full']['iou']:.2f} / {s['full']['miou']:.2f} | {s['missing:CAM_BACK']['iou']:.2f} / "
                     f"{s['missing:CAM_BACK']['miou']:.2f} | {s['dropout:3']['iou']:.2f} / "
                     f"{s['dropout:3']['miou']:.2f} | {'yes' if ok else '**no**'} |")
    return "\n".join(lines) + "\n"


def write_report(record: dict, out: str | Path) -> Path:
    out = Path(out)
    atomic_write_text(out, markdown(record))
    return out


# ---- without labels: the candidates' grids scored against fp32 eager's own -------------------------------------
DEMO_FRAME = Path(__file__).resolve().parents[2] / "demo" / "nuscenes-scene-0061"  # a source checkout's demo frame


def eager_settings(cameras: list[str]) -> list[tuple[str, list[str]]]:
    """(name, missing cameras) per k of ``TRAFFIC_MIX`` (the settings auto times): the first k of ``BENCH_MISSING``
    the rig has, then its other cameras in order."""
    order = [c for c in BENCH_MISSING if c in cameras] + [c for c in cameras if c not in BENCH_MISSING]
    return [("full" if k == 0 else "missing:" + "+".join(order[:k]), order[:k]) for k, _ in TRAFFIC_MIX]


def _score(m: OccupancyMetrics) -> dict:
    """IoU and mIoU against eager's grid; a class neither grid has (NaN) counts as agreeing."""
    r = m.compute()
    return {k: (100.0 if r[k] != r[k] else r[k]) for k in ("iou", "miou")}


def measure_against_eager(ckpt: str | Path, frames: list[str | Path], candidates: list[str] | None = None,
                          progress: bool = True) -> dict:
    """The record without labels of ``ckpt`` (module docstring) on the sample folders ``frames``."""
    from tqdm import tqdm

    from m2occ.model.inference.predictor import Predictor, camera_set_from_folder

    ckpt = Path(ckpt)
    loaded = checkpoint.load(ckpt)
    int8_ir = int8_for(ckpt, loaded.sha256)
    names = candidates if candidates is not None else default_candidates("cpu", int8_ir)
    runs = {c: Predictor(loaded, "cpu", *c.split("/"), cache_dir=None) for c in ["eager/fp32", *names]}
    settings = eager_settings(list(loaded.config.camera_names))
    metrics = {c: {s: OccupancyMetrics() for s, _ in settings} for c in names}
    equal, total = dict.fromkeys(names, 0), 0
    steps = [(f, s, drop) for f in frames for s, drop in settings]
    for folder, setting, drop in tqdm(steps, desc="accuracy against eager", unit="frame", disable=not progress):
        cams = camera_set_from_folder(folder, drop)
        ref = runs["eager/fp32"].predict(cams).labels
        total += ref.size
        for c in names:
            got = runs[c].predict(cams).labels
            equal[c] += int((got == ref).sum())
            metrics[c][setting].update(got, ref)
    rows = {}
    for c in names:
        per = {s: _score(m) for s, m in metrics[c].items()}
        rows[c] = {"agreement": equal[c] / max(total, 1), "settings": per,
                   "min_iou": min(v["iou"] for v in per.values()), "min_miou": min(v["miou"] for v in per.values())}
        if c.endswith("/int8") and int8_ir is not None:
            rows[c]["int8_sha256"] = int8_sha256(int8_ir)
    flags = cpu_flags()
    return {"checkpoint": ckpt.name, "sha256": loaded.sha256, "against": "eager/fp32",
            "data": ",".join(recorded_path(f) for f in frames), "split": "frames", "scenes": 0,
            "frames": len(frames), "settings": [s for s, _ in settings], "bound": EAGER_BOUND,
            "reference": "eager/fp32",
            "measured_on": {"cpu": cpu_model(), "flags": [f for f in FLAGS_OF_NOTE if f in flags],
                            "versions": versions()},
            "rows": rows}


def markdown_against_eager(record: dict) -> str:
    """A record without labels as a Markdown table (one row per runtime/precision)."""
    settings = record["settings"]
    lines = [f"# Each runtime x precision against fp32 eager's own grids ({record['checkpoint']}, "
             f"{record['frames']} frame(s): `{record['data']}`)", "",
             f"Measured on {record['measured_on']['cpu']} ({', '.join(record['measured_on']['flags'])}). Eager's grid "
             f"is the labels: IoU and mIoU of each candidate's grid against it (100 = eager's answer); bound: both "
             f">= {100 - record['bound']:.1f} in every setting.", "",
             "| runtime/precision | " + " | ".join(f"{s} IoU / mIoU" for s in settings)
             + " | argmax agreement | within bound |", "|---|" + "---|" * (len(settings) + 2)]
    for c, r in record["rows"].items():
        runtime, precision = c.split("/")
        ok = within_bound(record, runtime, precision, r.get("int8_sha256"))
        cells = " | ".join(f"{r['settings'][s]['iou']:.3f} / {r['settings'][s]['miou']:.3f}" for s in settings)
        lines.append(f"| {c} | {cells} | {100 * r['agreement']:.4f} % | {'yes' if ok else '**no**'} |")
    return "\n".join(lines) + "\n"
