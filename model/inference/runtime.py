"""Where the forward pass runs: torch eager, torch.compile, or an exported graph (OpenVINO, ONNX Runtime).

One interface (``Runtime.run``) for every runtime, so the predictor picks one and nothing above it
changes. Every runtime takes the network's inputs as the service has them and gives the same answer:

    run(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4] fp32, view_mask [1, N] bool, confidence)
        -> RunOutput(labels uint8 [X, Y, Z], confidence uint8 [X, Y, Z] | None, reconstructed [N] bool)

Runtimes x precisions (``RUNTIME_PRECISIONS``): eager and compile run fp32 or bf16 (torch autocast);
OpenVINO runs fp32, bf16 (its ``INFERENCE_PRECISION_HINT``; refused where the CPU has no native bf16,
which OpenVINO would emulate) or int8 (the checkpoint's quantised stage graphs, ``CHECKPOINT.int8.json`` and the
graphs it names, written by ``m2occ export --int8``; their unquantised layers run fp32); ONNX Runtime runs fp32. Every OpenVINO
model is compiled with an explicit precision hint: without one OpenVINO runs bf16 on an AMX CPU.

``auto`` (runtime, precision or both) measures (``m2occ.model.inference.autoselect``): of the combinations this machine
can run whose accuracy stored beside the checkpoint (``m2occ accuracy``) is within the bound, it times
each on a warm-up frame and serves the fastest. Decisions a user should know:
* compile is a candidate of ``auto`` only when named (``--runtime compile --precision auto``): inductor
  spends ~2 minutes on its first frame, which must not be on the default path.
* bf16 is a candidate only where the hardware computes it (``bf16_native``): emulated bf16 is slower.
* The graph runtimes serve the staged graphs (``m2occ.model.inference.stages``): the backbone over the present views
  only, MMR over the missing views only (a graph of its own, in the runtime's precision), and the lifting +
  decoder on fixed shapes. So a frame with cameras missing costs less, as in eager
  (results/runtimes/README.md; the whole graph ``m2occ export`` writes for Triton runs every camera slot and does not).
* The graphs are built at start-up from the checkpoint (a few seconds) or taken from the cache of earlier starts
  (keyed by the weights and the code), so they always match the weights being served. The decoder's shapes are
  static: it samples a fixed number of cameras per voxel (``m2occ.model.inference.export.graph_slots``, 2 on nuScenes).
  A frame whose calibration lets a voxel be seen by more cameras than that, or that has no camera at all, runs in
  eager instead (same answer, slower; counted in ``fallbacks``) — never a wrong answer.
"""

from __future__ import annotations

import atexit
import logging
import os
import tempfile
import threading
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Protocol

import numpy as np
import torch

from m2occ.model.data.nuscenes import normalize_images
from m2occ.model.inference.capabilities import check_runnable, resolve_runtime
from m2occ.model.inference.export import graph_slots
from m2occ.model.inference.stages import (
    OpenVINOStages,
    OrtStages,
    Stages,
    TorchStages,
    export_stages,
    run_stages,
    stages_of,
)
from m2occ.model.network.lifting import views_per_voxel
from m2occ.model.network.m2occ import M2Occ

__all__ = ["CompiledGraph", "EagerRuntime", "GraphRuntime", "OpenVINOGraph", "OrtGraph", "RunOutput", "Runtime",
           "build_runtime", "spare_time_priority", "wait_for_background_compiles"]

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
            confidence: bool, extent: torch.Tensor | None = None) -> RunOutput:
        """images uint8 [1, N, 3, H, W]; lidar2img [1, N, 4, 4]; view_mask [1, N] bool; extent int64 [N, 2]: each
        view's (h, w) in the input where the config pads (``m2occ.model.data.nuscenes.input_extent``; the padding is
        0 after normalisation, as in SurroundOcc), None where it does not (or: the whole input)."""
        ...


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
            confidence: bool, extent: torch.Tensor | None = None) -> RunOutput:
        dev = self.device
        ext = extent.unsqueeze(0) if extent is not None else None
        with torch.inference_mode(), _autocast(dev, self.precision):
            out = self.model(normalize_images(images.to(dev), ext), lidar2img.to(dev), view_mask.to(dev))
            labels, conf = _labels(out["logits"][0], confidence)
        return RunOutput(labels, conf, out["reconstructed"][0].cpu().tolist())


@lru_cache(maxsize=256)
def _views_cached(key: bytes, n: int, pc_range: tuple[float, ...], sizes: tuple[tuple[int, int, int], ...],
                  image_size: tuple[int, int]) -> int:
    mats = torch.from_numpy(np.frombuffer(key, dtype=np.float32).reshape(1, n, 4, 4).copy())
    return views_per_voxel(pc_range, sizes, mats, image_size)


