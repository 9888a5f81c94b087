"""Camera rigs: calibration checks, lidar2img for resized/cropped images, and the neighbour ring.

A ``Rig`` holds N >= 2 cameras in *rig order* (the order of the network's camera axis). From the
calibration alone it derives each camera's yaw and horizontal field of view in the LiDAR frame, the
cyclic ring of cameras ordered by yaw, each camera's left/right neighbours (the cameras adjoining the
left and right edge of its image) and the width of the overlap with them in feature columns. MMR
reads its edge strips from these numbers, so any rig works, not just nuScenes.

Conventions: camera frame x right, y down, z forward (OpenCV). ``sensor2lidar`` maps camera-frame
points to the LiDAR frame. Yaw is measured in the LiDAR x-y plane, counter-clockwise from +x; for
nuScenes (x right, y forward, z up) CAM_FRONT has yaw ~ +90°. Turning left raises the yaw, so the
left edge of an image looks towards larger yaw: a camera's *left* neighbour is the next one in
increasing yaw.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
import torch

from m2occ.model.errors import CalibrationError
from m2occ.model.network.config import ModelConfig

_ROTATION_TOL = 1e-3


@dataclass(frozen=True)
class Camera:
    """One camera: ``intrinsics`` [3, 3] for the native image ``width`` x ``height``; ``sensor2lidar`` [4, 4]."""

    name: str
    intrinsics: np.ndarray
    sensor2lidar: np.ndarray
    width: int
    height: int

    @property
    def lidar2cam(self) -> np.ndarray:
        return np.linalg.inv(self.sensor2lidar)

    def lidar2img(self) -> np.ndarray:
        """[4, 4] projection of LiDAR points into this camera's native image (homogeneous, depth in row 2)."""
        k4 = np.eye(4)
        k4[:3, :3] = self.intrinsics
        return k4 @ self.lidar2cam

    @property
    def yaw_deg(self) -> float:
        forward = self.sensor2lidar[:3, :3] @ np.array([0.0, 0.0, 1.0])
        return math.degrees(math.atan2(forward[1], forward[0]))

    def edge_angles_deg(self) -> tuple[float, float]:
        """Horizontal angles of the image's left and right edge from the optical axis (left < 0 < right)."""
        fx, cx = self.intrinsics[0, 0], self.intrinsics[0, 2]
        return (math.degrees(math.atan2(-cx, fx)), math.degrees(math.atan2(self.width - cx, fx)))


def _check_matrix(value: object, shape: tuple[int, ...], field: str) -> np.ndarray:
    try:
        m = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise CalibrationError(field, f"must be a numeric {shape[0]}x{shape[1]} matrix") from exc
    if m.shape != shape:
        raise CalibrationError(field, f"must have shape {list(shape)}, got {list(m.shape)}")
    if not np.all(np.isfinite(m)):
        raise CalibrationError(field, "contains NaN or Inf")
    return m


def check_intrinsics(value: object, field: str) -> np.ndarray:
    k = _check_matrix(value, (3, 3), field)
    if k[0, 0] <= 0 or k[1, 1] <= 0 or abs(np.linalg.det(k)) < 1e-9:
        raise CalibrationError(field, "is singular (focal lengths must be > 0)")
    if not np.allclose(k[2], [0.0, 0.0, 1.0], atol=1e-6):
        raise CalibrationError(field, "last row must be [0, 0, 1]")
    if abs(k[1, 0]) > 1e-6 or abs(k[2, 0]) > 1e-6:
        raise CalibrationError(field, "must be upper triangular")
    return k


def check_pose(value: object, field: str) -> np.ndarray:
    t = _check_matrix(value, (4, 4), field)
    if not np.allclose(t[3], [0.0, 0.0, 0.0, 1.0], atol=1e-6):
        raise CalibrationError(field, "last row must be [0, 0, 0, 1]")
    r = t[:3, :3]
    if np.abs(r.T @ r - np.eye(3)).max() > _ROTATION_TOL or np.linalg.det(r) < 0:
        raise CalibrationError(field, "rotation part is not a rotation (R^T R != I or det(R) != +1)")
    return t


