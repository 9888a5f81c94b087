import json
import math

import numpy as np
import pytest

from m2occ.model.errors import CalibrationError
from m2occ.model.network.rig import Rig, decompose_lidar2img


def _ring_rig(yaws_deg: list[float], fx: float = 500.0, width: int = 1000, height: int = 600) -> Rig:
    """Cameras at the given yaws (LiDAR frame, z up), all horizontal, identical intrinsics."""
    ks, ts, names = [], [], []
    for i, yaw in enumerate(yaws_deg):
        y = math.radians(yaw)
        fwd = np.array([math.cos(y), math.sin(y), 0.0])
        right = np.array([math.sin(y), -math.cos(y), 0.0])  # image x: to the right of the view direction
        down = np.array([0.0, 0.0, -1.0])
        t = np.eye(4)
        t[:3, :3] = np.stack([right, down, fwd], axis=1)
        ks.append([[fx, 0, width / 2], [0, fx, height / 2], [0, 0, 1]])
        ts.append(t)
        names.append(f"C{i}")
    return Rig.from_calibration(names, ks, ts, [(width, height)] * len(names))


def test_nuscenes_ring_and_neighbours():
    rig = Rig.nuscenes()
    assert rig.ring() == ["CAM_FRONT", "CAM_FRONT_LEFT", "CAM_BACK_LEFT", "CAM_BACK", "CAM_BACK_RIGHT",
                          "CAM_FRONT_RIGHT"]
    assert rig.neighbours("CAM_BACK") == ("CAM_BACK_RIGHT", "CAM_BACK_LEFT")
    assert rig.neighbours("CAM_FRONT") == ("CAM_FRONT_LEFT", "CAM_FRONT_RIGHT")
    assert abs(rig.camera("CAM_FRONT").yaw_deg - 90) < 2


def test_nuscenes_overlaps_are_physical():
    rig = Rig.nuscenes()
    for name in rig.names:
        left, right = rig.overlap_degrees(name)
        # nuScenes' adjacent cameras overlap by a few to ~12 degrees.
        assert 4.0 <= left <= 13.0 and 4.0 <= right <= 13.0, (name, left, right)
        # Symmetric: my left overlap is my left neighbour's right overlap.
        ln = rig.neighbours(name)[0]
        assert abs(left - rig.overlap_degrees(ln)[1]) < 1e-6
    # At stride 32 of 1600 px, 50 columns; overlaps of 4-12 degrees of a ~65 degree FOV = 3-11 columns.
    for name in rig.names:
        cl, cr = rig.overlap_columns(name, 32)
        assert 3 <= cl <= 11 and 3 <= cr <= 11, (name, cl, cr)
    assert rig.overlap_columns("CAM_FRONT", 32) == (8, 7)


def test_lidar2img_matches_calibration_json(nuscenes_sample):
    rig = Rig.nuscenes()
    cal = json.loads((nuscenes_sample / "calibration.json").read_text())["cameras"]
    mats = rig.lidar2img().numpy()
    for i, name in enumerate(rig.names):
        ref = np.array(cal[name]["lidar2img_4x4"])
        assert np.abs(mats[i] - ref).max() / np.abs(ref).max() < 1e-4


def test_lidar2img_resize_and_crop_move_pixels_consistently():
    rig = Rig.nuscenes()
    pt = np.array([0.5, 12.0, 0.3, 1.0])  # 12 m ahead of the car
    full = rig.lidar2img().numpy()[0] @ pt
    u, v = full[0] / full[2], full[1] / full[2]
    half = rig.lidar2img((450, 800)).numpy()[0] @ pt
    assert np.allclose([half[0] / half[2], half[1] / half[2]], [u / 2, v / 2], atol=1e-3)
    crop = rig.lidar2img((400, 800), crops=[(100, 50, 900, 450)] * 6).numpy()[0] @ pt
    assert np.allclose([crop[0] / crop[2], crop[1] / crop[2]], [u - 100, v - 50], atol=1e-3)


