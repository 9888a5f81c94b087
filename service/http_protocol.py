"""The HTTP/1.1 connection protocol of the REST server: uvicorn's httptools protocol with bounded reads.

uvicorn closes idle keep-alive connections, but nothing bounds a connection that sends part of a
request and then waits (slowloris): each holds a file descriptor and a little memory for as long as
the client likes. This protocol adds, per connection:
* a **header timeout**: from the connection's start, and from the first byte of each further request,
  the request line and headers must be complete within ``header_timeout`` seconds, else the server
  answers 408 and closes the connection;
* a **body idle timeout** of the same length: while a request body is being received and the server is
  reading it, a gap of more than ``header_timeout`` seconds without a byte closes the connection too.
  The clock stops while uvicorn has paused reading because the application has not consumed what came
  (a request waiting for the model is not the client's fault), and once the response is complete.
The cap on open connections is uvicorn's own ``limit_concurrency`` (503 beyond it; ``--max-connections``).
It also takes the client's identity from its TLS certificate (mTLS, ``--tls-client-ca``): the subject's
common name, else its first DNS or URI subject-alternative name, into ``scope["state"]["client"]`` for
the allow-list (``m2occ.service.auth``) and the log lines.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

_408 = (b"HTTP/1.1 408 Request Timeout\r\ncontent-type: text/plain; charset=utf-8\r\ncontent-length: 33\r\n"
        b"connection: close\r\n\r\nrequest not received in time.\r\n\r\n")


def certificate_identity(cert: dict | None) -> str:
    """A peer certificate (``ssl.SSLSocket.getpeercert()``) -> its CN, else its first DNS/URI SAN, else ''."""
    if not cert:
        return ""
    for rdn in cert.get("subject", ()):
        for key, value in rdn:
            if key == "commonName" and value:
                return str(value)
    for kind, value in cert.get("subjectAltName", ()):
        if kind in ("DNS", "URI") and value:
            return str(value)
    return ""


def bounded_http_protocol(header_timeout: float, on_timeout: Callable[[str], None]) -> type[HttpToolsProtocol]:
    """An ``HttpToolsProtocol`` class with the timeouts above; ``on_timeout(phase)`` counts each closing
    ("headers" or "body")."""

    class BoundedHttpProtocol(HttpToolsProtocol):
        _read_timer: asyncio.TimerHandle | None = None
        _client_identity = ""

        def _arm(self, phase: str) -> None:
            self._disarm()
            self._read_timer = self.loop.call_later(header_timeout, self._expired, phase)

        def _disarm(self) -> None:
            if self._read_timer is not None:
                self._read_timer.cancel()
                self._read_timer = None

        def _expired(self, phase: str) -> None:
            self._read_timer = None
            if self.transport.is_closing():
                return
            if phase == "body":
                cycle = self.cycle
                if cycle is None or cycle.response_complete or not cycle.more_body:
                    return
                if self.flow.read_paused:  # the application is behind, not the client: wait for it
                    self._arm("body")
                    return
            on_timeout(phase)
            if phase == "headers" or (self.cycle is not None and not self.cycle.response_started):
                self.transport.write(_408)
            if self.cycle is not None:
                self.cycle.disconnected = True
                self.cycle.message_event.set()
            self.transport.close()

        def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
            super().connection_made(transport)
            ssl_object = transport.get_extra_info("ssl_object")
            if ssl_object is not None:
                self._client_identity = certificate_identity(ssl_object.getpeercert())
            self._arm("headers")

        def connection_lost(self, exc: Exception | None) -> None:
            self._disarm()
            super().connection_lost(exc)

        def on_message_begin(self) -> None:
            super().on_message_begin()
            self.scope["state"]["client"] = self._client_identity
            self._arm("headers")

        def on_headers_complete(self) -> None:
            self._disarm()
            super().on_headers_complete()
            headers = dict(self.headers)
            has_body = headers.get(b"content-length", b"0") not in (b"", b"0") or b"transfer-encoding" in headers
            if has_body and self.cycle is not None:
                self._arm("body")

        def on_body(self, body: bytes) -> None:
            super().on_body(body)
            if self._read_timer is not None:
                self._arm("body")

        def on_message_complete(self) -> None:
            self._disarm()
            super().on_message_complete()

    return BoundedHttpProtocol
