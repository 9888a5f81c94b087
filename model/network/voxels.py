"""Label-grid utilities shared by losses, FMM and evaluation: downsampling GT to coarser scales."""

from __future__ import annotations

import torch

from m2occ.model.network.config import IGNORE_LABEL, NUM_CLASSES


def downsample_labels(labels: torch.Tensor, factor: int | tuple[int, int, int]) -> torch.Tensor:
    """labels [B, X, Y, Z] integer -> [B, X/fx, Y/fy, Z/fz] (same dtype); ``factor`` one int or one per axis.

    A coarse voxel takes the most frequent non-empty class of its children (occupied if any child
    is, as when voxelising the label points at the coarser size); else empty if any child is empty;
    else 255 (all children ignored). Ties go to the lower class index.
    """
    fx, fy, fz = (factor, factor, factor) if isinstance(factor, int) else factor
    if fx == fy == fz == 1:
        return labels
    b, x, y, z = labels.shape
    assert x % fx == 0 and y % fy == 0 and z % fz == 0, f"grid {x, y, z} not divisible by {fx, fy, fz}"
    lab = labels.long().view(b, x // fx, fx, y // fy, fy, z // fz, fz).permute(0, 1, 3, 5, 2, 4, 6)
    lab = lab.reshape(-1, fx * fy * fz)
    lab = torch.where(lab == IGNORE_LABEL, torch.full_like(lab, NUM_CLASSES), lab)
    counts = torch.zeros(lab.shape[0], NUM_CLASSES + 1, dtype=torch.int32, device=labels.device)
    counts.scatter_add_(1, lab, torch.ones_like(lab, dtype=torch.int32))
    occ = counts[:, 1:NUM_CLASSES]
    best = occ.argmax(1) + 1
    out = torch.where(
        occ.sum(1) > 0, best, torch.where(counts[:, 0] > 0, torch.zeros_like(best), torch.full_like(best, IGNORE_LABEL))
    )
    return out.view(b, x // fx, y // fy, z // fz).to(labels.dtype)
