"""Benchmark: int8 (NNCF) per stage of a converted SurroundOcc checkpoint, against fp32, in OpenVINO.

Each stage graph of the ``paper`` network quantised alone, then both (``m2occ.model.inference.int8.quantize_int8``,
as ``m2occ export --int8`` does), calibrated on one real frame's stage inputs, full and with CAM_BACK missing
(``calibration_feeds``). Reported: each variant's argmax agreement with OpenVINO fp32's labels on those two frames
(fp32 OpenVINO agrees with eager on 99.999 %+: the checkpoint's record; eager here would double the run), and one
full frame's time after an untimed one, every variant in this process in turn.

    .venv/bin/python -m tests.bench.bench_paper_int8 --checkpoint converted.safetensors [--frame FOLDER]

About 18 min and 19 GiB resident on 2 cores (NNCF's statistics over the 6-view 1600x928 backbone).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import torch

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    from m2occ.model.inference.int8 import calibration_feeds, quantize_int8
    from m2occ.model.inference.predictor import Predictor, camera_set_from_folder
    from m2occ.model.inference.stages import OpenVINOStages, export_stages, run_stages

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", required=True, help="a converted SurroundOcc checkpoint (the paper config)")
    ap.add_argument("--frame", default=str(REPO / "demo/nuscenes-scene-0061"), help="sample folder (the demo frame)")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    p = Predictor.load(args.checkpoint, runtime="eager", precision="fp32", threads=args.threads)
    images, l2i, _, _, extent = p.prepare(camera_set_from_folder(args.frame))
    sample = {"images": images[0], "lidar2img": l2i[0], "extent": extent}
    full = torch.ones(len(p.cfg.camera_names), dtype=torch.bool)
    one = full.clone()
    one[list(p.cfg.camera_names).index("CAM_BACK")] = False
    t = time.perf_counter()
    feeds = calibration_feeds(p.model, [sample], [full, one])
    print(f"calibration runs {time.perf_counter() - t:.0f} s", file=sys.stderr)
    with tempfile.TemporaryDirectory() as tmp:
        graphs = export_stages(p.model, Path(tmp) / "fp32")
        variants = {"all fp32": graphs}
        for stage in ("backbone", "decoder"):
            t = time.perf_counter()
            q = quantize_int8(graphs[stage], feeds[stage], Path(tmp) / f"{stage}.int8.xml")
            print(f"quantised {stage} in {time.perf_counter() - t:.0f} s", file=sys.stderr)
            variants[f"int8 {stage}"] = {**graphs, stage: q}
        variants["int8 both"] = {**graphs, "backbone": variants["int8 backbone"]["backbone"],
                                 "decoder": variants["int8 decoder"]["decoder"]}
        config = {"INFERENCE_NUM_THREADS": args.threads, "PERFORMANCE_HINT": "LATENCY", "INFERENCE_PRECISION_HINT": "f32"}
        stages = {n: OpenVINOStages(p.model, g, config) for n, g in variants.items()}

        def run(name: str, mask: torch.Tensor) -> torch.Tensor:
            return run_stages(p.model, images, l2i, mask[None], stages[name], extent)[0]

        refs = [run("all fp32", m) for m in (full, one)]
        lines = ["| stage graphs | argmax agreement with fp32 | k = 0 | vs OpenVINO fp32 |", "|---|---|---|---|"]
        base = None
        for name in stages:
            agree = sum(int((run(name, m) == r).sum()) for m, r in zip((full, one), refs, strict=True))
            run(name, full)
            t = time.perf_counter()
            run(name, full)
            s = time.perf_counter() - t
            base = base or s
            lines.append(f"| {name} | {100 * agree / (2 * refs[0].numel()):.4f} % | {s:.1f} s | {base / s:.1f}x |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
