"""Feature Memory Module (paper §III-C): refine voxel features with class prototypes.

Prototypes m [K, N_p, D] are buffers (saved in checkpoints, never trained by gradient). The injection
is x' = x + sum_k P(k) sum_j alpha_kj m_kj, with P the softmax of a coarse classification of x (the
decoder's logits at the same scale), **detached** as in the authors' code (the injection must not train
the coarse classifier to pull its logits toward whatever the prototypes add), and alpha the sub-prototype
weights: 1 in single-prototype mode,
softmax_j(cos(x, m_kj) / tau) in multi-prototype mode. In training, each prototype is updated by EMA
with the mean feature of the voxels whose ground truth is its class (multi mode: the voxels of that
class whose best-matching sub-prototype it is): m <- (1 - lambda) m + lambda mean, lambda = 0.1.
Single-prototype memories start at zero (so FMM starts as the identity); multi-prototype ones start
at small random values so that the cosine assignment can tell the sub-prototypes apart.

Where the memories sit (``ModelConfig.fmm_at``: one per encoder volume before the decoder, as the authors
wire it) is ``m2occ.model.network.m2occ``'s business; what differs from the paper and the authors' code, point by point
(gate, placement, voxel order, update): docs/fidelity.md.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from m2occ.model.network.config import IGNORE_LABEL


class FeatureMemory(nn.Module):
    def __init__(self, dim: int, num_classes: int, mode: str, num_prototypes: int, ema_lambda: float, tau: float):
        super().__init__()
        assert mode in ("single", "multi"), mode
        self.mode = mode
        self.np = 1 if mode == "single" else num_prototypes
        self.ema_lambda = ema_lambda
        self.tau = tau
        init = torch.zeros(num_classes, self.np, dim) if mode == "single" else torch.randn(num_classes, self.np, dim)
        self.register_buffer("prototypes", init * 0.02)

    def weights(self, feats: torch.Tensor, protos: torch.Tensor | None = None) -> torch.Tensor:
        """feats [B, V, D] -> alpha [B, V, K, N_p] (sums to 1 over N_p)."""
        protos = self.prototypes if protos is None else protos
        b, v, _ = feats.shape
        k = protos.shape[0]
        if self.mode == "single":
            return feats.new_ones(b, v, k, 1)
        cos = torch.einsum("bvd,kjd->bvkj", F.normalize(feats, dim=-1), F.normalize(protos, dim=-1))
        return (cos / self.tau).softmax(-1)

    def forward(self, x: torch.Tensor, coarse_logits: torch.Tensor, labels: torch.Tensor | None = None) -> torch.Tensor:
        """x [B, D, X, Y, Z]; coarse_logits [B, K, X, Y, Z]; labels [B, X, Y, Z] (training) -> x' like x."""
        b, d = x.shape[:2]
        assert coarse_logits.shape[2:] == x.shape[2:], "coarse logits and features must share the grid"
        feats = x.flatten(2).transpose(1, 2)  # [B, V, D]
        # The gate is detached (authors' code): FMM's injection never trains the coarse classifier.
        p = coarse_logits.detach().flatten(2).transpose(1, 2).float().softmax(-1).to(x.dtype)  # [B, V, K]
        # A copy: the EMA update below changes the buffer in place, and autograd needs the old values.
        protos = self.prototypes.clone().to(x.dtype)
        alpha = self.weights(feats, protos)
        k, n_p, _ = protos.shape
        # sum_k P(k) sum_j alpha_kj m_kj as one matmul (an exported graph would broadcast the three-way einsum)
        mem = (p.unsqueeze(-1) * alpha).reshape(b, -1, k * n_p) @ protos.reshape(k * n_p, d)  # [B, V, D]
        if self.training and labels is not None:
            self.ema_update(feats.detach(), labels, alpha.detach())
        return x + mem.transpose(1, 2).reshape_as(x)

    @torch.no_grad()
    def class_sums(self, feats: torch.Tensor, labels: torch.Tensor, alpha: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Per (class, sub-prototype) feature sums [K*N_p, D] and voxel counts [K*N_p] of one batch.

        feats [B, V, D]; labels [B, X, Y, Z] at the same grid; alpha [B, V, K, N_p]. A voxel counts for its
        own class's best-matching sub-prototype; ignored voxels (255) for none. Summed over every rank in
        data-parallel training, so each rank gets the global batch's sums.
        """
        k, n_p, d = self.prototypes.shape
        lab = labels.reshape(-1).long()
        f = feats.reshape(-1, d).float()
        keep = lab != IGNORE_LABEL
        lab, f = lab[keep], f[keep]
        a = alpha.reshape(-1, k, n_p)[keep]
        sub = a[torch.arange(lab.numel(), device=lab.device), lab].argmax(-1)  # best sub-prototype of own class
        slot = lab * n_p + sub
        sums = torch.zeros(k * n_p, d, device=f.device).index_add_(0, slot, f)
        counts = torch.zeros(k * n_p, device=f.device).index_add_(0, slot, torch.ones_like(slot, dtype=torch.float32))
        if torch.distributed.is_available() and torch.distributed.is_initialized():
            # Data-parallel training: the class means of the whole global batch, so every rank applies the
            # same update and the prototypes stay identical (and equal to a one-process run's).
            torch.distributed.all_reduce(sums)
            torch.distributed.all_reduce(counts)
        return sums, counts

    @torch.no_grad()
    def ema_update(self, feats: torch.Tensor, labels: torch.Tensor, alpha: torch.Tensor) -> None:
        """feats [B, V, D]; labels [B, X, Y, Z] at the same grid; alpha [B, V, K, N_p]."""
        k, n_p, d = self.prototypes.shape
        sums, counts = self.class_sums(feats, labels, alpha)
        seen = counts > 0
        means = sums[seen] / counts[seen].unsqueeze(-1)
        protos = self.prototypes.view(k * n_p, d)
        protos[seen] = (1 - self.ema_lambda) * protos[seen] + self.ema_lambda * means.to(protos.dtype)

    @torch.no_grad()
    def set_to_means(self, sums: torch.Tensor, counts: torch.Tensor) -> int:
        """Prototypes := the class means ``sums / counts`` ([K*N_p, D], [K*N_p]) where a class was seen.

        Multi-prototype memories keep their random offsets on top, so that the sub-prototypes of a class
        stay apart. Returns the number of (class, sub-prototype) slots set.
        """
        k, n_p, d = self.prototypes.shape
        seen = counts > 0
        protos = self.prototypes.view(k * n_p, d)
        offset = protos[seen] if self.mode == "multi" else 0.0
        protos[seen] = (sums[seen] / counts[seen].unsqueeze(-1)).to(protos.dtype) + offset
        return int(seen.sum())
