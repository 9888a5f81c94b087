"""The staged graphs our own runtimes serve: a frame's cost follows the cameras it has.

The whole graph (``m2occ.model.inference.export``, what Triton serves) runs the backbone on every camera slot and MMR
on every view, so its cost does not fall when cameras fail. Our runtimes (``m2occ.model.inference.runtime``) run three
stages instead, each a graph of its own (``export_stages``), one after the other (``run_stages``):

    backbone  images UINT8 [V, 3, H, W] (the V present views), and where the config pads extent INT64 [V, 2]
              (each view's h, w in the input: ``input_extent``)     ->  feat_0 .. feat_{L-1} FP32 [V, C, h, w]
    mmr       feat_0 .. feat_{L-1} FP32 [1, N, C, h, w] (zeros where missing), present BOOL [1, N],
              table INT64 [N, 4] (the frame's neighbour table), targets INT64 [M] (the missing cameras, M >= 1)
              ->  filled_0 .. filled_{L-1} FP32 [1, N, C, h, w] (the missing views reconstructed)
    decoder   feat_0 .. feat_{L-1} FP32 [1, N, C, h, w] (zeros where unusable), lidar2img FP32 [1, N, 4, 4],
              usable BOOL [1, N]  ->  labels UINT8 [1, X, Y, Z], confidence UINT8 [1, X, Y, Z]   (static shapes)

Decisions a user should know:
* MMR runs only when a view is missing, on the missing views only (one decoder pass of batch M): a full frame
  pays nothing for it. A checkpoint without MMR (the SurroundOcc baseline, or a converted checkpoint whose MMR is
  untrained) has no MMR stage.
* MMR is a graph, not torch between two graphs: in torch it cost 5.8 ms of a 102 ms frame at one missing view on
  an AMD EPYC Zen 4 (OpenVINO int8), about what the backbone saves on the view it does not run, so one camera
  down was no faster than none (results/runtimes/README.md has the breakdown).
* OpenVINO serves the backbone from one graph per view count (1..N) and MMR from one per missing-view count
  (1..N-1), static shapes, 10-18 % faster than a dynamic batch there; they are compiled in the background once a
  runtime is chosen, the dynamic graphs serving until then (``OpenVINOStages``). The decoder is one static graph.
* The neighbour table depends on the calibration through geometry that is no graph op (ring order, edge angles,
  rounding: ``m2occ.model.network.m2occ.neighbour_table``, cached per calibration); it is an input, so every rig gets
  eager's answer.
* A config that pads its images (``input_fit="pad"``, the ``paper`` network) pads as SurroundOcc does: normalised,
  then exactly 0 (``normalize_images`` with the views' extent, in the backbone graph); the uint8 images' padding
  (``PAD_PIXEL``) never reaches the network. Without an extent the whole input is image.
* The decoder samples a fixed number of cameras per voxel (``export.graph_slots``); the runtime sends a frame
  that needs more, or has no camera at all, to eager instead (``GraphRuntime``).
"""

from __future__ import annotations

import shutil
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
from torch import nn

from m2occ.model.data.nuscenes import full_extent, normalize_images
from m2occ.model.inference.capabilities import openvino_core
from m2occ.model.inference.checkpoint import INT8_STAGES
from m2occ.model.inference.export import GRAPH_OUTPUTS, graph_slots, rig_lidar2img, trace_onnx
from m2occ.model.inference.ort_ops import session_sources
from m2occ.model.network.m2occ import M2Occ, neighbour_table
from m2occ.model.network.rig import Rig

__all__ = ["STAGES", "BackboneGraph", "DecoderGraph", "MMRGraph", "OpenVINOStages", "OrtStages", "Stages",
           "TorchStages", "backbone_feed", "check_backbone_inputs", "decoder_feed", "export_stages", "level_names",
           "mmr_feed", "run_stages", "stage_feeds", "stages_of", "takes_extent"]

STAGES = INT8_STAGES  # every stage, in the order they run: "backbone", "mmr", "decoder"


def stages_of(model: M2Occ) -> tuple[str, ...]:
    """The stages ``m2occ.model`` has: all of ``STAGES``, or without "mmr" when it has no MMR."""
    return tuple(s for s in STAGES if s != "mmr" or model.mmr is not None)


