"""``m2occ monitor``: Zenoh feed + web page + (optionally) the live terminal table, until Ctrl-C / SIGTERM."""

from __future__ import annotations

import logging
import signal
import sys
import threading
from dataclasses import dataclass, field

from m2occ.fleet.zenoh import ZenohTLS, plain_endpoints
from m2occ.monitor.aggregate import FleetState, Thresholds
from m2occ.monitor.web import make_server
from m2occ.monitor.zenoh_io import LinkStatus, ZenohFeed
from m2occ.proto.keys import PARTITIONS

log = logging.getLogger("m2occ.monitor")


@dataclass
class MonitorOptions:
    prefix: str = "m2occ"
    mode: str = "peer"
    connect: list[str] = field(default_factory=list)
    listen: list[str] = field(default_factory=list)
    host: str = "127.0.0.1"
    http_port: int = 8090
    tui: bool = True
    thresholds: Thresholds = field(default_factory=Thresholds)
    ros2_diagnostics: bool = False
    ros2_domain: int = 0
    shard: tuple[int, int] = (0, 1)  # (i, n): this monitor follows partitions i, i+n, i+2n, ... of the fleet
    partitions: int = PARTITIONS  # the services' --events-partitions
    backlog: int = 100_000  # samples waiting to be aggregated, at most
    tls: ZenohTLS | None = None  # mutual TLS on tls/ endpoints (the fleet's router takes nothing else)


def run(opts: MonitorOptions) -> int:
    stop = threading.Event()  # before the HTTP port opens: a SIGTERM from then on ends the monitor cleanly
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    state = FleetState(opts.thresholds)
    plain = plain_endpoints([*opts.connect, *opts.listen])
    if plain:  # a lab's choice, said where an operator looks
        log.warning("zenoh: plain endpoints %s: the fleet's events arrive unencrypted and unauthenticated", plain)
    # The HTTP port opens first: opening the Zenoh session can wait for a router for as long as it takes, and
    # meanwhile /readyz says why (the TLS probe's reason), instead of the monitor sitting silent.
    link = LinkStatus()
    if opts.tls is not None:
        threading.Thread(target=link.probe, args=(opts.connect, opts.tls), name="m2occ-zenoh-probe",
                         daemon=True).start()
    feeds: list[ZenohFeed] = []
    server = make_server(state, opts.host, opts.http_port, problem=lambda: feeds[0].problem(link) if feeds else
                         f"zenoh: opening the session ({link.problem or 'connecting'})",
                         extra_metrics=lambda: feeds[0].metrics(link) if feeds else [])
    port = server.server_address[1]
    web = threading.Thread(target=server.serve_forever, daemon=True)
    web.start()
    part = "" if opts.shard[1] == 1 else f" (shard {opts.shard[0]}/{opts.shard[1]} of {opts.partitions} partitions)"
    print(f"m2occ monitor: http://{opts.host}:{port}/{part}", flush=True)

    failed: list[BaseException] = []

    def open_feed() -> None:  # a thread: the session can wait for its router, and a SIGTERM must not wait for it
        try:
            feeds.append(ZenohFeed(state, opts.prefix, opts.mode, opts.connect, opts.listen, shard=opts.shard,
                                   partitions=opts.partitions, backlog=opts.backlog, tls=opts.tls))
        except BaseException as exc:  # noqa: BLE001 - raised again in the main thread, where the command reports it
            failed.append(exc)

    opener = threading.Thread(target=open_feed, name="m2occ-zenoh-open", daemon=True)
    opener.start()
    while opener.is_alive() and not stop.wait(0.1):
        pass
    if not feeds:  # stopped before the session opened, or opening it failed
        server.shutdown()
        if failed:
            raise failed[0]
        return 0
    feed = feeds[0]
    diagnostics = None
    if opts.ros2_diagnostics:
        from m2occ.monitor.ros2_diag import FleetDiagnostics

        diagnostics = FleetDiagnostics(feed.session, state, opts.ros2_domain)
    try:
        if opts.tui and sys.stdout.isatty():
            from rich.live import Live

            from m2occ.monitor.tui import fleet_table

            with Live(fleet_table(state), refresh_per_second=2) as live:
                while not stop.wait(0.5):
                    live.update(fleet_table(state))
        else:
            stop.wait()
    finally:
        server.shutdown()
        if diagnostics is not None:
            diagnostics.close()
        feed.close()
    return 0
