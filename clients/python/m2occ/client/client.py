"""``Client`` (sync) and ``AsyncClient``: one API over REST (httpx) and gRPC (grpcio), decoding replies.

``Client("http://host:8080")`` talks REST (JSON bodies by default; ``rest_format="protobuf"`` or
``"multipart"``); ``Client(grpc="host:50051")`` talks gRPC; ``Client(grpc=["a:50051", "b:50051"])`` (or
``"a:50051,b:50051"``, or ``"dns:///m2occ-headless:50051"``, a name resolving to several pods) spreads its calls
over the instances with grpc-core's ``round_robin``, skipping those whose health check says NOT_SERVING.
``token`` adds the bearer token, ``tls_ca`` a CA bundle (PEM path) for https / TLS gRPC, ``cert`` + ``key`` (PEM paths) a client
certificate for servers that require one (mTLS, ``m2occ serve --tls-client-ca``), ``timeout`` (seconds)
is also sent as the request deadline. Errors are typed (``m2occ.client.errors``) with the server's message and field.

Retries (``retry=RetryPolicy(...)``, on by default; ``retry=None`` turns them off): an overloaded or
unavailable server (429 / 503 / connection refused; gRPC RESOURCE_EXHAUSTED / UNAVAILABLE) is asked
again with capped exponential backoff and full jitter, never sooner than the server's Retry-After.
REST retries run in the SDK (tenacity); gRPC retries run in grpc-core from the channel's service
config (``retryPolicy``), which honours the server's ``grpc-retry-pushback-ms`` the same way. Other
errors (bad input, auth, deadline) are raised at once. Once its attempts are spent a call raises the
last error.
"""

from __future__ import annotations

import json
import ssl
from dataclasses import dataclass, field
from functools import lru_cache

import grpc
import httpx
import numpy as np

from m2occ.client.errors import M2OccClientError, Unavailable, from_grpc, from_http
from m2occ.client.request import to_json
from m2occ.client.retry import DEFAULT_RETRY, RetryPolicy, async_retrying, grpc_channel_options, grpc_target, retrying
from m2occ.proto.codec import decode, grid_from_json
from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.v1 import occupancy_pb2_grpc as pb_grpc
from m2occ.proto.vocab import ENCODING_FROM_PB, STATUS_FROM_PB

PROTOBUF = "application/x-protobuf"


@dataclass
class Result:
    labels: np.ndarray  # uint8 [X, Y, Z]
    views: dict[str, str]  # camera -> present | missing | reconstructed
    classes: list[str]
    pc_range: list[float]
    voxel_size: list[float]
    model: dict
    timing_ms: dict[str, float]
    request_id: str
    encoding: str
    payload_bytes: int
    confidence: np.ndarray | None = None
    raw: dict = field(default_factory=dict)

    @property
    def missing(self) -> list[str]:
        return [k for k, v in self.views.items() if v != "present"]


def result_from_json(d: dict) -> Result:
    g = d["grid"]
    labels = grid_from_json(g)
    conf = grid_from_json(d["confidence"]) if d.get("confidence") else None
    return Result(labels, {v["name"]: v["status"] for v in d["views"]}, d["classes"], g["pc_range"], g["voxel_size"],
                  d["model"], d["timing_ms"], d["request_id"], g["encoding"], _b64_bytes(g["data"]), conf, d)


def _b64_bytes(text: str) -> int:
    """The decoded size of padded base64 (the payload's bytes, without decoding it twice)."""
    return len(text) * 3 // 4 - text[-2:].count("=")


def result_from_proto(r: pb.PredictResponse) -> Result:
    g = r.grid
    labels = decode(g.data, list(g.shape), ENCODING_FROM_PB[g.encoding])
    conf = decode(r.confidence.data, list(r.confidence.shape), ENCODING_FROM_PB[r.confidence.encoding]) if r.HasField(
        "confidence") else None
    model = {"name": r.model.name, "sha256": r.model.sha256, "variant": r.model.variant, "config": r.model.config}
    return Result(labels, {v.name: STATUS_FROM_PB.get(v.status, "unknown") for v in r.views}, list(r.classes),
                  list(g.pc_range), list(g.voxel_size), model, dict(r.timing_ms), r.request_id,
                  ENCODING_FROM_PB[g.encoding], len(g.data), conf)


