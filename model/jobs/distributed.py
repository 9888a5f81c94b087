"""Data-parallel training plumbing: the torchrun environment, the process group, reductions, rank-0 writing.

``torchrun --nproc-per-node K $(which m2occ) train ...`` sets WORLD_SIZE / RANK / LOCAL_RANK (and the
rendezvous); ``context()`` reads them (world 1 when absent, so a plain ``m2occ train`` is unchanged)
and ``init`` opens the process group: NCCL on CUDA, gloo on CPU. Each rank uses ``cuda:LOCAL_RANK`` on
CUDA. Only rank 0 writes files; logged values are averaged over ranks first (``mean``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import torch

from m2occ.model.errors import ConfigError
from m2occ.model.jobs.options import DEVICES


@dataclass(frozen=True)
class Context:
    world_size: int = 1
    rank: int = 0
    local_rank: int = 0

    @property
    def distributed(self) -> bool:
        return self.world_size > 1

    @property
    def is_main(self) -> bool:
        return self.rank == 0


def _env_int(name: str, default: int) -> int:
    value = os.environ.get(name)
    if value is None or value == "":
        return default
    try:
        return int(value)
    except ValueError as exc:
        raise ConfigError(name, f"must be an integer, got {value!r}") from exc


def context() -> Context:
    """This process's place in a torchrun launch (world 1, rank 0 without torchrun)."""
    ctx = Context(_env_int("WORLD_SIZE", 1), _env_int("RANK", 0), _env_int("LOCAL_RANK", 0))
    if ctx.world_size < 1 or not 0 <= ctx.rank < ctx.world_size:
        raise ConfigError("RANK", f"need 0 <= RANK < WORLD_SIZE, got {ctx.rank} / {ctx.world_size}")
    return ctx


def device_for(requested: str, ctx: Context) -> torch.device:
    """``cpu`` / ``cuda`` (``auto``: cuda when available); on CUDA each rank takes ``cuda:LOCAL_RANK``."""
    if requested == "auto":
        requested = "cuda" if torch.cuda.is_available() else "cpu"
    if requested == "cuda":
        if not torch.cuda.is_available():
            raise ConfigError("device", "cuda was asked for but torch sees no CUDA device")
        return torch.device("cuda", ctx.local_rank % max(1, torch.cuda.device_count()))
    if requested not in DEVICES:
        raise ConfigError("device", f"must be one of {', '.join(DEVICES)}, got {requested!r}")
    return torch.device("cpu")


def init(ctx: Context, device: torch.device) -> None:
    if ctx.distributed and not torch.distributed.is_initialized():
        backend = "nccl" if device.type == "cuda" else "gloo"
        if device.type == "cuda":
            torch.cuda.set_device(device)
        torch.distributed.init_process_group(backend=backend, rank=ctx.rank, world_size=ctx.world_size)


def shutdown(ctx: Context) -> None:
    if ctx.distributed and torch.distributed.is_initialized():
        torch.distributed.destroy_process_group()


def mean(values: list[float], ctx: Context, device: torch.device) -> list[float]:
    """The mean over ranks of each value (identity in one process)."""
    if not ctx.distributed:
        return values
    t = torch.tensor(values, dtype=torch.float64, device=device)
    torch.distributed.all_reduce(t)
    return (t / ctx.world_size).tolist()


def barrier(ctx: Context) -> None:
    if ctx.distributed:
        torch.distributed.barrier()
