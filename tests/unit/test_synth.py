"""The synthetic benchmark v2: visibility mask, surface labels, variety, determinism, stats, versioning."""

import dataclasses
import pickle

import numpy as np
import pytest

from m2occ.model.data import synth
from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, load_surroundocc_labels
from m2occ.model.data.synth_render import camera_rays, label_grid, render
from m2occ.model.data.synth_scene import GROUND_Z, LAYOUTS, PC_RANGE, VOXEL, C, Road, _box
from m2occ.model.errors import DataError
from m2occ.model.network.config import get_config
from m2occ.model.network.rig import Rig

RIG = Rig.nuscenes()


def _flat_scene(prims: list) -> synth.Scene:
    """A scene with flat, level ground, one road along +y, no tilt, and only ``prims``."""
    base = synth.make_scene(0)
    return dataclasses.replace(
        base, roads=[Road("line", 4.0, 2.0)], lots=[], z0=GROUND_Z, slope=(0.0, 0.0), relief=np.zeros((0, 4)),
        kerb=0.15, rig_tilt=(0.0, 0.0), prims=prims,
    )


def _labels(scene: synth.Scene, w: int = 320, h: int = 180) -> np.ndarray:
    rays = camera_rays(RIG, w, h)
    _, pix, depth = render(scene, RIG, w, h, rays)
    return label_grid(rays, depth, pix)[0]