def _multipart(req: pb.PredictRequest) -> tuple[dict, list]:
    body = to_json(req)
    files = []
    for cam in body["cameras"]:
        cam["image"] = None
    for c in req.cameras:
        if c.image:
            files.append((c.name, (c.name + ".img", c.image, "application/octet-stream")))
    return {"request": json.dumps(body)}, files


def _http_error(resp: httpx.Response) -> M2OccClientError:
    try:
        body = resp.json()
    except (json.JSONDecodeError, ValueError):
        body = None
    return from_http(resp.status_code, body, dict(resp.headers))


def trace_context() -> dict[str, str]:
    """The caller's current OpenTelemetry span as W3C ``traceparent`` (+ ``tracestate``), sent with each call so
    the service's spans join the caller's trace. Empty without an active span, or without ``opentelemetry-api``
    installed (the SDK does not require it: ``pip install m2occ-client[tracing]``)."""
    propagate = _propagate()
    if propagate is None:
        return {}
    carrier: dict[str, str] = {}
    propagate.inject(carrier)
    return carrier


@lru_cache(maxsize=1)
def _propagate():
    """``opentelemetry.propagate``, or None without it (looked up once, not at every call)."""
    try:
        from opentelemetry import propagate
    except ImportError:
        return None
    return propagate


class _Base:
    def __init__(self, url: str | None = None, grpc: str | list[str] | None = None, token: str | None = None,
                 timeout: float = 30.0, tls_ca: str | None = None, rest_format: str = "json",
                 retry: RetryPolicy | None = DEFAULT_RETRY, cert: str | None = None, key: str | None = None) -> None:
        if (url is None) == (grpc is None):
            raise ValueError("give exactly one of url (REST) or grpc (host:port)")
        if (cert is None) != (key is None):
            raise ValueError("cert and key go together (the client certificate and its private key, PEM)")
        if rest_format not in ("json", "protobuf", "multipart"):
            raise ValueError("rest_format must be json, protobuf or multipart")
        self.url = url.rstrip("/") if url else None
        # several targets (or a name resolving to several): grpc-core's round robin over the healthy ones
        self.grpc_target, self._balanced = grpc_target(grpc) if grpc is not None else (None, False)
        self.token = token
        self.timeout = timeout
        self.tls_ca = tls_ca
        self.cert, self.key = cert, key
        self.rest_format = rest_format
        self.retry = retry

    def _headers(self, request_id: str = "") -> dict:
        h = {"x-deadline-ms": str(int(self.timeout * 1000)), **trace_context()}
        if self.token:
            h["authorization"] = f"Bearer {self.token}"
        if request_id:  # the request's own id names it in the server's logs and errors (else the server makes one)
            h["x-request-id"] = request_id
        return h

    def _metadata(self, request_id: str = "") -> tuple:
        auth = (("authorization", f"Bearer {self.token}"),) if self.token else ()
        rid = (("x-request-id", request_id),) if request_id else ()
        return auth + rid + tuple(trace_context().items())

    def _rest_kwargs(self, req: pb.PredictRequest) -> dict:
        headers = self._headers(req.request_id)
        if self.rest_format == "protobuf":
            headers.update({"content-type": PROTOBUF, "accept": PROTOBUF})
            return {"content": req.SerializeToString(), "headers": headers}
        if self.rest_format == "multipart":
            data, files = _multipart(req)
            return {"data": data, "files": files, "headers": headers}
        return {"json": to_json(req), "headers": headers}

    def _rest_result(self, resp: httpx.Response) -> Result:
        if resp.status_code != 200:
            raise _http_error(resp)
        if resp.headers.get("content-type", "").startswith(PROTOBUF):
            msg = pb.PredictResponse()
            msg.ParseFromString(resp.content)
            return result_from_proto(msg)
        return result_from_json(resp.json())

    def _verify(self) -> ssl.SSLContext | bool:
        if not (self.tls_ca or self.cert):
            return True
        ctx = ssl.create_default_context(cafile=self.tls_ca)
        if self.cert:
            ctx.load_cert_chain(self.cert, self.key)
        return ctx

    def _open_channel(self, api) -> None:
        """A gRPC channel and stub with ``api`` = ``grpc`` (sync) or ``grpc.aio``; TLS with ``tls_ca`` or ``cert``."""
        self._channel = None
        if not self.grpc_target:
            return
        opts = [("grpc.max_receive_message_length", 64 * 1024 * 1024),
                *grpc_channel_options(self.retry, self._balanced)]
        if self.tls_ca is not None or self.cert is not None:
            def read(path: str | None) -> bytes | None:
                if path is None:
                    return None
                with open(path, "rb") as f:
                    return f.read()

            creds = grpc.ssl_channel_credentials(root_certificates=read(self.tls_ca), private_key=read(self.key),
                                                 certificate_chain=read(self.cert))
            self._channel = api.secure_channel(self.grpc_target, creds, options=opts)
        else:
            self._channel = api.insecure_channel(self.grpc_target, options=opts)
        self._stub = pb_grpc.OccupancyServiceStub(self._channel)


