"""Fast decode: JPEGs decoded by DCT scaling at near the model's input size give (nearly) the grid of a full decode,
with the calibration exact for the scale produced."""

from __future__ import annotations

import io
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from PIL import Image

from m2occ.client import request_from_folder
from m2occ.model.errors import InputError
from m2occ.model.predictor import CameraInput, CameraSet, Predictor
from m2occ.service.decode import dct_scale, decode_all, decode_image
from tests.conftest import SAMPLE_0061


@pytest.fixture(scope="module")
def sample():
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    return request_from_folder(SAMPLE_0061, drop=["CAM_BACK"])


def test_dct_scale_only_when_it_divides_the_image_exactly():
    assert dct_scale((1600, 900), (288, 160)) == 4  # 400x225: exact, and not below the input size
    assert dct_scale((1600, 900), (128, 64)) == 4  # 1/8 would give 112.5 rows: not exact, so 1/4
    assert dct_scale((1600, 928), (128, 64)) == 8
    assert dct_scale((1600, 900), (1600, 928)) == 1  # the paper's input: no reduction
    assert dct_scale((1601, 900), (288, 160)) == 1


def test_draft_decode_matches_the_full_decode(sample):
    cam = next(c for c in sample.cameras if c.image)
    fast = decode_image(cam.image, "cameras[0].image", 40_000_000, (288, 160))
    full = Image.open(io.BytesIO(cam.image)).convert("RGB").resize((288, 160), Image.BILINEAR)
    assert fast.dct_scale == 4 and fast.native_size == (1600, 900) and fast.image.size == (288, 160)
    diff = np.abs(np.asarray(fast.image, np.int16) - np.asarray(full, np.int16))
    print(f"mean |draft - full| = {diff.mean():.2f} grey levels")
    assert diff.mean() < 4.0  # the same picture; DCT scaling filters a little differently


def test_the_grid_from_draft_decoded_images_matches_the_full_decode(sample):
    p = Predictor.load()
    h, w = p.cfg.image_size
    jobs = [(c.image, f"cameras[{i}].image") for i, c in enumerate(sample.cameras) if c.image]
    with ThreadPoolExecutor(6) as pool:
        fast = iter(decode_all(pool, jobs, 40_000_000, (w, h)))

    def cams(images) -> CameraSet:
        out = []
        for c in sample.cameras:
            img = next(images) if c.image else None
            # the calibration refers to the encoded image's own size, whatever size the pixels come in
            out.append(CameraInput(c.name, img, c.width, c.height, np.reshape(c.intrinsics, (3, 3)),
                                   np.reshape(c.sensor2lidar, (4, 4))))
        return CameraSet(out)

    full = iter([Image.open(io.BytesIO(c.image)).convert("RGB") for c in sample.cameras if c.image])
    a = p.predict(cams(d.image for d in fast)).labels
    b = p.predict(cams(full)).labels
    agree = float((a == b).mean())
    occ_agree = float(((a > 0) == (b > 0)).mean())
    print(f"draft vs full decode: {100 * agree:.2f} % of voxels equal, {100 * occ_agree:.2f} % same occupancy")
    assert agree > 0.97


def test_libjpeg_turbo_decode_equals_pillows_draft_and_still_refuses_corrupt_jpegs(sample, monkeypatch):
    import m2occ.service.decode as decode

    if decode.simplejpeg is None:
        pytest.skip("simplejpeg not installed")
    cam = next(c for c in sample.cameras if c.image)
    turbo = decode_image(cam.image, "cameras[0].image", 40_000_000, (288, 160))
    monkeypatch.setattr(decode, "simplejpeg", None)  # Pillow's own DCT-scaled decode
    pillow = decode_image(cam.image, "cameras[0].image", 40_000_000, (288, 160))
    assert turbo.dct_scale == pillow.dct_scale == 4
    assert np.array_equal(np.asarray(turbo.image), np.asarray(pillow.image))
    monkeypatch.undo()
    with pytest.raises(InputError) as err:
        decode_image(cam.image[: len(cam.image) // 2], "cameras[3].image", 40_000_000, (288, 160))
    assert err.value.field == "cameras[3].image"
