"""Multi-view Masked Reconstruction (paper §III-B): recover a missing camera's features from its neighbours.

For a missing view v, a W-wide token map is built at the coarsest FPN level: the right-edge strip of
v's left neighbour (w_left columns) on the left, the left-edge strip of its right neighbour
(w_right columns) on the right, learnable mask tokens in between. Strip widths are the physical
overlaps derived from calibration (``m2occ.model.network.rig``). A neighbour that is itself missing contributes
mask tokens instead of a strip. A learnable positional embedding is added and a transformer decoder
(pre-norm blocks, residual with layer scale) predicts the whole map.

Finer levels: the decoder runs at the coarsest level only, and a learned upsampler (transposed
convolutions) produces each finer level the lifting uses. Why: attention cost grows with the square
of the token count (stride 8 has 16x the tokens of stride 32), and at the coarse level the neighbour
strips are wide in angle but few in tokens, which is what the decoder needs to propagate context
across the image; the upsampler only has to add texture consistent with that layout. The MSE loss
supervises every level, so the upsampled maps match the backbone's own finer features.

Every missing view is reconstructed, as in the paper, even when both of its neighbours are
missing too: the decoder then sees only mask tokens and the positional embedding and predicts the
prior layout it learned under random view masking (road low in the image, buildings high), which
still beats leaving those voxels unseen. ``evidence`` tells callers which strips were real. All
views to reconstruct in a batch go through the decoder as one batch: one pass, whatever the number of missing views.

Paper vs the authors' code vs this module, point by point (strips, widths, tokens, mask tokens, positional
embedding, decoder, loss, inference; and the authors' bugs we do not copy): docs/fidelity.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from m2occ.model.network.config import ModelConfig


@dataclass(frozen=True)
class NeighbourTable:
    """Per camera of one sample: ``left[i]``, ``right[i]`` camera indices and strip widths (coarse columns)."""

    left: tuple[int, ...]
    right: tuple[int, ...]
    w_left: tuple[int, ...]
    w_right: tuple[int, ...]

    def tensor(self) -> torch.Tensor:
        """[N, 4] int64: (left, right, w_left, w_right) per camera, what ``reconstruct_all`` takes."""
        return torch.tensor([self.left, self.right, self.w_left, self.w_right], dtype=torch.int64).T.contiguous()


class DecoderBlock(nn.Module):
    """Pre-norm transformer block with layer scale: x + g1*attn(n1(x)); x + g2*mlp(n2(x))."""

    def __init__(self, dim: int, heads: int, mlp_ratio: float, layer_scale: float) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(dim)
        self.attn = nn.MultiheadAttention(dim, heads, batch_first=True)
        self.gamma1 = nn.Parameter(torch.full((dim,), layer_scale))
        self.norm2 = nn.LayerNorm(dim)
        hidden = int(dim * mlp_ratio)
        self.mlp = nn.Sequential(nn.Linear(dim, hidden), nn.GELU(), nn.Linear(hidden, dim))
        self.gamma2 = nn.Parameter(torch.full((dim,), layer_scale))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x [M, T, D] -> [M, T, D]."""
        y = self.norm1(x)
        x = x + self.gamma1 * self.attn(y, y, y, need_weights=False)[0]
        return x + self.gamma2 * self.mlp(self.norm2(x))


