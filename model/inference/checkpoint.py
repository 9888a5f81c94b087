"""Checkpoints: safetensors weights + a JSON sidecar (config, classes, variant, sha256). Never unpickles.

``save(model, path, variant, extra)`` writes ``path`` (``*.safetensors``, the weights and FMM
prototypes, with the config JSON also in the safetensors header) and ``path.with_suffix('.json')``
(the sidecar: config, class names, variant, sha256 of the weights file, plus ``extra`` such as the
training record). ``load(path, expect_config=None)`` checks the sha256 and that the config in the
sidecar, the header and (when given) the caller's config agree, and refuses with a
``CheckpointError`` naming the file and the expected checksum otherwise.

Every other file beside a checkpoint is read and written here too (the section at the end): the accuracy record
``NAME.accuracy.json`` (``load_accuracy``, ``store_accuracy``), the quantised stage graphs ``NAME.int8.STAGE.xml`` and
their record ``NAME.int8.json`` (``int8_for``, ``int8_graphs``, ``write_int8_record``, ``int8_sha256``).
"""

from __future__ import annotations

import hashlib
import json
import logging
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import load_file, save_file

from m2occ.model.data.atomic import atomic_write, atomic_write_json
from m2occ.model.errors import CheckpointError, ConfigError
from m2occ.model.network.config import CLASS_NAMES, ModelConfig
from m2occ.model.network.m2occ import M2Occ

log = logging.getLogger("m2occ.checkpoint")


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
    if "mmr" in meta.get("untrained", []) and model.mmr is not None:
        # A converted SurroundOcc checkpoint (m2occ.model.inference.convert): its MMR was never trained, so a missing
        # view stays what SurroundOcc makes of it (zero features, seen by no voxel) until training fills it in.
        model.mmr = None
        log.warning("MMR is untrained in this checkpoint: missing views are not reconstructed",
                    extra={"path": str(path)})
    model.to(device).eval()
    return LoadedCheckpoint(model, cfg, str(meta.get("variant", "")), actual, meta, path)


def state_equal(a: M2Occ, b: M2Occ) -> bool:
    sa, sb = a.state_dict(), b.state_dict()
    return sa.keys() == sb.keys() and all(torch.equal(sa[k], sb[k]) for k in sa)


# ---- sidecar files beside a checkpoint: every format read and written here --------------------------------
# NAME.json (the sidecar above), NAME.accuracy.json (m2occ.model.evaluation.accuracy's record of each runtime x
# precision against fp32 eager), NAME.int8.STAGE.xml + .bin (the quantised OpenVINO graphs of the stages
# our runtimes serve, m2occ.model.inference.stages) and NAME.int8.json (their record: what they
# were quantised from, and how they were checked); NAME.graphs/ (the fp32 stage graphs exported ahead of time).
# The int8 record is what names "the int8 graphs": ``int8_for`` returns its path, and the stage files are found
# beside it (``int8_graphs``).

INT8_STAGES = ("backbone", "mmr", "decoder")  # m2occ.model.inference.stages.STAGES, in the order they run


def accuracy_path(ckpt: str | Path) -> Path:
    """Where a checkpoint's accuracy record lives: ``NAME.accuracy.json`` beside ``NAME.safetensors``."""
    p = Path(ckpt)
    return p.with_name(p.stem + ".accuracy.json")


def load_accuracy(ckpt: str | Path, sha256: str) -> dict | None:
    """The accuracy record of the checkpoint with weights ``sha256``, or None (absent, or for other weights)."""
    path = accuracy_path(ckpt)
    if not path.is_file():
        return None
    try:
        record = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError("checkpoint", f"{path}: not valid JSON ({exc})") from exc
    if record.get("sha256") != sha256:
        log.warning("accuracy record is for other weights: ignored", extra={"path": str(path)})
        return None
    return record


def store_accuracy(ckpt: str | Path, record: dict) -> Path:
    """Write ``record`` beside ``ckpt``, keeping the rows of an earlier record of the same weights and scenes."""
    path = accuracy_path(ckpt)
    if path.is_file():
        old = json.loads(path.read_text())
        same = all(old.get(k) == record[k] for k in ("sha256", "data", "split", "scenes"))
        if same:
            record = {**record, "rows": {**old.get("rows", {}), **record["rows"]}}
    atomic_write_json(path, record, indent=1)
    return path