def decompose_lidar2img(value: object, field: str) -> tuple[np.ndarray, np.ndarray]:
    """Split a [4, 4] (or [3, 4]) lidar2img = K [R | t] into intrinsics [3, 3] and sensor2lidar [4, 4]."""
    m = np.asarray(value, dtype=np.float64) if not isinstance(value, np.ndarray) else value.astype(np.float64)
    if m.shape == (4, 4):
        m = m[:3]
    p = _check_matrix(m, (3, 4), field)
    a = p[:, :3]
    if abs(np.linalg.det(a)) < 1e-9:
        raise CalibrationError(field, "is singular")
    # RQ decomposition of A = K R via QR of the flipped transpose.
    flip = np.flipud(np.eye(3))
    q, r = np.linalg.qr((flip @ a).T)
    k = flip @ r.T @ flip
    rot = flip @ q.T
    signs = np.diag(np.sign(np.diag(k)))
    k = k @ signs
    rot = signs @ rot
    if np.linalg.det(rot) < 0:
        raise CalibrationError(field, "implies a left-handed camera frame (det(R) < 0)")
    scale = k[2, 2]
    k = k / scale
    t = np.linalg.solve(k, p[:, 3] / scale)
    lidar2cam = np.eye(4)
    lidar2cam[:3, :3] = rot
    lidar2cam[:3, 3] = t
    return k, np.linalg.inv(lidar2cam)


