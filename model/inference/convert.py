"""``m2occ convert surroundocc``: SurroundOcc's published checkpoint (mmcv ``.pth``) -> our safetensors + sidecar.

Loading is safe: a ``.pth`` is a pickle, and it is read with torch's restricted unpickler (``weights_only=True``),
which builds tensors, containers and plain values and nothing else. A pickle that asks for any other global (a
function to call, a class to build) is refused with one line naming it, before anything is written.

The mapping is explicit, key for key (``target_for``): every source key is either mapped to one of our tensors
(renamed, and reshaped or reordered where our layout differs, each case named below) or listed as dropped with its
reason; every tensor of ours is either filled or listed as new (MMR starts fresh; FMM's prototypes are set to
zero, so FMM is the identity and the converted M²-Occ *is* SurroundOcc at step 0). A source key we do not know, or
a shape that does not fit, is refused naming the key; so is a checkpoint that lacks any tensor but those two
(another code version, a partial save), naming the keys expected and the closest present (``source_for`` is the
inverse mapping), unless ``--allow-missing PATTERN`` accepts them, left random and listed in the sidecar. The
sidecar records the source's file name and sha256, and the three key lists; it also marks MMR as untrained, so
that serving the converted weights treats a missing view as SurroundOcc would (zero features, seen by no voxel)
instead of running a reconstruction nobody trained
(``m2occ.model.inference.checkpoint.load``), until ``m2occ train --init`` trains it.

Layout differences the mapping handles:
* the volume embeddings: SurroundOcc orders a volume's voxels z-major (z, y, x), ours x-major (x, y, z);
* the attention's value projection: a linear layer there, a 1x1 convolution here (same weights, [D, D, 1, 1]);
* ``level_embeds`` [4, D]: SurroundOcc's transformer of each level reads only row 0 (one feature level each);
* the decoder: ``deblocks.0-6`` and ``occ.0-3`` are our ``head`` convs / upsamplers / classifiers, coarse to fine.

SurroundOcc's no-semantic (reconstruction-only) checkpoint has one output channel per head: it is refused by name.
"""

from __future__ import annotations

import difflib
import fnmatch
import pickle
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

from m2occ.model.errors import CheckpointError
from m2occ.model.inference import checkpoint
from m2occ.model.network.config import ModelConfig
from m2occ.model.network.m2occ import M2Occ

Transform = Callable[[torch.Tensor], torch.Tensor]

# Source keys with no place in our network, and why.
_DROPPED = (
    (re.compile(r"\.num_batches_tracked$"), "BatchNorm's training counter; frozen BN updates no statistic"),
    (re.compile(r"^pts_bbox_head\.transformer\.\d+\.reference_points\."),
     "a BEVFormer leftover that SurroundOcc's forward never calls"),
)


@dataclass
class Conversion:
    """What a conversion did: our tensors by name, and the three key lists of the sidecar."""

    state: dict[str, torch.Tensor]
    mapped: list[list[str]] = field(default_factory=list)  # [source, target]
    dropped: list[list[str]] = field(default_factory=list)  # [source, reason]
    new: list[str] = field(default_factory=list)
    left_random: list[str] = field(default_factory=list)  # filled by no source key, allowed by --allow-missing


def load_pth(path: str | Path) -> dict[str, torch.Tensor]:
    """The ``state_dict`` of an mmcv / torch checkpoint, unpickled without running code from it. Whatever the file
    is (missing, a folder, unreadable, text, a zip that is not torch's, an unknown pickle protocol, a state_dict of
    other things than tensors), it is one ``CheckpointError`` line."""
    path = Path(path)
    if path.is_dir():
        raise CheckpointError("checkpoint", f"{path}: is a folder, not a checkpoint file")
    if not path.is_file():
        raise CheckpointError("checkpoint", f"{path}: no such file")
    try:
        with path.open("rb") as f:
            f.read(1)
    except OSError as exc:
        raise CheckpointError("checkpoint", f"{path}: cannot be read ({exc.strerror or exc})") from None
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True, mmap=False)
    except pickle.UnpicklingError as exc:
        raise CheckpointError("checkpoint", f"{path}: refused, not a plain tensor checkpoint: "
                              f"{_unsafe_reason(str(exc))}") from None
    except Exception as exc:  # noqa: BLE001 - torch's readers raise anything on a file that is not theirs
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        raise CheckpointError("checkpoint", f"{path}: not a torch checkpoint ({type(exc).__name__}"
                              f"{': ' + first[:200] if first else ''})") from None
    state = obj.get("state_dict", obj) if isinstance(obj, dict) else None
    if not isinstance(state, dict) or not state:
        raise CheckpointError("checkpoint", f"{path}: no state_dict of tensors in it")
    others = [str(k) for k, v in state.items() if not isinstance(v, torch.Tensor)]
    if others:
        raise CheckpointError("checkpoint", f"{path}: its state_dict holds {len(others)} values that are not tensors "
                              f"({', '.join(others[:3])}{', ...' if len(others) > 3 else ''})")
    return {str(k).removeprefix("module."): v for k, v in state.items()}


