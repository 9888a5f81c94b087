"""The synthetic benchmark ("synth", format v2): writes procedural scenes as a SurroundOcc-layout dataset.

Scenes come from ``m2occ.model.data.synth_scene`` (layouts, ground, objects), images and labels from
``m2occ.model.data.synth_render`` (ray casting; surface labels with a camera visibility mask). This module
puts them on disk, records the format version and reports statistics.

Output layout (``m2occ.model.data.nuscenes`` reads it like real data):
``DIR/samples/<CAM>/<token>.jpg``; ``DIR/occ/<token>.npz`` with ``occ`` ((N, 4) int16 x, y, z,
label of the occupied voxels: SurroundOcc's label-file layout) and ``mask_camera`` (the observed
voxels, ``np.packbits`` of the C-order 200x200x16 grid: Occ3D's camera mask); ``DIR/infos_<split>.pkl``
(BEVFormer-style ``{"infos": [...], "metadata": ...}``, cams with ``data_path``, ``cam_intrinsic``,
``sensor2lidar_rotation``, ``sensor2lidar_translation``, plus ``occ_path`` and per-sample ``stats``);
and ``DIR/stats_<split>.md`` / ``.json`` (``write_stats``).

Calibration: every scene's rig is the real nuScenes rig tilted as a whole by the scene's pitch/roll
(within +-1 degree) about the LiDAR origin; the tilted calibration is what the images are rendered
with and what the info file records, so the network must read its geometry from the calibration.

Versioning: ``metadata["version"] == SYNTH_VERSION``. v1 (solid labels, no visibility mask) is
refused by the loader and by ``generate`` with a message saying how to regenerate.
"""

from __future__ import annotations

import hashlib
import json
import math
import pickle
from pathlib import Path

import numpy as np
from PIL import Image

from m2occ.model.data.atomic import atomic_write, atomic_write_text
from m2occ.model.data.synth_render import camera_rays, label_grid, render, scaled_intrinsics
from m2occ.model.data.synth_scene import GRID, OBJECT_CLASSES, PC_RANGE, VOXEL, Scene, make_scene
from m2occ.model.errors import DataError
from m2occ.model.network.config import CLASS_NAMES
from m2occ.model.network.rig import Camera, Rig

__all__ = ["GRID", "PC_RANGE", "SYNTH_VERSION", "VOXEL", "generate", "make_scene", "render", "sample_seed",
           "scene_labels", "scene_rig", "token_for", "write_stats"]

SYNTH_VERSION = 2
GENERATOR = "m2occ-synth"
SPLIT_SEED = {"train": 1_000_003, "val": 2_000_003, "test": 3_000_017}


def check_version(meta: dict, where: str) -> None:
    """Refuse a synthetic dataset written by another format version (DataError naming ``where``)."""
    if meta.get("generator") != GENERATOR:
        return
    version = meta.get("version", 1)
    if version != SYNTH_VERSION:
        raise DataError(
            where,
            f"synthetic benchmark v{version} here, this version reads v{SYNTH_VERSION} only (v2 labels are surfaces "
            f"with a camera visibility mask); regenerate it into a new folder: m2occ synth --split "
            f"{meta.get('split', 'train')} --n {meta.get('n', 'N')} --out NEW_DIR",
        )


def _tilt(pitch: float, roll: float) -> np.ndarray:
    """Rotation [3, 3]: pitch about the LiDAR x axis (right), then roll about y (forward)."""
    cp, sp, cr, sr = math.cos(pitch), math.sin(pitch), math.cos(roll), math.sin(roll)
    rx = np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    ry = np.array([[cr, 0, sr], [0, 1, 0], [-sr, 0, cr]])
    return ry @ rx


def scene_rig(scene: Scene, base: Rig) -> Rig:
    """``base`` with every camera's pose rotated by the scene's rig pitch/roll about the LiDAR origin."""
    r = np.eye(4)
    r[:3, :3] = _tilt(*scene.rig_tilt)
    return Rig([Camera(c.name, c.intrinsics, r @ c.sensor2lidar, c.width, c.height) for c in base.cameras])


def scene_labels(scene: Scene, rig: Rig, width: int, height: int) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
    """Render ``scene`` through ``rig``: (images [H, W, 3] per camera, labels [200, 200, 16], camera bits)."""
    rays = camera_rays(rig, width, height)
    images, pix_labels, depths = render(scene, rig, width, height, rays)
    labels, bits = label_grid(rays, depths, pix_labels)
    return images, labels, bits