class Client(_Base):
    """Synchronous client. Use as a context manager or call ``close()``."""

    def __init__(self, url: str | None = None, **kw) -> None:
        super().__init__(url, **kw)
        self._http = httpx.Client(timeout=self.timeout + 5, verify=self._verify()) if self.url else None
        self._open_channel(grpc)

    def predict(self, req: pb.PredictRequest) -> Result:
        if self._http is not None:
            kwargs = self._rest_kwargs(req)
            for attempt in retrying(self.retry):
                with attempt:
                    try:
                        resp = self._http.post(self.url + "/v1/occupancy", **kwargs)
                    except httpx.TransportError as exc:
                        raise Unavailable(f"cannot reach {self.url}: {exc}") from None
                    return self._rest_result(resp)
        try:
            return result_from_proto(self._stub.Predict(req, timeout=self.timeout, metadata=self._metadata(req.request_id)))
        except grpc.RpcError as exc:
            raise from_grpc(exc) from None

    def predict_stream(self, reqs) -> list[Result]:
        if self._channel is None:
            return [self.predict(r) for r in reqs]
        try:
            return [result_from_proto(r) for r in self._stub.PredictStream(iter(reqs), timeout=self.timeout * 10,
                                                                            metadata=self._metadata())]
        except grpc.RpcError as exc:
            raise from_grpc(exc) from None

    def model_info(self) -> dict:
        if self._http is not None:
            resp = self._http.get(self.url + "/v1/model", headers=self._headers())
            if resp.status_code != 200:
                raise _http_error(resp)
            return resp.json()
        try:
            m = self._stub.GetModelInfo(pb.GetModelInfoRequest(), timeout=self.timeout, metadata=self._metadata())
        except grpc.RpcError as exc:
            raise from_grpc(exc) from None
        return {"name": m.name, "sha256": m.sha256, "variant": m.variant, "config": m.config,
                "classes": list(m.classes), "camera_names": list(m.camera_names), "grid_shape": list(m.grid_shape)}

    def close(self) -> None:
        if self._http is not None:
            self._http.close()
        if self._channel is not None:
            self._channel.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class AsyncClient(_Base):
    """asyncio client (httpx.AsyncClient / grpc.aio). Use ``async with``."""

    def __init__(self, url: str | None = None, **kw) -> None:
        super().__init__(url, **kw)
        self._http = httpx.AsyncClient(timeout=self.timeout + 5, verify=self._verify()) if self.url else None
        self._open_channel(grpc.aio)

    async def predict(self, req: pb.PredictRequest) -> Result:
        if self._http is not None:
            kwargs = self._rest_kwargs(req)
            async for attempt in async_retrying(self.retry):
                with attempt:
                    try:
                        resp = await self._http.post(self.url + "/v1/occupancy", **kwargs)
                    except httpx.TransportError as exc:
                        raise Unavailable(f"cannot reach {self.url}: {exc}") from None
                    return self._rest_result(resp)
        try:
            return result_from_proto(await self._stub.Predict(req, timeout=self.timeout, metadata=self._metadata(req.request_id)))
        except grpc.aio.AioRpcError as exc:
            raise from_grpc(exc) from None

    async def close(self) -> None:
        if self._http is not None:
            await self._http.aclose()
        if self._channel is not None:
            await self._channel.close()

    async def __aenter__(self) -> AsyncClient:
        return self

    async def __aexit__(self, *exc) -> None:
        await self.close()
