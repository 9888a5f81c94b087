"""3D decoder with multi-scale outputs, laid out as SurroundOcc's ``OccHead`` deblocks, with the FMM hook.

Volumes arrive fine to coarse (``[B, d_i, X_i, Y_i, Z_i]``, d = ``volume_dims``). SurroundOcc's
decoder alternates a 3x3x3 conv block and a x2 transposed-conv block (each conv -> GroupNorm(16) ->
ReLU, no bias), emitting class logits after every conv block and adding the next finer volume after
each upsampling but the last:

    coarsest: conv(d_L -> d_{L-1}) -> out;  up -> + v_{L-1};  conv(d_{L-1} -> d_{L-2}) -> out;  ...
    finest:   conv(d_0 -> 2*out_dim) -> out;  up;  conv(2*out_dim -> out_dim) -> out (the output grid)

For ``paper`` these are exactly SurroundOcc's conv_input/conv_output lists ([512, 256, 256, 128, 128,
64, 64] -> [256, 256, 128, 128, 64, 64, 32]) and its 4 outputs 25 -> 50 -> 100 -> 200. The finest-volume
output is the "coarse classification" that FMM uses; FMM refines that conv block's feature (``fmm_dim``
channels) before the last upsampling stage.
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import nn

from m2occ.model.network.config import NUM_CLASSES
from m2occ.model.network.lifting import conv_block, group_norm


def _up(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.ConvTranspose3d(cin, cout, kernel_size=2, stride=2, bias=False), group_norm(cout),
                         nn.ReLU(True))


class OccupancyHead(nn.Module):
    def __init__(self, volume_dims: tuple[int, ...], out_dim: int) -> None:
        super().__init__()
        dims = list(volume_dims)
        levels = len(dims)
        # convs[i] runs at volume level i (i = levels-1 is the coarsest); its output width is the next finer
        # level's dim, or 2*out_dim at the finest level.
        widths = [2 * out_dim] + dims[:-1]
        self.convs = nn.ModuleList(conv_block(dims[i], widths[i]) for i in range(levels))
        self.ups = nn.ModuleList(_up(widths[i], widths[i]) for i in range(1, levels))  # level i -> i-1
        self.classifiers = nn.ModuleList(nn.Conv3d(widths[i], NUM_CLASSES, 1, bias=False) for i in range(levels))
        self.final_up = _up(2 * out_dim, 2 * out_dim)
        self.final_conv = conv_block(2 * out_dim, out_dim)
        self.final_classifier = nn.Conv3d(out_dim, NUM_CLASSES, 1, bias=False)
        self.fmm_dim = 2 * out_dim

    def forward(
        self,
        volumes: list[torch.Tensor],
        refine: Callable[[torch.Tensor, torch.Tensor], torch.Tensor] | None = None,
        volume_levels_only: bool = False,
    ) -> list[torch.Tensor]:
        """volumes fine->coarse -> logits list coarse->fine, each [B, 17, X_s, Y_s, Z_s].

        ``refine(feature [B, fmm_dim, X0, Y0, Z0], coarse_logits [B, 17, X0, Y0, Z0])`` (FMM) transforms the
        finest-volume feature before the last upsampling stage. ``volume_levels_only`` stops before that
        stage: the outputs at the volumes' own grids only (coarse to fine), which is all FMM's gate needs
        and skips the most expensive conv block (the output grid has 8x the finest volume's voxels).
        """
        levels = len(volumes)
        assert levels == len(self.convs), f"expected {len(self.convs)} volumes, got {levels}"
        x = volumes[-1]
        outs = []
        for i in range(levels - 1, -1, -1):
            x = self.convs[i](x)
            outs.append(self.classifiers[i](x))
            if i > 0:
                x = self.ups[i - 1](x) + volumes[i - 1]
        if volume_levels_only:
            return outs
        if refine is not None:
            x = refine(x, outs[-1])
        x = self.final_conv(self.final_up(x))
        outs.append(self.final_classifier(x))
        return outs
