import json

import numpy as np
import pytest
import torch

from m2occ.model.data.nuscenes import (
    OccupancyDataset,
    load_infos,
    load_lidar_points,
    load_occ3d,
    load_surroundocc_labels,
)
from m2occ.model.errors import DataError
from m2occ.model.network.config import get_config
from tests.conftest import SAMPLE_0916, SHARED_DATA


def _relative_error(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_mmdet3d_info_calibration_matches_json(nuscenes_sample):
    infos = load_infos(nuscenes_sample / "n015-2018-07-24-11-22-45+0800.pkl", nuscenes_sample)
    assert len(infos) == 1
    cal = json.loads((nuscenes_sample / "calibration.json").read_text())["cameras"]
    rig = infos[0].rig
    l2i = rig.lidar2img().numpy()
    for i, cam in enumerate(rig.cameras):
        assert (cam.width, cam.height) == (1600, 900)
        assert _relative_error(l2i[i], np.array(cal[cam.name]["lidar2img_4x4"])) <= 1e-4


def test_bevformer_info_resolves_foreign_paths_and_matches_json():
    if not SAMPLE_0916.is_dir():
        pytest.skip("shared sample missing")
    infos = load_infos(SAMPLE_0916 / "infos" / "world-nuscenes_mini_infos_val.pkl", SAMPLE_0916)
    assert len(infos) == 81
    info = next(i for i in infos if i.token.startswith("b5989651"))
    # the pkl says "./data/nuscenes\\samples/CAM_FRONT/...": resolved under the sample folder
    assert all(p.is_file() for p in info.image_paths.values())
    cal = json.loads((SAMPLE_0916 / "calibration.json").read_text())["cameras"]
    l2i = info.rig.lidar2img().numpy()
    for i, cam in enumerate(info.rig.cameras):
        assert _relative_error(l2i[i], np.array(cal[cam.name]["lidar2img_4x4"])) <= 1e-4


def test_real_images_load_as_network_tensors(nuscenes_sample):
    cfg = get_config("small")
    infos = load_infos(nuscenes_sample / "n015-2018-07-24-11-22-45+0800.pkl", nuscenes_sample)
    sample = OccupancyDataset(infos, cfg)[0]
    assert sample["images"].shape == (6, 3, *cfg.image_size) and sample["images"].dtype == torch.uint8
    assert sample["images"].float().std() > 20  # real content, not a blank
    assert "labels" not in sample  # this sample has no occupancy labels


def test_lidar_points_project_onto_the_images(nuscenes_sample):
    infos = load_infos(nuscenes_sample / "n015-2018-07-24-11-22-45+0800.pkl", nuscenes_sample)
    pts = load_lidar_points(next((nuscenes_sample / "samples" / "LIDAR_TOP").glob("*.bin")))
    assert pts.shape == (34688, 5)
    rig = infos[0].rig
    homo = np.c_[pts[:, :3], np.ones(len(pts))]
    inside = np.zeros(len(pts), dtype=bool)
    for m, cam in zip(rig.lidar2img().numpy(), rig.cameras, strict=True):
        p = homo @ m.T
        z = p[:, 2]
        u, v = p[:, 0] / np.maximum(z, 1e-6), p[:, 1] / np.maximum(z, 1e-6)
        inside |= (z > 0.1) & (u >= 0) & (u < cam.width) & (v >= 0) & (v < cam.height)
    assert inside.mean() > 0.5, inside.mean()


def test_occ3d_fixtures():
    path = SHARED_DATA / "occupancy_gt" / "occ3d_29796060110c4163b07f06eff4af0753" / "labels.npz"
    if not path.is_file():
        pytest.skip("shared Occ3D fixture missing")
    labels, pc_range = load_occ3d(path)
    raw = np.load(path)
    assert labels.shape == (200, 200, 16) and labels.dtype == np.uint8
    assert pc_range == (-40.0, -40.0, -1.0, 40.0, 40.0, 5.4)
    assert set(np.unique(labels)) <= set(range(17)) | {255}
    assert (labels[raw["mask_camera"] == 0] == 255).all()
    vis = raw["mask_camera"] == 1
    assert ((labels == 0) == (raw["semantics"] == 17))[vis].all()
    assert (labels[vis & (raw["semantics"] == 4)] == 4).all()


def test_surroundocc_label_file(tmp_path):
    pts = np.array([[0, 0, 0, 4], [199, 199, 15, 16], [5, 6, 7, 0]], dtype=np.int16)
    np.save(tmp_path / "l.npy", pts)
    dense = load_surroundocc_labels(tmp_path / "l.npy")
    assert dense[0, 0, 0] == 4 and dense[199, 199, 15] == 16 and dense[5, 6, 7] == 255
    assert (dense > 0).sum() == 3
    np.save(tmp_path / "bad.npy", np.array([[200, 0, 0, 4]]))
    with pytest.raises(DataError, match="outside"):
        load_surroundocc_labels(tmp_path / "bad.npy")
    (tmp_path / "junk.npy").write_bytes(b"not numpy")
    with pytest.raises(DataError):
        load_surroundocc_labels(tmp_path / "junk.npy")


