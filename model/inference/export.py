"""The whole graph of a checkpoint as ONNX (opset 17; 19 with DCNv2), what Triton and OIP clients run.

``export_onnx`` / ``export_checked`` (``m2occ export``) write ``M2Occ.forward_graph`` behind the Open Inference
Protocol's tensors, one file that a client or Triton feeds what ``/v2/models/m2occ/infer`` takes (below), checked
against eager before it is written (``check_against_eager``). ``trace_onnx`` is the one ONNX exporter call every
graph of this project goes through (the staged graphs our runtimes serve, ``m2occ.model.inference.stages``, too); the
Triton repository is ``m2occ.model.inference.triton``, the int8 graphs ``m2occ.model.inference.int8``.

The whole graph's tensors:

    inputs   images    UINT8 [B, N, 3, H, W]   (RGB, resized to the config's input; normalised in the graph)
             lidar2img FP32  [B, N, 4, 4]      (for that input size)
             view_mask BOOL  [B, N]            (False = missing: the graph zeroes and reconstructs the view)
             mmr_table INT64 [N, 4]            optional: (left, right, w_left, w_right) per camera
             extent    INT64 [N, 2]            optional, only where the config pads (``paper``): each camera's
                                               image h, w from the top left; 0 outside it after normalisation
    outputs  labels     UINT8 [B, X, Y, Z]     argmax class
             confidence UINT8 [B, X, Y, Z]     round(255 * max softmax)

Decisions a user should know:
* Shapes are the config's, static except the batch. Missing views are handled inside the graph (no
  data-dependent shapes: ``forward_graph`` documents what that costs; the staged graphs do not pay it: their
  cost follows the views present).
* ``mmr_table`` (MMR's neighbour ring and strip widths, ``m2occ.model.network.m2occ.neighbour_table``) depends on the
  calibration through geometry that is no graph op (ring order, edge angles, rounding). It is an ONNX
  initializer that is also a graph input: a runtime that does not feed it (Triton, which sees only the three
  OIP inputs) gets the table of the rig the export was made for (nuScenes, the shipped default, in the
  exporter's ``--rig``); a caller that feeds the table of the frame's own calibration gets eager's results for
  every rig. A baseline checkpoint (no MMR) has no such input. ``extent`` likewise: an initializer holding the
  rig's own image extents (nuScenes: 900 of 928 rows) that a caller may override; a config that does not pad has
  no such input.
* ``m2occ export`` checks the graph against eager on real scenes before it reports success
  (``check_against_eager``) and writes nothing half-done (files land atomically, the repository last).
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from m2occ.model.data.nuscenes import full_extent, input_extent, normalize_images
from m2occ.model.network.caffe_resnet import ModulatedDeformConv
from m2occ.model.network.lifting import views_per_voxel
from m2occ.model.network.m2occ import M2Occ, neighbour_table
from m2occ.model.network.rig import Rig, input_lidar2img

__all__ = ["GRAPH_INPUTS", "GRAPH_OUTPUTS", "OPSET", "GraphModel", "agreement", "check_against_eager",
           "eager_and_graph", "export_checked", "export_onnx", "graph_slots", "nominal_table", "rig_lidar2img",
           "trace_onnx", "whole_graph_feed"]

OPSET = 17
DEFORM_OPSET = 19
GRAPH_INPUTS = ("images", "lidar2img", "view_mask", "mmr_table", "extent")
GRAPH_OUTPUTS = ("labels", "confidence")


class GraphModel(nn.Module):
    """The exported signature around ``M2Occ.forward_graph`` (see the module docstring for the tensors)."""

    def __init__(self, model: M2Occ, slots: int) -> None:
        super().__init__()
        self.model = model
        self.slots = slots
        # Eval as a whole: the exporter restores the wrapper's mode afterwards, recursively, onto ``m2occ.model``.
        self.eval()

    def forward(
        self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor, mmr_table: torch.Tensor,
        extent: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """images uint8 [B, N, 3, H, W]; lidar2img [B, N, 4, 4]; view_mask bool [B, N]; mmr_table int64 [N, 4];
        extent int64 [N, 2] (used only where the config pads) -> (labels uint8 [B, X, Y, Z], confidence uint8
        [B, X, Y, Z])."""
        pads = self.model.cfg.input_fit == "pad" and extent is not None
        ext = extent.unsqueeze(0).expand(images.shape[0], -1, -1) if pads else None
        logits = self.model.forward_graph(normalize_images(images, ext), lidar2img, view_mask, mmr_table, self.slots)
        conf, labels = logits.softmax(1).max(1)
        return labels.to(torch.uint8), (conf * 255).round().to(torch.uint8)


def rig_lidar2img(model: M2Occ, rig: Rig | None = None) -> torch.Tensor:
    """[N, 4, 4]: ``rig`` (default nuScenes) at the model's input size, in its camera order."""
    cfg = model.cfg
    return input_lidar2img((rig or Rig.nuscenes()).subset(list(cfg.camera_names)), cfg)


