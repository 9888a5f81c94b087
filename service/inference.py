"""The inference engine both front ends share: model loading, a bounded queue, deadlines, counters.

One worker thread runs the whole per-request pipeline (image decoding, the model, grid encoding),
so the asyncio loop that serves REST, gRPC and health never blocks on CPU work. Admission is
bounded: at most ``queue_size`` requests are running or waiting; beyond that ``run`` refuses at once
with ``Overloaded`` (429 / RESOURCE_EXHAUSTED, with a Retry-After estimate) instead of piling up.
A deadline that passes while a request waits or runs gives ``DeadlineExceeded``; a request whose
deadline passed in the queue is never started.
"""

from __future__ import annotations

import asyncio
import logging
import math
import os
import re
import socket
import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import torch
from PIL import Image

from model.predictor import CameraInput, CameraSet, Predictor
from service.codec import encode, encode_timed
from service.errors import DeadlineExceeded, NotReady, Overloaded
from service.metrics import Metrics
from service.schemas import ParsedRequest, Reply, new_request_id
from service.settings import Settings

log = logging.getLogger("m2occ.service")


class Engine:
    def __init__(self, settings: Settings, metrics: Metrics | None = None) -> None:
        self.settings = settings
        self.metrics = metrics or Metrics()
        self.predictor: Predictor | None = None
        self.model_info: dict = {}
        self.ready = False
        self.load_error: str | None = None
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="m2occ-infer")
        self._lock = threading.Lock()
        self.inflight = 0
        self.started = time.time()
        self.requests = 0
        self.errors = 0
        self.latencies: deque[float] = deque(maxlen=2048)
        self._job_seconds = 1.0  # running mean of one job, for Retry-After
        # the instance id is a Zenoh key chunk: keep it to letters, digits, '_', '-', '.'
        raw = settings.instance or f"{socket.gethostname()}-{os.getpid()}"
        self.instance = re.sub(r"[^A-Za-z0-9_.\-]", "_", raw)[:128]
        # Called in the worker thread after each successful reply; must not block (events.py enqueues).
        self.on_reply: list[Callable[[Reply], None]] = []

    # -- lifecycle ----------------------------------------------------------------------------------
    def load(self) -> None:
        """Load the model and warm it up with one inference; then ``ready`` (runs in the worker thread)."""
        if self.settings.threads:
            torch.set_num_threads(self.settings.threads)
        predictor = Predictor.load(self.settings.checkpoint, device=self.settings.device)
        grey = Image.new("RGB", (64, 36), (128, 128, 128))
        names = list(predictor.cfg.camera_names)
        warm = CameraSet([CameraInput(n, grey if i else None) for i, n in enumerate(names)], rig="nuscenes")
        t = time.perf_counter()
        predictor.predict(warm)
        self._job_seconds = time.perf_counter() - t
        self.predictor = predictor
        self.model_info = predictor.info()
        self.ready = True
        log.info("model ready", extra={"model": self.model_info["name"], "sha256": self.model_info["sha256"],
                                       "warmup_ms": round(self._job_seconds * 1e3, 1)})

    async def start_loading(self) -> None:
        loop = asyncio.get_running_loop()
        try:
            await loop.run_in_executor(self.executor, self.load)
        except Exception as exc:  # a failed load keeps the service not-ready; the log says why
            self.load_error = str(exc)
            log.error("model load failed", extra={"error": str(exc)})

    def shutdown(self) -> None:
        self.executor.shutdown(wait=True)

    # -- requests -----------------------------------------------------------------------------------
    def _admit(self) -> None:
        with self._lock:
            if self.inflight >= self.settings.queue_size:
                retry = max(1, math.ceil(self._job_seconds * (self.inflight + 1)))
                self.metrics.rejected.labels("overloaded").inc()
                raise Overloaded(f"{self.inflight} requests in flight (limit {self.settings.queue_size}); retry later",
                                 retry)
            self.inflight += 1
            self.metrics.queue_depth.set(self.inflight)

    def _release(self, _fut: object = None) -> None:
        with self._lock:
            self.inflight -= 1
            self.metrics.queue_depth.set(self.inflight)

    async def run(self, parse: Callable[[], ParsedRequest], request_id: str, deadline_s: float | None) -> Reply:
        """Admit, run ``parse`` + the model + encoding in the worker, honour the deadline (seconds from now)."""
        if not self.ready or self.predictor is None:
            raise NotReady("the model is still loading" if self.load_error is None else "the model failed to load")
        self._admit()
        start = time.monotonic()
        loop = asyncio.get_running_loop()
        try:
            fut = loop.run_in_executor(self.executor, self._job, parse, request_id, start, deadline_s)
        except RuntimeError:  # executor shut down
            self._release()
            raise NotReady("the server is shutting down") from None
        fut.add_done_callback(self._release)
        if deadline_s is None:
            return await fut
        try:
            return await asyncio.wait_for(asyncio.shield(fut), timeout=max(0.0, deadline_s))
        except TimeoutError:
            self.metrics.rejected.labels("deadline").inc()
            raise DeadlineExceeded(f"deadline of {deadline_s * 1e3:.0f} ms exceeded") from None

    def _job(self, parse: Callable[[], ParsedRequest], request_id: str, start: float, deadline_s: float | None) -> Reply:
        waited = time.monotonic() - start
        if deadline_s is not None and waited > deadline_s:
            raise DeadlineExceeded("deadline passed while the request waited in the queue")
        t0 = time.perf_counter()
        req = parse()
        t1 = time.perf_counter()
        pred = self.predictor.predict(req.cameras, req.return_confidence)
        grid, enc_ms = encode_timed(pred.labels, req.encoding)
        conf = encode(pred.confidence, req.encoding) if pred.confidence is not None else None
        timings = {"queue": waited * 1e3, "decode": (t1 - t0) * 1e3, **pred.timings, "encode": enc_ms}
        self._job_seconds = 0.8 * self._job_seconds + 0.2 * (time.perf_counter() - t0)
        self.metrics.inference.observe(pred.timings["inference"] / 1e3)
        for v in pred.views:
            if v.status != "present":
                self.metrics.missing.labels(v.name).inc()
            if v.status == "reconstructed":
                self.metrics.reconstructed.labels(v.name).inc()
        reply = Reply(req, new_request_id(req.request_id or request_id), pred, grid, conf, self.model_info, timings)
        for cb in self.on_reply:
            try:
                cb(reply)
            except Exception:  # publishing must never fail a request
                log.exception("reply listener failed")
        return reply

    # -- bookkeeping --------------------------------------------------------------------------------
    def record(self, ok: bool, seconds: float) -> None:
        with self._lock:
            self.requests += 1
            if not ok:
                self.errors += 1
            self.latencies.append(seconds)

    def health(self) -> dict:
        """Health snapshot (levels as ROS diagnostics: OK / WARN / ERROR)."""
        with self._lock:
            lat = np.array(self.latencies) if self.latencies else np.zeros(0)
            requests, errors, depth = self.requests, self.errors, self.inflight
        if not self.ready:
            level = "ERROR" if self.load_error else "WARN"
        elif depth >= self.settings.queue_size or (requests >= 20 and errors / requests > 0.2):
            level = "WARN"
        else:
            level = "OK"
        return {
            "level": level, "ready": self.ready, "instance": self.instance,
            "model": self.model_info.get("name", ""), "sha256": self.model_info.get("sha256", ""),
            "uptime_s": round(time.time() - self.started, 1), "requests": requests, "errors": errors,
            "queue_depth": depth,
            "latency_p50_ms": round(float(np.percentile(lat, 50)) * 1e3, 1) if lat.size else None,
            "latency_p99_ms": round(float(np.percentile(lat, 99)) * 1e3, 1) if lat.size else None,
        }
