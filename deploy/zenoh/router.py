"""Run a Zenoh router from router.json5 with the Python bindings (where the zenohd binary is not installed).

    .venv/bin/python deploy/zenoh/router.py [--config deploy/zenoh/router.json5] [--listen tls/127.0.0.1:7447]
                                            [--certs DIR]
    .venv/bin/python deploy/zenoh/router.py --insecure-plain --listen tcp/127.0.0.1:7447     # a lab, never a fleet

The shipped config listens on mutual TLS only, with the fleet's access control (router.json5); ``--certs DIR`` reads
its certificates (ca.pem, router.pem, router-key.pem: deploy/zenoh/make_certs.py) from DIR instead of
/etc/zenoh/tls. ``--insecure-plain`` drops TLS and the access control (a plain link has no certificate for a role to
match, so the access control would refuse everything): anyone who reaches the port can then read and forge the
fleet's events, which the router says on start.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
from pathlib import Path

import zenoh

CERTS = "/etc/zenoh/tls"  # where router.json5 names its certificates


def load_config(path: Path, listen: list[str] | None, certs: str | None, plain: bool) -> zenoh.Config:
    """The router's config: ``path`` with the overrides of the command line."""
    text = path.read_text()
    if certs is not None:
        text = text.replace(f'"{CERTS}/', f'"{Path(certs).resolve()}/')
    conf = zenoh.Config.from_json5(text)
    if listen:
        conf.insert_json5("listen/endpoints", json.dumps(listen))
    if plain:
        conf.insert_json5("transport/link/protocols", json.dumps(["tcp"]))
        conf.insert_json5("access_control/enabled", "false")
    return conf


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=str(Path(__file__).with_name("router.json5")))
    ap.add_argument("--listen", action="append", help="override the listen endpoints")
    ap.add_argument("--certs", help=f"folder of ca.pem, router.pem, router-key.pem (default {CERTS})")
    ap.add_argument("--insecure-plain", action="store_true", help="plain tcp, no access control (a lab only)")
    args = ap.parse_args()
    if args.insecure_plain and any(not e.startswith("tcp/") for e in args.listen or []):
        ap.error("--insecure-plain listens on tcp/ endpoints only")
    if args.insecure_plain and not args.listen:
        ap.error("--insecure-plain needs --listen tcp/HOST:PORT")
    session = zenoh.open(load_config(Path(args.config), args.listen, args.certs, args.insecure_plain))
    if args.insecure_plain:
        print("zenoh router: PLAIN tcp without access control: anyone who reaches it reads and forges the fleet's "
              "events (a lab only)", file=sys.stderr, flush=True)
    print(f"zenoh router {session.zid()} up", flush=True)
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    stop.wait()
    session.close()


if __name__ == "__main__":
    main()
