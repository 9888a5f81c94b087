"""``m2occ accuracy``: the accuracy of every runtime x precision against fp32 eager, stored beside the checkpoint.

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
from m2occ.model.inference.autoselect import BOUND, within_bound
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
