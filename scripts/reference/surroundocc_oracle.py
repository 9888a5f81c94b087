"""SurroundOcc's own network, run as an oracle: build its config with random weights, save them, run them.

Runs in the reference environment (``scripts/reference/surroundocc_env.sh``: torch 2.1 + mmcv-full 1.7 + mmdet 2.28),
never in the project's: ``scripts/reference/compare_surroundocc.py`` (project venv) calls it as a subprocess, then
runs our network on what it wrote. Nothing here imports the project.

It imports SurroundOcc's network code from ``../shared/reference/surroundocc`` unchanged: the plugin's package
``__init__`` files (which import its datasets and its detector, and through them mmdet3d) are skipped by giving
those packages their folders as ``__path__`` without running them; the modules themselves (``surroundocc/modules``,
``surroundocc/dense_heads``, ``models/utils``) are imported and registered as usual. The network is built with
mmdet's builders from the config file itself (``projects/configs/surroundocc/surroundocc.py``, or that config at a
reduced size for the CI fixture), as SurroundOcc's detector builds it: ``img_backbone``, ``img_neck``,
``pts_bbox_head``.

Weights: mmcv's / SurroundOcc's own initialisation (``init_weights``), seeded, then the tensors that initialisation
sets to constants drawn at random from the same seed (BN weights, biases and statistics; the DCN offset convs; the
deformable attention's offsets and weights), so that the comparison exercises every tensor's mapping rather than an
identity. Saved in its checkpoint format (``{"meta": ..., "state_dict": ...}``, as ``mmcv.runner.save_checkpoint``).

Inputs, as its test pipeline makes them: the six JPEGs read by ``mmcv.imread`` (BGR), caffe mean subtracted, std 1,
padded at the bottom/right to a multiple of 32 with 0 (``--scale`` < 1 first resizes them with ``mmcv.imresize``, the
calibration scaled to match: the fixture); ``lidar2img`` from the sample's ``calibration.json``; ``img_shape`` the
padded shape (``PadMultiViewImage`` sets it so). The decoded uint8 images are written too, so our side reads the
same pixels. DCNv2 is mmcv-full's compiled op; only ``--dcn torchvision`` replaces that one op by
``torchvision.ops.deform_conv2d`` (a shim: the DCN is then ours on both sides by construction), and where mmcv's op
does not import without it the oracle refuses (exit 2). ``oracle.json`` says which DCN ran, for the comparison to
read.

The noise floor: each sample is run a second time with ``--noise`` (default 1e-5, in the normalised input's units)
of Gaussian noise added to its input (``outputs_noisy_*.npz``): SurroundOcc's code against itself on the same
weights, what no comparison with it can beat.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import types
from pathlib import Path

import numpy as np
import torch

CAMERAS = ("CAM_FRONT", "CAM_FRONT_RIGHT", "CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_LEFT", "CAM_BACK_RIGHT")


def import_surroundocc(root: Path) -> None:
    """Register SurroundOcc's network modules with mmcv / mmdet without running the plugin's package inits."""
    sys.path.insert(0, str(root))
    for name in ("projects", "projects.mmdet3d_plugin", "projects.mmdet3d_plugin.surroundocc",
                 "projects.mmdet3d_plugin.models"):
        pkg = types.ModuleType(name)
        pkg.__path__ = [str(root / name.replace(".", "/"))]
        sys.modules[name] = pkg
    import projects.mmdet3d_plugin.surroundocc.dense_heads  # noqa: F401  OccHead
    import projects.mmdet3d_plugin.surroundocc.modules  # noqa: F401  transformer, encoder, attention


def dcn_shim() -> str:
    """Replace mmcv's ModulatedDeformConv2dPack.forward by torchvision's deform_conv2d (same offset layout)."""
    import mmcv.ops.modulated_deform_conv as mdc
    from torchvision.ops import deform_conv2d

    def forward(self: torch.nn.Module, x: torch.Tensor) -> torch.Tensor:
        out = self.conv_offset(x)
        o1, o2, mask = torch.chunk(out, 3, dim=1)
        offset = torch.cat((o1, o2), dim=1)
        return deform_conv2d(x, offset, self.weight, self.bias, stride=self.stride, padding=self.padding,
                             dilation=self.dilation, mask=torch.sigmoid(mask))

    mdc.ModulatedDeformConv2dPack.forward = forward
    return "shim: torchvision.ops.deform_conv2d in place of mmcv's ModulatedDeformConv2dPack op"


def model_config(root: Path, reduced: bool):
    """The published config's ``m2occ.model`` dict, or the CI fixture's reduced version of it."""
    from mmcv import Config

    cfg = Config.fromfile(str(root / "projects/configs/surroundocc/surroundocc.py"))
    m = cfg.model
    if reduced:
        # the published config chains encoder layers and samples 8 points at a level (1/3/6 layers, 2/4/8 points):
        # the fixture does both at its finest level (2 layers, 8 points), where a layer is 1/16 the size of one at
        # the coarsest (the fixture stays under 20 MB)
        dims, ffn, points, layers = [32, 64, 128], [64, 128, 256], [8, 2, 4], [2, 1, 1]
        sizes = [(20, 20, 4), (10, 10, 2), (5, 5, 1)]
        m.img_backbone.depth = 50
        m.img_backbone.base_channels = 16
        m.img_neck.in_channels = [128, 256, 512]
        m.img_neck.out_channels = 64
        h = m.pts_bbox_head
        h.volume_w, h.volume_h, h.volume_z = [s[0] for s in sizes], [s[1] for s in sizes], [s[2] for s in sizes]
        h.conv_input = [dims[2], dims[1], dims[1], dims[0], dims[0], 32, 32]
        h.conv_output = [dims[1], dims[1], dims[0], dims[0], 32, 32, 16]
        h.embed_dims = dims
        h.img_channels = [64, 64, 64]
        t = h.transformer_template
        t.embed_dims = dims
        t.encoder.num_layers = layers
        layer = t.encoder.transformerlayers
        layer.feedforward_channels = ffn
        layer.embed_dims = dims
        layer.attn_cfgs[0].embed_dims = dims
        layer.attn_cfgs[0].deformable_attention.embed_dims = dims
        layer.attn_cfgs[0].deformable_attention.num_points = points
    return cfg, m


class Network(torch.nn.Module):
    """SurroundOcc's detector minus the detector: its three built parts under the detector's attribute names."""

    def __init__(self, m) -> None:
        super().__init__()
        from mmdet.models import build_backbone, build_head, build_neck

        self.img_backbone = build_backbone(m.img_backbone)
        self.img_neck = build_neck(m.img_neck)
        self.pts_bbox_head = build_head(m.pts_bbox_head)

    def init(self, seed: int) -> None:
        """Its own initialisation, then every tensor that initialisation leaves constant drawn at random."""
        self.img_backbone.init_weights()
        self.img_neck.init_weights()
        self.pts_bbox_head.init_weights()
        g = torch.Generator().manual_seed(seed + 1)
        with torch.no_grad():
            for name, t in self.state_dict().items():
                if "num_batches_tracked" in name or t.numel() < 2 or float(t.float().std()) > 0:
                    continue
                if name.endswith("running_var") or float(t.float().mean()) == 1.0:
                    t.copy_(torch.rand(t.shape, generator=g) * 0.5 + 0.75)  # scales: positive, around 1
                elif "conv_offset" in name:  # offsets of a few pixels, each tap its own and input-driven
                    t.copy_(torch.randn(t.shape, generator=g) * (0.5 if name.endswith("bias") else 0.01))
                else:
                    t.copy_(torch.randn(t.shape, generator=g) * 0.1)

    def forward(self, img: torch.Tensor, img_metas: list[dict]) -> list[torch.Tensor]:
        """img [1, N, 3, H, W] (caffe-normalised, padded) -> the four occupancy logits, coarse to fine."""
        b, n = img.shape[:2]
        feats = self.img_neck(self.img_backbone(img.flatten(0, 1)))
        feats = [f.view(b, n, *f.shape[1:]) for f in feats]
        return self.pts_bbox_head(feats, img_metas)["occ_preds"]


def load_inputs(folder: Path, scale: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(uint8 BGR images [N, H, W, 3] as read (resized when scale < 1), caffe-normalised padded [N, 3, Hp, Wp],
    lidar2img [N, 4, 4] for the images as read)."""
    import mmcv

    cal = json.loads((folder / "calibration.json").read_text())
    raw, norm, l2i = [], [], []
    mean = np.array([103.530, 116.280, 123.675], dtype=np.float32)
    std = np.array([1.0, 1.0, 1.0], dtype=np.float32)
    for cam in CAMERAS:
        c = cal["cameras"][cam]
        img = mmcv.imread(str(folder / c["file"]))
        m = np.array(c["lidar2img_4x4"], dtype=np.float64)
        if scale != 1.0:
            h, w = img.shape[:2]
            size = (round(w * scale), round(h * scale))
            img = mmcv.imresize(img, size, interpolation="bilinear")
            m = np.diag([size[0] / w, size[1] / h, 1.0, 1.0]) @ m
        raw.append(img)
        x = mmcv.imnormalize(img.astype(np.float32), mean, std, to_rgb=False)
        x = mmcv.impad_to_multiple(x, 32, pad_val=0)
        norm.append(x.transpose(2, 0, 1))
        l2i.append(m)
    # C order, as its DefaultFormatBundle3D makes it (np.ascontiguousarray): mmcv's CPU DCNv2 reads its input, offset
    # and mask tensors as NCHW memory whatever their strides, and a strided stack here would run the whole trunk
    # channels-last (torch's convolutions keep an input's memory format), which that op then misreads
    return np.stack(raw), np.ascontiguousarray(np.stack(norm), dtype=np.float32), np.stack(l2i)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reference", required=True, help="SurroundOcc's code (../shared/reference/surroundocc)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reduced", action="store_true", help="the CI fixture's reduced network (see model_config)")
    ap.add_argument("--scale", type=float, default=1.0, help="resize the images by this factor first (fixture)")
    ap.add_argument("--samples", nargs="+", required=True, help="sample folders with calibration.json")
    ap.add_argument("--out", required=True, help="folder for surroundocc.pth, inputs_*.npz, outputs_*.npz")
    ap.add_argument("--dcn", choices=["mmcv", "torchvision"], default="mmcv")
    ap.add_argument("--manifest", default=None, help="also write the published config's key/shape manifest here")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--noise", type=float, default=1e-5, help="input noise of the noise-floor run (0: none)")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    root = Path(args.reference).resolve()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    import_surroundocc(root)
    dcn = "mmcv-full's compiled ModulatedDeformConv2d op"
    if args.dcn == "torchvision":
        dcn = dcn_shim()
    else:
        try:
            from mmcv.ops import modulated_deform_conv2d  # noqa: F401
        except ImportError as exc:
            print(f"oracle: mmcv's compiled DCN op does not import ({exc}); build it (scripts/reference/"
                  "surroundocc_env.sh) or ask for torchvision's shim with --dcn torchvision", file=sys.stderr)
            return 2
    print(f"oracle: DCNv2 = {dcn}", flush=True)
    import mmcv
    import mmdet

    if args.manifest:
        _, full = model_config(root, reduced=False)
        net = Network(full)
        Path(args.manifest).write_text(json.dumps(
            {"source": "SurroundOcc projects/configs/surroundocc/surroundocc.py, built by mmdet's builders",
             "keys": {k: list(v.shape) for k, v in net.state_dict().items()}}, indent=0, sort_keys=True) + "\n")
        print(f"oracle: manifest of {len(net.state_dict())} keys -> {args.manifest}", flush=True)
        del net
    cfg, m = model_config(root, args.reduced)
    torch.manual_seed(args.seed)  # the constructors initialise too (nn.Embedding, nn.Linear)
    net = Network(m)
    net.init(args.seed)
    net.eval()
    meta = {"mmcv_version": mmcv.__version__, "mmdet_version": mmdet.__version__, "seed": args.seed,
            "config": cfg.pretty_text if not args.reduced else "reduced: " + json.dumps(m.to_dict()), "dcn": dcn,
            "CLASSES": ["empty"] + list(cfg.class_names)}
    torch.save({"meta": meta, "state_dict": net.state_dict()}, out / "surroundocc.pth")
    n_params = sum(p.numel() for p in net.parameters())
    print(f"oracle: {len(net.state_dict())} keys, {n_params / 1e6:.1f} M parameters -> {out / 'surroundocc.pth'}",
          flush=True)
    for folder in args.samples:
        folder = Path(folder)
        raw, norm, l2i = load_inputs(folder, args.scale)
        img_metas = [{"lidar2img": list(l2i), "img_shape": [tuple(norm.shape[2:]) + (3,)] * len(CAMERAS)}]
        t0 = time.perf_counter()
        with torch.no_grad():
            preds = net(torch.from_numpy(norm)[None], img_metas)
        dt = time.perf_counter() - t0
        tag = folder.name
        np.savez_compressed(out / f"inputs_{tag}.npz", images_bgr=raw, lidar2img=l2i,
                            padded_shape=np.array(norm.shape[2:]))
        np.savez_compressed(out / f"outputs_{tag}.npz", **{f"level{i}": p[0].numpy() for i, p in enumerate(preds)})
        print(f"oracle: {tag}: forward {dt:.1f} s, outputs {[tuple(p.shape) for p in preds]}", flush=True)
        if args.noise:
            g = torch.Generator().manual_seed(args.seed + 2)
            noisy = torch.from_numpy(norm) + args.noise * torch.randn(norm.shape, generator=g)
            with torch.no_grad():
                preds = net(noisy[None].contiguous(), img_metas)
            np.savez_compressed(out / f"outputs_noisy_{tag}.npz",
                                **{f"level{i}": p[0].numpy() for i, p in enumerate(preds)})
            print(f"oracle: {tag}: the noise-floor run ({args.noise:g} on the input) done", flush=True)
    (out / "oracle.json").write_text(json.dumps({"dcn": dcn, "shim": args.dcn == "torchvision", "seed": args.seed,
                                                 "noise": args.noise, "reduced": args.reduced,
                                                 "mmcv_version": mmcv.__version__,
                                                 "mmdet_version": mmdet.__version__}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
