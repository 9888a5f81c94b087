"""Who may call, written once per transport: bearer tokens and the client-certificate allow-list.

With ``auth_token`` set, inference and model-info calls need ``Authorization: Bearer <token>``
(gRPC: the ``authorization`` metadata). Probes, health, metrics and the OIP live/ready/metadata
calls stay open, so orchestrators and load balancers need no secret. The comparison is constant-time.

With ``tls_client_ca`` the TLS handshake itself refuses a client without a certificate signed by that CA
(or with an expired one); the certificate's identity (CN, else the first DNS/URI SAN) names the client
in the logs. ``allowed_clients`` then limits which identities may call anything at all: others get
403 / PERMISSION_DENIED (``Forbidden``). REST: ``ClientAllowList`` (an ASGI middleware reading the
identity ``m2occ.service.http_protocol`` put in the scope); gRPC: ``AuthInterceptor`` (from the call's auth
context).
"""

from __future__ import annotations

import hmac

import grpc
from fastapi import Request
from starlette.types import ASGIApp, Receive, Scope, Send

from m2occ.service.errors import Forbidden, Unauthorized, rest_error_response
from m2occ.service.grpc_plumbing import behaviour, raising_handler, rebuild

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


def check_client(allowed: list[str], identity: str) -> None:
    """Raise ``Forbidden`` unless ``identity`` is on the ``allowed`` list (an empty list allows everyone)."""
    if allowed and identity not in allowed:
        raise Forbidden(f"client {identity or '(no certificate identity)'} is not allowed", "client_certificate")


def grpc_client_identity(context: grpc.aio.ServicerContext) -> str:
    """The verified client certificate's CN, else its first SAN, from a gRPC call's auth context ('' if none)."""
    auth = context.auth_context() or {}
    for key in ("x509_common_name", "x509_subject_alternative_name"):
        values = auth.get(key) or []
        if values:
            return values[0].decode("utf-8", "replace")
    return ""


class ClientAllowList:
    """REST: every request of a client not on ``allowed`` is 403 (ASGI middleware, before admission)."""

    def __init__(self, app: ASGIApp, allowed: list[str]) -> None:
        self.app = app
        self.allowed = allowed

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and self.allowed:
            state = scope.get("state", {})
            try:
                check_client(self.allowed, state.get("client", ""))
            except Forbidden as exc:
                await rest_error_response(exc, scope["path"], state.get("request_id", ""))(scope, receive, send)
                return
        await self.app(scope, receive, send)


class AuthInterceptor(grpc.aio.ServerInterceptor):
    """Refuses protected methods without the token before their handler runs, and (with an allow-list) every
    method of a client certificate not on it; the error interceptor maps both."""

    def __init__(self, token: str | None, allowed_clients: list[str] | None = None) -> None:
        self.token = token
        self.allowed = list(allowed_clients or [])

    async def intercept_service(self, continuation, details: grpc.HandlerCallDetails):
        handler = await continuation(details)
        if handler is None:
            return handler
        if self.token and details.method in PROTECTED_GRPC:
            md = dict(details.invocation_metadata or ())
            try:
                check_token(self.token, md.get("authorization"))
            except Unauthorized as exc:
                return raising_handler(handler, exc)
        if not self.allowed:
            return handler
        # The certificate is known only to the call's context, so the check runs as the call starts.
        inner, allowed = behaviour(handler), self.allowed
        if handler.response_streaming:
            async def guarded_stream(request, context):
                check_client(allowed, grpc_client_identity(context))
                async for item in inner(request, context):
                    yield item

            return rebuild(handler, guarded_stream)

        async def guarded(request, context):
            check_client(allowed, grpc_client_identity(context))
            return await inner(request, context)

        return rebuild(handler, guarded)
