"""``m2occ serve``: REST (uvicorn) and gRPC (grpc.aio) in one process, on one asyncio loop, one engine.

Start-up: the checkpoint is verified (sha256) before any port opens, so a missing or corrupted model
refuses to start with a message naming the file and the expected checksum (exit code 2). Then both
servers listen, answer liveness at once, and say not-ready (``/readyz`` 503, gRPC health
NOT_SERVING) until the model is loaded and warmed up with one inference.

SIGTERM / SIGINT: readiness drops, no new connections are accepted, in-flight requests finish
(up to ``--drain-seconds``), the Foxglove viewers are disconnected (``--foxglove``), the Zenoh session closes
(its liveliness token with it), and the process exits 0.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
import ssl
import sys
import threading
from pathlib import Path

import uvicorn

from m2occ.fleet.ros2 import resolve_domain
from m2occ.fleet.zenoh import ZenohTLS
from m2occ.model.predictor import CheckpointError, verify_checkpoint
from m2occ.proto.errors import UsageError
from m2occ.service import logs
from m2occ.service.app import create_app
from m2occ.service.engine import Engine
from m2occ.service.events import EventConfig, EventPublisher
from m2occ.service.foxglove_live import LiveViewer
from m2occ.service.grpc_server import create_grpc_server, set_serving
from m2occ.service.http_protocol import bounded_http_protocol
from m2occ.service.settings import Settings
from m2occ.service.tracing import TracingError
from m2occ.service.tracing import setup as setup_tracing

log = logging.getLogger("m2occ.service")


class _Uvicorn(uvicorn.Server):
    """uvicorn without its own signal handling: this module owns SIGTERM for both servers."""

    @contextlib.contextmanager
    def capture_signals(self):
        yield


def _event_config(settings: Settings, instance: str) -> EventConfig:
    return EventConfig(
        enabled=settings.zenoh, mode=settings.zenoh_mode, connect=settings.zenoh_connect, listen=settings.zenoh_listen,
        prefix=settings.zenoh_prefix, instance=instance, ros2_diagnostics=settings.ros2_diagnostics,
        ros2_domain=resolve_domain(settings.ros2_domain), cache_samples=settings.events_cache,
        partitions=settings.events_partitions,
        tls=ZenohTLS(settings.zenoh_tls_root_ca, settings.zenoh_tls_cert, settings.zenoh_tls_key)
        if settings.zenoh_tls_key else None)


def _probe_zenoh_links(settings: Settings) -> None:
    """Say at error level, in the background, why a ``tls/`` endpoint's link cannot open (Zenoh itself only times
    out): ``m2occ.fleet.tls_check.report_links``."""
    if not (settings.zenoh and settings.zenoh_tls_key):
        return
    from m2occ.fleet.tls_check import report_links

    tls = ZenohTLS(settings.zenoh_tls_root_ca, settings.zenoh_tls_cert, settings.zenoh_tls_key)
    threading.Thread(target=report_links, args=(settings.zenoh_connect, tls, log), name="m2occ-zenoh-probe",
                     daemon=True).start()


def _add_grpc_port(grpc_server, settings: Settings, addr: str) -> int:
    """The gRPC listener on ``addr``: TLS (mutual with a client CA) where a certificate is set; returns its port."""
    if not settings.tls_cert:
        return grpc_server.add_insecure_port(addr)
    import grpc

    ca = Path(settings.tls_client_ca).read_bytes() if settings.tls_client_ca else None
    creds = grpc.ssl_server_credentials([(Path(settings.tls_key).read_bytes(), Path(settings.tls_cert).read_bytes())],
                                        root_certificates=ca, require_client_auth=ca is not None)
    return grpc_server.add_secure_port(addr, creds)


def _web_server(app, settings: Settings, engine: Engine) -> _Uvicorn:
    """uvicorn for the REST app: TLS (and client certificates) where set, bounded header reads and connections."""
    protocol = bounded_http_protocol(settings.http_header_timeout,
                                     lambda phase: engine.metrics.http_timeouts.labels(phase).inc())
    return _Uvicorn(uvicorn.Config(
        app, host=settings.host, port=settings.http_port, log_config=None, access_log=False,
        ssl_certfile=settings.tls_cert, ssl_keyfile=settings.tls_key, lifespan="off", ssl_ca_certs=settings.tls_client_ca,
        ssl_cert_reqs=ssl.CERT_REQUIRED if settings.tls_client_ca else ssl.CERT_NONE, http=protocol,
        limit_concurrency=settings.max_connections, timeout_graceful_shutdown=int(settings.drain_seconds) or None))


async def serve(settings: Settings, started: asyncio.Event | None = None) -> None:
    settings = settings.model_copy(update={"checkpoint": str(verify_checkpoint(settings.checkpoint))})
    engine = Engine(settings)
    tracing = setup_tracing(engine.instance)  # off unless an OTEL_* endpoint is set
    engine.tracer = tracing.tracer
    engine.lower_io_priority()  # before the servers (and their threads) start
    events = EventPublisher(_event_config(settings, engine.instance), engine.metrics, engine.health, engine.tracer)
    engine.on_reply.append(events.publish_reply)
    viewer = None
    if settings.foxglove:  # bound before the model loads: an address in use stops the start-up at once
        viewer = LiveViewer(settings.foxglove, engine.metrics, settings.foxglove_queue, f"m2occ-serve {engine.instance}")
        await asyncio.to_thread(viewer.start)
        engine.on_reply.append(viewer.offer)
    events.start()
    _probe_zenoh_links(settings)
    app = create_app(engine)
    tracing.instrument_app(app)
    grpc_server, health_servicer = create_grpc_server(engine, tracing.grpc_interceptors())
    await set_serving(health_servicer, False)
    host = f"[{settings.host}]" if ":" in settings.host else settings.host  # an IPv6 address, as grpc writes it
    grpc_port = _add_grpc_port(grpc_server, settings, f"{host}:{settings.grpc_port}")
    await grpc_server.start()
    web = _web_server(app, settings, engine)
    loop = asyncio.get_running_loop()
    stopping = asyncio.Event()

    def on_signal(sig: signal.Signals) -> None:
        log.info("shutdown requested", extra={"signal": sig.name})
        stopping.set()

    for sig in (signal.SIGTERM, signal.SIGINT):
        with contextlib.suppress(NotImplementedError, RuntimeError):
            loop.add_signal_handler(sig, on_signal, sig)

    web_task = asyncio.create_task(web.serve())
    while not web.started and not web_task.done():
        await asyncio.sleep(0.02)
    if web_task.done():
        await grpc_server.stop(0)
        web_task.result()
        raise RuntimeError("the HTTP server did not start")
    http_port = web.servers[0].sockets[0].getsockname()[1] if web.servers else settings.http_port
    # One line on stdout that scripts (and the tests) can wait for.
    print(f"m2occ serve: http {'https' if settings.tls_cert else 'http'}://{host}:{http_port} "
          f"grpc {host}:{grpc_port}" + (f" foxglove ws://{viewer.host}:{viewer.port}" if viewer else ""), flush=True)
    log.info("listening", extra={"http_port": http_port, "grpc_port": grpc_port, "instance": engine.instance})
    if started is not None:
        started.set()

    async def load_then_ready() -> None:
        await engine.start_loading()
        if engine.ready and not stopping.is_set():
            await set_serving(health_servicer, True)

    async def flush_refusal_log() -> None:  # the rate-limited refusal log's per-window summary
        while True:
            await asyncio.sleep(engine.client_errors.window_s)
            engine.client_errors.flush()

    loader = asyncio.create_task(load_then_ready())
    flusher = asyncio.create_task(flush_refusal_log())
    stop_wait = asyncio.create_task(stopping.wait())
    await asyncio.wait({stop_wait, web_task}, return_when=asyncio.FIRST_COMPLETED)
    # Drain: not ready, stop accepting, let in-flight requests finish.
    engine.ready = False
    await set_serving(health_servicer, False)
    grpc_stop = asyncio.create_task(grpc_server.stop(grace=settings.drain_seconds))
    web.should_exit = True
    await web_task
    await grpc_stop
    loader.cancel()
    flusher.cancel()
    engine.client_errors.flush()
    await asyncio.to_thread(engine.shutdown)
    if viewer is not None:
        await asyncio.to_thread(viewer.close)
    await asyncio.to_thread(events.close)
    await asyncio.to_thread(tracing.shutdown)  # after the events: their publish spans are flushed too
    log.info("stopped")


def main(settings: Settings) -> int:
    logs.setup(settings.log_level)
    try:
        if settings.event_loop == "uvloop":
            import uvloop

            uvloop.run(serve(settings))
        else:
            asyncio.run(serve(settings))
    except CheckpointError as exc:
        print(f"m2occ serve: refusing to start: {exc.message}", file=sys.stderr)
        return 2
    except (TracingError, UsageError) as exc:  # a bad --foxglove address among them
        print(f"m2occ serve: {exc}", file=sys.stderr)
        return 2
    return 0
