"""Where the forward pass runs: torch eager, torch.compile, or an exported graph (OpenVINO, ONNX Runtime).

One interface (``Runtime.run``) for every runtime, so the predictor picks one and nothing above it
changes. Every runtime takes the network's inputs as the service has them and gives the same answer:

    run(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4] fp32, view_mask [1, N] bool, confidence)
        -> RunOutput(labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z] | None, reconstructed [N] bool)

Runtimes x precisions (``RUNTIME_PRECISIONS``): eager and compile run fp32 or bf16 (torch autocast);
OpenVINO runs fp32, bf16 (its ``INFERENCE_PRECISION_HINT``; refused where the CPU has no native bf16,
which OpenVINO would emulate) or int8 (the checkpoint's quantised graph, ``CHECKPOINT.int8.xml`` written
by ``m2occ export --int8``; its unquantised layers run fp32); ONNX Runtime runs fp32. Every OpenVINO
model is compiled with an explicit precision hint: without one OpenVINO runs bf16 on an AMX CPU.

``auto`` (runtime, precision or both) measures (``model.inference.autoselect``): of the combinations this machine
can run whose accuracy stored beside the checkpoint (``m2occ accuracy``) is within the bound, it times
each on a warm-up frame and serves the fastest. Decisions a user should know:
* compile is a candidate of ``auto`` only when named (``--runtime compile --precision auto``): inductor
  spends ~2 minutes on its first frame, which must not be on the default path.
* bf16 is a candidate only where the hardware computes it (``bf16_native``): emulated bf16 is slower.
* An exported graph is built at start-up from the checkpoint (``model.inference.export``, a few seconds) or taken
  from the cache of earlier starts (keyed by the weights and the code), so it always matches the weights
  being served. Its shapes are static: it samples a fixed number of cameras per voxel
  (``model.inference.export.graph_slots``, 2 on nuScenes). A frame whose calibration lets a voxel be seen by more
  cameras than that runs in eager instead (same answer, slower; counted in ``fallbacks``) — never a wrong
  answer.
"""

from __future__ import annotations

import logging
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Protocol

import numpy as np
import torch

from model.data.nuscenes import normalize_images
from model.inference.capabilities import check_runnable, openvino_core, resolve_runtime
from model.network.lifting import views_per_voxel
from model.network.m2occ import M2Occ, neighbour_table

__all__ = ["CompiledGraph", "EagerRuntime", "GraphRuntime", "OpenVINOGraph", "OrtGraph", "RunOutput", "Runtime",
           "build_runtime"]

log = logging.getLogger("m2occ.runtime")

# OpenVINO's INFERENCE_PRECISION_HINT per precision (int8: the quantised layers run int8, the rest fp32).
OV_HINTS = {"fp32": "f32", "bf16": "bf16", "int8": "f32"}


@dataclass
class RunOutput:
    labels: torch.Tensor  # uint8 [X, Y, Z]
    confidence: torch.Tensor | None  # uint8 [X, Y, Z], round(255 * max softmax)
    reconstructed: list[bool]  # per rig camera


class Runtime(Protocol):
    name: str
    precision: str

    def run(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
            confidence: bool) -> RunOutput: ...


def _labels(logits: torch.Tensor, confidence: bool) -> tuple[torch.Tensor, torch.Tensor | None]:
    """logits [17, X, Y, Z] -> (labels uint8, confidence uint8 or None), on the CPU."""
    if not confidence:
        return logits.argmax(0).to(torch.uint8).cpu(), None
    conf, labels = logits.float().softmax(0).max(0)
    return labels.to(torch.uint8).cpu(), (conf * 255).round().to(torch.uint8).cpu()


def _autocast(device: str, precision: str) -> torch.autocast:
    return torch.autocast(device.split(":")[0], torch.bfloat16, enabled=precision == "bf16")


