"""ONNX Runtime sessions with this project's fused DCNv2 kernel: the library, and the graph rewrite that uses it.

``deform_conv.cc`` (built by ``scripts/build_ort_ops.sh`` into ``libm2occ_ort_ops.so`` beside it) is ONNX's
``DeformConv`` as one AVX2 kernel: channel-vectorised bilinear sampling into a cache-sized tile, then an FMA
micro-kernel, instead of ONNX Runtime's scalar whole-view im2col and a separate GEMM (1.2-1.3x faster per layer on a
Zen 3; results/surroundocc/serving-avx2.md). The exported graphs keep the standard op (OpenVINO and Triton read
the same files); ``session_source`` hands ONNX Runtime a copy whose ``DeformConv`` nodes are the library's
``ai.m2occ`` op, where the library is built and the CPU runs it.

Decisions a user should know:
* Only nodes the kernel computes are rewritten: ``group = offset_group = 1``, output channels a multiple of 16,
  the weight an initializer. Any other ``DeformConv`` stays ONNX Runtime's.
* Without the library (not built, or a CPU without AVX2 + FMA) the graph is served unchanged, by ONNX Runtime's own
  op, with the same results; ``fused_library`` says which, and ``m2occ capabilities`` reports it.
* Both compute the same function; they differ by float rounding (summation order), as two GEMMs do:
  ``tests/unit/test_ort_ops.py`` holds them within 1e-5 relative of each other and of torchvision's
  ``deform_conv2d`` (eager), sampling outside the image included.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from m2occ.model.inference.capabilities import cpu_flags

__all__ = ["DOMAIN", "LIBRARY", "fuse_deform_conv", "fused_library", "session_source"]

DOMAIN = "ai.m2occ"
LIBRARY = Path(__file__).with_name("libm2occ_ort_ops.so")


def fused_library() -> Path | None:
    """The built custom-op library, or None where it is not built or this CPU lacks AVX2 and FMA (its code)."""
    if not LIBRARY.is_file():
        return None
    flags = cpu_flags()
    return LIBRARY if {"avx2", "fma"} <= flags else None


def _ints(node: Any, name: str, default: int) -> int:
    import onnx

    for a in node.attribute:
        if a.name == name:
            return int(onnx.helper.get_attribute_value(a))
    return default


def fuse_deform_conv(model: Any) -> int:
    """Point every ``DeformConv`` node of ``model`` (an ``onnx.ModelProto``, edited in place) that the kernel computes
    at the library's op; returns how many it rewrote (0: ``model`` unchanged)."""
    import onnx

    weights = {t.name: t for t in model.graph.initializer}
    count = 0
    for node in model.graph.node:
        if node.op_type != "DeformConv" or node.domain not in ("", "ai.onnx"):
            continue
        w = weights.get(node.input[1])
        if (w is None or len(w.dims) != 4 or w.dims[0] % 16 or w.data_type != onnx.TensorProto.FLOAT
                or _ints(node, "group", 1) != 1 or _ints(node, "offset_group", 1) != 1):
            continue
        node.domain = DOMAIN
        count += 1
    if count and not any(o.domain == DOMAIN for o in model.opset_import):
        model.opset_import.append(onnx.helper.make_opsetid(DOMAIN, 1))
    return count


def session_source(path: Path, opts: Any) -> str | bytes:
    """What to give ``onnxruntime.InferenceSession`` for the graph at ``path``: its rewritten bytes, with the library
    registered in ``opts`` (an ``onnxruntime.SessionOptions``), where ``path`` has nodes the kernel computes and the
    library is usable here; else ``path`` itself."""
    import onnx

    library = fused_library()
    if library is None:
        return str(path)
    model = onnx.load(str(path))
    if fuse_deform_conv(model) == 0:
        return str(path)
    opts.register_custom_ops_library(str(library))
    return model.SerializeToString()
