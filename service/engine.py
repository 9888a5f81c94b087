"""The data plane both front ends share: admission tickets, the two-stage pipeline, deadlines, counters.

Admission is decided before any work, once for every transport: ``refusal`` says on the request line and
headers alone whether a request is refused (too large, not ready, or ``queue_size`` running + waiting requests
already admitted; counted here), and ``try_admit`` hands out the ticket; the REST middleware and the gRPC
interceptor call them, so a refusal (429 / RESOURCE_EXHAUSTED with a Retry-After estimate) never reads or
parses a body and cannot starve the model. A ticket is held until its request's inference finishes. What
every transport also shares is written here once: the access line of an answered request (``run``) and the
error-report policy (``report``).

Pipeline of an admitted request (nothing runs on the asyncio loop that serves REST, gRPC and health):
1. *prepare*, on the prep pool: parse the body (JSON / protobuf / multipart / OIP tensors, ``m2occ.service.wire``),
   then decode the frame's images in parallel at the model's input size (``m2occ.service.decode``);
2. *infer*, on the single inference thread: the model (``m2occ.model.predictor``), then the grid encoding.
So decoding request B overlaps the inference of request A. A deadline that passes while a request
waits or runs gives ``DeadlineExceeded``; a request whose deadline passed before its inference
started is never run.
"""

from __future__ import annotations

import asyncio
import logging
import math
import os
import socket
import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
from PIL import Image

from m2occ.model.errors import M2OccError
from m2occ.model.predictor import CameraInput, CameraSet, Predictor
from m2occ.proto.codec import encode
from m2occ.proto.keys import as_chunk
from m2occ.proto.vocab import PRESENT, RECONSTRUCTED
from m2occ.service.decode import decode_all
from m2occ.service.errors import (
    Classified,
    DeadlineExceeded,
    NotReady,
    Overloaded,
    PayloadTooLarge,
    ServiceError,
    classify,
)
from m2occ.service.logs import ClientErrorLog
from m2occ.service.messages import ParsedRequest, Reply
from m2occ.service.metrics import Metrics
from m2occ.service.settings import Settings
from m2occ.service.tracing import write_request_spans

log = logging.getLogger("m2occ.service")


class Ticket:
    """One admitted request's place in the queue; ``release`` is idempotent."""

    def __init__(self, engine: Engine) -> None:
        self._engine = engine
        self._released = False
        self.submitted = False  # handed to the pipeline, which releases it when the inference ends

    def release(self, *_: object) -> None:
        if not self._released:
            self._released = True
            self._engine._release()

    def release_unless_submitted(self) -> None:
        if not self.submitted:
            self.release()


def _certificate_name(settings: Settings) -> str:
    """With Zenoh mTLS, the instance id defaults to the certificate's common name: the router's access control
    lets a certificate speak only as the instance it names (``m2occ zenoh-acl``)."""
    if not (settings.zenoh and settings.zenoh_tls_cert):
        return ""
    from m2occ.fleet.tls_check import common_name

    return common_name(settings.zenoh_tls_cert)


