"""ONNX Runtime sessions with this project's fused kernels: the library, and the graph rewrite that uses it.

``fused_conv.cc`` (built by ``scripts/build_ort_ops.sh`` into ``libm2occ_ort_ops.so`` beside it) holds three AVX2
kernels on one 6x16 FMA micro-kernel. Two are an implicit GEMM: per tap, a tile of output positions gathers its
input rows (channels contiguous) into a cache-sized block, multiplied by the weights, packed once.
* ``DeformConv`` (DCNv2, the paper backbone's 26 layers): the gather is the bilinear sample, vectorised over
  channels; ONNX Runtime's own op builds a scalar whole-view im2col and then calls a GEMM.
* ``Conv3d`` (the decoder's 3x3x3 convolutions): the gather is a shifted copy; ONNX Runtime runs 3-D convolutions
  as an im2col and a GEMM (its blocked NCHWc kernels are 2-D only).
* ``Conv2dWinograd`` (the FPN's 3x3 output convolutions, 512 -> 512 channels, the largest 27 % of a frame's FLOPs):
  Winograd F(2x2, 3x3), 16 products per 2x2 outputs instead of 36; ONNX Runtime's direct convolution runs these at
  this CPU's peak already, so only fewer multiplies can be faster. It rounds differently from a direct convolution
  (1e-6 of the output's scale in fp32), well inside the accuracy record's bound, which ``auto`` checks it against.
The first two are 1.1-1.3x ONNX Runtime's op of the same shape on a Zen 3, the third 1.6-2.0x
(results/surroundocc/fused-kernels.md). The exported graphs keep the standard ops (OpenVINO and Triton read the same
files); ``session_sources`` hands ONNX Runtime a copy whose eligible nodes are the library's ``ai.m2occ`` ops, where
the library is built and the CPU runs it.

Decisions a user should know:
* Only nodes the kernels compute are rewritten: output channels a multiple of 16 and the weight an initializer;
  ``DeformConv`` with ``group = offset_group = 1``; ``Conv`` with a 5-D weight, no bias, group 1, stride 1,
  dilation 1 and the padding that keeps the size; ``Conv`` 3x3 with >= 256 channels in and out, stride 1, pad 1,
  group 1. Every other node stays ONNX Runtime's.
* Without the library (not built, or a CPU without AVX2 + FMA) the graph is served unchanged, by ONNX Runtime's own
  ops, with the same results; so too on an AVX-512 CPU (``fused_library``). The server's log names the nodes
  rewritten.
* Ours and ONNX Runtime's compute the same function; they differ by float rounding (summation order, and
  Winograd's transforms): ``tests/unit/test_ort_ops.py`` holds every kernel within 1e-5 relative of ONNX Runtime's op
  and of eager's (torchvision's ``deform_conv2d``, torch's convolutions), borders and out-of-image samples included.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from m2occ.model.inference.capabilities import cpu_flags

__all__ = ["DOMAIN", "LIBRARY", "fuse", "fused_library", "library_runs_here", "session_sources"]

log = logging.getLogger(__name__)

DOMAIN = "ai.m2occ"
# Part of the rewritten copies' names: raise it when ``fuse`` changes what it rewrites, so that no copy made by
# another version of the rules is served.
REWRITE_VERSION = 1
LIBRARY = Path(__file__).with_name("libm2occ_ort_ops.so")


def _cpu_features() -> dict[str, bool]:
    """The CPU features as numpy's CPUID probe sees them (what this process is told: a CPUID-faulting AVX2 view of an
    AVX-512 machine, ``tests.bench.as_avx2``, hides AVX-512 here and not in /proc/cpuinfo), or /proc/cpuinfo's."""
    try:
        from numpy._core._multiarray_umath import __cpu_features__  # numpy's runtime dispatch table
        return {k: bool(__cpu_features__.get(k)) for k in ("AVX2", "FMA3", "AVX512F")}
    except ImportError:
        flags = cpu_flags()
        return {"AVX2": "avx2" in flags, "FMA3": "fma" in flags, "AVX512F": "avx512f" in flags}


def library_runs_here(features: dict[str, bool] | None = None) -> bool:
    """Whether the library is built and this CPU (``features``, default ``_cpu_features()``) executes its code:
    AVX2 and FMA."""
    features = _cpu_features() if features is None else features
    return LIBRARY.is_file() and features["AVX2"] and features["FMA3"]


def fused_library() -> Path | None:
    """The library where ONNX Runtime should serve with it: built, AVX2 + FMA, and no AVX-512. On an AVX-512 CPU
    ONNX Runtime's own kernels use 512-bit vectors that these AVX2 kernels do not, and that CPU met the speed target
    without them (results/surroundocc/README.md, "Speed"), so they serve only where they were measured faster."""
    features = _cpu_features()
    return LIBRARY if library_runs_here(features) and not features["AVX512F"] else None


