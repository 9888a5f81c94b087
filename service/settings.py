"""Service settings: one dataclass, filled from ``m2occ serve`` flags, each defaulting to an ``M2OCC_*`` variable.

The variable of a flag is its name upper-cased with dashes as underscores: ``--http-port`` ->
``M2OCC_HTTP_PORT``, ``--zenoh-connect`` -> ``M2OCC_ZENOH_CONNECT`` (comma separated for lists),
``--no-zenoh`` -> ``M2OCC_NO_ZENOH=1``. Flags win over variables.
"""

from __future__ import annotations

import argparse
import os
from dataclasses import dataclass, field


@dataclass
class Settings:
    host: str = "127.0.0.1"
    http_port: int = 8080
    grpc_port: int = 50051
    checkpoint: str | None = None  # None = the shipped default model
    device: str = "cpu"
    threads: int = 0  # torch intra-op threads (0 = torch's default)
    queue_size: int = 4  # requests admitted at once (running + waiting); more get 429 / RESOURCE_EXHAUSTED
    max_body_bytes: int = 8 * 1024 * 1024  # six 1600x900 JPEGs base64-encoded, with room to spare
    max_image_pixels: int = 40_000_000  # refuse decompression bombs
    auth_token: str | None = None
    tls_cert: str | None = None
    tls_key: str | None = None
    drain_seconds: float = 30.0
    zenoh: bool = True
    zenoh_mode: str = "peer"
    zenoh_connect: list[str] = field(default_factory=list)
    zenoh_listen: list[str] = field(default_factory=list)
    zenoh_prefix: str = "m2occ"
    instance: str = ""
    log_level: str = "info"


def _env(name: str, default: str | None = None) -> str | None:
    return os.environ.get("M2OCC_" + name.upper().replace("-", "_"), default)


def _env_bool(name: str) -> bool:
    return (_env(name, "") or "").lower() in ("1", "true", "yes", "on")


def _env_list(name: str) -> list[str]:
    v = _env(name, "") or ""
    return [x for x in (s.strip() for s in v.split(",")) if x]


def add_serve_arguments(p: argparse.ArgumentParser) -> None:
    d = Settings()
    p.add_argument("--host", default=_env("host", d.host), help="bind address (M2OCC_HOST, default 127.0.0.1)")
    p.add_argument("--http-port", type=int, default=int(_env("http-port", str(d.http_port))),
                   help="REST port (M2OCC_HTTP_PORT, default 8080; 0 = any free port)")
    p.add_argument("--grpc-port", type=int, default=int(_env("grpc-port", str(d.grpc_port))),
                   help="gRPC port (M2OCC_GRPC_PORT, default 50051; 0 = any free port)")
    p.add_argument("--checkpoint", default=_env("checkpoint"),
                   help="model .safetensors with its .json sidecar (M2OCC_CHECKPOINT; default: the shipped model)")
    p.add_argument("--device", default=_env("device", d.device), help="torch device (M2OCC_DEVICE, default cpu)")
    p.add_argument("--threads", type=int, default=int(_env("threads", "0")), help="torch threads (M2OCC_THREADS)")
    p.add_argument("--queue-size", type=int, default=int(_env("queue-size", str(d.queue_size))),
                   help="requests admitted at once; more are refused with 429 (M2OCC_QUEUE_SIZE, default 4)")
    p.add_argument("--max-body-bytes", type=int, default=int(_env("max-body-bytes", str(d.max_body_bytes))),
                   help="largest request body, else 413 (M2OCC_MAX_BODY_BYTES, default 8 MiB)")
    p.add_argument("--max-image-pixels", type=int, default=int(_env("max-image-pixels", str(d.max_image_pixels))),
                   help="largest decoded image (M2OCC_MAX_IMAGE_PIXELS, default 40 Mpx)")
    p.add_argument("--auth-token", default=_env("auth-token"),
                   help="require 'Authorization: Bearer TOKEN' (REST) / authorization metadata (gRPC) (M2OCC_AUTH_TOKEN)")
    p.add_argument("--tls-cert", default=_env("tls-cert"), help="PEM certificate: serve HTTPS and TLS gRPC")
    p.add_argument("--tls-key", default=_env("tls-key"), help="PEM private key for --tls-cert")
    p.add_argument("--drain-seconds", type=float, default=float(_env("drain-seconds", str(d.drain_seconds))),
                   help="on SIGTERM, how long in-flight requests may take to finish (M2OCC_DRAIN_SECONDS)")
    p.add_argument("--zenoh-mode", choices=["peer", "client"], default=_env("zenoh-mode", d.zenoh_mode),
                   help="Zenoh session mode (M2OCC_ZENOH_MODE)")
    p.add_argument("--zenoh-connect", action="append", default=_env_list("zenoh-connect"),
                   help="Zenoh endpoint to connect to, e.g. tcp/127.0.0.1:7447 (repeatable; M2OCC_ZENOH_CONNECT)")
    p.add_argument("--zenoh-listen", action="append", default=_env_list("zenoh-listen"),
                   help="Zenoh endpoint to listen on (repeatable; M2OCC_ZENOH_LISTEN)")
    p.add_argument("--zenoh-prefix", default=_env("zenoh-prefix", d.zenoh_prefix), help="key prefix (default m2occ)")
    p.add_argument("--instance", default=_env("instance", ""), help="instance id in Zenoh keys (default host-pid)")
    p.add_argument("--no-zenoh", action="store_true", default=_env_bool("no-zenoh"),
                   help="do not publish events (M2OCC_NO_ZENOH=1)")
    p.add_argument("--log-level", default=_env("log-level", d.log_level), help="debug, info, warning")


def settings_from_args(args: argparse.Namespace) -> Settings:
    return Settings(
        host=args.host, http_port=args.http_port, grpc_port=args.grpc_port, checkpoint=args.checkpoint,
        device=args.device, threads=args.threads, queue_size=args.queue_size, max_body_bytes=args.max_body_bytes,
        max_image_pixels=args.max_image_pixels, auth_token=args.auth_token, tls_cert=args.tls_cert,
        tls_key=args.tls_key, drain_seconds=args.drain_seconds, zenoh=not args.no_zenoh, zenoh_mode=args.zenoh_mode,
        zenoh_connect=list(args.zenoh_connect), zenoh_listen=list(args.zenoh_listen), zenoh_prefix=args.zenoh_prefix,
        instance=args.instance, log_level=args.log_level,
    )
