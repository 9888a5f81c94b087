"""M2Occ: backbone (present views only) -> MMR (missing views, one pass) -> lifting -> head -> FMM -> logits.

With ``use_mmr = use_fmm = False`` this is the SurroundOcc baseline: missing views are simply not
seen by any voxel. Every row of the paper's ablation table is this class with other flags.

The neighbour ring and overlap widths MMR needs are derived per sample from ``lidar2img`` (via
``m2occ.model.network.rig``), so the same weights serve any rig the calibration describes.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import torch
from torch import nn

from m2occ.model.network.backbone import Backbone
from m2occ.model.network.caffe_resnet import CaffeBackbone
from m2occ.model.network.config import IGNORE_LABEL, NUM_CLASSES, RECIPES, ModelConfig
from m2occ.model.network.fmm import FeatureMemory
from m2occ.model.network.head import OccupancyHead
from m2occ.model.network.lifting import VolumeEncoder
from m2occ.model.network.mmr import MaskedReconstruction, NeighbourTable, mmr_loss
from m2occ.model.network.rig import Rig
from m2occ.model.network.voxels import downsample_labels


@lru_cache(maxsize=256)
def _table_cached(key: bytes, n: int, image_size: tuple[int, int], stride: int) -> NeighbourTable:
    mats = np.frombuffer(key, dtype=np.float32).reshape(n, 4, 4)
    h, w = image_size
    names = [str(i) for i in range(n)]
    rig = Rig.from_lidar2img(names, list(mats), [(w, h)] * n, field_prefix="lidar2img")
    left, right, wl, wr = [], [], [], []
    for name in names:
        ln, rn = rig.neighbours(name)
        cl, cr = rig.overlap_columns(name, stride)
        left.append(int(ln))
        right.append(int(rn))
        wl.append(cl)
        wr.append(cr)
    return NeighbourTable(tuple(left), tuple(right), tuple(wl), tuple(wr))


def neighbour_table(lidar2img: torch.Tensor, image_size: tuple[int, int], stride: int) -> NeighbourTable:
    """Ring neighbours and overlap widths (columns at ``stride``) of one sample's cameras; lidar2img [N, 4, 4]."""
    mats = lidar2img.detach().to("cpu", torch.float32).contiguous().numpy()
    return _table_cached(mats.tobytes(), mats.shape[0], image_size, stride)


