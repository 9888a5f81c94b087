"""The ``m2occ`` command line: one argparse tree; each subcommand imports its implementation lazily.

This is the one place that ties the parts together (model, service, clients): the model package's
library code never imports the service, and starting ``m2occ --help`` imports no torch.
"""

from __future__ import annotations

import argparse
import sys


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
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return int(args.func(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
