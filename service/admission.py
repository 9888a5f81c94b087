"""REST admission before any body is read: a pure ASGI middleware on the inference routes.

On ``POST /v1/occupancy`` and ``POST /v2/models/m2occ[/versions/V]/infer`` it decides from the request
line and headers alone: a ``Content-Length`` over ``max_body_bytes`` is 413, a model not ready yet 503,
a full queue 429 with ``Retry-After`` — each answered at once, without receiving or parsing the body
(so an overloaded server spends well under a millisecond per refusal and the inference worker keeps
its CPU). Otherwise the request gets an engine ticket (``scope["state"]["ticket"]``), held until its
inference ends. Bodies without Content-Length (chunked) are limited while being read (``read_body``).
"""

from __future__ import annotations

import re

from starlette.types import ASGIApp, Receive, Scope, Send

from service.engine import Engine
from service.errors import PayloadTooLarge, rest_error_response

ADMITTED_PATHS = re.compile(r"^(/v1/occupancy|/v2/models/[^/]+(/versions/[^/]+)?/infer)$")


class AdmissionMiddleware:
    def __init__(self, app: ASGIApp, engine: Engine) -> None:
        self.app = app
        self.engine = engine

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] != "POST" or not ADMITTED_PATHS.match(scope["path"]):
            await self.app(scope, receive, send)
            return
        engine = self.engine
        refusal: BaseException | None = None
        length = dict(scope["headers"]).get(b"content-length")
        if length is not None and length.isdigit() and int(length) > engine.settings.max_body_bytes:
            refusal = PayloadTooLarge(f"body of {int(length)} bytes is over the limit of "
                                      f"{engine.settings.max_body_bytes}", "body")
            engine.metrics.rejected.labels("too_large").inc()
        elif not engine.ready:
            try:
                engine.check_ready()
            except Exception as exc:  # NotReady
                refusal = exc
        ticket = None
        if refusal is None:
            ticket = engine.try_admit()
            if ticket is None:
                refusal = engine.overloaded()
        if refusal is not None:
            response = rest_error_response(refusal, scope["path"], scope.get("state", {}).get("request_id", ""))
            await response(scope, receive, send)
            return
        scope.setdefault("state", {})["ticket"] = ticket
        try:
            await self.app(scope, receive, send)
        finally:
            ticket.release_unless_submitted()
