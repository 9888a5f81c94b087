"""Checkpoints: safetensors weights + a JSON sidecar (config, classes, variant, sha256). Never unpickles.

``save(model, path, variant, extra)`` writes ``path`` (``*.safetensors``, the weights and FMM
prototypes, with the config JSON also in the safetensors header) and ``path.with_suffix('.json')``
(the sidecar: config, class names, variant, sha256 of the weights file, plus ``extra`` such as the
training record). ``load(path, expect_config=None)`` checks the sha256 and that the config in the
sidecar, the header and (when given) the caller's config agree, and refuses with a
``CheckpointError`` naming the file and the expected checksum otherwise.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import load_file, save_file

from model.data.atomic import atomic_write, atomic_write_json
from model.errors import CheckpointError, ConfigError
from model.network.config import CLASS_NAMES, ModelConfig
from model.network.m2occ import M2Occ


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sidecar_path(path: Path) -> Path:
    return Path(path).with_suffix(".json")


@dataclass
class LoadedCheckpoint:
    model: M2Occ
    config: ModelConfig
    variant: str
    sha256: str
    meta: dict[str, Any]
    path: Path


def save(model: M2Occ, path: str | Path, variant: str, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Write weights + sidecar atomically; returns the sidecar dict."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous().cpu() for k, v in model.state_dict().items()}
    atomic_write(path, lambda tmp: save_file(state, str(tmp), metadata={"m2occ_config": model.cfg.to_json(),
                                                                         "variant": variant}))
    meta = {
        "file": path.name,
        "sha256": sha256_file(path),
        "variant": variant,
        "config": model.cfg.to_dict(),
        "classes": list(CLASS_NAMES),
        "format": "safetensors",
        **(extra or {}),
    }
    atomic_write_json(sidecar_path(path), meta, indent=1)
    return meta


def read_sidecar(path: str | Path) -> dict[str, Any]:
    side = sidecar_path(Path(path))
    if not side.is_file():
        raise CheckpointError("checkpoint", f"{side}: sidecar JSON with the checksum is missing")
    try:
        return json.loads(side.read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError("checkpoint", f"{side}: not valid JSON ({exc})") from exc


def verify(path: str | Path) -> tuple[dict, str]:
    """(sidecar, sha256) once the weights file exists and matches the sidecar's checksum, else ``CheckpointError``."""
    path = Path(path)
    meta = read_sidecar(path)
    expected = meta.get("sha256", "?")
    if not path.is_file():
        raise CheckpointError("checkpoint", f"{path}: weights file is missing (expected sha256 {expected})")
    actual = sha256_file(path)
    if actual != expected:
        raise CheckpointError(
            "checkpoint", f"{path}: sha256 mismatch (file is corrupted): expected {expected}, got {actual}"
        )
    return meta, actual


def load(path: str | Path, expect_config: ModelConfig | None = None, device: str = "cpu") -> LoadedCheckpoint:
    """Verified load: sha256 of the weights, config agreement, exact state-dict keys and shapes."""
    path = Path(path)
    meta, actual = verify(path)
    try:
        cfg = ModelConfig.from_dict(meta["config"])
    except (KeyError, TypeError, ConfigError) as exc:
        raise CheckpointError("checkpoint", f"{path}: sidecar config is invalid ({exc})") from exc
    if expect_config is not None and expect_config != cfg:
        diff = [
            k for k in expect_config.to_dict() if expect_config.to_dict()[k] != cfg.to_dict().get(k)
        ]
        raise CheckpointError("config", f"{path}: checkpoint config differs from the requested one in {diff}")
    try:
        with safe_open(str(path), framework="pt") as f:
            header = (f.metadata() or {}).get("m2occ_config")
        state = load_file(str(path), device=device)
    except (SafetensorError, OSError) as exc:
        raise CheckpointError("checkpoint", f"{path}: not a readable safetensors file ({exc})") from exc
    if header is None or ModelConfig.from_dict(json.loads(header)) != cfg:
        raise CheckpointError("checkpoint", f"{path}: config in the weights header differs from the sidecar's")
    model = M2Occ(cfg)
    own = model.state_dict()
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    if missing or unexpected:
        raise CheckpointError(
            "checkpoint",
            f"{path}: weights do not match the config (missing {missing[:3]}, unexpected {unexpected[:3]})",
        )
    for k, v in state.items():
        if own[k].shape != v.shape:
            raise CheckpointError("checkpoint", f"{path}: tensor {k} has shape {tuple(v.shape)}, config wants "
                                  f"{tuple(own[k].shape)}")
    model.load_state_dict(state)
    model.to(device).eval()
    return LoadedCheckpoint(model, cfg, str(meta.get("variant", "")), actual, meta, path)


def state_equal(a: M2Occ, b: M2Occ) -> bool:
    sa, sb = a.state_dict(), b.state_dict()
    return sa.keys() == sb.keys() and all(torch.equal(sa[k], sb[k]) for k in sa)
