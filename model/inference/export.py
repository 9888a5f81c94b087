"""Exported graphs of a checkpoint: ONNX (opset 17), the Triton model repository, and the staged graphs we serve.

Two kinds of graph, for two users:

* **The whole graph** (``export_onnx``, ``m2occ export``): ``M2Occ.forward_graph`` behind the Open Inference
  Protocol's tensors, one file that a client or Triton feeds what ``/v2/models/m2occ/infer`` takes (below).
* **The staged graphs** (``export_stages``, the section "staged graphs" further down): what our own runtimes
  (``model.inference.runtime``) serve — the backbone over the present views only, MMR in torch for the missing
  ones, the lifting and decoder on fixed shapes — so that a frame's cost follows the cameras it has (results/runtimes/README.md).
  The int8 graphs (``export_int8``) are of these stages.

The whole graph's tensors:

    inputs   images    UINT8 [B, N, 3, H, W]   (RGB, resized to the config's input; normalised in the graph)
             lidar2img FP32  [B, N, 4, 4]      (for that input size)
             view_mask BOOL  [B, N]            (False = missing: the graph zeroes and reconstructs the view)
             mmr_table INT64 [N, 4]            optional: (left, right, w_left, w_right) per camera
    outputs  labels     UINT8 [B, X, Y, Z]     argmax class
             confidence UINT8 [B, X, Y, Z]     round(255 * max softmax)

Decisions a user should know:
* Shapes are the config's, static except the batch. Missing views are handled inside the graph (no
  data-dependent shapes: ``forward_graph`` documents what that costs; the staged graphs do not pay it).
* ``mmr_table`` (MMR's neighbour ring and strip widths, ``model.network.m2occ.neighbour_table``) depends on the
  calibration through geometry that is no graph op (ring order, edge angles, rounding). It is an ONNX
  initializer that is also a graph input: a runtime that does not feed it (Triton, which sees only the three
  OIP inputs) gets the table of the rig the export was made for (nuScenes, the shipped default, in the
  exporter's ``--rig``); a caller that feeds the table of the frame's own calibration gets eager's results for
  every rig. A baseline checkpoint (no MMR) has no such input.
* ``m2occ export`` checks the graph against eager on real scenes before it reports success
  (``check_against_eager``) and writes nothing half-done (files land atomically, the repository last).
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from model.data.nuscenes import normalize_images
from model.inference.capabilities import openvino_core
from model.inference.checkpoint import INT8_STAGES, int8_graphs
from model.network.caffe_resnet import ModulatedDeformConv
from model.network.lifting import views_per_voxel
from model.network.m2occ import M2Occ, neighbour_table
from model.network.rig import Rig, input_lidar2img

__all__ = ["GRAPH_INPUTS", "GRAPH_OUTPUTS", "OPSET", "STAGES", "BackboneGraph", "DecoderGraph", "GraphModel",
           "OpenVINOStages", "TritonSpec", "export_onnx", "export_stages", "nominal_table", "run_stages", "stage_feeds",
           "triton_config", "write_triton_repository"]

OPSET = 17
DEFORM_OPSET = 19
GRAPH_INPUTS = ("images", "lidar2img", "view_mask", "mmr_table")
GRAPH_OUTPUTS = ("labels", "confidence")
STAGES = INT8_STAGES  # the staged graphs, in the order they run: "backbone", "decoder"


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
    return input_lidar2img((rig or Rig.nuscenes()).subset(list(cfg.camera_names)), cfg)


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
        _trace(graph, args, raw, names, list(GRAPH_OUTPUTS), dynamic)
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


# ---- the staged graphs: what our own runtimes serve (the cost follows the views present) --------------------
#
# ``forward_graph`` above runs the backbone on every camera slot and MMR on every view, so its cost does not fall
# when cameras fail (measured flat within noise at k = 0..5: results/runtimes/README.md). Our runtimes serve two
# graphs instead, with MMR between them in torch (``run_stages``):
#
#   backbone  images UINT8 [V, 3, H, W] (the V present views; V dynamic)  ->  feat_0 .. feat_{L-1} FP32 [V, C, h, w]
#   decoder   feat_0 .. feat_{L-1} FP32 [1, N, C, h, w] (zeros where unusable), lidar2img FP32 [1, N, 4, 4],
#             usable BOOL [1, N]  ->  labels UINT8 [1, X, Y, Z], confidence UINT8 [1, X, Y, Z]   (static shapes)
#
# Why MMR runs in torch between them: it reconstructs only the missing views (one transformer pass over M maps, a
# few ms per view on 2 cores, <= 5 % of a frame), its gathers depend on the calibration (the neighbour table), and
# it costs nothing on a full frame; as a graph it would either decode every view (``reconstruct_all``: dead work on
# a full frame) or need an empty batch, which runtimes handle badly. It runs in fp32 whatever the graphs' precision.


class BackboneGraph(nn.Module):
    """The backbone stage: images uint8 [V, 3, H, W] -> per FPN level, fine to coarse, [V, C, h, w]."""

    def __init__(self, model: M2Occ) -> None:
        super().__init__()
        self.model = model
        self.eval()

    def forward(self, images: torch.Tensor) -> tuple[torch.Tensor, ...]:
        return tuple(self.model.backbone(normalize_images(images)))


class DecoderGraph(nn.Module):
    """The decoder stage: per level feats [1, N, C, h, w], lidar2img [1, N, 4, 4], usable [1, N] bool ->
    (labels uint8 [1, X, Y, Z], confidence uint8 [1, X, Y, Z]); lifting with ``slots`` camera slots per voxel."""

    def __init__(self, model: M2Occ, slots: int) -> None:
        super().__init__()
        self.model = model
        self.slots = slots
        self.eval()

    def forward(self, *args: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        *feats, lidar2img, usable = args
        logits = self.model.decode_graph(list(feats), lidar2img, usable, self.slots)
        conf, labels = logits.softmax(1).max(1)
        return labels.to(torch.uint8), (conf * 255).round().to(torch.uint8)


def level_names(model: M2Occ) -> list[str]:
    """The feature tensors' names between the stages, fine to coarse: feat_0 .. feat_{L-1}."""
    return [f"feat_{i}" for i in range(len(model.cfg.fpn_strides))]


