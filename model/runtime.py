"""Where the forward pass runs: torch eager, torch.compile, or an exported graph (OpenVINO, ONNX Runtime).

One interface (``Runtime.run``) for every runtime, so the predictor picks one and nothing above it
changes. Every runtime takes the network's inputs as the service has them and gives the same answer:

    run(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4] fp32, view_mask [1, N] bool, confidence)
        -> RunOutput(labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z] | None, reconstructed [N] bool)

Decisions a user should know:
* ``--runtime auto`` picks compile (inductor on the static graph; measured fastest here:
  results/runtimes/README.md), else OpenVINO, else eager where no C++ compiler is installed. The
  commands' default is eager: it starts at once, where compile spends ~2 minutes on its first frame.
* ``--precision auto`` would be bf16 where the hardware computes it natively (AMX or AVX512-BF16 on a
  CPU, CUDA; a CPU without them emulates bf16 and runs it slower), but only for a model whose bf16 meets
  the accuracy bound, and the shipped one's does not (98.6 % of voxels agree with fp32, the bound is
  99.5 %: results/runtimes/README.md), so ``auto`` is fp32 today (``BF16_WITHIN_BOUND``). bf16 is torch
  autocast (eager and compile), there to be asked for; OpenVINO and ONNX Runtime run fp32 (asking for
  bf16 there is an error).
* An exported graph is built at start-up from the checkpoint (``model.export``, a few seconds), into a
  temporary folder, so it always matches the weights being served. Its shapes are static: it samples a
  fixed number of cameras per voxel (``model.export.graph_slots``, 2 on nuScenes). A frame whose
  calibration lets a voxel be seen by more cameras than that runs in eager instead (same answer, slower;
  counted in ``fallbacks``) — never a wrong answer.
"""

from __future__ import annotations

import logging
import shutil
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Protocol

import numpy as np
import torch

from model.data.nuscenes import normalize_images
from model.errors import ConfigError
from model.lifting import views_per_voxel
from model.network import M2Occ, neighbour_table
from model.options import PRECISIONS, RUNTIMES

__all__ = ["PRECISIONS", "RUNTIMES", "EagerRuntime", "GraphRuntime", "RunOutput", "Runtime", "bf16_native",
           "make_runtime", "resolve_precision", "resolve_runtime"]

log = logging.getLogger("m2occ.runtime")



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


def bf16_native(device: str) -> bool:
    """Whether ``device`` computes bf16 in hardware (CUDA; a CPU with AMX-BF16 or AVX512-BF16)."""
    if device.startswith("cuda"):
        return True
    try:
        flags = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return "amx_bf16" in flags or "avx512_bf16" in flags


# Whether bf16 meets the accuracy bound of results/runtimes/ (argmax agreement >= 99.5 % with fp32 eager).
# Measured for the shipped weights: IoU and mIoU within 0.05 but 98.6 % of voxels agree, so ``auto`` keeps
# fp32 even where the hardware has bf16; set this when a model's bf16 row meets the bound.
BF16_WITHIN_BOUND = False


def resolve_precision(precision: str, device: str) -> str:
    """"auto" -> bf16 where the hardware computes it and bf16 meets the accuracy bound, else fp32."""
    if precision not in PRECISIONS:
        raise ConfigError("precision", f"must be one of {list(PRECISIONS)}, got {precision!r}")
    if precision == "auto":
        return "bf16" if BF16_WITHIN_BOUND and bf16_native(device) else "fp32"
    return precision


