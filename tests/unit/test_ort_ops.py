"""Our ONNX Runtime kernels (m2occ.model.inference.ort_ops: DCNv2, 3-D convolution, Winograd 3x3) compute what eager's
torch / torchvision ops and ONNX Runtime's own ops compute, and the graph rewrite touches only the nodes they run."""

from __future__ import annotations

import platform
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch
from onnx import TensorProto, helper, numpy_helper
from torchvision.ops import deform_conv2d

from m2occ.model.inference import ort_ops

needs_library = pytest.mark.skipif(not ort_ops.library_runs_here(),
                                   reason="the library is not built, or this CPU lacks AVX2 + FMA (its code)")


def _graph(w: np.ndarray, b: np.ndarray | None, x_shape: tuple, off_shape: tuple, *, stride: int, pad: int,
           dilation: int) -> onnx.ModelProto:
    inits = [numpy_helper.from_array(w, "w")] + ([numpy_helper.from_array(b, "b")] if b is not None else [])
    node = helper.make_node("DeformConv", ["x", "w", "off", "b" if b is not None else "", "mask"], ["y"],
                            strides=[stride, stride], pads=[pad] * 4, dilations=[dilation, dilation])
    mask_shape = (off_shape[0], off_shape[1] // 2, *off_shape[2:])
    graph = helper.make_graph(
        [node], "dcn",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, list(x_shape)),
         helper.make_tensor_value_info("off", TensorProto.FLOAT, list(off_shape)),
         helper.make_tensor_value_info("mask", TensorProto.FLOAT, list(mask_shape))],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], inits)
    return helper.make_model(graph, opset_imports=[helper.make_opsetid("", 19)])


def _assert_close(ours: np.ndarray, theirs: np.ndarray, eager: np.ndarray, shape: tuple) -> None:
    """Ours within 1e-5 of the output's scale of eager's and of ONNX Runtime's, all of ``shape``."""
    assert ours.shape == eager.shape == shape
    scale = float(np.abs(eager).max())
    assert np.abs(ours - eager).max() <= 1e-5 * scale
    assert np.abs(ours - theirs).max() <= 1e-5 * scale


def _run(model: onnx.ModelProto, feed: dict[str, np.ndarray], *, fused: bool) -> np.ndarray:
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 2
    if fused:
        assert ort_ops.fuse(model) == 1
        opts.register_custom_ops_library(str(ort_ops.LIBRARY))
    sess = ort.InferenceSession(model.SerializeToString(), opts, providers=["CPUExecutionProvider"])
    return sess.run(None, feed)[0]


@needs_library
@pytest.mark.parametrize(("n", "c", "m", "hw", "stride", "pad", "dilation", "bias"), [
    (2, 24, 32, (7, 9), 1, 1, 1, True),   # the trunk's form: 3x3, stride 1, pad 1
    (1, 5, 16, (11, 6), 2, 2, 2, False),  # stride, dilation, channels not a multiple of 8, no bias
    (3, 16, 48, (1, 13), 1, 1, 1, True),  # one row: most taps fall outside
])
def test_fused_kernel_matches_torchvision_and_onnxruntime(n: int, c: int, m: int, hw: tuple[int, int], stride: int,
                                                           pad: int, dilation: int, bias: bool) -> None:
    rng = np.random.default_rng(0)
    h, w_ = hw
    oh = (h + 2 * pad - dilation * 2 - 1) // stride + 1
    ow = (w_ + 2 * pad - dilation * 2 - 1) // stride + 1
    x = rng.standard_normal((n, c, h, w_), dtype=np.float32)
    # offsets of several pixels: many samples land between pixels, some outside the input altogether
    off = (rng.standard_normal((n, 18, oh, ow)) * 3).astype(np.float32)
    mask = rng.random((n, 9, oh, ow), dtype=np.float32)
    mask[:, 0] = 0.0  # a masked-out tap
    w = (rng.standard_normal((m, c, 3, 3)) * 0.2).astype(np.float32)
    b = rng.standard_normal(m).astype(np.float32) if bias else None
    feed = {"x": x, "off": off, "mask": mask}
    eager = deform_conv2d(torch.from_numpy(x), torch.from_numpy(off), torch.from_numpy(w),
                          None if b is None else torch.from_numpy(b), stride=stride, padding=pad,
                          dilation=dilation, mask=torch.from_numpy(mask)).numpy()
    theirs = _run(_graph(w, b, x.shape, off.shape, stride=stride, pad=pad, dilation=dilation), feed, fused=False)
    ours = _run(_graph(w, b, x.shape, off.shape, stride=stride, pad=pad, dilation=dilation), feed, fused=True)
    _assert_close(ours, theirs, eager, (n, m, oh, ow))


