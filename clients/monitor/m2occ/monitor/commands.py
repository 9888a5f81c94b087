"""The fleet monitor's subcommands of ``m2occ``: ``monitor`` and ``fleet-sim`` (entry points ``m2occ.commands``)."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from m2occ.client.retry import GRPC_HELP
from m2occ.proto.errors import UsageError

Sub = argparse._SubParsersAction


def _cmd_monitor(args: argparse.Namespace) -> int:
    from m2occ.monitor.aggregate import Thresholds
    from m2occ.monitor.run import MonitorOptions, run

    if not 0 < args.warn_share <= 1:
        raise UsageError("--warn-share", "must be in (0, 1]")
    th = Thresholds(window=args.window, warn_share=args.warn_share, min_frames=args.min_frames,
                    stale_s=args.stale_seconds, rate_window_s=args.rate_window)
    from m2occ.fleet.ros2 import resolve_domain

    domain = resolve_domain(args.ros2_domain)
    if not 1 <= args.partitions <= 1024:
        raise UsageError("--partitions", "must be in 1..1024")
    shard = _shard(args.shard, args.partitions)
    if args.backlog < 1:
        raise UsageError("--backlog", "must be at least 1")
    return run(MonitorOptions(prefix=args.prefix, mode=args.mode, connect=args.connect, listen=args.listen,
                              host=args.host, http_port=args.http_port, tui=not args.no_tui, thresholds=th,
                              ros2_diagnostics=args.ros2_diagnostics, ros2_domain=domain, shard=shard,
                              partitions=args.partitions, backlog=args.backlog, tls=_tls(args)))


TLS_FLAGS = (("--zenoh-tls-root-ca", "zenoh_tls_root_ca", "the fleet CA's certificate (PEM) the router's must chain to"),
             ("--zenoh-tls-cert", "zenoh_tls_cert", "this monitor's certificate (PEM; its common name is its role)"),
             ("--zenoh-tls-key", "zenoh_tls_key", "the private key of --zenoh-tls-cert (PEM)"))


def _tls(args: argparse.Namespace):
    """The monitor's Zenoh mTLS material from the three flags (all or none; files that exist), or None."""
    from m2occ.fleet.zenoh import ZenohTLS, secure_endpoints

    given = {flag: getattr(args, name) for flag, name, _ in TLS_FLAGS}
    if not any(given.values()):
        secure = secure_endpoints([*args.connect, *args.listen])
        if secure:
            raise UsageError("--zenoh-tls-cert", f"the endpoints {secure} need --zenoh-tls-root-ca, --zenoh-tls-cert "
                             "and --zenoh-tls-key (or M2OCC_ZENOH_TLS_ROOT_CA / _CERT / _KEY)")
        return None
    for flag, path in given.items():
        if not path:
            raise UsageError(flag, "the three --zenoh-tls-* go together (mutual TLS)")
        if not Path(path).is_file():
            raise UsageError(flag, f"{path}: no such file")
    from m2occ.fleet.tls_check import file_problem

    tls = ZenohTLS(*given.values())
    problem = file_problem(tls)  # expired, another CA's, not the certificate's key: said now, not as Zenoh's timeout
    if problem is not None:
        raise UsageError("--zenoh-tls-cert", problem)
    return tls


def _shard(text: str, partitions: int) -> tuple[int, int]:
    """``--shard i/n`` as (i, n), checked against the partition count."""
    from m2occ.proto.keys import shard_partitions

    try:
        i, n = (int(x) for x in text.split("/"))
        shard_partitions(i, n, partitions)
    except ValueError as exc:
        raise UsageError("--shard", f"{text!r}: want i/n with 0 <= i < n <= --partitions ({partitions})") from exc
    return i, n