def _installed(module: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(module) is not None


def resolve_runtime(runtime: str, device: str) -> str:
    if runtime not in RUNTIMES:
        raise ConfigError("runtime", f"must be one of {list(RUNTIMES)}, got {runtime!r}")
    if runtime == "auto":
        # inductor needs a C++ compiler on a CPU (Triton on CUDA comes with torch)
        if device != "cpu" or shutil.which("c++") or shutil.which("g++"):
            return "compile"
        return "openvino" if _installed("openvino") else "eager"
    if runtime in ("openvino", "onnxruntime"):
        if device != "cpu":
            raise ConfigError("runtime", f"{runtime} runs here on the CPU only; use eager or compile on {device}")
        if not _installed(runtime):
            raise ConfigError("runtime", f"{runtime} is not installed (pip install {runtime})")
    return runtime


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
    """The static graph (``M2Occ.forward_graph`` behind ``model.export.GraphModel``) in torch.compile
    (inductor; fp32 or bf16 autocast, any device) or, exported to ONNX, in OpenVINO or ONNX Runtime (fp32, CPU).

    The frame's own neighbour table is fed to the graph (``mmr_table``), so the answer is eager's for any
    rig; a frame that needs more camera slots than the graph has runs in ``fallback`` (eager).
    """

    def __init__(self, model: M2Occ, kind: str, threads: int, fallback: EagerRuntime,
                 onnx_path: Path | None = None) -> None:
        from model.export import GraphModel, export_onnx, graph_slots

        self.name = kind
        self.precision = fallback.precision if kind == "compile" else "fp32"
        self.cfg = model.cfg
        self.device = fallback.device
        self.fallback = fallback
        self.fallbacks = 0
        self.slots = graph_slots(model)
        self._tmp = None
        self._feeds_table = model.mmr is not None
        if kind == "compile":
            self._compiled = torch.compile(GraphModel(model, self.slots))
            log.info("compile graph: %d camera slots per voxel (inductor compiles on the first frame)", self.slots)
            return
        if onnx_path is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="m2occ-graph-")
            onnx_path = export_onnx(model, Path(self._tmp.name) / "model.onnx", table_default=False)
        if kind == "openvino":
            import openvino as ov

            core = ov.Core()
            config = {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY",
                      "INFERENCE_PRECISION_HINT": "f32"}
            self._ov = core.compile_model(str(onnx_path), "CPU", config)
            self._request = self._ov.create_infer_request()
        else:
            import onnxruntime as ort

            opts = ort.SessionOptions()
            opts.intra_op_num_threads = threads
            opts.inter_op_num_threads = 1
            opts.log_severity_level = 3  # the overridable-initializer notice is by design (model.export)
            self._ort = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])
        log.info("%s graph ready: %d camera slots per voxel", kind, self.slots)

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
        if self.name == "compile":
            dev = self.device
            with torch.inference_mode(), _autocast(dev, self.precision):
                labels, conf = (t[0].cpu() for t in self._compiled(images.to(dev), lidar2img.to(dev),
                                                                   view_mask.to(dev), table.to(dev)))
        else:
            feed = {"images": images.numpy(), "lidar2img": lidar2img.to(torch.float32).numpy(),
                    "view_mask": view_mask.to(torch.bool).numpy()}
            if self._feeds_table:
                feed["mmr_table"] = table.numpy()
            labels, conf = (torch.from_numpy(a[0]) for a in self._infer(feed))
        reconstructed = [not m and self._feeds_table for m in view_mask[0].tolist()]
        return RunOutput(labels, conf if confidence else None, reconstructed)

    def _infer(self, feed: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        if self.name == "openvino":
            res = self._request.infer(feed)
            return np.array(res[self._ov.outputs[0]]), np.array(res[self._ov.outputs[1]])
        labels, conf = self._ort.run(["labels", "confidence"], feed)
        return labels, conf


def make_runtime(model: M2Occ, device: str | torch.device = "cpu", runtime: str = "auto", precision: str = "auto",
                 threads: int | None = None) -> Runtime:
    """The runtime ``runtime`` (``RUNTIMES``) at ``precision`` (``PRECISIONS``) for an eval-mode ``model``."""
    device = str(device)
    kind = resolve_runtime(runtime, device)
    prec = resolve_precision(precision, device)
    model = model.to(device).eval()
    eager = EagerRuntime(model, device, prec)
    if kind == "eager":
        return eager
    if prec == "bf16" and kind in ("openvino", "onnxruntime") and precision == "bf16":
        raise ConfigError("precision", f"{kind} runs fp32 here; bf16 is eager/compile autocast")
    return GraphRuntime(model, kind, threads or torch.get_num_threads(), eager)
