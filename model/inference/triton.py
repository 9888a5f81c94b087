"""The Triton model repository of a checkpoint's whole graph (``m2occ export --triton``): its ``config.pbtxt``
(the Open Inference Protocol's tensors and the dynamic batcher) and the ONNX file (``m2occ.model.inference.export``)."""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from m2occ.model.inference.export import GRAPH_OUTPUTS
from m2occ.model.network.m2occ import M2Occ

__all__ = ["TritonSpec", "triton_config", "triton_spec", "write_triton_repository"]


@dataclass(frozen=True)
class TritonSpec:
    """What the Triton repository's config says: the OIP tensors of ``m2occ.model`` and the batcher."""

    name: str
    max_batch_size: int
    preferred_batch_sizes: tuple[int, ...]
    max_queue_delay_us: int
    inputs: tuple[tuple[str, str, tuple[int, ...]], ...]  # (name, Triton data type, dims without batch)
    outputs: tuple[tuple[str, str, tuple[int, ...]], ...]


def triton_spec(model: M2Occ, max_batch_size: int = 4, max_queue_delay_us: int = 2000) -> TritonSpec:
    cfg = model.cfg
    n = len(cfg.camera_names)
    h, w = cfg.image_size
    grid = tuple(cfg.grid_size)
    inputs = (("images", "TYPE_UINT8", (n, 3, h, w)), ("lidar2img", "TYPE_FP32", (n, 4, 4)),
              ("view_mask", "TYPE_BOOL", (n,)))
    outputs = tuple((name, "TYPE_UINT8", grid) for name in GRAPH_OUTPUTS)
    sizes = tuple(s for s in (1, 2, 4, 8) if s <= max_batch_size)
    return TritonSpec("m2occ", max_batch_size, sizes, max_queue_delay_us, inputs, outputs)


def triton_config(spec: TritonSpec) -> str:
    """config.pbtxt text for the ONNX Runtime backend (KIND_CPU; Triton moves it to a GPU if it has one)."""

    def tensors(key: str, items: tuple[tuple[str, str, tuple[int, ...]], ...]) -> str:
        body = ",\n".join(f'  {{ name: "{n}" data_type: {t} dims: [ {", ".join(map(str, d))} ] }}' for n, t, d in items)
        return f"{key} [\n{body}\n]"

    return "\n".join([
        f'name: "{spec.name}"',
        'backend: "onnxruntime"',
        f"max_batch_size: {spec.max_batch_size}",
        tensors("input", spec.inputs),
        tensors("output", spec.outputs),
        "dynamic_batching {",
        f"  preferred_batch_size: [ {', '.join(map(str, spec.preferred_batch_sizes))} ]",
        f"  max_queue_delay_microseconds: {spec.max_queue_delay_us}",
        "}",
        "instance_group [ { count: 1 kind: KIND_CPU } ]",
        "",
    ])


def write_triton_repository(onnx_path: Path, repo: Path, spec: TritonSpec) -> Path:
    """``repo/<name>/config.pbtxt`` + ``repo/<name>/1/model.onnx``; built beside and moved in whole."""
    repo.mkdir(parents=True, exist_ok=True)
    final = repo / spec.name
    with tempfile.TemporaryDirectory(dir=repo) as tmp:
        staged = Path(tmp) / spec.name
        (staged / "1").mkdir(parents=True)
        shutil.copyfile(onnx_path, staged / "1" / "model.onnx")
        (staged / "config.pbtxt").write_text(triton_config(spec))
        if final.exists():
            shutil.rmtree(final)
        shutil.move(str(staged), final)
    return final


