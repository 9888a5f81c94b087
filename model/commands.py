"""The model's subcommands of ``m2occ``: info, synth, train, eval, render, score, score-merge, export, accuracy,
convert.

Each ``add_*`` function is an entry point of the ``m2occ.commands`` group (see ``m2occ.cli``): it adds
one parser and its handler. Building a parser imports nothing heavy (choices come from
``m2occ.model.network.config``, defaults from ``m2occ.model.jobs.options``); the handler imports its implementation.
Errors users can fix are ``m2occ.model.errors`` types, which ``m2occ`` prints as one line (exit 2).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from m2occ.model.errors import CheckpointError, DataError
from m2occ.model.jobs.options import (
    AMP_MODES,
    DEVICES,
    FMM_INITS,
    PRECISIONS,
    RUNTIMES,
    ScoreOptions,
    TrainOptions,
    default,
    from_args,
)
from m2occ.model.network.config import CONFIGS, PROTOCOLS, RECIPES, VARIANTS

Sub = argparse._SubParsersAction


def _print_settings(results: dict) -> None:
    for r in results["settings"]:
        print(f"{r['name']:24s} IoU {r['iou']:6.2f}  mIoU {r['miou']:6.2f}")


def _existing_file(path: str, flag: str) -> Path:
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(flag, f"{path}: no such file") if flag == "--checkpoint" else DataError(
            flag, f"{path}: no such file")
    return p


def _checkpoint_or_default(path: str | None) -> Path:
    """``--checkpoint`` when given (it must exist), else the shipped default model."""
    from m2occ.model.inference.predictor import default_checkpoint

    return _existing_file(path, "--checkpoint") if path else default_checkpoint()


def _dataset(path: str, split: str, flag: str = "--data") -> Path:
    d = Path(path)
    if not (d / f"infos_{split}.pkl").is_file():
        raise DataError(flag, f"{path}: no infos_{split}.pkl there (expected a SurroundOcc-layout dataset folder)")
    return d


def _runtime_flags(p: argparse.ArgumentParser, runtime: str = "eager", precision: str = "fp32") -> None:
    p.add_argument("--runtime", default=runtime, choices=RUNTIMES,
                   help="where the forward pass runs (m2occ.model.inference.runtime): eager; compile = inductor on the static "
                   "graph; "
                   f"openvino / onnxruntime = the exported ONNX graph; auto = the fastest here (default {runtime})")
    p.add_argument("--precision", default=precision, choices=PRECISIONS,
                   help=f"fp32 or bf16 (autocast); auto = bf16 where the hardware computes it (default {precision})")


# ---- info ------------------------------------------------------------------------------------------
def _cmd_info(args: argparse.Namespace) -> int:
    from m2occ.model.network.config import get_config, variant_config
    from m2occ.model.network.m2occ import M2Occ

    cfg = variant_config(get_config(args.config), args.variant)
    model = M2Occ(cfg)
    n = sum(p.numel() for p in model.parameters())
    nb = sum(p.numel() for p in model.backbone.parameters())
    print(f"config {cfg.name} variant {args.variant}: {n / 1e6:.2f} M parameters ({nb / 1e6:.2f} M in the backbone)")
    print(f"input {cfg.image_size[0]}x{cfg.image_size[1]} (HxW), grid {cfg.grid_size}, voxel {cfg.voxel_size} m")
    print(f"cameras {list(cfg.camera_names)}")
    return 0


def add_info(sub: Sub) -> None:
    p = sub.add_parser("info", help="print a model config's sizes and parameter count",
                       description="Build a model config and print its parameter count, input size and grid.")
    p.add_argument("--config", default="small", choices=sorted(CONFIGS), help="model config (default small)")
    p.add_argument("--variant", default="mmr_fmm", choices=VARIANTS,
                   help="which ablation flags (default: the full M²-Occ, MMR + single-proto FMM)")
    p.set_defaults(func=_cmd_info)


# ---- synth -----------------------------------------------------------------------------------------
def _cmd_synth(args: argparse.Namespace) -> int:
    from m2occ.model.data.synth import generate, stats_markdown, write_stats

    if args.stats:
        print(stats_markdown(write_stats(args.stats, args.split)), end="")
        print(f"wrote {args.stats}/stats_{args.split}.md and .json")
        return 0
    if args.n is None or args.out is None:
        raise DataError("--n", "give --n N and --out DIR (or --stats DIR)")
    path = generate(args.out, args.n, args.split, args.width, args.height, args.workers, args.seed,
                    progress=not args.no_progress)
    print(f"wrote {args.n} {args.split} scenes; info file {path}; statistics in {args.out}/stats_{args.split}.md")
    return 0


def add_synth(sub: Sub) -> None:
    p = sub.add_parser(
        "synth", help="generate the synthetic benchmark (street scenes rendered through the nuScenes rig)",
        description="Procedural street scenes (straight and curved streets, junctions, parking lots, open roads; "
        "sloped, rolling ground; traffic ahead and behind) ray-cast through the real nuScenes 6-camera calibration "
        "tilted per scene by up to 1 degree. Labels on SurroundOcc's 200x200x16 grid are the surfaces camera rays "
        "hit, free space they cross, and 255 where no ray of any camera reached (Occ3D's camera mask). Written in "
        "the SurroundOcc layout (DIR/samples/<CAM>/*.jpg, DIR/occ/*.npz, DIR/infos_<split>.pkl) with a statistics "
        "report DIR/stats_<split>.md. Deterministic from the seed. Format v2: v1 folders are refused.",
    )
    p.add_argument("--n", type=int, help="number of scenes")
    p.add_argument("--split", choices=["train", "val", "test"], default="train")
    p.add_argument("--out", help="dataset folder (created; other splits are kept)")
    p.add_argument("--stats", metavar="DIR",
                   help="only (re)write and print the statistics report of DIR's --split: occupied/visible "
                   "shares per class, and per camera the share of occupied voxels only it sees")
    p.add_argument("--width", type=int, default=320, help="rendered image width (default 320)")
    p.add_argument("--height", type=int, default=180, help="rendered image height (default 180)")
    p.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    p.add_argument("--seed", type=int, default=0, help="base seed: another seed gives another dataset")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_synth)


# ---- train -----------------------------------------------------------------------------------------
def _cmd_train(args: argparse.Namespace) -> int:
    from m2occ.model.network.config import get_config
    from m2occ.model.training.train import train

    get_config(args.config)  # a config that is neither a name nor a config file is refused before anything runs
    _dataset(args.data, args.split)
    path = train(from_args(TrainOptions, args))
    print(f"checkpoint {path}")
    return 0


def add_train(sub: Sub) -> None:
    d = TrainOptions
    p = sub.add_parser(
        "train", help="train a model variant (resumable; data-parallel under torchrun)",
        description="Train one variant with AdamW + warm-up/cosine, grad clip 35, Random View Masking; "
        "resumes from OUT/state.* when present. Writes OUT/model.safetensors (+ .json), losses.csv, loss_curve.png. "
        "Under torchrun (torchrun --nproc-per-node K $(which m2occ) train ...) it is data-parallel: the global "
        "--batch-size is split across the K ranks, rank 0 writes.",
    )
    p.add_argument("--config", default=default(d, "config"),
                   help=f"model config: {', '.join(sorted(CONFIGS))}, or a config .json file (default "
                   f"{default(d, 'config')}); paper is SurroundOcc's network, which --init from a converted "
                   "SurroundOcc checkpoint (m2occ convert surroundocc) starts from its published weights")
    p.add_argument("--variant", default=default(d, "variant"), choices=VARIANTS,
                   help="baseline = SurroundOcc on full views; baseline_rvm = same with random view masking; "
                   "mmr / mmr_fmm / mmr_fmm_multi = the paper's ablation rows (default mmr_fmm = M²-Occ)")
    p.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    p.add_argument("--split", default=default(d, "split"))
    p.add_argument("--out", required=True, help="run folder")
    p.add_argument("--steps", type=int, default=default(d, "steps"))
    p.add_argument("--batch-size", type=int, default=default(d, "batch_size"))
    p.add_argument("--lr", type=float, default=default(d, "lr"))
    p.add_argument("--backbone-lr-mult", type=float, default=default(d, "backbone_lr_mult"))
    p.add_argument("--weight-decay", type=float, default=default(d, "weight_decay"))
    p.add_argument("--warmup", type=int, default=default(d, "warmup"), help="linear warm-up steps")
    p.add_argument("--clip", type=float, default=default(d, "clip"), help="gradient norm clip")
    p.add_argument("--rvm", default=default(d, "rvm"),
                   help="distribution of the number of dropped views k, 'k:p,...' (ignored for baseline)")
    p.add_argument("--recipe", default=default(d, "recipe"), choices=RECIPES,
                   help="what the occupancy head trains on: rvm = the masked views; split = the full views, the "
                   "masks feeding only MMR (the authors'); both = the full and the masked copy, losses averaged")
    p.add_argument("--seed", type=int, default=default(d, "seed"))
    p.add_argument("--save-every", type=int, default=default(d, "save_every"), help="steps between resumable saves")
    p.add_argument("--threads", type=int, default=default(d, "threads"), help="torch threads (0 = torch default)")
    p.add_argument("--class-weights", action="store_true",
                   help="weight CE by 1/log(class frequency); off by default, as in SurroundOcc's official "
                   "config (its CE is unweighted)")
    p.add_argument("--max-minutes", type=float, default=default(d, "max_minutes"),
                   help="stop (and save, resumably) after this wall time")
    p.add_argument("--device", default=default(d, "device"), choices=DEVICES,
                   help="where to train (auto: cuda when available); under torchrun each rank takes cuda:LOCAL_RANK")
    p.add_argument("--amp", default=default(d, "amp"), choices=AMP_MODES,
                   help="mixed precision (autocast; fp16 adds a gradient scaler)")
    p.add_argument("--workers", type=int, default=default(d, "workers"),
                   help="DataLoader workers decoding images and labels (-1 = auto: 4 on CUDA, 0 on CPU = in-loop)")
    p.add_argument("--init", default=default(d, "init"), metavar="CHECKPOINT",
                   help="warm start: load every tensor of this checkpoint (any variant of the same config) whose "
                   "name and shape match; modules it lacks (MMR, FMM) start fresh; what was loaded, new and "
                   "dropped goes to the log, OUT/init.json and the training record. Ignored when resuming")
    p.add_argument("--fmm-init", default=default(d, "fmm_init"), choices=FMM_INITS,
                   help="FMM prototypes the init lacks: zero (FMM starts as the identity; the EMA fills them) or "
                   "class-means (one gradient-free pass over --fmm-init-scenes training scenes) "
                   f"(default {default(d, 'fmm_init')})")
    p.add_argument("--fmm-init-scenes", type=int, default=default(d, "fmm_init_scenes"),
                   help="training scenes of the class-means pass (default %(default)s)")
    p.add_argument("--mmr-strip-skip", action="store_true",
                   help="MMR's coarse reconstruction adds the neighbours' overlap strips themselves, so the decoder "
                   "learns a correction there (MMRConfig.strip_skip; scripts/mmr_regions.py measures why)")
    p.add_argument("--keep-every", type=int, default=default(d, "keep_every"), metavar="N",
                   help="also keep the weights every N steps as OUT/snapshots/step-NNNNNN.safetensors (+ .json), to "
                   "measure something over training (scripts/mmr_regions.py --over-steps); 0 = never")
    p.add_argument("--compile", action="store_true",
                   help="torch.compile (inductor) the backbone, the lifting and the 3D head, the lifting on a fixed "
                   "number of camera slots so every step has the same shapes; the same training up to float rounding. "
                   "The first step compiles (minutes on a CPU); tests/bench/bench_train.py --compile measures "
                   "whether it pays on this machine")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    p.set_defaults(func=_cmd_train)


# ---- eval ------------------------------------------------------------------------------------------
def _cmd_eval(args: argparse.Namespace) -> int:
    from m2occ.model.evaluation.evaluate import evaluate, write_reports

    _existing_file(args.checkpoint, "--checkpoint")
    _dataset(args.data, args.split)
    compare = []
    for path in args.compare:
        try:
            compare.append(json.loads(Path(path).read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            raise DataError("--compare", f"{path}: not a readable results.json ({exc})") from exc
    results = evaluate(args.checkpoint, args.data, args.protocol, args.split, args.limit, args.seed,
                       progress=not args.no_progress, device=args.device, runtime=args.runtime,
                       precision=args.precision)
    written = write_reports(results, args.out, compare)
    _print_settings(results)
    print(f"wrote {args.out}/" + ", ".join(written))
    return 0


def add_eval(sub: Sub) -> None:
    p = sub.add_parser(
        "eval", help="run the paper's missing-view evaluation protocol",
        description="Evaluate a checkpoint with SurroundOcc's metric under the paper's settings: full view, each "
        "single camera missing, k = 1..5 random missing views (fixed seeds), and no camera at all (what the prior "
        "alone gets). Writes DIR/results.json, results.md (Table I layout), results.csv and iou_vs_missing.png.",
    )
    p.add_argument("--checkpoint", required=True, help="model .safetensors (with its .json sidecar)")
    p.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    p.add_argument("--split", default="val")
    p.add_argument("--protocol", default="paper", choices=PROTOCOLS,
                   help="paper = full + each camera missing + k = 1..5 random + all missing; ablation = full, "
                   "CAM_BACK, k = 3, all missing")
    p.add_argument("--out", required=True, help="results folder")
    p.add_argument("--limit", type=int, default=0, help="only the first N samples (0 = all)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random dropout settings")
    p.add_argument("--compare", nargs="*", default=[], help="other results.json files to draw in the plot")
    p.add_argument("--device", default="auto", choices=DEVICES, help="where the model runs (auto: cuda when available)")
    _runtime_flags(p)
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_eval)


# ---- render ----------------------------------------------------------------------------------------
def _render_strip(args: argparse.Namespace) -> int:
    import numpy as np
    from PIL import Image

    from m2occ.model.data.nuscenes import load_infos
    from m2occ.model.evaluation.evaluate import strip_grids
    from m2occ.viz import render

    data = _dataset(args.data, args.split)
    infos = load_infos(data / f"infos_{args.split}.pkl", data)
    if not 0 <= args.index < len(infos):
        raise DataError("--index", f"must be 0..{len(infos) - 1}")
    info = infos[args.index]
    missing = set(args.missing.split(",")) if args.missing else set()
    images = {cam: np.asarray(Image.open(p).convert("RGB")) for cam, p in info.image_paths.items()}
    grids = strip_grids(info, [_existing_file(ck, "--checkpoints") for ck in args.checkpoints], missing)
    img = render.strip(images, missing, grids)
    img = np.concatenate([img, render.legend(img.shape[1])], 0)
    out = args.out or "strip.png"
    render.save_png(img, out)
    print(f"wrote {out}")
    return 0


def _render_mcap(args: argparse.Namespace) -> int:
    """One frame of a recording as the project draws it: the cameras as recorded (missing ones greyed), the ground
    truth where it has one, the prediction's BEV and 3D view."""
    import io

    import numpy as np
    from PIL import Image

    from m2occ.viz import render
    from m2occ.viz.foxglove import recorded_frames

    path = _existing_file(args.mcap, "--mcap")
    try:
        frames = recorded_frames(path)
    except Exception as exc:  # the reader's errors are its own types: all mean "not a readable recording"
        raise DataError("--mcap", f"{path}: not a readable MCAP recording ({exc})") from exc
    if not 0 <= args.index < len(frames):
        raise DataError("--index", f"the recording has {len(frames)} frames: give 0..{len(frames) - 1}")
    f = frames[args.index]
    images = {c: np.asarray(Image.open(io.BytesIO(b)).convert("RGB")) for c, b in f["images"].items()}
    missing = {c for c, s in f["views"].items() if s != "present"}
    grids = ([("ground truth", f["ground_truth"])] if f["ground_truth"] is not None else []) + [
        ("prediction (" + (", ".join(f"{c} {f['views'][c]}" for c in sorted(missing)) or "all cameras") + ")",
         f["labels"])]
    img = render.strip(images, missing, grids)
    view = render.perspective(f["labels"], size=(img.shape[0], int(img.shape[0] * 4 / 3)))
    img = render.hstack([img, view])
    img = np.concatenate([img, render.legend(img.shape[1])], 0)
    out = args.out or str(path).rsplit(".", 1)[0] + ".png"
    render.save_png(img, out)
    print(f"wrote {out} (frame {args.index} of {len(frames)})")
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from m2occ.viz import render

    if args.strip:
        return _render_strip(args)
    if args.mcap:
        return _render_mcap(args)
    if not args.grid:
        raise DataError("--grid", "give --grid FILE, --mcap FILE, or --strip with --data")
    from m2occ.model.data.nuscenes import read_grid

    labels = read_grid(_existing_file(args.grid, "--grid"), "--grid")
    out = args.out or str(args.grid).rsplit(".", 1)[0] + ".png"
    if args.view == "bev":
        img = render.bev(labels, args.scale)
    elif args.view == "3d":
        img = render.perspective(labels)
    else:
        img = render.overview(labels)
    render.save_png(img, out)
    print(f"wrote {out}")
    return 0