def test_from_lidar2img_roundtrip():
    rig = Rig.nuscenes()
    rig2 = Rig.from_lidar2img(rig.names, list(rig.lidar2img().double().numpy()), [(1600, 900)] * 6)
    for a, b in zip(rig.cameras, rig2.cameras, strict=True):
        assert np.allclose(a.intrinsics, b.intrinsics, rtol=1e-4, atol=1e-3)
        assert np.allclose(a.sensor2lidar, b.sensor2lidar, atol=1e-4)
    assert rig2.ring() == rig.ring()


@pytest.mark.parametrize("n", [4, 8])
def test_regular_rings(n):
    # fx = 500 on 1000 px: 90 degree FOV.
    rig = _ring_rig([i * 360.0 / n for i in range(n)])
    assert rig.ring() == [f"C{i}" for i in range(n)]
    for i in range(n):
        assert rig.neighbours(f"C{i}") == (f"C{(i + 1) % n}", f"C{(i - 1) % n}")
        left, right = rig.overlap_degrees(f"C{i}")
        assert left == pytest.approx(90 - 360 / n, abs=1e-6) and right == pytest.approx(90 - 360 / n, abs=1e-6)
    cl, _ = rig.overlap_columns("C0", 10)
    if n == 4:
        assert cl == 0  # edges just touch: no overlap
    else:
        # 45 deg overlap: from the left edge (-45 deg) to 0 deg = 500 px = 50 columns at stride 10
        assert cl == 50


def test_uneven_layout():
    rig = _ring_rig([0.0, 100.0, 170.0, 270.0, 300.0])
    assert rig.ring() == ["C0", "C1", "C2", "C3", "C4"]
    assert rig.neighbours("C2") == ("C3", "C1")
    left, right = rig.overlap_degrees("C2")
    assert left == pytest.approx(90 - 100) and right == pytest.approx(90 - 70)
    assert rig.overlap_columns("C2", 10)[0] == 0  # a 10 degree gap
    assert rig.overlap_columns("C2", 10)[1] > 0
    # out-of-order rig input still gives the yaw ring starting at rig[0]
    shuffled = rig.subset(["C3", "C0", "C4", "C2", "C1"])
    assert shuffled.ring() == ["C3", "C4", "C0", "C1", "C2"]


def test_two_camera_rig():
    rig = _ring_rig([0.0, 180.0], fx=300.0)
    assert rig.neighbours("C0") == ("C1", "C1")


def test_errors_are_typed_and_name_the_field():
    good_k = [[500, 0, 500], [0, 500, 300], [0, 0, 1]]
    with pytest.raises(CalibrationError) as e:
        Rig.from_calibration(["A"], [good_k], [np.eye(4)], [(1000, 600)])
    assert e.value.field == "cameras"
    bad = [[np.nan, 0, 500], [0, 500, 300], [0, 0, 1]]
    with pytest.raises(CalibrationError, match="NaN") as e:
        Rig.from_calibration(["A", "B"], [good_k, bad], [np.eye(4)] * 2, [(1000, 600)] * 2)
    assert e.value.field == "cameras[1].intrinsics"
    with pytest.raises(CalibrationError, match="singular"):
        Rig.from_calibration(["A", "B"], [good_k, [[0, 0, 0], [0, 500, 300], [0, 0, 1]]], [np.eye(4)] * 2,
                             [(1000, 600)] * 2)
    skew = np.eye(4)
    skew[0, 1] = 0.3
    with pytest.raises(CalibrationError, match="not a rotation") as e:
        Rig.from_calibration(["A", "B"], [good_k] * 2, [np.eye(4), skew], [(1000, 600)] * 2)
    assert e.value.field == "cameras[1].sensor2lidar"
    mirror = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(CalibrationError, match="not a rotation"):
        Rig.from_calibration(["A", "B"], [good_k] * 2, [np.eye(4), mirror], [(1000, 600)] * 2)
    with pytest.raises(CalibrationError, match="shape"):
        Rig.from_calibration(["A", "B"], [good_k, [[1, 2], [3, 4]]], [np.eye(4)] * 2, [(1000, 600)] * 2)
    with pytest.raises(CalibrationError, match="duplicated"):
        Rig.from_calibration(["A", "A"], [good_k] * 2, [np.eye(4)] * 2, [(1000, 600)] * 2)
    with pytest.raises(CalibrationError, match="singular"):
        decompose_lidar2img(np.zeros((4, 4)), "x")
