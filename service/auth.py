"""Bearer-token authentication, written once: a FastAPI dependency (REST) and a gRPC interceptor.

With ``auth_token`` set, inference and model-info calls need ``Authorization: Bearer <token>``
(gRPC: the ``authorization`` metadata). Probes, health, metrics and the OIP live/ready/metadata
calls stay open, so orchestrators and load balancers need no secret. The comparison is constant-time.
"""

from __future__ import annotations

import hmac

import grpc
from fastapi import Request

from service.errors import Unauthorized

# gRPC methods that need the token (the others: health, reflection, OIP live/ready/metadata, stay open).
PROTECTED_GRPC = frozenset({
    "/m2occ.v1.OccupancyService/Predict",
    "/m2occ.v1.OccupancyService/PredictStream",
    "/m2occ.v1.OccupancyService/GetModelInfo",
    "/inference.GRPCInferenceService/ModelInfer",
})


def check_token(expected: str | None, authorization: str | None) -> None:
    """Raise ``Unauthorized`` unless ``authorization`` is "Bearer <expected>" (no token configured = open)."""
    if not expected:
        return
    given = ""
    if authorization and authorization.lower().startswith("bearer "):
        given = authorization[7:].strip()
    if not hmac.compare_digest(given.encode(), expected.encode()):
        raise Unauthorized("missing or wrong bearer token", "authorization")


def require_token(request: Request) -> None:
    """FastAPI dependency of the protected routers."""
    check_token(request.app.state.engine.settings.auth_token, request.headers.get("authorization"))


class AuthInterceptor(grpc.aio.ServerInterceptor):
    """Refuses protected methods without the token before their handler runs (the error interceptor maps it)."""

    def __init__(self, token: str | None) -> None:
        self.token = token

    async def intercept_service(self, continuation, details: grpc.HandlerCallDetails):
        handler = await continuation(details)
        if not self.token or handler is None or details.method not in PROTECTED_GRPC:
            return handler
        md = dict(details.invocation_metadata or ())
        try:
            check_token(self.token, md.get("authorization"))
        except Unauthorized as exc:
            from service.grpc_server import raising_handler

            return raising_handler(handler, exc)
        return handler
