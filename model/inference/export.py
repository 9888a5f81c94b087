"""Exported graphs of a checkpoint: ONNX (opset 17) and the Triton model repository around it.

The graph is ``M2Occ.forward_graph`` behind the Open Inference Protocol's tensors, so a client, Triton or
our own runtime (``model.inference.runtime``) feeds it what ``/v2/models/m2occ/infer`` takes:

    inputs   images    UINT8 [B, N, 3, H, W]   (RGB, resized to the config's input; normalised in the graph)
             lidar2img FP32  [B, N, 4, 4]      (for that input size)
             view_mask BOOL  [B, N]            (False = missing: the graph zeroes and reconstructs the view)
             mmr_table INT64 [N, 4]            optional: (left, right, w_left, w_right) per camera
    outputs  labels     UINT8 [B, X, Y, Z]     argmax class
             confidence UINT8 [B, X, Y, Z]     round(255 * max softmax)

Decisions a user should know:
* Shapes are the config's, static except the batch. Missing views are handled inside the graph (no
  data-dependent shapes: ``forward_graph`` documents what that costs).
* ``mmr_table`` (MMR's neighbour ring and strip widths, ``model.network.m2occ.neighbour_table``) depends on the
  calibration through geometry that is no graph op (ring order, edge angles, rounding). It is an ONNX
  initializer that is also a graph input: a runtime that does not feed it (Triton, which sees only the three
  OIP inputs) gets the table of the rig the export was made for (nuScenes, the shipped default, in the
  exporter's ``--rig``); ``model.inference.runtime`` always feeds the table of the frame's own calibration, so its
  results equal eager's for every rig. A baseline checkpoint (no MMR) has no such input.
* ``m2occ export`` checks the graph against eager on real scenes before it reports success
  (``check_against_eager``) and writes nothing half-done (files land atomically, the repository last).
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from model.data.nuscenes import normalize_images
from model.inference.capabilities import openvino_core
from model.network.lifting import views_per_voxel
from model.network.m2occ import M2Occ, neighbour_table
from model.network.rig import Rig

__all__ = ["GRAPH_INPUTS", "GRAPH_OUTPUTS", "OPSET", "GraphModel", "TritonSpec", "export_onnx", "nominal_table",
           "triton_config", "write_triton_repository"]

OPSET = 17
GRAPH_INPUTS = ("images", "lidar2img", "view_mask", "mmr_table")
GRAPH_OUTPUTS = ("labels", "confidence")


class GraphModel(nn.Module):
    """The exported signature around ``M2Occ.forward_graph`` (see the module docstring for the tensors)."""

    def __init__(self, model: M2Occ, slots: int) -> None:
        super().__init__()
        self.model = model
        self.slots = slots
        # Eval as a whole: the exporter restores the wrapper's mode afterwards, recursively, onto ``model``.
        self.eval()

    def forward(
        self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor, mmr_table: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """images uint8 [B, N, 3, H, W]; lidar2img [B, N, 4, 4]; view_mask bool [B, N]; mmr_table int64 [N, 4]
        -> (labels uint8 [B, X, Y, Z], confidence uint8 [B, X, Y, Z])."""
        logits = self.model.forward_graph(normalize_images(images), lidar2img, view_mask, mmr_table, self.slots)
        conf, labels = logits.softmax(1).max(1)
        return labels.to(torch.uint8), (conf * 255).round().to(torch.uint8)


def rig_lidar2img(model: M2Occ, rig: Rig | None = None) -> torch.Tensor:
    """[N, 4, 4]: ``rig`` (default nuScenes) at the model's input size, in its camera order."""
    cfg = model.cfg
    return (rig or Rig.nuscenes()).subset(list(cfg.camera_names)).lidar2img(cfg.image_size)


def nominal_table(model: M2Occ, rig: Rig | None = None) -> torch.Tensor:
    """[N, 4] int64: the neighbour table of ``rig`` (default nuScenes) at the model's input size."""
    cfg = model.cfg
    return neighbour_table(rig_lidar2img(model, rig), cfg.image_size, cfg.fpn_strides[-1]).tensor()


def graph_slots(model: M2Occ, rig: Rig | None = None) -> int:
    """Camera slots per voxel the graph is built with: the most cameras that see one voxel in ``rig``."""
    cfg = model.cfg
    return max(1, views_per_voxel(cfg.pc_range, cfg.volume_sizes, rig_lidar2img(model, rig).unsqueeze(0),
                                  cfg.image_size))