def _attr(node: Any, name: str, default: Any) -> Any:
    """The value of ``node``'s attribute ``name`` (an int, or a list of ints), or ``default`` where it has none."""
    import onnx

    for a in node.attribute:
        if a.name == name:
            return onnx.helper.get_attribute_value(a)
    return default


def _plain(node: Any) -> bool:
    """Group 1, every stride and dilation 1, explicit pads: what the Conv kernels compute."""
    return (_attr(node, "group", 1) == 1 and all(v == 1 for v in _attr(node, "strides", []))
            and all(v == 1 for v in _attr(node, "dilations", []))
            and not any(a.name == "auto_pad" for a in node.attribute))


def _conv3d_runs(node: Any, w: Any) -> bool:
    """Whether the kernel computes this 3-D ``Conv``: ``_plain``, no bias, pads that keep the size."""
    kernel = list(w.dims[2:])
    pads = list(_attr(node, "pads", [0] * 6))
    if node.input[2:] and node.input[2]:
        return False  # a bias: none of the decoder's 3-D convs has one, so the kernel's bias path stays untested
    return _plain(node) and all(pads[d] + pads[3 + d] == kernel[d] - 1 for d in range(3))


def _winograd_runs(node: Any, w: Any) -> bool:
    """Whether this 2-D ``Conv`` goes to Winograd F(2x2, 3x3): ``_plain``, 3x3, pad 1, and wide (>= 256 channels in
    and out: the FPN's output convolutions; a narrower one gains too little over ONNX Runtime's)."""
    return (list(w.dims[2:]) == [3, 3] and w.dims[0] >= 256 and w.dims[1] >= 256 and w.dims[1] % 8 == 0
            and list(_attr(node, "pads", [0])) == [1, 1, 1, 1] and _plain(node))


def fuse(model: Any) -> int:
    """Point every ``DeformConv``, 3-D ``Conv`` and wide 3x3 2-D ``Conv`` node of ``model`` (an ``onnx.ModelProto``,
    edited in place) that the kernels compute at the library's ops; returns how many it rewrote (0: unchanged)."""
    import onnx

    weights = {t.name: t for t in model.graph.initializer}
    count = 0
    for node in model.graph.node:
        if node.domain not in ("", "ai.onnx") or node.op_type not in ("DeformConv", "Conv"):
            continue
        w = weights.get(node.input[1])
        if w is None or w.dims[0] % 16 or w.data_type != onnx.TensorProto.FLOAT:
            continue
        if node.op_type == "DeformConv":
            if len(w.dims) != 4 or _attr(node, "group", 1) != 1 or _attr(node, "offset_group", 1) != 1:
                continue
        elif len(w.dims) == 5 and _conv3d_runs(node, w):
            node.op_type = "Conv3d"
        elif len(w.dims) == 4 and _winograd_runs(node, w):
            node.op_type = "Conv2dWinograd"
        else:
            continue
        node.domain = DOMAIN
        count += 1
    if count and not any(o.domain == DOMAIN for o in model.opset_import):
        model.opset_import.append(onnx.helper.make_opsetid(DOMAIN, 1))
    return count


def _rewritten(path: Path) -> str | bytes | None:
    """The rewritten graph of ``path``: the path of its copy beside it (made once, atomically: a warm start reads it
    instead of parsing and re-serialising the graph again, seconds for the paper decoder's 514 MB), or its bytes
    where that folder is read-only; None where nothing in it is rewritten."""
    import onnx

    copy = path.with_name(f"{path.stem}.ort-fused-v{REWRITE_VERSION}.onnx")
    marker = path.with_name(f"{path.stem}.ort-fused-v{REWRITE_VERSION}.none")
    if copy.is_file() and copy.stat().st_mtime >= path.stat().st_mtime:
        return str(copy)
    if marker.is_file() and marker.stat().st_mtime >= path.stat().st_mtime:
        return None
    model = onnx.load(str(path))
    count = fuse(model)
    try:
        if count == 0:
            marker.touch()
            return None
        tmp = copy.with_name(copy.name + ".tmp")
        onnx.save(model, str(tmp))
        tmp.replace(copy)
        return str(copy)
    except OSError:
        return model.SerializeToString() if count else None


def session_sources(graphs: dict[str, Path], opts: Any) -> dict[str, str | bytes]:
    """What to give ``onnxruntime.InferenceSession`` for each graph file of ``graphs``: its rewritten copy where it
    has nodes the kernels compute and the library is usable here, else its path. Registers the library in ``opts``
    (an ``onnxruntime.SessionOptions``, to be used for these sessions) once, where any graph was rewritten."""
    library = fused_library()
    out: dict[str, str | bytes] = {name: str(path) for name, path in graphs.items()}
    if library is None:
        return out
    for name, path in graphs.items():
        rewritten = _rewritten(path)
        if rewritten is not None:
            out[name] = rewritten
            log.info("onnxruntime: the %s graph's convolutions run in %s", name, library.name)
    if any(src != str(graphs[name]) for name, src in out.items()):
        opts.register_custom_ops_library(str(library))
    return out