class MaskedReconstruction(nn.Module):
    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        c, d = cfg.fpn_channels, cfg.mmr.dim
        coarse = cfg.fpn_strides[-1]
        self.h, self.w = cfg.image_height // coarse, cfg.image_width // coarse
        self.in_proj = nn.Linear(c, d)
        self.mask_token = nn.Parameter(torch.randn(d) * 0.02)
        self.pos = nn.Parameter(torch.randn(1, self.h * self.w, d) * 0.02)
        self.blocks = nn.ModuleList(
            DecoderBlock(d, cfg.mmr.heads, cfg.mmr.mlp_ratio, cfg.mmr.layer_scale_init) for _ in range(cfg.mmr.blocks)
        )
        self.norm = nn.LayerNorm(d)
        self.out_proj = nn.Linear(d, c)
        ups = []
        for s in cfg.fpn_strides[:-1]:
            steps = int(math.log2(coarse // s))
            layers: list[nn.Module] = []
            for _ in range(steps):
                layers += [nn.ConvTranspose2d(c, c, 2, stride=2), nn.GELU()]
            layers.append(nn.Conv2d(c, c, 3, padding=1))
            ups.append(nn.Sequential(*layers))
        self.upsamplers = nn.ModuleList(ups)
        self.strip_skip = cfg.mmr.strip_skip
        if self.strip_skip:  # the outputs start at zero: a fresh MMR reconstructs the strips as they are
            for layer in (self.out_proj, *(up[-1] for up in self.upsamplers)):
                nn.init.zeros_(layer.weight)
                nn.init.zeros_(layer.bias)

    def targets(self, present: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Which views to reconstruct (every missing one): flat indices b*N+n [M], sample b [M], camera n [M]."""
        n = present.shape[1]
        idx = (~present).reshape(-1).nonzero().squeeze(1)
        return idx, idx // n, idx % n

    def decode(
        self, coarse: torch.Tensor, present: torch.Tensor, tables: list[NeighbourTable], flat: torch.Tensor,
        feats: list[torch.Tensor] | None = None,
    ) -> list[torch.Tensor]:
        """Reconstruct the views ``flat`` (b*N+n) in one decoder pass.

        coarse [B, N, C, h, w] coarsest-level features (zeros where missing); present [B, N] bool; ``feats``: every
        level (fine to coarse, [B, N, C, h_l, w_l]), for ``MMRConfig.strip_skip`` (default: the coarse one only).
        Returns one map per FPN level, fine to coarse, each [M, C, h_l, w_l].
        """
        b, n, c, h, w = coarse.shape
        assert (h, w) == (self.h, self.w), f"coarse map must be {self.h}x{self.w}, got {h}x{w}"
        m = flat.numel()
        tokens = self.in_proj(coarse.permute(0, 1, 3, 4, 2).reshape(b * n, h, w, c))  # [B*N, h, w, D]
        # Source (camera, column) of every column of every target map; -1 = mask token.
        src_cam = torch.full((m, w), -1, dtype=torch.long)
        src_col = torch.zeros((m, w), dtype=torch.long)
        pres = present.tolist()
        for j, f in enumerate(flat.tolist()):
            bi, ni = divmod(f, n)
            t = tables[bi]
            left, right, wl, wr = t.left[ni], t.right[ni], t.w_left[ni], t.w_right[ni]
            if pres[bi][left] and wl > 0:
                src_cam[j, :wl] = bi * n + left
                src_col[j, :wl] = torch.arange(w - wl, w)
            if pres[bi][right] and wr > 0:
                src_cam[j, w - wr :] = bi * n + right
                src_col[j, w - wr :] = torch.arange(0, wr)
        src_cam, src_col = src_cam.to(coarse.device), src_col.to(coarse.device)
        strips = tokens[src_cam.clamp(min=0), :, src_col].permute(0, 2, 1, 3)  # [M, w, h, D] -> [M, h, w, D]
        is_mask = (src_cam < 0).view(m, 1, w, 1)
        skips = None
        if self.strip_skip:  # per level, the strips themselves of the views reconstructed [M, C, h_l, w_l]
            table = torch.stack([t.tensor() for t in tables]).to(coarse.device)  # [B, N, 4]
            skips = [self.strip_copy(f, present, table, f.shape[-1] // self.w).flatten(0, 1).index_select(0, flat)
                     for f in (feats if feats is not None else [coarse])]
        return self._predict(torch.where(is_mask, self.mask_token.view(1, 1, 1, -1), strips), skips)

    def _predict(self, x: torch.Tensor, skips: list[torch.Tensor] | None = None) -> list[torch.Tensor]:
        """Token maps [M, h, w, D] (strips and mask tokens) -> reconstructions per level, fine to coarse [M, C, h_l, w_l].

        ``skips`` (``MMRConfig.strip_skip``): per level, fine to coarse, the neighbours' strips themselves [M, C, h_l,
        w_l] (zero elsewhere), added to that level's output: the decoder and upsamplers predict a correction.
        """
        m, h, w, _ = x.shape
        x = x.reshape(m, h * w, -1) + self.pos
        for blk in self.blocks:
            x = blk(x)
        x = self.out_proj(self.norm(x))  # [M, h*w, C]
        recon = x.transpose(1, 2).reshape(m, -1, h, w)
        outs = [up(recon) for up in self.upsamplers] + [recon]
        if skips is not None:
            for o, sk in zip(outs, skips, strict=True):
                assert sk.shape == o.shape, f"skip {tuple(sk.shape)} vs reconstruction {tuple(o.shape)}"
            outs = [o + sk.to(o.dtype) for o, sk in zip(outs, skips, strict=True)]
        return outs

    def strip_copy(self, f: torch.Tensor, present: torch.Tensor, table: torch.Tensor, scale: int) -> torch.Tensor:
        """f [B, N, C, h, w] one level's features (``scale`` = its columns per coarse column); table [N, 4] or
        [B, N, 4] (left, right, w_left, w_right at the coarse level) -> [B, N, C, h, w]: each view's neighbours'
        overlap strips at the columns they cover — the left neighbour's last ``w_left * scale`` columns on the left,
        the right neighbour's first ``w_right * scale`` on the right (the right one wins where they meet, as in
        the token map) — zero elsewhere and where that neighbour is missing."""
        b, n, c, h, w = f.shape
        table = table.expand(b, n, 4) if table.dim() == 2 else table
        col = torch.arange(w, device=f.device).view(1, 1, w)
        left, right, wl, wr = (table[..., i : i + 1] for i in range(4))  # each [B, N, 1]
        wl, wr = wl * scale, wr * scale
        by_col = f.permute(0, 1, 4, 2, 3).reshape(b, n * w, c, h)  # [B, N*w, C, h]
        lidx = (left * w + (col + w - wl).clamp(0, w - 1)).reshape(b, n * w)
        ridx = (right * w + (col - (w - wr)).clamp(0, w - 1)).reshape(b, n * w)
        lsrc = torch.gather(by_col, 1, lidx.view(b, n * w, 1, 1).expand(b, n * w, c, h)).view(b, n, w, c, h)
        rsrc = torch.gather(by_col, 1, ridx.view(b, n * w, 1, 1).expand(b, n * w, c, h)).view(b, n, w, c, h)
        use_l = (col < wl) & torch.gather(present, 1, left.view(b, n)).view(b, n, 1)  # [B, N, w]
        use_r = (col >= w - wr) & torch.gather(present, 1, right.view(b, n)).view(b, n, 1)
        out = torch.where(use_l.view(b, n, w, 1, 1), lsrc, torch.zeros_like(lsrc))
        out = torch.where(use_r.view(b, n, w, 1, 1), rsrc, out)
        return out.permute(0, 1, 3, 4, 2)  # [B, N, C, h, w]

    def reconstruct_all(
        self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor
    ) -> list[torch.Tensor]:
        """``forward`` with shapes that do not depend on the data, for exported graphs (``m2occ.model.inference.export``).

        feats per level [B, N, C, h_l, w_l] (zeros where missing); present [B, N] bool; table [N, 4] int64
        (left, right, w_left, w_right per camera: a ``NeighbourTable`` as a tensor, shared by the batch).
        Every view is reconstructed, one decoder pass over B*N maps, and the missing ones replace their zeros;
        a present view's reconstruction is discarded, so the result equals ``forward``'s (which decodes the
        missing views only). The strip columns are computed from the table in the graph, so one exported graph
        serves every calibration: the table is an input (``m2occ.model.inference.export``).
        """
        coarse = feats[-1]
        b, n, c, h, w = coarse.shape
        assert (h, w) == (self.h, self.w), f"coarse map must be {self.h}x{self.w}, got {h}x{w}"
        assert table.shape == (n, 4), f"table must be [N,4], got {tuple(table.shape)}"
        tokens = self.in_proj(coarse.permute(0, 1, 4, 3, 2))  # [B, N, w, h, D]
        by_column = tokens.reshape(b, n * w, h, -1)
        col = torch.arange(w, device=coarse.device).view(1, w)
        left, right, wl, wr = (table[:, i : i + 1] for i in range(4))  # each [N, 1]
        # The left strip is the left neighbour's last wl columns, the right strip the right neighbour's first wr.
        left_col = (col + w - wl).clamp(0, w - 1)
        right_col = (col - (w - wr)).clamp(0, w - 1)
        left_src = by_column.index_select(1, (left * w + left_col).reshape(-1)).view(b, n, w, h, -1)
        right_src = by_column.index_select(1, (right * w + right_col).reshape(-1)).view(b, n, w, h, -1)
        use_left = (col < wl).unsqueeze(0) & present[:, left.view(-1)].unsqueeze(-1)  # [B, N, w]
        use_right = (col >= w - wr).unsqueeze(0) & present[:, right.view(-1)].unsqueeze(-1)
        mask_token = self.mask_token.view(1, 1, 1, 1, -1)
        x = torch.where(use_left.view(b, n, w, 1, 1), left_src, mask_token)
        x = torch.where(use_right.view(b, n, w, 1, 1), right_src, x)  # the right strip wins, as in ``decode``
        skips = None
        if self.strip_skip:
            skips = [self.strip_copy(f, present, table, f.shape[-1] // self.w).flatten(0, 1) for f in feats]
        recons = self._predict(x.permute(0, 1, 3, 2, 4).reshape(b * n, h, w, -1), skips)
        keep = present.view(b, n, 1, 1, 1)
        return [torch.where(keep, f, r.view_as(f).to(f.dtype)) for f, r in zip(feats, recons, strict=True)]

    def reconstruct_views(
        self, feats: list[torch.Tensor], present: torch.Tensor, table: torch.Tensor, targets: torch.Tensor
    ) -> list[torch.Tensor]:
        """``forward`` for one frame with shapes a graph can hold: only the views ``targets`` are decoded.

        feats per level [1, N, C, h_l, w_l] (zeros where missing); present [1, N] bool; table [N, 4] int64 (a
        ``NeighbourTable`` as a tensor); targets [M] int64, M >= 1, the missing cameras. Returns the features per
        level [1, N, C, h_l, w_l] with the targets' reconstructions in place of their zeros (``forward``'s first
        output). Everything is a tensor op (the strip columns come from the table), so the MMR stage of the staged
        graphs (``m2occ.model.inference.stages.MMRGraph``) is this method: one decoder pass of batch M, M dynamic.
        """
        coarse = feats[-1]
        b, n, c, h, w = coarse.shape
        assert b == 1, f"reconstruct_views takes one frame, got a batch of {b}"
        assert (h, w) == (self.h, self.w), f"coarse map must be {self.h}x{self.w}, got {h}x{w}"
        assert table.shape == (n, 4), f"table must be [N,4], got {tuple(table.shape)}"
        m = targets.shape[0]
        rows = table.index_select(0, targets)  # [M, 4]
        left_src, right_src, use_left, use_right = self._target_strips(coarse, present, rows, 1)
        # in_proj is per token, so projecting the gathered strips equals gathering the projected map (``decode``)
        x = torch.where(use_left.view(m, w, 1, 1), self.in_proj(left_src), self.mask_token.view(1, 1, 1, -1))
        x = torch.where(use_right.view(m, w, 1, 1), self.in_proj(right_src), x)  # the right strip wins, as in ``decode``
        skips = None
        if self.strip_skip:  # ``strip_copy`` of the targets alone
            skips = []
            for f in feats:
                ls, rs, ul, ur = self._target_strips(f, present, rows, f.shape[-1] // self.w)
                strip = torch.where(ur.view(*ur.shape, 1, 1), rs, torch.where(ul.view(*ul.shape, 1, 1), ls, 0.0))
                skips.append(strip.permute(0, 3, 2, 1))  # [M, w_l, h_l, C] -> [M, C, h_l, w_l]
        recons = self._predict(x.permute(0, 2, 1, 3), skips)  # [M, h, w, D] -> per level [M, C, h_l, w_l]
        # Each camera's row of the reconstructions by a one-hot [N, M] product: a scatter (index_copy) would be a
        # graph's slowest op (OpenVINO runs ScatterElementsUpdate and its index broadcast as reference code).
        onehot = (targets.view(1, m) == torch.arange(n, device=targets.device).view(n, 1)).to(coarse.dtype)  # [N, M]
        is_target = onehot.sum(1).view(1, n, 1, 1, 1) > 0
        out = []
        for f, r in zip(feats, recons, strict=True):
            by_camera = (onehot @ r.flatten(1).to(f.dtype)).view(1, n, *r.shape[1:])  # [1, N, C, h_l, w_l]
            out.append(torch.where(is_target, by_camera, f))
        return out

    @staticmethod
    def _target_strips(
        f: torch.Tensor, present: torch.Tensor, rows: torch.Tensor, scale: int
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """The neighbours' strips of the target views at one level, by plain index gathers (``reconstruct_views``).

        f [1, N, C, h, w]; present [1, N] bool; rows [M, 4] the targets' (left, right, w_left, w_right), widths in
        coarse columns, ``scale`` this level's columns per coarse column. Returns (left [M, w, h, C], right
        [M, w, h, C], use_left [M, w], use_right [M, w]): every column of each target map as its left / right
        neighbour's column there would fill it, and whether that column is a real strip of a present neighbour.
        """
        _, n, c, h, w = f.shape
        m = rows.shape[0]
        by_column = f[0].permute(0, 3, 2, 1).reshape(n * w, h, c)  # [N*w, h, C]: one row per (camera, column)
        col = torch.arange(w, device=f.device).view(1, w)
        left, right, wl, wr = (rows[:, i : i + 1] for i in range(4))  # each [M, 1]
        wl, wr = wl * scale, wr * scale
        # the left strip is the left neighbour's last wl columns, the right strip the right neighbour's first wr
        left_src = by_column.index_select(0, (left * w + (col + w - wl).clamp(0, w - 1)).reshape(-1)).view(m, w, h, c)
        right_src = by_column.index_select(0, (right * w + (col - (w - wr)).clamp(0, w - 1)).reshape(-1)).view(m, w, h, c)
        use_left = (col < wl) & present[0].index_select(0, left.view(-1)).view(m, 1)
        use_right = (col >= w - wr) & present[0].index_select(0, right.view(-1)).view(m, 1)
        return left_src, right_src, use_left, use_right

    def forward(
        self, feats: list[torch.Tensor], present: torch.Tensor, tables: list[NeighbourTable]
    ) -> tuple[list[torch.Tensor], torch.Tensor, torch.Tensor, list[torch.Tensor]]:
        """feats: per level (fine to coarse) [B, N, C, h_l, w_l]; present [B, N] bool.

        Returns (features with reconstructed views filled in, reconstructed [B, N] bool, flat indices [M],
        reconstructions per level [M, C, h_l, w_l]).
        """
        b, n = present.shape
        flat, _, _ = self.targets(present)
        reconstructed = torch.zeros(b * n, dtype=torch.bool, device=present.device)
        if flat.numel() == 0:
            return feats, reconstructed.view(b, n), flat, []
        recons = self.decode(feats[-1], present, tables, flat, feats)
        reconstructed[flat] = True
        out = []
        for f, r in zip(feats, recons, strict=True):
            assert f.shape[2:] == r.shape[1:], f"level shape {tuple(f.shape)} vs reconstruction {tuple(r.shape)}"
            out.append(f.flatten(0, 1).index_copy(0, flat, r.to(f.dtype)).view_as(f))
        return out, reconstructed.view(b, n), flat, recons


def mmr_loss(recons: list[torch.Tensor], true_feats: list[torch.Tensor], flat: torch.Tensor, batch: int) -> torch.Tensor:
    """Per-sample MMR loss [B]: the normalised MSE of each sample's reconstructed views, 0 for a sample without any.

    recons: per level [M, C, h, w] for the views ``flat`` (b*N+n) [M]; true_feats: per level [B, N, C, h, w]
    (the targets, detached here). Per view and level: the mean squared error divided by the variance of that
    view's true features, i.e. the fraction of the target's variance the reconstruction misses (1.0 = no
    better than predicting the view's mean feature, 0 = exact); averaged over levels, then over the sample's
    reconstructed views. Why not the paper's Eq. 5 as written (the squared error summed per view): its scale
    grows with C*h*w and with the feature magnitude, which drifts while the backbone trains from scratch, so
    no fixed weight balances it against the occupancy loss; the normalised form has a fixed scale (about 1
    at the start), so one weight (``MMRConfig.loss_weight``) holds for every config and stage of training.
    Per sample, so that a batch's mean is the same whether it runs in one process or split across ranks.
    """
    out = true_feats[0].new_zeros(batch)
    if flat.numel() == 0:
        return out
    per_view = torch.zeros(flat.numel(), device=out.device, dtype=out.dtype)
    for r, t in zip(recons, true_feats, strict=True):
        target = t.flatten(0, 1).index_select(0, flat).detach()
        err = (r - target).pow(2).flatten(1).mean(1)
        per_view = per_view + err / target.flatten(1).var(1).clamp(min=1e-6)
    per_view = per_view / len(recons)
    n = true_feats[0].shape[1]
    owner = flat // n
    sums = out.index_add(0, owner, per_view)
    counts = torch.zeros_like(out).index_add(0, owner, torch.ones_like(per_view))
    return sums / counts.clamp(min=1)


def evidence(present: list[bool], table: NeighbourTable, index: int) -> tuple[bool, bool]:
    """Whether the reconstruction of camera ``index`` had a real (left, right) neighbour strip to read."""
    return (
        present[table.left[index]] and table.w_left[index] > 0,
        present[table.right[index]] and table.w_right[index] > 0,
    )
