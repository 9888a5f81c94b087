"""The ``m2occ`` command line: one argparse tree; each subcommand imports its implementation lazily.

This is the one place that ties the parts together (model, service, clients): the model package's
library code never imports the service, and starting ``m2occ --help`` imports no torch.
"""

from __future__ import annotations

import argparse
import sys


def _options(cls, args: argparse.Namespace):
    """The options dataclass ``cls`` from the parsed flags of the same names."""
    return cls(**{k: v for k, v in vars(args).items() if k in cls.__dataclass_fields__})


def _print_settings(results: dict) -> None:
    for r in results["settings"]:
        print(f"{r['name']:24s} IoU {r['iou']:6.2f}  mIoU {r['miou']:6.2f}")


def _cmd_info(args: argparse.Namespace) -> int:
    from model.config import get_config, variant_config
    from model.network import M2Occ

    cfg = variant_config(get_config(args.config), args.variant)
    model = M2Occ(cfg)
    n = sum(p.numel() for p in model.parameters())
    nb = sum(p.numel() for p in model.backbone.parameters())
    print(f"config {cfg.name} variant {args.variant}: {n / 1e6:.2f} M parameters ({nb / 1e6:.2f} M in the backbone)")
    print(f"input {cfg.image_size[0]}x{cfg.image_size[1]} (HxW), grid {cfg.grid_size}, voxel {cfg.voxel_size} m")
    print(f"cameras {list(cfg.camera_names)}")
    return 0