def _unsafe_reason(message: str) -> str:
    """What the pickle asked for, from torch's weights-only refusal (whose advice to load it unrestricted we never
    follow): the global it names, or its last line."""
    m = re.search(r"GLOBAL ([\w.]+)", message)
    if m:
        return f"it asks for {m[1]} (code, not tensors)"
    lines = [x.strip() for x in message.splitlines() if x.strip() and "weights_only" not in x]
    return lines[-1] if lines else "the restricted unpickler refused it"


def _head_sequence(levels: int) -> tuple[list[str], list[str]]:
    """SurroundOcc's ``deblocks`` and ``occ`` in order, as our ``head`` modules (m2occ.model.network.head)."""
    deblocks, occ = [], []
    for i in range(levels - 1, -1, -1):
        deblocks.append(f"head.convs.{i}")
        occ.append(f"head.classifiers.{i}")
        if i > 0:
            deblocks.append(f"head.ups.{i - 1}")
    return deblocks + ["head.final_up", "head.final_conv"], occ + ["head.final_classifier"]


def target_for(key: str, cfg: ModelConfig) -> tuple[str, Transform | None] | str:
    """Our tensor name (and a layout transform, or None) for a SurroundOcc key, or the reason it is dropped.

    Raises ``CheckpointError`` for a key we do not know: converting around it would serve a network with a part
    missing."""
    for pattern, reason in _DROPPED:
        if pattern.search(key):
            return reason
    if key.startswith("img_backbone."):
        return "backbone.resnet." + key.removeprefix("img_backbone."), None
    m = re.fullmatch(r"img_neck\.(lateral|fpn)_convs\.(\d+)\.conv\.(weight|bias)", key)
    if m:
        block = "inner_blocks" if m[1] == "lateral" else "layer_blocks"
        return f"backbone.fpn.{block}.{m[2]}.0.{m[3]}", None
    m = re.fullmatch(r"pts_bbox_head\.volume_embedding\.(\d+)\.weight", key)
    if m and int(m[1]) < len(cfg.volume_sizes):
        x, y, z = cfg.volume_sizes[int(m[1])]

        def reorder(t: torch.Tensor, x: int = x, y: int = y, z: int = z) -> torch.Tensor:
            if t.shape[0] != x * y * z:
                return t  # the shape check names the key
            return t.reshape(z, y, x, -1).permute(2, 1, 0, 3).reshape(x * y * z, -1)

        return f"encoders.{m[1]}.query", reorder
    m = re.fullmatch(r"pts_bbox_head\.transfer_conv\.(\d+)\.0\.(weight|bias)", key)
    if m:
        return f"encoders.{m[1]}.transfer.{m[2]}", None
    m = re.fullmatch(r"pts_bbox_head\.transformer\.(\d+)\.(cams_embeds|level_embeds)", key)
    if m:
        if m[2] == "cams_embeds":
            return f"encoders.{m[1]}.cams_embeds", None
        return f"encoders.{m[1]}.level_embed", lambda t: t[0]
    m = re.fullmatch(r"pts_bbox_head\.transformer\.(\d+)\.encoder\.layers\.(\d+)\.(.+)", key)
    if m:
        return _layer_target(key, f"encoders.{m[1]}.layers.{m[2]}.", m[3])
    deblocks, occ = _head_sequence(len(cfg.volume_sizes))
    m = re.fullmatch(r"pts_bbox_head\.deblocks\.(\d+)\.(\d+)\.(.+)", key)
    if m and int(m[1]) < len(deblocks):
        return f"{deblocks[int(m[1])]}.{m[2]}.{m[3]}", None
    m = re.fullmatch(r"pts_bbox_head\.occ\.(\d+)\.weight", key)
    if m and int(m[1]) < len(occ):
        return f"{occ[int(m[1])]}.weight", None
    raise CheckpointError("checkpoint", f"source key {key!r} is not part of SurroundOcc's published network")