def sample_stats(labels: np.ndarray, bits: np.ndarray, n_cams: int) -> dict:
    """Counts of one sample: observed / occupied voxels per class, and per camera its exclusive occupied voxels."""
    occ = (labels > 0) & (labels != 255)
    per_class = np.bincount(labels[occ].ravel(), minlength=len(CLASS_NAMES))
    occ_bits = bits[occ]
    return {
        "voxels": int(labels.size),
        "observed": int((labels != 255).sum()),
        "occupied": int(occ.sum()),
        "per_class": [int(x) for x in per_class],
        "only_camera": [int((occ_bits == (1 << c)).sum()) for c in range(n_cams)],
        "hit_by_camera": [int(((occ_bits >> c) & 1).sum()) for c in range(n_cams)],
    }


def sample_seed(split: str, index: int, base_seed: int = 0) -> int:
    return SPLIT_SEED[split] * 1000 + index + base_seed * 7919


def token_for(seed: int) -> str:
    return hashlib.sha1(f"synth-{seed}".encode()).hexdigest()[:32]


def write_labels(path: Path, labels: np.ndarray) -> None:
    """The v2 label file: SurroundOcc (N, 4) points of the occupied voxels + the packed camera mask."""
    occ = (labels > 0) & (labels != 255)
    idx = np.argwhere(occ)
    points = np.concatenate([idx, labels[occ][:, None]], 1).astype(np.int16)
    mask = np.packbits((labels != 255).ravel())

    def save(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            np.savez_compressed(f, occ=points, mask_camera=mask)

    atomic_write(path, save)


def generate_sample(seed: int, out: Path, base: Rig, width: int, height: int) -> dict:
    """Render and label one scene into ``out``; returns its info dict (SurroundOcc layout)."""
    scene = make_scene(seed)
    rig = scene_rig(scene, base)
    images, labels, bits = scene_labels(scene, rig, width, height)
    token = token_for(seed)
    ks = scaled_intrinsics(rig, width, height)
    cams = {}
    for cam, img, k in zip(rig.cameras, images, ks, strict=True):
        rel = f"samples/{cam.name}/{token}.jpg"
        (out / "samples" / cam.name).mkdir(parents=True, exist_ok=True)
        atomic_write(out / rel, lambda tmp, img=img: Image.fromarray(img).save(tmp, format="JPEG", quality=92))
        cams[cam.name] = {
            "data_path": rel,
            "type": cam.name,
            "cam_intrinsic": k,
            "sensor2lidar_rotation": cam.sensor2lidar[:3, :3].copy(),
            "sensor2lidar_translation": cam.sensor2lidar[:3, 3].copy(),
            "width": width,
            "height": height,
        }
    occ_rel = f"occ/{token}.npz"
    (out / "occ").mkdir(parents=True, exist_ok=True)
    write_labels(out / occ_rel, labels)
    return {"token": token, "seed": seed, "cams": cams, "occ_path": occ_rel, "scene_token": f"synth-{seed}",
            "layout": scene.layout, "stats": sample_stats(labels, bits, len(rig.cameras))}


def _worker(args: tuple) -> dict:
    seed, out, width, height = args
    return generate_sample(seed, Path(out), Rig.nuscenes(), width, height)


def generate(
    out: str | Path, n: int, split: str, width: int = 320, height: int = 180, workers: int = 2, base_seed: int = 0,
    progress: bool = True,
) -> Path:
    """Generate ``n`` scenes of ``split`` into ``out``; returns the info pkl path.

    Deterministic: scene i of a split always has the same seed, so its files are the same bytes.
    An existing info file of another format version is refused (DataError), never mixed in.
    Also writes ``stats_<split>.md`` / ``.json`` beside the data.
    """
    from multiprocessing import get_context

    from tqdm import tqdm

    out = Path(out)
    info_path = out / f"infos_{split}.pkl"
    if info_path.is_file():
        with open(info_path, "rb") as f:
            old = pickle.load(f)  # noqa: S301 - our own info file
        check_version(old.get("metadata", {}) if isinstance(old, dict) else {}, str(info_path))
    out.mkdir(parents=True, exist_ok=True)
    seeds = [sample_seed(split, i, base_seed) for i in range(n)]
    jobs = [(s, str(out), width, height) for s in seeds]
    infos: list[dict] = []
    bar = tqdm(total=n, desc=f"synth {split}", unit="scene", disable=not progress)
    if workers <= 1:
        for j in jobs:
            infos.append(_worker(j))
            bar.update()
    else:
        with get_context("fork").Pool(workers) as pool:
            for info in pool.imap(_worker, jobs, chunksize=2):
                infos.append(info)
                bar.update()
    bar.close()
    meta = {"generator": GENERATOR, "version": SYNTH_VERSION, "split": split, "n": n, "width": width,
            "height": height, "base_seed": base_seed, "pc_range": PC_RANGE, "grid": GRID}
    atomic_write(info_path, lambda tmp: tmp.write_bytes(pickle.dumps({"infos": infos, "metadata": meta}, protocol=4)))
    write_stats(out, split)
    return info_path


# ---- statistics ------------------------------------------------------------------------------------
def dataset_stats(out: str | Path, split: str) -> dict:
    """Aggregate of the per-sample stats of ``DIR/infos_<split>.pkl`` (shares in percent)."""
    info_path = Path(out) / f"infos_{split}.pkl"
    try:
        with open(info_path, "rb") as f:
            data = pickle.load(f)  # noqa: S301 - our own info file
    except OSError as exc:
        raise DataError(str(info_path), f"cannot read info file ({exc})") from exc
    check_version(data.get("metadata", {}), str(info_path))
    infos = data["infos"]
    if not infos:
        raise DataError(str(info_path), "no samples")
    cams = list(infos[0]["cams"])
    tot = {k: 0 for k in ("voxels", "observed", "occupied")}
    per_class = np.zeros(len(CLASS_NAMES), np.int64)
    only = np.zeros(len(cams), np.int64)
    hit = np.zeros(len(cams), np.int64)
    layouts: dict[str, int] = {}
    for e in infos:
        s = e["stats"]
        for k in tot:
            tot[k] += s[k]
        per_class += np.array(s["per_class"])
        only += np.array(s["only_camera"])
        hit += np.array(s["hit_by_camera"])
        layouts[e.get("layout", "?")] = layouts.get(e.get("layout", "?"), 0) + 1
    occ = max(tot["occupied"], 1)
    return {
        "split": split,
        "samples": len(infos),
        "observed_share": 100.0 * tot["observed"] / tot["voxels"],
        "occupied_share_of_observed": 100.0 * tot["occupied"] / max(tot["observed"], 1),
        "occupied_per_sample": tot["occupied"] / len(infos),
        "class_share_of_occupied": {CLASS_NAMES[k]: 100.0 * float(per_class[k]) / occ for k in range(1, len(CLASS_NAMES))},
        "objects_share_of_occupied": 100.0 * float(per_class[list(OBJECT_CLASSES)].sum()) / occ,
        "only_camera_share": {c: 100.0 * float(only[i]) / occ for i, c in enumerate(cams)},
        "hit_by_camera_share": {c: 100.0 * float(hit[i]) / occ for i, c in enumerate(cams)},
        "layouts": layouts,
    }


def stats_markdown(st: dict) -> str:
    lines = [
        f"# Synthetic benchmark v{SYNTH_VERSION} — `{st['split']}` ({st['samples']} scenes)", "",
        f"* observed voxels (free or occupied, seen by a camera ray): {st['observed_share']:.1f} % of the grid; "
        f"the rest is 255 (not scored)",
        f"* occupied voxels: {st['occupied_share_of_observed']:.1f} % of the observed ones, "
        f"{st['occupied_per_sample']:.0f} per scene",
        f"* objects (classes 1-10): {st['objects_share_of_occupied']:.1f} % of the occupied visible voxels",
        f"* layouts: {', '.join(f'{k} {v}' for k, v in sorted(st['layouts'].items()))}", "",
        "| class | share of occupied visible voxels (%) |", "|---|---|",
    ]
    lines += [f"| {k} | {v:.2f} |" for k, v in st["class_share_of_occupied"].items()]
    lines += ["", "| camera | seen by it (%) | seen by it alone (%) |", "|---|---|---|"]
    lines += [f"| {c} | {st['hit_by_camera_share'][c]:.1f} | {st['only_camera_share'][c]:.1f} |"
              for c in st["only_camera_share"]]
    lines += ["", "Shares of the occupied voxels that some camera sees; *alone* = no other camera's ray hits that voxel."]
    return "\n".join(lines) + "\n"


def write_stats(out: str | Path, split: str) -> dict:
    """Write ``DIR/stats_<split>.json`` and ``.md``; returns the stats."""
    st = dataset_stats(out, split)
    out = Path(out)
    atomic_write_text(out / f"stats_{split}.json", json.dumps(st, indent=1) + "\n")
    atomic_write_text(out / f"stats_{split}.md", stats_markdown(st))
    return st
