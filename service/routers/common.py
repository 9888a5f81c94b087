"""What the routers share: reading a size-limited body, the deadline header, documented error responses."""

from __future__ import annotations

from fastapi import Request

from m2occ.service.engine import Engine, Ticket
from m2occ.service.errors import BadRequest, PayloadTooLarge
from m2occ.service.schemas import ErrorJSON, OIPError


def engine_of(request: Request) -> Engine:
    return request.app.state.engine


def ticket_of(request: Request) -> Ticket:
    ticket = getattr(request.state, "ticket", None)
    assert ticket is not None, "inference routes run behind AdmissionMiddleware"
    return ticket


async def read_body(request: Request, limit: int, route: str) -> bytes:
    """The whole body, refused (413) as soon as it passes ``limit`` bytes (chunked bodies included)."""
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise PayloadTooLarge(f"body is over the limit of {limit} bytes", "body")
        chunks.append(chunk)
    engine_of(request).metrics.body_bytes.labels(route).inc(size)
    return b"".join(chunks)


def deadline_s(value: str | None) -> float | None:
    """``X-Deadline-Ms`` -> seconds (None = no deadline)."""
    if value is None or value == "":
        return None
    try:
        ms = float(value)
    except ValueError:
        raise BadRequest("x-deadline-ms must be a number of milliseconds", "x-deadline-ms") from None
    if not ms > 0 or ms != ms or ms == float("inf"):
        raise BadRequest("x-deadline-ms must be a positive, finite number", "x-deadline-ms")
    return ms / 1e3


_REASONS = {
    400: "malformed body or header", 401: "missing or wrong bearer token", 404: "unknown model or version",
    413: "body over the size limit", 415: "unsupported content type", 422: "invalid input (the field is named)",
    429: "overloaded: retry after Retry-After seconds", 503: "not ready (loading) or shutting down",
    504: "deadline exceeded",
}
_RETRY_AFTER = {"Retry-After": {"description": "seconds to wait before retrying", "schema": {"type": "integer"}}}


def error_responses(*codes: int, oip: bool = False) -> dict:
    """OpenAPI ``responses`` for these error codes, with the body schema the route really sends."""
    model = OIPError if oip else ErrorJSON
    out: dict = {}
    for c in codes:
        out[c] = {"model": model, "description": _REASONS[c]}
        if c == 429:
            out[c]["headers"] = _RETRY_AFTER
    return out