def add_render(sub: Sub) -> None:
    p = sub.add_parser(
        "render", help="draw an occupancy grid (BEV / 3D) or a comparison strip as PNG",
        description="Draw a grid (.npy dense [X,Y,Z] or SurroundOcc (N,4), .npz with 'labels', Occ3D 'semantics' "
        "or a synthetic v2 label file) in the paper's class colours, or with --strip the cameras (missing greyed "
        "out), the ground truth and each checkpoint's prediction side by side.",
    )
    p.add_argument("--grid", help="grid file to draw")
    p.add_argument("--mcap", help="draw frame --index of an MCAP recording (m2occ predict/score --mcap): its cameras, "
                   "ground truth and grid, decoded by the stock mcap reader")
    p.add_argument("--view", choices=["bev", "3d", "both"], default="both")
    p.add_argument("--scale", type=int, default=3, help="BEV pixels per voxel")
    p.add_argument("--out", help="PNG path (default: next to the grid / strip.png)")
    p.add_argument("--strip", action="store_true", help="comparison strip of checkpoints on one dataset sample")
    p.add_argument("--data", help="dataset folder (for --strip)")
    p.add_argument("--split", default="val")
    p.add_argument("--index", type=int, default=0, help="sample index (for --strip), frame index (for --mcap)")
    p.add_argument("--missing", default="", help="cameras to drop, comma separated (for --strip)")
    p.add_argument("--checkpoints", nargs="*", default=[], help="checkpoints to compare (for --strip)")
    p.set_defaults(func=_cmd_render)


