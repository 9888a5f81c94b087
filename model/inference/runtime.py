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
from model.inference.names import PRECISIONS, RUNTIME_PRECISIONS, RUNTIMES
from model.network.lifting import views_per_voxel
from model.network.m2occ import M2Occ, neighbour_table

__all__ = ["PRECISIONS", "RUNTIMES", "RUNTIME_PRECISIONS", "EagerRuntime", "GraphRuntime", "RunOutput", "Runtime",
           "bf16_native", "build_runtime", "check_runnable", "make_runtime", "resolve_precision", "resolve_runtime",
           "runnable_here"]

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


def bf16_native(device: str) -> bool:
    """Whether ``device`` computes bf16 in hardware (CUDA; a CPU with AMX-BF16 or AVX512-BF16)."""
    if device.startswith("cuda"):
        return True
    return bool({"amx_bf16", "avx512_bf16"} & cpu_flags())


@lru_cache(maxsize=1)
def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (/proc/cpuinfo; empty where there is none)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    line = next((ln for ln in text.splitlines() if ln.startswith(("flags", "Features"))), "")
    return frozenset(line.split(":", 1)[-1].split())


@lru_cache(maxsize=1)
def cpu_model() -> str:
    """The CPU's model name (/proc/cpuinfo), or the platform's processor string."""
    try:
        for ln in Path("/proc/cpuinfo").read_text().splitlines():
            if ln.startswith("model name"):
                return ln.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform

    return platform.processor() or platform.machine()


@lru_cache(maxsize=1)
def openvino_capabilities() -> tuple[str, ...]:
    """OpenVINO's ``OPTIMIZATION_CAPABILITIES`` of the CPU plugin (``()`` without OpenVINO)."""
    if not _installed("openvino"):
        return ()
    from model.inference.export import openvino_core

    return tuple(openvino_core().get_property("CPU", "OPTIMIZATION_CAPABILITIES"))


def openvino_bf16_native() -> bool:
    """OpenVINO computes bf16 natively here: the CPU has AMX-BF16 / AVX512-BF16 and the plugin reports BF16."""
    return bf16_native("cpu") and "BF16" in openvino_capabilities()


def resolve_precision(precision: str, device: str) -> str:
    """The precision an eager/compile runtime computes in; "auto" is fp32 there (``make_runtime`` measures)."""
    if precision not in PRECISIONS:
        raise ConfigError("precision", f"must be one of {list(PRECISIONS)}, got {precision!r}")
    return "fp32" if precision == "auto" else precision


