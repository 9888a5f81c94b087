"""nuScenes / SurroundOcc / Occ3D readers, and the torch Dataset used by training, eval and scoring.

Info files (pickles written by the nuScenes tool chains; only open ones you trust, as with any
pickle):
* BEVFormer / SurroundOcc layout: ``{"infos": [{"token", "cams": {CAM: {"data_path", "cam_intrinsic",
  "sensor2lidar_rotation", "sensor2lidar_translation"}}, "occ_path"}], "metadata"}``; our synthetic
  benchmark writes this layout too.
* mmdet3d v1.1 layout: ``{"metainfo", "data_list": [{"token", "images": {CAM: {"img_path", "cam2img",
  "lidar2cam"}}, "lidar_points": {"lidar_path"}}]}``.

Image paths are resolved under the dataset root whatever their original prefix (``./data/nuscenes/``,
Windows separators): the part from ``samples/`` on is kept, else ``samples/<CAM>/<file name>``.

Labels:
* SurroundOcc: ``(N, 4)`` voxel x, y, z, label (``.npy``), on 200x200x16 over [-50,-50,-5, 50,50,3];
  label 0 means noise and becomes 255 (ignored); voxels not listed are 0 (empty).
* Occ3D ``labels.npz``: ``semantics`` (200,200,16) with Occ3D's classes 0 "others", 1..16 = ours,
  17 "free"; and ``mask_camera``. Mapped: 17 -> 0 (empty), 1..16 unchanged, 0 "others" -> 255 (no
  SurroundOcc class), voxels outside the camera mask -> 255. Occ3D's grid is 0.4 m over
  [-40,-40,-1, 40,40,5.4], not SurroundOcc's 0.5 m over [-50,-50,-5, 50,50,3]: the array shapes
  agree but the voxels do not, so ``load_occ3d`` returns its own ``pc_range`` and nothing resamples
  it silently.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from PIL import Image

from m2occ.model.data.synth import check_version as check_synth_version
from m2occ.model.errors import DataError
from m2occ.model.network.config import IGNORE_LABEL, ModelConfig
from m2occ.model.network.rig import Rig, input_lidar2img
from m2occ.model.network.voxels import downsample_labels

SURROUNDOCC_GRID = (200, 200, 16)
SURROUNDOCC_RANGE = (-50.0, -50.0, -5.0, 50.0, 50.0, 3.0)
OCC3D_RANGE = (-40.0, -40.0, -1.0, 40.0, 40.0, 5.4)
IMAGE_MEAN = (0.485, 0.456, 0.406)
IMAGE_STD = (0.229, 0.224, 0.225)


@dataclass
class SampleInfo:
    token: str
    image_paths: dict[str, Path]
    rig: Rig  # native image sizes, filled in lazily from the files when the info has none
    occ_path: Path | None
    # the scene the sample belongs to and its time (microseconds), where the info file has them: recordings
    # (m2occ score --mcap) are per scene in time order; a sample without a scene is a scene of its own
    scene: str = ""
    timestamp_us: int = 0


def resolve_path(root: Path, raw: str, cam: str) -> Path:
    """Find an info file's image path under ``root`` whatever prefix it was written with."""
    p = raw.replace("\\", "/")
    cand = Path(p)
    if cand.is_absolute() and cand.is_file():
        return cand
    if (root / p).is_file():
        return root / p
    if "samples/" in p:
        tail = p[p.index("samples/"):]
        if (root / tail).is_file():
            return root / tail
    for base in (root / "samples" / cam, root):
        if (base / Path(p).name).is_file():
            return base / Path(p).name
    return root / p  # reported missing when read


NUSCENES_IMAGE_SIZE = (1600, 900)


def _image_size(path: Path) -> tuple[int, int]:
    """(width, height) from the file header; nuScenes' 1600x900 when the file is not there (yet).

    Listing a dataset must not fail on one absent image: that sample fails when it is read.
    """
    try:
        with Image.open(path) as im:
            return im.size
    except (OSError, ValueError):
        return NUSCENES_IMAGE_SIZE