def test_rewrite_leaves_what_the_kernel_cannot_run() -> None:
    """20 output channels (not a multiple of 16) and a grouped DCN stay ONNX Runtime's; the others are rewritten."""
    shapes = {"a": (32, 8), "b": (20, 8), "c": (32, 4)}
    nodes, inits = [], []
    for name, (m, c) in shapes.items():
        inits.append(numpy_helper.from_array(np.zeros((m, c, 3, 3), np.float32), f"w_{name}"))
        nodes.append(helper.make_node("DeformConv", ["x", f"w_{name}", "off"], [f"y_{name}"], pads=[1, 1, 1, 1],
                                      group=2 if name == "c" else 1))
    graph = helper.make_graph(nodes, "g", [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 8, 4, 4]),
                                           helper.make_tensor_value_info("off", TensorProto.FLOAT, [1, 18, 4, 4])],
                              [helper.make_tensor_value_info(f"y_{k}", TensorProto.FLOAT, None) for k in shapes],
                              inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 19)])
    assert ort_ops.fuse(model) == 1
    assert [n.domain for n in model.graph.node] == [ort_ops.DOMAIN, "", ""]
    assert any(o.domain == ort_ops.DOMAIN for o in model.opset_import)


def test_session_sources_keep_the_path_without_fusable_nodes(tmp_path: Path) -> None:
    graph = helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "g",
                              [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1])],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1])])
    path = tmp_path / "relu.onnx"
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 19)]), str(path))
    assert ort_ops.session_sources({"g": path}, ort.SessionOptions()) == {"g": str(path)}


@needs_library
@pytest.mark.skipif(ort_ops.fused_library() is None, reason="an AVX-512 CPU serves ONNX Runtime's own kernels")
def test_session_sources_write_the_rewritten_copy_once(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    w = (rng.standard_normal((16, 8, 3, 3, 3)) * 0.2).astype(np.float32)
    path = tmp_path / "decoder.onnx"
    onnx.save(_conv3d_graph(w, (1, 8, 4, 5, 6), [1] * 6), str(path))
    opts = ort.SessionOptions()
    first = ort_ops.session_sources({"decoder": path}, opts)["decoder"]
    assert isinstance(first, str) and first != str(path) and Path(first).is_file()
    assert onnx.load(first).graph.node[0].domain == ort_ops.DOMAIN
    mtime = Path(first).stat().st_mtime_ns
    assert ort_ops.session_sources({"decoder": path}, ort.SessionOptions())["decoder"] == first
    assert Path(first).stat().st_mtime_ns == mtime  # read, not made again
    x = rng.standard_normal((1, 8, 4, 5, 6), dtype=np.float32)
    ours = ort.InferenceSession(first, opts, providers=["CPUExecutionProvider"]).run(None, {"x": x})[0]
    eager = torch.nn.functional.conv3d(torch.from_numpy(x), torch.from_numpy(w), padding=1).numpy()
    assert np.abs(ours - eager).max() <= 1e-5 * float(np.abs(eager).max())


@pytest.mark.skipif(platform.machine() != "x86_64", reason="the kernels are x86-64 AVX2 code")
def test_setup_builds_the_library() -> None:
    """scripts/setup.sh builds it (CI runs setup): a missing library would silently serve the slower ops."""
    assert ort_ops.LIBRARY.is_file()


def _conv3d_graph(w: np.ndarray, x_shape: tuple, pads: list[int]) -> onnx.ModelProto:
    graph = helper.make_graph(
        [helper.make_node("Conv", ["x", "w"], ["y"], pads=pads)], "conv3d",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, list(x_shape))],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], [numpy_helper.from_array(w, "w")])
    return helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])


