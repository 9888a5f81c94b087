"""What this machine can run: CPU probes, the cores this process is given, installed runtimes, the process's one
OpenVINO Core, library versions.

The bottom of ``m2occ.model.inference`` (beside ``checkpoint`` and above ``names`` only): the backends
(``m2occ.model.inference.runtime``), the choice among them (``m2occ.model.inference.autoselect``) and the accuracy
measurement (``m2occ.model.evaluation.accuracy``) all ask here, and nothing here imports them.
"""

from __future__ import annotations

import math
import os
import shutil
import threading
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from m2occ.model.errors import ConfigError
from m2occ.model.inference.names import PRECISIONS, RUNTIME_PRECISIONS, RUNTIMES

_core: Any = None
_core_lock = threading.Lock()


def openvino_core() -> Any:
    """The process's one ``openvino.Core``, made on first use and held until the process exits.

    Why one, never a fresh ``ov.Core()`` per graph: every Core loads its own plugin instances, and OpenVINO
    crashes the process natively when several Cores come and go in one process (openvinotoolkit/openvino#35338;
    ultralytics#25864 saw it after ~20 loads), or when an object a plugin made (a compiled model, its output
    ports, a runtime model) is freed after its Core and the plugin library are gone (openvinotoolkit/openvino#18388).
    A server that swaps runtimes, ``auto`` timing its candidates and the test suite all compile many graphs in one
    process; the suite's did crash so (a wild pointer in the interpreter, seconds after ``auto``'s Cores were
    dropped), twice in CI and on an AMX machine with OpenVINO held to a Skylake-SP's kernels
    (``ONEDNN_MAX_CPU_ISA=AVX512_CORE``), and does not with one Core. OpenVINO's Core is thread-safe; the
    per-graph options (threads, precision, cache folder) go to ``compile_model``, so one Core serves every caller."""
    global _core
    with _core_lock:  # two threads asking first still make one
        if _core is None:
            import openvino as ov

            _core = ov.Core()
        return _core