# ---- score -----------------------------------------------------------------------------------------
def _cmd_score(args: argparse.Namespace) -> int:
    from m2occ.model.evaluation.score import remote_backend, score

    _dataset(args.data, args.split)
    if args.checkpoint:
        _existing_file(args.checkpoint, "--checkpoint")
    if args.server and args.grpc:
        raise DataError("--server", "give --server or --grpc, not both")
    remote = remote_backend(args.server, args.grpc, args.token) if (args.server or args.grpc) else None
    path = score(from_args(ScoreOptions, args), remote)
    print(f"wrote {path}")
    rec = json.loads(path.read_text()).get("recordings")
    if rec:
        print(f"recordings in {args.mcap}: {rec['written']} written, {rec['present']} already there, "
              f"{len(rec['skipped'])} not written (a sample failed: see the index)")
    return 0


def _cmd_score_merge(args: argparse.Namespace) -> int:
    from m2occ.model.evaluation.score import merge

    res, written = merge(args.out, args.shard_dirs or None)
    _print_settings(res)
    print(f"{len(res['errors'])} samples failed; wrote {args.out}/" + ", ".join(written))
    return 0


def add_score(sub: Sub) -> None:
    d = ScoreOptions
    p = sub.add_parser(
        "score", help="batch-score a dataset, sharded and resumable (Kubernetes Indexed Job friendly)",
        description="Score every sample of a dataset under --drop or a --protocol, in-process or against a running "
        "service (--server URL / --grpc TARGET, through the SDK, retrying overload with backoff). --shard i/n "
        "defaults to JOB_COMPLETION_INDEX / M2OCC_SHARDS. Outputs (per sample: the encoded grid and view statuses; "
        "per shard: an index with confusion counts) are written atomically; a rerun skips what exists and "
        "verifies. Merge the shards with m2occ score-merge.",
    )
    p.add_argument("--data", required=True, help="dataset folder with infos_<split>.pkl")
    p.add_argument("--split", default=default(d, "split"))
    p.add_argument("--out", required=True, help="output folder (shared by all shards)")
    p.add_argument("--checkpoint", default=None, help="model (default: the shipped one)")
    p.add_argument("--drop", default="", help="cameras missing in every sample, comma separated")
    p.add_argument("--protocol", default="", choices=["", *PROTOCOLS], help="instead of --drop: the settings of m2occ eval")
    p.add_argument("--shard", default="", help="i/n (default: $JOB_COMPLETION_INDEX/$M2OCC_SHARDS, else 0/1)")
    p.add_argument("--server", default=None, help="score through a running service's REST API")
    p.add_argument("--grpc", default=None, help="score through a running service's gRPC API: host:port, several "
                   "comma-separated, or a grpc-core target (dns:///name:port, ipv4:a:port,b:port)")
    p.add_argument("--token", default=None, help="bearer token for --server/--grpc")
    p.add_argument("--batch-size", type=int, default=default(d, "batch_size"), help="requests in flight with --server/--grpc")
    p.add_argument("--workers", type=int, default=default(d, "workers"), help="sample-loading threads")
    p.add_argument("--seed", type=int, default=default(d, "seed"), help="seed of the dropout settings")
    p.add_argument("--device", default=default(d, "device"), choices=DEVICES,
                   help="where the model runs when scoring in process (auto: cuda when available)")
    _runtime_flags(p, default(d, "runtime"), default(d, "precision"))
    p.add_argument("--mcap", default=default(d, "mcap"), metavar="DIR",
                   help="also write one MCAP recording per scene and setting, DIR/<setting>/<scene>.mcap, for Foxglove / "
                   "Lichtblick (deploy/foxglove/layout.json): images, calibration, the grid, the ground truth, the "
                   "view statuses, in time order; shards then score whole scenes (m2occ.model.evaluation.recording)")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    p.set_defaults(func=_cmd_score, exit_promptly=True)  # m2occ.cli.run: the process ends once written


