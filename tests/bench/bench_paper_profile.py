"""Benchmark: the paper network (a converted SurroundOcc checkpoint) per stage: time, FLOPs, share of this CPU's peak.

One real frame (default the demo frame, as a request brings it: ``Predictor.prepare``), ``--threads`` threads:

* **FLOPs per part** of one full frame, counted by ``torch.utils.flop_counter`` on the eager forward (convolutions,
  matmuls, with torchvision's DCNv2 counted as its convolution's multiply-adds plus 7 per sampled input value for
  the bilinear sampling and mask, ``grid_sample`` as 7 per output value): backbone (ResNet-101 with DCN), FPN,
  lifting per level (``encoders.i``: SurroundOcc's 3D deformable attention), FMM, the 3D decoder (``head``).
* **This CPU's peak**, measured here: fp32 (``torch.mm`` of 2048 x 2048), bf16 where the CPU has it natively,
  int8 (fbgemm's quantised ``Linear``, u8 x s8), each the best of 5.
* **Time per part**: eager fp32 (forward hooks) and the fp32 staged graphs we serve in OpenVINO (the CPU plugin's
  per-layer counters, ``PERF_COUNT``) and ONNX Runtime (its profile's node events), summed per part by node name,
  at k = 0 and k = 1 (CAM_BACK missing); each
  after one untimed frame, a single timed frame (a paper frame takes tens of seconds on 2 cores).
* The share of the peak each part reaches: its FLOPs / its time / the fp32 peak.

Reported, not asserted. The CPU is printed.

    .venv/bin/python -m tests.bench.bench_paper_profile --checkpoint CONVERTED.safetensors [--frame FOLDER] [--threads 2]
        [--out results/surroundocc/profile-zen3.md]
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import sys
import tempfile
import time
from pathlib import Path

import torch

from tests.bench.bench_profile import emit, ov_config, table

PARTS = ("backbone.resnet", "backbone.fpn", "encoders.0", "encoders.1", "encoders.2", "fmm", "head")
SAMPLE_FLOPS = 7  # per bilinearly sampled value: 4 products, 3 sums (DCN's mask product included)


def part_of(name: str) -> str:
    """The part of ``PARTS`` a module path or an ONNX / OpenVINO node name belongs to (``/model/backbone/resnet/...``,
    ``M2Occ.encoders.1.layers``)."""
    p = name.replace("/", ".")
    # OpenVINO names its DCNv2 nodes DeformableConvolution_N, after no module: only the trunk has DCN
    if ".resnet" in p or p.startswith("DeformableConvolution"):
        return "backbone.resnet"
    # the backbone graph's outputs are the FPN's levels: ONNX Runtime names the fused output convolutions after
    # them (feat_0_nchwc), after no module
    if ".fpn" in p or p.startswith("feat_"):
        return "backbone.fpn"
    for i in range(3):
        if f"encoders.{i}." in p or p.endswith(f"encoders.{i}"):
            return f"encoders.{i}"
    if "fmm" in p:
        return "fmm"
    if ".head" in p:
        return "head"
    return "other (normalisation, glue)"


def _dcn_flops(x_shape, w_shape, offset_shape, *args, out_shape=None, **kw) -> int:
    n, cout, h, w = out_shape
    cin, kh, kw_ = w_shape[1], w_shape[2], w_shape[3]
    taps = n * h * w * cin * kh * kw_
    return 2 * taps * cout + SAMPLE_FLOPS * taps


def _grid_sample_flops(x_shape, grid_shape, *args, out_shape=None, **kw) -> int:
    total = 1
    for d in out_shape:
        total *= d
    return SAMPLE_FLOPS * total


class _GlobalOnly:
    """The flop counter's module tracker without autograd (it needs grad_fn, which inference gives no tensor): every
    count goes to "Global", and ``flops_per_part`` splits it by forward hooks instead."""

    parents = {"Global"}

    def __enter__(self) -> _GlobalOnly:
        return self

    def __exit__(self, *args: object) -> None:
        return None


def flops_per_part(model, x: torch.Tensor, l2i: torch.Tensor, mask: torch.Tensor) -> dict[str, float]:
    """GFLOP per part of ``PARTS`` (and "total") of one eager forward (normalised images ``x`` [1, N, 3, H, W])."""
    import torchvision  # noqa: F401  (registers torch.ops.torchvision)
    from torch.utils.flop_counter import FlopCounterMode

    mapping = {torch.ops.torchvision.deform_conv2d.default: _dcn_flops,
               torch.ops.aten.grid_sampler_2d.default: _grid_sample_flops}
    counter = FlopCounterMode(display=False, custom_mapping=mapping)
    counter.mod_tracker = _GlobalOnly()
    with torch.inference_mode(), counter, per_part(model, lambda: counter.get_total_flops() / 1e9) as out:
        model(x, l2i, mask)
    return {**out, "total": counter.get_total_flops() / 1e9}


@contextlib.contextmanager
def per_part(model, read):
    """Yields {part: the sum of ``read()``'s growth over each call of that part's modules} while inside."""
    out: dict[str, float] = collections.Counter()
    at: dict[str, float] = {}
    hooks = []
    for name, mod in _part_modules(model):
        hooks.append(mod.register_forward_pre_hook(lambda _m, _a, n=name: at.__setitem__(n, read())))
        hooks.append(mod.register_forward_hook(
            lambda _m, _a, _o, n=name: out.__setitem__(n, out[n] + read() - at[n])))
    try:
        yield out
    finally:
        for h in hooks:
            h.remove()


def _part_modules(model) -> list[tuple[str, torch.nn.Module]]:
    """(part, module) for every module of ``PARTS`` (FMM once per level it refines)."""
    mods = [("backbone.resnet", model.backbone.resnet), ("backbone.fpn", model.backbone.fpn), ("head", model.head)]
    mods += [(f"encoders.{i}", e) for i, e in enumerate(model.encoders)]
    return mods + [("fmm", f) for f in (model.fmm_volumes or [])]


def peaks(threads: int, precisions: tuple[str, ...] = ("fp32", "bf16", "int8")) -> dict[str, float | None]:
    """GFLOP/s (GOP/s for int8) of this CPU at ``threads`` threads: the best of 5 2048^3 products per precision of
    ``precisions``."""
    from m2occ.model.inference.capabilities import cpu_flags

    torch.set_num_threads(threads)
    n = 2048
    out: dict[str, float | None] = {}
    flags = cpu_flags()
    for name, dtype in (("fp32", torch.float32), ("bf16", torch.bfloat16), ("int8", torch.int8)):
        if name not in precisions:
            continue
        if name == "bf16" and not ({"avx512_bf16", "amx_bf16"} & set(flags)):
            out[name] = None  # emulated, not a peak
            continue
        if dtype == torch.int8:
            # fbgemm's quantised linear (VNNI / AVX2 int8 kernels, what an int8 graph runs on); torch._int_mm has
            # no fast CPU kernel and measures ~1 GOP/s
            torch.backends.quantized.engine = "fbgemm"
            lin = torch.ao.nn.quantized.Linear(n, n)
            lin.set_weight_bias(torch.quantize_per_tensor(torch.randn(n, n), 0.05, 0, torch.qint8), None)
            xq = torch.quantize_per_tensor(torch.rand(n, n), 1 / 255, 0, torch.quint8)
            fn = lambda lin=lin, xq=xq: lin(xq)  # noqa: E731
        else:
            a, b = torch.randn(n, n).to(dtype), torch.randn(n, n).to(dtype)
            fn = lambda a=a, b=b: a @ b  # noqa: E731
        fn()
        best = min(_seconds(fn) for _ in range(5))
        out[name] = 2 * n**3 / best / 1e9
    return out


def _seconds(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def eager_parts(model, x, l2i, mask) -> tuple[float, dict[str, float]]:
    """(ms of one frame after an untimed one, ms per part) of the eager forward, by forward hooks."""
    with torch.inference_mode():
        model(x, l2i, mask)
        with per_part(model, lambda: time.perf_counter() * 1e3) as spent:
            t = time.perf_counter()
            model(x, l2i, mask)
            ms = (time.perf_counter() - t) * 1e3
    return ms, dict(spent)


def openvino_parts(model, images, l2i, mask, extent, graphs: dict[str, Path], threads: int) -> tuple[float, dict]:
    """(ms of one frame after an untimed one, ms per part from the per-layer counters) of the staged graphs."""
    from m2occ.model.inference.stages import OpenVINOStages, run_stages

    stages = OpenVINOStages(model, graphs, ov_config(threads))
    run_stages(model, images, l2i, mask, stages, extent)
    t = time.perf_counter()
    run_stages(model, images, l2i, mask, stages, extent)
    ms = (time.perf_counter() - t) * 1e3
    parts: dict[str, float] = collections.Counter()
    for req in stages.requests().values():
        try:
            infos = req.profiling_info
        except RuntimeError:  # a request the frame did not run
            continue
        for info in infos:
            parts[part_of(info.node_name)] += info.real_time.total_seconds() * 1e3
    return ms, dict(parts)


def ort_parts(model, images, l2i, mask, extent, graphs: dict[str, Path], threads: int) -> tuple[float, dict]:
    """(ms of one frame after an untimed one, ms per part from ONNX Runtime's own profile: its node events inside
    each session's last run) of the staged graphs in ONNX Runtime."""
    import json

    import onnxruntime as ort

    from m2occ.model.inference.stages import OrtStages, run_stages

    stages = OrtStages(model, graphs, threads)
    opts = ort.SessionOptions()
    opts.intra_op_num_threads, opts.inter_op_num_threads, opts.log_severity_level = threads, 1, 3
    opts.enable_profiling = True
    # beside the graphs (main's temporary folder), not in the working directory, where ONNX Runtime writes them
    opts.profile_file_prefix = str(next(iter(graphs.values())).parent / "ort_profile")
    stages._ort = {s: ort.InferenceSession(str(p), opts, providers=["CPUExecutionProvider"])
                   for s, p in graphs.items()}  # the same sessions, profiled
    run_stages(model, images, l2i, mask, stages, extent)
    t = time.perf_counter()
    run_stages(model, images, l2i, mask, stages, extent)
    ms = (time.perf_counter() - t) * 1e3
    parts: dict[str, float] = collections.Counter()
    for sess in stages._ort.values():
        events = json.loads(Path(sess.end_profiling()).read_text())
        runs = [e for e in events if e.get("name") == "model_run"]
        if not runs:
            continue
        start, end = runs[-1]["ts"], runs[-1]["ts"] + runs[-1]["dur"]
        for e in events:
            if e.get("cat") == "Node" and e["name"].endswith("_kernel_time") and start <= e["ts"] <= end:
                parts[part_of(e["name"])] += e["dur"] / 1e3
    return ms, dict(parts)


def share_table(flops: dict[str, float], ms: dict[str, float], peak: float) -> list[str]:
    out = ["| part | GFLOP | ms | GFLOP/s | share of fp32 peak |", "|---|---|---|---|---|"]
    for part in PARTS:
        if part not in flops or part not in ms:
            continue
        rate = flops[part] / (ms[part] / 1e3)
        # the peak is torch.mm's: oneDNN's convolutions reach a little more; far more means the runtime fused this
        # part's nodes into a neighbour's and named them after that one
        if rate > 1.5 * peak:
            out.append(f"| {part} | {flops[part]:.1f} | {ms[part]:.0f} | - | (timed with its fused neighbours) |")
            continue
        out.append(f"| {part} | {flops[part]:.1f} | {ms[part]:.0f} | {rate:.0f} | {100 * rate / peak:.0f} % |")
    other = "other (normalisation, glue)"
    if other in ms:  # nodes named after no part: layout reorders, the sampling glue between parts
        out.append(f"| {other} | - | {ms[other]:.0f} | - | - |")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", required=True, help="a converted SurroundOcc checkpoint (the paper config)")
    ap.add_argument("--frame", default=None, help="sample folder (default the demo frame)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=None, help="also write the Markdown here")
    args = ap.parse_args()

    from m2occ.model.data.nuscenes import normalize_images
    from m2occ.model.evaluation.accuracy import DEMO_FRAME
    from m2occ.model.inference.capabilities import cpu_model
    from m2occ.model.inference.predictor import Predictor, camera_set_from_folder
    from m2occ.model.inference.stages import export_stages

    torch.set_num_threads(args.threads)
    p = Predictor.load(args.checkpoint)
    frame = Path(args.frame) if args.frame else DEMO_FRAME
    images, l2i, mask, _, extent = p.prepare(camera_set_from_folder(frame))
    pk = peaks(args.threads)
    x = normalize_images(images, extent.unsqueeze(0) if extent is not None else None)
    flops = flops_per_part(p.model, x, l2i, mask)
    print(f"peaks {pk}; {flops['total']:.0f} GFLOP a frame", file=sys.stderr)
    fmt = {k: (f"{v:.0f}" if v else "not native") for k, v in pk.items()}
    lines = [f"CPU {cpu_model()}, {args.threads} threads; {Path(args.checkpoint).name} on `{frame.name}`", "",
             f"Peak measured here: fp32 {fmt['fp32']} GFLOP/s, bf16 {fmt['bf16']}, int8 {fmt['int8']} GOP/s "
             f"(2048^3 products, best of 5). One full frame: **{flops['total']:.0f} GFLOP**.", ""]
    ms, parts = eager_parts(p.model, x, l2i, mask)
    print(f"eager {ms:.0f} ms", file=sys.stderr)
    lines += [f"### eager fp32, k = 0: {ms / 1e3:.1f} s ({flops['total'] / ms * 1e3:.0f} GFLOP/s, "
              f"{100 * flops['total'] / ms * 1e3 / pk['fp32']:.0f} % of the fp32 peak)", ""]
    lines += share_table(flops, parts, pk["fp32"]) + [""]
    with tempfile.TemporaryDirectory() as tmp:
        graphs = export_stages(p.model, Path(tmp))
        back = list(p.cfg.camera_names).index("CAM_BACK")
        for name, runner in (("OpenVINO", openvino_parts), ("ONNX Runtime", ort_parts)):
            for k in (0, 1):
                m = mask.clone()
                if k:
                    m[0, back] = False
                ms, parts = runner(p.model, images, l2i, m, extent, graphs, args.threads)
                print(f"{name} k={k} {ms:.0f} ms", file=sys.stderr)
                rate = flops["total"] / ms * 1e3
                title = f"### {name} fp32 staged graphs, k = {k}: {ms / 1e3:.1f} s"
                if k == 0:
                    title += f" ({rate:.0f} GFLOP/s, {100 * rate / pk['fp32']:.0f} % of the fp32 peak)"
                lines += [title, ""]
                lines += (share_table(flops, parts, pk["fp32"]) if k == 0 else table("part", parts, 10)) + [""]
    emit(lines, args.out)


if __name__ == "__main__":
    main()
