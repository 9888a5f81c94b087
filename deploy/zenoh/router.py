"""Run a Zenoh router from router.json5 with the Python bindings (where the zenohd binary is not installed).

    .venv/bin/python deploy/zenoh/router.py [--config deploy/zenoh/router.json5] [--listen tcp/127.0.0.1:7447]
"""

from __future__ import annotations

import argparse
import json
import signal
import threading
from pathlib import Path

import zenoh


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=str(Path(__file__).with_name("router.json5")))
    ap.add_argument("--listen", action="append", help="override the listen endpoints")
    args = ap.parse_args()
    conf = zenoh.Config.from_json5(Path(args.config).read_text())
    if args.listen:
        conf.insert_json5("listen/endpoints", json.dumps(args.listen))
    session = zenoh.open(conf)
    print(f"zenoh router {session.zid()} up", flush=True)
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    stop.wait()
    session.close()


if __name__ == "__main__":
    main()
