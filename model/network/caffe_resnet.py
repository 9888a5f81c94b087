"""SurroundOcc's image encoder: a caffe-style ResNet with DCNv2 in stages 3-4 and frozen BN, then an FPN.

This is the ``backbone_style = "surroundocc"`` encoder (the ``paper`` config), built so that SurroundOcc's
published weights load into it tensor for tensor (``m2occ.model.inference.convert``):

* **caffe style**: in every bottleneck the stride sits on the first 1x1 convolution, not on the 3x3 (the
  torchvision / "pytorch" style). The stem is a 7x7/2 convolution, a BN, ReLU and a 3x3/2 max-pool.
* **DCNv2** (modulated deformable convolution) replaces the 3x3 convolution of every bottleneck of the
  stages flagged in ``ModelConfig.dcn_stages`` (SurroundOcc: stages 3 and 4). Its offsets and masks come
  from a 3x3 convolution of the input (``conv_offset``, 27 channels: 18 offsets then 9 mask logits, the
  layout mmcv's ``ModulatedDeformConv2dPack`` uses); the sampling is ``torchvision.ops.deform_conv2d``,
  whose offset layout ((dy, dx) per kernel tap, row-major taps) is the one mmcv's kernels read.
* **frozen BN** as a fixed per-channel affine (``FrozenBatchNorm``): the four BN tensors are buffers, never
  trained and never updated, so no batch statistic couples views or samples, in training as in inference.
* the **input**: the network's one input contract is ImageNet-normalised RGB (``m2occ.model.data.nuscenes.
  normalize_images``); SurroundOcc's weights expect caffe's BGR pixels minus its mean, with std 1. The first
  step turns one into the other exactly (an affine map per channel and a channel flip). The two means are the
  same numbers in reverse order, so a padded pixel (0 after normalisation) stays exactly 0 on SurroundOcc's side.
* the **FPN** is torchvision's: lateral 1x1, top-down nearest upsampling to the finer map's size, 3x3 output
  convolution per level, with biases, the same operations in the same order as mmdet's ``FPN`` with
  ``num_outs`` equal to its inputs (SurroundOcc's: no extra levels).

``forward(images [P, 3, H, W]) -> [P, C, H/s, W/s]`` for each configured stride s (fine to coarse); only the
stages that feed the FPN are built.
"""

from __future__ import annotations

from collections import OrderedDict

import torch
from torch import nn
from torchvision.ops import FeaturePyramidNetwork, deform_conv2d

from m2occ.model.errors import ConfigError
from m2occ.model.network.config import ModelConfig

# Bottleneck blocks per stage, as mmdet's ResNet builds them.
STAGE_BLOCKS = {50: (3, 4, 6, 3), 101: (3, 4, 23, 3), 152: (3, 8, 36, 3)}
_STRIDE_TO_STAGE = {8: 1, 16: 2, 32: 3}
# caffe's per-channel pixel mean, BGR; and the ImageNet statistics of the network's input, RGB.
CAFFE_MEAN_BGR = (103.530, 116.280, 123.675)
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
EXPANSION = 4


class FrozenBatchNorm(nn.Module):
    """BatchNorm in eval mode for ever: y = (x - running_mean) / sqrt(running_var + eps) * weight + bias.

    All four tensors are buffers (saved, loaded, never trained): SurroundOcc trains with ``requires_grad=False``
    and ``norm_eval=True``, so its BNs never change either."""

    def __init__(self, channels: int, eps: float = 1e-5) -> None:
        super().__init__()
        self.eps = eps
        self.register_buffer("weight", torch.ones(channels))
        self.register_buffer("bias", torch.zeros(channels))
        self.register_buffer("running_mean", torch.zeros(channels))
        self.register_buffer("running_var", torch.ones(channels))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        scale = self.weight * (self.running_var + self.eps).rsqrt()
        shift = self.bias - self.running_mean * scale
        return x * scale.view(1, -1, 1, 1).to(x.dtype) + shift.view(1, -1, 1, 1).to(x.dtype)


