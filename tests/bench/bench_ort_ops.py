"""Benchmark: our fused kernels (m2occ.model.inference.ort_ops) against ONNX Runtime's own op, per layer shape.

The paper network's shapes, each a one-node graph in two sessions of one process, ONNX Runtime's op and ours, the
same weights and inputs; rounds interleaved, the best of ``--repeat`` runs per round, the median round reported:

* DCNv2 (``DeformConv``): layer3's 23 blocks (6 views, 256 -> 256 channels, 58 x 100) and layer4's 3 (512, 29 x 50),
  offsets of a few pixels, a mask in [0, 1).
* The FPN's 3x3 ``Conv`` at 1/8 and 1/16 (512 -> 512 channels; ours is Winograd F(2x2, 3x3), so its GFLOP/s are
  the direct convolution's FLOPs over its time).
* 3x3x3 ``Conv``: the decoder's level shapes and the head's finest one.

Printed per shape: ms each, GFLOP/s each, the ratio; and this CPU's fp32 peak (``bench_paper_profile.peaks``:
``torch.mm`` 2048^3, best of 5) so that the shares are comparable across machines. Reported, not asserted. The CPU is printed.

    .venv/bin/python -m tests.bench.bench_ort_ops [--threads 2] [--rounds 3] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics

import numpy as np
import onnx
import onnxruntime as ort
from onnx import TensorProto, helper, numpy_helper

from m2occ.model.inference import ort_ops
from m2occ.model.inference.capabilities import cpu_model
from tests.bench.bench_paper_profile import _seconds, peaks

# name: (op, C, M, spatial, count per frame)
SHAPES = {
    "DCN layer3": ("DeformConv", 256, 256, (58, 100), 23),
    "DCN layer4": ("DeformConv", 512, 512, (29, 50), 3),
    "FPN 3x3 at 1/8 (Winograd)": ("Conv", 512, 512, (116, 200), 1),
    "FPN 3x3 at 1/16 (Winograd)": ("Conv", 512, 512, (58, 100), 1),
    "Conv3d encoders.0 (100x100x8)": ("Conv", 128, 128, (100, 100, 8), 2),
    "Conv3d encoders.1 (50x50x4)": ("Conv", 256, 256, (50, 50, 4), 6),
    "Conv3d encoders.2 (25x25x2)": ("Conv", 512, 512, (25, 25, 2), 12),
    "Conv3d head (200x200x16)": ("Conv", 64, 32, (200, 200, 16), 1),
}


def _graph(op: str, c: int, m: int, spatial: tuple[int, ...]) -> tuple[onnx.ModelProto, dict[str, np.ndarray], float]:
    rng = np.random.default_rng(0)
    n = 6 if len(spatial) == 2 else 1  # the backbone's six views; the decoder's one volume
    x = rng.standard_normal((n, c, *spatial), dtype=np.float32)
    w = (rng.standard_normal((m, c, *([3] * len(spatial)))) * 0.05).astype(np.float32)
    inputs = [helper.make_tensor_value_info("x", TensorProto.FLOAT, list(x.shape))]
    feed = {"x": x}
    if op == "DeformConv":
        feed["off"] = (rng.standard_normal((n, 18, *spatial)) * 2).astype(np.float32)
        feed["mask"] = rng.random((n, 9, *spatial), dtype=np.float32)
        inputs += [helper.make_tensor_value_info(k, TensorProto.FLOAT, list(feed[k].shape)) for k in ("off", "mask")]
        node = helper.make_node("DeformConv", ["x", "w", "off", "", "mask"], ["y"], pads=[1] * 4)
        opset = 19
    else:
        node = helper.make_node("Conv", ["x", "w"], ["y"], pads=[1] * (2 * len(spatial)))
        opset = 17
    graph = helper.make_graph([node], "g", inputs, [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
                              [numpy_helper.from_array(w, "w")])
    flops = 2.0 * n * float(np.prod(spatial)) * c * w[0, 0].size * m
    return helper.make_model(graph, opset_imports=[helper.make_opsetid("", opset)]), feed, flops


def _session(model: onnx.ModelProto, threads: int, fused: bool) -> ort.InferenceSession:
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    model = onnx.ModelProto.FromString(model.SerializeToString())
    if fused:
        assert ort_ops.fuse(model) == 1
        opts.register_custom_ops_library(str(ort_ops.LIBRARY))
    return ort.InferenceSession(model.SerializeToString(), opts, providers=["CPUExecutionProvider"])


def _best(sess: ort.InferenceSession, feed: dict[str, np.ndarray], repeat: int) -> float:
    return min(_seconds(lambda: sess.run(None, feed)) for _ in range(repeat))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (median reported)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per round and session (best taken)")
    args = ap.parse_args()
    if not ort_ops.library_runs_here():
        raise SystemExit("bench_ort_ops: the library is not built (bash scripts/build_ort_ops.sh) or this CPU lacks "
                         "AVX2 + FMA")
    print(f"CPU {cpu_model()}, {args.threads} threads; fp32 peak {peaks(args.threads, ('fp32',))['fp32']:.0f} GFLOP/s\n")
    print("| shape | per frame | ONNX Runtime | ours | ratio | ms saved per frame |")
    print("|---|---|---|---|---|---|")
    total = 0.0
    for name, (op, c, m, spatial, count) in SHAPES.items():
        model, feed, flops = _graph(op, c, m, spatial)
        theirs, ours = _session(model, args.threads, False), _session(model, args.threads, True)
        theirs.run(None, feed)
        ours.run(None, feed)
        rounds = [(_best(theirs, feed, args.repeat), _best(ours, feed, args.repeat)) for _ in range(args.rounds)]
        t0 = statistics.median(r[0] for r in rounds)
        t1 = statistics.median(r[1] for r in rounds)
        total += (t0 - t1) * count * 1000
        print(f"| {name} | {count} | {t0 * 1000:.0f} ms, {flops / t0 / 1e9:.0f} GFLOP/s | "
              f"{t1 * 1000:.0f} ms, {flops / t1 / 1e9:.0f} GFLOP/s | {t0 / t1:.2f}x | {(t0 - t1) * count * 1000:.0f} |")
    print(f"\nsaved per full frame, these shapes: {total:.0f} ms")


if __name__ == "__main__":
    main()