def _mat(x: object, shape: tuple[int, ...], field: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.shape != shape:
        raise DataError(field, f"expected shape {shape}, got {a.shape}")
    return a


def load_infos(info_path: str | Path, root: str | Path | None = None) -> list[SampleInfo]:
    """Samples of a BEVFormer/SurroundOcc or mmdet3d v1.1 info pkl; images resolved under ``root``."""
    info_path = Path(info_path)
    root = Path(root) if root is not None else info_path.parent
    try:
        with open(info_path, "rb") as f:
            data = pickle.load(f)  # noqa: S301 - dataset info files are pickles by the nuScenes convention
    except (OSError, pickle.UnpicklingError, EOFError) as exc:
        raise DataError(str(info_path), f"cannot read info file ({exc})") from exc
    out: list[SampleInfo] = []
    if isinstance(data, dict) and isinstance(data.get("metadata"), dict):
        check_synth_version(data["metadata"], str(info_path))
    if isinstance(data, dict) and "infos" in data:
        for i, e in enumerate(data["infos"]):
            names, ks, ts, sizes, paths = [], [], [], [], {}
            for cam, c in e["cams"].items():
                t = np.eye(4)
                t[:3, :3] = _mat(c["sensor2lidar_rotation"], (3, 3), f"infos[{i}].cams.{cam}.sensor2lidar_rotation")
                t[:3, 3] = _mat(c["sensor2lidar_translation"], (3,), f"infos[{i}].cams.{cam}.sensor2lidar_translation")
                path = resolve_path(root, c["data_path"], cam)
                names.append(cam)
                ks.append(_mat(c["cam_intrinsic"], (3, 3), f"infos[{i}].cams.{cam}.cam_intrinsic"))
                ts.append(t)
                sizes.append((c["width"], c["height"]) if "width" in c else _image_size(path))
                paths[cam] = path
            occ = e.get("occ_path")
            out.append(SampleInfo(str(e.get("token", i)), paths, Rig.from_calibration(names, ks, ts, sizes),
                                  resolve_occ(root, occ) if occ else None, *_scene_time(e)))
    elif isinstance(data, dict) and "data_list" in data:
        for i, e in enumerate(data["data_list"]):
            names, ks, ts, sizes, paths = [], [], [], [], {}
            for cam, c in e["images"].items():
                k = _mat(c["cam2img"], (3, 3), f"data_list[{i}].images.{cam}.cam2img")
                l2c = _mat(c["lidar2cam"], (4, 4), f"data_list[{i}].images.{cam}.lidar2cam")
                path = resolve_path(root, c["img_path"], cam)
                names.append(cam)
                ks.append(k)
                ts.append(np.linalg.inv(l2c))
                sizes.append(_image_size(path))
                paths[cam] = path
            occ = e.get("occ_path")
            out.append(SampleInfo(str(e.get("token", i)), paths, Rig.from_calibration(names, ks, ts, sizes),
                                  resolve_occ(root, occ) if occ else None, *_scene_time(e)))
    else:
        raise DataError(str(info_path), "neither a BEVFormer/SurroundOcc ('infos') nor an mmdet3d ('data_list') info file")
    return out


def _scene_time(entry: dict) -> tuple[str, int]:
    """(scene, timestamp in microseconds) of an info entry; mmdet3d v1.1 writes seconds, BEVFormer microseconds."""
    scene = str(entry.get("scene_token") or entry.get("scene") or "")
    t = entry.get("timestamp") or 0
    return scene, int(round(t * 1e6)) if isinstance(t, float) and t < 1e11 else int(t)


def resolve_occ(root: Path, raw: str) -> Path:
    p = raw.replace("\\", "/")
    for cand in (Path(p), root / p, root / "occ" / Path(p).name):
        if cand.is_file():
            return cand
    return root / p


def load_surroundocc_labels(path: str | Path, grid: tuple[int, int, int] = SURROUNDOCC_GRID) -> np.ndarray:
    """Dense uint8 [X, Y, Z] from a SurroundOcc label file: 0 empty, 255 noise/ignored/not observed.

    ``.npy``: SurroundOcc's (N, 4) points (unlisted voxels are empty). ``.npz`` (the synthetic
    benchmark v2): the same points under ``occ`` plus ``mask_camera``, the packed bits of the observed
    voxels (C order); voxels outside the mask become 255, as Occ3D's camera mask does.
    """
    path = Path(path)
    mask = None
    try:
        if path.suffix == ".npz":
            with np.load(path, allow_pickle=False) as z:
                pts = z["occ"]
                packed = z["mask_camera"]
            n = grid[0] * grid[1] * grid[2]
            if packed.dtype != np.uint8 or packed.size != (n + 7) // 8:
                raise DataError(str(path), f"mask_camera must be {(n + 7) // 8} packed bytes for the {grid} grid")
            mask = np.unpackbits(packed)[:n].reshape(grid).astype(bool)
        else:
            pts = np.load(path, allow_pickle=False)
    except (OSError, ValueError, KeyError) as exc:
        raise DataError(str(path), f"cannot read label file ({exc})") from exc
    if pts.ndim != 2 or pts.shape[1] != 4:
        raise DataError(str(path), f"label file must be (N, 4) x,y,z,label, got {pts.shape}")
    pts = pts.astype(np.int64)
    idx = pts[:, :3]
    ok = ((idx >= 0) & (idx < np.array(grid))).all(1)
    if not ok.all():
        raise DataError(str(path), f"{int((~ok).sum())} voxel indices fall outside the {grid} grid")
    lab = pts[:, 3]
    if ((lab < 0) | (lab > 16)).any():
        raise DataError(str(path), "labels must be 0..16")
    dense = np.zeros(grid, dtype=np.uint8)
    if mask is not None:
        dense[~mask] = IGNORE_LABEL
    dense[idx[:, 0], idx[:, 1], idx[:, 2]] = np.where(lab == 0, IGNORE_LABEL, lab).astype(np.uint8)
    return dense


def read_grid(path: str | Path, field: str = "grid") -> np.ndarray:
    """uint8 [X, Y, Z] from any grid file: dense .npy, SurroundOcc (N, 4) points, .npz with 'labels', Occ3D's
    'semantics' or a synthetic v2 label file; ``DataError`` on ``field`` for anything else."""
    path = str(path)
    try:
        if path.endswith(".npz"):
            with np.load(path, allow_pickle=False) as z:
                if "semantics" in z:
                    return load_occ3d(path)[0]
                if "occ" in z and "mask_camera" in z:
                    return load_surroundocc_labels(path)
                return z["labels"] if "labels" in z else z[list(z.keys())[0]]
        arr = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise DataError(field, f"{path}: not a readable grid ({exc})") from exc
    if arr.ndim == 2 and arr.shape[1] == 4:
        return load_surroundocc_labels(path)
    if arr.ndim != 3:
        raise DataError(field, f"{path}: expected a dense [X, Y, Z] grid or (N, 4) points, got shape {arr.shape}")
    return arr


def load_occ3d(path: str | Path) -> tuple[np.ndarray, tuple[float, ...]]:
    """Occ3D labels.npz -> (labels uint8 [200, 200, 16] in our classes with 255 = ignore, Occ3D's pc_range)."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            sem = z["semantics"]
            mask = z["mask_camera"] if "mask_camera" in z else np.ones_like(sem)
    except (OSError, KeyError, ValueError) as exc:
        raise DataError(str(path), f"not an Occ3D labels.npz ({exc})") from exc
    out = sem.astype(np.uint8).copy()
    out[sem == 17] = 0
    out[sem == 0] = IGNORE_LABEL
    out[mask == 0] = IGNORE_LABEL
    return out, OCC3D_RANGE


def load_lidar_points(path: str | Path, dims: int = 5) -> np.ndarray:
    """nuScenes .pcd.bin: float32 [N, dims] (x, y, z, intensity, ring) in the LiDAR frame."""
    raw = np.fromfile(path, dtype=np.float32)
    if raw.size % dims:
        raise DataError(str(path), f"size is not a multiple of {dims} floats")
    return raw.reshape(-1, dims)


# ---- tensors for the network -----------------------------------------------------------------------
# The uint8 fill of an ``input_fit="pad"`` config's padding: the ImageNet mean, so that it normalises to within 0.006
# of 0 even where nothing masks it. SurroundOcc pads with exactly 0 after its normalisation, which a uint8 image cannot
# hold (123.675); every runtime therefore takes each image's ``extent`` and sets the padding to exactly 0 after its
# normalisation (``normalize_images``), as SurroundOcc does.
PAD_PIXEL = (124, 116, 104)


def image_to_tensor(img: Image.Image, size: tuple[int, int], canvas: tuple[int, int] | None = None) -> torch.Tensor:
    """PIL RGB image -> uint8 [3, H, W] resized to ``size`` (H, W); with ``canvas`` (H, W), placed at the top left
    of a canvas of that size filled with ``PAD_PIXEL``."""
    h, w = size
    if img.size != (w, h):
        img = img.resize((w, h), Image.BILINEAR)
    arr = np.asarray(img.convert("RGB"), dtype=np.uint8)
    t = torch.from_numpy(arr.copy()).permute(2, 0, 1)
    if canvas is None or tuple(canvas) == (h, w):
        return t
    out = torch.tensor(PAD_PIXEL, dtype=torch.uint8).view(3, 1, 1).repeat(1, *canvas)
    out[:, :h, :w] = t
    return out


def network_image(img: Image.Image, native: tuple[int, int], cfg: ModelConfig) -> torch.Tensor:
    """uint8 [3, H, W] at the network input of ``cfg`` for an image whose calibration is for ``native`` (W, H):
    resized to ``cfg.fit_size`` of it, padded to the input size where the config pads."""
    w, h = cfg.fit_size(*native)
    return image_to_tensor(img, (h, w), cfg.image_size)


def input_extent(cfg: ModelConfig, natives: list[tuple[int, int] | None]) -> torch.Tensor | None:
    """int64 [N, 2]: per camera, the (h, w) its image fills from the top left of the network input (the rest is
    padding; ``None`` in ``natives``, a missing view: the whole input), for images of ``natives`` (W, H) placed by
    ``network_image``. None for a config that does not pad (its images fill the input)."""
    if cfg.input_fit != "pad":
        return None
    fits = [cfg.fit_size(*n) if n is not None else (cfg.image_width, cfg.image_height) for n in natives]
    return torch.tensor([[h, w] for w, h in fits], dtype=torch.int64).view(len(natives), 2)


def full_extent(cfg: ModelConfig, n: int) -> torch.Tensor:
    """int64 [n, 2]: ``n`` images that fill the whole network input of ``cfg``."""
    return torch.tensor([list(cfg.image_size)] * n, dtype=torch.int64).view(n, 2)


def pad_mask(extent: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """extent int64 [..., 2] (each image's h, w from the top left) -> float32 [..., 1, H, W] for ``size`` (H, W):
    1 inside the image, 0 in its padding."""
    rows = torch.arange(size[0], device=extent.device) < extent[..., 0:1]  # [..., H]
    cols = torch.arange(size[1], device=extent.device) < extent[..., 1:2]  # [..., W]
    return (rows.unsqueeze(-1) & cols.unsqueeze(-2)).unsqueeze(-3).to(torch.float32)


def normalize_images(images: torch.Tensor, extent: torch.Tensor | None = None) -> torch.Tensor:
    """uint8 [..., 3, H, W] -> float normalised with ImageNet statistics; with ``extent`` int64 [..., 2] (the
    images' leading dims, ``input_extent``), exactly 0 outside each image's extent (SurroundOcc's padding)."""
    mean = torch.tensor(IMAGE_MEAN, device=images.device).view(3, 1, 1)
    std = torch.tensor(IMAGE_STD, device=images.device).view(3, 1, 1)
    x = (images.float() / 255.0 - mean) / std
    if extent is None:
        return x
    assert extent.shape == (*images.shape[:-3], 2), f"extent {tuple(extent.shape)} for images {tuple(images.shape)}"
    return x * pad_mask(extent.to(images.device), images.shape[-2:])


def normalize_sample(sample: dict, device: torch.device | str | None = None) -> torch.Tensor:
    """An ``OccupancyDataset`` sample's (or a batch's) images normalised on ``device``, their padding 0 where the
    config pads (its ``extent``)."""
    images, extent = sample["images"], sample.get("extent")
    if device is not None:
        images = images.to(device, non_blocking=True)
        extent = extent.to(device) if extent is not None else None
    return normalize_images(images, extent)


def normalize_and_pad(images: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """uint8 RGB [..., 3, h, w] -> normalised and padded at the bottom/right to ``size`` (H, W) with exactly 0, in
    SurroundOcc's order (normalise, then pad): what ``normalize_images`` gives ``network_image``'s padded images
    with their ``input_extent``."""
    x = normalize_images(images)
    h, w = size
    assert x.shape[-2] <= h and x.shape[-1] <= w, f"images of {tuple(x.shape[-2:])} do not fit {size}"
    return torch.nn.functional.pad(x, (0, w - x.shape[-1], 0, h - x.shape[-2]))


def rig_lidar2img(rig: Rig, cfg: ModelConfig) -> torch.Tensor:
    """[N, 4, 4] for the rig's images resized to the network input, in ``cfg.camera_names`` order."""
    return input_lidar2img(rig.subset(list(cfg.camera_names)), cfg)


class OccupancyDataset(torch.utils.data.Dataset):
    """Samples as network tensors: images uint8 [N, 3, H, W], lidar2img [N, 4, 4], labels uint8 [X, Y, Z].

    Labels are read at SurroundOcc's 200x200x16 and downsampled to ``cfg.grid_size`` by
    ``downsample_labels`` (occupied if any child is). ``cache`` keeps decoded samples in memory.
    """

    def __init__(self, infos: list[SampleInfo], cfg: ModelConfig, cache: bool = False) -> None:
        self.infos = infos
        self.cfg = cfg
        self.cache: dict[int, dict] | None = {} if cache else None
        factor = tuple(g // c for g, c in zip(SURROUNDOCC_GRID, cfg.grid_size, strict=True))
        if tuple(c * f for c, f in zip(cfg.grid_size, factor, strict=True)) != SURROUNDOCC_GRID:
            raise DataError("grid_size", f"{cfg.grid_size} does not divide SurroundOcc's grid {SURROUNDOCC_GRID}")
        self.factor = factor

    def __len__(self) -> int:
        return len(self.infos)

    def load(self, i: int) -> dict:
        info = self.infos[i]
        cams = list(self.cfg.camera_names)
        imgs = []
        for cam in cams:
            path = info.image_paths.get(cam)
            if path is None:
                raise DataError(f"{info.token}.{cam}", "camera missing from the info file")
            try:
                with Image.open(path) as im:
                    imgs.append(network_image(im, (info.rig.camera(cam).width, info.rig.camera(cam).height), self.cfg))
            except (OSError, ValueError) as exc:
                raise DataError(str(path), f"cannot read image ({exc})") from exc
        sample = {
            "token": info.token,
            "images": torch.stack(imgs),
            "lidar2img": rig_lidar2img(info.rig, self.cfg),
        }
        extent = input_extent(self.cfg, [(info.rig.camera(c).width, info.rig.camera(c).height) for c in cams])
        if extent is not None:  # a config that pads: [N, 2], where each image ends (``normalize_sample``)
            sample["extent"] = extent
        labels = self.labels(i)
        if labels is not None:
            sample["labels"] = labels
        return sample

    def labels(self, i: int) -> torch.Tensor | None:
        """Sample ``i``'s labels uint8 [X, Y, Z] at ``cfg.grid_size`` (255 = ignored), None where it has none."""
        info = self.infos[i]
        if info.occ_path is None:
            return None
        dense = torch.from_numpy(load_surroundocc_labels(info.occ_path))
        return downsample_labels(dense.unsqueeze(0), self.factor)[0]

    def __getitem__(self, i: int) -> dict:
        if self.cache is not None:
            if i not in self.cache:
                self.cache[i] = self.load(i)
            return self.cache[i]
        return self.load(i)