def _stage_example(model: M2Occ, stage: str) -> tuple[torch.Tensor, ...]:
    cfg = model.cfg
    n = len(cfg.camera_names)
    h, w = cfg.image_size
    if stage == "backbone":
        return (torch.randint(0, 256, (2, 3, h, w), dtype=torch.uint8),)
    feats = tuple(torch.randn(1, n, cfg.fpn_channels, h // s, w // s) for s in cfg.fpn_strides)
    usable = torch.ones(1, n, dtype=torch.bool)
    usable[0, 0] = False
    return (*feats, rig_lidar2img(model).unsqueeze(0), usable)


def export_stages(model: M2Occ, folder: Path, rig: Rig | None = None) -> dict[str, Path]:
    """Write ``folder/backbone.onnx`` and ``folder/decoder.onnx`` (each atomically); returns {stage: path}.

    The backbone's batch (the present views) is dynamic; the decoder's shapes are static (one frame,
    ``graph_slots(model, rig)`` camera slots per voxel)."""
    import onnx

    levels = level_names(model)
    specs = {
        "backbone": (BackboneGraph(model), ["images"], levels,
                     {"images": {0: "views"}, **{name: {0: "views"} for name in levels}}),
        "decoder": (DecoderGraph(model, graph_slots(model, rig)), [*levels, "lidar2img", "usable"],
                    list(GRAPH_OUTPUTS), {}),
    }
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for stage in STAGES:
        module, inputs, outputs, dynamic = specs[stage]
        with tempfile.TemporaryDirectory(dir=folder) as tmp:
            raw = Path(tmp) / f"{stage}.onnx"
            _trace(module, _stage_example(model, stage), raw, inputs, outputs, dynamic)
            proto = onnx.load(str(raw))
            onnx.helper.set_model_props(proto, {"m2occ.stage": stage, "m2occ.config": model.cfg.to_json()})
            onnx.checker.check_model(proto)
            onnx.save(proto, str(raw))
            shutil.move(str(raw), folder / f"{stage}.onnx")
        out[stage] = folder / f"{stage}.onnx"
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


def _trace(module: nn.Module, args: tuple[torch.Tensor, ...], out: Path, inputs: list[str], outputs: list[str],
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


Backbone = Callable[[torch.Tensor], list[torch.Tensor]]
Decoder = Callable[[list[torch.Tensor], torch.Tensor, torch.Tensor], tuple[torch.Tensor, torch.Tensor]]


def run_stages(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
               backbone: Backbone, decoder: Decoder) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """One frame through the staged pipeline: ``backbone`` on the present views, MMR (torch, fp32) on the missing
    ones, ``decoder`` on the frame; equal to ``M2Occ.forward`` up to float rounding.

    images uint8 [1, N, 3, H, W]; lidar2img [1, N, 4, 4]; view_mask [1, N] bool, at least one view present.
    ``backbone(images uint8 [V, 3, H, W])`` -> per level [V, C, h, w] float; ``decoder(feats per level
    [1, N, C, h, w] fp32, lidar2img, usable [1, N] bool)`` -> (labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z]).
    Returns (labels, confidence, reconstructed [N] bool).
    """
    cfg = model.cfg
    n = view_mask.shape[1]
    assert images.shape == (1, n, 3, *cfg.image_size), f"images must be [1,N,3,H,W], got {tuple(images.shape)}"
    present = view_mask[0].to(torch.bool)
    idx = present.nonzero().squeeze(1)
    assert idx.numel() > 0, "the staged pipeline needs one present view (a frame without any runs in eager)"
    levels = [lv.float() for lv in backbone(images[0].index_select(0, idx))]
    feats = [lv.new_zeros(n, *lv.shape[1:]).index_copy(0, idx, lv).unsqueeze(0) for lv in levels]
    reconstructed = torch.zeros_like(present)
    if model.mmr is not None and idx.numel() < n:
        table = neighbour_table(lidar2img[0], cfg.image_size, cfg.fpn_strides[-1])
        with torch.inference_mode():
            feats, rec, _, _ = model.mmr(feats, present.unsqueeze(0), [table])
        reconstructed = rec[0]
    labels, conf = decoder(feats, lidar2img, (present | reconstructed).unsqueeze(0))
    return labels, conf, reconstructed


def decoder_feed(names: list[str], feats: list[torch.Tensor], lidar2img: torch.Tensor,
                 usable: torch.Tensor) -> dict[str, np.ndarray]:
    """The decoder graph's inputs by name (``names``: ``level_names``), shapes as in ``run_stages``."""
    return {**{k: f.numpy() for k, f in zip(names, feats, strict=True)},
            "lidar2img": lidar2img.to(torch.float32).numpy(), "usable": usable.numpy()}


def stage_feeds(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor,
                view_mask: torch.Tensor) -> dict[str, dict[str, np.ndarray]]:
    """Each stage's inputs (numpy, by name) for one frame (shapes as in ``run_stages``), computed in eager fp32:
    what int8 calibration runs."""
    feeds: dict[str, dict[str, np.ndarray]] = {}
    names = level_names(model)

    def backbone(imgs: torch.Tensor) -> list[torch.Tensor]:
        feeds["backbone"] = {"images": imgs.numpy()}
        with torch.inference_mode():
            return model.backbone(normalize_images(imgs))

    def decoder(feats: list[torch.Tensor], l2i: torch.Tensor, usable: torch.Tensor):
        feeds["decoder"] = decoder_feed(names, feats, l2i, usable)
        return torch.empty(0), torch.empty(0)

    run_stages(model, images, lidar2img, view_mask, backbone, decoder)
    return feeds


class OpenVINOStages:
    """The two stage graphs compiled by OpenVINO (``graphs``: {stage: ONNX file or IR}), callable as ``run_stages``
    wants (``backbone``, ``decoder``). ``config``: the compile properties (threads, precision hint, cache)."""

    def __init__(self, model: M2Occ, graphs: dict[str, Path], config: dict[str, Any]) -> None:
        core = openvino_core()
        self._levels = level_names(model)
        self._compiled = {s: core.compile_model(str(graphs[s]), "CPU", config) for s in STAGES}
        self._requests = {s: c.create_infer_request() for s, c in self._compiled.items()}

    def backbone(self, images: torch.Tensor) -> list[torch.Tensor]:
        res = self._requests["backbone"].infer({"images": images.numpy()})
        return [torch.from_numpy(np.array(res[o])) for o in self._compiled["backbone"].outputs]

    def decoder(self, feats: list[torch.Tensor], lidar2img: torch.Tensor,
                usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        res = self._requests["decoder"].infer(decoder_feed(self._levels, feats, lidar2img, usable))
        labels, conf = (torch.from_numpy(np.array(res[self._compiled["decoder"].outputs[i]])[0]) for i in (0, 1))
        return labels, conf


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
    """Argmax agreement of the whole ONNX graph (ONNX Runtime, each frame's own ``mmr_table``) with eager ``model``.

    samples: ``OccupancyDataset`` items (images uint8 [N, 3, H, W], lidar2img [N, 4, 4]); masks: [N] bool,
    each run on every sample. Returns the fraction of equal voxels over all of them.
    """
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.log_severity_level = 3
    if threads:
        opts.intra_op_num_threads = threads
    session = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])

    def infer(images: torch.Tensor, l2i: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return torch.from_numpy(session.run(["labels"], whole_graph_feed(model, images, l2i, mask))[0][0])

    equal = total = 0
    for _, ref, got in _eager_and_graph(model, samples, masks, infer):
        equal += int((got == ref).sum())
        total += got.numel()
    return equal / max(total, 1)


def _eager_and_graph(model: M2Occ, samples: list[dict], masks: list[torch.Tensor], infer):
    """(sample, eager labels, graph labels), both uint8 [X, Y, Z], for every sample under every mask.

    ``infer(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4], view_mask [1, N])``: the graph's labels [X, Y, Z].
    """
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        for mask in masks:
            with torch.inference_mode():
                ref = model(normalize_images(images), l2i, mask.unsqueeze(0))["logits"][0].argmax(0).to(torch.uint8)
            yield sample, ref, infer(images, l2i, mask.unsqueeze(0))


def whole_graph_feed(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor,
                     view_mask: torch.Tensor) -> dict[str, np.ndarray]:
    """The whole graph's inputs (numpy, batch 1) for one frame, with the frame's own ``mmr_table``."""
    cfg = model.cfg
    feed = {"images": images.numpy(), "lidar2img": lidar2img.numpy(), "view_mask": view_mask.numpy()}
    if model.mmr is not None:
        feed["mmr_table"] = neighbour_table(lidar2img[0], cfg.image_size, cfg.fpn_strides[-1]).tensor().numpy()
    return feed


def calibration_feeds(model: M2Occ, samples: list[dict], masks: list[torch.Tensor]) -> dict[str, list[dict]]:
    """{stage: its inputs (``stage_feeds``)} for every sample under every mask: what int8 calibration runs. A mask
    without any present view has no staged run (eager serves it) and is skipped."""
    feeds: dict[str, list[dict]] = {s: [] for s in STAGES}
    for sample in samples:
        images, l2i = sample["images"].unsqueeze(0), sample["lidar2img"].unsqueeze(0)
        for mask in masks:
            if not bool(mask.any()):
                continue
            for stage, feed in stage_feeds(model, images, l2i, mask.unsqueeze(0)).items():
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
    from model.network.metrics import OccupancyMetrics

    config: dict[str, Any] = {"INFERENCE_PRECISION_HINT": "f32", "PERFORMANCE_HINT": "LATENCY"}
    if threads:
        config["INFERENCE_NUM_THREADS"] = threads
    stages = OpenVINOStages(model, graphs, config)

    def infer(images: torch.Tensor, l2i: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return run_stages(model, images, l2i, mask, stages.backbone, stages.decoder)[0]

    ref_m, q_m = OccupancyMetrics(), OccupancyMetrics()
    equal = total = 0
    for sample, ref, got in _eager_and_graph(model, samples, [m for m in masks if bool(m.any())], infer):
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
    """Quantise ``model``'s stage graphs to int8 (NNCF, ``quantize_int8``, each on its own inputs over the
    ``calibration`` samples x view masks), check them together against fp32 eager on ``check`` (``check_int8``), and
    only within ``max_delta`` (|dIoU|, |dmIoU|) write them beside ``out`` (the record ``NAME.int8.json``; the graphs
    ``NAME.int8.STAGE.xml`` + .bin, ``checkpoint.int8_graphs``) and then the record (``checkpoint.write_int8_record``,
    with ``details``). Nothing is written otherwise (``ConfigError`` on ``max_delta``). Returns the check's numbers."""
    from model.errors import ConfigError
    from model.inference import checkpoint

    if not out.name.endswith(".int8.json"):
        raise ConfigError("out", f"{out}: the int8 graphs are named by their record, NAME.int8.json")
    finals = int8_graphs(out)
    with tempfile.TemporaryDirectory() as tmp:
        fp32 = export_stages(model, Path(tmp) / "fp32")
        feeds = calibration_feeds(model, *calibration)
        staged = {s: quantize_int8(fp32[s], feeds[s], Path(tmp) / finals[s].name) for s in STAGES}
        res = check_int8(model, staged, *check)
        worst = max(abs(res["diou"]), abs(res["dmiou"]))
        if worst > max_delta:
            raise ConfigError("max_delta", f"int8 moves IoU/mIoU by {worst:.2f} (> {max_delta}) on the check scenes: "
                              "nothing written")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.unlink(missing_ok=True)  # no record names half-replaced graphs: written again last
        for s in STAGES:
            shutil.move(str(staged[s].with_suffix(".bin")), finals[s].with_suffix(".bin"))
            shutil.move(str(staged[s]), finals[s])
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