class EagerRuntime:
    """``M2Occ.forward`` in torch, the reference every other runtime is measured against; bf16 = autocast."""

    def __init__(self, model: M2Occ, device: str, precision: str) -> None:
        self.model = model
        self.device = device
        self.precision = precision
        self.name = "eager"

    def run(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
            confidence: bool) -> RunOutput:
        dev = self.device
        with torch.inference_mode(), _autocast(dev, self.precision):
            out = self.model(normalize_images(images.to(dev)), lidar2img.to(dev), view_mask.to(dev))
            labels, conf = _labels(out["logits"][0], confidence)
        return RunOutput(labels, conf, out["reconstructed"][0].cpu().tolist())


@lru_cache(maxsize=256)
def _views_cached(key: bytes, n: int, pc_range: tuple[float, ...], sizes: tuple[tuple[int, int, int], ...],
                  image_size: tuple[int, int]) -> int:
    mats = torch.from_numpy(np.frombuffer(key, dtype=np.float32).reshape(1, n, 4, 4).copy())
    return views_per_voxel(pc_range, sizes, mats, image_size)


class GraphRuntime:
    """The static graph (``M2Occ.forward_graph`` behind ``model.inference.export.GraphModel``), the part every
    backend shares: the frame's own neighbour table is fed to the graph (``mmr_table``), so the answer is eager's
    for any rig, and a frame that needs more camera slots than the graph has runs in ``fallback`` (eager fp32).
    A backend (``CompiledGraph``, ``OpenVINOGraph``, ``OrtGraph``) supplies ``_infer``."""

    name = ""

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime) -> None:
        from model.inference.export import graph_slots

        self.precision = precision
        self.cfg = model.cfg
        self.device = fallback.device
        self.fallback = fallback
        self.fallbacks = 0
        self.slots = graph_slots(model)
        self._feeds_table = model.mmr is not None

    def _views(self, lidar2img: torch.Tensor) -> int:
        mats = lidar2img.detach().to("cpu", torch.float32).contiguous().numpy()
        cfg = self.cfg
        return _views_cached(mats.tobytes(), mats.shape[1], cfg.pc_range, cfg.volume_sizes, cfg.image_size)

    def run(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
            confidence: bool) -> RunOutput:
        if self._views(lidar2img) > self.slots:
            self.fallbacks += 1
            return self.fallback.run(images, lidar2img, view_mask, confidence)
        table = neighbour_table(lidar2img[0], self.cfg.image_size, self.cfg.fpn_strides[-1]).tensor()
        labels, conf = self._infer(images, lidar2img, view_mask, table)
        reconstructed = [not m and self._feeds_table for m in view_mask[0].tolist()]
        return RunOutput(labels, conf if confidence else None, reconstructed)

    def _infer(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
               table: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4], view_mask [1, N], table [N, 4] ->
        (labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z]) on the CPU."""
        raise NotImplementedError

    def _feed(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
              table: torch.Tensor) -> dict[str, np.ndarray]:
        """The exported graph's inputs by name (``model.inference.export``)."""
        feed = {"images": images.numpy(), "lidar2img": lidar2img.to(torch.float32).numpy(),
                "view_mask": view_mask.to(torch.bool).numpy()}
        if self._feeds_table:
            feed["mmr_table"] = table.numpy()
        return feed


class CompiledGraph(GraphRuntime):
    """The graph in torch.compile (inductor; fp32 or bf16 autocast, any device)."""

    name = "compile"

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime) -> None:
        from model.inference.export import GraphModel

        super().__init__(model, precision, fallback)
        self._compiled = torch.compile(GraphModel(model, self.slots))
        log.info("compile graph: %d camera slots per voxel (inductor compiles on the first frame)", self.slots)

    def _infer(self, images, lidar2img, view_mask, table):
        dev = self.device
        with torch.inference_mode(), _autocast(dev, self.precision):
            out = self._compiled(images.to(dev), lidar2img.to(dev), view_mask.to(dev), table.to(dev))
        labels, conf = (t[0].cpu() for t in out)
        return labels, conf


