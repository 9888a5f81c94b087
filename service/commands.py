"""The service's subcommand of ``m2occ``: ``serve`` (entry point of the ``m2occ.commands`` group)."""

from __future__ import annotations

import argparse

from m2occ.cli import usage_error
from m2occ.service.settings import Settings, add_serve_arguments, given_flags, settings_from_args


def _check_zenoh_tls(settings: Settings, flags: dict[str, str]) -> None:
    """The Zenoh mTLS files, read before anything starts: one line naming what is wrong (expired, another CA's,
    not the certificate's key, unreadable), exit 2."""
    if not (settings.zenoh and settings.zenoh_tls_key):
        return
    from m2occ.fleet.tls_check import file_problem
    from m2occ.fleet.zenoh import ZenohTLS
    from m2occ.proto.errors import UsageError

    problem = file_problem(ZenohTLS(settings.zenoh_tls_root_ca, settings.zenoh_tls_cert, settings.zenoh_tls_key))
    if problem is not None:
        raise UsageError(flags.get("zenoh_tls_cert", "M2OCC_ZENOH_TLS_CERT"), problem)


def _cmd_serve(args: argparse.Namespace) -> int:
    from pydantic import ValidationError

    from m2occ.fleet.ros2 import resolve_domain

    try:
        settings = settings_from_args(args)
    except ValidationError as exc:
        raise usage_error(exc, Settings, given_flags(args)) from None
    settings = settings.model_copy(update={"ros2_domain": resolve_domain(settings.ros2_domain)})
    _check_zenoh_tls(settings, given_flags(args))
    from m2occ.service.server import main

    return main(settings)


def add_serve(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "serve", help="run the REST + gRPC inference service",
        description="Serve the model over REST (FastAPI/uvicorn) and gRPC (grpc.aio) in one process: our API "
        "(/v1, m2occ.v1.OccupancyService) and the Open Inference Protocol v2 (/v2, inference.GRPCInferenceService). "
        "Every flag can also be set by an M2OCC_* environment variable (--http-port -> M2OCC_HTTP_PORT); a flag wins "
        "over its variable.",
    )
    add_serve_arguments(p)
    p.set_defaults(func=_cmd_serve, exit_promptly=True)  # m2occ.cli.run: the process ends once drained