def nominal_extent(model: M2Occ, rig: Rig | None = None) -> torch.Tensor:
    """[N, 2] int64: the image extents of ``rig`` (default nuScenes) in the model's input (its whole input for a
    config that does not pad)."""
    cfg = model.cfg
    cams = (rig or Rig.nuscenes()).subset(list(cfg.camera_names)).cameras
    got = input_extent(cfg, [(c.width, c.height) for c in cams])
    return got if got is not None else full_extent(cfg, len(cams))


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
    return (images, l2i.unsqueeze(0).expand(batch, -1, -1, -1).contiguous(), mask, nominal_table(model),
            nominal_extent(model))


def export_onnx(model: M2Occ, out: Path, rig: Rig | None = None, table_default: bool = True) -> Path:
    """Write the ONNX graph of ``m2occ.model`` to ``out`` (atomically); returns ``out``.

    The batch dimension is dynamic (named ``batch``). ``table_default``: ``mmr_table`` becomes an initializer
    holding ``nominal_table(model, rig)`` that a runtime may override (what Triton gets); without it the
    input is required (``m2occ.model.inference.runtime``: OpenVINO folds an initializer-backed input into a constant). Without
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
        trace_onnx(graph, args, raw, names, list(GRAPH_OUTPUTS), dynamic)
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
        if "extent" in present and table_default:
            proto.graph.initializer.append(onnx.numpy_helper.from_array(nominal_extent(model, rig).numpy(), "extent"))
        onnx.helper.set_model_props(proto, {"m2occ.slots": str(slots), "m2occ.config": model.cfg.to_json()})
        onnx.checker.check_model(proto)
        tmp_out = Path(tmp) / "model.onnx"
        onnx.save(proto, str(tmp_out))
        shutil.move(str(tmp_out), out)
    return out


def _deform_conv_symbolic(g: Any, x: Any, weight: Any, offset: Any, mask: Any, bias: Any, *args: Any) -> Any:
    """``torchvision::deform_conv2d`` as ONNX's ``DeformConv`` (opset 19): the same offset layout ((dy, dx) per
    kernel tap) and mask; checked equal to eager in ONNX Runtime and OpenVINO fp32."""
    from torch.onnx.symbolic_helper import _get_const

    sh, sw, ph, pw, dh, dw, groups, offset_groups = (_get_const(v, "i", "deform_conv2d") for v in args[:8])
    return g.op("DeformConv", x, weight, offset, bias, mask, strides_i=[sh, sw], pads_i=[ph, pw, ph, pw],
                dilations_i=[dh, dw], group_i=groups, offset_group_i=offset_groups)


def _opset(module: nn.Module) -> int:
    """``OPSET``, or 19 for a module with DCNv2 (the paper config's backbone): ONNX has ``DeformConv`` since 19."""
    if any(isinstance(m, ModulatedDeformConv) for m in module.modules()):
        torch.onnx.register_custom_op_symbolic("torchvision::deform_conv2d", _deform_conv_symbolic, DEFORM_OPSET)
        return DEFORM_OPSET
    return OPSET


def trace_onnx(module: nn.Module, args: tuple[torch.Tensor, ...], out: Path, inputs: list[str], outputs: list[str],
               dynamic: dict) -> None:
    """torch.onnx.export of ``module`` at ``OPSET`` (19 with DCNv2; the TorchScript exporter) into ``out``."""
    fastpath = torch.backends.mha.get_fastpath_enabled()
    torch.backends.mha.set_fastpath_enabled(False)  # its fused kernel has no ONNX form; the plain ops do
    try:
        with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
            # the tracer's notes on shape asserts and constant folding: the graph is checked instead
            warnings.simplefilter("ignore")
            torch.onnx.export(module, args, str(out), input_names=inputs, output_names=outputs,
                              dynamic_axes=dynamic or None, opset_version=_opset(module), dynamo=False, do_constant_folding=True)
    finally:
        torch.backends.mha.set_fastpath_enabled(fastpath)


def agreement(a: np.ndarray, b: np.ndarray) -> float:
    """Fraction of equal entries of two label grids of one shape."""
    assert a.shape == b.shape, f"label grids differ in shape: {a.shape} vs {b.shape}"
    return float((a == b).mean())


def check_against_eager(model: M2Occ, onnx_path: Path, samples: list[dict], masks: list[torch.Tensor],
                        threads: int = 0) -> float:
    """Argmax agreement of the whole ONNX graph (ONNX Runtime, each frame's own ``mmr_table``) with eager ``m2occ.model``.

    samples: ``OccupancyDataset`` items (images uint8 [N, 3, H, W], lidar2img [N, 4, 4]); masks: [N] bool,
    each run on every sample. Returns the fraction of equal voxels over all of them.
    """
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.log_severity_level = 3
    if threads:
        opts.intra_op_num_threads = threads
    session = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])

    def infer(images: torch.Tensor, l2i: torch.Tensor, mask: torch.Tensor, extent: torch.Tensor | None) -> torch.Tensor:
        return torch.from_numpy(session.run(["labels"], whole_graph_feed(model, images, l2i, mask, extent))[0][0])

    equal = total = 0
    for _, ref, got in eager_and_graph(model, samples, masks, infer):
        equal += int((got == ref).sum())
        total += got.numel()
    return equal / max(total, 1)


