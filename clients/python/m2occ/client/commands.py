"""The SDK's subcommand of ``m2occ``: ``predict`` (entry point of the ``m2occ.commands`` group).

Needs only this package, m2occ-proto and m2occ-common: ``pip install m2occ-client`` gives a working
``m2occ predict`` without torch or the server.
"""

from __future__ import annotations

import argparse
import sys

from m2occ.client.retry import GRPC_HELP
from m2occ.proto.codec import ENCODINGS
from m2occ.proto.errors import UsageError
from m2occ.proto.vocab import DEFAULT_ENCODING


def _cmd_predict(args: argparse.Namespace) -> int:
    from pathlib import Path

    import numpy as np

    from m2occ.client import Client, M2OccClientError, camera, request_from_folder
    from m2occ.client.request import make_request
    from m2occ.client.retry import RetryPolicy

    if args.mcap:  # before the request: a bad path costs no inference and leaves no file
        from m2occ.client.recording import check_mcap_target

        check_mcap_target(args.mcap)
    drop = [c for c in args.drop.split(",") if c]
    confidence = args.confidence or args.mcap_color == "confidence"  # colouring by it needs it
    meta = dict(vehicle_id=args.vehicle_id, encoding=args.encoding, return_confidence=confidence)
    if args.folder:
        if not Path(args.folder).is_dir():
            raise UsageError("--folder", f"{args.folder}: no such folder")
        req = request_from_folder(args.folder, drop=drop, **meta)
    elif args.image:
        cams = []
        for spec in args.image:
            name, _, path = spec.partition("=")
            if not path or (name not in drop and not Path(path).is_file()):
                raise UsageError("--image", f"{spec!r}: expected CAM=PATH of an existing image file")
            cams.append(camera(name, None if name in drop else path))
        req = make_request(cams, rig=args.rig, **meta)
    else:
        raise UsageError("--folder", "give --folder DIR or --image CAM=PATH ...")
    kw = dict(grpc=args.grpc) if args.grpc else dict(url=args.server)
    retry = RetryPolicy(attempts=args.retries + 1) if args.retries > 0 else None
    try:
        with Client(**kw, token=args.token, tls_ca=args.tls_ca, cert=args.cert, key=args.key, timeout=args.timeout,
                    retry=retry) as client:
            res = client.predict(req)
    except M2OccClientError as exc:
        print(f"m2occ predict: {exc} (status {exc.status})", file=sys.stderr)
        return 1
    print(f"grid {list(res.labels.shape)} ({res.encoding}, {res.payload_bytes} bytes), request {res.request_id}")
    for name, status in res.views.items():
        print(f"  {name:16s} {status}")
    print("timing ms: " + ", ".join(f"{k} {v:.1f}" for k, v in res.timing_ms.items()))
    if args.out:
        np.save(args.out, res.labels)
        print(f"wrote {args.out}")
    if args.mcap:
        from m2occ.client.recording import write_mcap

        print(f"wrote {write_mcap(args.mcap, req, res, args.mcap_color)}")
    if args.render:
        from m2occ.viz import render

        render.save_png(render.overview(res.labels), args.render)
        print(f"wrote {args.render}")
    return 0


def add_predict(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "predict", help="send one frame to a running service (REST or gRPC) and save the grid",
        description="Build a request from a nuScenes-layout sample folder (its calibration.json and images) or from "
        "image files with a rig profile, send it with the Python SDK (retrying an overloaded server with backoff), "
        "print per-view status and timings, and optionally save the grid (.npy), a picture (.png) and an MCAP "
        "recording of the frame (--mcap).",
    )
    p.add_argument("--server", default="http://127.0.0.1:8080", help="REST base URL (default http://127.0.0.1:8080)")
    p.add_argument("--grpc", help=GRPC_HELP)
    p.add_argument("--folder", help="sample folder with calibration.json (or samples/<CAM>/ images)")
    p.add_argument("--image", action="append", help="CAM=PATH, repeatable (calibrated by --rig)")
    p.add_argument("--rig", default="nuscenes", help="rig profile for --image (default nuscenes)")
    p.add_argument("--drop", default="", help="cameras to send as missing, comma separated, e.g. CAM_BACK")
    p.add_argument("--vehicle-id", default="cli")
    p.add_argument("--encoding", default=DEFAULT_ENCODING, choices=ENCODINGS)
    p.add_argument("--confidence", action="store_true", help="also ask for per-voxel confidence")
    p.add_argument("--token", default=None, help="bearer token")
    p.add_argument("--tls-ca", default=None, help="CA certificate (PEM) for https / TLS gRPC")
    p.add_argument("--cert", default=None, help="client certificate (PEM) for servers that require one (mTLS)")
    p.add_argument("--key", default=None, help="the client certificate's private key (PEM)")
    p.add_argument("--timeout", type=float, default=30.0, help="seconds (also sent as the deadline)")
    p.add_argument("--retries", type=int, default=4, help="retries of an overloaded/unavailable server (0 = none)")
    p.add_argument("--out", help="save the grid as .npy (uint8 [X, Y, Z])")
    p.add_argument("--render", help="save a BEV + 3D picture of the grid (.png)")
    p.add_argument("--mcap", metavar="FILE", help="save the frame as an MCAP recording for Foxglove / Lichtblick: the "
                   "images as sent, calibration, transforms, the grid as a VoxelGrid, the view statuses "
                   "(m2occ.viz.foxglove; open it with deploy/foxglove/layout.json)")
    p.add_argument("--mcap-color", choices=["class", "confidence"], default="class",
                   help="colour the recorded grid's voxels by class (default) or by confidence, red (unsure) to green "
                   "(asks for --confidence)")
    p.set_defaults(func=_cmd_predict)