# ---- export ----------------------------------------------------------------------------------------
def _check_scenes(loaded, folder: str, split: str, limit: int, flag: str) -> tuple[list[dict], list]:
    """``limit`` scenes of ``folder``'s ``split`` and the ablation protocol's view masks (export checks)."""
    from m2occ.model.evaluation.evaluate import check_scenes

    return check_scenes(loaded.config, _dataset(folder, split, flag), split, limit)


def _cmd_export(args: argparse.Namespace) -> int:
    from m2occ.model.errors import ConfigError
    from m2occ.model.inference import checkpoint
    from m2occ.model.inference.export import export_checked, graph_slots
    from m2occ.model.inference.triton import triton_spec, write_triton_repository

    if args.max_batch < 1:
        raise ConfigError("--max-batch", "must be at least 1")
    ck_path = _checkpoint_or_default(args.checkpoint)
    loaded = checkpoint.load(ck_path)
    if args.int8:
        return _export_int8(args, loaded)
    if args.stages:
        return _export_stages(args, loaded)
    if args.out is None:
        raise ConfigError("--out", "give the .onnx file to write")
    model = loaded.model.eval()
    out = Path(args.out)
    if out.suffix != ".onnx":
        raise ConfigError("--out", f"{args.out}: the ONNX file's name must end in .onnx")
    check = None if not args.check_data else _check_scenes(
        loaded, args.check_data, args.check_split, args.check_limit, "--check-data")
    try:
        agree = export_checked(model, out, check, args.min_agreement)
    except ConfigError as exc:  # the library's field, as this command's flag
        raise ConfigError("--min-agreement" if exc.field == "min_agreement" else exc.field, exc.message) from exc
    print(f"exported {ck_path.name} to ONNX opset 17 ({out.stat().st_size / 2**20:.1f} MiB, "
          f"{graph_slots(model)} camera slots per voxel)")
    if agree is not None:
        print(f"check: {100 * agree:.3f} % of voxels equal to eager on {len(check[0])} scenes x "
              f"{len(check[1])} view masks")
    print(f"wrote {out}")
    if args.triton_repo:
        repo = write_triton_repository(out, Path(args.triton_repo), triton_spec(model, args.max_batch))
        print(f"wrote the Triton model repository {repo} (config.pbtxt + 1/model.onnx)")
    return 0


