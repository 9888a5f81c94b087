"""Typed SDK errors carrying the server's message, the offending field and the request id."""

from __future__ import annotations


class M2OccClientError(Exception):
    def __init__(self, message: str, status: int | str = 0, field: str = "", request_id: str = "") -> None:
        super().__init__(f"{field}: {message}" if field else message)
        self.message = message
        self.status = status
        self.field = field
        self.request_id = request_id


class InvalidArgument(M2OccClientError):
    """400 / 413 / 415 / 422 or INVALID_ARGUMENT: the request is wrong; ``field`` says where."""


class Unauthenticated(M2OccClientError):
    pass


class PermissionDenied(M2OccClientError):
    """403 / PERMISSION_DENIED: the client's certificate identity is not on the server's allow-list."""


class Overloaded(M2OccClientError):
    """429 / RESOURCE_EXHAUSTED: retry after ``retry_after_s``."""

    def __init__(self, message: str, status: int | str = 429, field: str = "", request_id: str = "",
                 retry_after_s: float = 1.0) -> None:
        super().__init__(message, status, field, request_id)
        self.retry_after_s = retry_after_s


class DeadlineExceeded(M2OccClientError):
    pass


class Unavailable(M2OccClientError):
    """503 / UNAVAILABLE: not ready yet, shutting down, or not reachable; 502 from a balancer in front (the
    instance it sent the request to died or closed the connection before answering)."""

    def __init__(self, message: str, status: int | str = 503, field: str = "", request_id: str = "",
                 retry_after_s: float = 0.0) -> None:
        super().__init__(message, status, field, request_id)
        self.retry_after_s = retry_after_s


def _seconds(value: str | None, default: float) -> float:
    """A Retry-After / pushback value in seconds; ``default`` when absent or not a number."""
    try:
        v = float(value) if value is not None else default
    except ValueError:
        return default
    return v if v >= 0 and v == v else default


def from_http(status: int, body: dict | None, headers: dict) -> M2OccClientError:
    err = (body or {}).get("error", {}) if isinstance(body, dict) else {}
    msg = err.get("message") or f"HTTP {status}"
    field = err.get("field", "")
    rid = (body or {}).get("request_id", "") if isinstance(body, dict) else ""
    if status == 429:
        return Overloaded(msg, status, field, rid, _seconds(headers.get("retry-after"), 1.0))
    if status == 401:
        return Unauthenticated(msg, status, field, rid)
    if status == 403:
        return PermissionDenied(msg, status, field, rid)
    if status == 504:
        return DeadlineExceeded(msg, status, field, rid)
    if status in (502, 503):  # 502: a balancer's instance was lost mid-request; a predict is safe to repeat
        return Unavailable(msg, status, field, rid, _seconds(headers.get("retry-after"), 0.0))
    if 400 <= status < 500:
        return InvalidArgument(msg, status, field, rid)
    return M2OccClientError(msg, status, field, rid)


def from_grpc(exc) -> M2OccClientError:
    import grpc

    code = exc.code()
    details = exc.details() or ""
    md = dict(exc.trailing_metadata() or ())
    field = md.get("m2occ-field", "")
    msg = details[len(field) + 2:] if field and details.startswith(field + ": ") else details
    rid = md.get("x-request-id", "")
    if code == grpc.StatusCode.RESOURCE_EXHAUSTED:
        return Overloaded(msg, code.name, field, rid, _seconds(md.get("retry-after"), 1.0))
    if code == grpc.StatusCode.UNAUTHENTICATED:
        return Unauthenticated(msg, code.name, field, rid)
    if code == grpc.StatusCode.PERMISSION_DENIED:
        return PermissionDenied(msg, code.name, field, rid)
    if code == grpc.StatusCode.DEADLINE_EXCEEDED:
        return DeadlineExceeded(msg, code.name, field, rid)
    if code == grpc.StatusCode.UNAVAILABLE:
        return Unavailable(msg, code.name, field, rid)
    if code == grpc.StatusCode.INVALID_ARGUMENT:
        return InvalidArgument(msg, code.name, field, rid)
    return M2OccClientError(msg, code.name, field, rid)
