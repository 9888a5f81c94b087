"""Benchmark: the live Foxglove viewer stays off the request path; what recordings cost a scoring run.

1. **A viewer that never reads.** Two instances of the same model on 127.0.0.1, one plain and one with
   ``--foxglove`` and a viewer subscribed to every topic that never reads its socket. The real nuScenes frame
   (six 1600x900 JPEGs, CAM_BACK missing) is sent in blocks of ``--block`` requests that alternate between the two
   (ABAB..., one request at a time), so drift hits both alike. Reported: every request's status, each instance's
   p50 latency and their ratio (target: within 5 %), the frames the viewer was sent and lost
   (``m2occ_foxglove_frames_total``).
2. **Recordings of scored frames.** ``m2occ score --protocol ablation --mcap`` on the first ``--scenes`` scenes of
   a dataset (4 settings each: 50 scenes = 200 frames): the recordings' write time as a share of the scoring time,
   both from the shard's index (``scoring_seconds``, ``recordings.seconds``), and the bytes written per frame.

    .venv/bin/python -m tests.bench.bench_foxglove [--requests 100] [--data data-cache/synth2] [--runtime openvino
        --precision int8]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0916_b5989651_mini-val"


def viewer_that_never_reads(args: argparse.Namespace) -> None:
    import httpx
    from websockets.sync.client import connect

    from m2occ.client import request_from_folder
    from tests.integration.server_helpers import Server, metric

    env = {"M2OCC_RUNTIME": args.runtime, "M2OCC_PRECISION": args.precision}
    common = ["--threads", str(args.threads)]
    req = request_from_folder(SAMPLE, drop=["CAM_BACK"]).SerializeToString()
    with Server(None, *common, env=env) as off, Server(None, *common, "--foxglove", "127.0.0.1:0", env=env) as on:
        ws = connect(f"ws://127.0.0.1:{on.foxglove_port}", subprotocols=["foxglove.websocket.v1"], max_size=None)
        json.loads(ws.recv())
        channels = json.loads(ws.recv())["channels"]
        ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": i, "channelId": c["id"]}
                                                                 for i, c in enumerate(channels)]}))
        # from here on the viewer reads nothing: its socket buffers fill, then its queue
        lat: dict[str, list[float]] = {"off": [], "on": []}
        codes: dict[str, list[int]] = {"off": [], "on": []}
        headers = {"content-type": "application/x-protobuf"}
        with httpx.Client(timeout=60) as http:
            for s in (off, on):  # warm both
                http.post(s.url + "/v1/occupancy", content=req, headers=headers)
            done = 0
            while done < args.requests:
                n = min(args.block, args.requests - done)
                for name, s in (("off", off), ("on", on)):
                    for _ in range(n):
                        t = time.perf_counter()
                        r = http.post(s.url + "/v1/occupancy", content=req, headers=headers)
                        lat[name].append(time.perf_counter() - t)
                        codes[name].append(r.status_code)
                done += n
        sent = metric(on.url, 'm2occ_foxglove_frames_total{outcome="sent"}')
        dropped = metric(on.url, 'm2occ_foxglove_frames_total{outcome="dropped"}')
        ws.close_socket() if hasattr(ws, "close_socket") else ws.socket.close()
    p50 = {k: statistics.median(v) * 1e3 for k, v in lat.items()}
    ok = {k: sum(c == 200 for c in v) for k, v in codes.items()}
    print(f"== a viewer that never reads ({args.requests} requests per instance, blocks of {args.block}, "
          f"{args.runtime}/{args.precision}, {args.threads} threads)")
    print(f"  --foxglove off: {ok['off']}/{args.requests} ok, p50 {p50['off']:.1f} ms")
    print(f"  --foxglove on:  {ok['on']}/{args.requests} ok, p50 {p50['on']:.1f} ms "
          f"(ratio {p50['on'] / p50['off']:.3f}; target <= 1.05)")
    print(f"  the viewer: {sent:.0f} frames sent (into its socket), {dropped:.0f} dropped and counted")


def recordings_of_scored_frames(args: argparse.Namespace) -> None:
    import pickle

    from m2occ.cli import main

    data = Path(args.data)
    with tempfile.TemporaryDirectory() as tmp:
        sub = Path(tmp) / "data"
        sub.mkdir()
        info = pickle.loads((data / "infos_val.pkl").read_bytes())
        info["infos"] = info["infos"][: args.scenes]
        for name in ("samples", "occ"):
            (sub / name).symlink_to((data / name).resolve())
        (sub / "infos_val.pkl").write_bytes(pickle.dumps(info))
        out, rec = Path(tmp) / "out", Path(tmp) / "rec"
        rc = main(["score", "--no-progress", "--data", str(sub), "--out", str(out), "--protocol", "ablation",
                   "--runtime", args.runtime, "--precision", args.precision, "--mcap", str(rec)])
        assert rc == 0, rc
        idx = json.loads((out / "index-0-of-1.json").read_text())
        files = list(rec.rglob("*.mcap"))
        frames = len(info["infos"]) * len(idx["settings"])
        size = sum(f.stat().st_size for f in files)
    r = idx["recordings"]
    print(f"== recordings of {frames} scored frames ({len(files)} files, {args.runtime}/{args.precision})")
    print(f"  scoring {idx['scoring_seconds']:.1f} s, writing the recordings {r['seconds']:.1f} s: "
          f"{100 * r['seconds'] / idx['scoring_seconds']:.1f} % of the scoring time")
    print(f"  {size / frames / 1024:.0f} KiB per frame ({size / 2**20:.1f} MiB in all)")


def main_() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--requests", type=int, default=100)
    ap.add_argument("--block", type=int, default=10, help="requests per block before switching instance")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runtime", default="openvino")
    ap.add_argument("--precision", default="int8")
    ap.add_argument("--data", default=str(REPO / "data-cache" / "synth2"), help="dataset for the recordings part")
    ap.add_argument("--scenes", type=int, default=50)
    ap.add_argument("--skip", choices=["viewer", "recordings"], default=None)
    args = ap.parse_args()
    if args.skip != "viewer":
        viewer_that_never_reads(args)
    if args.skip != "recordings":
        recordings_of_scored_frames(args)


if __name__ == "__main__":
    main_()
