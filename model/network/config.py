"""Model configurations as plain dataclasses: ``paper``, ``small`` and ``tiny``.

``paper`` carries SurroundOcc's published numbers (ResNet-101 + FPN 512 ch at strides 8/16/32, volumes
100x100x8 / 50x50x4 / 25x25x2, dims [128, 256, 512], encoder layers [1, 3, 6], deformable points
[2, 4, 8], 8 heads, 200x200x16 grid, 4 supervised outputs) plus the M²-Occ paper's MMR decoder
(6 blocks, 8 heads, MLP ratio 4, layer scale) and single-prototype FMM (lambda = 0.1).

``small`` is the CPU-trainable variant the service ships: ResNet-18 cut after layer3 (FPN at strides
8/16 only, so layer4 costs nothing), two volumes 50x50x4 / 25x25x2 and a 100x100x8 output grid (1 m
voxels over the same range). ``tiny`` is for tests. Every config keeps the same point-cloud range,
the same 17 classes and the same code path; only sizes change. Levels are listed fine to coarse:
``fpn_strides[i]`` feeds ``volume_sizes[i]``; the decoder adds one more x2 upsampling, so the output
grid is twice the finest volume.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from m2occ.model.errors import ConfigError
from m2occ.proto.vocab import CLASS_COLORS, CLASS_NAMES, NUSCENES_CAMERAS

__all__ = ["CLASS_COLORS", "CLASS_NAMES", "CONFIGS", "IGNORE_LABEL", "NUM_CLASSES", "NUSCENES_CAMERAS", "PROTOCOLS",
           "RECIPES", "VARIANTS",
           "FMMConfig", "MMRConfig", "ModelConfig", "get_config", "variant_config"]

NUM_CLASSES = len(CLASS_NAMES)
IGNORE_LABEL = 255


@dataclass(frozen=True)
class MMRConfig:
    """Multi-view Masked Reconstruction decoder (paper §III-B)."""

    dim: int = 512
    blocks: int = 6
    heads: int = 8
    mlp_ratio: float = 4.0
    layer_scale_init: float = 0.1
    loss_weight: float = 1.0
    # Beyond the paper: the coarse reconstruction adds the neighbours' strips themselves at the columns they
    # cover, so the decoder predicts a correction there (and the interior) instead of recreating the strips from
    # its tokens. Measured (scripts/mmr_regions.py, results/synth-small/mmr_regions/): without it, 600 warm-started
    # steps left MMR's output in the strips worse than a plain copy of them (0.44-0.96 vs 0.30-0.71 of the variance).
    # Off for checkpoints written before it existed.
    strip_skip: bool = False


@dataclass(frozen=True)
class FMMConfig:
    """Feature Memory Module (paper §III-C). ``num_prototypes`` = N_p sub-prototypes per class in multi mode."""

    ema_lambda: float = 0.1
    num_prototypes: int = 4
    temperature: float = 0.1


@dataclass(frozen=True)
class ModelConfig:
    name: str
    camera_names: tuple[str, ...] = NUSCENES_CAMERAS
    # Network input size (H, W). Must be divisible by the coarsest stride. ``input_fit`` says how an image of
    # another size gets there: "resize" stretches it to the input size (small, tiny: the calibration follows, so
    # the geometry stays exact); "pad" scales it by one factor until it fits (nuScenes' 1600x900: factor 1) and
    # pads the bottom and right, as SurroundOcc pads 900 rows to 928 (``fit_size``).
    image_height: int = 928
    image_width: int = 1600
    input_fit: str = "resize"
    pc_range: tuple[float, float, float, float, float, float] = (-50.0, -50.0, -5.0, 50.0, 50.0, 3.0)
    backbone_depth: int = 101  # torchvision ResNet depth: 18, 34, 50 or 101 (caffe style: 50, 101 or 152)
    # "torchvision": a torchvision ResNet with GroupNorm, from scratch (small, tiny; m2occ.model.network.backbone).
    # "surroundocc": SurroundOcc's caffe-style ResNet with DCNv2 in the ``dcn_stages`` and frozen BN, the FPN
    # after it (paper; m2occ.model.network.caffe_resnet), the network SurroundOcc's published weights load into.
    backbone_style: str = "torchvision"
    backbone_width: int = 64  # channels of the stem and of stage 1's bottleneck (caffe style; mmdet's base_channels)
    dcn_stages: tuple[bool, ...] = (False, False, True, True)
    fpn_channels: int = 512
    fpn_strides: tuple[int, ...] = (8, 16, 32)
    volume_sizes: tuple[tuple[int, int, int], ...] = ((100, 100, 8), (50, 50, 4), (25, 25, 2))
    volume_dims: tuple[int, ...] = (128, 256, 512)
    encoder_layers: tuple[int, ...] = (1, 3, 6)
    num_points: tuple[int, ...] = (2, 4, 8)
    num_heads: int = 8
    # Channels of the last decoder conv block (the output grid); the finest volume's block has twice as
    # many. 32 as in SurroundOcc (its conv_output ends [..., 64, 64, 32]).
    out_dim: int = 32
    # "m2occ": voxel queries + a learned position MLP, the camera features projected per level inside the
    # attention, nothing for a voxel no camera sees (small, tiny). "surroundocc": SurroundOcc's lifting
    # (volume embeddings alone as queries; a 1x1 conv + ReLU per level, camera and level embeddings added to the
    # features; the attention's output projection after the camera mean, so an unseen voxel gets its bias), the
    # one its weights compute (m2occ.model.network.lifting).
    lifting_style: str = "m2occ"
    use_mmr: bool = True
    use_fmm: bool = True
    fmm_mode: str = "single"  # "single" | "multi"
    # Where FMM refines: "encoder" = one memory per encoder volume before the 3D decoder, gated by a first
    # decoder pass (the authors' wiring, docs/fidelity.md); "decoder" = one memory in the finest decoder
    # block (how checkpoints written before this field were trained; kept so that they still load).
    fmm_at: str = "encoder"
    mmr: MMRConfig = field(default_factory=MMRConfig)
    fmm: FMMConfig = field(default_factory=FMMConfig)

    def __post_init__(self) -> None:
        n = len(self.fpn_strides)
        for fname in ("volume_sizes", "volume_dims", "encoder_layers", "num_points"):
            if len(getattr(self, fname)) != n:
                raise ConfigError(fname, f"needs one entry per FPN level ({n}), got {len(getattr(self, fname))}")
        for a, b in zip(self.volume_sizes[:-1], self.volume_sizes[1:], strict=True):
            if any(x != 2 * y for x, y in zip(a, b, strict=True)):
                raise ConfigError("volume_sizes", f"each level must halve the previous one: {a} -> {b}")
        if self.image_height % self.fpn_strides[-1] or self.image_width % self.fpn_strides[-1]:
            raise ConfigError("image_size", f"must be divisible by the coarsest stride {self.fpn_strides[-1]}")
        if self.fmm_mode not in ("single", "multi"):
            raise ConfigError("fmm_mode", f"must be 'single' or 'multi', got {self.fmm_mode!r}")
        if self.fmm_at not in ("encoder", "decoder"):
            raise ConfigError("fmm_at", f"must be 'encoder' or 'decoder', got {self.fmm_at!r}")
        if self.backbone_style not in ("torchvision", "surroundocc"):
            raise ConfigError("backbone_style", f"must be 'torchvision' or 'surroundocc', got {self.backbone_style!r}")
        if self.lifting_style not in ("m2occ", "surroundocc"):
            raise ConfigError("lifting_style", f"must be 'm2occ' or 'surroundocc', got {self.lifting_style!r}")
        if self.input_fit not in ("resize", "pad"):
            raise ConfigError("input_fit", f"must be 'resize' or 'pad', got {self.input_fit!r}")
        if len(self.camera_names) < 2:
            raise ConfigError("camera_names", "a rig needs at least 2 cameras")

    @property
    def image_size(self) -> tuple[int, int]:
        return (self.image_height, self.image_width)

    def fit_size(self, width: int, height: int) -> tuple[int, int]:
        """(W, H) an image of ``width`` x ``height`` is scaled to before it is placed at the top left of the network
        input: the input size itself with "resize"; with "pad" the largest size of the image's aspect that fits
        (the rest is padding; 1600x900 into 1600x928 stays 1600x900)."""
        if self.input_fit == "resize":
            return (self.image_width, self.image_height)
        s = min(self.image_width / width, self.image_height / height)
        return (min(self.image_width, round(width * s)), min(self.image_height, round(height * s)))

    @property
    def grid_size(self) -> tuple[int, int, int]:
        x, y, z = self.volume_sizes[0]
        return (2 * x, 2 * y, 2 * z)

    @property
    def voxel_size(self) -> tuple[float, float, float]:
        r = self.pc_range
        g = self.grid_size
        return ((r[3] - r[0]) / g[0], (r[4] - r[1]) / g[1], (r[5] - r[2]) / g[2])

    @property
    def num_outputs(self) -> int:
        return len(self.volume_sizes) + 1

    @property
    def num_classes(self) -> int:
        return NUM_CLASSES

    def replace(self, **changes: Any) -> ModelConfig:
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @staticmethod
    def from_dict(d: dict[str, Any]) -> ModelConfig:
        known = {f.name for f in dataclasses.fields(ModelConfig)}
        unknown = set(d) - known
        if unknown:
            raise ConfigError(sorted(unknown)[0], "unknown config field")
        kw = dict(d)
        kw.setdefault("fmm_at", "decoder")  # written before the field existed: FMM sat in the decoder
        kw["mmr"] = MMRConfig(**kw.get("mmr", {}))
        kw["fmm"] = FMMConfig(**kw.get("fmm", {}))
        for k, v in list(kw.items()):
            if isinstance(v, list):
                kw[k] = tuple(tuple(x) if isinstance(x, list) else x for x in v)
        return ModelConfig(**kw)


def paper() -> ModelConfig:
    """SurroundOcc + M²-Occ at the published size: SurroundOcc's own network (caffe ResNet-101 with DCNv2 and
    frozen BN, its lifting, 1600x900 padded to 1600x928), the one its published nuScenes weights load into."""
    return ModelConfig(name="paper", backbone_style="surroundocc", lifting_style="surroundocc", input_fit="pad")


def small() -> ModelConfig:
    """CPU-sized: the shipped schedule (1,200 steps from scratch, then 2,400 warm-started) trains on 2 cores
    (the shipped m2occ-small's 2,400 steps took 77 min on a Zen 4: model/checkpoints/m2occ-small.json)."""
    return ModelConfig(
        name="small",
        image_height=160,
        image_width=288,
        backbone_depth=18,
        fpn_channels=64,
        fpn_strides=(8, 16),
        volume_sizes=((50, 50, 4), (25, 25, 2)),
        volume_dims=(48, 96),
        encoder_layers=(1, 2),
        num_points=(4, 4),
        num_heads=4,
        out_dim=24,
        mmr=MMRConfig(dim=96, blocks=3, heads=4, mlp_ratio=4.0),
        fmm=FMMConfig(num_prototypes=3),
    )


def tiny() -> ModelConfig:
    """For tests: forward well under 0.5 s on a CPU."""
    return ModelConfig(
        name="tiny",
        image_height=64,
        image_width=128,
        backbone_depth=18,
        fpn_channels=32,
        fpn_strides=(8, 16),
        volume_sizes=((20, 20, 2), (10, 10, 1)),
        volume_dims=(16, 32),
        encoder_layers=(1, 1),
        num_points=(2, 2),
        num_heads=2,
        out_dim=8,
        mmr=MMRConfig(dim=32, blocks=2, heads=2, mlp_ratio=2.0),
        fmm=FMMConfig(num_prototypes=2),
    )


CONFIGS = {"paper": paper, "small": small, "tiny": tiny}


def get_config(name: str) -> ModelConfig:
    """The named config ("paper", "small" or "tiny"), or the config of a JSON file (``ModelConfig.to_dict``'s form,
    as a checkpoint's sidecar holds it under "config": another size of the same network, e.g. a test fixture's)."""
    if name in CONFIGS:
        return CONFIGS[name]()
    path = Path(name)
    if name.endswith(".json") and path.is_file():
        try:
            d = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise ConfigError("config", f"{name}: not a config JSON ({exc})") from exc
        try:
            return ModelConfig.from_dict(d.get("config", d) if isinstance(d, dict) else d)
        except (TypeError, AttributeError) as exc:
            raise ConfigError("config", f"{name}: not a config JSON ({exc})") from exc
    raise ConfigError("config", f"unknown config {name!r}; choose one of {sorted(CONFIGS)} or a config .json file")


def variant_config(cfg: ModelConfig, variant: str) -> ModelConfig:
    """Flags for the paper's ablation rows and the baselines, all on the same code.

    baseline / baseline_rvm: SurroundOcc (no MMR, no FMM); mmr: MMR only; mmr_fmm: MMR + single-proto FMM;
    mmr_fmm_multi: MMR + multi-proto FMM. Random view masking is a training choice (model.training.train), not a flag.
    """
    table = {
        "baseline": dict(use_mmr=False, use_fmm=False),
        "baseline_rvm": dict(use_mmr=False, use_fmm=False),
        "mmr": dict(use_mmr=True, use_fmm=False),
        "mmr_fmm": dict(use_mmr=True, use_fmm=True, fmm_mode="single"),
        "mmr_fmm_multi": dict(use_mmr=True, use_fmm=True, fmm_mode="multi"),
    }
    if variant not in table:
        raise ConfigError("variant", f"unknown variant {variant!r}; choose one of {sorted(table)}")
    return cfg.replace(**table[variant])


VARIANTS = ("baseline", "baseline_rvm", "mmr", "mmr_fmm", "mmr_fmm_multi")
# Training recipes (what the occupancy head trains on, m2occ.model.network.m2occ.M2Occ.forward): "rvm" the randomly
# masked views, "split" the full views with masking for the MMR loss only (the authors'), "both" each.
RECIPES = ("rvm", "split", "both")
# Evaluation protocols of m2occ.model.evaluation.evaluate (here, with the other names the command line offers as choices).
PROTOCOLS = ("paper", "single", "dropout", "full", "ablation")
