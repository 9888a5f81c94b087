"""2D -> 3D lifting: SurroundOcc's spatial cross-attention with deformable sampling in pure torch.

Each voxel query of a volume is projected into every camera by lidar2img. A camera "sees" a query
when the point is in front of it and lands inside its image; the query then runs multi-head
deformable attention (learned offsets around the projected point, ``grid_sample`` bilinear
sampling, softmax weights over the points) on that camera's feature map, and the per-camera
results are averaged over the number of cameras that see it. Masks are per sample (SurroundOcc
uses the first batch element's mask for the whole batch; we do not). Cameras flagged unusable
(missing and not reconstructed) see nothing.

To avoid attending with every query in every camera, the queries that hit a camera are gathered
per (sample, camera) and padded to the longest list ("rebatching"), as BEVFormer does.

Two styles (``ModelConfig.lifting_style``). "m2occ" (small, tiny): the queries are learned voxel embeddings plus a
position MLP of the voxel centre, the attention projects the FPN features itself, and each camera's result is
projected before the camera mean, so a voxel no camera sees gets no update. "surroundocc" (paper): SurroundOcc's
lifting, the one its weights compute: the queries are the volume embeddings alone; each level's features pass a
1x1 conv + ReLU (its ``transfer_conv``) and get a per-camera and a per-level embedding added before the attention's
value projection; the output projection follows the camera mean, so a voxel no camera sees gets its bias, as
SurroundOcc's does.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


def voxel_centers(pc_range: tuple[float, ...], size: tuple[int, int, int]) -> torch.Tensor:
    """[X*Y*Z, 3] voxel centres in the LiDAR frame, x-major (C order over x, y, z)."""
    axes = [
        pc_range[i] + (torch.arange(size[i], dtype=torch.float32) + 0.5) * (pc_range[i + 3] - pc_range[i]) / size[i]
        for i in range(3)
    ]
    grid = torch.stack(torch.meshgrid(*axes, indexing="ij"), dim=-1)
    return grid.reshape(-1, 3)


def project_points(
    points: torch.Tensor, lidar2img: torch.Tensor, image_size: tuple[int, int], eps: float = 1e-5
) -> tuple[torch.Tensor, torch.Tensor]:
    """Project LiDAR points into cameras.

    points [Q, 3]; lidar2img [B, N, 4, 4]; image_size (H, W) of the network input.
    Returns normalised pixel coordinates ``uv`` [B, N, Q, 2] in [0, 1] (x then y) and ``hit``
    [B, N, Q] bool (in front of the camera and strictly inside the image, SurroundOcc's test).
    """
    assert points.dim() == 2 and points.shape[1] == 3, f"points must be [Q,3], got {tuple(points.shape)}"
    assert lidar2img.dim() == 4 and lidar2img.shape[-2:] == (4, 4), "lidar2img must be [B,N,4,4]"
    h, w = image_size
    homo = torch.cat([points, torch.ones_like(points[:, :1])], dim=1)  # [Q, 4]
    cam = torch.einsum("bnij,qj->bnqi", lidar2img, homo)  # [B, N, Q, 4]
    depth = cam[..., 2]
    front = depth > eps
    uv = cam[..., :2] / depth.clamp(min=eps).unsqueeze(-1)
    uv = uv / torch.tensor([w, h], dtype=uv.dtype, device=uv.device)
    inside = (uv[..., 0] > 0) & (uv[..., 0] < 1) & (uv[..., 1] > 0) & (uv[..., 1] < 1)
    return uv, front & inside


class DeformableCameraAttention(nn.Module):
    """Multi-head deformable attention of voxel queries on one FPN level of every camera."""

    def __init__(self, dim: int, value_dim: int, heads: int, points: int, proj_after_mean: bool = False) -> None:
        super().__init__()
        assert dim % heads == 0, "dim must be divisible by heads"
        self.dim, self.heads, self.points = dim, heads, points
        # SurroundOcc projects the camera mean (a voxel no camera sees gets the bias); we project each camera's
        # result (such a voxel gets nothing). Equal wherever a camera sees the voxel.
        self.proj_after_mean = proj_after_mean
        self.value_proj = nn.Conv2d(value_dim, dim, 1)
        self.offsets = nn.Linear(dim, heads * points * 2)
        self.weights = nn.Linear(dim, heads * points)
        self.out_proj = nn.Linear(dim, dim)
        self._init()

    def _init(self) -> None:
        # Deformable-DETR initialisation: each head starts looking in its own direction, at growing radii.
        nn.init.zeros_(self.offsets.weight)
        angles = torch.arange(self.heads, dtype=torch.float32) * (2 * math.pi / self.heads)
        grid = torch.stack([angles.cos(), angles.sin()], -1)
        grid = grid / grid.abs().max(-1, keepdim=True).values
        grid = grid.view(self.heads, 1, 2).repeat(1, self.points, 1)
        grid = grid * torch.arange(1, self.points + 1, dtype=torch.float32).view(1, -1, 1)
        with torch.no_grad():
            self.offsets.bias.copy_(grid.flatten())
        nn.init.zeros_(self.weights.weight)
        nn.init.zeros_(self.weights.bias)
        nn.init.xavier_uniform_(self.out_proj.weight)
        nn.init.zeros_(self.out_proj.bias)

    def forward(
        self, query: torch.Tensor, feats: torch.Tensor, uv: torch.Tensor, hit: torch.Tensor, slots: int = 0
    ) -> torch.Tensor:
        """query [B, Q, D]; feats [B, N, C, h, w]; uv [B, N, Q, 2]; hit [B, N, Q] -> [B, Q, D].

        Queries seen by no camera get a zero update (the residual keeps their prior). ``slots`` > 0: shapes
        that do not depend on the data, for exported graphs (``_by_slot``); the caller guarantees that no
        query is seen by more than ``slots`` cameras (``views_per_voxel``). 0: rebatching (eager inference).
        """
        b, n, c, fh, fw = feats.shape
        q_len, d = query.shape[1], self.dim
        assert uv.shape == (b, n, q_len, 2) and hit.shape == (b, n, q_len), "uv/hit shape mismatch"
        if slots:
            return self._by_slot(query, feats, uv, hit, slots)
        out = query.new_zeros(b * q_len, d)
        counts = hit.sum(1).to(query.dtype)  # [B, Q]
        per_cam = hit.sum(-1)  # [B, N]
        max_len = int(per_cam.max()) if per_cam.numel() else 0
        if max_len == 0:
            out = out.view(b, q_len, d)
            return self.out_proj(out) if self.proj_after_mean else out
        # Rebatch: indices of the hit queries per (b, n), padded with 0 and masked.
        order = torch.argsort((~hit).to(torch.int8), dim=-1, stable=True)[..., :max_len]  # [B, N, L]
        valid = torch.arange(max_len, device=hit.device).view(1, 1, -1) < per_cam.unsqueeze(-1)
        q_sel = torch.gather(
            query.unsqueeze(1).expand(b, n, q_len, d), 2, order.unsqueeze(-1).expand(b, n, max_len, d)
        )  # [B, N, L, D]
        ref = torch.gather(uv, 2, order.unsqueeze(-1).expand(b, n, max_len, 2))  # [B, N, L, 2]

        value = self.value_proj(feats.flatten(0, 1))  # [B*N, D, h, w]
        value = value.view(b * n * self.heads, d // self.heads, fh, fw)
        offs = self.offsets(q_sel).view(b, n, max_len, self.heads, self.points, 2)
        scale = torch.tensor([fw, fh], dtype=offs.dtype, device=offs.device)
        loc = ref.unsqueeze(3).unsqueeze(3) + offs / scale  # [B, N, L, H, P, 2]
        attn = self.weights(q_sel).view(b, n, max_len, self.heads, self.points).softmax(-1)
        grid = (2 * loc - 1).permute(0, 1, 3, 2, 4, 5).reshape(b * n * self.heads, max_len, self.points, 2)
        sampled = F.grid_sample(value, grid, mode="bilinear", padding_mode="zeros", align_corners=False)
        # sampled [B*N*H, D/H, L, P]
        attn = attn.permute(0, 1, 3, 2, 4).reshape(b * n * self.heads, 1, max_len, self.points)
        agg = (sampled * attn).sum(-1)  # [B*N*H, D/H, L]
        agg = agg.view(b, n, self.heads, d // self.heads, max_len).permute(0, 1, 4, 2, 3).reshape(b, n, max_len, d)
        agg = (agg if self.proj_after_mean else self.out_proj(agg)) * valid.unsqueeze(-1)
        slots_flat = (order + torch.arange(b, device=order.device).view(b, 1, 1) * q_len).reshape(-1)
        out.index_add_(0, slots_flat, agg.reshape(-1, d).to(out.dtype))  # autocast may give a lower precision
        out = out.view(b, q_len, d) / counts.clamp(min=1).unsqueeze(-1)
        return self.out_proj(out) if self.proj_after_mean else out

    def _by_slot(
        self, query: torch.Tensor, feats: torch.Tensor, uv: torch.Tensor, hit: torch.Tensor, slots: int
    ) -> torch.Tensor:
        """``forward`` with static shapes: each query samples ``slots`` camera slots (the cameras that see it,
        lowest index first; an unused slot weighs 0), all in one ``grid_sample`` over one wide map, the cameras'
        value maps side by side, each followed by a zero column. Equal to the rebatched result up to float
        rounding: a tap's bilinear corners outside its camera read zeros there too (the zero column, or the
        map's own padding above, below and left), and a tap with no corner in its camera (which would read the
        next camera's pixels) is masked. Offsets and weights depend on the query alone, so they are computed once;
        the camera mean is folded into the weights, and ``out_proj`` (linear) applied to the mean, its bias
        counting once as in the rebatched sum divided by the number of cameras.
        """
        b, n, _, fh, fw = feats.shape
        q_len, d, heads, points = query.shape[1], self.dim, self.heads, self.points
        k = min(slots, n)
        rank = hit.to(torch.int64) * (2 * n) - torch.arange(n, device=hit.device).view(1, n, 1)
        cam = rank.topk(k, dim=1).indices  # [B, K, Q]: hit cameras first, lowest index first
        slot_hit = hit.gather(1, cam).to(query.dtype)  # [B, K, Q]
        slot_uv = uv.gather(1, cam.unsqueeze(-1).expand(-1, -1, -1, 2))  # [B, K, Q, 2]
        counts = slot_hit.sum(1, keepdim=True)  # [B, 1, Q]
        share = slot_hit / counts.clamp(min=1)
        offs = self.offsets(query).view(b, 1, q_len, heads, points, 2)
        attn = self.weights(query).view(b, 1, q_len, heads, points).softmax(-1)
        scale = torch.tensor([fw, fh], dtype=offs.dtype, device=offs.device)
        loc = slot_uv.view(b, k, q_len, 1, 1, 2) + offs / scale  # [B, K, Q, H, P, 2] in [0, 1] of a camera
        px = loc[..., 0] * fw - 0.5  # pixel x (align_corners=False)
        inside = ((px > -1) & (px < fw)).to(attn.dtype)
        wide_w = n * (fw + 1)
        x = ((cam.view(b, k, q_len, 1, 1) * (fw + 1)).to(px.dtype) + px + 0.5) * (2.0 / wide_w) - 1
        grid = torch.stack([x, 2 * loc[..., 1] - 1], -1)  # [B, K, Q, H, P, 2]
        grid = grid.permute(0, 3, 2, 1, 4, 5).reshape(b * heads, q_len, k * points, 2)
        weight = (attn * share.view(b, k, q_len, 1, 1) * inside).permute(0, 3, 2, 1, 4)  # [B, H, Q, K, P]
        value = self.value_proj(feats.flatten(0, 1)).view(b, n, heads, d // heads, fh, fw)
        wide = F.pad(value, (0, 1)).permute(0, 2, 3, 4, 1, 5).reshape(b * heads, d // heads, fh, wide_w)
        sampled = F.grid_sample(wide, grid, mode="bilinear", padding_mode="zeros", align_corners=False)
        # sampled [B*H, D/H, Q, K*P]
        agg = (sampled * weight.reshape(b * heads, 1, q_len, k * points)).sum(-1)  # [B*H, D/H, Q]
        agg = agg.view(b, heads, d // heads, q_len).permute(0, 3, 1, 2).reshape(b, q_len, d)
        if self.proj_after_mean:
            return self.out_proj(agg)
        return self.out_proj(agg) * (counts.view(b, q_len, 1) > 0).to(agg.dtype)


def views_per_voxel(pc_range: tuple[float, ...], sizes: tuple[tuple[int, int, int], ...], lidar2img: torch.Tensor,
                    image_size: tuple[int, int]) -> int:
    """The most cameras that see one voxel centre of any of the volumes ``sizes``; lidar2img [B, N, 4, 4]."""
    most = 0
    for size in sizes:
        _, hit = project_points(voxel_centers(pc_range, size), lidar2img, image_size)
        most = max(most, int(hit.sum(1).max()))
    return most


def group_norm(channels: int, max_groups: int = 16) -> nn.GroupNorm:
    """SurroundOcc's GN(16), with fewer groups where ``channels`` is not a multiple of 16 (small configs)."""
    groups = max(g for g in range(1, max_groups + 1) if channels % g == 0)
    return nn.GroupNorm(groups, channels)


def conv_block(cin: int, cout: int) -> nn.Sequential:
    """3x3x3 conv (no bias) -> GroupNorm -> ReLU, SurroundOcc's 3D conv block."""
    return nn.Sequential(nn.Conv3d(cin, cout, 3, padding=1, bias=False), group_norm(cout), nn.ReLU(True))


class EncoderLayer(nn.Module):
    """Spatial cross-attention -> norm -> FFN -> norm -> 2 x 3D conv block, residual (SurroundOcc's OccLayer,
    which replaces BEVFormer's temporal self-attention by 3D convolutions)."""

    def __init__(self, dim: int, value_dim: int, heads: int, points: int, size: tuple[int, int, int],
                 proj_after_mean: bool = False) -> None:
        super().__init__()
        self.size = size
        self.attn = DeformableCameraAttention(dim, value_dim, heads, points, proj_after_mean)
        self.norm1 = nn.LayerNorm(dim)
        self.ffn = nn.Sequential(nn.Linear(dim, 2 * dim), nn.ReLU(inplace=True), nn.Linear(2 * dim, dim))
        self.norm2 = nn.LayerNorm(dim)
        self.conv = nn.Sequential(conv_block(dim, dim), conv_block(dim, dim))

    def forward(
        self, query: torch.Tensor, feats: torch.Tensor, uv: torch.Tensor, hit: torch.Tensor, slots: int = 0
    ) -> torch.Tensor:
        """query [B, Q, D] -> [B, Q, D]; ``slots`` as in ``DeformableCameraAttention.forward``."""
        x = self.norm1(query + self.attn(query, feats, uv, hit, slots))
        x = self.norm2(x + self.ffn(x))
        b, q_len, d = x.shape
        vol = x.transpose(1, 2).reshape(b, d, *self.size)
        vol = vol + self.conv(vol)
        return vol.flatten(2).transpose(1, 2)


class VolumeEncoder(nn.Module):
    """One volume level: learned voxel queries lifted from one FPN level of all usable cameras.

    ``style`` "m2occ" or "surroundocc" (the module docstring); "surroundocc" needs ``num_cams`` for its camera
    embeddings. The voxel order is ours in both (x-major, ``voxel_centers``): SurroundOcc's volume embeddings are
    z-major, and ``m2occ.model.inference.convert`` reorders them."""

    def __init__(
        self,
        pc_range: tuple[float, ...],
        size: tuple[int, int, int],
        dim: int,
        value_dim: int,
        layers: int,
        heads: int,
        points: int,
        style: str = "m2occ",
        num_cams: int = 0,
    ) -> None:
        super().__init__()
        self.size = size
        self.style = style
        q_len = size[0] * size[1] * size[2]
        self.register_buffer("centers", voxel_centers(pc_range, size), persistent=False)
        lo = torch.tensor(pc_range[:3], dtype=torch.float32)
        hi = torch.tensor(pc_range[3:], dtype=torch.float32)
        self.register_buffer("unit_centers", (self.centers - lo) / (hi - lo), persistent=False)
        surroundocc = style == "surroundocc"
        if surroundocc:
            assert num_cams > 0, "the surroundocc lifting needs the number of cameras"
            self.query = nn.Parameter(torch.randn(q_len, dim))  # nn.Embedding's initialisation, as SurroundOcc's
            self.transfer = nn.Conv2d(value_dim, dim, 1)
            self.cams_embeds = nn.Parameter(torch.randn(num_cams, dim))
            self.level_embed = nn.Parameter(torch.randn(dim))
            value_dim = dim
        else:
            self.query = nn.Parameter(torch.randn(q_len, dim) * 0.02)
            self.pos = nn.Sequential(nn.Linear(3, dim), nn.ReLU(inplace=True), nn.Linear(dim, dim))
        self.layers = nn.ModuleList(EncoderLayer(dim, value_dim, heads, points, size, surroundocc)
                                    for _ in range(layers))

    def queries(self) -> torch.Tensor:
        """[Q, D] the voxel queries before the first layer."""
        if self.style == "surroundocc":
            return self.query
        return self.query + self.pos(self.unit_centers)

    def values(self, feats: torch.Tensor) -> torch.Tensor:
        """feats [B, N, C, h, w] -> what the attention samples, [B, N, C', h, w] (C' = D with "surroundocc")."""
        if self.style != "surroundocc":
            return feats
        b, n, c, h, w = feats.shape
        assert n == self.cams_embeds.shape[0], f"{n} cameras, the camera embeddings have {self.cams_embeds.shape[0]}"
        x = torch.relu(self.transfer(feats.flatten(0, 1))).view(b, n, -1, h, w)
        return x + (self.cams_embeds.view(1, n, -1, 1, 1) + self.level_embed.view(1, 1, -1, 1, 1)).to(x.dtype)

    def forward(
        self,
        feats: torch.Tensor,
        lidar2img: torch.Tensor,
        usable: torch.Tensor,
        image_size: tuple[int, int],
        slots: int = 0,
    ) -> torch.Tensor:
        """feats [B, N, C, h, w]; lidar2img [B, N, 4, 4]; usable [B, N] bool -> volume [B, D, X, Y, Z].

        ``slots`` > 0: data-independent shapes for exported graphs (``DeformableCameraAttention.forward``)."""
        b = feats.shape[0]
        uv, hit = project_points(self.centers, lidar2img, image_size)
        hit = hit & usable.unsqueeze(-1)
        x = self.queries().unsqueeze(0).expand(b, -1, -1)
        values = self.values(feats)
        for layer in self.layers:
            x = layer(x, values, uv, hit, slots)
        return x.transpose(1, 2).reshape(b, -1, *self.size)
