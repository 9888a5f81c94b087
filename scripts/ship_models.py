"""Copy trained runs into model/checkpoints/ and write manifest.json (the shipped models).

    .venv/bin/python scripts/ship_models.py runs/small-mmr_fmm:m2occ-small runs/small-baseline:surroundocc-small \
        --default m2occ-small --data data-cache/synth

``--dest DIR`` stages them elsewhere first (default model/checkpoints/): the int8 graphs and the accuracy record
are made beside a checkpoint under its shipped name (``m2occ export --int8``, ``m2occ accuracy``), so a new pair
can be quantised and measured there, then copied in whole, while the shipped one keeps serving.
"""

from __future__ import annotations

import argparse
import json
import pickle
import shutil
from pathlib import Path

from m2occ.model.inference import checkpoint

REPO = Path(__file__).resolve().parents[1]
DEST = REPO / "model" / "checkpoints"


def _init(init: dict | None) -> dict | None:
    """What a warm-started run began from: its steps count only the continuation, so the record names the
    starting weights by sha256 and, where their sidecar is still at hand, their own steps (the path is the
    training machine's and is not kept)."""
    if not init:
        return None
    out = {"sha256": init["sha256"], "variant": init["variant"]}
    side = checkpoint.sidecar_path(Path(init["path"]))
    if side.is_file():
        out["steps"] = json.loads(side.read_text()).get("training", {}).get("steps")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN_DIR:NAME")
    ap.add_argument("--default", required=True)
    ap.add_argument("--data", required=True, help="the dataset the runs were trained on (for the record)")
    ap.add_argument("--dest", type=Path, default=DEST, help="where to write them (default model/checkpoints/)")
    args = ap.parse_args()
    dest: Path = args.dest
    dest.mkdir(parents=True, exist_ok=True)
    data = Path(args.data)
    meta = {}
    for split in ("train", "val"):
        with open(data / f"infos_{split}.pkl", "rb") as f:
            m = pickle.load(f)["metadata"]  # our own generator's file
        meta[split] = {"n": m["n"], "base_seed": m["base_seed"], "width": m["width"], "height": m["height"]}
    models = []
    for spec in args.runs:
        run, name = spec.split(":")
        src = Path(run) / "model.safetensors"
        loaded = checkpoint.load(src)  # verified
        dst = dest / f"{name}.safetensors"
        shutil.copyfile(src, dst)
        side = json.loads(checkpoint.sidecar_path(src).read_text())
        side["file"] = dst.name
        checkpoint.sidecar_path(dst).write_text(json.dumps(side, indent=1) + "\n")
        assert checkpoint.sha256_file(dst) == loaded.sha256
        t = side.get("training", {})
        models.append({
            "name": name, "file": dst.name, "sha256": loaded.sha256, "variant": loaded.variant,
            "config": loaded.config.name, "bytes": dst.stat().st_size,
            "data": {"generator": "m2occ synth", "train": meta["train"], "val": meta["val"]},
            "steps": t.get("steps"), "batch_size": t.get("batch_size"), "lr": t.get("lr"),
            "backbone_lr_mult": t.get("backbone_lr_mult"), "rvm": t.get("rvm"),
            "wall_time_s": t.get("wall_time_s"), "hardware": t.get("hardware"),
            "recipe": t.get("recipe"), "amp": t.get("amp"), "init": _init(t.get("init")),
        })
    manifest = {"default": args.default, "models": models}
    (dest / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print(json.dumps(manifest, indent=1))


if __name__ == "__main__":
    main()