def _layer_target(key: str, ours: str, rest: str) -> tuple[str, Transform | None]:
    """One ``OccLayer`` tensor (``rest`` after ``encoder.layers.J.``) -> our ``EncoderLayer`` tensor under ``ours``."""
    simple = {
        "attentions.0.deformable_attention.sampling_offsets.": "attn.offsets.",
        "attentions.0.deformable_attention.attention_weights.": "attn.weights.",
        "attentions.0.deformable_attention.value_proj.": "attn.value_proj.",
        "attentions.0.output_proj.": "attn.out_proj.",
        "norms.0.": "norm1.", "norms.1.": "norm2.",
        "ffns.0.layers.0.0.": "ffn.0.", "ffns.0.layers.1.": "ffn.2.",
    }
    for theirs, mine in simple.items():
        if rest.startswith(theirs):
            leaf = rest.removeprefix(theirs)
            if mine == "attn.value_proj." and leaf == "weight":  # a linear layer there, a 1x1 conv here
                return ours + mine + leaf, lambda t: t[:, :, None, None] if t.dim() == 2 else t
            return ours + mine + leaf, None
    m = re.fullmatch(r"deblock\.(\d+)\.(\d+)\.(.+)", rest)
    if m:
        return f"{ours}conv.{m[1]}.{m[2]}.{m[3]}", None
    raise CheckpointError("checkpoint", f"source key {key!r} is not part of SurroundOcc's published network")


_LAYER_PARTS = {  # our EncoderLayer's parts -> SurroundOcc's OccLayer's (the inverse of _layer_target's table)
    "attn.offsets.": "attentions.0.deformable_attention.sampling_offsets.",
    "attn.weights.": "attentions.0.deformable_attention.attention_weights.",
    "attn.value_proj.": "attentions.0.deformable_attention.value_proj.",
    "attn.out_proj.": "attentions.0.output_proj.",
    "norm1.": "norms.0.", "norm2.": "norms.1.", "ffn.0.": "ffns.0.layers.0.0.", "ffn.2.": "ffns.0.layers.1.",
}


def source_for(name: str, cfg: ModelConfig) -> str | None:
    """The SurroundOcc key that fills our tensor ``name`` (the inverse of ``target_for``), or None for a tensor
    SurroundOcc has no counterpart of (MMR, FMM)."""
    if name.startswith("backbone.resnet."):
        return "img_backbone." + name.removeprefix("backbone.resnet.")
    m = re.fullmatch(r"backbone\.fpn\.(inner|layer)_blocks\.(\d+)\.0\.(weight|bias)", name)
    if m:
        return f"img_neck.{'lateral' if m[1] == 'inner' else 'fpn'}_convs.{m[2]}.conv.{m[3]}"
    m = re.fullmatch(r"encoders\.(\d+)\.(query|transfer\.(weight|bias)|cams_embeds|level_embed)", name)
    if m:
        i, part = m[1], m[2]
        return {"query": f"pts_bbox_head.volume_embedding.{i}.weight",
                "cams_embeds": f"pts_bbox_head.transformer.{i}.cams_embeds",
                "level_embed": f"pts_bbox_head.transformer.{i}.level_embeds"}.get(
            part, f"pts_bbox_head.transfer_conv.{i}.0.{m[3]}")
    m = re.fullmatch(r"encoders\.(\d+)\.layers\.(\d+)\.(.+)", name)
    if m:
        base, rest = f"pts_bbox_head.transformer.{m[1]}.encoder.layers.{m[2]}.", m[3]
        for mine, theirs in _LAYER_PARTS.items():
            if rest.startswith(mine):
                return base + theirs + rest.removeprefix(mine)
        if rest.startswith("conv."):
            return base + "deblock." + rest.removeprefix("conv.")
        return None
    deblocks, occ = _head_sequence(len(cfg.volume_sizes))
    for k, prefix in enumerate(deblocks):
        if name.startswith(prefix + "."):
            return f"pts_bbox_head.deblocks.{k}.{name.removeprefix(prefix + '.')}"
    for k, prefix in enumerate(occ):
        if name == prefix + ".weight":
            return f"pts_bbox_head.occ.{k}.weight"
    return None


def new_by_design(name: str) -> bool:
    """M²-Occ's own tensors, which no SurroundOcc checkpoint has: MMR, and FMM's prototypes (set to zero)."""
    return name.startswith("mmr.") or name.endswith(".prototypes")