def _export_stages(args: argparse.Namespace, loaded) -> int:
    """``--stages``: the fp32 stage graphs the runtimes serve, where a start reads them before exporting its own."""
    from m2occ.model.inference.autoselect import graphs_key
    from m2occ.model.inference.checkpoint import graphs_dir
    from m2occ.model.inference.stages import export_stages

    folder = (Path(args.out) if args.out else graphs_dir(loaded.path)) / graphs_key(loaded.sha256)
    paths = export_stages(loaded.model.eval(), folder)
    print(f"wrote {', '.join(str(p) for p in paths.values())} (read at start-up before the cache: "
          "m2occ.model.inference.autoselect.cached_graphs)")
    return 0


def _export_int8(args: argparse.Namespace, loaded) -> int:
    """``--int8``: NNCF post-training quantisation, checked against fp32 eager before anything is written."""
    from m2occ.model.errors import ConfigError
    from m2occ.model.inference.checkpoint import int8_path
    from m2occ.model.inference.int8 import export_int8

    if not args.calibration_data:
        raise ConfigError("--calibration-data", "--int8 needs a dataset folder of scenes to calibrate on")
    out = Path(args.out) if args.out else int8_path(loaded.path)
    calib = _check_scenes(loaded, args.calibration_data, args.calibration_split, args.calibration_limit,
                          "--calibration-data")
    check_data = args.check_data or args.calibration_data
    check = _check_scenes(loaded, check_data, args.check_split, args.check_limit, "--check-data")
    details = {"calibration": {"data": args.calibration_data, "split": args.calibration_split,
                               "scenes": len(calib[0]), "view_masks": sum(bool(m.any()) for m in calib[1])},
               "check": {"data": check_data, "split": args.check_split, "scenes": len(check[0])}}
    try:
        res = export_int8(loaded.model.eval(), loaded.sha256, loaded.path.name, out, calib, check, args.max_delta,
                          details)
    except ConfigError as exc:  # the library's fields, as this command's flags
        flag = {"out": "--out", "max_delta": "--max-delta", "calibration": "--calibration-data"}.get(exc.field, exc.field)
        raise ConfigError(flag, exc.message) from exc
    staged_masks = sum(bool(m.any()) for m in check[1])  # a frame without a camera runs in eager, not these graphs
    print(f"check on {len(check[0])} scenes x {staged_masks} view masks: IoU {res['iou_int8']:.2f} vs fp32 "
          f"{res['iou']:.2f} (d {res['diou']:+.2f}), mIoU {res['miou_int8']:.2f} vs {res['miou']:.2f} "
          f"(d {res['dmiou']:+.2f}); {100 * res['agreement']:.2f} % of voxels agree")
    print(f"wrote {out} and the stage graphs it names (.xml + .bin each); measure its accuracy bound with: "
          f"m2occ accuracy --checkpoint {loaded.path} "
          f"--data {check_data}")
    return 0