class ModulatedDeformConv(nn.Module):
    """DCNv2, 3x3, stride 1, one deformable group, no bias: ``weight`` [C_out, C_in, 3, 3] and ``conv_offset``."""

    def __init__(self, cin: int, cout: int) -> None:
        super().__init__()
        self.weight = nn.Parameter(torch.empty(cout, cin, 3, 3))
        nn.init.kaiming_uniform_(self.weight, a=1)
        self.conv_offset = nn.Conv2d(cin, 27, 3, padding=1)
        # zero offsets and mask logits: the layer starts as a plain 3x3 convolution with the mask at 0.5
        nn.init.zeros_(self.conv_offset.weight)
        nn.init.zeros_(self.conv_offset.bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x [P, C_in, H, W] -> [P, C_out, H, W]."""
        om = self.conv_offset(x)
        offset, mask = om[:, :18], om[:, 18:].sigmoid()
        return deform_conv2d(x, offset, self.weight, None, stride=1, padding=1, mask=mask)


class Bottleneck(nn.Module):
    """caffe-style bottleneck: 1x1 (stride) -> 3x3 or DCNv2 -> 1x1 (x4), frozen BN after each, residual, ReLU."""

    def __init__(self, cin: int, planes: int, stride: int, dcn: bool) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(cin, planes, 1, stride=stride, bias=False)
        self.bn1 = FrozenBatchNorm(planes)
        self.conv2: nn.Module = ModulatedDeformConv(planes, planes) if dcn else nn.Conv2d(planes, planes, 3, padding=1,
                                                                                          bias=False)
        self.bn2 = FrozenBatchNorm(planes)
        self.conv3 = nn.Conv2d(planes, planes * EXPANSION, 1, bias=False)
        self.bn3 = FrozenBatchNorm(planes * EXPANSION)
        self.relu = nn.ReLU(inplace=True)
        self.downsample = None
        if stride != 1 or cin != planes * EXPANSION:
            self.downsample = nn.Sequential(nn.Conv2d(cin, planes * EXPANSION, 1, stride=stride, bias=False),
                                            FrozenBatchNorm(planes * EXPANSION))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.relu(self.bn2(self.conv2(out)))
        out = self.bn3(self.conv3(out))
        return self.relu(out + identity)


class CaffeResNet(nn.Module):
    """Stem + ``stages`` residual layers (``layer1`` ...), mmdet's names; returns every stage's output."""

    def __init__(self, depth: int, width: int, stages: int, dcn_stages: tuple[bool, ...]) -> None:
        super().__init__()
        if depth not in STAGE_BLOCKS:
            raise ConfigError("backbone_depth", f"the caffe ResNet is built for depth {sorted(STAGE_BLOCKS)}, got {depth}")
        if len(dcn_stages) != 4:
            raise ConfigError("dcn_stages", f"needs one flag per ResNet stage (4), got {len(dcn_stages)}")
        self.conv1 = nn.Conv2d(3, width, 7, stride=2, padding=3, bias=False)
        self.bn1 = FrozenBatchNorm(width)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(3, stride=2, padding=1)
        cin = width
        self.layer_names: list[str] = []
        for i in range(stages):
            planes = width * 2**i
            blocks = [Bottleneck(cin if j == 0 else planes * EXPANSION, planes, 2 if (i > 0 and j == 0) else 1,
                                 dcn_stages[i]) for j in range(STAGE_BLOCKS[depth][i])]
            self.add_module(f"layer{i + 1}", nn.Sequential(*blocks))
            self.layer_names.append(f"layer{i + 1}")
            cin = planes * EXPANSION

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        x = self.maxpool(self.relu(self.bn1(self.conv1(x))))
        outs = []
        for name in self.layer_names:
            x = getattr(self, name)(x)
            outs.append(x)
        return outs


class CaffeBackbone(nn.Module):
    """SurroundOcc's ResNet + FPN. ``forward(images [P, 3, H, W] ImageNet-normalised RGB) -> per stride [P, C, h, w]``."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        for s in cfg.fpn_strides:
            if s not in _STRIDE_TO_STAGE:
                raise ConfigError("fpn_strides", f"stride {s} is not a caffe ResNet stage output (8, 16, 32)")
        self.stage_ids = [_STRIDE_TO_STAGE[s] for s in cfg.fpn_strides]
        self.resnet = CaffeResNet(cfg.backbone_depth, cfg.backbone_width, max(self.stage_ids) + 1, cfg.dcn_stages)
        widths = [cfg.backbone_width * 2**i * EXPANSION for i in self.stage_ids]
        self.fpn = FeaturePyramidNetwork(widths, cfg.fpn_channels)
        self.strides = cfg.fpn_strides
        # (x * std + mean) * 255 - caffe_mean, in BGR: one scale and one shift per output channel
        std = torch.tensor(IMAGENET_STD).flip(0) * 255.0
        shift = torch.tensor(IMAGENET_MEAN).flip(0) * 255.0 - torch.tensor(CAFFE_MEAN_BGR)
        self.register_buffer("to_caffe_scale", std.view(1, 3, 1, 1), persistent=False)
        self.register_buffer("to_caffe_shift", shift.view(1, 3, 1, 1), persistent=False)
        # SurroundOcc's frozen_stages=1: the stem and the first stage are never trained
        for module in (self.resnet.conv1, self.resnet.layer1):
            for p in module.parameters():
                p.requires_grad_(False)

    def forward(self, images: torch.Tensor) -> list[torch.Tensor]:
        assert images.dim() == 4 and images.shape[1] == 3, f"images must be [P,3,H,W], got {tuple(images.shape)}"
        x = images.flip(1) * self.to_caffe_scale.to(images.dtype) + self.to_caffe_shift.to(images.dtype)
        stages = self.resnet(x)
        feats = OrderedDict((str(i), stages[i]) for i in self.stage_ids)
        return list(self.fpn(feats).values())
