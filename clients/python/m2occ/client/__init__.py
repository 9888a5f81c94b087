"""M²-Occ Serve Python SDK: build requests from image files + calibration, call REST or gRPC, decode grids.

    from m2occ.client import Client, request_from_folder
    req = request_from_folder("path/to/nuscenes-sample", drop=["CAM_BACK"], vehicle_id="veh-1")
    with Client("http://127.0.0.1:8080") as c:          # or Client(grpc="127.0.0.1:50051")
        result = c.predict(req)
    result.labels          # numpy uint8 [X, Y, Z], LiDAR frame (nuScenes: x right, y forward, z up)
    result.views           # {"CAM_BACK": "reconstructed", ...}
"""

from m2occ.client.client import AsyncClient, Client, Result
from m2occ.client.errors import (
    DeadlineExceeded,
    InvalidArgument,
    M2OccClientError,
    Overloaded,
    PermissionDenied,
    Unauthenticated,
    Unavailable,
)
from m2occ.client.request import camera, request_from_folder
from m2occ.client.retry import RetryPolicy

__all__ = [
    "AsyncClient", "Client", "Result", "RetryPolicy", "DeadlineExceeded", "InvalidArgument", "M2OccClientError", "Overloaded",
    "PermissionDenied", "Unauthenticated", "Unavailable", "camera", "request_from_folder",
]
