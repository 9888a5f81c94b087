"""Building ``m2occ.v1.PredictRequest`` messages from image files and calibration (the SDK's one request form).

``camera(name, image=path|bytes|None, intrinsics=3x3, sensor2lidar=4x4, lidar2img=4x4, width, height)``
makes one camera; ``request_from_folder(folder)`` reads a nuScenes-layout sample folder: its
``calibration.json`` (per camera ``file``, ``width``, ``height``, ``intrinsic_3x3`` and ``lidar2cam``)
and the images it names; ``drop`` lists cameras to send without image. Without calibration.json the
images are found under ``samples/<CAM>/`` and the named rig profile ("nuscenes") calibrates them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.vocab import DEFAULT_ENCODING, ENCODING_FROM_PB, ENCODING_TO_PB, NUSCENES_CAMERAS


def _flat(m, n: int) -> list[float]:
    if m is None:
        return []
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size != n:
        raise ValueError(f"expected {n} values, got {a.size}")
    return a.tolist()


def camera(name: str, image: str | Path | bytes | None = None, intrinsics=None, sensor2lidar=None, lidar2img=None,
           width: int = 0, height: int = 0) -> pb.Camera:
    data = image if isinstance(image, bytes) else (Path(image).read_bytes() if image is not None else b"")
    return pb.Camera(name=name, image=data, width=width, height=height, intrinsics=_flat(intrinsics, 9),
                     sensor2lidar=_flat(sensor2lidar, 16), lidar2img=_flat(lidar2img, 16))


def make_request(cameras: list[pb.Camera], vehicle_id: str = "", frame_id: str = "", timestamp_us: int = 0,
                 rig: str = "", encoding: str = DEFAULT_ENCODING, return_confidence: bool = False,
                 request_id: str = "") -> pb.PredictRequest:
    if encoding not in ENCODING_TO_PB:
        raise ValueError(f"unknown encoding {encoding!r}; choose one of {list(ENCODING_TO_PB)}")
    return pb.PredictRequest(vehicle_id=vehicle_id, frame_id=frame_id, timestamp_us=timestamp_us, rig=rig,
                             encoding=ENCODING_TO_PB[encoding], return_confidence=return_confidence, cameras=cameras,
                             request_id=request_id)


def request_from_folder(folder: str | Path, drop: list[str] | tuple[str, ...] = (), **kw) -> pb.PredictRequest:
    folder = Path(folder)
    cal_path = folder / "calibration.json"
    cams = []
    if cal_path.is_file():
        cal = json.loads(cal_path.read_text())
        for name, c in cal["cameras"].items():
            l2c = np.asarray(c["lidar2cam"]["matrix_4x4"] if isinstance(c["lidar2cam"], dict) else c["lidar2cam"])
            image = None if name in drop else folder / c["file"]
            cams.append(camera(name, image, c["intrinsic_3x3"], np.linalg.inv(l2c), width=c["width"],
                               height=c["height"]))
        kw.setdefault("timestamp_us", int(cal.get("timestamp_us", 0)))
        kw.setdefault("frame_id", str(cal.get("sample_token", "")))
    else:
        for name in NUSCENES_CAMERAS:
            files = sorted((folder / "samples" / name).glob("*")) if (folder / "samples" / name).is_dir() else []
            cams.append(camera(name, None if (name in drop or not files) else files[0]))
        kw.setdefault("rig", "nuscenes")
    return make_request(cams, **kw)


def to_json(req: pb.PredictRequest) -> dict:
    """The REST JSON form of a request (images base64)."""
    import base64

    out = {"vehicle_id": req.vehicle_id, "frame_id": req.frame_id, "timestamp_us": req.timestamp_us,
           "encoding": ENCODING_FROM_PB.get(req.encoding, DEFAULT_ENCODING), "return_confidence": req.return_confidence,
           "cameras": []}
    if req.rig:
        out["rig"] = req.rig
    if req.request_id:
        out["request_id"] = req.request_id
    for c in req.cameras:
        cam: dict = {"name": c.name, "image": base64.b64encode(c.image).decode() if c.image else None}
        if c.width:
            cam["width"], cam["height"] = c.width, c.height
        if len(c.intrinsics):
            cam["intrinsics"] = np.asarray(c.intrinsics).reshape(3, 3).tolist()
        if len(c.sensor2lidar):
            cam["sensor2lidar"] = np.asarray(c.sensor2lidar).reshape(4, 4).tolist()
        if len(c.lidar2img):
            cam["lidar2img"] = np.asarray(c.lidar2img).reshape(4, 4).tolist()
        out["cameras"].append(cam)
    return out