class _ExportedGraph(GraphRuntime):
    """An exported graph on the CPU: ``graph`` the ONNX file to run (default: exported now, into a temporary
    folder; for int8 the quantised OpenVINO IR)."""

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime, graph: Path | None) -> None:
        from model.inference.export import export_onnx

        super().__init__(model, precision, fallback)
        self._tmp = None
        if graph is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="m2occ-graph-")
            graph = export_onnx(model, Path(self._tmp.name) / "model.onnx", table_default=False)
        self.graph = graph


class OpenVINOGraph(_ExportedGraph):
    """The exported graph in OpenVINO (fp32, bf16 by its precision hint, int8 from the quantised IR).
    ``ov_cache``: OpenVINO's compiled-model cache folder (a later start with the same graph and settings loads
    instead of compiling)."""

    name = "openvino"

    def __init__(self, model: M2Occ, precision: str, threads: int, fallback: EagerRuntime, graph: Path | None = None,
                 ov_cache: Path | None = None) -> None:
        super().__init__(model, precision, fallback, graph)
        config = {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY",
                  "INFERENCE_PRECISION_HINT": OV_HINTS[precision]}
        if ov_cache is not None:
            config["CACHE_DIR"] = str(ov_cache)
        self._ov = openvino_core().compile_model(str(self.graph), "CPU", config)
        self._request = self._ov.create_infer_request()
        log.info("openvino %s graph ready: %d camera slots per voxel", precision, self.slots)

    def _infer(self, images, lidar2img, view_mask, table):
        res = self._request.infer(self._feed(images, lidar2img, view_mask, table))
        labels, conf = (torch.from_numpy(np.array(res[self._ov.outputs[i]])[0]) for i in (0, 1))
        return labels, conf


class OrtGraph(_ExportedGraph):
    """The exported graph in ONNX Runtime (fp32, CPU execution provider)."""

    name = "onnxruntime"

    def __init__(self, model: M2Occ, precision: str, threads: int, fallback: EagerRuntime,
                 graph: Path | None = None) -> None:
        import onnxruntime as ort

        super().__init__(model, precision, fallback, graph)
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads
        opts.inter_op_num_threads = 1
        opts.log_severity_level = 3  # the overridable-initializer notice is by design (model.inference.export)
        self._ort = ort.InferenceSession(str(self.graph), opts, providers=["CPUExecutionProvider"])
        log.info("onnxruntime %s graph ready: %d camera slots per voxel", precision, self.slots)

    def _infer(self, images, lidar2img, view_mask, table):
        labels, conf = self._ort.run(["labels", "confidence"], self._feed(images, lidar2img, view_mask, table))
        return torch.from_numpy(labels[0]), torch.from_numpy(conf[0])


def build_runtime(model: M2Occ, device: str, runtime: str, precision: str, threads: int,
                  int8_ir: Path | None = None, graph: Path | None = None, ov_cache: Path | None = None) -> Runtime:
    """One named runtime x precision (neither "auto"), checked runnable here first (``check_runnable``).

    ``graph``: an exported fp32 ONNX graph of ``model`` to use instead of exporting one (OpenVINO fp32 /
    bf16, ONNX Runtime); int8 always runs ``int8_ir``.
    """
    resolve_runtime(runtime, device)
    check_runnable(runtime, precision, device, int8_ir)
    eager = EagerRuntime(model, device, precision if runtime == "eager" else "fp32")
    if runtime == "eager":
        return eager
    if runtime == "compile":
        return CompiledGraph(model, precision, EagerRuntime(model, device, precision))
    if runtime == "onnxruntime":
        return OrtGraph(model, precision, threads, eager, graph)
    return OpenVINOGraph(model, precision, threads, eager, int8_ir if precision == "int8" else graph, ov_cache)
