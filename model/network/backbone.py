"""Image encoder: a torchvision ResNet (randomly initialised; no weights are downloaded) + FPN.

Only the ResNet stages that feed the configured FPN strides are built (stride 8 = layer2,
16 = layer3, 32 = layer4), so a config that stops at stride 16 pays nothing for layer4.
The caller passes the *present* views only: a missing view never enters the backbone.

Normalisation: GroupNorm (32 groups) instead of batch norm. SurroundOcc's ResNet-101 keeps the batch
norms of its FCOS3D-pretrained weights frozen (``norm_eval``); with no pretrained weights to freeze we
train from scratch, where GroupNorm is the standard choice (Wu & He 2018) and, being per image, it
keeps every view's features a function of that view's pixels alone: no batch statistics couple
views or samples, in training as in inference, and data-parallel training needs no SyncBatchNorm.
"""

from __future__ import annotations

from collections import OrderedDict

import torch
from torch import nn
from torchvision import models
from torchvision.ops import FeaturePyramidNetwork

from m2occ.model.errors import ConfigError
from m2occ.model.network.config import ModelConfig

_RESNETS = {
    18: (models.resnet18, [64, 128, 256, 512]),
    34: (models.resnet34, [64, 128, 256, 512]),
    50: (models.resnet50, [256, 512, 1024, 2048]),
    101: (models.resnet101, [256, 512, 1024, 2048]),
}
_STRIDE_TO_STAGE = {4: 0, 8: 1, 16: 2, 32: 3}


class Backbone(nn.Module):
    """ResNet + FPN. ``forward(images [P, 3, H, W]) -> [P, C, H/s, W/s]`` for each stride s (fine to coarse)."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        if cfg.backbone_depth not in _RESNETS:
            raise ConfigError("backbone_depth", f"must be one of {sorted(_RESNETS)}")
        ctor, widths = _RESNETS[cfg.backbone_depth]
        for s in cfg.fpn_strides:
            if s not in _STRIDE_TO_STAGE:
                raise ConfigError("fpn_strides", f"stride {s} is not a ResNet stage output (4, 8, 16, 32)")
        net = ctor(weights=None, norm_layer=lambda c: nn.GroupNorm(32, c))
        self.stem = nn.Sequential(net.conv1, net.bn1, net.relu, net.maxpool)
        stages = [net.layer1, net.layer2, net.layer3, net.layer4]
        self.stage_ids = [_STRIDE_TO_STAGE[s] for s in cfg.fpn_strides]
        self.stages = nn.ModuleList(stages[: max(self.stage_ids) + 1])
        self.fpn = FeaturePyramidNetwork([widths[i] for i in self.stage_ids], cfg.fpn_channels)
        self.strides = cfg.fpn_strides

    def forward(self, images: torch.Tensor) -> list[torch.Tensor]:
        assert images.dim() == 4 and images.shape[1] == 3, f"images must be [P,3,H,W], got {tuple(images.shape)}"
        x = self.stem(images)
        feats = OrderedDict()
        for i, stage in enumerate(self.stages):
            x = stage(x)
            if i in self.stage_ids:
                feats[str(i)] = x
        return list(self.fpn(feats).values())
