"""The benchmarks' real frame: the first nuScenes sample of ../shared/data as network tensors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from PIL import Image

from m2occ.client import request_from_folder
from m2occ.model.predictor import CameraInput, CameraSet, Predictor

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"


def real_camera_set() -> CameraSet:
    """The six JPEGs and calibration of ``SAMPLE`` as a predictor request."""
    import io

    req = request_from_folder(SAMPLE, vehicle_id="bench")
    return CameraSet([CameraInput(c.name, Image.open(io.BytesIO(c.image)), c.width, c.height,
                                  np.reshape(c.intrinsics, (3, 3)), np.reshape(c.sensor2lidar, (4, 4)))
                      for c in req.cameras])


def real_frame(predictor: Predictor) -> tuple[torch.Tensor, torch.Tensor, list[str]]:
    """(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4], camera names) of ``SAMPLE`` for ``predictor``."""
    images, l2i, _, _, _ = predictor.prepare(real_camera_set())
    return images, l2i, list(predictor.cfg.camera_names)


# the benchmarks' k missing views, in order
BENCH_MISSING = ("CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_RIGHT", "CAM_FRONT", "CAM_BACK_LEFT")


def bench_inputs(checkpoint: str, k: int, threads: int) -> tuple[Predictor, torch.Tensor, torch.Tensor, torch.Tensor]:
    """(predictor, images, lidar2img, view_mask [1, N]) of the real frame with the first k ``BENCH_MISSING`` missing."""
    torch.set_num_threads(threads)
    p = Predictor.load(checkpoint or None)
    images, l2i, names = real_frame(p)
    mask = torch.ones(1, len(names), dtype=torch.bool)
    for cam in BENCH_MISSING[:k]:
        mask[0, names.index(cam)] = False
    return p, images, l2i, mask


def runtime_for(p: Predictor, runtime: str, precision: str, threads: int):
    """``m2occ.model.inference.autoselect.make_runtime`` for the predictor's checkpoint as the service builds it (its int8
    graph and
    accuracy record beside it; "auto" measures and may use the choice cached by an earlier start)."""
    from m2occ.model.inference.autoselect import make_runtime
    from m2occ.model.inference.checkpoint import int8_for, load_accuracy

    rt, _ = make_runtime(p.model, runtime=runtime, precision=precision, threads=threads,
                         int8_ir=int8_for(p.loaded.path, p.sha256), accuracy=load_accuracy(p.loaded.path, p.sha256),
                         sha256=p.sha256, wait_specialised=True)
    return rt
