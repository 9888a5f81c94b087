"""3D deconvolution decoder with multi-scale outputs (SurroundOcc), with the FMM hook before the last stage.

Volumes arrive fine to coarse ([B, d_i, X_i, Y_i, Z_i]). Starting at the coarsest, each stage
upsamples x2 with a transposed 3D convolution and adds the next finer volume; every stage emits
class logits. A last x2 stage produces the output grid. For ``paper`` the outputs are
25 -> 50 -> 100 -> 200 (4 outputs, coarse to fine). The finest volume's logits are the "coarse
classification" that FMM uses; FMM refines that feature before the last upsampling stage.
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import nn

from model.config import NUM_CLASSES


def _up(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(
        nn.ConvTranspose3d(cin, cout, kernel_size=2, stride=2, bias=False), nn.BatchNorm3d(cout), nn.ReLU(True)
    )


class OccupancyHead(nn.Module):
    def __init__(self, volume_dims: tuple[int, ...], out_dim: int) -> None:
        super().__init__()
        dims = list(volume_dims)
        self.ups = nn.ModuleList(_up(dims[i + 1], dims[i]) for i in range(len(dims) - 1))
        self.classifiers = nn.ModuleList(nn.Conv3d(d, NUM_CLASSES, 1) for d in dims)
        self.final_up = _up(dims[0], out_dim)
        self.final_classifier = nn.Conv3d(out_dim, NUM_CLASSES, 1)

    def forward(
        self,
        volumes: list[torch.Tensor],
        refine: Callable[[torch.Tensor, torch.Tensor], torch.Tensor] | None = None,
    ) -> list[torch.Tensor]:
        """volumes fine->coarse -> logits list coarse->fine, each [B, 17, X_s, Y_s, Z_s].

        ``refine(feature [B, d0, X0, Y0, Z0], coarse_logits [B, 17, X0, Y0, Z0])`` (FMM) transforms the
        finest-volume feature before the last upsampling stage.
        """
        levels = len(volumes)
        x = volumes[-1]
        outs = [self.classifiers[-1](x)]
        for i in range(levels - 2, -1, -1):
            x = self.ups[i](x) + volumes[i]
            outs.append(self.classifiers[i](x))
        if refine is not None:
            x = refine(x, outs[-1])
        outs.append(self.final_classifier(self.final_up(x)))
        return outs