def _missing_error(missing: list[tuple[str, str]], source: dict[str, torch.Tensor]) -> CheckpointError:
    """One line: the source keys expected and not found (the first ten, and a count), the closest ones present."""
    expected = [s for _, s in missing]
    shown = ", ".join(expected[:10]) + (f" and {len(expected) - 10} more" if len(expected) > 10 else "")
    close = difflib.get_close_matches(expected[0], list(source), n=3, cutoff=0.5)
    near = f"; the closest keys present: {', '.join(close)}" if close else ""
    return CheckpointError("checkpoint", f"incomplete: {len(expected)} source keys expected and not found ({shown})"
                           f"{near}; give --allow-missing PATTERN to convert anyway with those tensors left random")


def check_semantic(source: dict[str, torch.Tensor]) -> None:
    """Refuse SurroundOcc's no-semantic (reconstruction) checkpoint by name: its heads have one channel."""
    head = source.get("pts_bbox_head.occ.0.weight")
    if head is not None and head.shape[0] == 1:
        raise CheckpointError("checkpoint", "this is SurroundOcc's no-semantic (reconstruction) checkpoint: its heads "
                              "predict occupancy only (1 channel), not the 17 classes served here; convert the "
                              "semantic one (surroundocc.pth)")


def convert_state(source: dict[str, torch.Tensor], model: M2Occ, allow_missing: Sequence[str] = ()) -> Conversion:
    """Map ``source`` (SurroundOcc's keys) onto ``m2occ.model``'s state dict; refuse unknown keys, wrong shapes and
    missing tensors (every one but MMR and FMM's prototypes must be filled), except those whose expected source key
    (or our name) matches an ``allow_missing`` pattern (fnmatch), which stay random and are listed."""
    check_semantic(source)
    target = model.state_dict()
    out = Conversion(state={})
    for key in sorted(source):
        fate = target_for(key, model.cfg)
        if isinstance(fate, str):
            out.dropped.append([key, fate])
            continue
        name, transform = fate
        if name not in target:
            raise CheckpointError("checkpoint", f"source key {key!r} maps to {name!r}, which this config lacks")
        if name in out.state:
            raise CheckpointError("checkpoint", f"source key {key!r} maps to {name!r} a second time")
        value = source[key].detach().to(torch.float32)
        if key.endswith(".level_embeds") and value.dim() == 2 and value.shape[0] > 1:
            out.dropped.append([f"{key}[1:{value.shape[0]}]", "rows SurroundOcc's transformer never reads (one "
                                "feature level each; row 0 is level_embed)"])
        value = transform(value) if transform is not None else value
        if tuple(value.shape) != tuple(target[name].shape):
            raise CheckpointError("checkpoint", f"shape mismatch at source key {key!r}: {tuple(source[key].shape)} "
                                  f"-> {name} needs {tuple(target[name].shape)} (another config?)")
        out.state[name] = value.contiguous()
        out.mapped.append([key, name])
    missing = []
    for name, value in target.items():
        if name in out.state:
            continue
        if not new_by_design(name):
            expected = source_for(name, model.cfg) or name
            if not any(fnmatch.fnmatchcase(expected, p) or fnmatch.fnmatchcase(name, p) for p in allow_missing):
                missing.append((name, expected))
                continue
            out.left_random.append(name)
        out.new.append(name)
        out.state[name] = torch.zeros_like(value) if name.endswith(".prototypes") else value
    if missing:
        raise _missing_error(missing, source)
    return out


def convert_surroundocc(src: str | Path, out: str | Path, cfg: ModelConfig, variant: str,
                        allow_missing: Sequence[str] = ()) -> dict[str, Any]:
    """Convert, then write ``out`` (.safetensors) and its sidecar atomically; returns the sidecar. Every check runs
    before anything is written. ``allow_missing``: patterns of source keys (or our names) that may be absent, their
    tensors left at their random initialisation and listed in the sidecar (``left_random``)."""
    src, out = Path(src), Path(out)
    if out.suffix != ".safetensors":
        raise CheckpointError("--out", f"{out}: must end in .safetensors")
    if out.exists() and out.is_dir():
        raise CheckpointError("--out", f"{out}: is a folder")
    source = load_pth(src)
    model = M2Occ(cfg)
    conv = convert_state(source, model, allow_missing)
    model.load_state_dict(conv.state, strict=True)
    untrained = ["mmr"] if any(n.startswith("mmr.") for n in conv.new) else []
    extra = {"converted_from": {"format": "surroundocc", "file": src.name, "sha256": checkpoint.sha256_file(src)},
             "keys": {"mapped": conv.mapped, "dropped": conv.dropped, "new": conv.new},
             "untrained": untrained, "left_random": conv.left_random, "allow_missing": list(allow_missing)}
    return checkpoint.save(model, out, variant, extra)
