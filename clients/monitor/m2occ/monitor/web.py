"""The monitor's HTTP side (stdlib only): ``/`` the page (no CDN, works offline), ``/api/fleet`` the aggregate
as JSON (``?limit=N``: the N worst vehicles only), ``/metrics`` the same in the Prometheus text format (frames and
missing cameras per vehicle, lost frames per publishing instance, recovered, duplicates, rejections by reason;
written by prometheus_client), ``/readyz`` 200 or 503 with the reason (``ready``), ``/events`` server-sent
events pushing the aggregate whenever it changes (at most every 0.25 s, at least every 2 s), with the
``PAGE_VEHICLES`` worst vehicles and the count of every level: a page cannot show a fleet of thousands, and the
stream must not cost the monitor a full snapshot four times a second. The page passes its own query string to
``/events`` (``/?max_s=3``, ``/?limit=50``)."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from urllib.parse import parse_qs, urlparse

from m2occ.monitor.aggregate import FleetState

_PAGE = resources.files("m2occ.monitor").joinpath("index.html").read_bytes()
PAGE_VEHICLES = 200  # vehicles the page's stream carries by default, the worst first


def _limit(query: dict, default: int | None) -> int | None:
    try:
        return int(query["limit"][0]) if "limit" in query else default
    except ValueError:
        return default


def make_server(state: FleetState, host: str = "127.0.0.1", port: int = 8090,
                problem: Callable[[], str | None] = lambda: None,
                extra_metrics: Callable[[], list] = lambda: []) -> ThreadingHTTPServer:
    """``problem``: why the monitor is not ready (None: ready), for ``/readyz``; ``extra_metrics``: metric
    families of the feed (its ingest restarts) served with the aggregate's."""
    stop = threading.Event()

    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args) -> None:  # quiet
            pass

        def _send(self, code: int, ctype: str, body: bytes) -> None:
            self.send_response(code)
            self.send_header("content-type", ctype)
            self.send_header("content-length", str(len(body)))
            self.send_header("cache-control", "no-store")
            self.end_headers()
            self.wfile.write(body)

        def do_GET(self) -> None:
            path = self.path.split("?")[0]
            query = parse_qs(urlparse(self.path).query)
            if path in ("/", "/index.html"):
                self._send(200, "text/html; charset=utf-8", _PAGE)
            elif path == "/api/fleet":
                self._send(200, "application/json", json.dumps(state.snapshot(limit=_limit(query, None))).encode())
            elif path == "/metrics":
                self._send(200, "text/plain; version=0.0.4; charset=utf-8",
                           state.metrics_text(extra_metrics()).encode())
            elif path == "/readyz":
                why = problem()
                self._send(503 if why else 200, "application/json",
                           json.dumps({"ready": why is None, "problem": why}).encode())
            elif path == "/events":
                # ?max_s=N ends the stream after N s (with a long retry): for headless browsers that wait for
                # the network to go idle, and for proxies that dislike endless responses.
                max_s = float(query.get("max_s", ["0"])[0] or 0)
                limit = _limit(query, PAGE_VEHICLES)
                self.send_response(200)
                self.send_header("content-type", "text/event-stream")
                self.send_header("cache-control", "no-store")
                self.end_headers()
                seen, last_sent, opened = -1, 0.0, time.time()
                try:
                    self.wfile.write(b"retry: %d\n\n" % (60000 if max_s else 2000))
                    while not stop.is_set() and not (max_s and time.time() - opened > max_s):
                        now = time.time()
                        if state.version != seen or now - last_sent > 2.0:
                            seen = state.version
                            last_sent = now
                            self.wfile.write(b"data: " + json.dumps(state.snapshot(limit=limit)).encode() + b"\n\n")
                            self.wfile.flush()
                        time.sleep(0.25)
                except (BrokenPipeError, ConnectionResetError):
                    return
            else:
                self._send(404, "application/json", b'{"error": "not found"}')

    server = ThreadingHTTPServer((host, port), Handler)
    server.daemon_threads = True
    original = server.shutdown

    def shutdown() -> None:
        stop.set()
        original()

    server.shutdown = shutdown  # type: ignore[method-assign]
    return server
