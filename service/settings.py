"""Service settings: one pydantic-settings class, read from ``M2OCC_*`` variables, overridden by ``m2occ serve`` flags.

The variable of a setting is its name upper-cased with the prefix: ``http_port`` -> ``M2OCC_HTTP_PORT``;
lists are JSON or comma separated (``M2OCC_ZENOH_CONNECT=tcp/10.0.0.1:7447,tcp/10.0.0.2:7447``);
booleans accept 1/0, true/false, yes/no, on/off. A flag given on the command line wins over its
variable. Every value is validated (types, ranges, choices); a bad one is reported by ``m2occ`` as one
line naming the variable or the flag (exit 2), and by the same check before any other m2occ command.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Annotated, Literal, get_args, get_origin

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from m2occ.fleet.zenoh import secure_endpoints
from m2occ.proto.keys import MAX_PARTITIONS, PARTITIONS

Port = Annotated[int, Field(ge=0, le=65535)]
Endpoints = Annotated[list[str], NoDecode]


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="M2OCC_", extra="ignore", validate_default=True)

    host: str = Field("127.0.0.1", description="bind address")
    http_port: Port = Field(8080, description="REST port (0 = any free port)")
    grpc_port: Port = Field(50051, description="gRPC port (0 = any free port)")
    checkpoint: str | None = Field(None, description="model .safetensors with its .json sidecar (default: the shipped model)")
    device: str = Field("cpu", description="torch device")
    runtime: Literal["auto", "eager", "compile", "openvino", "onnxruntime"] = Field(
        "auto", description="where the forward pass runs (m2occ.model.inference.runtime): eager torch; compile = inductor on the "
                            "static graph (~2 min to compile at start); openvino / onnxruntime = the exported ONNX "
                            "graph; auto = the fastest measured at start-up among those within the model's "
                            "accuracy record (m2occ.model.inference.autoselect; the choice is cached)")
    precision: Literal["auto", "fp32", "bf16", "int8"] = Field(
        "auto", description="inference precision: fp32; bf16 (autocast on eager/compile, OpenVINO's precision hint; "
                            "native bf16 only for OpenVINO); int8 (OpenVINO, the checkpoint's quantised graph); "
                            "auto = measured with the runtime")
    cache_dir: str | None = Field(
        None, description="where --runtime auto caches its measured choice, exported graphs and OpenVINO's compiled "
                          "models (default $XDG_CACHE_HOME/m2occ or ~/.cache/m2occ; unwritable = nothing cached)")
    threads: int = Field(0, ge=0, description="the process's compute threads: torch's, OpenVINO's and ONNX Runtime's "
                         "(0 = the cores this process is given: its CPU affinity capped by its cgroup's CPU quota)")
    decode_threads: int = Field(6, ge=1, le=64, description="threads decoding a frame's images in parallel")
    io_nice: int = Field(19, ge=0, le=19,
                         description="CPU niceness added to the I/O threads (event loop, parsing, decoding) but not to "
                                     "the inference thread, so a flood of refused requests cannot starve inference "
                                     "(0 = off)")
    event_loop: Literal["uvloop", "asyncio"] = Field(
        "uvloop", description="the event loop: uvloop reads sockets in C (a refused request's unread body costs "
                              "less CPU); asyncio is the standard library's")
    queue_size: int = Field(4, ge=1, le=4096,
                            description="requests admitted at once (running + waiting); more get 429 / RESOURCE_EXHAUSTED")
    max_body_bytes: int = Field(8 * 1024 * 1024, ge=1024, description="largest request body, else 413")
    max_image_pixels: int = Field(40_000_000, ge=1, description="largest decoded image (decompression-bomb guard)")
    auth_token: str | None = Field(None, description="require 'Authorization: Bearer TOKEN' (REST; gRPC: authorization "
                                                     "metadata)")
    tls_cert: str | None = Field(None, description="PEM certificate: serve HTTPS and TLS gRPC")
    tls_key: str | None = Field(None, description="PEM private key for tls_cert")
    tls_client_ca: str | None = Field(None, description="PEM CA bundle: require client certificates signed by it "
                                                        "(mTLS, REST and gRPC); needs tls_cert")
    allowed_clients: Endpoints = Field(default_factory=list,
                                       description="with tls_client_ca: the client identities (certificate CN or "
                                                   "SAN) allowed; others get 403 / PERMISSION_DENIED (empty = any)")
    http_header_timeout: float = Field(5.0, gt=0, le=600,
                                       description="seconds a connection has to send a request's headers (and "
                                                   "between body bytes) before it is closed with 408")
    max_connections: int = Field(1024, ge=1, le=1_000_000,
                                 description="open HTTP connections served at once; requests beyond get 503")
    grpc_max_connection_idle_s: float = Field(300.0, ge=0, description="close a gRPC connection idle this long "
                                                                       "(0 = never)")
    grpc_max_connection_age_s: float = Field(1800.0, ge=0,
                                             description="ask gRPC clients to reconnect after this long, so load "
                                                         "rebalances (0 = never); calls get drain_seconds to end")
    grpc_keepalive_s: float = Field(60.0, gt=0, description="gRPC keepalive ping interval: dead peers are found "
                                                            "and their connections closed")
    drain_seconds: float = Field(30.0, ge=0, description="on SIGTERM, how long in-flight requests may take to finish")
    zenoh: bool = Field(True, description="publish events over Zenoh")
    zenoh_mode: Literal["peer", "client"] = Field("peer", description="Zenoh session mode")
    zenoh_connect: Endpoints = Field(default_factory=list, description="Zenoh endpoints to connect to")
    zenoh_listen: Endpoints = Field(default_factory=list, description="Zenoh endpoints to listen on")
    zenoh_prefix: str = Field("m2occ", min_length=1, description="Zenoh key prefix")
    zenoh_tls_root_ca: str | None = Field(None, description="Zenoh mTLS: the fleet CA's certificate (PEM) the "
                                                            "router's certificate must chain to")
    zenoh_tls_cert: str | None = Field(None, description="Zenoh mTLS: this instance's certificate (PEM; its common "
                                                         "name is its role in the router's access control)")
    zenoh_tls_key: str | None = Field(None, description="Zenoh mTLS: the private key of zenoh_tls_cert (PEM)")
    instance: str = Field("", description="instance id in Zenoh keys (default host-pid)")
    events_cache: int = Field(256, ge=1, le=100_000,
                              description="batches of fleet frames kept per partition for monitors to recover after "
                                          "an outage or fetch when they start (Zenoh advanced publishers; memory "
                                          "bound: partitions x this many x 64 records x ~250 bytes, ~65 MiB at 256 "
                                          "under full load; m2occ.service.events)")
    events_partitions: int = Field(PARTITIONS, ge=1, le=MAX_PARTITIONS,
                                   description="partitions of the vehicle ids in the fleet frame stream "
                                               "(m2occ/fleet/frames/<partition>/<instance>): what monitor shards "
                                               "split the fleet by; every monitor's --partitions must be the same")
    ros2_diagnostics: bool = Field(False, description="also publish ROS 2 /diagnostics (rmw_zenoh's wire format)")
    ros2_domain: int | None = Field(None, ge=0, le=232,
                                    description="ROS 2 domain id of the diagnostics (default ROS_DOMAIN_ID, else 0; "
                                                "a ROS_DOMAIN_ID that is not a number is refused, as by the monitor)")
    foxglove: str = Field("", description="HOST:PORT: serve the frames this instance answers to Foxglove / Lichtblick "
                                          "over the Foxglove WebSocket protocol (m2occ.service.foxglove_live; off when "
                                          "empty). It has no authentication: bind 127.0.0.1, or put the operator's "
                                          "own access control in front")
    foxglove_queue: int = Field(4, ge=1, le=1024, description="frames queued per Foxglove viewer; a viewer that "
                                                              "falls further behind loses its oldest (counted in "
                                                              "m2occ_foxglove_frames_total{outcome=\"dropped\"})")
    log_level: Literal["debug", "info", "warning", "error"] = Field("info", description="log level")

    @field_validator("zenoh_connect", "zenoh_listen", "allowed_clients", mode="before")
    @classmethod
    def _split(cls, v: object) -> object:
        if isinstance(v, str):
            v = v.strip()
            if v.startswith("["):
                import json

                return json.loads(v)
            return [x.strip() for x in v.split(",") if x.strip()]
        if isinstance(v, list):  # repeated flags, each of which may list several
            return [x.strip() for item in v for x in str(item).split(",") if x.strip()]
        return v

    @field_validator("tls_key")
    @classmethod
    def _tls_pair(cls, v: str | None, info) -> str | None:
        if (v is None) != (info.data.get("tls_cert") is None):
            raise ValueError("tls_cert and tls_key go together")
        return v

    @field_validator("tls_client_ca")
    @classmethod
    def _mtls_needs_tls(cls, v: str | None, info) -> str | None:
        if v is not None and info.data.get("tls_cert") is None:
            raise ValueError("tls_client_ca needs tls_cert and tls_key (client certificates are a TLS feature)")
        return v

    @field_validator("zenoh_tls_key")
    @classmethod
    def _zenoh_tls_whole(cls, v: str | None, info) -> str | None:
        given = [v, info.data.get("zenoh_tls_cert"), info.data.get("zenoh_tls_root_ca")]
        if any(x is not None for x in given) and not all(x is not None for x in given):
            raise ValueError("zenoh_tls_root_ca, zenoh_tls_cert and zenoh_tls_key go together (mutual TLS)")
        secure = secure_endpoints([*info.data.get("zenoh_connect", []), *info.data.get("zenoh_listen", [])])
        if secure and v is None:
            raise ValueError(f"the Zenoh endpoints {secure} need zenoh_tls_root_ca, zenoh_tls_cert and zenoh_tls_key")
        for name, path in zip(("zenoh_tls_key", "zenoh_tls_cert", "zenoh_tls_root_ca"), given, strict=True):
            if path is not None and not Path(path).is_file():
                raise ValueError(f"{name}: {path}: no such file")
        return v

    @field_validator("foxglove")
    @classmethod
    def _host_port(cls, v: str) -> str:
        if v:
            host, sep, port = v.strip().rpartition(":")
            if not sep or not host or not port.isdigit() or int(port) > 65535:
                raise ValueError(f"expected HOST:PORT (e.g. 127.0.0.1:8765), got {v!r}")
        return v.strip()

    @field_validator("log_level", mode="before")
    @classmethod
    def _lower(cls, v: object) -> object:
        return v.lower() if isinstance(v, str) else v


# Flags of `m2occ serve`: (flag, setting, argparse kwargs). Defaults are None = "not given", so the
# variable (or the setting's default) applies; the help text comes from the setting's description.
_FLAGS: list[tuple[str, str, dict]] = [
    ("--host", "host", {}),
    ("--http-port", "http_port", {"type": int}),
    ("--grpc-port", "grpc_port", {"type": int}),
    ("--checkpoint", "checkpoint", {}),
    ("--device", "device", {}),
    ("--runtime", "runtime", {}),
    ("--precision", "precision", {}),
    ("--cache-dir", "cache_dir", {}),
    ("--threads", "threads", {"type": int}),
    ("--decode-threads", "decode_threads", {"type": int}),
    ("--io-nice", "io_nice", {"type": int}),
    ("--event-loop", "event_loop", {}),
    ("--queue-size", "queue_size", {"type": int}),
    ("--max-body-bytes", "max_body_bytes", {"type": int}),
    ("--max-image-pixels", "max_image_pixels", {"type": int}),
    ("--auth-token", "auth_token", {}),
    ("--tls-cert", "tls_cert", {}),
    ("--tls-key", "tls_key", {}),
    ("--tls-client-ca", "tls_client_ca", {}),
    ("--allowed-clients", "allowed_clients", {"action": "append"}),
    ("--http-header-timeout", "http_header_timeout", {"type": float}),
    ("--max-connections", "max_connections", {"type": int}),
    ("--grpc-max-connection-idle", "grpc_max_connection_idle_s", {"type": float}),
    ("--grpc-max-connection-age", "grpc_max_connection_age_s", {"type": float}),
    ("--grpc-keepalive", "grpc_keepalive_s", {"type": float}),
    ("--drain-seconds", "drain_seconds", {"type": float}),
    ("--zenoh-mode", "zenoh_mode", {}),
    ("--zenoh-connect", "zenoh_connect", {"action": "append"}),
    ("--zenoh-listen", "zenoh_listen", {"action": "append"}),
    ("--zenoh-prefix", "zenoh_prefix", {}),
    ("--zenoh-tls-root-ca", "zenoh_tls_root_ca", {}),
    ("--zenoh-tls-cert", "zenoh_tls_cert", {}),
    ("--zenoh-tls-key", "zenoh_tls_key", {}),
    ("--instance", "instance", {}),
    ("--events-cache", "events_cache", {"type": int}),
    ("--events-partitions", "events_partitions", {"type": int}),
    ("--ros2-domain", "ros2_domain", {"type": int}),
    ("--foxglove", "foxglove", {"metavar": "HOST:PORT"}),
    ("--foxglove-queue", "foxglove_queue", {"type": int}),
    ("--log-level", "log_level", {}),
]


def add_serve_arguments(p: argparse.ArgumentParser) -> None:
    """One flag per ``_FLAGS`` entry; a ``Literal`` setting's values are its flag's choices."""
    for flag, name, kw in _FLAGS:
        field = Settings.model_fields[name]
        if get_origin(field.annotation) is Literal:
            kw = {"choices": list(get_args(field.annotation)), **kw}
        default = field.default if field.default_factory is None else field.default_factory()
        shown = "" if default in (None, "", []) else f"; default {default}"
        p.add_argument(flag, dest=name, default=None, help=f"{field.description} (M2OCC_{name.upper()}{shown})", **kw)
    p.add_argument("--no-zenoh", dest="zenoh", action="store_false", default=None,
                   help="do not publish events (M2OCC_ZENOH=0)")
    p.add_argument("--ros2-diagnostics", dest="ros2_diagnostics", action="store_true", default=None,
                   help="also publish ROS 2 /diagnostics as rmw_zenoh does (M2OCC_ROS2_DIAGNOSTICS=1)")


def given_flags(args: argparse.Namespace) -> dict[str, str]:
    """Settings named on the command line -> their flag (for error messages)."""
    flags = {name: flag for flag, name, _ in _FLAGS} | {"zenoh": "--no-zenoh", "ros2_diagnostics": "--ros2-diagnostics"}
    return {name: flags[name] for name in flags if getattr(args, name, None) is not None}


def settings_from_args(args: argparse.Namespace) -> Settings:
    """Variables, then the flags given on the command line on top (raises pydantic's ValidationError)."""
    given = {name: getattr(args, name) for name in given_flags(args)}
    return Settings(**given)