def example_inputs(model: M2Occ, batch: int = 1) -> tuple[torch.Tensor, ...]:
    cfg = model.cfg
    n = len(cfg.camera_names)
    l2i = rig_lidar2img(model)
    images = torch.randint(0, 256, (batch, n, 3, *cfg.image_size), dtype=torch.uint8)
    mask = torch.ones(batch, n, dtype=torch.bool)
    mask[:, 0] = False  # a missing view, so that MMR's path is traced with a real mask
    return images, l2i.unsqueeze(0).expand(batch, -1, -1, -1).contiguous(), mask, nominal_table(model)


def export_onnx(model: M2Occ, out: Path, rig: Rig | None = None, table_default: bool = True) -> Path:
    """Write the ONNX graph of ``model`` to ``out`` (atomically); returns ``out``.

    The batch dimension is dynamic (named ``batch``). ``table_default``: ``mmr_table`` becomes an initializer
    holding ``nominal_table(model, rig)`` that a runtime may override (what Triton gets); without it the
    input is required (``model.inference.runtime``: OpenVINO folds an initializer-backed input into a constant). Without
    MMR the input does not exist.
    """
    import onnx

    slots = graph_slots(model, rig)
    graph = GraphModel(model, slots)
    args = example_inputs(model)
    names = list(GRAPH_INPUTS)
    dynamic = {"images": {0: "batch"}, "lidar2img": {0: "batch"}, "view_mask": {0: "batch"},
               "labels": {0: "batch"}, "confidence": {0: "batch"}}
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
        raw = Path(tmp) / "raw.onnx"
        fastpath = torch.backends.mha.get_fastpath_enabled()
        torch.backends.mha.set_fastpath_enabled(False)  # its fused kernel has no ONNX form; the plain ops do
        try:
            with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
                # the tracer's notes on shape asserts and constant folding: the graph is checked instead
                warnings.simplefilter("ignore")
                torch.onnx.export(graph, args, str(raw), input_names=names, output_names=list(GRAPH_OUTPUTS),
                                  dynamic_axes=dynamic, opset_version=OPSET, dynamo=False, do_constant_folding=True)
        finally:
            torch.backends.mha.set_fastpath_enabled(fastpath)
        proto = onnx.load(str(raw))
        grid = model.cfg.grid_size
        for out_value in proto.graph.output:  # the tracer leaves the grid's dims symbolic: they are the config's
            dims = out_value.type.tensor_type.shape.dim
            for d, size in zip(dims[1:], grid, strict=True):
                d.ClearField("dim_param")
                d.dim_value = size
        present = {i.name for i in proto.graph.input}
        if "mmr_table" in present and table_default:
            table = nominal_table(model, rig).numpy()
            proto.graph.initializer.append(onnx.numpy_helper.from_array(table, "mmr_table"))
        onnx.helper.set_model_props(proto, {"m2occ.slots": str(slots), "m2occ.config": model.cfg.to_json()})
        onnx.checker.check_model(proto)
        tmp_out = Path(tmp) / "model.onnx"
        onnx.save(proto, str(tmp_out))
        shutil.move(str(tmp_out), out)
    return out


@dataclass(frozen=True)
class TritonSpec:
    """What the Triton repository's config says: the OIP tensors of ``model`` and the batcher."""

    name: str
    max_batch_size: int
    preferred_batch_sizes: tuple[int, ...]
    max_queue_delay_us: int
    inputs: tuple[tuple[str, str, tuple[int, ...]], ...]  # (name, Triton data type, dims without batch)
    outputs: tuple[tuple[str, str, tuple[int, ...]], ...]


def triton_spec(model: M2Occ, max_batch_size: int = 4, max_queue_delay_us: int = 2000) -> TritonSpec:
    cfg = model.cfg
    n = len(cfg.camera_names)
    h, w = cfg.image_size
    grid = tuple(cfg.grid_size)
    inputs = (("images", "TYPE_UINT8", (n, 3, h, w)), ("lidar2img", "TYPE_FP32", (n, 4, 4)),
              ("view_mask", "TYPE_BOOL", (n,)))
    outputs = tuple((name, "TYPE_UINT8", grid) for name in GRAPH_OUTPUTS)
    sizes = tuple(s for s in (1, 2, 4, 8) if s <= max_batch_size)
    return TritonSpec("m2occ", max_batch_size, sizes, max_queue_delay_us, inputs, outputs)