def takes_extent(model: M2Occ) -> bool:
    """Whether ``m2occ.model``'s backbone stage takes the views' ``extent`` (its config pads its images)."""
    return model.cfg.input_fit == "pad"


def level_names(model: M2Occ) -> list[str]:
    """The feature tensors' names between the stages, fine to coarse: feat_0 .. feat_{L-1}."""
    return [f"feat_{i}" for i in range(len(model.cfg.fpn_strides))]


def filled_names(model: M2Occ) -> list[str]:
    """The MMR stage's outputs, fine to coarse: filled_0 .. filled_{L-1} (the decoder's feat_i)."""
    return [f"filled_{i}" for i in range(len(model.cfg.fpn_strides))]


class BackboneGraph(nn.Module):
    """The backbone stage: images uint8 [V, 3, H, W] (and extent int64 [V, 2] where the config pads: 0 outside it
    after normalisation) -> per FPN level, fine to coarse, [V, C, h, w]."""

    def __init__(self, model: M2Occ) -> None:
        super().__init__()
        self.model = model
        self.eval()

    def forward(self, images: torch.Tensor, extent: torch.Tensor | None = None) -> tuple[torch.Tensor, ...]:
        return tuple(self.model.backbone(normalize_images(images, extent)))


class MMRGraph(nn.Module):
    """The MMR stage (``MaskedReconstruction.reconstruct_views``): per level feats [1, N, C, h, w], present
    [1, N] bool, table [N, 4] int64, targets [M] int64 -> per level feats [1, N, C, h, w], targets filled in."""

    def __init__(self, model: M2Occ) -> None:
        super().__init__()
        assert model.mmr is not None, "a model without MMR has no MMR stage"
        self.mmr = model.mmr
        self.eval()

    def forward(self, *args: torch.Tensor) -> tuple[torch.Tensor, ...]:
        *feats, present, table, targets = args
        return tuple(self.mmr.reconstruct_views(list(feats), present, table, targets))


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


