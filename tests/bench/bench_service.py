"""Benchmark: in-process ``Predictor.predict`` vs REST vs gRPC end to end, and the grid encodings.

Same input for all (the real nuScenes sample, CAM_BACK missing), same checkpoint (default: the shipped
model), one run, interleaved rounds so drift hits every path alike; medians and ratios to in-process.
The server runs in a subprocess on 127.0.0.1 with the same torch thread count as the in-process run.
Encodings: payload bytes and encode/decode ms on the real prediction.

    .venv/bin/python tests/bench/bench_service.py [--checkpoint C] [--rounds 15] [--threads 2]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()

    import numpy as np
    import torch
    from m2occ.codec import ENCODINGS, decode, encode
    from m2occ_client import Client, request_from_folder

    from model.predictor import Predictor, default_checkpoint
    from service.schemas import parse_proto
    from tests.integration.server_helpers import Server

    torch.set_num_threads(args.threads)
    ckpt = Path(args.checkpoint) if args.checkpoint else default_checkpoint()
    req = request_from_folder(SAMPLE, drop=["CAM_BACK"], vehicle_id="bench")
    predictor = Predictor.load(ckpt)
    parsed = parse_proto(req, 40_000_000)

    def in_process() -> np.ndarray:
        # what the server does per request, minus transport: decode the images, infer, encode
        p = parse_proto(req, 40_000_000)
        pred = predictor.predict(p.cameras)
        encode(pred.labels, "zstd")
        return pred.labels

    times: dict[str, list[float]] = {"in-process": [], "REST (JSON)": [], "REST (protobuf)": [], "gRPC": []}
    with Server(ckpt, "--threads", str(args.threads)) as server:
        rest = Client(server.url)
        rest_pb = Client(server.url, rest_format="protobuf")
        grpc_c = Client(grpc=server.grpc_target)
        paths = {"in-process": in_process, "REST (JSON)": lambda: rest.predict(req).labels,
                 "REST (protobuf)": lambda: rest_pb.predict(req).labels, "gRPC": lambda: grpc_c.predict(req).labels}
        ref = in_process()
        for name, fn in paths.items():  # warm-up, and all paths agree
            assert np.array_equal(fn(), ref), name
        for _ in range(args.rounds):
            for name, fn in paths.items():
                t = time.perf_counter()
                fn()
                times[name].append(time.perf_counter() - t)
        for c in (rest, rest_pb, grpc_c):
            c.close()

    base = statistics.median(times["in-process"])
    print(f"\ncheckpoint {ckpt.name}, {args.threads} torch threads, {args.rounds} interleaved rounds\n")
    print("| path | median ms | p90 ms | / in-process |")
    print("|---|---|---|---|")
    for name, ts in times.items():
        ts = sorted(ts)
        print(f"| {name} | {statistics.median(ts) * 1e3:.1f} | {ts[int(0.9 * (len(ts) - 1))] * 1e3:.1f} | "
              f"{statistics.median(ts) / base:.3f} |")

    labels = predictor.predict(parsed.cameras).labels
    raw = labels.nbytes
    print(f"\ngrid {list(labels.shape)} = {raw} bytes raw, {int((labels > 0).sum())} occupied voxels\n")
    print("| encoding | bytes | / raw | encode ms | decode ms |")
    print("|---|---|---|---|---|")
    for enc in ENCODINGS:
        data = encode(labels, enc)
        te, td = [], []
        for _ in range(50):
            t = time.perf_counter()
            encode(labels, enc)
            te.append(time.perf_counter() - t)
            t = time.perf_counter()
            decode(data, labels.shape, enc)
            td.append(time.perf_counter() - t)
        print(f"| {enc} | {len(data)} | 1/{raw / len(data):.0f} | {statistics.median(te) * 1e3:.3f} | "
              f"{statistics.median(td) * 1e3:.3f} |")


if __name__ == "__main__":
    main()