def graphs_dir(ckpt: str | Path) -> Path:
    """Where the checkpoint's fp32 stage graphs exported ahead of time live (``m2occ export --stages``, e.g. at image
    build time): ``NAME.graphs/`` beside it, one subfolder per (weights, code) key
    (``m2occ.model.inference.autoselect.graphs_key``). Only read at start-up, so it may be read-only."""
    p = Path(ckpt)
    return p.with_name(p.stem + ".graphs")


def int8_path(ckpt: str | Path) -> Path:
    """Where a checkpoint's int8 record lives, ``NAME.int8.json``; its stage graphs lie beside it (``int8_graphs``)."""
    p = Path(ckpt)
    return p.with_name(p.stem + ".int8.json")


def int8_graphs(record: str | Path, stages: tuple[str, ...] | None = None) -> dict[str, Path]:
    """{stage: IR .xml} of the int8 record ``NAME.int8.json``: ``NAME.int8.STAGE.xml`` (+ .bin) beside it, for
    ``stages`` (default: the stages the record names; a record that cannot be read names none)."""
    r = Path(record)
    assert r.name.endswith(".int8.json"), f"an int8 record is NAME.int8.json, got {r.name}"
    if stages is None:
        try:
            stages = tuple(s for s in INT8_STAGES if s in json.loads(r.read_text()).get("graphs", {}))
        except (OSError, json.JSONDecodeError, AttributeError):
            stages = ()
    base = r.name[: -len(".json")]
    return {stage: r.with_name(f"{base}.{stage}.xml") for stage in stages}


def int8_sha256(record: str | Path, stages: tuple[str, ...] | None = None) -> str:
    """sha256 over the int8 stage graphs' .xml and .bin (megabytes: read once per file version and process);
    ``stages`` as in ``int8_graphs``."""
    files = [p for xml in int8_graphs(record, stages).values() for p in (xml, xml.with_suffix(".bin")) if p.is_file()]
    return _sha_of(tuple((str(p), p.stat().st_mtime_ns, p.stat().st_size) for p in files))


@lru_cache(maxsize=8)
def _sha_of(files: tuple[tuple[str, int, int], ...]) -> str:
    h = hashlib.sha256()
    for name, _, _ in files:
        h.update(Path(name).read_bytes())
    return h.hexdigest()


def int8_for(ckpt: str | Path, sha256: str) -> Path | None:
    """The checkpoint's int8 record when its graphs were made from these weights and are intact, else None.

    ``write_int8_record`` keeps in ``NAME.int8.json`` the weights' sha256 the graphs were quantised from and the
    graphs' own (``int8_sha256``). Graphs of other weights (the checkpoint was replaced), a changed file or a
    missing stage are never run: they would answer for another model.
    """
    record = int8_path(ckpt)
    graphs = int8_graphs(record) if record.is_file() else {}
    if not graphs or not all(p.is_file() for p in graphs.values()):
        return None
    try:
        meta = json.loads(record.read_text())
    except json.JSONDecodeError:
        return None
    if meta.get("weights_sha256") != sha256 or meta.get("int8_sha256") != int8_sha256(record):
        log.warning("int8 graphs are not of these weights (or were changed): ignored", extra={"path": str(record)})
        return None
    return record


def write_int8_record(record: Path, weights_sha256: str, checkpoint_name: str, stages: tuple[str, ...],
                      details: dict[str, Any]) -> Path:
    """Write the int8 record ``record`` (``NAME.int8.json``, what ``int8_for`` checks) for the graphs of ``stages``
    beside it; ``details``: how they were made."""
    side = {"weights_sha256": weights_sha256, "int8_sha256": int8_sha256(record, stages), "checkpoint": checkpoint_name,
            "graphs": {s: p.name for s, p in int8_graphs(record, stages).items()}, **details}
    atomic_write_json(Path(record), side, indent=1)
    return Path(record)
