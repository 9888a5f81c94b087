"""``m2occ fleet-sim``: N simulated vehicles sending real requests with scripted camera failures.

Each vehicle sends frames at ``rate`` Hz to a running service (REST or gRPC, via the SDK) for
``duration`` seconds. Images are the real sample of ``--folder`` (a nuScenes-layout folder with
calibration.json) or, without it, synthetic noise-textured JPEGs calibrated by the ``nuscenes`` rig
profile. Failures come from a script: a JSON list of
``{"vehicle": "veh-1", "camera": "CAM_BACK", "mode": "dark" | "flicker", "start_s": 2, "end_s": 30, "p": 0.5}``
("dark": missing in every frame between start and end; "flicker": missing with probability p). The
default script exercises the three cases on vehicles 1-3 (vehicle 0 stays healthy): CAM_BACK goes
dark, CAM_FRONT_LEFT flickers, CAM_BACK and CAM_BACK_LEFT go dark together.
"""

from __future__ import annotations

import io
import json
import random
import statistics
import threading
import time
from dataclasses import dataclass, field

from m2occ.client import Client, M2OccClientError
from m2occ.client.request import camera, make_request, request_from_folder
from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.vocab import NUSCENES_CAMERAS

DEFAULT_SCRIPT = [
    {"vehicle": "veh-1", "camera": "CAM_BACK", "mode": "dark", "start_s": 1.0, "end_s": 1e9},
    {"vehicle": "veh-2", "camera": "CAM_FRONT_LEFT", "mode": "flicker", "start_s": 0.0, "end_s": 1e9, "p": 0.5},
    {"vehicle": "veh-3", "camera": "CAM_BACK", "mode": "dark", "start_s": 0.0, "end_s": 1e9},
    {"vehicle": "veh-3", "camera": "CAM_BACK_LEFT", "mode": "dark", "start_s": 0.0, "end_s": 1e9},
]


@dataclass
class SimStats:
    sent: int = 0
    ok: int = 0
    errors: dict = field(default_factory=dict)
    latencies: list = field(default_factory=list)
    # vehicle -> {"ok": frames answered, "missing": {camera: answered frames it was missing from}}: what a
    # monitor that lost nothing must show
    vehicles: dict = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def answered(self, vehicle: str, missing: set[str], seconds: float) -> None:
        with self.lock:
            self.ok += 1
            self.latencies.append(seconds)
            v = self.vehicles.setdefault(vehicle, {"ok": 0, "missing": {}})
            v["ok"] += 1
            for c in missing:
                v["missing"][c] = v["missing"].get(c, 0) + 1

    def summary(self) -> dict:
        lat = sorted(self.latencies)
        return {"sent": self.sent, "ok": self.ok, "errors": self.errors, "vehicles": self.vehicles,
                "p50_ms": round(statistics.median(lat) * 1e3, 1) if lat else None,
                "p99_ms": round(lat[int(0.99 * (len(lat) - 1))] * 1e3, 1) if lat else None}


def synthetic_cameras(seed: int = 0, size: tuple[int, int] = (320, 180)) -> list[pb.Camera]:
    import numpy as np
    from PIL import Image

    rng = np.random.default_rng(seed)
    cams = []
    for name in NUSCENES_CAMERAS:
        w, h = size
        sky = np.linspace(200, 120, h // 2)[:, None, None] * np.ones((1, w, 3))
        ground = np.linspace(90, 60, h - h // 2)[:, None, None] * np.ones((1, w, 3))
        img = np.concatenate([sky, ground]) + rng.normal(0, 12, (h, w, 3))
        buf = io.BytesIO()
        Image.fromarray(img.clip(0, 255).astype(np.uint8)).save(buf, format="JPEG", quality=85)
        cams.append(camera(name, buf.getvalue()))
    return cams


def missing_at(script: list[dict], vehicle: str, t: float, rng: random.Random) -> set[str]:
    out = set()
    for s in script:
        if s["vehicle"] != vehicle or not (s.get("start_s", 0) <= t < s.get("end_s", 1e18)):
            continue
        if s["mode"] == "dark" or (s["mode"] == "flicker" and rng.random() < s.get("p", 0.5)):
            out.add(s["camera"])
    return out


def simulate(target: dict, vehicles: int = 4, rate: float = 1.0, duration: float = 10.0,
             script: list[dict] | None = None, folder: str | None = None, seed: int = 0,
             stop: threading.Event | None = None, token: str | None = None) -> SimStats:
    """Run the fleet; ``target`` is ``{"url": ...}`` or ``{"grpc": ...}``. Returns the stats."""
    script = DEFAULT_SCRIPT if script is None else script
    stop = stop or threading.Event()
    if folder:
        base = request_from_folder(folder)
        cams, rig = list(base.cameras), base.rig
    else:
        cams, rig = synthetic_cameras(seed), "nuscenes"
    stats = SimStats()
    t0 = time.monotonic()

    def vehicle(i: int) -> None:
        vid = f"veh-{i}"
        rng = random.Random(seed * 1000 + i)
        with Client(**target, token=token, timeout=30) as client:
            frame = 0
            while not stop.is_set():
                t = time.monotonic() - t0
                if t >= duration:
                    return
                drop = missing_at(script, vid, t, rng)
                chosen = [pb.Camera(name=c.name, image=b"" if c.name in drop else c.image, width=c.width,
                                    height=c.height, intrinsics=c.intrinsics, sensor2lidar=c.sensor2lidar,
                                    lidar2img=c.lidar2img) for c in cams]
                req = make_request(chosen, vehicle_id=vid, frame_id=f"{vid}-{frame}",
                                   timestamp_us=int(time.time() * 1e6), rig=rig)
                start = time.perf_counter()
                try:
                    client.predict(req)
                    stats.answered(vid, drop, time.perf_counter() - start)
                except M2OccClientError as exc:
                    with stats.lock:
                        stats.errors[type(exc).__name__] = stats.errors.get(type(exc).__name__, 0) + 1
                with stats.lock:
                    stats.sent += 1
                frame += 1
                stop.wait(max(0.0, t0 + frame / rate - time.monotonic()))  # fixed schedule, no drift

    threads = [threading.Thread(target=vehicle, args=(i,), daemon=True) for i in range(vehicles)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return stats


def load_script(path: str | None) -> list[dict] | None:
    if path is None:
        return None
    with open(path) as f:
        data = json.load(f)
    if not isinstance(data, list) or not all(isinstance(x, dict) and {"vehicle", "camera", "mode"} <= set(x)
                                             for x in data):
        raise ValueError(f"{path}: expected a list of {{vehicle, camera, mode, start_s, end_s, p}}")
    return data
