"""JSON log lines on stderr: one object per line with time, level, logger, message and any ``extra`` fields."""

from __future__ import annotations

import json
import logging
import sys
import threading
import time

_STD = set(logging.LogRecord("", 0, "", 0, "", (), None).__dict__) | {"message", "asctime", "taskName", "color_message"}


class JsonFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        out = {
            "ts": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created)) + f".{int(record.msecs):03d}Z",
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": record.getMessage(),
        }
        for k, v in record.__dict__.items():
            if k not in _STD:
                out[k] = v
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        return json.dumps(out, default=str)


def setup(level: str = "info") -> None:
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level.upper())
    for name in ("uvicorn", "uvicorn.error", "uvicorn.access"):
        logging.getLogger(name).handlers[:] = []
        logging.getLogger(name).propagate = True
    logging.getLogger("uvicorn.access").setLevel("WARNING")  # our middleware logs requests with their id


class ClientErrorLog:
    """Log lines for refused requests (4xx / INVALID_ARGUMENT & co.), at a bounded rate, for REST and gRPC alike.

    In each ``window_s`` window the first ``burst`` refusals are logged one line each (no traceback: a client's
    bad bytes are not a server fault); the rest are only counted, per (route, status), and one summary line
    with those counts is logged when the window ends (at the next refusal, or at ``flush()``, which the
    server calls periodically and at shutdown). Metrics count every refusal regardless (``Metrics.observe``),
    so the log can be flooded by nobody and ``/metrics`` still sees everything. Thread-safe.
    """

    def __init__(self, logger: logging.Logger, burst: int = 20, window_s: float = 60.0,
                 clock=time.monotonic) -> None:
        self.logger, self.burst, self.window_s, self.clock = logger, burst, window_s, clock
        self._lock = threading.Lock()
        self._start = clock()
        self._logged = 0
        self._suppressed: dict[tuple[str, str], int] = {}

    def refused(self, route: str, status: str, **fields: object) -> None:
        """One refused request on ``route`` with ``status`` (HTTP code or gRPC status name)."""
        with self._lock:
            self._roll()
            if self._logged < self.burst:
                self._logged += 1
                log_it = True
            else:
                key = (route, status)
                self._suppressed[key] = self._suppressed.get(key, 0) + 1
                log_it = False
        if log_it:
            self.logger.info("request refused", extra={"route": route, "status": status, **fields})

    def flush(self) -> None:
        """Log the summary of a finished window now (called periodically and at shutdown)."""
        with self._lock:
            self._roll(force=True)

    def _roll(self, force: bool = False) -> None:
        now = self.clock()
        if not force and now - self._start < self.window_s:
            return
        if self._suppressed:
            counts = {f"{r} {s}": n for (r, s), n in sorted(self._suppressed.items())}
            self.logger.warning("refused requests not logged one by one", extra={
                "window_s": round(now - self._start, 1), "suppressed": sum(counts.values()), "counts": counts})
        self._start, self._logged, self._suppressed = now, 0, {}
