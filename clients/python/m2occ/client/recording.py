"""``m2occ predict --mcap``: one request and its reply as an MCAP recording (``m2occ.viz.foxglove``'s frame).

The recording holds what the request sent (each present camera's image bytes, the calibration it carried) and what
the reply said (the grid, the confidence when asked for, every view's status). A camera sent without calibration
(calibrated by the server's rig profile) or with ``lidar2img`` only has no calibration, transform or label in the
recording: the SDK records what the request held, never a profile it does not have.
"""

from __future__ import annotations

import io
import time
from pathlib import Path

import numpy as np

from m2occ.client.client import Result
from m2occ.proto.v1 import occupancy_pb2 as pb

FIELD = "--mcap"


def check_mcap_target(path: str | Path) -> Path:
    """The recording's path, or a ``UsageError`` on --mcap naming why it cannot be written (before any request)."""
    try:
        from m2occ.viz.foxglove import check_target
    except ImportError as exc:  # the SDK alone: the recording's libraries are an extra
        from m2occ.proto.errors import UsageError

        raise UsageError(FIELD, f"recordings need the Foxglove libraries: pip install 'm2occ-client[foxglove]' "
                                f"({exc.name} is missing)") from exc
    return check_target(path, FIELD)


def _size(cam: pb.Camera) -> tuple[int, int]:
    if cam.width and cam.height:
        return cam.width, cam.height
    if cam.image:
        from PIL import Image

        with Image.open(io.BytesIO(cam.image)) as im:
            return im.size
    return 0, 0


def frame_of(req: pb.PredictRequest, res: Result):
    """The request's cameras and the reply's grid and statuses as an ``m2occ.viz.foxglove.OccupancyFrame``."""
    from m2occ.viz.foxglove import CameraFrame, OccupancyFrame

    sent = {c.name: c for c in req.cameras}
    cams = []
    for name, status in res.views.items():
        c = sent.get(name)
        calibrated = c is not None and len(c.intrinsics) == 9 and len(c.sensor2lidar) == 16
        w, h = _size(c) if c is not None else (0, 0)
        cams.append(CameraFrame(
            name, status, image=bytes(c.image) if c is not None and c.image else None, width=w, height=h,
            intrinsics=np.asarray(c.intrinsics, dtype=np.float64).reshape(3, 3) if calibrated else None,
            sensor2lidar=np.asarray(c.sensor2lidar, dtype=np.float64).reshape(4, 4) if calibrated else None))
    ts = req.timestamp_us * 1000 if req.timestamp_us > 0 else time.time_ns()
    return OccupancyFrame(ts, res.labels, res.pc_range, res.voxel_size, cams, confidence=res.confidence,
                          frame_id=req.frame_id, vehicle_id=req.vehicle_id, request_id=res.request_id,
                          model=str(res.model.get("name", "")))


def write_mcap(path: str | Path, req: pb.PredictRequest, res: Result, color_by: str = "class") -> Path:
    from m2occ.viz.foxglove import Recording

    with Recording(path, FIELD, metadata={"model": str(res.model.get("name", "")),
                                          "sha256": str(res.model.get("sha256", ""))}) as rec:
        rec.write(frame_of(req, res), color_by)
    return rec.path