def add_export(sub: Sub) -> None:
    p = sub.add_parser(
        "export", help="export a checkpoint to ONNX (and a Triton model repository) or int8, checked against eager",
        description="Export the network as a static ONNX graph (opset 17): inputs images UINT8 [B,N,3,H,W], "
        "lidar2img FP32 [B,N,4,4], view_mask BOOL [B,N] (missing views are handled in the graph), outputs labels "
        "and confidence UINT8 [B,X,Y,Z], as the Open Inference Protocol metadata of m2occ serve. With --check-data "
        "the graph is compared with eager on those scenes (full view, CAM_BACK missing, 3 and all views missing) "
        "and nothing is written below --min-agreement. --triton-repo also writes DIR/m2occ/config.pbtxt + "
        "1/model.onnx (ONNX Runtime backend, dynamic batching). --int8 instead quantises the stage graphs "
        "the service runs (the backbone over the present views, MMR over the missing ones where the model has it, "
        "the lifting + decoder) with NNCF (post-training, calibrated on --calibration-data scenes; convolutions and "
        "matmuls only, the classifiers kept fp32) into OpenVINO IRs CHECKPOINT.int8.STAGE.xml, named by their record "
        "CHECKPOINT.int8.json beside the checkpoint where the openvino int8 runtime finds them, after checking IoU "
        "and mIoU against fp32 eager (--max-delta). See model/inference/int8.py.",
    )
    p.add_argument("--checkpoint", default=None, help="model .safetensors (default: the shipped default model)")
    p.add_argument("--format", default="onnx", choices=["onnx"], help="graph format (onnx)")
    p.add_argument("--out", default=None, help="the .onnx file to write (--int8: the record NAME.int8.json, "
                   "its graphs beside it; default beside the checkpoint)")
    p.add_argument("--triton-repo", default=None, help="also write a Triton model repository in this folder")
    p.add_argument("--max-batch", type=int, default=4, help="Triton max_batch_size (default 4)")
    p.add_argument("--check-data", default=None, help="dataset folder to check the graph against eager on "
                   "(--int8: default the calibration data)")
    p.add_argument("--check-split", default="val")
    p.add_argument("--check-limit", type=int, default=8, help="scenes of --check-data to check (default 8)")
    p.add_argument("--min-agreement", type=float, default=0.999,
                   help="fraction of voxels that must equal eager's (default 0.999; not for --int8)")
    p.add_argument("--int8", action="store_true", help="write the int8 OpenVINO stage graphs (NNCF) instead of ONNX")
    p.add_argument("--stages", action="store_true",
                   help="write the fp32 stage graphs the service runs (backbone over the present views, MMR over the "
                   "missing ones, lifting + decoder) into CHECKPOINT.graphs/KEY/ beside the checkpoint (--out: "
                   "another folder for KEY/), where a start reads them instead of exporting them: the container "
                   "image does this at build time")
    p.add_argument("--calibration-data", default=None, help="--int8: dataset folder of calibration scenes")
    p.add_argument("--calibration-split", default="train", help="--int8: its split (default train)")
    p.add_argument("--calibration-limit", type=int, default=8,
                   help="--int8: calibration scenes (each under 4 view masks; default 8)")
    p.add_argument("--max-delta", type=float, default=0.5,
                   help="--int8: largest |dIoU| / |dmIoU| against fp32 eager on the check scenes (default 0.5; "
                   "the serving bound, 0.2 on 50 scenes, is m2occ accuracy's)")
    p.set_defaults(func=_cmd_export)


