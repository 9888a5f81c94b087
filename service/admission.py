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

from m2occ.service.engine import Engine
from m2occ.service.errors import rest_error_response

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
        length = dict(scope["headers"]).get(b"content-length")
        refusal = engine.refusal(int(length) if length is not None and length.isdigit() else None)
        ticket = None
        if refusal is None:
            ticket = engine.try_admit()  # the queue may have filled since (counted there)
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
