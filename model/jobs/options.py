"""Option dataclasses of the long-running commands (training, batch scoring), free of torch imports.

The command line builds them from its flags (``from_args``) and takes its defaults from them, so a
default is written once; library callers build them directly.
"""

from __future__ import annotations

import argparse
from dataclasses import MISSING, dataclass, fields
from typing import Any, TypeVar

from m2occ.model.inference.names import PRECISIONS, RUNTIMES

__all__ = ["AMP_MODES", "DEVICES", "FMM_INITS", "PRECISIONS", "RUNTIMES", "ScoreOptions", "TrainOptions", "default",
           "from_args"]

T = TypeVar("T")
DEVICES = ("auto", "cpu", "cuda")  # where a model runs; auto: cuda when available
AMP_MODES = ("off", "bf16", "fp16")  # training precision (autocast; fp16 adds a gradient scaler)
FMM_INITS = ("zero", "class-means")  # warm start: how FMM prototypes the init lacks start (m2occ.model.training.warm_start)


def from_args(cls: type[T], args: argparse.Namespace) -> T:
    """The options dataclass ``cls`` from the parsed flags of the same names."""
    names = {f.name for f in fields(cls)}  # type: ignore[arg-type]
    return cls(**{k: v for k, v in vars(args).items() if k in names})


def default(cls: type, name: str) -> Any:
    """The default of field ``name`` of ``cls`` (for argparse ``default=``)."""
    f = next(f for f in fields(cls) if f.name == name)
    if f.default is not MISSING:
        return f.default
    if f.default_factory is not MISSING:
        return f.default_factory()
    raise KeyError(f"{cls.__name__}.{name} has no default")


@dataclass
class TrainOptions:
    config: str = "small"
    variant: str = "mmr_fmm"
    data: str = ""
    split: str = "train"
    out: str = "runs/train"
    steps: int = 1000
    batch_size: int = 2
    lr: float = 2e-4
    backbone_lr_mult: float = 0.1
    weight_decay: float = 0.01
    warmup: int = 50
    clip: float = 35.0
    rvm: str = "0:0.2,1:0.35,2:0.2,3:0.1,4:0.1,5:0.05"
    recipe: str = "rvm"  # rvm | split | both (m2occ.model.network.config.RECIPES): what the occupancy head trains on
    seed: int = 0
    save_every: int = 100
    threads: int = 0
    class_weights: bool = False  # SurroundOcc's official CE is unweighted
    max_minutes: float = 0.0
    progress: bool = True
    device: str = "auto"  # cpu | cuda | auto (cuda when available)
    amp: str = "off"  # bf16 | fp16 | off
    workers: int = -1  # DataLoader workers; -1 = auto (4 on CUDA, 0 = in-loop loading on CPU)
    init: str = ""  # warm start: a checkpoint whose matching tensors the run starts from (m2occ.model.training.warm_start)
    fmm_init: str = "zero"  # FMM prototypes the init lacks: FMM_INITS
    fmm_init_scenes: int = 8  # training scenes of the class-means pass
    # m2occ.model.network.config.MMRConfig.strip_skip for a fresh MMR (results/synth-small/README.md)
    mmr_strip_skip: bool = False
    keep_every: int = 0  # also keep the weights every N steps: OUT/snapshots/step-NNNNNN.safetensors (0 = never)
    compile: bool = False  # inductor on the backbone, lifting and head, the lifting on static slots (train.compile_parts)


@dataclass
class ScoreOptions:
    data: str
    out: str
    checkpoint: str | None = None  # None = the shipped default
    split: str = "val"
    drop: str = ""
    protocol: str = ""
    shard: str = ""  # "i/n"; "" = from the environment (JOB_COMPLETION_INDEX, M2OCC_SHARDS), else 0/1
    batch_size: int = 4  # in-flight requests when scoring through a service
    workers: int = 2  # sample-loading threads
    seed: int = 0
    progress: bool = True
    device: str = "auto"  # in-process scoring: cpu | cuda | auto (cuda when available)
    # in-process scoring: m2occ.model.inference.runtime (RUNTIMES); auto measures (m2occ.model.inference.autoselect)
    runtime: str = "auto"
    precision: str = "auto"  # in-process scoring: PRECISIONS
    mcap: str = ""  # a folder: one MCAP recording per scene and setting (m2occ.model.evaluation.recording); "" = none