@needs_library
@pytest.mark.parametrize(("c", "m", "dims", "kernel", "pads"), [
    (24, 32, (5, 6, 3), (3, 3, 3), [1, 1, 1, 1, 1, 1]),  # the decoder's form; 24 channels: taps grouped per GEMM block
    (5, 16, (4, 7, 2), (3, 3, 3), [1, 1, 1, 1, 1, 1]),   # channels not a multiple of 8
    (16, 16, (3, 4, 5), (1, 3, 3), [0, 1, 1, 0, 1, 1]),  # a kernel of another size, asymmetric per axis
])
def test_fused_conv3d_matches_torch_and_onnxruntime(c: int, m: int, dims: tuple, kernel: tuple,
                                                     pads: list[int]) -> None:
    rng = np.random.default_rng(1)
    x = rng.standard_normal((2, c, *dims), dtype=np.float32)
    w = (rng.standard_normal((m, c, *kernel)) * 0.2).astype(np.float32)
    eager = torch.nn.functional.conv3d(torch.from_numpy(x), torch.from_numpy(w), padding=tuple(pads[:3])).numpy()
    theirs = _run(_conv3d_graph(w, x.shape, pads), {"x": x}, fused=False)
    ours = _run(_conv3d_graph(w, x.shape, pads), {"x": x}, fused=True)
    _assert_close(ours, theirs, eager, (2, m, *dims))


def test_rewrite_keeps_convolutions_the_kernel_does_not_run() -> None:
    """A narrow 2-D conv, a strided 3-D conv, one with a bias and one with 20 outputs stay ONNX Runtime's."""
    cases = {"ok": ((16, 8, 3, 3, 3), {"pads": [1] * 6}), "2d": ((16, 8, 3, 3), {"pads": [1] * 4}),
             "strided": ((16, 8, 3, 3, 3), {"pads": [1] * 6, "strides": [2, 2, 2]}),
             "bias": ((16, 8, 3, 3, 3), {"pads": [1] * 6}), "m20": ((20, 8, 3, 3, 3), {"pads": [1] * 6})}
    nodes, inits = [], [numpy_helper.from_array(np.zeros(16, np.float32), "b")]
    for name, (shape, attrs) in cases.items():
        inits.append(numpy_helper.from_array(np.zeros(shape, np.float32), f"w_{name}"))
        inputs = ["x", f"w_{name}"] + (["b"] if name == "bias" else [])
        nodes.append(helper.make_node("Conv", inputs, [f"y_{name}"], **attrs))
    graph = helper.make_graph(nodes, "g", [helper.make_tensor_value_info("x", TensorProto.FLOAT, None)],
                              [helper.make_tensor_value_info(f"y_{k}", TensorProto.FLOAT, None) for k in cases], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    assert ort_ops.fuse(model) == 1
    assert [(n.domain, n.op_type) for n in model.graph.node] == [(ort_ops.DOMAIN, "Conv3d")] + [("", "Conv")] * 4


@needs_library
@pytest.mark.parametrize(("c", "m", "hw"), [
    (256, 256, (7, 9)),    # odd height and width: the last 2x2 blocks are cut at both borders
    (256, 272, (4, 100)),  # a block row longer than a work item, 17 output panels
])
def test_winograd_conv_matches_torch_and_onnxruntime(c: int, m: int, hw: tuple[int, int]) -> None:
    rng = np.random.default_rng(2)
    x = rng.standard_normal((2, c, *hw), dtype=np.float32)
    w = (rng.standard_normal((m, c, 3, 3)) * 0.05).astype(np.float32)
    b = rng.standard_normal(m).astype(np.float32)
    graph = helper.make_graph(
        [helper.make_node("Conv", ["x", "w", "b"], ["y"], pads=[1, 1, 1, 1])], "conv",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, list(x.shape))],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
        [numpy_helper.from_array(w, "w"), numpy_helper.from_array(b, "b")])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    eager = torch.nn.functional.conv2d(torch.from_numpy(x), torch.from_numpy(w), torch.from_numpy(b), padding=1).numpy()
    theirs = _run(onnx.ModelProto.FromString(model.SerializeToString()), {"x": x}, fused=False)
    ours = _run(model, {"x": x}, fused=True)
    assert model.graph.node[0].op_type == "Conv2dWinograd"
    _assert_close(ours, theirs, eager, (2, m, *hw))