def triton_config(spec: TritonSpec) -> str:
    """config.pbtxt text for the ONNX Runtime backend (KIND_CPU; Triton moves it to a GPU if it has one)."""

    def tensors(key: str, items: tuple[tuple[str, str, tuple[int, ...]], ...]) -> str:
        body = ",\n".join(f'  {{ name: "{n}" data_type: {t} dims: [ {", ".join(map(str, d))} ] }}' for n, t, d in items)
        return f"{key} [\n{body}\n]"

    return "\n".join([
        f'name: "{spec.name}"',
        'backend: "onnxruntime"',
        f"max_batch_size: {spec.max_batch_size}",
        tensors("input", spec.inputs),
        tensors("output", spec.outputs),
        "dynamic_batching {",
        f"  preferred_batch_size: [ {', '.join(map(str, spec.preferred_batch_sizes))} ]",
        f"  max_queue_delay_microseconds: {spec.max_queue_delay_us}",
        "}",
        "instance_group [ { count: 1 kind: KIND_CPU } ]",
        "",
    ])


def write_triton_repository(onnx_path: Path, repo: Path, spec: TritonSpec) -> Path:
    """``repo/<name>/config.pbtxt`` + ``repo/<name>/1/model.onnx``; built beside and moved in whole."""
    repo.mkdir(parents=True, exist_ok=True)
    final = repo / spec.name
    with tempfile.TemporaryDirectory(dir=repo) as tmp:
        staged = Path(tmp) / spec.name
        (staged / "1").mkdir(parents=True)
        shutil.copyfile(onnx_path, staged / "1" / "model.onnx")
        (staged / "config.pbtxt").write_text(triton_config(spec))
        if final.exists():
            shutil.rmtree(final)
        shutil.move(str(staged), final)
    return final


def agreement(a: np.ndarray, b: np.ndarray) -> float:
    """Fraction of equal entries of two label grids of one shape."""
    assert a.shape == b.shape, f"label grids differ in shape: {a.shape} vs {b.shape}"
    return float((a == b).mean())


def check_against_eager(model: M2Occ, onnx_path: Path, samples: list[dict], masks: list[torch.Tensor],
                        threads: int = 0) -> float:
    """Argmax agreement of the ONNX graph (ONNX Runtime, each frame's own ``mmr_table``) with eager ``model``.

    samples: ``OccupancyDataset`` items (images uint8 [N, 3, H, W], lidar2img [N, 4, 4]); masks: [N] bool,
    each run on every sample. Returns the fraction of equal voxels over all of them.
    """
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.log_severity_level = 3
    if threads:
        opts.intra_op_num_threads = threads
    session = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])
    equal = total = 0
    for _, ref, got in _eager_and_graph(model, samples, masks, lambda feed: session.run(["labels"], feed)[0]):
        equal += int((got == ref).sum())
        total += got.numel()
    return equal / max(total, 1)


def _eager_and_graph(model: M2Occ, samples: list[dict], masks: list[torch.Tensor], infer):
    """(sample, eager labels, graph labels), both uint8 [X, Y, Z], for every sample under every mask.

    ``infer(feed)``: the graph's ``labels`` output [1, X, Y, Z] for one ``calibration_feeds`` feed.
    """
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        for mask, feed in zip(masks, calibration_feeds(model, [sample], masks), strict=True):
            with torch.inference_mode():
                ref = model(normalize_images(images), l2i, mask.unsqueeze(0))["logits"][0].argmax(0).to(torch.uint8)
            yield sample, ref, torch.from_numpy(np.asarray(infer(feed))[0])


def calibration_feeds(model: M2Occ, samples: list[dict], masks: list[torch.Tensor]) -> list[dict[str, np.ndarray]]:
    """The graph's inputs (numpy, batch 1) for every sample under every mask: what int8 calibration runs."""
    cfg = model.cfg
    feeds = []
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        for mask in masks:
            feed = {"images": images.numpy(), "lidar2img": l2i.numpy(), "view_mask": mask.unsqueeze(0).numpy()}
            if model.mmr is not None:
                feed["mmr_table"] = neighbour_table(l2i[0], cfg.image_size, cfg.fpn_strides[-1]).tensor().numpy()
            feeds.append(feed)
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

    ``feeds``: calibration inputs (``calibration_feeds``). Only ``INT8_TYPES`` are quantised, and of them not
    those whose name contains one of ``keep_fp32``. Written atomically (both files, the .xml last).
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