class GraphRuntime:
    """The staged graphs (``m2occ.model.inference.stages.run_stages``: the backbone over the present views, MMR over the
    missing ones, the decoder on fixed shapes) in one backend's ``Stages``: a frame's cost follows the cameras it
    has, and the answer is eager's for any rig (the neighbour table is the frame's own). A frame that needs more
    camera slots than the decoder graph has, or has no camera at all, runs in ``fallback`` (eager; counted in
    ``fallbacks``). The backends (``CompiledGraph``, ``OpenVINOGraph``, ``OrtGraph``) differ only in their stages."""

    name = ""

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime) -> None:
        self.precision = precision
        self.model = model
        self.cfg = model.cfg
        self.device = fallback.device
        self.fallback = fallback
        self.fallbacks = 0
        self.slots = graph_slots(model)
        self.stages: Stages

    def _views(self, lidar2img: torch.Tensor) -> int:
        mats = lidar2img.detach().to("cpu", torch.float32).contiguous().numpy()
        cfg = self.cfg
        return _views_cached(mats.tobytes(), mats.shape[1], cfg.pc_range, cfg.volume_sizes, cfg.image_size)

    def run(self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor,
            confidence: bool, extent: torch.Tensor | None = None) -> RunOutput:
        if self._views(lidar2img) > self.slots or not bool(view_mask.any()):
            self.fallbacks += 1
            return self.fallback.run(images, lidar2img, view_mask, confidence, extent)
        labels, conf, rec = run_stages(self.model, images, lidar2img.to(torch.float32), view_mask.to(torch.bool),
                                       self.stages, extent)
        return RunOutput(labels, conf if confidence else None, rec.tolist())


class CompiledGraph(GraphRuntime):
    """The stage graphs in torch.compile (inductor; fp32 or bf16 autocast, any device; the backbone's number of
    views and MMR's number of targets are dynamic dimensions)."""

    name = "compile"

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime) -> None:
        super().__init__(model, precision, fallback)
        self.stages = TorchStages(model, self.device, precision, compile_graphs=True, slots=self.slots)
        log.info("compile graphs: %d camera slots per voxel (inductor compiles on the first frames)", self.slots)


class _ExportedGraph(GraphRuntime):
    """Exported stage graphs on the CPU: ``graphs`` {stage: file} to run (default: exported now, into a temporary
    folder; for int8 the quantised OpenVINO IRs)."""

    def __init__(self, model: M2Occ, precision: str, fallback: EagerRuntime, graphs: dict[str, Path] | None) -> None:
        super().__init__(model, precision, fallback)
        self._tmp = None
        if graphs is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="m2occ-graph-")
            graphs = export_stages(model, Path(self._tmp.name))
        self.graphs = graphs


class OpenVINOGraph(_ExportedGraph):
    """The stage graphs in OpenVINO (fp32, bf16 by its precision hint, int8 from the quantised IRs).
    ``ov_cache``: OpenVINO's compiled-model cache folder (a later start with the same graphs and settings loads
    instead of compiling)."""

    name = "openvino"

    def __init__(self, model: M2Occ, precision: str, threads: int, fallback: EagerRuntime,
                 graphs: dict[str, Path] | None = None, ov_cache: Path | None = None) -> None:
        super().__init__(model, precision, fallback, graphs)
        config = {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY",
                  "INFERENCE_PRECISION_HINT": OV_HINTS[precision]}
        if ov_cache is not None:
            config["CACHE_DIR"] = str(ov_cache)
        self.stages = OpenVINOStages(model, self.graphs, config)
        log.info("openvino %s graphs ready: %d camera slots per voxel", precision, self.slots)

    def specialise_in_background(self) -> threading.Thread:
        """``OpenVINOStages.specialise`` in a thread of its own, in the CPU's spare time (``spare_time_priority``:
        the dynamic graphs serve until each count's static one is compiled, and a request never shares its cores
        with the compiler); returns the thread. ``stages.specialised`` is set when it is done; at interpreter exit
        it stops after the graph being compiled (``_stop_specialising``)."""
        stop = threading.Event()

        def run() -> None:
            t = time.perf_counter()
            priority = spare_time_priority()
            try:
                self.stages.specialise(stop)
                if stop.is_set():
                    return
            except Exception:  # a failed compile leaves the dynamic graphs serving: slower, never wrong
                log.exception("openvino: the static graphs per view count could not be compiled")
                return
            log.info("openvino %s: static graphs for every view count ready", self.precision,
                     extra={"seconds": round(time.perf_counter() - t, 1), "priority": priority})

        thread = threading.Thread(target=run, name="m2occ-openvino-specialise", daemon=True)
        thread.start()
        # kept until joined or found ended: the thread frees its closure (this runtime, its tensors) only after
        # run() returns, and that must not happen in a daemon thread after the interpreter began to finalise
        _SPECIALISING[:] = [e for e in _SPECIALISING if e[0].is_alive()] + [(thread, stop)]
        return thread


