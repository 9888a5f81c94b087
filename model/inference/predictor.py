"""Inference on one frame: a ``CameraSet`` (any subset of the rig, with calibration) -> a ``Prediction``.

The service reaches it through ``m2occ.model.predictor``, which names its public API: loading (``Predictor.load``),
the start-up check of a checkpoint (``verify_checkpoint``, ``default_checkpoint``) and the errors. Decisions a
caller should know:

* Cameras are matched to the model's rig by name; an unknown or duplicated name is an error.
* Calibration per camera: intrinsics + sensor2lidar, or lidar2img, for the image size given by
  ``width``/``height`` (default: the image's own size). A camera that sends none takes it from the
  named rig profile (``rig="nuscenes"``), scaled to its image size; a missing camera that is not
  listed at all takes the default profile's (nuScenes), so the neighbour ring is always complete.
* Images of any size are resized to the network input; the resize is folded into lidar2img.
* A frame with no image at all is rejected (``InputError`` on ``cameras``): a prior-only grid is
  never what a caller wants and usually means a client bug.
* The grid is in the LiDAR frame of the calibration (nuScenes: x right, y forward, z up; CAM_FRONT
  looks along +y), ``cfg.grid_size`` voxels over ``cfg.pc_range``, C order x, y, z.
* The forward pass runs in a ``m2occ.model.inference.runtime`` runtime (``runtime``, ``precision``: eager, compile, an
  exported graph in OpenVINO or ONNX Runtime; fp32 or bf16); every one gives eager's answer within the
  bound of results/runtimes/. ``info()`` says which one serves.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
import torch
from PIL import Image

from m2occ.model.data.nuscenes import input_extent, network_image
from m2occ.model.errors import CheckpointError, InputError
from m2occ.model.inference import checkpoint
from m2occ.model.inference.autoselect import Selection, make_runtime
from m2occ.model.inference.checkpoint import int8_for, load_accuracy
from m2occ.model.inference.runtime import Runtime
from m2occ.model.network.config import CLASS_NAMES, ModelConfig
from m2occ.model.network.m2occ import neighbour_table
from m2occ.model.network.mmr import evidence
from m2occ.model.network.rig import Camera, Rig, check_intrinsics, check_pose, decompose_lidar2img, input_lidar2img
from m2occ.proto.vocab import MISSING, PRESENT, RECONSTRUCTED

__all__ = ["RIG_PROFILES", "CameraInput", "CameraSet", "CheckpointError", "InputError", "Prediction", "Predictor",
           "ViewResult", "camera_set_from_folder", "default_checkpoint", "verify_checkpoint", "view_results"]

RIG_PROFILES = ("nuscenes",)


@dataclass
class CameraInput:
    """One camera of a request. ``image`` None = missing. Matrices as numpy arrays (validated here)."""

    name: str
    image: Image.Image | None = None
    width: int | None = None
    height: int | None = None
    intrinsics: np.ndarray | None = None
    sensor2lidar: np.ndarray | None = None
    lidar2img: np.ndarray | None = None


@dataclass
class CameraSet:
    cameras: list[CameraInput]
    rig: str | None = None


def camera_set_from_folder(folder: str | Path, drop: tuple[str, ...] | list[str] = ()) -> CameraSet:
    """The frame of a sample folder as the Python API takes it: its ``calibration.json`` (per camera ``file``,
    ``width``, ``height``, ``intrinsic_3x3``, ``lidar2cam``: the layout of the SDK's ``request_from_folder``), each
    image decoded whole (RGB); cameras in ``drop`` listed without image. ``InputError`` names what is unreadable."""
    folder = Path(folder)
    cal_path = folder / "calibration.json"
    try:
        cal = json.loads(cal_path.read_text())
        entries = cal["cameras"].items()
    except (OSError, ValueError, KeyError, AttributeError) as exc:
        raise InputError(str(cal_path), f"not a sample folder's calibration.json ({exc})") from exc
    cams = []
    for name, c in entries:
        try:
            l2c = np.asarray(c["lidar2cam"]["matrix_4x4"] if isinstance(c["lidar2cam"], dict) else c["lidar2cam"],
                             dtype=np.float64).reshape(4, 4)
            k = np.asarray(c["intrinsic_3x3"], dtype=np.float64).reshape(3, 3)
            image = None
            if name not in drop:
                with Image.open(folder / c["file"]) as im:
                    image = im.convert("RGB")
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise InputError(f"{cal_path}: cameras.{name}", f"unreadable ({exc})") from exc
        cams.append(CameraInput(name, image, int(c["width"]), int(c["height"]), k, np.linalg.inv(l2c)))
    return CameraSet(cams)


@dataclass
class ViewResult:
    name: str
    status: str  # m2occ.proto.vocab.VIEW_STATUSES: "present" | "missing" | "reconstructed"
    left_evidence: bool = False
    right_evidence: bool = False


def view_results(cfg: ModelConfig, present: list[bool], reconstructed: list[bool], lidar2img: torch.Tensor) -> list[ViewResult]:
    """The status of every rig camera of one frame (the one place it is derived; scoring uses it too).

    present / reconstructed: per camera in rig order; lidar2img [N, 4, 4] (for the MMR evidence flags).
    """
    table = neighbour_table(lidar2img, cfg.image_size, cfg.fpn_strides[-1]) if not all(present) else None
    out = []
    for i, name in enumerate(cfg.camera_names):
        if present[i]:
            out.append(ViewResult(name, PRESENT))
        elif reconstructed[i]:
            left, right = evidence(present, table, i)
            out.append(ViewResult(name, RECONSTRUCTED, left, right))
        else:
            out.append(ViewResult(name, MISSING))
    return out


def verify_checkpoint(path: str | Path | None = None) -> Path:
    """The checkpoint path (None = the shipped default), checked against its sha256 without loading it.

    A server calls this before opening any port, so a missing or corrupted model refuses to start.
    """
    path = Path(path) if path is not None else default_checkpoint()
    checkpoint.verify(path)
    return path


@dataclass
class Prediction:
    labels: np.ndarray  # uint8 [X, Y, Z]
    views: list[ViewResult]
    timings: dict[str, float] = field(default_factory=dict)
    confidence: np.ndarray | None = None  # uint8 [X, Y, Z], round(255 * max softmax)
    # every rig camera's calibration as the network used it, in rig order: the request's, decomposed from its
    # lidar2img, or the rig profile's (what a viewer of the frame draws its cameras with)
    calibration: list[Camera] = field(default_factory=list)

    @property
    def missing(self) -> list[str]:
        return [v.name for v in self.views if v.status != "present"]

    @property
    def reconstructed(self) -> list[str]:
        return [v.name for v in self.views if v.status == "reconstructed"]


def default_checkpoint() -> Path:
    """The shipped default model's weights file, from model/checkpoints/manifest.json."""
    manifest = resources.files("m2occ.model").joinpath("checkpoints/manifest.json")
    if not manifest.is_file():
        raise CheckpointError("checkpoint", f"{manifest}: no shipped model manifest")
    data = json.loads(manifest.read_text())
    entry = next((m for m in data["models"] if m["name"] == data["default"]), None)
    if entry is None:
        raise CheckpointError("checkpoint", f"{manifest}: default model {data['default']!r} is not listed")
    path = Path(str(manifest)).parent / entry["file"]
    side = checkpoint.read_sidecar(path) if checkpoint.sidecar_path(path).is_file() else {}
    if side and side.get("sha256") != entry["sha256"]:
        raise CheckpointError("checkpoint", f"{path}: sidecar sha256 differs from the manifest's {entry['sha256']}")
    return path


class Predictor:
    def __init__(self, loaded: checkpoint.LoadedCheckpoint, device: str = "cpu", runtime: str = "eager",
                 precision: str = "fp32", threads: int | None = None, cache_dir: str | Path | None = None) -> None:
        self.loaded = loaded
        self.model = loaded.model.to(device).eval()
        self.cfg: ModelConfig = loaded.config
        self.device = device
        self.name = Path(loaded.path).stem
        self.sha256 = loaded.sha256
        self.variant = loaded.variant
        self._profiles = {"nuscenes": Rig.nuscenes()}
        chosen = make_runtime(self.model, device, runtime, precision, threads,
                              int8_ir=int8_for(loaded.path, loaded.sha256),
                              accuracy=load_accuracy(loaded.path, loaded.sha256), sha256=loaded.sha256,
                              cache_dir=Path(cache_dir) if cache_dir else None,
                              prebuilt=checkpoint.graphs_dir(loaded.path))
        self.runtime: Runtime = chosen[0]
        self.selection: Selection = chosen[1]
        self.asked = f"{runtime}/{precision}"

    @staticmethod
    def load(path: str | Path | None = None, device: str = "cpu", runtime: str = "eager", precision: str = "fp32",
             threads: int | None = None, cache_dir: str | Path | None = None) -> Predictor:
        """Verified load of ``path`` (None = the shipped default model) into ``runtime`` at ``precision``
        (``m2occ.model.inference.names.RUNTIMES`` / ``PRECISIONS``; "auto" measures what is fastest here within the
        checkpoint's accuracy record, ``m2occ.model.inference.autoselect``). The library's default is the reference, fp32 eager;
        ``m2occ serve`` and ``m2occ score`` default to auto. ``cache_dir``: auto's cache (default
        ``M2OCC_CACHE_DIR``, else the user's cache folder)."""
        loaded = checkpoint.load(path if path is not None else default_checkpoint(), device=device)
        return Predictor(loaded, device, runtime, precision, threads, cache_dir)

    def info(self) -> dict:
        cfg = self.cfg
        return {
            "name": self.name, "sha256": self.sha256, "variant": self.variant, "config": cfg.name,
            "classes": list(CLASS_NAMES), "camera_names": list(cfg.camera_names), "image_size": list(cfg.image_size),
            "grid_shape": list(cfg.grid_size), "pc_range": list(cfg.pc_range), "voxel_size": list(cfg.voxel_size),
            "frame": "lidar", "runtime": self.runtime.name, "precision": self.runtime.precision,
            "runtime_choice": self.choice(),
        }

    def specialised(self) -> bool:
        """Whether the runtime serves its final graphs: OpenVINO's static graph per view count, compiled in the
        background after start-up (``OpenVINOGraph.specialise_in_background``; until then the dynamic graphs
        serve, 10-18 % slower); True for every runtime without that step."""
        event = getattr(getattr(self.runtime, "stages", None), "specialised", None)
        return event is None or event.is_set()

    def choice(self) -> dict:
        """How the runtime was chosen: what was asked, and for ``auto`` how and the timings
        (``m2occ.model.inference.autoselect``)."""
        sel = self.selection
        if sel.how == "asked":
            return {"asked": self.asked, "how": "asked"}
        return {"asked": self.asked, "how": sel.how, "table": sel.table, "seconds": round(sel.seconds, 2)}

    # -- request -> tensors --------------------------------------------------------------------------
    def _calibrated(self, cam: CameraInput, i: int, profile: Rig | None) -> Camera:
        f = f"cameras[{i}]"
        img_size = cam.image.size if cam.image is not None else None
        has_k = cam.intrinsics is not None or cam.sensor2lidar is not None
        if has_k and cam.lidar2img is not None:
            raise InputError(f"{f}.lidar2img", "give either intrinsics + sensor2lidar or lidar2img, not both")
        if has_k or cam.lidar2img is not None:
            w = cam.width or (img_size[0] if img_size else None)
            h = cam.height or (img_size[1] if img_size else None)
            if not w or not h:
                raise InputError(f"{f}.width", "width and height are required for a calibrated camera without image")
            if cam.lidar2img is not None:
                k, t = decompose_lidar2img(cam.lidar2img, f"{f}.lidar2img")
            else:
                if cam.intrinsics is None or cam.sensor2lidar is None:
                    missing = "intrinsics" if cam.intrinsics is None else "sensor2lidar"
                    raise InputError(f"{f}.{missing}", "intrinsics and sensor2lidar must be given together")
                k = check_intrinsics(cam.intrinsics, f"{f}.intrinsics")
                t = check_pose(cam.sensor2lidar, f"{f}.sensor2lidar")
            return Camera(cam.name, k, t, int(w), int(h))
        if profile is None:
            raise InputError(f"{f}.intrinsics", "no calibration: send intrinsics + sensor2lidar or lidar2img, or set rig")
        return profile.camera(cam.name)

    def prepare(self, cams: CameraSet) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, Rig, torch.Tensor | None]:
        """Validate and convert: images uint8 [1, N, 3, H, W] (zeros where missing; a runtime normalises them),
        lidar2img [1, N, 4, 4], mask [1, N], rig, and the images' extent int64 [N, 2] where the config pads (None
        where it does not: ``input_extent``)."""
        cfg = self.cfg
        names = list(cfg.camera_names)
        if cams.rig is not None and cams.rig not in self._profiles:
            raise InputError("rig", f"unknown rig profile {cams.rig!r}; known: {list(RIG_PROFILES)}")
        profile = self._profiles[cams.rig] if cams.rig else None
        default = self._profiles["nuscenes"]
        by_name: dict[str, tuple[int, CameraInput]] = {}
        for i, cam in enumerate(cams.cameras):
            if cam.name not in names:
                raise InputError(f"cameras[{i}].name", f"unknown camera {cam.name!r}; the model's rig is {names}")
            if cam.name in by_name:
                raise InputError(f"cameras[{i}].name", f"camera {cam.name!r} is listed twice")
            by_name[cam.name] = (i, cam)
        if not any(c.image is not None for c in cams.cameras):
            raise InputError("cameras", "no camera has an image; send at least one")
        rig_cams, images, mask, natives = [], [], [], []
        h, w = cfg.image_size
        for name in names:
            if name in by_name:
                i, cam = by_name[name]
                rig_cams.append(self._calibrated(cam, i, profile))
                present = cam.image is not None
            else:
                rig_cams.append((profile or default).camera(name))
                present = False
            mask.append(present)
            natives.append((rig_cams[-1].width, rig_cams[-1].height) if present else None)
            if present:
                images.append(network_image(by_name[name][1].image, natives[-1], cfg))
            else:
                images.append(torch.zeros(3, h, w, dtype=torch.uint8))
        rig = Rig(rig_cams)
        l2i = input_lidar2img(rig, cfg).unsqueeze(0)
        return torch.stack(images).unsqueeze(0), l2i, torch.tensor([mask]), rig, input_extent(cfg, natives)

    def predict(self, cams: CameraSet, return_confidence: bool = False) -> Prediction:
        t0 = time.perf_counter()
        images, l2i, mask, rig, extent = self.prepare(cams)
        t1 = time.perf_counter()
        out = self.runtime.run(images, l2i, mask, return_confidence, extent)
        t2 = time.perf_counter()
        labels = out.labels.numpy()
        confidence = out.confidence.numpy() if out.confidence is not None else None
        views = view_results(self.cfg, mask[0].tolist(), out.reconstructed, l2i[0])
        t3 = time.perf_counter()
        timings = {"preprocess": (t1 - t0) * 1e3, "inference": (t2 - t1) * 1e3, "postprocess": (t3 - t2) * 1e3}
        return Prediction(labels, views, timings, confidence, rig.cameras)
