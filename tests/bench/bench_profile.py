"""Benchmark: where a frame's time goes, per part of the network, in eager torch and in OpenVINO.

The shipped checkpoint on the real nuScenes frame, k = 0 and k = 3 missing views (CAM_FRONT_LEFT, CAM_BACK,
CAM_BACK_RIGHT), 2 threads by default:

* **eager**: forward hooks time each top-level part of ``M2Occ`` (backbone, mmr, encoders.i, head, fmm_volumes.i;
  the head runs twice with FMM at the encoders: its gate pass and the real one), plus torch.profiler's operators
  by self time.
* **OpenVINO, the staged graphs we serve** and **OpenVINO, the whole graph** (``forward_graph``, what ``m2occ export``
  writes for Triton): the CPU plugin's per-layer counters (``PERF_COUNT``), summed per part of the network (the
  ONNX node names carry the module path) and per layer type x kernel, fp32 and, where the checkpoint has them, the
  int8 stage graphs.

Each (runtime, k) is the median of --repeats after two warm-ups; the counters are of the last run. Reported, not
asserted. The CPU is printed: per-layer kernels differ by CPU (brgconv_avx2 / avx512 / amx).

    .venv/bin/python -m tests.bench.bench_profile [--repeats 5] [--threads 2] [--top 8] [--out results/runtimes/profile.md]
"""

from __future__ import annotations

import argparse
import collections
import statistics
import sys
import tempfile
import time
from pathlib import Path

import torch

from tests.bench.real_frame import BENCH_MISSING, bench_inputs

PARTS = ("backbone", "mmr", "encoders", "head", "fmm_volumes", "fmm")


def part_of(node: str) -> str:
    """The network part an ONNX / OpenVINO node belongs to, from its name (``/model/encoders.0/...``)."""
    pieces = [p for p in node.replace(".", "/").split("/") if p]
    for i, p in enumerate(pieces):
        if p in PARTS:
            idx = pieces[i + 1] if i + 1 < len(pieces) and pieces[i + 1].isdigit() else ""
            return f"{p}.{idx}" if idx else p
    return "other (glue: projections, masks, casts)"


def median_ms(fn, repeats: int) -> float:
    fn()
    fn()
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - t) * 1e3)
    return statistics.median(ts)


def eager_profile(p, images, l2i, mask, repeats: int) -> tuple[float, dict[str, float], list[tuple[str, float]]]:
    """(median ms, ms per part of the last run, torch.profiler's top operators by self CPU ms per frame)."""
    from m2occ.model.data.nuscenes import normalize_images

    model = p.model
    spent: dict[str, float] = collections.defaultdict(float)
    starts: dict[str, float] = {}
    hooks = []
    parts = [("backbone", model.backbone), ("mmr", model.mmr), ("head", model.head)]
    parts += [(f"encoders.{i}", e) for i, e in enumerate(model.encoders)]
    parts += [(f"fmm_volumes.{i}", f) for i, f in enumerate(model.fmm_volumes or [])]
    for name, mod in parts:
        if mod is None:
            continue
        hooks.append(mod.register_forward_pre_hook(lambda _m, _a, n=name: starts.__setitem__(n, time.perf_counter())))
        hooks.append(mod.register_forward_hook(
            lambda _m, _a, _o, n=name: spent.__setitem__(n, spent[n] + (time.perf_counter() - starts[n]) * 1e3)))
    x = normalize_images(images)

    def run() -> None:
        with torch.inference_mode():
            model(x, l2i, mask)

    ms = median_ms(run, repeats)
    spent.clear()
    run()
    per_part = dict(spent)
    for h in hooks:
        h.remove()
    with torch.profiler.profile(activities=[torch.profiler.ProfilerActivity.CPU]) as prof:
        run()
    ops = sorted(((e.key, e.self_cpu_time_total / 1e3) for e in prof.key_averages()), key=lambda t: -t[1])
    return ms, per_part, ops


def ov_profile(requests: dict, run_frame, repeats: int) -> tuple[float, dict[str, float], dict[str, float]]:
    """(median ms of ``run_frame()``, ms per part, ms per layer type:kernel) from the per-layer counters of the
    OpenVINO infer ``requests`` that the last frame ran (compiled with ``PERF_COUNT``)."""
    ms = median_ms(run_frame, repeats)
    run_frame()
    parts: dict[str, float] = collections.Counter()
    kinds: dict[str, float] = collections.Counter()
    for req in requests.values():
        try:
            infos = req.profiling_info
        except RuntimeError:  # a request this frame never ran (another view count) has no counters
            continue
        for info in infos:
            t = info.real_time.total_seconds() * 1e3
            parts[part_of(info.node_name)] += t
            kinds[f"{info.node_type}:{info.exec_type}"] += t
    return ms, dict(parts), dict(kinds)


