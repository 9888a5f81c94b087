"""int8 graphs of a checkpoint: NNCF post-training quantisation of every stage graph our runtimes serve
(``m2occ.model.inference.stages``), checked against fp32 eager before anything is written (``m2occ export --int8``).

The graphs land beside the checkpoint as ``NAME.int8.STAGE.xml`` + .bin with their record ``NAME.int8.json``
(``m2occ.model.inference.checkpoint``: what they were quantised from, their sha256, how they were checked), so that a
runtime never runs int8 graphs of other weights.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import torch

from m2occ.model.inference.capabilities import openvino_core
from m2occ.model.inference.checkpoint import int8_graphs
from m2occ.model.inference.export import eager_and_graph
from m2occ.model.inference.stages import OpenVINOStages, TorchStages, export_stages, run_stages, stage_feeds, stages_of
from m2occ.model.network.m2occ import M2Occ

__all__ = ["INT8_KEEP_FP32", "INT8_TYPES", "calibration_feeds", "check_int8", "export_int8", "quantize_int8"]


def calibration_feeds(model: M2Occ, samples: list[dict], masks: list[torch.Tensor]) -> dict[str, list[dict]]:
    """{stage: its inputs (``stage_feeds``)} for every sample under every mask: what int8 calibration runs. A mask
    without any present view has no staged run (eager serves it) and is skipped."""
    feeds: dict[str, list[dict]] = {s: [] for s in stages_of(model)}
    torch_stages = TorchStages(model)  # one for every frame (its decoder's camera slots are computed once)
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        for mask in masks:
            if not bool(mask.any()):
                continue
            got = stage_feeds(model, images, l2i, mask.unsqueeze(0), torch_stages, sample.get("extent"))
            for stage, feed in got.items():
                feeds[stage].append(feed)
    return feeds


# Layers int8 quantisation leaves in fp32 (``quantize_int8``): the classifiers that make the labels, whose int8
# rounding flips the argmax of near-tied voxels. The deformable sampling (grid_sample) and the softmax are not
# quantised by NNCF at all; the 2D/3D convolutions and the attention matmuls are.
INT8_KEEP_FP32 = ("classifiers", "final_classifier")
# The only operation types quantised: OpenVINO's CPU would quantise the inputs of element-wise ops, comparisons
# and reductions too, and in this graph they compute the sampling coordinates and the cameras' visibility
# masks (projection, bounds tests, camera-slot indices), which int8 destroys (61 % of voxels agree with fp32).
INT8_TYPES = ("Convolution", "GroupConvolution", "ConvolutionBackpropData", "MatMul")


def quantize_int8(onnx_path: Path, feeds: list[dict[str, np.ndarray]], out: Path,
                  keep_fp32: tuple[str, ...] = INT8_KEEP_FP32) -> Path:
    """Post-training int8 quantisation (NNCF) of an fp32 ONNX graph into an OpenVINO IR ``out`` (.xml + .bin).

    ``feeds``: calibration inputs of that graph (one stage's ``calibration_feeds``). Only ``INT8_TYPES`` are
    quantised, and of them not those whose name contains one of ``keep_fp32``. Written atomically (both files, the
    .xml last).
    """
    import logging

    import nncf
    import openvino as ov

    nncf.set_log_level(logging.WARNING)  # its per-operation INFO lines would drown the command's output
    ov_model = openvino_core().read_model(str(onnx_path))
    ops = ov_model.get_ops()
    keep = [op.get_friendly_name() for op in ops if any(k in op.get_friendly_name() for k in keep_fp32)]
    other_types = sorted({op.get_type_name() for op in ops} - set(INT8_TYPES))
    quantized = nncf.quantize(ov_model, nncf.Dataset(feeds), subset_size=len(feeds),
                              preset=nncf.QuantizationPreset.MIXED,
                              ignored_scope=nncf.IgnoredScope(names=keep, types=other_types, validate=False))
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
        staged = Path(tmp) / out.name
        ov.save_model(quantized, str(staged), compress_to_fp16=False)
        shutil.move(str(staged.with_suffix(".bin")), out.with_suffix(".bin"))
        shutil.move(str(staged), out)
    return out


def check_int8(model: M2Occ, graphs: dict[str, Path], samples: list[dict], masks: list[torch.Tensor],
               threads: int = 0) -> dict[str, float]:
    """The int8 stage graphs ``graphs`` ({stage: IR}, run by ``run_stages``) against fp32 eager on ``samples`` x
    ``masks``: IoU / mIoU of each over all of them, their differences and the argmax agreement (``{"iou", "miou",
    "iou_int8", "miou_int8", "diou", "dmiou", "agreement"}``). ``samples`` need labels (``OccupancyDataset`` items);
    a mask without a present view is skipped (eager serves it)."""
    from m2occ.model.network.metrics import OccupancyMetrics

    config: dict[str, Any] = {"INFERENCE_PRECISION_HINT": "f32", "PERFORMANCE_HINT": "LATENCY"}
    if threads:
        config["INFERENCE_NUM_THREADS"] = threads
    stages = OpenVINOStages(model, graphs, config)

    def infer(images: torch.Tensor, l2i: torch.Tensor, mask: torch.Tensor, extent: torch.Tensor | None) -> torch.Tensor:
        return run_stages(model, images, l2i, mask, stages, extent)[0]

    ref_m, q_m = OccupancyMetrics(), OccupancyMetrics()
    equal = total = 0
    for sample, ref, got in eager_and_graph(model, samples, [m for m in masks if bool(m.any())], infer):
        ref_m.update(ref, sample["labels"])
        q_m.update(got, sample["labels"])
        equal += int((got == ref).sum())
        total += got.numel()
    r, q = ref_m.compute(), q_m.compute()
    return {"iou": r["iou"], "miou": r["miou"], "iou_int8": q["iou"], "miou_int8": q["miou"],
            "diou": q["iou"] - r["iou"], "dmiou": q["miou"] - r["miou"], "agreement": equal / max(total, 1)}


def export_int8(model: M2Occ, weights_sha256: str, checkpoint_name: str, out: Path,
                calibration: tuple[list[dict], list[torch.Tensor]], check: tuple[list[dict], list[torch.Tensor]],
                max_delta: float, details: dict[str, Any] | None = None) -> dict[str, float]:
    """Quantise ``m2occ.model``'s stage graphs to int8 (NNCF, ``quantize_int8``, each on its own inputs over the
    ``calibration`` samples x view masks), check them together against fp32 eager on ``check`` (``check_int8``), and
    only within ``max_delta`` (|dIoU|, |dmIoU|) write them beside ``out`` (the record ``NAME.int8.json``; the graphs
    ``NAME.int8.STAGE.xml`` + .bin, ``checkpoint.int8_graphs``) and then the record (``checkpoint.write_int8_record``,
    with ``details``). Nothing is written otherwise (``ConfigError`` on ``max_delta``). Returns the check's numbers."""
    from m2occ.model.errors import ConfigError
    from m2occ.model.inference import checkpoint

    if not out.name.endswith(".int8.json"):
        raise ConfigError("out", f"{out}: the int8 graphs are named by their record, NAME.int8.json")
    stages = stages_of(model)
    finals = int8_graphs(out, stages)
    with tempfile.TemporaryDirectory() as tmp:
        fp32 = export_stages(model, Path(tmp) / "fp32")
        feeds = calibration_feeds(model, *calibration)
        empty = [s for s in stages if not feeds[s]]
        if empty:  # e.g. MMR with only full frames to calibrate on
            raise ConfigError("calibration", f"the calibration frames never run the stages {empty}: nothing written")
        staged = {s: quantize_int8(fp32[s], feeds[s], Path(tmp) / finals[s].name) for s in stages}
        res = check_int8(model, staged, *check)
        worst = max(abs(res["diou"]), abs(res["dmiou"]))
        if worst > max_delta:
            raise ConfigError("max_delta", f"int8 moves IoU/mIoU by {worst:.2f} (> {max_delta}) on the check scenes: "
                              "nothing written")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.unlink(missing_ok=True)  # no record names half-replaced graphs: written again last
        for s in stages:
            shutil.move(str(staged[s].with_suffix(".bin")), finals[s].with_suffix(".bin"))
            shutil.move(str(staged[s]), finals[s])
    record = {**(details or {}), "check": {**(details or {}).get("check", {}),
                                           **{k: round(v, 4) for k, v in res.items()}},
              "keep_fp32": list(INT8_KEEP_FP32), "quantised_types": list(INT8_TYPES)}
    checkpoint.write_int8_record(out, weights_sha256, checkpoint_name, stages, record)
    return res