def _wrap_deg(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


class Rig:
    """Cameras in rig order, with the neighbour ring derived from their calibration."""

    def __init__(self, cameras: list[Camera]) -> None:
        if len(cameras) < 2:
            raise CalibrationError("cameras", f"a rig needs at least 2 cameras, got {len(cameras)}")
        names = [c.name for c in cameras]
        for i, n in enumerate(names):
            if names.index(n) != i:
                raise CalibrationError(f"cameras[{i}].name", f"duplicated camera name {n!r}")
        self.cameras = list(cameras)
        self._index = {c.name: i for i, c in enumerate(cameras)}
        # Ring: increasing yaw, starting at the first camera of the rig order.
        start = cameras[0].yaw_deg
        self._ring = sorted(names, key=lambda n: (self.camera(n).yaw_deg - start) % 360.0)

    # -- construction ---------------------------------------------------------------------------
    @staticmethod
    def from_calibration(
        names: list[str],
        intrinsics: list[object],
        sensor2lidar: list[object],
        sizes: list[tuple[int, int]],
        field_prefix: str = "cameras",
    ) -> Rig:
        """Validated rig from per-camera intrinsics [3,3], sensor2lidar [4,4] and native (width, height)."""
        cams = []
        for i, (name, k, t, (w, h)) in enumerate(zip(names, intrinsics, sensor2lidar, sizes, strict=True)):
            if int(w) <= 0 or int(h) <= 0:
                raise CalibrationError(f"{field_prefix}[{i}].width", f"image size must be positive, got {w}x{h}")
            cams.append(
                Camera(
                    name=name,
                    intrinsics=check_intrinsics(k, f"{field_prefix}[{i}].intrinsics"),
                    sensor2lidar=check_pose(t, f"{field_prefix}[{i}].sensor2lidar"),
                    width=int(w),
                    height=int(h),
                )
            )
        return Rig(cams)

    @staticmethod
    def from_lidar2img(
        names: list[str], lidar2img: list[object], sizes: list[tuple[int, int]], field_prefix: str = "cameras"
    ) -> Rig:
        """Rig from per-camera lidar2img [4,4] (decomposed into intrinsics and pose)."""
        ks, ts = [], []
        for i, m in enumerate(lidar2img):
            k, t = decompose_lidar2img(m, f"{field_prefix}[{i}].lidar2img")
            ks.append(k)
            ts.append(t)
        return Rig.from_calibration(names, ks, ts, sizes, field_prefix)

    @staticmethod
    def nuscenes() -> Rig:
        """The real nuScenes rig (scene-0061 calibration, 1600x900 images), in nuScenes camera order."""
        text = resources.files("m2occ.model").joinpath("rigs/nuscenes.json").read_text()
        data = json.loads(text)["cameras"]
        return Rig.from_calibration(
            [c["name"] for c in data],
            [c["intrinsics"] for c in data],
            [c["sensor2lidar"] for c in data],
            [(c["width"], c["height"]) for c in data],
        )

    # -- lookup ---------------------------------------------------------------------------------
    @property
    def names(self) -> list[str]:
        return [c.name for c in self.cameras]

    def __len__(self) -> int:
        return len(self.cameras)

    def index(self, name: str) -> int:
        if name not in self._index:
            raise CalibrationError("name", f"unknown camera {name!r}; rig has {self.names}")
        return self._index[name]

    def camera(self, name: str) -> Camera:
        return self.cameras[self.index(name)]

    def subset(self, names: list[str]) -> Rig:
        return Rig([self.camera(n) for n in names])

    # -- geometry -------------------------------------------------------------------------------
    def ring(self) -> list[str]:
        """Camera names in increasing yaw (counter-clockwise seen from above), starting at rig[0]."""
        return list(self._ring)

    def neighbours(self, name: str) -> tuple[str, str]:
        """(left, right): the cameras adjoining the left and the right edge of ``name``'s image."""
        i = self._ring.index(self.camera(name).name)
        n = len(self._ring)
        return (self._ring[(i + 1) % n], self._ring[(i - 1) % n])

    def overlap_degrees(self, name: str) -> tuple[float, float]:
        """Horizontal angular overlap of ``name`` with its (left, right) neighbour; <= 0 means a gap."""
        cam = self.camera(name)
        left_n, right_n = (self.camera(n) for n in self.neighbours(name))
        l_edge, r_edge = cam.edge_angles_deg()
        # World yaw of image angle theta is yaw - theta. The left neighbour's right edge, seen from cam:
        theta_l = _wrap_deg(cam.yaw_deg - left_n.yaw_deg) + left_n.edge_angles_deg()[1]
        theta_r = _wrap_deg(cam.yaw_deg - right_n.yaw_deg) + right_n.edge_angles_deg()[0]
        return (theta_l - l_edge, r_edge - theta_r)

    def overlap_columns(
        self, name: str, stride: int, image_size: tuple[int, int] | None = None
    ) -> tuple[int, int]:
        """(left, right) overlap widths in feature columns of ``name``'s map at ``stride``.

        ``image_size`` (H, W) is the network input the image is resized to (default: native size).
        Columns are rounded to the nearest integer and capped at half the map width; a gap gives 0.
        """
        cam = self.camera(name)
        width = cam.width if image_size is None else image_size[1]
        cols_total = width // stride
        fx, cx = cam.intrinsics[0, 0], cam.intrinsics[0, 2]
        scale = width / cam.width / stride
        deg_l, deg_r = self.overlap_degrees(name)
        l_edge, r_edge = cam.edge_angles_deg()
        out = []
        for deg, edge, side in ((deg_l, l_edge, "left"), (deg_r, r_edge, "right")):
            if deg <= 0:
                out.append(0)
                continue
            theta = edge + deg if side == "left" else edge - deg
            theta = max(min(theta, 89.0), -89.0)
            u = cx + fx * math.tan(math.radians(theta))
            px = u if side == "left" else cam.width - u
            out.append(int(min(max(round(px * scale), 1), cols_total // 2)))
        return (out[0], out[1])

    def lidar2img(
        self,
        image_size: tuple[int, int] | list[tuple[int, int]] | None = None,
        crops: list[tuple[float, float, float, float]] | None = None,
    ) -> torch.Tensor:
        """[N, 4, 4] float32 lidar2img for images cropped then resized to ``image_size`` (H, W).

        ``image_size`` is one size for every camera, or a list of one per camera (``input_lidar2img``).
        ``crops[i] = (left, top, right, bottom)`` in native pixels of camera i (default: whole image).
        The crop-and-resize is folded into the projection, so projected pixels land in the network input.
        """
        mats = []
        for i, cam in enumerate(self.cameras):
            left, top, right, bottom = crops[i] if crops is not None else (0.0, 0.0, cam.width, cam.height)
            size = image_size[i] if isinstance(image_size, list) else image_size
            out_h, out_w = size if size is not None else (bottom - top, right - left)
            aff = np.eye(4)
            aff[0, 0] = out_w / (right - left)
            aff[1, 1] = out_h / (bottom - top)
            aff[0, 2] = -left * aff[0, 0]
            aff[1, 2] = -top * aff[1, 1]
            mats.append(aff @ cam.lidar2img())
        return torch.tensor(np.stack(mats), dtype=torch.float32)


def input_lidar2img(rig: Rig, cfg: ModelConfig) -> torch.Tensor:
    """[N, 4, 4] for the rig's images as the network input holds them: each scaled to ``cfg.fit_size`` of its own
    size and placed at the top left (padding at the bottom and right moves no pixel)."""
    sizes = [cfg.fit_size(c.width, c.height)[::-1] for c in rig.cameras]
    return rig.lidar2img(sizes)