# ---- accuracy --------------------------------------------------------------------------------------
def _cmd_accuracy(args: argparse.Namespace) -> int:
    from m2occ.model.errors import ConfigError
    from m2occ.model.evaluation.accuracy import markdown, measure, write_report
    from m2occ.model.inference.autoselect import MIN_SCENES
    from m2occ.model.inference.checkpoint import store_accuracy
    from m2occ.model.inference.names import RUNTIME_PRECISIONS

    ck_path = _checkpoint_or_default(args.checkpoint)
    if (args.data is None) == (not args.frames):
        raise ConfigError("--data", "give --data DATA (labelled val scenes) or --frames FOLDER ... (against eager)")
    names = args.candidates.split(",") if args.candidates else None  # None: measure's defaults
    for c in names or []:
        runtime, _, precision = c.partition("/")
        if precision not in RUNTIME_PRECISIONS.get(runtime, ()):
            raise ConfigError("--candidates", f"{c!r} is not a runtime/precision pair (e.g. openvino/bf16)")
    if args.frames:
        record = _against_eager(ck_path, args.frames, names, not args.no_progress)
    else:
        _dataset(args.data, args.split)
        if args.scenes < 1:
            raise ConfigError("--scenes", "must be at least 1")
        record = measure(ck_path, args.data, args.scenes, names, args.split, progress=not args.no_progress)
    path = store_accuracy(ck_path, record)
    print(markdown(record), end="")
    if not args.frames and record["scenes"] < MIN_SCENES:
        print(f"note: {record['scenes']} scenes < {MIN_SCENES}: auto will not use these rows")
    if args.report:
        write_report(record, args.report)
    print(f"wrote {path}")
    return 0


def _against_eager(ck_path: Path, frames: list[str], names: list[str] | None, progress: bool) -> dict:
    """The record without labels on the sample folders ``frames`` (each checked first: ``InputError`` names it)."""
    from m2occ.model.errors import InputError
    from m2occ.model.evaluation.accuracy import measure_against_eager

    for f in frames:
        if not (Path(f) / "calibration.json").is_file():
            raise InputError("--frames", f"{f}: not a sample folder (no calibration.json)")
    return measure_against_eager(ck_path, [Path(f) for f in frames], names, progress)


def add_accuracy(sub: Sub) -> None:
    p = sub.add_parser(
        "accuracy", help="measure each runtime x precision against fp32 eager; stored beside the checkpoint for auto",
        description="With --data: the paper protocol (13 settings) on the first --scenes val scenes, fp32 eager and "
        "each candidate on the same frames: IoU and mIoU per setting, the largest |dIoU| and |dmIoU| against fp32 "
        "eager, and the argmax agreement; --runtime auto serves only candidates within 0.2 on >= 50 scenes. With "
        "--frames (no labels: a converted checkpoint; m2occ convert writes it on the demo frame): each real frame "
        "full, with CAM_BACK missing and with three missing, every candidate's grid scored against fp32 eager's "
        "(IoU and mIoU, 100 = eager's answer); auto serves candidates at >= 99.8 in every setting. Written to "
        "CHECKPOINT.accuracy.json (rows of an earlier record of the same weights and scenes are kept; "
        "m2occ.model.inference.autoselect has the bounds).",
    )
    p.add_argument("--checkpoint", default=None, help="model .safetensors (default: the shipped default model)")
    p.add_argument("--data", default=None, help="dataset folder with infos_<split>.pkl (labelled scenes)")
    p.add_argument("--frames", nargs="+", default=[], metavar="FOLDER",
                   help="sample folders with calibration.json (e.g. demo/nuscenes-scene-0061): measured against "
                   "fp32 eager's own grids instead of labels")
    p.add_argument("--split", default="val")
    p.add_argument("--scenes", type=int, default=50, help="scenes measured (default 50, the least auto accepts)")
    p.add_argument("--candidates", default="",
                   help="runtime/precision list, e.g. openvino/bf16,openvino/int8 (default: every one this machine "
                   "runs but compile)")
    p.add_argument("--report", default=None, help="also write the table as Markdown to this file")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_accuracy)


def add_score_merge(sub: Sub) -> None:
    p = sub.add_parser(
        "score-merge", help="merge the shards of a scoring run into results.json/md/csv/png",
        description="Sum the confusion counts of every index-*-of-*.json (checking they come from one run with all "
        "shards present) into the same reports as m2occ eval.",
    )
    p.add_argument("--out", required=True, help="the run's output folder (reports are written here)")
    p.add_argument("shard_dirs", nargs="*", help="other folders holding index files (default: --out)")
    p.set_defaults(func=_cmd_score_merge)