def add_monitor(sub: Sub) -> None:
    p = sub.add_parser(
        "monitor", help="fleet monitor: camera dropout per vehicle, service instances (terminal + web page)",
        description="Subscribe to the service's Zenoh events (fleet frames and missing views, health, liveliness with "
        "history) and show per-vehicle, per-camera dropout with alert levels: WARN when a camera is missing in more "
        "than --warn-share of the last --window frames, ERROR when in all of them, STALE when a vehicle sent nothing "
        "for --stale-seconds. Live terminal table, JSON at /api/fleet, a web page at /.",
    )
    p.add_argument("--mode", choices=["peer", "client"], default="peer", help="Zenoh mode (client: via a router)")
    p.add_argument("--connect", action="append", default=[], help="Zenoh endpoint, e.g. tcp/127.0.0.1:7447")
    p.add_argument("--listen", action="append", default=[], help="Zenoh endpoint to listen on")
    p.add_argument("--prefix", default="m2occ", help="key prefix (default m2occ)")
    p.add_argument("--host", default="127.0.0.1", help="web page bind address")
    p.add_argument("--http-port", type=int, default=8090, help="web page port (0 = any)")
    p.add_argument("--window", type=int, default=50, help="frames per vehicle in the sliding window")
    p.add_argument("--warn-share", type=float, default=0.2, help="WARN above this share of missing frames")
    p.add_argument("--min-frames", type=int, default=5, help="frames needed before ERROR")
    p.add_argument("--stale-seconds", type=float, default=10.0, help="STALE after this long without frames")
    p.add_argument("--rate-window", type=float, default=60.0, help="seconds of the rate window")
    p.add_argument("--no-tui", action="store_true", help="no terminal table (web page and API only)")
    p.add_argument("--shard", default="0/1", metavar="I/N",
                   help="follow only shard I of N of the fleet: the frame-stream partitions P with P %% N == I "
                        "(N monitors behind one Zenoh router split a fleet; Prometheus sums their /metrics)")
    p.add_argument("--partitions", type=int, default=16,
                   help="partitions of the fleet frame stream: the services' --events-partitions (default 16)")
    p.add_argument("--backlog", type=int, default=100_000,
                   help="samples waiting to be aggregated, at most (a full backlog drops and counts)")
    p.add_argument("--ros2-diagnostics", action="store_true",
                   help="also publish one ROS 2 DiagnosticStatus per vehicle on /diagnostics (rmw_zenoh's format)")
    p.add_argument("--ros2-domain", type=int, default=None, help="ROS 2 domain id (default ROS_DOMAIN_ID, else 0)")
    for flag, name, text in TLS_FLAGS:
        env = f"M2OCC_{name.upper()}"
        p.add_argument(flag, dest=name, default=os.environ.get(env) or None, help=f"Zenoh mTLS: {text} ({env})")
    p.set_defaults(func=_cmd_monitor, exit_promptly=True)  # m2occ.cli.run: the process ends once closed


def _cmd_fleet_sim(args: argparse.Namespace) -> int:
    from m2occ.monitor.fleet_sim import load_script, simulate

    if args.folder and not Path(args.folder).is_dir():
        raise UsageError("--folder", f"{args.folder}: no such folder")
    try:
        script = load_script(args.script)
    except (OSError, ValueError) as exc:
        raise UsageError("--script", str(exc)) from exc
    target = {"grpc": args.grpc} if args.grpc else {"url": args.server}
    stats = simulate(target, args.vehicles, args.rate, args.duration, script, args.folder, args.seed,
                     token=args.token)
    print(json.dumps(stats.summary()))
    return 0 if stats.ok else 1