def eager_and_graph(model: M2Occ, samples: list[dict], masks: list[torch.Tensor], infer):
    """(sample, eager labels, graph labels), both uint8 [X, Y, Z], for every sample under every mask.

    ``infer(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4], view_mask [1, N], extent [N, 2] or None)``: the
    graph's labels [X, Y, Z]; ``extent``: the sample's where the config pads (``OccupancyDataset``).
    """
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        extent = sample.get("extent")
        x = normalize_images(images, extent.unsqueeze(0) if extent is not None else None)
        for mask in masks:
            with torch.inference_mode():
                ref = model(x, l2i, mask.unsqueeze(0))["logits"][0].argmax(0).to(torch.uint8)
            yield sample, ref, infer(images, l2i, mask.unsqueeze(0), extent)


def whole_graph_feed(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
                     extent: torch.Tensor | None = None) -> dict[str, np.ndarray]:
    """The whole graph's inputs (numpy, batch 1) for one frame, with the frame's own ``mmr_table`` (and, where
    the config pads, ``extent`` [N, 2]: default the whole input)."""
    cfg = model.cfg
    feed = {"images": images.numpy(), "lidar2img": lidar2img.numpy(), "view_mask": view_mask.numpy()}
    if model.mmr is not None:
        feed["mmr_table"] = neighbour_table(lidar2img[0], cfg.image_size, cfg.fpn_strides[-1]).tensor().numpy()
    if cfg.input_fit == "pad":
        feed["extent"] = (extent if extent is not None else full_extent(cfg, images.shape[1])).numpy()
    return feed


def export_checked(model: M2Occ, out: Path, check: tuple[list[dict], list[torch.Tensor]] | None = None,
                   min_agreement: float = 0.999) -> float | None:
    """Export ``m2occ.model`` to the ONNX file ``out``, compared first with eager on ``check`` (samples, view masks) when
    given: below ``min_agreement`` of voxels equal, nothing is written (``ConfigError`` on ``min_agreement``).
    The file lands whole or not at all (staged beside it, then moved). Returns the agreement (None unchecked)."""
    from m2occ.model.errors import ConfigError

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