def versions() -> dict[str, str]:
    """The versions of the libraries a runtime's answer depends on ("" where not installed)."""
    import torch

    out = {"torch": torch.__version__}
    for dist in ("openvino", "onnxruntime", "nncf"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = ""
    return out


def cpu_budget(cgroup_root: Path = Path("/sys/fs/cgroup"), proc_cgroup: Path = Path("/proc/self/cgroup")) -> int:
    """The cores this process is given, in whole cores (at least 1): its CPU affinity (``taskset``, a container's
    cpuset), capped by its cgroup's CPU quota (a container's ``--cpus``, a pod's CPU limit; cgroup v2
    ``cpu.max`` or v1 ``cpu.cfs_quota_us``, on its own cgroup and every one above it), rounded down: a thread team
    larger than the quota is throttled mid-layer, and every layer then waits for its slowest thread. Not
    ``os.cpu_count()``, which counts the whole node."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    quota = cgroup_quota(cgroup_root, proc_cgroup)
    if quota is not None:
        cores = min(cores, math.floor(quota))
    return max(1, cores)


def cgroup_quota(cgroup_root: Path = Path("/sys/fs/cgroup"),
                 proc_cgroup: Path = Path("/proc/self/cgroup")) -> float | None:
    """The tightest CPU quota (cores, quota / period) on this process's cgroup and its ancestors; None where
    there is none (or no cgroup file system)."""
    try:
        lines = proc_cgroup.read_text().splitlines()
    except OSError:
        return None
    found: list[float] = []
    for line in lines:
        _, controllers, path = line.split(":", 2)
        if controllers == "":  # cgroup v2: one hierarchy, cpu.max = "QUOTA PERIOD" or "max PERIOD"
            for folder in _cgroup_folders(cgroup_root, path):
                found += _quota(folder / "cpu.max", None)
        elif "cpu" in controllers.split(","):  # cgroup v1: the cpu controller's own hierarchy
            for mount in (cgroup_root / controllers, cgroup_root / "cpu", cgroup_root / "cpu,cpuacct"):
                for folder in _cgroup_folders(mount, path):
                    found += _quota(folder / "cpu.cfs_quota_us", folder / "cpu.cfs_period_us")
    return min(found) if found else None


def _cgroup_folders(mount: Path, path: str) -> list[Path]:
    """The cgroup's folder under ``mount`` and every folder above it up to ``mount`` (inside a container's cgroup
    namespace the path is "/", its own folder the mount itself)."""
    folder = mount / path.strip("/")
    return [folder, *[p for p in folder.parents if p.is_relative_to(mount)]]


def _quota(quota_file: Path, period_file: Path | None) -> list[float]:
    """[cores] of one cgroup's quota file (v2 ``cpu.max``: "QUOTA PERIOD"; v1: the quota and period files), [] for
    none ("max", -1) or no file."""
    try:
        fields = quota_file.read_text().split()
        if period_file is not None:
            fields.append(period_file.read_text().strip())
    except OSError:
        return []
    if len(fields) != 2 or fields[0] in ("max", "-1"):
        return []
    try:
        quota, period = int(fields[0]), int(fields[1])
    except ValueError:
        return []
    return [quota / period] if quota > 0 and period > 0 else []


def compute_threads(threads: int | None = None) -> int:
    """The process's compute budget: ``threads`` when given (``--threads``), else ``cpu_budget()``, and never more
    than torch was told to use (a caller's ``torch.set_num_threads``). One number for every pool that computes:
    torch's intra-op threads, OpenVINO's ``INFERENCE_NUM_THREADS``, ONNX Runtime's intra-op threads
    (``use_compute_threads``)."""
    if threads:
        return threads
    import torch

    return max(1, min(cpu_budget(), torch.get_num_threads()))


def use_compute_threads(threads: int) -> None:
    """Make torch compute with ``threads`` intra-op threads and one inter-op thread (the network runs one operator
    at a time; a second pool would only compete with the first). Torch's inter-op count can be set only before its
    pool starts: after that it stays as it is."""
    import torch

    if torch.get_num_threads() != threads:
        torch.set_num_threads(threads)
    try:
        torch.set_num_interop_threads(1)
    except RuntimeError:  # already started (or already set): it runs no operator of ours
        pass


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
def cpu_model(cpuinfo: str | None = None) -> str:
    """The CPU's model name with its family and model numbers (``cpuinfo``, default /proc/cpuinfo: a KVM guest's
    name is often just "AMD EPYC", which hides whether it is a Zen 1 or a Zen 4), or the platform's processor
    string."""
    try:
        text = Path("/proc/cpuinfo").read_text() if cpuinfo is None else cpuinfo
    except OSError:
        text = ""
    fields: dict[str, str] = {}
    for ln in text.splitlines():
        if not ln.strip():
            break  # the first processor's block
        key, _, value = ln.partition(":")
        fields.setdefault(key.strip(), value.strip())
    if "model name" in fields:
        ids = f" (family {fields['cpu family']} model {fields['model']})" if "cpu family" in fields else ""
        return fields["model name"] + ids
    import platform

    return platform.processor() or platform.machine()


@lru_cache(maxsize=1)
def openvino_capabilities() -> tuple[str, ...]:
    """OpenVINO's ``OPTIMIZATION_CAPABILITIES`` of the CPU plugin (``()`` without OpenVINO)."""
    if not _installed("openvino"):
        return ()
    return tuple(openvino_core().get_property("CPU", "OPTIMIZATION_CAPABILITIES"))


def openvino_bf16_native() -> bool:
    """OpenVINO computes bf16 natively here: the CPU has AMX-BF16 / AVX512-BF16 and the plugin reports BF16."""
    return bf16_native("cpu") and "BF16" in openvino_capabilities()


def resolve_precision(precision: str) -> str:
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
        raise ConfigError("precision", f"int8 needs the checkpoint's quantised graphs ({int8_ir or 'CHECKPOINT.int8.json'}"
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