def check_int8(model: M2Occ, ir_path: Path, samples: list[dict], masks: list[torch.Tensor],
               threads: int = 0) -> dict[str, float]:
    """The int8 graph against fp32 eager on ``samples`` x ``masks``: IoU / mIoU of each over all of them, their
    differences and the argmax agreement (``{"iou", "miou", "iou_int8", "miou_int8", "diou", "dmiou",
    "agreement"}``). ``samples`` need labels (``OccupancyDataset`` items)."""
    from model.network.metrics import OccupancyMetrics

    config = {"INFERENCE_PRECISION_HINT": "f32", "PERFORMANCE_HINT": "LATENCY"}
    if threads:
        config["INFERENCE_NUM_THREADS"] = threads
    compiled = openvino_core().compile_model(str(ir_path), "CPU", config)
    request = compiled.create_infer_request()
    ref_m, q_m = OccupancyMetrics(), OccupancyMetrics()
    equal = total = 0
    for sample, ref, got in _eager_and_graph(model, samples, masks,
                                             lambda feed: request.infer(feed)[compiled.outputs[0]]):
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
    """Quantise ``model``'s graph to int8 (NNCF, ``quantize_int8``) on the ``calibration`` (samples, view masks),
    check it against fp32 eager on ``check`` (``check_int8``), and only within ``max_delta`` (|dIoU|, |dmIoU|)
    write ``out`` (an OpenVINO IR: .xml + .bin) and its record (``checkpoint.write_int8_record``, with
    ``details``). Nothing is written otherwise (``ConfigError`` on ``max_delta``). Returns the check's numbers."""
    from model.errors import ConfigError
    from model.inference import checkpoint

    if not out.name.endswith(".xml"):
        raise ConfigError("out", f"{out}: the int8 graph is an OpenVINO IR, its name must end in .xml")
    with tempfile.TemporaryDirectory() as tmp:
        onnx = export_onnx(model, Path(tmp) / "fp32.onnx", table_default=False)
        staged = quantize_int8(onnx, calibration_feeds(model, *calibration), Path(tmp) / out.name)
        res = check_int8(model, staged, *check)
        worst = max(abs(res["diou"]), abs(res["dmiou"]))
        if worst > max_delta:
            raise ConfigError("max_delta", f"int8 moves IoU/mIoU by {worst:.2f} (> {max_delta}) on the check scenes: "
                              "nothing written")
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(staged.with_suffix(".bin")), out.with_suffix(".bin"))
        shutil.move(str(staged), out)
    record = {**(details or {}), "check": {**(details or {}).get("check", {}),
                                           **{k: round(v, 4) for k, v in res.items()}},
              "keep_fp32": list(INT8_KEEP_FP32), "quantised_types": list(INT8_TYPES)}
    checkpoint.write_int8_record(out, weights_sha256, checkpoint_name, record)
    return res


def export_checked(model: M2Occ, out: Path, check: tuple[list[dict], list[torch.Tensor]] | None = None,
                   min_agreement: float = 0.999) -> float | None:
    """Export ``model`` to the ONNX file ``out``, compared first with eager on ``check`` (samples, view masks) when
    given: below ``min_agreement`` of voxels equal, nothing is written (``ConfigError`` on ``min_agreement``).
    The file lands whole or not at all (staged beside it, then moved). Returns the agreement (None unchecked)."""
    from model.errors import ConfigError

    with tempfile.TemporaryDirectory(dir=out.parent if out.parent.exists() else None) as tmp:
        staged = export_onnx(model, Path(tmp) / out.name)
        agree = None
        if check is not None and check[0]:
            agree = check_against_eager(model, staged, *check)
            if agree < min_agreement:
                raise ConfigError("min_agreement", f"the graph agrees with eager on {100 * agree:.3f} % of voxels, "
                                  f"below {100 * min_agreement:.2f} %: nothing written")
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(staged), out)
    return agree
