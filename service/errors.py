"""Service errors and their one mapping to HTTP status codes and gRPC status codes.

Every error a request can cause ends here: typed model errors (``m2occ.model.errors``), codec errors and
the service's own (overload, deadline, auth, size, content type, readiness, not found). ``classify``
gives (HTTP status, gRPC code, field, message); the REST exception handlers (``m2occ.service.app``) and the
gRPC error interceptor (``m2occ.service.grpc_server``) both call it, so the two never disagree. Bodies:
``error_body`` for /v1 (``{"error": {"code", "field", "message"}, "request_id"}``) and ``oip_error_body``
for /v2 (``{"error": "<message>"}``, as the Open Inference Protocol specifies).
"""

from __future__ import annotations

from dataclasses import dataclass

import grpc

from m2occ.model.errors import CalibrationError, CheckpointError, DataError, InputError, M2OccError
from m2occ.proto.codec import CodecError


class ServiceError(Exception):
    field = ""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.field = field


class BadRequest(ServiceError):
    """The body cannot be parsed at all (malformed JSON, protobuf or multipart)."""


class Unauthorized(ServiceError):
    pass


class Forbidden(ServiceError):
    """An authenticated client (mTLS) that is not on the allow-list."""


class PayloadTooLarge(ServiceError):
    pass


class UnsupportedMediaType(ServiceError):
    pass


class NotReady(ServiceError):
    pass


class Overloaded(ServiceError):
    def __init__(self, message: str, retry_after_s: int) -> None:
        super().__init__(message, "")
        self.retry_after_s = retry_after_s


class DeadlineExceeded(ServiceError):
    pass


class NotFound(ServiceError):
    """An unknown model or model version (the OIP routes)."""


@dataclass(frozen=True)
class Classified:
    http: int
    grpc: grpc.StatusCode
    code: str
    field: str
    message: str


def classify(exc: BaseException) -> Classified:
    if isinstance(exc, (InputError, CalibrationError)):
        return Classified(422, grpc.StatusCode.INVALID_ARGUMENT, "invalid_argument", exc.field, exc.message)
    if isinstance(exc, CodecError):
        return Classified(422, grpc.StatusCode.INVALID_ARGUMENT, "invalid_argument", "encoding", str(exc))
    if isinstance(exc, BadRequest):
        return Classified(400, grpc.StatusCode.INVALID_ARGUMENT, "bad_request", exc.field, exc.message)
    if isinstance(exc, Unauthorized):
        return Classified(401, grpc.StatusCode.UNAUTHENTICATED, "unauthenticated", exc.field, exc.message)
    if isinstance(exc, Forbidden):
        return Classified(403, grpc.StatusCode.PERMISSION_DENIED, "permission_denied", exc.field, exc.message)
    if isinstance(exc, PayloadTooLarge):
        return Classified(413, grpc.StatusCode.RESOURCE_EXHAUSTED, "payload_too_large", exc.field, exc.message)
    if isinstance(exc, UnsupportedMediaType):
        return Classified(415, grpc.StatusCode.INVALID_ARGUMENT, "unsupported_media_type", "content-type",
                          exc.message)
    if isinstance(exc, Overloaded):
        return Classified(429, grpc.StatusCode.RESOURCE_EXHAUSTED, "overloaded", "", exc.message)
    if isinstance(exc, DeadlineExceeded):
        return Classified(504, grpc.StatusCode.DEADLINE_EXCEEDED, "deadline_exceeded", "", exc.message)
    if isinstance(exc, NotReady):
        return Classified(503, grpc.StatusCode.UNAVAILABLE, "not_ready", "", exc.message)
    if isinstance(exc, NotFound):
        return Classified(404, grpc.StatusCode.NOT_FOUND, "not_found", exc.field, exc.message)
    if isinstance(exc, (CheckpointError, DataError, M2OccError)):
        return Classified(500, grpc.StatusCode.INTERNAL, "internal", exc.field, exc.message)
    return Classified(500, grpc.StatusCode.INTERNAL, "internal", "", "internal error (see the server log)")


def error_body(c: Classified, request_id: str) -> dict:
    return {"error": {"code": c.code, "field": c.field, "message": c.message}, "request_id": request_id}


def oip_error_body(c: Classified) -> dict:
    return {"error": f"{c.field}: {c.message}" if c.field else c.message}


def rest_error_response(exc: BaseException, path: str, request_id: str):
    """The REST response of an error: OIP's ``{"error": ...}`` under /v2, ours elsewhere; Retry-After on 429."""
    from starlette.responses import JSONResponse

    c = classify(exc)
    headers = {"x-request-id": request_id} if request_id else {}
    wait = retry_after_s(exc)
    if c.http == 429 and wait is not None:
        headers["retry-after"] = str(wait)
    if c.http == 401:
        headers["www-authenticate"] = "Bearer"
    body = oip_error_body(c) if path.startswith("/v2") else error_body(c, request_id)
    return JSONResponse(body, status_code=c.http, headers=headers)


def retry_after_s(exc: BaseException) -> int | None:
    """Seconds a client should wait before retrying (429s carry the engine's estimate)."""
    return getattr(exc, "retry_after_s", None)
