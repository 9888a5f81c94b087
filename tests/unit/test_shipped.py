"""The shipped checkpoints: every one loads with its sha256 checked, fits the size budget, and the default serves."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import pytest

from m2occ.model.inference import checkpoint
from m2occ.model.predictor import Predictor, default_checkpoint

MANIFEST = Path(str(resources.files("m2occ.model").joinpath("checkpoints/manifest.json")))


def _entries() -> list[dict]:
    return json.loads(MANIFEST.read_text())["models"]


def test_manifest_lists_the_default_and_the_baseline():
    data = json.loads(MANIFEST.read_text())
    variants = {m["name"]: m["variant"] for m in data["models"]}
    assert variants[data["default"]] == "mmr_fmm"
    assert "baseline" in variants.values()
    for m in data["models"]:
        for key in ("name", "file", "sha256", "variant", "config", "data", "steps", "wall_time_s", "hardware"):
            assert m.get(key) is not None, (m["name"], key)


@pytest.mark.parametrize("entry", _entries(), ids=lambda e: e["name"])
def test_every_shipped_checkpoint_loads_with_its_sha256(entry):
    path = MANIFEST.parent / entry["file"]
    assert path.stat().st_size <= 25 * 1024 * 1024
    assert checkpoint.sha256_file(path) == entry["sha256"]
    loaded = checkpoint.load(path)
    assert loaded.sha256 == entry["sha256"] and loaded.variant == entry["variant"]
    assert loaded.config.name == entry["config"]


def test_default_predictor_on_the_real_sample(nuscenes_sample):
    import io

    import numpy as np
    from PIL import Image

    from m2occ.client import request_from_folder
    from m2occ.model.predictor import CameraInput, CameraSet

    assert default_checkpoint().name.startswith("m2occ-small")
    p = Predictor.load()
    req = request_from_folder(nuscenes_sample, drop=["CAM_BACK"])
    cams = CameraSet([CameraInput(c.name, Image.open(io.BytesIO(c.image)).convert("RGB") if c.image else None,
                                  c.width, c.height, np.reshape(c.intrinsics, (3, 3)), np.reshape(c.sensor2lidar, (4, 4)))
                      for c in req.cameras])
    pred = p.predict(cams)
    assert pred.labels.shape == tuple(p.cfg.grid_size)
    assert {v.name: v.status for v in pred.views}["CAM_BACK"] == "reconstructed"
    assert pred.labels.max() <= 16