def _installed(module: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(module) is not None


def _has_compiler() -> bool:
    return bool(shutil.which("c++") or shutil.which("g++"))


def resolve_runtime(runtime: str, device: str) -> str:
    """A runtime name checked for this device ("auto" stays "auto": ``make_runtime`` measures)."""
    if runtime not in RUNTIMES:
        raise ConfigError("runtime", f"must be one of {list(RUNTIMES)}, got {runtime!r}")
    if runtime in ("openvino", "onnxruntime"):
        if device != "cpu":
            raise ConfigError("runtime", f"{runtime} runs here on the CPU only; use eager or compile on {device}")
        if not _installed(runtime):
            raise ConfigError("runtime", f"{runtime} is not installed (pip install {runtime})")
    return runtime


def check_runnable(runtime: str, precision: str, device: str, int8_ir: Path | None) -> None:
    """Refuse (``ConfigError`` on ``precision``) a runtime x precision this machine cannot run as asked."""
    if precision not in RUNTIME_PRECISIONS[runtime]:
        where = [r for r, ps in RUNTIME_PRECISIONS.items() if precision in ps]
        raise ConfigError("precision", f"{runtime} does not run {precision}; {precision} runs on {', '.join(where)}")
    if runtime == "openvino" and precision == "bf16" and not openvino_bf16_native():
        raise ConfigError("precision", f"openvino bf16 needs native bf16 (AMX-BF16 or AVX512-BF16); this CPU "
                          f"({cpu_model()}) has none: use fp32")
    if precision == "int8" and (int8_ir is None or not Path(int8_ir).is_file()):
        raise ConfigError("precision", f"int8 needs the checkpoint's quantised graph ({int8_ir or 'CHECKPOINT.int8.xml'}"
                          "); make it with: m2occ export --int8 --calibration-data DATA --checkpoint CHECKPOINT")


def runnable_here(device: str, int8_ir: Path | None) -> list[tuple[str, str]]:
    """Every (runtime, precision) this machine can run for this checkpoint, compile only with a C++ compiler."""
    out = []
    for rt, precs in RUNTIME_PRECISIONS.items():
        if rt in ("openvino", "onnxruntime") and (device != "cpu" or not _installed(rt)):
            continue
        if rt == "compile" and device == "cpu" and not _has_compiler():
            continue
        for prec in precs:
            if prec == "bf16" and not bf16_native(device):
                continue  # emulated bf16 is slower than fp32: never a candidate
            try:
                check_runnable(rt, prec, device, int8_ir)
            except ConfigError:
                continue
            out.append((rt, prec))
    return out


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
    """The static graph (``M2Occ.forward_graph`` behind ``model.inference.export.GraphModel``) in torch.compile
    (inductor; fp32 or bf16 autocast, any device) or, exported to ONNX, in OpenVINO (fp32, bf16, int8) or
    ONNX Runtime (fp32), on the CPU.

    The frame's own neighbour table is fed to the graph (``mmr_table``), so the answer is eager's for any
    rig; a frame that needs more camera slots than the graph has runs in ``fallback`` (eager fp32).
    ``graph``: the ONNX file to run (default: exported now, into a temporary folder); for int8 the
    quantised OpenVINO IR. ``ov_cache``: OpenVINO's compiled-model cache folder (a later start with the
    same graph and settings loads instead of compiling).
    """

    def __init__(self, model: M2Occ, kind: str, precision: str, threads: int, fallback: EagerRuntime,
                 graph: Path | None = None, ov_cache: Path | None = None) -> None:
        from model.inference.export import GraphModel, export_onnx, graph_slots, openvino_core

        self.name = kind
        self.precision = precision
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
        if graph is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="m2occ-graph-")
            graph = export_onnx(model, Path(self._tmp.name) / "model.onnx", table_default=False)
        if kind == "openvino":
            config = {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY",
                      "INFERENCE_PRECISION_HINT": OV_HINTS[precision]}
            if ov_cache is not None:
                config["CACHE_DIR"] = str(ov_cache)
            self._ov = openvino_core().compile_model(str(graph), "CPU", config)
            self._request = self._ov.create_infer_request()
        else:
            import onnxruntime as ort

            opts = ort.SessionOptions()
            opts.intra_op_num_threads = threads
            opts.inter_op_num_threads = 1
            opts.log_severity_level = 3  # the overridable-initializer notice is by design (model.inference.export)
            self._ort = ort.InferenceSession(str(graph), opts, providers=["CPUExecutionProvider"])
        log.info("%s %s graph ready: %d camera slots per voxel", kind, precision, self.slots)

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
        return GraphRuntime(model, runtime, precision, threads, EagerRuntime(model, device, precision))
    return GraphRuntime(model, runtime, precision, threads, eager, int8_ir if precision == "int8" else graph, ov_cache)


def make_runtime(model: M2Occ, device: str | torch.device = "cpu", runtime: str = "auto", precision: str = "auto",
                 threads: int | None = None, int8_ir: Path | None = None, accuracy: dict | None = None,
                 cache_dir: Path | None = None, sha256: str | None = None) -> Runtime:
    """The runtime ``runtime`` (``RUNTIMES``) at ``precision`` (``PRECISIONS``) for an eval-mode ``model``.

    With "auto" in either, the fastest measured of the candidates within the accuracy record ``accuracy``
    (``model.inference.autoselect.choose``; without a record only fp32 eager qualifies, the reference).
    ``int8_ir``: the checkpoint's quantised graph, when it has one; ``sha256``: the weights' checksum, the key
    of the choice's cache (None: nothing cached).
    """
    device = str(device)
    resolve_runtime(runtime, device)
    resolve_precision(precision, device)
    model = model.to(device).eval()
    threads = threads or torch.get_num_threads()
    if runtime != "auto" and precision != "auto":
        return build_runtime(model, device, runtime, precision, threads, int8_ir)
    from model.inference.autoselect import choose

    return choose(model, device, runtime, precision, threads, int8_ir, accuracy, cache_dir, sha256)
