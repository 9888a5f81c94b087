"""The SDK as batch scoring's remote backend (``m2occ score --server/--grpc``), entry point ``m2occ.remote``.

``RemoteScorer`` satisfies ``m2occ.model.evaluation.score.RemoteBackend`` structurally (this package never imports the
model): ``predict(frame)`` takes any object with ``frame_id``, ``vehicle_id`` and ``cameras`` (each
with ``name``, ``image`` bytes or None, ``intrinsics`` [3, 3], ``sensor2lidar`` [4, 4], ``width``,
``height``) and returns the labels and the views. Overload is retried by the client's policy, so a
sample fails only once its retries are spent.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from m2occ.client.client import Client
from m2occ.client.request import camera, make_request
from m2occ.client.retry import SCORING_RETRY, RetryPolicy


class RemoteScorer:
    def __init__(self, server: str | None = None, grpc: str | None = None, token: str | None = None,
                 timeout: float = 120.0, retry: RetryPolicy | None = SCORING_RETRY) -> None:
        kw = {"grpc": grpc} if grpc else {"url": server}
        self.client = Client(**kw, token=token, timeout=timeout, retry=retry)

    def predict(self, frame: Any) -> tuple[np.ndarray, list[dict[str, str]]]:
        cams = [camera(c.name, c.image, c.intrinsics, c.sensor2lidar, width=c.width, height=c.height)
                for c in frame.cameras]
        res = self.client.predict(make_request(cams, vehicle_id=frame.vehicle_id, frame_id=frame.frame_id))
        return res.labels, [{"name": n, "status": s} for n, s in res.views.items()]

    def close(self) -> None:
        self.client.close()