def add_fleet_sim(sub: Sub) -> None:
    p = sub.add_parser(
        "fleet-sim", help="simulated vehicles sending real requests with scripted camera failures",
        description="N vehicles send frames at --rate Hz for --duration s to a running service (the SDK retries an "
        "overloaded server with backoff). By default vehicle 1 loses CAM_BACK, vehicle 2's CAM_FRONT_LEFT "
        "flickers, vehicle 3 loses CAM_BACK and CAM_BACK_LEFT; --script FILE gives a JSON list of {vehicle, "
        "camera, mode: dark|flicker, start_s, end_s, p}.",
    )
    p.add_argument("--server", default="http://127.0.0.1:8080", help="REST base URL")
    p.add_argument("--grpc", help=GRPC_HELP)
    p.add_argument("--vehicles", type=int, default=4)
    p.add_argument("--rate", type=float, default=1.0, help="frames per second per vehicle")
    p.add_argument("--duration", type=float, default=30.0, help="seconds")
    p.add_argument("--script", help="failure script (JSON)")
    p.add_argument("--folder", help="real sample folder (calibration.json + images); default synthetic images")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--token", help="bearer token")
    p.set_defaults(func=_cmd_fleet_sim)


def _cmd_alert_rules(args: argparse.Namespace) -> int:
    from m2occ.monitor.alerts import AlertSettings, render, setting_fields

    values = {name: getattr(args, name) for name, _, _ in setting_fields()}
    for name in ("dropout_share", "error_ratio", "refusal_share"):
        if not 0 < values[name] <= 1:
            raise UsageError(f"--{name.replace('_', '-')}", "must be a share in (0, 1]")
    text = render(AlertSettings(**values))
    if args.out:
        from m2occ.monitor.files import atomic_write_text

        atomic_write_text(Path(args.out), text)
        print(f"wrote {args.out}")
    else:
        print(text, end="")
    return 0


def add_alert_rules(sub: Sub) -> None:
    from m2occ.monitor.alerts import setting_fields

    p = sub.add_parser(
        "alert-rules", help="write the Prometheus alert rules (fleet dropout, stale vehicles, lost events, service)",
        description="Render the alert rules Prometheus evaluates for a fleet and its services, with these thresholds "
        "and windows (durations in Prometheus' notation: 30s, 5m, 1h). deploy/prometheus/alerts.yml is the "
        "defaults' rendering; see m2occ/monitor/alerts.py for what each rule means.",
    )
    p.add_argument("--out", help="file to write (default: standard output)")
    for name, typ, value in setting_fields():
        p.add_argument(f"--{name.replace('_', '-')}", type=typ, default=value, help=f"default {value}")
    p.set_defaults(func=_cmd_alert_rules)


def _cmd_zenoh_acl(args: argparse.Namespace) -> int:
    from m2occ.monitor.zenoh_acl import ROLES, render, write_into

    subjects = {role: getattr(args, f"{role.replace('-', '_')}s") for role in ROLES}
    if not any(subjects.values()):
        raise UsageError("--instances", "give the certificate common names of at least one role")
    block = render(args.prefix, subjects)
    if args.write:
        write_into(Path(args.write), block)
        print(f"wrote the access control block of {args.write}")
    else:
        print(block, end="")
    return 0


def add_zenoh_acl(sub: Sub) -> None:
    p = sub.add_parser(
        "zenoh-acl", help="write the Zenoh router's access control from the fleet's roles (certificate names)",
        description="Print the router config's access_control block for these certificate common names, or put it "
        "into --write FILE between its '// m2occ zenoh-acl: begin' and 'end' lines. Deny by default; instances may "
        "publish frames, views events and health, answer for their caches and declare their liveliness; monitors "
        "may subscribe to those, query the caches and follow liveliness; ros2-readers may only read the ROS 2 "
        "diagnostics. The roles are m2occ.monitor.zenoh_acl.role_rules; the README's 'Operating it' explains them.",
    )
    p.add_argument("--instances", nargs="+", default=[], metavar="CN", help="common names of service instances")
    p.add_argument("--monitors", nargs="+", default=[], metavar="CN", help="common names of fleet monitors")
    p.add_argument("--ros2-readers", nargs="+", default=[], metavar="CN",
                   help="common names of ROS 2 tools that read the diagnostics")
    p.add_argument("--prefix", default="m2occ", help="key prefix (default m2occ)")
    p.add_argument("--write", metavar="FILE", help="the router config to write the block into (default: print it)")
    p.set_defaults(func=_cmd_zenoh_acl)