def _voxel(x: float, y: float, z: float) -> tuple[int, int, int]:
    return tuple(int((v - lo) // VOXEL) for v, lo in zip((x, y, z), PC_RANGE[:3], strict=True))


def test_behind_a_wall_is_not_observed_and_in_front_is_free():
    wall = _box([0.0, 12.25, GROUND_Z + 4.0], [15.0, 0.25, 4.0], 0.0, C["manmade"], np.array([0.6, 0.6, 0.6]))
    labels = _labels(_flat_scene([wall]))
    assert labels[_voxel(0.3, 6.0, -0.7)] == 0  # on the rays of CAM_FRONT, before the wall: free
    assert labels[_voxel(0.3, 11.9, -0.7)] == 0  # the last voxel before the face
    assert labels[_voxel(0.3, 12.2, -0.7)] == C["manmade"]  # the voxel holding the face: hit
    for y in (13.2, 18.0, 30.0):  # behind the wall: no camera ray gets there
        assert labels[_voxel(0.3, y, -0.7)] == 255
    assert labels[_voxel(0.3, 18.0, GROUND_Z - 0.1)] == 255  # the ground behind it too
    assert labels[_voxel(0.3, 6.0, GROUND_Z - 0.1)] == C["driveable_surface"]  # the ground in front of it is hit


def test_labels_are_surfaces_a_box_yields_a_shell():
    lo, hi = np.array([-3.0, 10.0, GROUND_Z]), np.array([3.0, 16.0, GROUND_Z + 4.0])
    box = _box((lo + hi) / 2, (hi - lo) / 2, 0.0, C["bus"], np.array([0.8, 0.7, 0.1]))
    labels = _labels(_flat_scene([box]))
    idx = np.argwhere(labels == C["bus"])
    assert len(idx) > 30
    centres = np.array(PC_RANGE[:3]) + (idx + 0.5) * VOXEL
    # Every labelled voxel touches the surface: its centre is within a voxel of a face.
    depth_inside = np.minimum(centres - lo, hi - centres).min(1)
    assert (depth_inside < VOXEL).all()
    # The inside of the box is never a label: it is not observed at all.
    core = labels[_voxel(-1.5, 11.5, -0.5)[0]:_voxel(1.5, 14.5, -0.5)[0] + 1,
                  _voxel(-1.5, 11.5, -0.5)[1]:_voxel(1.5, 14.5, -0.5)[1] + 1,
                  _voxel(0, 0, GROUND_Z + 1.0)[2]:_voxel(0, 0, GROUND_Z + 3.0)[2] + 1]
    assert (core == 255).all()
    # Only the faces the cameras see: the far face (y = 16) is not a label.
    assert not (np.abs(centres[:, 1] - 15.75) < 0.3).any()


def test_synth_is_deterministic_and_seeds_differ():
    a = synth.make_scene(42)
    img_a, lab_a, _ = synth.scene_labels(a, synth.scene_rig(a, RIG), 96, 54)
    img_b, lab_b, _ = synth.scene_labels(synth.make_scene(42), synth.scene_rig(synth.make_scene(42), RIG), 96, 54)
    assert all(np.array_equal(x, y) for x, y in zip(img_a, img_b, strict=True))
    assert np.array_equal(lab_a, lab_b)
    c = synth.make_scene(43)
    img_c, _, _ = synth.scene_labels(c, synth.scene_rig(c, RIG), 96, 54)
    assert not np.array_equal(img_a[0], img_c[0])


def test_layouts_ground_and_rig_vary():
    scenes = [synth.make_scene(s) for s in range(60)]
    assert {s.layout for s in scenes} == set(LAYOUTS)
    slopes = np.array([np.hypot(*s.slope) for s in scenes])
    assert slopes.max() > 0.03 and slopes.min() < 0.01
    assert np.ptp([s.z0 for s in scenes]) > 0.2 and np.ptp([s.kerb for s in scenes]) > 0.1
    assert max(s.relief_bound for s in scenes) > 0.5
    tilts = np.degrees(np.array([s.rig_tilt for s in scenes]))
    assert np.abs(tilts).max() <= 1.0 and tilts.std() > 0.3
    headings = [s.roads[1].angle - s.roads[0].angle for s in scenes if s.layout == "junction"]
    assert np.ptp(np.mod(headings, np.pi)) > 0.5  # crossings at varied angles
    # Traffic behind the ego as well as ahead of it, and objects on both sides.
    cars = np.array([p.center[:2] for s in scenes for p in s.prims if p.label == C["car"]])
    assert (cars[:, 1] < -5).sum() > 0.3 * len(cars) and (cars[:, 1] > 5).sum() > 0.3 * len(cars)
    # Each side of the road is furnished independently: one-sided streets exist.
    one_sided = 0
    for s in scenes:
        xs = [p.center[0] for p in s.prims if p.label == C["manmade"] and p.half.max() > 3]
        if xs and (min(xs) > 0 or max(xs) < 0):
            one_sided += 1
    assert one_sided >= 3


def test_rig_tilt_is_applied_to_the_calibration():
    scene = synth.make_scene(5)
    rig = synth.scene_rig(scene, RIG)
    for base, cam in zip(RIG.cameras, rig.cameras, strict=True):
        rel = cam.sensor2lidar[:3, :3] @ base.sensor2lidar[:3, :3].T
        angle = np.degrees(np.arccos(np.clip((np.trace(rel) - 1) / 2, -1, 1)))
        assert 0 < angle <= np.sqrt(2) + 1e-6
        assert np.allclose(cam.intrinsics, base.intrinsics)


def test_dataset_reads_back_with_mask_stats_and_tilted_calibration(tmp_path):
    path = synth.generate(tmp_path, 3, "val", width=96, height=54, workers=1, progress=False)
    infos = load_infos(path, tmp_path)
    assert len(infos) == 3
    dense = load_surroundocc_labels(infos[1].occ_path)
    scene = synth.make_scene(synth.sample_seed("val", 1))
    _, again, _ = synth.scene_labels(scene, synth.scene_rig(scene, RIG), 96, 54)
    assert np.array_equal(dense, again)
    assert (dense == 255).mean() > 0.3 and (dense == 0).sum() > 1000 and ((dense > 0) & (dense < 255)).sum() > 100
    cam = infos[1].rig.camera("CAM_FRONT")
    assert np.allclose(cam.sensor2lidar, synth.scene_rig(scene, RIG).camera("CAM_FRONT").sensor2lidar)
    assert np.allclose(cam.intrinsics[0, 0], 1266.417 * 96 / 1600, rtol=1e-4)
    ds = OccupancyDataset(infos, get_config("tiny"))
    s = ds[1]
    assert s["images"].shape == (6, 3, 64, 128) and s["labels"].shape == (40, 40, 4)
    assert (s["labels"] == 255).any()
    # The statistics report beside the data, and the same via --stats.
    md = (tmp_path / "stats_val.md").read_text(encoding="utf-8")
    assert "CAM_BACK" in md and "driveable_surface" in md and "alone" in md
    st = synth.write_stats(tmp_path, "val")
    assert st["samples"] == 3 and 0 < st["observed_share"] < 100
    assert sum(st["class_share_of_occupied"].values()) == pytest.approx(100.0)
    assert all(0 <= v <= 100 for v in st["only_camera_share"].values())


def test_v1_cache_is_refused_with_a_clear_message(tmp_path):
    meta = {"generator": "m2occ-synth", "version": 1, "split": "train", "n": 800}
    (tmp_path / "infos_train.pkl").write_bytes(pickle.dumps({"infos": [], "metadata": meta}))
    with pytest.raises(DataError, match=r"v1 here.*reads v2.*m2occ synth --split train --n 800"):
        load_infos(tmp_path / "infos_train.pkl", tmp_path)
    with pytest.raises(DataError, match="v1"):
        synth.generate(tmp_path, 2, "train", width=64, height=36, workers=1, progress=False)


def test_v2_label_file_checks_its_mask(tmp_path):
    np.savez(tmp_path / "l.npz", occ=np.array([[1, 2, 3, 4]], np.int16), mask_camera=np.zeros(10, np.uint8))
    with pytest.raises(DataError, match="mask_camera"):
        load_surroundocc_labels(tmp_path / "l.npz")
