"""Benchmark: the paper config's OpenVINO fp32 staged graphs against eager on the real frame, at full size.

Prints, for k = 0 and 1 (CAM_BACK missing): the argmax agreement over the 200x200x16 grid, the largest confidence
difference (uint8), each runtime's time and the graph runtime's fallbacks to eager. ``CHECKPOINT``: a converted
SurroundOcc checkpoint (``m2occ convert surroundocc``); its weights do not change what is compared.

    .venv/bin/python -m tests.bench.bench_paper_agreement CHECKPOINT [--threads 2]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    import torch

    from m2occ.model.inference import checkpoint
    from m2occ.model.inference.autoselect import make_runtime
    from m2occ.model.inference.capabilities import cpu_model
    from m2occ.model.predictor import Predictor
    from tests.bench.real_frame import real_camera_set

    torch.set_num_threads(args.threads)
    predictor = Predictor.load(args.checkpoint)
    images, l2i, mask, _, extent = predictor.prepare(real_camera_set())
    model = checkpoint.load(args.checkpoint).model
    eager = make_runtime(model, runtime="eager", precision="fp32")[0]
    graphs = make_runtime(model, runtime="openvino", precision="fp32", threads=args.threads)[0]
    back = list(predictor.cfg.camera_names).index("CAM_BACK")
    print(f"{cpu_model()}, {args.threads} threads, paper config\n")
    print("| k | argmax agreement | max abs confidence delta | eager s | openvino s | fallbacks |")
    print("|---|---|---|---|---|---|")
    for k, drop in ((0, []), (1, [back])):
        m = mask.clone()
        m[0, drop] = False
        t = time.perf_counter()
        a = eager.run(images, l2i, m, True, extent)
        te = time.perf_counter() - t
        t = time.perf_counter()
        b = graphs.run(images, l2i, m, True, extent)
        tg = time.perf_counter() - t
        agree = float((a.labels == b.labels).float().mean())
        dconf = int((a.confidence.int() - b.confidence.int()).abs().max())
        print(f"| {k} | {100 * agree:.4f} % | {dconf}/255 | {te:.1f} | {tg:.1f} | {graphs.fallbacks} |", flush=True)


if __name__ == "__main__":
    main()