class Engine:
    def __init__(self, settings: Settings, metrics: Metrics | None = None) -> None:
        self.settings = settings
        self.metrics = metrics or Metrics()
        self.metrics.bind_ready(lambda: self.ready)
        self.client_errors = ClientErrorLog(log)  # refusals' log lines, rate-limited (metrics count them all)
        self.predictor: Predictor | None = None
        self.model_info: dict = {}
        self.ready = False
        self.load_error: str | None = None
        self.infer_pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="m2occ-infer")
        self.prep_pool = ThreadPoolExecutor(max_workers=max(1, min(settings.queue_size, 4)),
                                            thread_name_prefix="m2occ-prep")
        self.image_pool = ThreadPoolExecutor(max_workers=settings.decode_threads, thread_name_prefix="m2occ-decode")
        self._lock = threading.Lock()
        self.inflight = 0
        self.started = time.time()
        self.requests = 0
        self.errors = 0
        self.latencies: deque[float] = deque(maxlen=2048)
        self._job_seconds = 1.0  # running mean of one inference, for Retry-After
        # the instance id is a Zenoh key chunk (m2occ.proto.keys' rule)
        self.instance = as_chunk(settings.instance or _certificate_name(settings) or f"{socket.gethostname()}-{os.getpid()}")
        # Called in the inference thread after each successful reply; must not block (events.py enqueues).
        self.on_reply: list[Callable[[Reply], None]] = []
        self.tracer: Any = None  # an OpenTelemetry tracer when tracing is on (m2occ.service.tracing); None = off

    # -- lifecycle ----------------------------------------------------------------------------------
    def load(self) -> None:
        """Load the model and warm it up with one inference; then ``ready`` (runs in the inference thread)."""
        predictor = Predictor.load(self.settings.checkpoint, device=self.settings.device,
                                   runtime=self.settings.runtime, precision=self.settings.precision,
                                   cache_dir=self.settings.cache_dir,
                                   threads=self.settings.threads or None)
        log.info("runtime chosen", extra={"runtime": predictor.runtime.name, "precision": predictor.runtime.precision,
                                          "asked": f"{self.settings.runtime}/{self.settings.precision}"})
        # The warm-up checks the runtime end to end and pays its first-call costs before the instance is ready: with
        # one camera, the cheapest frame there is (the backbone's smallest batch), so that a big network is ready in
        # seconds, not in a full frame's time (42 s of OpenVINO for SurroundOcc's on 2 cores).
        grey = Image.new("RGB", (64, 36), (128, 128, 128))
        names = list(predictor.cfg.camera_names)
        warm = CameraSet([CameraInput(n, grey if i == len(names) - 1 else None) for i, n in enumerate(names)],
                         rig="nuscenes")
        t = time.perf_counter()
        predictor.predict(warm)
        self._job_seconds = time.perf_counter() - t
        self.predictor = predictor
        self.model_info = predictor.info()
        self.metrics.model_info.labels(self.model_info["name"], self.model_info["variant"], self.model_info["runtime"],
                                       self.model_info["precision"]).set(1)
        self.ready = True
        log.info("model ready", extra={"model": self.model_info["name"], "sha256": self.model_info["sha256"],
                                       "warmup_ms": round(self._job_seconds * 1e3, 1)})

    def lower_io_priority(self) -> None:
        """Start the inference thread, then add ``io_nice`` to the calling (event-loop) thread's niceness.

        Linux niceness is per thread and inherited by the threads a thread creates: the inference thread
        (and torch's intra-op pool, which it creates) keeps the normal priority, while the event loop and
        the parse/decode pools it creates later run below it. Under overload the scheduler then gives the
        inference worker its cores and the refusals what is left; with spare CPU nothing changes.
        Raising niceness needs no privilege; where the OS has no per-thread niceness it is skipped.
        """
        if not self.settings.io_nice:
            return
        self.infer_pool.submit(lambda: None).result()  # the pool's only thread now exists, at normal priority
        try:
            tid = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid) + self.settings.io_nice)
        except (AttributeError, OSError) as exc:
            log.warning("could not lower the I/O threads' priority", extra={"error": str(exc)})

    async def start_loading(self) -> None:
        loop = asyncio.get_running_loop()
        try:
            await loop.run_in_executor(self.infer_pool, self.load)
        except Exception as exc:  # a failed load keeps the service not-ready; the log says why
            self.load_error = str(exc)
            log.error("model load failed", extra={"error": str(exc)})

    def shutdown(self) -> None:
        for pool in (self.prep_pool, self.infer_pool, self.image_pool):
            pool.shutdown(wait=True)

    # -- admission ----------------------------------------------------------------------------------
    def not_ready_reason(self) -> str:
        if self.load_error is not None:
            return "the model failed to load"
        return "the server is shutting down" if self.predictor is not None else "the model is still loading"

    def _not_ready(self) -> NotReady | None:
        """``NotReady`` unless new work is accepted: the model is loaded and the server is not draining."""
        return NotReady(self.not_ready_reason()) if not self.ready or self.predictor is None else None

    def check_ready(self) -> None:
        """Raise ``_not_ready``'s refusal, if any."""
        refusal = self._not_ready()
        if refusal is not None:
            raise refusal

    def check_loaded(self) -> None:
        """``NotReady`` unless the model is loaded. For work admitted earlier: a drain lets it finish."""
        if self.predictor is None:
            raise NotReady(self.not_ready_reason())

    def retry_after_s(self) -> int:
        """Seconds until half the admitted requests have run (at least 1, HTTP's granularity).

        Not until the whole queue has drained: clients that obey it would then return to an empty
        queue and leave the model idle; at half, the queue refills before it runs dry.
        """
        return max(1, math.ceil(self._job_seconds * self.inflight / 2))

    def refusal(self, body_bytes: int | None = None) -> M2OccError | ServiceError | None:
        """What refuses a new inference request on its headers alone, or None: the one admission decision of
        REST, OIP and gRPC (counted here, once). ``body_bytes``: the declared body length, when known."""
        if body_bytes is not None and body_bytes > self.settings.max_body_bytes:
            self.metrics.reject("too_large")
            return PayloadTooLarge(f"body of {body_bytes} bytes is over the limit of {self.settings.max_body_bytes}",
                                   "body")
        return self._not_ready() or self._overloaded_now()

    def _overloaded_now(self) -> Overloaded | None:
        """``Overloaded`` (counted) when ``queue_size`` requests are already admitted, else None."""
        if self.inflight >= self.settings.queue_size:
            self.metrics.reject("overloaded")
            return self.overloaded()
        return None

    def try_admit(self) -> Ticket | None:
        """A ticket, or None when ``queue_size`` requests are already admitted (counted as a refusal)."""
        with self._lock:
            if self._overloaded_now() is not None:
                return None
            self.inflight += 1
            self.metrics.queue_depth.set(self.inflight)
        return Ticket(self)

    def admit(self, ready_checked: bool = False) -> Ticket:
        """``try_admit`` or ``Overloaded`` (for callers that admit per message, e.g. a gRPC stream).

        ``ready_checked``: readiness was decided on the call's headers, before a drain began (a unary
        gRPC call whose message arrives after SIGTERM is still served).
        """
        if not ready_checked:
            self.check_ready()
        ticket = self.try_admit()
        if ticket is None:
            raise self.overloaded()
        return ticket

    def overloaded(self) -> Overloaded:
        return Overloaded(f"{self.inflight} requests in flight (limit {self.settings.queue_size}); retry later",
                          self.retry_after_s())

    def _release(self) -> None:
        with self._lock:
            self.inflight -= 1
            self.metrics.queue_depth.set(self.inflight)

    # -- requests -----------------------------------------------------------------------------------
    async def run(self, ticket: Ticket, parse: Callable[[], ParsedRequest], request_id: str,
                  deadline_s: float | None, client: str = "") -> Reply:
        """Run an admitted request: ``parse`` + decode, then the model + encoding; honour the deadline (s from now).

        Admission decided readiness; a request admitted before a SIGTERM still runs during the drain. An answered
        request writes the one access line (``predicted``: request id, vehicle, ``client`` = the caller's mTLS
        identity, missing views) for every transport.
        """
        self.check_loaded()
        start = time.monotonic()
        loop = asyncio.get_running_loop()
        ticket.submitted = True
        trace = None
        if self.tracer is not None:  # the server span's context (the instrumentation made it current)
            from opentelemetry import context

            trace = context.get_current()

        async def pipeline() -> Reply:
            prepared = await loop.run_in_executor(self.prep_pool, self._prepare, parse)
            return await loop.run_in_executor(self.infer_pool, self._infer, prepared, request_id, start, deadline_s,
                                              trace)

        try:
            task = asyncio.ensure_future(pipeline())
        except RuntimeError:  # executor shut down
            ticket.release()
            raise NotReady("the server is shutting down") from None
        task.add_done_callback(ticket.release)
        if deadline_s is None:
            reply = await task
        else:
            try:
                reply = await asyncio.wait_for(asyncio.shield(task), timeout=max(0.0, deadline_s))
            except TimeoutError:
                self.metrics.reject("deadline")
                raise DeadlineExceeded(f"deadline of {deadline_s * 1e3:.0f} ms exceeded") from None
        log.info("predicted", extra={"request_id": reply.request_id, "vehicle_id": reply.request.vehicle_id,
                                      "client": client, "missing": reply.prediction.missing})
        return reply

    def report(self, exc: BaseException, route: str, request_id: str, client: str, grpc_status: bool = False
               ) -> Classified:
        """The one error-report policy of every transport: a server failure (5xx but 503 / 504) is logged with its
        traceback; a refusal (4xx, 503, 504) goes to the bounded-rate refusal log (``client_errors``), status as
        the transport names it (HTTP code, or the gRPC status with ``grpc_status``). Returns the classification."""
        c = classify(exc)
        if c.http >= 500 and c.http not in (503, 504):
            log.error("request failed", extra={"request_id": request_id, "route": route}, exc_info=exc)
        else:
            self.client_errors.refused(route, c.grpc.name if grpc_status else str(c.http), request_id=request_id,
                                       client=client, field=c.field, reason=c.message)
        return c

    def _prepare(self, parse: Callable[[], ParsedRequest]) -> tuple[ParsedRequest, CameraSet, list[float]]:
        """Parse the body and decode the images in parallel at the model's input size (prep pool).

        Returns the request, its cameras and the stage boundaries (``time.perf_counter``): start, parsed,
        decoded; the reply's timings and the trace's spans are both derived from them.
        """
        t0 = time.perf_counter()
        req = parse()
        t1 = time.perf_counter()
        todo = [c for c in req.cameras if c.data is not None]
        decoded = decode_all(self.image_pool, [(c.data, f"{c.field}.image") for c in todo],
                             self.settings.max_image_pixels, self.predictor.cfg.fit_size) if todo else []
        images = {id(c): d for c, d in zip(todo, decoded, strict=True)}
        cams = []
        for c in req.cameras:
            if c.pixels is not None:  # OIP: already at the model's input size, calibrated for it
                img, native = Image.fromarray(c.pixels), (c.pixels.shape[1], c.pixels.shape[0])
            elif id(c) in images:
                img, native = images[id(c)].image, images[id(c)].native_size
            else:
                img, native = None, None
            # The image is already resized to the network input: the calibration's image size must be
            # the encoded image's own (or the one the client named), never the resized one.
            width = c.width or (native[0] if native else None)
            height = c.height or (native[1] if native else None)
            cams.append(CameraInput(c.name, img, width, height, c.intrinsics, c.sensor2lidar, c.lidar2img))
        return req, CameraSet(cams, req.rig), [t0, t1, time.perf_counter()]

    def _infer(self, prepared: tuple[ParsedRequest, CameraSet, list[float]], request_id: str,
               start: float, deadline_s: float | None, trace: Any = None) -> Reply:
        req, cams, stamps = prepared
        waited = time.monotonic() - start
        if deadline_s is not None and waited > deadline_s:
            raise DeadlineExceeded("deadline passed while the request waited in the queue")
        t0 = time.perf_counter()  # the inference thread took it: the admission wait ends
        pred = self.predictor.predict(cams, req.return_confidence)
        t1 = time.perf_counter()
        grid = encode(pred.labels, req.encoding)
        conf = encode(pred.confidence, req.encoding) if pred.confidence is not None else None
        t2 = time.perf_counter()
        stamps += [t0, t1, t2]
        prep_ms = {"parse": (stamps[1] - stamps[0]) * 1e3, "decode": (stamps[2] - stamps[1]) * 1e3}
        timings = {"queue": waited * 1e3 - sum(prep_ms.values()), **prep_ms, **pred.timings, "encode": (t2 - t1) * 1e3}
        self._job_seconds = 0.8 * self._job_seconds + 0.2 * (t2 - t0)
        self.metrics.inference.observe(pred.timings["inference"] / 1e3)
        for v in pred.views:
            if v.status != PRESENT:
                self.metrics.missing.labels(v.name).inc()
            if v.status == RECONSTRUCTED:
                self.metrics.reconstructed.labels(v.name).inc()
        reply = Reply(req, req.request_id or request_id, pred, grid, conf, self.model_info, timings)
        if trace is not None and self.tracer is not None:
            reply.trace, reply.trace_id = trace, write_request_spans(self.tracer, trace, reply, stamps)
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
