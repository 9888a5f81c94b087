"""Training losses: per output CE (ignore 255) + MonoScene geo_scal + sem_scal, weighted coarse->fine, + MMR.

Output weights follow SurroundOcc: 0.125 / 0.25 / 0.5 / 1.0 from coarse to fine (generally
0.5^(n-1-i)); each output is supervised by the ground truth downsampled to its scale
(``m2occ.model.network.voxels.downsample_labels``). The CE is unweighted, as in SurroundOcc's official head
(``nn.CrossEntropyLoss(ignore_index=255)``); optional 1/log(frequency) class weights exist for
experiments (``m2occ train --class-weights``).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from m2occ.model.network.config import IGNORE_LABEL
from m2occ.model.network.voxels import downsample_labels

_EPS = 1e-6


def _bce_to_one(x: torch.Tensor) -> torch.Tensor:
    return F.binary_cross_entropy(x.clamp(_EPS, 1 - _EPS), torch.ones_like(x))


def geo_scal_loss(logits: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """MonoScene's geometry scene-class-affinity loss. logits [B, K, X, Y, Z]; target [B, X, Y, Z]."""
    probs = logits.softmax(1)
    mask = target != IGNORE_LABEL
    nonempty_p = (1 - probs[:, 0])[mask]
    empty_p = probs[:, 0][mask]
    nonempty_t = (target[mask] != 0).float()
    inter = (nonempty_t * nonempty_p).sum()
    precision = inter / (nonempty_p.sum() + _EPS)
    recall = inter / (nonempty_t.sum() + _EPS)
    spec = ((1 - nonempty_t) * empty_p).sum() / ((1 - nonempty_t).sum() + _EPS)
    return _bce_to_one(precision) + _bce_to_one(recall) + _bce_to_one(spec)


def sem_scal_loss(logits: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """MonoScene's semantic scene-class-affinity loss (precision, recall, specificity per present class)."""
    k = logits.shape[1]
    mask = target != IGNORE_LABEL
    probs = logits.softmax(1).permute(0, 2, 3, 4, 1)[mask]  # [M, K]
    t = target[mask].long()
    onehot = F.one_hot(t, k).float()  # [M, K]
    present = onehot.sum(0) > 0
    if not bool(present.any()):
        return logits.sum() * 0
    nom = (probs * onehot).sum(0)
    precision = nom / (probs.sum(0) + _EPS)
    recall = nom / (onehot.sum(0) + _EPS)
    spec = ((1 - probs) * (1 - onehot)).sum(0) / ((1 - onehot).sum(0) + _EPS)
    # BCE(x, 1) = -log(x), per class; averaged over the classes present in the target.
    loss = sum(-torch.log(x.clamp(_EPS, 1 - _EPS)) for x in (precision, recall, spec))
    return loss[present].sum() / present.sum()


def output_weights(n: int) -> list[float]:
    """Coarse->fine weights 0.5^(n-1-i): [0.125, 0.25, 0.5, 1.0] for 4 outputs."""
    return [0.5 ** (n - 1 - i) for i in range(n)]


def occupancy_loss(
    outputs: list[torch.Tensor], labels: torch.Tensor, class_weights: torch.Tensor | None = None
) -> tuple[torch.Tensor, dict[str, float]]:
    """outputs coarse->fine, each [B, 17, X_s, Y_s, Z_s]; labels [B, X, Y, Z] at the finest grid.

    Returns the weighted sum and a dict of the per-term values (for logging).
    """
    total = labels.new_zeros((), dtype=torch.float32)
    parts: dict[str, float] = {}
    full = labels.shape[1:]
    for i, (w, logits) in enumerate(zip(output_weights(len(outputs)), outputs, strict=True)):
        factor = tuple(g // o for g, o in zip(full, logits.shape[2:], strict=True))
        assert all(o * f == g for o, f, g in zip(logits.shape[2:], factor, full, strict=True)), (
            f"output {i} grid {tuple(logits.shape[2:])} does not divide labels {tuple(full)}"
        )
        gt = downsample_labels(labels, factor).long()
        ce = F.cross_entropy(logits, gt, weight=class_weights, ignore_index=IGNORE_LABEL)
        geo = geo_scal_loss(logits, gt)
        sem = sem_scal_loss(logits, gt)
        total = total + w * (ce + geo + sem)
        parts[f"ce{i}"] = float(ce.detach())
        parts[f"geo{i}"] = float(geo.detach())
        parts[f"sem{i}"] = float(sem.detach())
    return total, parts


def class_weights_from_counts(counts: torch.Tensor) -> torch.Tensor:
    """SurroundOcc's class weights 1 / log(count + 0.001) from per-class voxel counts [17], mean-normalised.

    Counts below e are clamped so a class absent from the data does not get an infinite weight.
    """
    w = 1.0 / torch.log(counts.double().clamp(min=3.0) + 0.001)
    return (w / w.mean()).float()