def _cmd_synth(args: argparse.Namespace) -> int:
    from model.data.synth import generate, stats_markdown, write_stats

    if args.stats:
        print(stats_markdown(write_stats(args.stats, args.split)), end="")
        print(f"wrote {args.stats}/stats_{args.split}.md and .json")
        return 0
    if args.n is None or args.out is None:
        raise SystemExit("m2occ synth: give --n N and --out DIR (or --stats DIR)")
    path = generate(args.out, args.n, args.split, args.width, args.height, args.workers, args.seed)
    print(f"wrote {args.n} {args.split} scenes; info file {path}; statistics in {args.out}/stats_{args.split}.md")
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    from model.train import TrainOptions, train

    path = train(_options(TrainOptions, args))
    print(f"checkpoint {path}")
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    import json

    from model.evaluate import evaluate, write_reports

    results = evaluate(args.checkpoint, args.data, args.protocol, args.split, args.limit, args.seed,
                       progress=not args.no_progress)
    compare = [json.loads(open(p).read()) for p in args.compare]
    write_reports(results, args.out, compare)
    _print_settings(results)
    print(f"wrote {args.out}/results.json, results.md, results.csv, iou_vs_missing.png")
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from model import render

    if args.strip:
        return _render_strip(args)
    if not args.grid:
        raise SystemExit("m2occ render: give --grid FILE (or --strip with --data)")
    labels = _read_grid(args.grid)
    out = args.out or str(args.grid).rsplit(".", 1)[0] + ".png"
    if args.view == "bev":
        img = render.bev(labels, args.scale)
    elif args.view == "3d":
        img = render.perspective(labels)
    else:
        img = render._hstack([render.bev(labels, max(1, 480 // labels.shape[1])), render.perspective(labels)])
    render.save_png(img, out)
    print(f"wrote {out}")
    return 0


def _read_grid(path: str):
    import numpy as np

    from model.data.nuscenes import load_occ3d, load_surroundocc_labels

    if path.endswith(".npz"):
        with np.load(path, allow_pickle=False) as z:
            if "semantics" in z:
                return load_occ3d(path)[0]
            return z["labels"] if "labels" in z else z[list(z.keys())[0]]
    arr = np.load(path, allow_pickle=False)
    if arr.ndim == 2 and arr.shape[1] == 4:
        return load_surroundocc_labels(path)
    return arr


def _render_strip(args: argparse.Namespace) -> int:
    from pathlib import Path

    import numpy as np
    from PIL import Image

    from model import checkpoint, render
    from model.data.nuscenes import OccupancyDataset, load_infos, normalize_images
    from model.evaluate import predict_settings

    data = Path(args.data)
    infos = load_infos(data / f"infos_{args.split}.pkl", data)
    info = infos[args.index]
    missing = set(args.missing.split(",")) if args.missing else set()
    images = {cam: np.asarray(Image.open(p).convert("RGB")) for cam, p in info.image_paths.items()}
    grids = []
    for ck in args.checkpoints:
        loaded = checkpoint.load(ck)
        ds = OccupancyDataset([info], loaded.config)
        sample = ds[0]
        if not grids and "labels" in sample:
            grids.append(("ground truth", sample["labels"].numpy()))
        import torch

        mask = torch.tensor([c not in missing for c in loaded.config.camera_names])
        pred = predict_settings(loaded.model, normalize_images(sample["images"]), sample["lidar2img"], [mask])[0]
        grids.append((f"{loaded.variant}" + (f" ({', '.join(sorted(missing))} missing)" if missing else ""),
                      pred.numpy()))
    img = render.strip(images, missing, grids)
    leg = render.legend(img.shape[1])
    img = np.concatenate([img, leg], 0)
    out = args.out or "strip.png"
    render.save_png(img, out)
    print(f"wrote {out}")
    return 0


def _cmd_serve(args: argparse.Namespace) -> int:
    from service.server import main as serve_main
    from service.settings import settings_from_args

    return serve_main(settings_from_args(args))


def _cmd_predict(args: argparse.Namespace) -> int:
    import numpy as np
    from m2occ_client import Client, M2OccClientError, camera, request_from_folder
    from m2occ_client.request import make_request

    drop = [c for c in args.drop.split(",") if c]
    meta = dict(vehicle_id=args.vehicle_id, encoding=args.encoding, return_confidence=args.confidence)
    if args.folder:
        req = request_from_folder(args.folder, drop=drop, **meta)
    elif args.image:
        cams = []
        for spec in args.image:
            name, _, path = spec.partition("=")
            cams.append(camera(name, None if name in drop else path))
        req = make_request(cams, rig=args.rig, **meta)
    else:
        raise SystemExit("m2occ predict: give --folder DIR or --image CAM=PATH ...")
    kw = dict(grpc=args.grpc) if args.grpc else dict(url=args.server)
    try:
        with Client(**kw, token=args.token, tls_ca=args.tls_ca, timeout=args.timeout) as client:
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
    if args.render:
        from model import render

        render.save_png(render._hstack([render.bev(res.labels, max(1, 480 // res.labels.shape[1])),
                                        render.perspective(res.labels)]), args.render)
        print(f"wrote {args.render}")
    return 0


def _cmd_monitor(args: argparse.Namespace) -> int:
    from m2occ_monitor.aggregate import Thresholds
    from m2occ_monitor.run import MonitorOptions, run

    th = Thresholds(window=args.window, warn_share=args.warn_share, min_frames=args.min_frames,
                    stale_s=args.stale_seconds, rate_window_s=args.rate_window)
    return run(MonitorOptions(prefix=args.prefix, mode=args.mode, connect=args.connect, listen=args.listen,
                              host=args.host, http_port=args.http_port, tui=not args.no_tui, thresholds=th))


def _cmd_fleet_sim(args: argparse.Namespace) -> int:
    import json

    from m2occ_monitor.fleet_sim import load_script, simulate

    target = {"grpc": args.grpc} if args.grpc else {"url": args.server}
    stats = simulate(target, args.vehicles, args.rate, args.duration, load_script(args.script), args.folder,
                     args.seed, token=args.token)
    print(json.dumps(stats.summary()))
    return 0 if stats.ok else 1


def _cmd_score(args: argparse.Namespace) -> int:
    from model.score import ScoreOptions, score

    path = score(_options(ScoreOptions, args))
    print(f"wrote {path}")
    return 0


def _cmd_score_merge(args: argparse.Namespace) -> int:
    from model.score import merge

    res = merge(args.out, args.shard_dirs or None)
    _print_settings(res)
    print(f"{len(res['errors'])} samples failed; wrote {args.out}/results.json, results.md, results.csv, iou_vs_missing.png")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="m2occ",
        description="M²-Occ Serve: 3D semantic occupancy from surround cameras that keeps working when cameras fail.",
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    info = sub.add_parser("info", help="print a model config's sizes and parameter count",
                          description="Build a model config and print its parameter count, input size and grid.")
    info.add_argument("--config", default="small", choices=["paper", "small", "tiny"], help="model config")
    info.add_argument("--variant", default="mmr_fmm",
                      choices=["baseline", "baseline_rvm", "mmr", "mmr_fmm", "mmr_fmm_multi"],
                      help="which ablation flags (default: the full M²-Occ, MMR + single-proto FMM)")
    info.set_defaults(func=_cmd_info)

    synth = sub.add_parser(
        "synth", help="generate the synthetic benchmark (street scenes rendered through the nuScenes rig)",
        description="Procedural street scenes (straight and curved streets, junctions, parking lots, open roads; "
        "sloped, rolling ground; traffic ahead and behind) ray-cast through the real nuScenes 6-camera calibration "
        "tilted per scene by up to 1 degree. Labels on SurroundOcc's 200x200x16 grid are the surfaces camera rays "
        "hit, free space they cross, and 255 where no ray of any camera reached (Occ3D's camera mask). Written in "
        "the SurroundOcc layout (DIR/samples/<CAM>/*.jpg, DIR/occ/*.npz, DIR/infos_<split>.pkl) with a statistics "
        "report DIR/stats_<split>.md. Deterministic from the seed. Format v2: v1 folders are refused.",
    )
    synth.add_argument("--n", type=int, help="number of scenes")
    synth.add_argument("--split", choices=["train", "val", "test"], default="train")
    synth.add_argument("--out", help="dataset folder (created; other splits are kept)")
    synth.add_argument("--stats", metavar="DIR",
                       help="only (re)write and print the statistics report of DIR's --split: occupied/visible "
                       "shares per class, and per camera the share of occupied voxels only it sees")
    synth.add_argument("--width", type=int, default=320, help="rendered image width (default 320)")
    synth.add_argument("--height", type=int, default=180, help="rendered image height (default 180)")
    synth.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    synth.add_argument("--seed", type=int, default=0, help="base seed: another seed gives another dataset")
    synth.set_defaults(func=_cmd_synth)

    tr = sub.add_parser(
        "train", help="train a model variant (resumable)",
        description="Train one variant with AdamW + warm-up/cosine, grad clip 35, Random View Masking; "
        "resumes from OUT/state.* when present. Writes OUT/model.safetensors (+ .json), losses.csv, loss_curve.png.",
    )
    tr.add_argument("--config", default="small", choices=["paper", "small", "tiny"])
    tr.add_argument("--variant", default="mmr_fmm",
                    choices=["baseline", "baseline_rvm", "mmr", "mmr_fmm", "mmr_fmm_multi"],
                    help="baseline = SurroundOcc on full views; baseline_rvm = same with random view masking; "
                    "mmr / mmr_fmm / mmr_fmm_multi = the paper's ablation rows (default mmr_fmm = M²-Occ)")
    tr.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    tr.add_argument("--split", default="train")
    tr.add_argument("--out", required=True, help="run folder")
    tr.add_argument("--steps", type=int, default=1000)
    tr.add_argument("--batch-size", type=int, default=2)
    tr.add_argument("--lr", type=float, default=2e-4)
    tr.add_argument("--backbone-lr-mult", type=float, default=0.1)
    tr.add_argument("--weight-decay", type=float, default=0.01)
    tr.add_argument("--warmup", type=int, default=50, help="linear warm-up steps")
    tr.add_argument("--clip", type=float, default=35.0, help="gradient norm clip")
    tr.add_argument("--rvm", default="0:0.2,1:0.35,2:0.2,3:0.1,4:0.1,5:0.05",
                    help="distribution of the number of dropped views k, 'k:p,...' (ignored for baseline)")
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--save-every", type=int, default=100, help="steps between resumable saves")
    tr.add_argument("--threads", type=int, default=0, help="torch threads (0 = torch default)")
    tr.add_argument("--class-weights", action="store_true",
                    help="weight CE by 1/log(class frequency); off by default, as in SurroundOcc's official "
                    "config (its CE is unweighted)")
    tr.add_argument("--max-minutes", type=float, default=0.0, help="stop (and save) after this wall time")
    tr.add_argument("--no-progress", dest="progress", action="store_false")
    tr.set_defaults(func=_cmd_train)

    ev = sub.add_parser(
        "eval", help="run the paper's missing-view evaluation protocol",
        description="Evaluate a checkpoint with SurroundOcc's metric under the paper's settings: full view, each "
        "single camera missing, and k = 1..5 random missing views (fixed seeds). Writes DIR/results.json, "
        "results.md (Table I layout), results.csv and iou_vs_missing.png.",
    )
    ev.add_argument("--checkpoint", required=True, help="model .safetensors (with its .json sidecar)")
    ev.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    ev.add_argument("--split", default="val")
    ev.add_argument("--protocol", default="paper", choices=["paper", "single", "dropout", "full", "ablation"],
                    help="paper = full + each camera missing + k = 1..5 random; ablation = full, CAM_BACK, k = 3")
    ev.add_argument("--out", required=True, help="results folder")
    ev.add_argument("--limit", type=int, default=0, help="only the first N samples (0 = all)")
    ev.add_argument("--seed", type=int, default=0, help="seed of the random dropout settings")
    ev.add_argument("--compare", nargs="*", default=[], help="other results.json files to draw in the plot")
    ev.add_argument("--no-progress", action="store_true")
    ev.set_defaults(func=_cmd_eval)

    rd = sub.add_parser(
        "render", help="draw an occupancy grid (BEV / 3D) or a comparison strip as PNG",
        description="Draw a grid (.npy dense [X,Y,Z] or SurroundOcc (N,4), .npz with 'labels' or Occ3D "
        "'semantics') in the paper's class colours, or with --strip the cameras (missing greyed out), the ground "
        "truth and each checkpoint's prediction side by side.",
    )
    rd.add_argument("--grid", help="grid file to draw")
    rd.add_argument("--view", choices=["bev", "3d", "both"], default="both")
    rd.add_argument("--scale", type=int, default=3, help="BEV pixels per voxel")
    rd.add_argument("--out", help="PNG path (default: next to the grid / strip.png)")
    rd.add_argument("--strip", action="store_true", help="comparison strip of checkpoints on one dataset sample")
    rd.add_argument("--data", help="dataset folder (for --strip)")
    rd.add_argument("--split", default="val")
    rd.add_argument("--index", type=int, default=0, help="sample index (for --strip)")
    rd.add_argument("--missing", default="", help="cameras to drop, comma separated (for --strip)")
    rd.add_argument("--checkpoints", nargs="*", default=[], help="checkpoints to compare (for --strip)")
    rd.set_defaults(func=_cmd_render)

    pr = sub.add_parser(
        "predict", help="send one frame to a running service (REST or gRPC) and save the grid",
        description="Build a request from a nuScenes-layout sample folder (its calibration.json and images) or from "
        "image files with a rig profile, send it with the Python SDK, print per-view status and timings, and "
        "optionally save the grid (.npy) and a picture (.png).",
    )
    pr.add_argument("--server", default="http://127.0.0.1:8080", help="REST base URL (default http://127.0.0.1:8080)")
    pr.add_argument("--grpc", help="gRPC host:port instead of REST")
    pr.add_argument("--folder", help="sample folder with calibration.json (or samples/<CAM>/ images)")
    pr.add_argument("--image", action="append", help="CAM=PATH, repeatable (calibrated by --rig)")
    pr.add_argument("--rig", default="nuscenes", help="rig profile for --image (default nuscenes)")
    pr.add_argument("--drop", default="", help="cameras to send as missing, comma separated, e.g. CAM_BACK")
    pr.add_argument("--vehicle-id", default="cli")
    pr.add_argument("--encoding", default="zstd", choices=["zstd", "lz4", "rle", "sparse", "raw"])
    pr.add_argument("--confidence", action="store_true", help="also ask for per-voxel confidence")
    pr.add_argument("--token", default=None, help="bearer token")
    pr.add_argument("--tls-ca", default=None, help="CA certificate (PEM) for https / TLS gRPC")
    pr.add_argument("--timeout", type=float, default=30.0, help="seconds (also sent as the deadline)")
    pr.add_argument("--out", help="save the grid as .npy (uint8 [X, Y, Z])")
    pr.add_argument("--render", help="save a BEV + 3D picture of the grid (.png)")
    pr.set_defaults(func=_cmd_predict)

    mo = sub.add_parser(
        "monitor", help="fleet monitor: camera dropout per vehicle, service instances (terminal + web page)",
        description="Subscribe to the service's Zenoh events (fleet frames and missing views, health, liveliness with "
        "history) and show per-vehicle, per-camera dropout with alert levels: WARN when a camera is missing in more than "
        "--warn-share of the last --window frames, ERROR when in all of them, STALE when a vehicle sent nothing for "
        "--stale-seconds. Live terminal table, JSON at /api/fleet, a web page at /.",
    )
    mo.add_argument("--mode", choices=["peer", "client"], default="peer", help="Zenoh mode (client: via a router)")
    mo.add_argument("--connect", action="append", default=[], help="Zenoh endpoint, e.g. tcp/127.0.0.1:7447")
    mo.add_argument("--listen", action="append", default=[], help="Zenoh endpoint to listen on")
    mo.add_argument("--prefix", default="m2occ", help="key prefix (default m2occ)")
    mo.add_argument("--host", default="127.0.0.1", help="web page bind address")
    mo.add_argument("--http-port", type=int, default=8090, help="web page port (0 = any)")
    mo.add_argument("--window", type=int, default=50, help="frames per vehicle in the sliding window")
    mo.add_argument("--warn-share", type=float, default=0.2, help="WARN above this share of missing frames")
    mo.add_argument("--min-frames", type=int, default=5, help="frames needed before ERROR")
    mo.add_argument("--stale-seconds", type=float, default=10.0, help="STALE after this long without frames")
    mo.add_argument("--rate-window", type=float, default=60.0, help="seconds of the rate window")
    mo.add_argument("--no-tui", action="store_true", help="no terminal table (web page and API only)")
    mo.set_defaults(func=_cmd_monitor)

    fs = sub.add_parser(
        "fleet-sim", help="simulated vehicles sending real requests with scripted camera failures",
        description="N vehicles send frames at --rate Hz for --duration s to a running service. By default vehicle 1 "
        "loses CAM_BACK, vehicle 2's CAM_FRONT_LEFT flickers, vehicle 3 loses CAM_BACK and CAM_BACK_LEFT; --script "
        "FILE gives a JSON list of {vehicle, camera, mode: dark|flicker, start_s, end_s, p}.",
    )
    fs.add_argument("--server", default="http://127.0.0.1:8080", help="REST base URL")
    fs.add_argument("--grpc", help="gRPC host:port instead of REST")
    fs.add_argument("--vehicles", type=int, default=4)
    fs.add_argument("--rate", type=float, default=1.0, help="frames per second per vehicle")
    fs.add_argument("--duration", type=float, default=30.0, help="seconds")
    fs.add_argument("--script", help="failure script (JSON)")
    fs.add_argument("--folder", help="real sample folder (calibration.json + images); default synthetic images")
    fs.add_argument("--seed", type=int, default=0)
    fs.add_argument("--token", help="bearer token")
    fs.set_defaults(func=_cmd_fleet_sim)

    sc = sub.add_parser(
        "score", help="batch-score a dataset, sharded and resumable (Kubernetes Indexed Job friendly)",
        description="Score every sample of a dataset under --drop or a --protocol, in-process or against a running "
        "service (--server URL / --grpc HOST:PORT). --shard i/n defaults to JOB_COMPLETION_INDEX / M2OCC_SHARDS. "
        "Outputs (per sample: the encoded grid and view statuses; per shard: an index with confusion counts) are "
        "written atomically; a rerun skips what exists and verifies. Merge the shards with m2occ score-merge.",
    )
    sc.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    sc.add_argument("--split", default="val")
    sc.add_argument("--out", required=True, help="output folder (shared by all shards)")
    sc.add_argument("--checkpoint", default=None, help="model (default: the shipped one)")
    sc.add_argument("--drop", default="", help="cameras missing in every sample, comma separated")
    sc.add_argument("--protocol", default="", choices=["", "single", "dropout", "paper", "full", "ablation"],
                    help="instead of --drop: the settings of m2occ eval")
    sc.add_argument("--shard", default="", help="i/n (default: $JOB_COMPLETION_INDEX/$M2OCC_SHARDS, else 0/1)")
    sc.add_argument("--server", default=None, help="score through a running service's REST API")
    sc.add_argument("--grpc", default=None, help="score through a running service's gRPC API")
    sc.add_argument("--token", default=None, help="bearer token for --server/--grpc")
    sc.add_argument("--batch-size", type=int, default=4, help="requests in flight with --server/--grpc")
    sc.add_argument("--workers", type=int, default=2, help="sample-loading threads")
    sc.add_argument("--seed", type=int, default=0, help="seed of the dropout settings")
    sc.add_argument("--no-progress", dest="progress", action="store_false")
    sc.set_defaults(func=_cmd_score)

    sm = sub.add_parser(
        "score-merge", help="merge the shards of a scoring run into results.json/md/csv/png",
        description="Sum the confusion counts of every index-*-of-*.json (checking they come from one run with all "
        "shards present) into the same reports as m2occ eval.",
    )
    sm.add_argument("--out", required=True, help="the run's output folder (reports are written here)")
    sm.add_argument("shard_dirs", nargs="*", help="other folders holding index files (default: --out)")
    sm.set_defaults(func=_cmd_score_merge)

    from service.settings import add_serve_arguments

    sv = sub.add_parser(
        "serve", help="run the REST + gRPC inference service",
        description="Serve the model over REST (FastAPI/uvicorn) and gRPC (grpc.aio) in one process. Every flag "
        "can also be set by an M2OCC_* environment variable (--http-port -> M2OCC_HTTP_PORT).",
    )
    add_serve_arguments(sv)
    sv.set_defaults(func=_cmd_serve)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return int(args.func(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