class M2Occ(nn.Module):
    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.backbone: nn.Module = CaffeBackbone(cfg) if cfg.backbone_style == "surroundocc" else Backbone(cfg)
        self.encoders = nn.ModuleList(
            VolumeEncoder(cfg.pc_range, size, dim, cfg.fpn_channels, layers, cfg.num_heads, points, cfg.lifting_style,
                          len(cfg.camera_names))
            for size, dim, layers, points in zip(
                cfg.volume_sizes, cfg.volume_dims, cfg.encoder_layers, cfg.num_points, strict=True
            )
        )
        self.head = OccupancyHead(cfg.volume_dims, cfg.out_dim)
        self.mmr = MaskedReconstruction(cfg) if cfg.use_mmr else None
        fmm = cfg.fmm
        # One memory per encoder volume (fmm_at="encoder", the authors' wiring), or one in the finest decoder
        # block (fmm_at="decoder", checkpoints trained before it). Exactly one of the two is set with FMM.
        self.fmm_volumes = (
            nn.ModuleList(
                FeatureMemory(d, NUM_CLASSES, cfg.fmm_mode, fmm.num_prototypes, fmm.ema_lambda, fmm.temperature)
                for d in cfg.volume_dims
            )
            if cfg.use_fmm and cfg.fmm_at == "encoder"
            else None
        )
        self.fmm = (
            FeatureMemory(self.head.fmm_dim, NUM_CLASSES, cfg.fmm_mode, fmm.num_prototypes, fmm.ema_lambda,
                          fmm.temperature)
            if cfg.use_fmm and cfg.fmm_at == "decoder"
            else None
        )

    def _features(
        self, images: torch.Tensor, view_mask: torch.Tensor, with_targets: bool
    ) -> tuple[list[torch.Tensor], list[torch.Tensor] | None]:
        """Per level [B, N, C, h, w], zeros for missing views; plus MMR targets when ``with_targets``.

        The backbone runs on the present views only, in training as in inference, so a masked view's
        pixels cannot reach any present view's features (nor, the norms being per image, any statistic).
        With ``with_targets`` (training with MMR) the masked views' true features, the reconstruction
        targets, come from a second, gradient-free pass over the masked views alone; they enter the MMR
        loss and nothing else. Targets are per level [B, N, C, h, w] (zeros at present views).
        """
        b, n = view_mask.shape
        flat_imgs = images.flatten(0, 1)
        feats = self._scatter(flat_imgs, view_mask.reshape(-1), b, n)
        targets = None
        if with_targets and not bool(view_mask.all()):
            with torch.no_grad():
                targets = self._scatter(flat_imgs, ~view_mask.reshape(-1), b, n)
        return feats, targets

    def _scatter(self, flat_imgs: torch.Tensor, which: torch.Tensor, b: int, n: int) -> list[torch.Tensor]:
        """Backbone on the views ``which`` [B*N] bool of images [B*N, 3, H, W]; per level [B, N, C, h, w], 0 elsewhere."""
        idx = which.nonzero().squeeze(1)
        h, w = self.cfg.image_size
        c = self.cfg.fpn_channels
        if idx.numel() == 0:
            return [flat_imgs.new_zeros(b, n, c, h // s, w // s) for s in self.cfg.fpn_strides]
        out = []
        for f in self.backbone(flat_imgs.index_select(0, idx)):
            full = f.new_zeros(b * n, *f.shape[1:]).index_copy(0, idx, f)
            out.append(full.view(b, n, *f.shape[1:]))
        return out

    def forward(
        self,
        images: torch.Tensor,
        lidar2img: torch.Tensor,
        view_mask: torch.Tensor,
        labels: torch.Tensor | None = None,
        features: list[torch.Tensor] | None = None,
        recipe: str = "rvm",
        slots: int = 0,
    ) -> dict[str, torch.Tensor | list[torch.Tensor]]:
        """images [B, N, 3, H, W] normalised; lidar2img [B, N, 4, 4]; view_mask [B, N] bool (True = present).

        ``labels`` [B, X, Y, Z] (training only) feed the FMM prototype update. ``features`` (eval only):
        backbone outputs already computed for these images, per level [B, N, C, h, w], so that several
        view masks of one sample share one backbone pass; missing views' features are zeroed here, so
        they still cannot influence the output.
        ``recipe`` (training only, ``RECIPES``) says which copies of the batch the head decodes:
        "rvm" the masked views only (backbone on present views; MMR targets from a gradient-free pass over
        the masked ones); "split" the full views only, the mask feeding only MMR and its loss (the authors'
        recipe); "both" the full views and the masked copy, sharing one backbone pass over every view (the
        MMR targets are that pass's features, so they cost nothing more). A view's features depend on its
        own pixels only (per-image norms), so the masked copy's present views are exactly what a
        backbone over the present views alone gives: nothing of a masked view leaks into it.
        ``slots`` > 0: the lifting with shapes that do not depend on the data (``decode_graph``; no voxel may be
        seen by more cameras than that, ``m2occ.model.network.lifting.views_per_voxel``), equal up to float rounding;
        what a compiled training step runs (``m2occ.model.training.train``, ``--compile``). 0: rebatching.
        Returns ``logits`` [B, 17, X, Y, Z] (final), ``aux_logits`` (all outputs coarse to fine),
        ``supervised`` (the output lists the occupancy loss is averaged over: one per decoded copy, the
        masked copy first; ``aux_logits`` is the first), ``reconstructed`` [B, N] bool, ``usable`` [B, N] bool (present or
        reconstructed) and ``mmr_loss`` (the batch mean of ``mmr_loss_per_sample`` [B]; 0 without targets).
        """
        cfg = self.cfg
        b, n = view_mask.shape
        assert images.shape == (b, n, 3, *cfg.image_size), (
            f"images must be [B,N,3,{cfg.image_size[0]},{cfg.image_size[1]}], got {tuple(images.shape)}"
        )
        assert lidar2img.shape == (b, n, 4, 4), f"lidar2img must be [B,N,4,4], got {tuple(lidar2img.shape)}"
        assert recipe in RECIPES, f"recipe must be one of {RECIPES}, got {recipe!r}"
        view_mask = view_mask.to(torch.bool)
        with_targets = self.training and self.mmr is not None
        full_pass = self.training and recipe in ("split", "both")
        full_feats = None
        if features is not None:
            assert not self.training, "precomputed features are for evaluation only"
            feats, true_feats = _keep(features, view_mask), None
        elif full_pass:
            full_feats = self._scatter(images.flatten(0, 1), torch.ones(b * n, dtype=torch.bool,
                                                                         device=view_mask.device), b, n)
            feats, true_feats = _keep(full_feats, view_mask), (full_feats if with_targets else None)
        else:
            feats, true_feats = self._features(images, view_mask, with_targets)

        reconstructed = torch.zeros_like(view_mask)
        loss_mmr = images.new_zeros(b)
        if self.mmr is not None and not bool(view_mask.all()):
            tables = [neighbour_table(lidar2img[i], cfg.image_size, cfg.fpn_strides[-1]) for i in range(b)]
            feats, reconstructed, flat, recons = self.mmr(feats, view_mask, tables)
            if true_feats is not None:
                loss_mmr = mmr_loss(recons, true_feats, flat, b)
        usable = view_mask | reconstructed
        supervised: list[list[torch.Tensor]]
        if full_feats is not None and recipe == "both":
            supervised = self._decode_copies(feats, full_feats, lidar2img, usable, labels, slots)
        elif full_feats is not None:  # split: the full views alone
            supervised = [self._decode(full_feats, lidar2img, torch.ones_like(view_mask), labels, slots)]
        else:
            supervised = [self._decode(feats, lidar2img, usable, labels, slots)]
        outs = supervised[0]
        return {
            "logits": outs[-1],
            "aux_logits": outs,
            "supervised": supervised,
            "reconstructed": reconstructed,
            "usable": usable,
            "mmr_loss": loss_mmr.mean(),
            "mmr_loss_per_sample": loss_mmr,
        }

    def forward_graph(
        self, images: torch.Tensor, lidar2img: torch.Tensor, view_mask: torch.Tensor, table: torch.Tensor, slots: int
    ) -> torch.Tensor:
        """Inference with shapes that do not depend on the data: what ``m2occ.model.inference.export`` turns into a graph.

        images [B, N, 3, H, W] normalised; lidar2img [B, N, 4, 4]; view_mask [B, N] bool; table [N, 4] int64
        (``NeighbourTable.tensor()`` of the calibration, shared by the batch); ``slots``: the most cameras that
        see one voxel (``m2occ.model.network.lifting.views_per_voxel`` of the calibration must not exceed it) -> final logits
        [B, 17, X, Y, Z].
        Equal to ``forward``'s ``logits`` up to float rounding, at a cost: the backbone runs on every view (a
        missing view's features are zeroed afterwards, and depend on its own pixels only, so nothing of it
        leaks), MMR decodes every view and keeps the missing ones (``reconstruct_all``; every missing view is
        reconstructed, as in ``forward``), and the lifting samples a fixed number of camera slots per voxel
        (``DeformableCameraAttention``).
        """
        cfg = self.cfg
        b, n = view_mask.shape
        assert images.shape == (b, n, 3, *cfg.image_size), f"images must be [B,N,3,H,W], got {tuple(images.shape)}"
        view_mask = view_mask.to(torch.bool)
        feats = _keep([f.view(b, n, *f.shape[1:]) for f in self.backbone(images.flatten(0, 1))], view_mask)
        usable = view_mask
        if self.mmr is not None:
            feats = self.mmr.reconstruct_all(feats, view_mask, table)
            usable = torch.ones_like(view_mask)
        return self.decode_graph(feats, lidar2img, usable, slots)

    def decode_graph(
        self, feats: list[torch.Tensor], lidar2img: torch.Tensor, usable: torch.Tensor, slots: int
    ) -> torch.Tensor:
        """Lifting, FMM and the 3D decoder with shapes that do not depend on the data (``slots`` camera slots per
        voxel, as in ``forward_graph``): per level feats [B, N, C, h, w] (zeros where not ``usable``), lidar2img
        [B, N, 4, 4], usable [B, N] bool -> final logits [B, 17, X, Y, Z]. The decoder stage of the staged graphs
        (``m2occ.model.inference.stages.DecoderGraph``)."""
        b, n = usable.shape
        for f, s in zip(feats, self.cfg.fpn_strides, strict=True):
            h, w = self.cfg.image_height // s, self.cfg.image_width // s
            assert f.shape == (b, n, self.cfg.fpn_channels, h, w), f"level of stride {s} must be [B,N,C,{h},{w}], " \
                f"got {tuple(f.shape)}"
        return self._decode(feats, lidar2img, usable.to(torch.bool), None, slots)[-1]

    def _decode_copies(
        self, feats: list[torch.Tensor], full_feats: list[torch.Tensor], lidar2img: torch.Tensor, usable: torch.Tensor,
        labels: torch.Tensor | None, slots: int = 0,
    ) -> list[list[torch.Tensor]]:
        """The "both" recipe's two copies (masked first, full second) through one decoder pass of batch 2B.

        Per level feats / full_feats [B, N, C, h, w]; usable [B, N] (the masked copy's). Nothing in the decoder
        mixes samples (per-sample norms), so this is the two passes of batch B, in one. FMM's prototypes learn
        from the full copy alone: the masked copy's labels are all ignored (255) in the update, and every memory
        updates after its own injection, so neither copy sees an update made in this step, as when the masked
        copy was decoded first. Returns [masked copy outputs, full copy outputs], each coarse to fine [B, ...].
        """
        b = usable.shape[0]
        both = [torch.cat([m, f]) for m, f in zip(feats, full_feats, strict=True)]
        lab = None if labels is None else torch.cat([torch.full_like(labels, IGNORE_LABEL), labels])
        outs = self._decode(both, torch.cat([lidar2img, lidar2img]), torch.cat([usable, torch.ones_like(usable)]), lab,
                            slots)
        return [[o[:b] for o in outs], [o[b:] for o in outs]]

    @torch.no_grad()
    def fmm_class_sums(
        self, images: torch.Tensor, lidar2img: torch.Tensor, labels: torch.Tensor
    ) -> list[tuple[torch.Tensor, torch.Tensor]]:
        """Full-view class feature sums and counts of each encoder memory, for ``FeatureMemory.set_to_means``.

        images [B, N, 3, H, W] normalised; lidar2img [B, N, 4, 4]; labels [B, X, Y, Z] -> per memory of
        ``fmm_volumes`` (fine to coarse) (sums [K*N_p, D], counts [K*N_p]) of the encoder volumes, the
        features each memory refines. Gradient-free; the prototypes are not changed here.
        """
        assert self.fmm_volumes is not None, "class means are for FMM at the encoder volumes"
        b, n = images.shape[:2]
        mask = torch.ones(b, n, dtype=torch.bool, device=images.device)
        feats, _ = self._features(images, mask, with_targets=False)
        out = []
        for enc, fmm, f in zip(self.encoders, self.fmm_volumes, feats, strict=True):
            v = enc(f, lidar2img, mask, self.cfg.image_size, 0)
            flat = v.flatten(2).transpose(1, 2)  # [B, V, D]
            out.append(fmm.class_sums(flat, _labels_at(labels, v.shape[2:]), fmm.weights(flat)))
        return out

    def _decode(
        self, feats: list[torch.Tensor], lidar2img: torch.Tensor, usable: torch.Tensor, labels: torch.Tensor | None,
        slots: int = 0,
    ) -> list[torch.Tensor]:
        """Lifting, FMM and the 3D decoder: per level feats [B, N, C, h, w] -> logits coarse to fine.

        With ``fmm_at="encoder"`` each volume is refined by its memory before the decoder, gated by a first,
        gradient-free decoder pass that stops at the volumes' own grids (the authors run the whole decoder
        twice; its last stage, at 8x the finest volume's voxels, is not needed for a gate: docs/fidelity.md).
        ``labels`` [B, X, Y, Z] (training) update the prototypes, downsampled to each memory's grid. ``slots``:
        the lifting without data-dependent shapes (``forward_graph``).
        """
        cfg = self.cfg
        volumes = [enc(f, lidar2img, usable, cfg.image_size, slots)
                   for enc, f in zip(self.encoders, feats, strict=True)]
        update = labels is not None and self.training
        if self.fmm_volumes is not None:
            with torch.no_grad():
                gates = self.head(volumes, volume_levels_only=True)[::-1]  # fine to coarse, like the volumes
            refined = []
            for fmm, v, gate in zip(self.fmm_volumes, volumes, gates, strict=True):
                lab = _labels_at(labels, v.shape[2:]) if update else None
                refined.append(fmm(v, gate, lab))
            return self.head(refined)
        refine = None
        if self.fmm is not None:
            fmm_labels = _labels_at(labels, volumes[0].shape[2:]) if update else None

            def refine(x: torch.Tensor, coarse: torch.Tensor) -> torch.Tensor:
                return self.fmm(x, coarse, fmm_labels)

        return self.head(volumes, refine)


def _keep(features: list[torch.Tensor], view_mask: torch.Tensor) -> list[torch.Tensor]:
    """Per level [B, N, C, h, w] with the views where ``view_mask`` [B, N] is False set to zero."""
    b, n = view_mask.shape
    keep = view_mask.view(b, n, 1, 1, 1)
    return [torch.where(keep, f, torch.zeros_like(f)) for f in features]


def _labels_at(labels: torch.Tensor, grid: torch.Size) -> torch.Tensor:
    """labels [B, X, Y, Z] at the output grid -> [B, *grid] (SurroundOcc's downsampling)."""
    factor = tuple(int(a // g) for a, g in zip(labels.shape[1:], grid, strict=True))
    return downsample_labels(labels, factor)
