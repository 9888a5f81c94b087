"""Benchmark: synthetic benchmark v2 generation speed (scenes per second at 320x180 on this machine's cores).

    .venv/bin/python -m tests.bench.bench_synth [--scenes 40] [--workers 2]

The goal: >= 2 scenes/s at 320x180 on 2 cores. Reports the wall-clock rate of ``m2occ synth`` (rendering,
labels with the visibility mask, JPEG and label files, the stats report) and the time per stage of one scene.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()

    from m2occ.model.data import synth
    from m2occ.model.data.synth_render import camera_rays, label_grid, render
    from m2occ.model.network.rig import Rig

    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        synth.generate(tmp, args.scenes, "train", workers=args.workers, progress=False)
        wall = time.perf_counter() - t
    base = Rig.nuscenes()
    stages = {"scene": 0.0, "render": 0.0, "labels": 0.0}
    for seed in range(5):
        t0 = time.perf_counter()
        scene = synth.make_scene(seed)
        rig = synth.scene_rig(scene, base)
        t1 = time.perf_counter()
        rays = camera_rays(rig, 320, 180)
        _, pix, depth = render(scene, rig, 320, 180, rays)
        t2 = time.perf_counter()
        label_grid(rays, depth, pix)
        t3 = time.perf_counter()
        stages["scene"] += (t1 - t0) / 5
        stages["render"] += (t2 - t1) / 5
        stages["labels"] += (t3 - t2) / 5
    print(f"\n{args.scenes} scenes at 320x180 with {args.workers} workers: {wall:.1f} s = {args.scenes / wall:.2f} "
          "scenes/s (goal >= 2)")
    print("one scene, one process: " + ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in stages.items()))


if __name__ == "__main__":
    main()
