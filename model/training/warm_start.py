"""Warm start (``m2occ train --init CHECKPOINT``): begin a training run from the weights of another run.

The paper starts SurroundOcc and M²-Occ from pretrained weights; ours start every variant from one trained
SurroundOcc baseline (docs/architecture.md ("The model"), docs/fidelity.md). ``load_matching`` copies every tensor of the
init whose
name and shape the new model shares; the modules the init lacks (MMR, FMM when the init is a baseline) keep
their fresh initialisation, and tensors of the init the new model has no place for are dropped (listed). A
shared tensor whose shape differs means another config (``tiny`` into ``small``, other widths): that is a
``ConfigError`` on ``--init`` naming the tensor, raised before the run writes anything, because loading
around it would silently train a half-initialised model.

FMM prototypes that the init lacks start at zero by default (``--fmm-init zero``): FMM is then the identity,
so the warm-started M²-Occ is exactly the init at step 0, and the EMA (lambda 0.1) carries each prototype to
its class mean within a few dozen steps (0.9^44 < 1 %). ``--fmm-init class-means`` instead sets them from one
gradient-free pass over a few training scenes (``fmm_class_means``). Which one the shipped schedule uses was
decided by measuring both (results/synth-small/warm600/fmm_init.md).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file

from m2occ.model.data.provenance import recorded_path
from m2occ.model.errors import CheckpointError, ConfigError
from m2occ.model.inference import checkpoint
from m2occ.model.network.m2occ import M2Occ

# Config fields that tell variants apart: an init may differ in these (a baseline into M²-Occ) and
# nothing else is reported about them.
VARIANT_FIELDS = ("use_mmr", "use_fmm", "fmm_mode", "fmm_at")


@dataclass
class InitReport:
    """What a warm start loaded: tensor names by fate, and the config fields that differ from the init's."""

    path: str
    sha256: str
    variant: str
    loaded: list[str]
    new: list[str]
    dropped: list[str]
    config_differences: list[str] = field(default_factory=list)
    fmm_prototypes: str = ""  # "loaded", "zero", "class-means (S scenes)" or "" without FMM

    def summary(self) -> dict[str, Any]:
        """The training record's entry: counts and the modules behind them (full lists in OUT/init.json)."""
        return {"path": self.path, "sha256": self.sha256, "variant": self.variant,
                "loaded": len(self.loaded), "new": len(self.new), "dropped": len(self.dropped),
                "loaded_modules": modules(self.loaded), "new_modules": modules(self.new),
                "dropped_modules": modules(self.dropped), "config_differences": self.config_differences,
                "fmm_prototypes": self.fmm_prototypes}

    def lines(self) -> list[str]:
        """The log lines of a warm start."""
        out = [f"init from {self.path} ({self.variant}, sha256 {self.sha256[:12]}): loaded {len(self.loaded)} "
               f"tensors ({', '.join(modules(self.loaded)) or '-'}); new {len(self.new)} "
               f"({', '.join(modules(self.new)) or '-'}); dropped {len(self.dropped)} "
               f"({', '.join(modules(self.dropped)) or '-'})"]
        if self.config_differences:
            out.append(f"init: config fields that differ from the init's: {', '.join(self.config_differences)}")
        if self.fmm_prototypes:
            out.append(f"init: FMM prototypes {self.fmm_prototypes}")
        return out

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


def modules(names: list[str]) -> list[str]:
    """Tensor names -> the modules they belong to ("encoders.0.layers.1.w" -> "encoders.0"), in order."""
    seen: dict[str, None] = {}
    for n in names:
        parts = n.split(".")
        seen[".".join(parts[:2]) if len(parts) > 2 and parts[1].isdigit() else parts[0]] = None
    return list(seen)


def load_matching(model: M2Occ, path: str | Path) -> InitReport:
    """Copy into ``m2occ.model`` every tensor of checkpoint ``path`` with the same name and shape; report the rest.

    The checkpoint is verified (sha256 against its sidecar) first. Raises ``ConfigError`` (field ``--init``)
    when a tensor both share has another shape, or when they share no tensor at all; ``m2occ.model`` is untouched then.
    """
    path = Path(path)
    try:
        meta, sha = checkpoint.verify(path)
    except CheckpointError as exc:
        raise CheckpointError("--init", str(exc)) from exc
    try:
        state = load_file(str(path))
    except (SafetensorError, OSError) as exc:
        raise CheckpointError("--init", f"{path}: not a readable safetensors file ({exc})") from exc
    # A converted checkpoint's untrained modules (m2occ.model.inference.convert: MMR) hold placeholders, not weights:
    # they start fresh here, and are reported as new.
    for module in meta.get("untrained", []):
        state = {k: v for k, v in state.items() if not k.startswith(module + ".")}
    own = model.state_dict()
    clash = [k for k in state if k in own and own[k].shape != state[k].shape]
    if clash:
        k = clash[0]
        raise ConfigError("--init", f"{path}: {len(clash)} shared tensor(s) differ in shape, e.g. {k} is "
                          f"{tuple(state[k].shape)} there and {tuple(own[k].shape)} in config {model.cfg.name!r} "
                          f"(trained with another config?); nothing was loaded")
    loaded = [k for k in own if k in state]
    if not loaded:
        raise ConfigError("--init", f"{path}: shares no tensor with a {model.cfg.name!r} model; nothing was loaded")
    model.load_state_dict({k: state[k] for k in loaded}, strict=False)
    theirs = meta.get("config", {})
    mine = json.loads(model.cfg.to_json())  # JSON's lists, as the sidecar holds them
    differ = [k for k in mine if k not in VARIANT_FIELDS and k in theirs and theirs[k] != mine[k]]
    has_fmm = model.fmm_volumes is not None or model.fmm is not None
    protos_loaded = has_fmm and any(k.endswith("prototypes") for k in loaded)
    return InitReport(recorded_path(path), sha, str(meta.get("variant", "")), loaded,
                      [k for k in own if k not in state], [k for k in state if k not in own], differ,
                      "loaded" if protos_loaded else ("zero" if has_fmm else ""))


@torch.no_grad()
def fmm_class_means(model: M2Occ, batches: list[dict[str, torch.Tensor]]) -> int:
    """Set every encoder memory's prototypes to the full-view class means over ``batches``.

    Each batch: normalised ``images`` [B, N, 3, H, W], ``lidar2img`` [B, N, 4, 4], ``labels`` [B, X, Y, Z].
    One gradient-free pass in eval mode; returns the number of scenes used.
    """
    if model.fmm_volumes is None:
        raise ConfigError("--fmm-init", "class-means needs FMM at the encoder volumes (a variant with FMM)")
    if not batches:
        raise ConfigError("--fmm-init-scenes", "class-means needs at least one training scene")
    was_training = model.training
    model.eval()
    totals: list[tuple[torch.Tensor, torch.Tensor]] | None = None
    scenes = 0
    for b in batches:
        sums = model.fmm_class_sums(b["images"], b["lidar2img"], b["labels"])
        totals = sums if totals is None else [(s0 + s1, c0 + c1) for (s0, c0), (s1, c1) in zip(totals, sums,
                                                                                                 strict=True)]
        scenes += b["images"].shape[0]
    assert totals is not None
    for fmm, (s, c) in zip(model.fmm_volumes, totals, strict=True):
        fmm.set_to_means(s, c)
    model.train(was_training)
    return scenes
