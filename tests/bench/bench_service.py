"""Benchmark: in-process vs REST vs gRPC end to end, the server's per-stage times, image decoding, encodings.

Same input for all (the real nuScenes sample, six 1600x900 JPEGs with CAM_BACK missing), same checkpoint
(default: the shipped model), one run, interleaved rounds so drift hits every path alike; medians and
ratios. The server runs in a subprocess on 127.0.0.1 with the same torch thread count as the in-process
run. Reported:
* end-to-end latency per path, and the server's own stage times (parse, decode, preprocess, inference,
  encode, from the replies' ``timing_ms``); the goal: decode + preprocess <= 15 % of inference;
* decoding the frame: full decode + resize, one thread (what the server did before) vs DCT-scaled decode
  at the input size, one thread and in parallel (what it does now);
* the grid encodings: bytes and encode/decode ms on the real prediction.

    .venv/bin/python -m tests.bench.bench_service [--checkpoint C] [--rounds 15] [--threads 2] [--runtime R] [--precision P]

``--runtime`` (model.inference.runtime; default eager) is used by the server and the in-process path alike.
"""

from __future__ import annotations

import argparse
import io
import statistics
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"


def _median_ms(ts: list[float]) -> float:
    return statistics.median(ts) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runtime", default="eager", help="m2occ.model.inference.runtime for the server and in-process "
                    "(default eager)")
    ap.add_argument("--precision", default="fp32",
                    help="and its precision (default fp32; --runtime auto --precision auto is the service's default)")
    args = ap.parse_args()

    from concurrent.futures import ThreadPoolExecutor

    import numpy as np
    import torch
    from PIL import Image

    from m2occ.client import Client, request_from_folder
    from m2occ.model.predictor import CameraInput, CameraSet, Predictor, default_checkpoint
    from m2occ.proto.codec import ENCODINGS, decode, encode
    from m2occ.service.decode import decode_all, decode_image
    from tests.integration.server_helpers import Server

    torch.set_num_threads(args.threads)
    ckpt = Path(args.checkpoint) if args.checkpoint else default_checkpoint()
    req = request_from_folder(SAMPLE, drop=["CAM_BACK"], vehicle_id="bench")
    predictor = Predictor.load(ckpt, runtime=args.runtime, precision=args.precision, threads=args.threads)
    h, w = predictor.cfg.image_size
    pool = ThreadPoolExecutor(6)
    present = [c for c in req.cameras if c.image]

    def camera_set(images) -> CameraSet:
        it = iter(images)
        return CameraSet([CameraInput(c.name, next(it) if c.image else None, c.width, c.height,
                                      np.reshape(c.intrinsics, (3, 3)), np.reshape(c.sensor2lidar, (4, 4)))
                          for c in req.cameras])

    def in_process() -> np.ndarray:
        # what the server does per request, minus transport: decode the images, infer, encode
        decoded = decode_all(pool, [(c.image, c.name) for c in present], 40_000_000, (w, h))
        pred = predictor.predict(camera_set(d.image for d in decoded))
        encode(pred.labels, "zstd")
        return pred.labels

    times: dict[str, list[float]] = {"in-process": [], "REST (JSON)": [], "REST (protobuf)": [], "gRPC": []}
    stages: dict[str, list[float]] = {}
    with Server(ckpt, "--threads", str(args.threads), "--runtime", args.runtime, "--precision", args.precision) as server:
        rest = Client(server.url, retry=None)
        rest_pb = Client(server.url, rest_format="protobuf", retry=None)
        grpc_c = Client(grpc=server.grpc_target, retry=None)

        def timed_rest():
            r = rest.predict(req)
            for k, v in r.timing_ms.items():
                stages.setdefault(k, []).append(v / 1e3)
            return r.labels

        paths = {"in-process": in_process, "REST (JSON)": timed_rest,
                 "REST (protobuf)": lambda: rest_pb.predict(req).labels, "gRPC": lambda: grpc_c.predict(req).labels}
        ref = in_process()
        for name, fn in paths.items():  # warm-up, and all paths agree
            assert np.array_equal(fn(), ref), name
        stages.clear()
        for _ in range(args.rounds):
            for name, fn in paths.items():
                t = time.perf_counter()
                fn()
                times[name].append(time.perf_counter() - t)
        for c in (rest, rest_pb, grpc_c):
            c.close()

    base = statistics.median(times["in-process"])
    print(f"\ncheckpoint {ckpt.name}, runtime {predictor.runtime.name}/{predictor.runtime.precision} (asked "
          f"{args.runtime}/{args.precision}), {args.threads} torch threads, {args.rounds} interleaved "
          "rounds\n")
    print("| path | median ms | p90 ms | / in-process |")
    print("|---|---|---|---|")
    for name, ts in times.items():
        ts = sorted(ts)
        print(f"| {name} | {_median_ms(ts):.1f} | {ts[int(0.9 * (len(ts) - 1))] * 1e3:.1f} | "
              f"{statistics.median(ts) / base:.3f} |")

    print("\nserver stages (REST JSON, medians):\n")
    print("| stage | ms |")
    print("|---|---|")
    for k, v in stages.items():
        print(f"| {k} | {_median_ms(v):.1f} |")
    dec, pre, inf = (_median_ms(stages[k]) for k in ("decode", "preprocess", "inference"))
    print(f"\ndecode + preprocess = {dec + pre:.1f} ms = {100 * (dec + pre) / inf:.1f} % of the inference "
          f"({inf:.1f} ms); goal <= 15 %")

    full_1, fast_1, fast_par = [], [], []
    for _ in range(args.rounds):
        t = time.perf_counter()
        for c in present:
            Image.open(io.BytesIO(c.image)).convert("RGB").resize((w, h), Image.BILINEAR)
        full_1.append(time.perf_counter() - t)
        t = time.perf_counter()
        for c in present:
            decode_image(c.image, c.name, 40_000_000, (w, h))
        fast_1.append(time.perf_counter() - t)
        t = time.perf_counter()
        decode_all(pool, [(c.image, c.name) for c in present], 40_000_000, (w, h))
        fast_par.append(time.perf_counter() - t)
    print(f"\ndecoding {len(present)} JPEGs of 1600x900 to the {w}x{h} input:\n")
    print("| decode | median ms | / full |")
    print("|---|---|---|")
    for name, ts in (("full decode + resize, 1 thread", full_1), ("DCT-scaled, 1 thread", fast_1),
                     ("DCT-scaled, parallel", fast_par)):
        print(f"| {name} | {_median_ms(ts):.1f} | {statistics.median(ts) / statistics.median(full_1):.2f} |")

    labels = ref
    raw = labels.nbytes
    print(f"\ngrid {list(labels.shape)} = {raw} bytes raw, {int((labels > 0).sum())} occupied voxels\n")
    print("| encoding | bytes | bytes / raw | encode ms | decode ms |")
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
        print(f"| {enc} | {len(data)} | {len(data) / raw:.3f} | {statistics.median(te) * 1e3:.3f} | "
              f"{statistics.median(td) * 1e3:.3f} |")
    pool.shutdown()


if __name__ == "__main__":
    main()