# ---- convert ---------------------------------------------------------------------------------------
def _cmd_convert(args: argparse.Namespace) -> int:
    from m2occ.model.evaluation.accuracy import DEMO_FRAME
    from m2occ.model.inference.convert import convert_surroundocc
    from m2occ.model.network.config import get_config, variant_config

    cfg = get_config(args.config)
    meta = convert_surroundocc(args.checkpoint, args.out, variant_config(cfg, args.variant), args.variant,
                               args.allow_missing)
    keys = meta["keys"]
    print(f"converted {args.checkpoint} (sha256 {meta['converted_from']['sha256'][:12]}): {len(keys['mapped'])} "
          f"tensors mapped, {len(keys['dropped'])} dropped, {len(keys['new'])} new "
          f"({', '.join(sorted({k.split('.')[0] for k in keys['new']})) or '-'})")
    if meta["untrained"]:
        print(f"untrained: {', '.join(meta['untrained'])} (served as SurroundOcc serves a missing view until "
              f"m2occ train --init {args.out} trains it)")
    if meta["left_random"]:
        print(f"left random (--allow-missing): {len(meta['left_random'])} tensors, listed in the sidecar")
    print(f"wrote {args.out} and its sidecar {Path(args.out).with_suffix('.json')} (the key lists are there)")
    if args.no_accuracy:
        return 0
    frames = args.frames or ([str(DEMO_FRAME)] if (DEMO_FRAME / "calibration.json").is_file() else [])
    if not frames:
        print(f"no accuracy record: {DEMO_FRAME} is not here; make one with m2occ accuracy --checkpoint {args.out} "
              "--frames FOLDER (until then auto serves fp32 eager)")
        return 0
    from m2occ.model.evaluation.accuracy import markdown
    from m2occ.model.inference.autoselect import timing_markdown
    from m2occ.model.inference.checkpoint import store_accuracy
    from m2occ.model.inference.predictor import Predictor

    print(f"measuring each runtime against fp32 eager on {', '.join(frames)} (auto's record; --no-accuracy skips)")
    record = _against_eager(Path(args.out), frames, None, not args.no_progress)
    print(markdown(record), end="")
    print(f"wrote {store_accuracy(args.out, record)}")
    # auto's own timing of what the record allows, as m2occ serve would run it on its first start here: its choice,
    # exported graphs and compiled models are cached, so that the server starts from them
    print("timing the candidates within the bound as m2occ serve's auto does (cached for this machine)")
    p = Predictor.load(args.out, runtime="auto", precision="auto")
    choice = p.info()["runtime_choice"]
    if choice.get("table"):
        print(timing_markdown(choice["table"], (p.runtime.name, p.runtime.precision)), end="")
    print(f"auto serves {p.runtime.name}/{p.runtime.precision} on this machine "
          f"({choice['how']}); next: m2occ serve --checkpoint {args.out}")
    return 0


def add_convert(sub: Sub) -> None:
    p = sub.add_parser(
        "convert", help="convert SurroundOcc's published checkpoint (.pth) into this service's safetensors",
        description="Read an mmcv checkpoint of SurroundOcc without running code from its pickle (a pickle that asks "
        "for anything but tensors and plain values is refused), map every key onto the paper config's network "
        "(SurroundOcc's ResNet-101-DCN, FPN, OccHead; m2occ.model.inference.convert says how), and write NAME.safetensors "
        "and its sidecar NAME.json: the source's sha256, the mapped and dropped keys (with the reason) and the new "
        "ones (MMR starts fresh, FMM's prototypes at zero: the result is SurroundOcc at step 0). A key that does "
        "not fit is refused by name and nothing is written. Then it measures every runtime x precision this machine runs "
        "against fp32 eager on a real frame (NAME.accuracy.json, m2occ accuracy --frames), so that the server picks "
        "the fastest within 0.2 IoU points of eager. Serve it with m2occ serve --checkpoint NAME.safetensors; "
        "fine-tune M²-Occ from it with m2occ train --config paper --init NAME.safetensors.",
    )
    p.add_argument("source_format", choices=["surroundocc"], help="what the checkpoint is (surroundocc)")
    p.add_argument("checkpoint", help="SurroundOcc's .pth (the semantic one; its README links it)")
    p.add_argument("--out", required=True, help="the .safetensors file to write (its sidecar .json beside it)")
    p.add_argument("--config", default="paper",
                   help="the network it is converted into: a config name or a config JSON file (default paper, "
                   "SurroundOcc's published sizes)")
    p.add_argument("--variant", default="mmr_fmm", choices=VARIANTS,
                   help="mmr_fmm (default): the full M²-Occ, MMR and FMM new; baseline: SurroundOcc alone")
    p.add_argument("--allow-missing", action="append", default=[], metavar="PATTERN",
                   help="source keys (fnmatch, e.g. 'pts_bbox_head.deblocks.6.*') that may be absent: their tensors "
                   "stay random and the sidecar lists them (left_random); without it a checkpoint lacking any "
                   "tensor but MMR's and FMM's prototypes is refused, naming the keys (repeatable; for experts)")
    p.add_argument("--frames", nargs="+", default=[], metavar="FOLDER",
                   help="real frames (sample folders with calibration.json) the accuracy record is measured on: every "
                   "runtime x precision against fp32 eager's own grids, so that m2occ serve's auto may pick a faster "
                   "one (default: the demo frame demo/nuscenes-scene-0061)")
    p.add_argument("--no-accuracy", action="store_true", help="write no accuracy record (auto then serves fp32 eager)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_convert)
