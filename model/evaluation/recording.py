"""``m2occ score --mcap DIR``: one MCAP recording per scene and setting, ``DIR/<setting>/<scene>.mcap``.

A recording is written from a shard's verified outputs once the shard has scored (``m2occ.viz.foxglove``'s frames,
in the scene's time order): each sample's images as they are on disk (the present ones; a dropped camera has no
image), the rig's calibration, the scored grid and view statuses from the sample's output, and the ground truth
where the dataset has labels. With ``--mcap`` a shard scores whole scenes (scene ``j`` of the info file, in order
of first appearance, belongs to shard ``j % n``), so one pod writes each recording.

Whole files only (``m2occ.viz.foxglove.Recording``): a recording appears under its name complete or not at all. A
rerun writes the recordings that are missing (a killed run leaves ``*.partial-<pid>`` files, deleted then); one
whose scene has a sample that failed is not written, and the shard's index says so (``recordings``) until a
rerun scores that sample.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from m2occ.model.data.nuscenes import OccupancyDataset, SampleInfo
from m2occ.model.errors import DataError, M2OccError
from m2occ.proto.codec import grid_from_json
from m2occ.viz.foxglove import TMP_MARK, CameraFrame, OccupancyFrame, Recording

FIELD = "--mcap"
SAMPLE_PERIOD_US = 500_000  # nuScenes' key frames are 2 Hz: a sample with no time is placed at index x 0.5 s


def check_folder(path: str | Path) -> Path:
    """The recordings' folder (created), or a ``DataError`` on --mcap: a file of that name, or not writable."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise DataError(FIELD, f"{p}: is a file, not a folder (recordings are one file per scene)")
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise DataError(FIELD, f"{p}: cannot create the folder ({exc.strerror})") from exc
    if not os.access(p, os.W_OK | os.X_OK):
        raise DataError(FIELD, f"{p}: cannot write there")
    return p


def scenes_of(infos: list[SampleInfo]) -> dict[str, list[int]]:
    """Scene -> its sample indices in time order (scenes in order of first appearance)."""
    scenes: dict[str, list[int]] = {}
    for i, info in enumerate(infos):
        scenes.setdefault(info.scene or info.token, []).append(i)
    return {s: sorted(idx, key=lambda i: (_time_us(infos[i], i), i)) for s, idx in scenes.items()}


def scene_shards(infos: list[SampleInfo], n_shards: int) -> list[int]:
    """Each sample's shard when shards score whole scenes."""
    owner = [0] * len(infos)
    for j, idx in enumerate(scenes_of(infos).values()):
        for i in idx:
            owner[i] = j % n_shards
    return owner


def _time_us(info: SampleInfo, index: int) -> int:
    return info.timestamp_us if info.timestamp_us > 0 else index * SAMPLE_PERIOD_US


@dataclass
class RecordingJob:
    """What the recordings of one shard need: the scored outputs and where each sample came from."""

    folder: Path  # DIR
    samples: Path  # OUT/samples
    dataset: OccupancyDataset
    model: str
    sha256: str


def _sample(job: RecordingJob, i: int) -> tuple[dict[str, bytes], np.ndarray | None]:
    """Sample ``i``'s image files' bytes by camera and its labels (None without): what every setting shares."""
    info = job.dataset.infos[i]
    images = {name: Path(info.image_paths[name]).read_bytes() for name in job.dataset.cfg.camera_names}
    gt = job.dataset.labels(i)
    return images, gt.numpy() if gt is not None else None


def _frame(job: RecordingJob, i: int, output: dict, sample: tuple[dict[str, bytes], np.ndarray | None]
           ) -> OccupancyFrame:
    info = job.dataset.infos[i]
    cfg = job.dataset.cfg
    labels = grid_from_json(output["grid"])
    status = {v["name"]: v["status"] for v in output["views"]}
    missing = set(output["missing"])
    images, gt = sample
    cams = []
    for name in cfg.camera_names:
        c = info.rig.camera(name)
        cams.append(CameraFrame(name, status[name], None if name in missing else images[name], c.width, c.height,
                                c.intrinsics, c.sensor2lidar))
    return OccupancyFrame(_time_us(info, i) * 1000, labels, cfg.pc_range, cfg.voxel_size, cams, ground_truth=gt,
                          frame_id=info.token, vehicle_id="score", model=job.model)


def write_recordings(job: RecordingJob, scenes: dict[str, list[int]], settings: list[str],
                     outputs: dict[str, str], read_output, progress: bool = True) -> dict:
    """Write the missing recordings of ``scenes`` under every setting (``outputs``: setting -> its folder name;
    ``read_output(i, setting)``: the sample's verified output or None). Returns the shard's account of them:
    written / present / skipped (with why) and the seconds spent writing."""
    written, present, skipped = 0, 0, {}
    t0 = time.perf_counter()
    todo = [(scene, s) for scene in scenes for s in settings]  # a scene's settings in a row share its samples
    loaded: dict[int, tuple[dict[str, bytes], np.ndarray | None]] = {}
    for scene, s in tqdm(todo, desc="recordings", unit="file", disable=not progress):
        if any(i not in loaded for i in scenes[scene]):
            loaded = {}
        folder = job.folder / outputs[s]
        target = folder / f"{_file_name(scene)}.mcap"
        for stale in folder.glob(f"{target.name}{TMP_MARK}*") if folder.is_dir() else []:
            stale.unlink(missing_ok=True)
        if target.is_file():
            present += 1
            continue
        found = [(i, read_output(i, s)) for i in scenes[scene]]
        failed = [job.dataset.infos[i].token for i, d in found if d is None]
        if failed:
            skipped[f"{outputs[s]}/{target.name}"] = f"{len(failed)} samples not scored: {failed[:3]}"
            continue
        folder.mkdir(parents=True, exist_ok=True)
        try:
            with Recording(target, FIELD, metadata={"scene": scene, "setting": s, "model": job.model,
                                                    "checkpoint_sha256": job.sha256}) as rec:
                for i, d in found:
                    if i not in loaded:
                        loaded[i] = _sample(job, i)
                    rec.write(_frame(job, i, d, loaded[i]))
        except (OSError, M2OccError) as exc:  # an image or label file gone since scoring: this recording only
            skipped[f"{outputs[s]}/{target.name}"] = f"{type(exc).__name__}: {exc}"
            continue
        written += 1
    return {"written": written, "present": present, "skipped": skipped,
            "seconds": round(time.perf_counter() - t0, 3)}


def _file_name(scene: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in scene)