def _example_feats(model: M2Occ, present: torch.Tensor) -> tuple[torch.Tensor, ...]:
    cfg = model.cfg
    n = present.shape[1]
    h, w = cfg.image_size
    return tuple(torch.randn(1, n, cfg.fpn_channels, h // s, w // s) * present.view(1, n, 1, 1, 1)
                 for s in cfg.fpn_strides)


def _stage_example(model: M2Occ, stage: str) -> tuple[torch.Tensor, ...]:
    cfg = model.cfg
    n = len(cfg.camera_names)
    present = torch.ones(1, n, dtype=torch.bool)
    present[0, :2] = False
    if stage == "backbone":
        images = torch.randint(0, 256, (2, 3, *cfg.image_size), dtype=torch.uint8)
        if not takes_extent(model):
            return (images,)
        return images, full_extent(cfg, 2) - torch.tensor([[cfg.fpn_strides[-1], 0], [0, 0]])
    l2i = rig_lidar2img(model)
    if stage == "mmr":
        table = neighbour_table(l2i, cfg.image_size, cfg.fpn_strides[-1]).tensor()
        return (*_example_feats(model, present), present, table, (~present[0]).nonzero().squeeze(1))
    return (*_example_feats(model, present), l2i.unsqueeze(0), present)


def _stage_spec(model: M2Occ, stage: str, rig: Rig | None) -> tuple[nn.Module, list[str], list[str], dict]:
    """(module, input names, output names, dynamic axes) of one stage's graph."""
    levels = level_names(model)
    if stage == "backbone":
        inputs = ["images", "extent"] if takes_extent(model) else ["images"]
        return (BackboneGraph(model), inputs, levels, {**{name: {0: "views"} for name in [*inputs, *levels]}})
    if stage == "mmr":
        return MMRGraph(model), [*levels, "present", "table", "targets"], filled_names(model), {"targets": {0: "missing"}}
    return (DecoderGraph(model, graph_slots(model, rig)), [*levels, "lidar2img", "usable"], list(GRAPH_OUTPUTS), {})


def export_stages(model: M2Occ, folder: Path, rig: Rig | None = None) -> dict[str, Path]:
    """Write ``folder/STAGE.onnx`` for each of ``stages_of(model)`` (each atomically); returns {stage: path}.

    The backbone's batch (the present views) and MMR's targets are dynamic (the OpenVINO runtime fixes them per
    count when it compiles); the decoder's shapes are static (one frame, ``graph_slots(model, rig)`` camera slots
    per voxel)."""
    import onnx

    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for stage in stages_of(model):
        module, inputs, outputs, dynamic = _stage_spec(model, stage, rig)
        with tempfile.TemporaryDirectory(dir=folder) as tmp:
            raw = Path(tmp) / f"{stage}.onnx"
            trace_onnx(module, _stage_example(model, stage), raw, inputs, outputs, dynamic)
            proto = onnx.load(str(raw))
            onnx.helper.set_model_props(proto, {"m2occ.stage": stage, "m2occ.config": model.cfg.to_json()})
            onnx.checker.check_model(proto)
            onnx.save(proto, str(raw))
            shutil.move(str(raw), folder / f"{stage}.onnx")
        out[stage] = folder / f"{stage}.onnx"
    return out


def check_backbone_inputs(model: M2Occ, inputs: list[str], path: Path) -> None:
    """``ConfigError`` when the backbone graph at ``path`` (its input names ``inputs``) was not made for ``m2occ.model``'s
    padding: a graph exported before the extent input (an older ``m2occ export --stages``) would pad inexactly."""
    from m2occ.model.errors import ConfigError

    want = ["images", "extent"] if takes_extent(model) else ["images"]
    if sorted(inputs) != sorted(want):
        raise ConfigError("graphs", f"the backbone graph {path} takes {sorted(inputs)}, this model's takes {want}: "
                          "export it again (m2occ export --stages --checkpoint CHECKPOINT)")


class Stages(Protocol):
    """What ``run_stages`` calls, one method per stage, torch tensors in and out (on the CPU)."""

    def backbone(self, images: torch.Tensor, extent: torch.Tensor | None) -> list[torch.Tensor]:
        """images uint8 [V, 3, H, W], extent int64 [V, 2] (None: the config does not pad) -> per level
        [V, C, h, w] float."""
        ...

    def mmr(self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
            targets: torch.Tensor) -> list[torch.Tensor]:
        """As ``MMRGraph``: per level [1, N, C, h, w], present [1, N], table [N, 4], targets [M] -> per level."""
        ...

    def decoder(self, feats: list[torch.Tensor], lidar2img: torch.Tensor,
                usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """per level [1, N, C, h, w] fp32, lidar2img [1, N, 4, 4], usable [1, N] -> (labels, confidence) uint8
        [X, Y, Z]."""
        ...


def run_stages(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
               stages: Stages, extent: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """One frame through the staged pipeline: the backbone on the present views, MMR on the missing ones (when
    the model has MMR), the decoder on the frame; equal to ``M2Occ.forward`` up to float rounding.

    images uint8 [1, N, 3, H, W]; lidar2img [1, N, 4, 4]; view_mask [1, N] bool, at least one view present;
    extent int64 [N, 2] for a config that pads (default: the whole input), None otherwise.
    Returns (labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z], reconstructed [N] bool).
    """
    cfg = model.cfg
    n = view_mask.shape[1]
    assert images.shape == (1, n, 3, *cfg.image_size), f"images must be [1,N,3,H,W], got {tuple(images.shape)}"
    present = view_mask[0].to(torch.bool)
    idx = present.nonzero().squeeze(1)
    assert idx.numel() > 0, "the staged pipeline needs one present view (a frame without any runs in eager)"
    if takes_extent(model):
        extent = full_extent(cfg, n) if extent is None else extent
        assert extent.shape == (n, 2), f"extent must be [N,2], got {tuple(extent.shape)}"
    else:
        assert extent is None, "this config does not pad its images: it takes no extent"
    if idx.numel() == n:  # a full frame: the backbone's batch is the frame, nothing to copy
        feats = [lv.float().unsqueeze(0) for lv in stages.backbone(images[0], extent)]
        return (*stages.decoder(feats, lidar2img, present.unsqueeze(0)), torch.zeros_like(present))
    sub = extent.index_select(0, idx) if extent is not None else None
    levels = [lv.float() for lv in stages.backbone(images[0].index_select(0, idx), sub)]
    feats = [lv.new_zeros(n, *lv.shape[1:]).index_copy(0, idx, lv).unsqueeze(0) for lv in levels]
    reconstructed = torch.zeros_like(present)
    if model.mmr is not None:
        table = neighbour_table(lidar2img[0], cfg.image_size, cfg.fpn_strides[-1]).tensor()
        feats = stages.mmr(feats, present.unsqueeze(0), table, (~present).nonzero().squeeze(1))
        reconstructed = ~present  # every missing view is reconstructed (``MaskedReconstruction``)
    labels, conf = stages.decoder(feats, lidar2img, (present | reconstructed).unsqueeze(0))
    return labels, conf, reconstructed


def backbone_feed(images: torch.Tensor, extent: torch.Tensor | None) -> dict[str, np.ndarray]:
    """The backbone graph's inputs by name, shapes as in ``Stages.backbone`` (no extent: the config does not pad)."""
    return {"images": images.numpy(), **({"extent": extent.numpy()} if extent is not None else {})}


def decoder_feed(names: list[str], feats: list[torch.Tensor], lidar2img: torch.Tensor,
                 usable: torch.Tensor) -> dict[str, np.ndarray]:
    """The decoder graph's inputs by name (``names``: ``level_names``), shapes as in ``run_stages``."""
    return {**{k: f.numpy() for k, f in zip(names, feats, strict=True)},
            "lidar2img": lidar2img.to(torch.float32).numpy(), "usable": usable.numpy()}


def mmr_feed(names: list[str], feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
             targets: torch.Tensor) -> dict[str, np.ndarray]:
    """The MMR graph's inputs by name (``names``: ``level_names``), shapes as in ``Stages.mmr``."""
    return {**{k: f.numpy() for k, f in zip(names, feats, strict=True)}, "present": present.numpy(),
            "table": table.numpy(), "targets": targets.numpy()}


class TorchStages:
    """The stages in torch: the modules themselves (default), or compiled ones (``CompiledGraph``); fp32, or bf16
    by autocast on ``device``. Outputs come back to the CPU in fp32 (labels uint8). ``slots``: the decoder's camera
    slots per voxel (default ``graph_slots(model)``)."""

    def __init__(self, model: M2Occ, device: str = "cpu", precision: str = "fp32", compile_graphs: bool = False,
                 slots: int | None = None) -> None:
        self.device = device
        self.precision = precision
        self._bb: nn.Module = BackboneGraph(model)
        self._mmr: nn.Module | None = MMRGraph(model) if model.mmr is not None else None
        self._dec: nn.Module = DecoderGraph(model, slots or graph_slots(model))
        if compile_graphs:
            self._bb = torch.compile(self._bb, dynamic=True)
            self._mmr = torch.compile(self._mmr, dynamic=True) if self._mmr is not None else None
            self._dec = torch.compile(self._dec)

    def _autocast(self) -> torch.autocast:
        return torch.autocast(self.device.split(":")[0], torch.bfloat16, enabled=self.precision == "bf16")

    def backbone(self, images: torch.Tensor, extent: torch.Tensor | None) -> list[torch.Tensor]:
        ext = extent.to(self.device) if extent is not None else None
        with torch.inference_mode(), self._autocast():
            return [f.float().cpu() for f in self._bb(images.to(self.device), ext)]

    def mmr(self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
            targets: torch.Tensor) -> list[torch.Tensor]:
        assert self._mmr is not None, "this model has no MMR stage"
        dev = self.device
        with torch.inference_mode(), self._autocast():
            out = self._mmr(*(f.to(dev) for f in feats), present.to(dev), table.to(dev), targets.to(dev))
        return [f.float().cpu() for f in out]

    def decoder(self, feats: list[torch.Tensor], lidar2img: torch.Tensor,
                usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        dev = self.device
        with torch.inference_mode(), self._autocast():
            labels, conf = self._dec(*(f.to(dev) for f in feats), lidar2img.to(dev), usable.to(dev))
        return labels[0].cpu(), conf[0].cpu()


def stage_feeds(model: M2Occ, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
                torch_stages: TorchStages | None = None,
                extent: torch.Tensor | None = None) -> dict[str, dict[str, np.ndarray]]:
    """Each stage's inputs (numpy, by name) for one frame (shapes as in ``run_stages``), computed in eager fp32 by
    ``torch_stages`` (default: made here; a caller with many frames passes one): what int8 calibration runs. A stage
    the frame does not run (MMR on a full frame) has no entry."""
    feeds: dict[str, dict[str, np.ndarray]] = {}
    names = level_names(model)
    torch_stages = torch_stages or TorchStages(model)

    class Recording:
        def backbone(self, imgs: torch.Tensor, ext: torch.Tensor | None) -> list[torch.Tensor]:
            feeds["backbone"] = backbone_feed(imgs, ext)
            return torch_stages.backbone(imgs, ext)

        def mmr(self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
                targets: torch.Tensor) -> list[torch.Tensor]:
            feeds["mmr"] = mmr_feed(names, feats, present, table, targets)
            return torch_stages.mmr(feats, present, table, targets)

        def decoder(self, feats: list[torch.Tensor], l2i: torch.Tensor,
                    usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
            feeds["decoder"] = decoder_feed(names, feats, l2i, usable)
            return torch.empty(0), torch.empty(0)

    run_stages(model, images, lidar2img, view_mask, Recording(), extent)
    return feeds


@dataclass
class _Compiled:
    model: Any  # openvino.CompiledModel
    request: Any  # its InferRequest
    outputs: list  # its output ports, in order


class OpenVINOStages:
    """The stage graphs compiled by OpenVINO (``graphs``: {stage: ONNX file or IR}, every stage of
    ``stages_of(model)``), as ``Stages``. ``config``: the compile properties (threads, precision hint, cache).

    Compiled at once: the backbone and MMR with their dynamic batch, and the decoder (static). ``specialise`` then
    compiles the backbone once per view count and MMR once per missing-view count, static shapes, which OpenVINO
    runs 10-18 % faster than the dynamic batch (int8 backbone at 5 and 3 views on an AMD EPYC Zen 4,
    results/runtimes/README.md); each count uses its static graph from the moment it is compiled. It is not done in
    the constructor because it is 12 compiles instead of 3 (8.7 s instead of ~2 s for the int8 m2occ-small): the
    runtime that is chosen specialises in the background (``GraphRuntime.specialise_in_background``), the
    candidates ``auto`` only times never do."""

    def __init__(self, model: M2Occ, graphs: dict[str, Path], config: dict[str, Any]) -> None:
        self._core = openvino_core()
        self._config = config
        self._n = len(model.cfg.camera_names)
        self._image = [3, *model.cfg.image_size]
        self._levels = level_names(model)
        missing = [s for s in stages_of(model) if s not in graphs]
        assert not missing, f"no graph for the stages {missing}"
        self._graphs = {s: self._core.read_model(str(graphs[s])) for s in stages_of(model)}
        self._extent = takes_extent(model)
        check_backbone_inputs(model, [i.get_any_name() for i in self._graphs["backbone"].inputs], graphs["backbone"])
        self._backbone_any = self._compile("backbone")
        self._mmr_any = self._compile("mmr") if "mmr" in self._graphs else None
        self._decoder = self._compile("decoder")
        self._backbone: dict[int, _Compiled] = {}  # view count -> its static graph, once compiled
        self._mmr: dict[int, _Compiled] = {}  # missing-view count -> its static graph, once compiled
        self.specialised = threading.Event()

    def _compile(self, stage: str, shapes: dict[str, list[int]] | None = None) -> _Compiled:
        graph = self._graphs[stage]
        if shapes:
            graph = graph.clone()
            graph.reshape(shapes)
        c = self._core.compile_model(graph, "CPU", self._config)
        return _Compiled(c, c.create_infer_request(), list(c.outputs))

    def specialise(self, stop: threading.Event | None = None) -> None:
        """Compile the static graph of every view count (the full frame first) and missing-view count (one first),
        each in use as soon as it is compiled; sets ``specialised`` when all are. ``stop``: when set, return after
        the graph being compiled (the dynamic graphs go on serving the counts left)."""
        todo = [("backbone", v, {"images": [v, *self._image], **({"extent": [v, 2]} if self._extent else {})})
                for v in range(self._n, 0, -1)]
        if self._mmr_any is not None:
            todo += [("mmr", m, {"targets": [m]}) for m in range(1, self._n)]
        for stage, count, shapes in todo:
            if stop is not None and stop.is_set():
                return
            (self._backbone if stage == "backbone" else self._mmr)[count] = self._compile(stage, shapes)
        self.specialised.set()

    def requests(self) -> dict[str, Any]:
        """Every compiled graph's infer request by name ("backbone", "backbone/6", "mmr/1", "decoder"): where the
        per-layer counters are read when compiled with ``PERF_COUNT`` (tests/bench/bench_profile.py)."""
        out = {"backbone": self._backbone_any.request, "decoder": self._decoder.request}
        if self._mmr_any is not None:
            out["mmr"] = self._mmr_any.request
        return {**out, **{f"backbone/{v}": c.request for v, c in self._backbone.items()},
                **{f"mmr/{m}": c.request for m, c in self._mmr.items()}}

    @staticmethod
    def _run(c: _Compiled, feed: dict[str, np.ndarray]) -> list[np.ndarray]:
        res = c.request.infer(feed)
        return [np.array(res[o]) for o in c.outputs]  # copied: the request reuses its buffers on the next call

    def backbone(self, images: torch.Tensor, extent: torch.Tensor | None) -> list[torch.Tensor]:
        c = self._backbone.get(images.shape[0], self._backbone_any)
        return [torch.from_numpy(f) for f in self._run(c, backbone_feed(images, extent))]

    def mmr(self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
            targets: torch.Tensor) -> list[torch.Tensor]:
        assert self._mmr_any is not None, "this model has no MMR stage"
        c = self._mmr.get(targets.shape[0], self._mmr_any)
        return [torch.from_numpy(f) for f in self._run(c, mmr_feed(self._levels, feats, present, table, targets))]

    def decoder(self, feats: list[torch.Tensor], lidar2img: torch.Tensor,
                usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        labels, conf = self._run(self._decoder, decoder_feed(self._levels, feats, lidar2img, usable))
        return torch.from_numpy(labels[0]), torch.from_numpy(conf[0])


class OrtStages:
    """The stage graphs in ONNX Runtime (fp32, CPU execution provider; dynamic shapes as exported), as ``Stages``."""

    def __init__(self, model: M2Occ, graphs: dict[str, Path], threads: int) -> None:
        import onnxruntime as ort

        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads
        opts.inter_op_num_threads = 1
        opts.log_severity_level = 3
        self._levels = level_names(model)
        self._filled = filled_names(model)
        # DCNv2, 3-D and wide 3x3 convolutions run in our kernels where they serve (m2occ.model.inference.ort_ops)
        sources = session_sources({s: graphs[s] for s in stages_of(model)}, opts)
        self._ort = {s: ort.InferenceSession(src, opts, providers=["CPUExecutionProvider"]) for s, src in sources.items()}
        check_backbone_inputs(model, [i.name for i in self._ort["backbone"].get_inputs()], graphs["backbone"])

    def backbone(self, images: torch.Tensor, extent: torch.Tensor | None) -> list[torch.Tensor]:
        out = self._ort["backbone"].run(self._levels, backbone_feed(images, extent))
        return [torch.from_numpy(f) for f in out]

    def mmr(self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor,
            targets: torch.Tensor) -> list[torch.Tensor]:
        out = self._ort["mmr"].run(self._filled, mmr_feed(self._levels, feats, present, table, targets))
        return [torch.from_numpy(f) for f in out]

    def decoder(self, feats: list[torch.Tensor], lidar2img: torch.Tensor,
                usable: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        feed = decoder_feed(self._levels, feats, lidar2img, usable)
        labels, conf = self._ort["decoder"].run(list(GRAPH_OUTPUTS), feed)
        return torch.from_numpy(labels[0]), torch.from_numpy(conf[0])