_SPECIALISING: list[tuple[threading.Thread, threading.Event]] = []  # background compiles of this process


def spare_time_priority() -> str:
    """Run the calling thread only on CPU time nothing else wants: ``SCHED_IDLE`` (Linux; the threads it creates
    inherit it), else niceness 19, else unchanged; returns which. At the normal priority a compile beside the two
    inference threads of a 2-core process made requests 2.1-2.5x slower; at niceness 19 or SCHED_IDLE they kept
    their speed, and SCHED_IDLE takes fewer of their cycles still (under back-to-back requests its compile took
    2.4-2.9x as long as at niceness 19: those cycles stayed with the requests; results/runtimes/README.md,
    "Start-to-start spread"). The inference threads (the caller's, TBB's, torch's) exist before the compile starts:
    they keep the normal priority."""
    try:
        os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))
        return "SCHED_IDLE"
    except (AttributeError, OSError):
        pass
    try:
        os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 19)
        return "nice 19"
    except (AttributeError, OSError):
        return "normal"


def wait_for_background_compiles() -> None:
    """Return once no background compile of this process runs (``auto`` times its candidates on a machine that
    does nothing else: a compile beside the timing would decide the choice and the cached table)."""
    for thread, _ in list(_SPECIALISING):
        thread.join()


@atexit.register
def _stop_specialising() -> None:
    """At interpreter exit, before its finalisation: stop every background compile after its current graph and wait
    for it. A thread still inside OpenVINO's compiler when the interpreter tears down aborts the process
    ("terminate called without an active exception"), and so does one that frees a runtime's tensors on its way
    out (a daemon thread that wants the GIL back during finalisation is unwound through torch's C++ frames):
    joined, not merely stopped. The serving commands end with ``os._exit`` and skip this."""
    for _, stop in list(_SPECIALISING):
        stop.set()
    wait_for_background_compiles()


class OrtGraph(_ExportedGraph):
    """The stage graphs in ONNX Runtime (fp32, CPU execution provider)."""

    name = "onnxruntime"

    def __init__(self, model: M2Occ, precision: str, threads: int, fallback: EagerRuntime,
                 graphs: dict[str, Path] | None = None) -> None:
        super().__init__(model, precision, fallback, graphs)
        self.stages = OrtStages(model, self.graphs, threads)
        log.info("onnxruntime %s graphs ready: %d camera slots per voxel", precision, self.slots)


def build_runtime(model: M2Occ, device: str, runtime: str, precision: str, threads: int,
                  int8_ir: Path | None = None, graphs: dict[str, Path] | None = None,
                  ov_cache: Path | None = None) -> Runtime:
    """One named runtime x precision (neither "auto"), checked runnable here first (``check_runnable``).

    ``graphs``: the exported fp32 stage graphs of ``m2occ.model`` ({stage: ONNX file}, ``stages.export_stages``) to use
    instead of exporting them (OpenVINO fp32 / bf16, ONNX Runtime); int8 always runs the stage graphs of the int8
    record ``int8_ir`` (``checkpoint.int8_graphs``), which must hold every stage of the model (a record made before
    MMR was a stage is refused: ``ConfigError`` on ``precision``, nothing half-int8 runs).
    """
    from m2occ.model.errors import ConfigError
    from m2occ.model.inference.checkpoint import int8_graphs

    resolve_runtime(runtime, device)
    check_runnable(runtime, precision, device, int8_ir)
    eager = EagerRuntime(model, device, precision if runtime == "eager" else "fp32")
    if runtime == "eager":
        return eager
    if runtime == "compile":
        return CompiledGraph(model, precision, EagerRuntime(model, device, precision))
    if runtime == "onnxruntime":
        return OrtGraph(model, precision, threads, eager, graphs)
    if precision == "int8":
        assert int8_ir is not None  # check_runnable refused it otherwise
        graphs = int8_graphs(int8_ir)
        lacking = [s for s in stages_of(model) if s not in graphs]
        if lacking:
            raise ConfigError("precision", f"the int8 record {int8_ir} has no graph for the stages {lacking}; make it "
                              "again with: m2occ export --int8 --calibration-data DATA --checkpoint CHECKPOINT")
    return OpenVINOGraph(model, precision, threads, eager, graphs, ov_cache)