def ov_config(threads: int, precision_hint: str = "f32") -> dict:
    return {"INFERENCE_NUM_THREADS": threads, "PERFORMANCE_HINT": "LATENCY", "INFERENCE_PRECISION_HINT": precision_hint,
            "PERF_COUNT": True}


def staged_runner(p, images, l2i, mask, graphs: dict[str, Path], threads: int):
    """(requests, ``run_frame``) for the staged graphs (``m2occ.model.inference.stages.run_stages`` in OpenVINO)."""
    from m2occ.model.inference.stages import OpenVINOStages, run_stages

    stages = OpenVINOStages(p.model, graphs, ov_config(threads))
    return stages.requests(), lambda: run_stages(p.model, images, l2i, mask, stages)


def whole_runner(p, images, l2i, mask, graphs: dict[str, Path], threads: int):
    """(requests, ``run_frame``) for the whole graph (``M2Occ.forward_graph``, the frame's own ``mmr_table``)."""
    from m2occ.model.inference.capabilities import openvino_core
    from m2occ.model.inference.export import whole_graph_feed

    feed = whole_graph_feed(p.model, images, l2i, mask)
    req = openvino_core().compile_model(str(graphs["whole"]), "CPU", ov_config(threads)).create_infer_request()
    return {"whole": req}, lambda: req.infer(feed)


def table(title: str, rows: dict[str, float], top: int) -> list[str]:
    total = sum(rows.values()) or 1.0
    out = [f"| {title} | ms | share |", "|---|---|---|"]
    for name, ms in sorted(rows.items(), key=lambda t: -t[1])[:top]:
        out.append(f"| {name} | {ms:.1f} | {100 * ms / total:.0f} % |")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--top", type=int, default=8, help="rows per table (default 8)")
    ap.add_argument("--out", default=None, help="also write the Markdown here")
    args = ap.parse_args()

    from m2occ.model.inference.capabilities import cpu_model
    from m2occ.model.inference.checkpoint import int8_for, int8_graphs
    from m2occ.model.inference.export import export_onnx
    from m2occ.model.inference.stages import export_stages

    lines = [f"CPU {cpu_model()}, {args.threads} threads, shipped checkpoint, real nuScenes frame, "
             f"median of {args.repeats}; k = 3 misses {', '.join(BENCH_MISSING)}", ""]
    with tempfile.TemporaryDirectory() as tmp:
        p, images, l2i, _ = bench_inputs("", 0, args.threads)
        stages = export_stages(p.model, Path(tmp) / "stages")
        whole = {"whole": export_onnx(p.model, Path(tmp) / "whole.onnx", table_default=False)}
        int8 = int8_for(p.loaded.path, p.sha256)
        for k in (0, 3):
            _, _, _, mask = bench_inputs("", k, args.threads)
            ms, parts, ops = eager_profile(p, images, l2i, mask, args.repeats)
            lines += [f"### k = {k}", "", f"**eager fp32: {ms:.0f} ms**", ""]
            lines += table("eager part (hooks)", parts, args.top) + [""]
            lines += table("eager operator (self time)", dict(ops), args.top) + [""]
            runs = [("OpenVINO fp32, staged graphs", stages, staged_runner),
                    ("OpenVINO fp32, whole graph", whole, whole_runner)]
            if int8 is not None:
                runs.insert(1, ("OpenVINO int8, staged graphs", int8_graphs(int8), staged_runner))
            for title, graphs, runner in runs:
                ms, parts, kinds = ov_profile(*runner(p, images, l2i, mask, graphs, args.threads), args.repeats)
                lines += [f"**{title}: {ms:.0f} ms**", ""]
                lines += table("part (per-layer counters)", parts, args.top) + [""]
                lines += table("layer type : kernel", kinds, args.top) + [""]
            print(f"k={k} done", file=sys.stderr)
    emit(lines, args.out)


def emit(lines: list[str], out: str | None) -> None:
    """Print the report's Markdown lines, and write them to ``out`` too when given."""
    text = "\n".join(lines)
    print(text)
    if out:
        Path(out).write_text(text + "\n")


if __name__ == "__main__":
    main()
