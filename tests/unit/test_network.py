import copy

import pytest
import torch

from m2occ.model.network.config import NUM_CLASSES, VARIANTS, ModelConfig, get_config, variant_config
from m2occ.model.network.fmm import FeatureMemory
from m2occ.model.network.losses import occupancy_loss
from m2occ.model.network.m2occ import M2Occ, neighbour_table
from m2occ.model.network.mmr import mmr_loss
from m2occ.model.network.rig import Rig


def _inputs(cfg, b=1, seed=0):
    g = torch.Generator().manual_seed(seed)
    images = torch.randn(b, len(cfg.camera_names), 3, *cfg.image_size, generator=g)
    l2i = Rig.nuscenes().lidar2img(cfg.image_size).unsqueeze(0).repeat(b, 1, 1, 1)
    return images, l2i


def _mask(b, n, missing):
    m = torch.ones(b, n, dtype=torch.bool)
    for bi, ks in enumerate(missing):
        for k in ks:
            m[bi, k] = False
    return m


@pytest.mark.parametrize("name", ["tiny", "small"])
def test_shapes(name):
    cfg = get_config(name)
    torch.manual_seed(0)
    model = M2Occ(cfg).eval()
    images, l2i = _inputs(cfg, b=2)
    mask = _mask(2, 6, [[3], []])
    with torch.no_grad():
        out = model(images, l2i, mask)
    assert out["logits"].shape == (2, NUM_CLASSES, *cfg.grid_size)
    assert len(out["aux_logits"]) == cfg.num_outputs
    # coarse to fine, each x2
    sizes = [o.shape[2:] for o in out["aux_logits"]]
    for a, b in zip(sizes[:-1], sizes[1:], strict=True):
        assert tuple(2 * x for x in a) == tuple(b)
    assert out["reconstructed"].tolist() == [[False, False, False, True, False, False], [False] * 6]


@pytest.mark.slow
def test_paper_builds_and_runs_on_cpu():
    cfg = get_config("paper")
    model = M2Occ(cfg).eval()
    n_params = sum(p.numel() for p in model.parameters())
    # SurroundOcc's ResNet-101-DCN as mmdet counts it (its frozen BN affine included, here buffers): 44.3 M
    n_backbone = sum(v.numel() for k, v in model.backbone.resnet.state_dict().items()
                     if not k.endswith(("running_mean", "running_var")))
    print(f"paper: {n_params / 1e6:.1f} M parameters, ResNet-101-DCN trunk {n_backbone / 1e6:.1f} M")
    assert 44.2e6 < n_backbone < 44.4e6
    images, l2i = _inputs(cfg)
    # one camera present: the ResNet-101 runs once (~15 s of the ~2 min six views cost on 2 cores), and MMR and
    # the decoder still run at the paper's full size
    mask = _mask(1, 6, [[1, 2, 3, 4, 5]])
    with torch.no_grad():
        out = model(images, l2i, mask)
    assert out["logits"].shape == (1, NUM_CLASSES, 200, 200, 16)
    assert [tuple(o.shape[2:]) for o in out["aux_logits"]] == [(25, 25, 2), (50, 50, 4), (100, 100, 8),
                                                              (200, 200, 16)]


@pytest.mark.parametrize("use_mmr", [True, False])
def test_missing_view_pixels_do_not_influence_any_output(use_mmr):
    cfg = variant_config(get_config("tiny"), "mmr_fmm" if use_mmr else "baseline")
    torch.manual_seed(1)
    model = M2Occ(cfg).eval()
    images, l2i = _inputs(cfg, b=2)
    mask = _mask(2, 6, [[3], [0, 4]])
    other = images.clone()
    other[0, 3] = torch.randn_like(other[0, 3]) * 5
    other[1, 0] = 0.0
    other[1, 4] = torch.rand_like(other[1, 4])
    with torch.no_grad():
        a = model(images, l2i, mask)
        b = model(other, l2i, mask)
    for k in ("logits", "reconstructed", "usable"):
        assert torch.equal(a[k], b[k]), k
    for x, y in zip(a["aux_logits"], b["aux_logits"], strict=True):
        assert torch.equal(x, y)
    # ...while a present view's pixels do matter.
    other[0, 1] += 1.0
    with torch.no_grad():
        c = model(other, l2i, mask)
    assert not torch.equal(a["logits"], c["logits"])


def _training_case(variant: str, seed: int):
    """A tiny model in training mode and a batch of 2 with views 3 / 0 and 4 masked: (cfg, model, images,
    lidar2img, mask, labels)."""
    cfg = variant_config(get_config("tiny"), variant)
    torch.manual_seed(seed)
    model = M2Occ(cfg).train()
    images, l2i = _inputs(cfg, b=2)
    return cfg, model, images, l2i, _mask(2, 6, [[3], [0, 4]]), torch.randint(0, NUM_CLASSES, (2, *cfg.grid_size))


@pytest.mark.parametrize("variant", ["mmr_fmm", "mmr_fmm_multi", "baseline_rvm"])
def test_masked_pixels_change_nothing_in_training_mode(variant):
    """Training too: masked views' pixels (x10 noise) reach no output, only the MMR loss (its targets)."""
    cfg, model, images, l2i, mask, labels = _training_case(variant, 4)
    noisy = images.clone()
    for bi, ni in ((0, 3), (1, 0), (1, 4)):
        noisy[bi, ni] = images[bi, ni] + 10 * torch.randn_like(images[bi, ni])
    # Each pass on its own copy: FMM's EMA update changes buffers in training mode.
    a = copy.deepcopy(model)(images, l2i, mask, labels=labels)
    b = copy.deepcopy(model)(noisy, l2i, mask, labels=labels)
    for x, y in zip(a["aux_logits"], b["aux_logits"], strict=True):
        assert torch.equal(x, y)
    if cfg.use_mmr:
        assert a["mmr_loss"].item() > 0 and a["mmr_loss"].item() != b["mmr_loss"].item()
    # Gradients from the occupancy loss into the backbone are the same too (no statistic saw the noise).
    ma, mb = copy.deepcopy(model), copy.deepcopy(model)
    occupancy_loss(ma(images, l2i, mask, labels=labels)["aux_logits"], labels)[0].backward()
    occupancy_loss(mb(noisy, l2i, mask, labels=labels)["aux_logits"], labels)[0].backward()
    for (name, pa), pb in zip(ma.backbone.named_parameters(), mb.backbone.parameters(), strict=True):
        assert torch.equal(pa.grad, pb.grad), name


def test_one_pass_equals_one_by_one():
    cfg = get_config("tiny")
    torch.manual_seed(2)
    model = M2Occ(cfg).eval()
    b, n = 2, 6
    c = cfg.fpn_channels
    strides = cfg.fpn_strides
    h, w = cfg.image_size
    feats = [torch.randn(b, n, c, h // s, w // s) for s in strides]
    present = _mask(b, n, [[1, 3, 4], [0, 5]])
    for bi in range(b):
        for ni in range(n):
            if not present[bi, ni]:
                for f in feats:
                    f[bi, ni] = 0
    l2i = Rig.nuscenes().lidar2img(cfg.image_size)
    tables = [neighbour_table(l2i, cfg.image_size, strides[-1])] * b
    flat, _, _ = model.mmr.targets(present)
    assert flat.tolist() == [1, 3, 4, 6, 11]
    with torch.no_grad():
        together = model.mmr.decode(feats[-1], present, tables, flat)
        for j, f in enumerate(flat.tolist()):
            alone = model.mmr.decode(feats[-1], present, tables, torch.tensor([f]))
            for lvl in range(len(strides)):
                assert torch.allclose(together[lvl][j], alone[lvl][0], atol=1e-5, rtol=0)


def test_mmr_strips_come_from_the_right_neighbour_columns():
    """CAM_BACK's decoder input: BACK_RIGHT's right edge on the left, BACK_LEFT's left edge on the right."""
    cfg = get_config("tiny")
    model = M2Occ(cfg).eval()
    mmr = model.mmr
    captured = {}

    def hook(_module, args):
        captured["x"] = args[0].detach().clone()

    handle = mmr.blocks[0].register_forward_pre_hook(hook)
    b, n = 1, 6
    h, w = cfg.image_height // cfg.fpn_strides[-1], cfg.image_width // cfg.fpn_strides[-1]
    coarse = torch.randn(b, n, cfg.fpn_channels, h, w)
    present = _mask(1, 6, [[3]])
    coarse[0, 3] = 0
    l2i = Rig.nuscenes().lidar2img(cfg.image_size)
    table = neighbour_table(l2i, cfg.image_size, cfg.fpn_strides[-1])
    with torch.no_grad():
        mmr.decode(coarse, present, [table], torch.tensor([3]))
    handle.remove()
    x = captured["x"].view(1, h, w, -1) - mmr.pos.view(1, h, w, -1)
    wl, wr = table.w_left[3], table.w_right[3]
    assert (table.left[3], table.right[3]) == (5, 4)  # BACK_RIGHT, BACK_LEFT in nuScenes order
    tok = mmr.in_proj(coarse[0].permute(0, 2, 3, 1))  # [N, h, w, D]
    assert torch.allclose(x[0, :, :wl], tok[5, :, w - wl :], atol=1e-5)
    assert torch.allclose(x[0, :, w - wr :], tok[4, :, :wr], atol=1e-5)
    assert torch.allclose(x[0, :, wl : w - wr], mmr.mask_token.expand(h, w - wl - wr, -1), atol=1e-6)


def test_mmr_loss_zero_for_unmasked_and_gradient_reaches_decoder():
    cfg = get_config("tiny")
    torch.manual_seed(3)
    model = M2Occ(cfg).train()
    images, l2i = _inputs(cfg)
    out = model(images, l2i, torch.ones(1, 6, dtype=torch.bool))
    assert float(out["mmr_loss"]) == 0.0
    images.requires_grad_(True)
    out = model(images, l2i, _mask(1, 6, [[2]]))
    assert float(out["mmr_loss"].detach()) > 0
    out["mmr_loss"].backward()
    for name, p in model.mmr.named_parameters():
        assert p.grad is not None and p.grad.abs().sum() > 0, name
    # The neighbours' strips pass gradient to their pixels (CAM_FRONT is CAM_FRONT_LEFT's right neighbour).
    assert images.grad[0, 0].abs().sum() > 0
    # The targets are detached: no gradient flows into the true features.
    recon = torch.randn(1, 4, 2, 2, requires_grad=True)
    true = torch.randn(1, 3, 4, 2, 2, requires_grad=True)
    mmr_loss([recon], [true], torch.tensor([1]), 1).sum().backward()
    assert true.grad is None and recon.grad is not None
    assert float(mmr_loss([torch.ones(1, 2)], [torch.ones(1, 1, 2)], torch.tensor([], dtype=torch.long), 1).sum()) == 0.0
    # Per sample: sample 1's two reconstructed views are averaged, sample 0 (none reconstructed) is 0.
    true = torch.randn(2, 3, 4, 2, 2)
    flat = torch.tensor([3, 5])  # views (1, 0) and (1, 2)
    recon = true.flatten(0, 1)[flat] * 0  # predicting zeros: error = mean square
    per = mmr_loss([recon], [true], flat, 2)
    t = true.flatten(0, 1)[flat].flatten(1)
    expected = (t.pow(2).mean(1) / t.var(1)).mean()
    assert per[0] == 0 and torch.allclose(per[1], expected)


def test_fmm_single_ema_equals_formula():
    fmm = FeatureMemory(dim=2, num_classes=3, mode="single", num_prototypes=1, ema_lambda=0.1, tau=0.1)
    fmm.prototypes[1, 0] = torch.tensor([1.0, 1.0])
    feats = torch.tensor([[[2.0, 0.0], [4.0, 2.0], [9.0, 9.0], [5.0, 5.0]]])  # [B=1, V=4, D=2]
    labels = torch.tensor([[1, 1, 255, 2]]).view(1, 4, 1, 1)
    fmm.ema_update(feats, labels, fmm.weights(feats))
    # class 1: mean([2,0],[4,2]) = [3,1]; 0.9*[1,1] + 0.1*[3,1] = [1.2, 1.0]
    assert torch.allclose(fmm.prototypes[1, 0], torch.tensor([1.2, 1.0]))
    # class 2: from zero: 0.1*[5,5]; class 0 unseen: unchanged; the ignored voxel counts nowhere
    assert torch.allclose(fmm.prototypes[2, 0], torch.tensor([0.5, 0.5]))
    assert torch.equal(fmm.prototypes[0, 0], torch.zeros(2))


def test_fmm_injection_formula_and_multi_weights():
    torch.manual_seed(4)
    fmm = FeatureMemory(dim=4, num_classes=3, mode="multi", num_prototypes=2, ema_lambda=0.1, tau=0.5)
    x = torch.randn(1, 4, 2, 1, 1)
    logits = torch.randn(1, 3, 2, 1, 1)
    feats = x.flatten(2).transpose(1, 2)
    alpha = fmm.weights(feats)
    assert torch.allclose(alpha.sum(-1), torch.ones(1, 2, 3))
    out = fmm.eval()(x, logits)
    p = logits.flatten(2).transpose(1, 2).softmax(-1)
    for v in range(2):
        expect = x[0, :, v, 0, 0].clone()
        for k in range(3):
            for j in range(2):
                expect += p[0, v, k] * alpha[0, v, k, j] * fmm.prototypes[k, j]
        assert torch.allclose(out[0, :, v, 0, 0], expect, atol=1e-6)
    # Multi-proto EMA moves only the best-matching sub-prototype of the voxel's class.
    before = fmm.prototypes.clone()
    labels = torch.tensor([[2, 255]]).view(1, 2, 1, 1)
    fmm.ema_update(feats, labels, alpha)
    j = int(alpha[0, 0, 2].argmax())
    assert torch.allclose(fmm.prototypes[2, j], 0.9 * before[2, j] + 0.1 * feats[0, 0])
    changed = (fmm.prototypes != before).any(-1)
    assert changed.sum() == 1


def test_prototypes_are_buffers_in_the_state_dict():
    model = M2Occ(variant_config(get_config("tiny"), "mmr_fmm_multi"))
    assert {"fmm_volumes.0.prototypes", "fmm_volumes.1.prototypes"} <= set(model.state_dict())
    assert all("prototypes" not in n for n, _ in model.named_parameters())


@pytest.mark.parametrize("variant", VARIANTS)
def test_one_training_step_moves_every_parameter(variant):
    cfg = variant_config(get_config("tiny"), variant)
    torch.manual_seed(5)
    model = M2Occ(cfg).train()
    images, l2i = _inputs(cfg, b=2)
    labels = torch.randint(0, NUM_CLASSES, (2, *cfg.grid_size))
    labels[:, :3] = 255
    mask = _mask(2, 6, [[3], [0, 1]])
    before = {n: p.detach().clone() for n, p in model.named_parameters()}
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3, weight_decay=0.0)
    out = model(images, l2i, mask, labels=labels)
    loss, _ = occupancy_loss(out["aux_logits"], labels)
    (loss + out["mmr_loss"]).backward()
    for n, p in model.named_parameters():
        assert p.grad is not None and p.grad.abs().sum() > 0, f"{variant}: no gradient for {n}"
    opt.step()
    for n, p in model.named_parameters():
        assert not torch.equal(before[n], p.detach()), f"{variant}: {n} did not move"
    if cfg.use_fmm:
        assert all(f.prototypes.abs().sum() > 0 for f in model.fmm_volumes)


def test_baseline_has_no_mmr_or_fmm_parameters():
    base = M2Occ(variant_config(get_config("tiny"), "baseline"))
    names = list(base.state_dict())
    assert base.mmr is None and base.fmm is None and base.fmm_volumes is None
    assert not any(n.startswith(("mmr.", "fmm.", "fmm_volumes.")) for n in names)
    full = M2Occ(variant_config(get_config("tiny"), "mmr_fmm"))
    extra = set(full.state_dict()) - set(names)
    assert extra and all(n.startswith(("mmr.", "fmm_volumes.")) for n in extra)


@pytest.mark.parametrize("recipe", ["both", "split"])
def test_recipes_decode_the_copies_they_promise_and_leak_nothing(recipe):
    """"split": the head sees the full views only (the mask feeds MMR); "both": the masked copy, then the full
    views. The masked copy's outputs never depend on the masked views' pixels (x10 noise)."""
    _, model, images, l2i, mask, labels = _training_case("mmr_fmm", 5)
    noisy = images.clone()
    noisy[0, 3] += 10 * torch.randn_like(images[0, 3])
    a = copy.deepcopy(model)(images, l2i, mask, labels=labels, recipe=recipe)
    b = copy.deepcopy(model)(noisy, l2i, mask, labels=labels, recipe=recipe)
    assert len(a["supervised"]) == (2 if recipe == "both" else 1)
    assert a["mmr_loss"].item() > 0  # the mask feeds the reconstruction loss in every recipe
    if recipe == "both":
        for x, y in zip(a["supervised"][0], b["supervised"][0], strict=True):  # the masked copy
            torch.testing.assert_close(x, y, rtol=0, atol=1e-5)
    # The full-view copy does see the masked view's pixels (it is the full view).
    full_a, full_b = a["supervised"][-1][-1], b["supervised"][-1][-1]
    assert not torch.allclose(full_a, full_b)


def test_fmm_gate_is_detached():
    fmm = FeatureMemory(8, NUM_CLASSES, "single", 1, 0.1, 0.1)
    fmm.prototypes.normal_()
    x = torch.randn(1, 8, 4, 4, 2, requires_grad=True)
    coarse = torch.randn(1, NUM_CLASSES, 4, 4, 2, requires_grad=True)
    fmm(x, coarse).sum().backward()
    assert x.grad is not None and coarse.grad is None  # the injection never trains the coarse classifier


def test_checkpoints_from_before_fmm_at_load_with_fmm_in_the_decoder():
    d = get_config("tiny").to_dict()
    del d["fmm_at"]
    legacy = ModelConfig.from_dict(d)
    assert legacy.fmm_at == "decoder"
    m = M2Occ(legacy)
    assert m.fmm is not None and m.fmm_volumes is None
    new = M2Occ(get_config("tiny"))
    assert new.fmm is None and len(new.fmm_volumes) == len(get_config("tiny").volume_dims)


@pytest.mark.parametrize("variant", ["mmr_fmm", "mmr_fmm_multi"])
def test_both_recipes_copies_in_one_pass_equal_two_passes_masked_first(variant):
    cfg = variant_config(get_config("tiny"), variant)
    torch.manual_seed(0)
    model = M2Occ(cfg).train()
    for buf in model.buffers():  # FMM with memories, so that the update and the injection both matter
        if buf.dim() == 3:
            buf.normal_(0, 0.5)
    images, l2i = _inputs(cfg, b=2)
    mask = _mask(2, 6, [[3], [0, 1]])
    labels = torch.randint(0, 17, (2, *cfg.grid_size))
    with torch.no_grad():
        feats = [torch.randn(2, 6, cfg.fpn_channels, *[s // st for s in cfg.image_size]) for st in cfg.fpn_strides]
    full = [f + 0.1 for f in feats]
    twin = copy.deepcopy(model)
    params = [p for p in model.parameters() if p.requires_grad]
    one = model._decode_copies(feats, full, l2i, mask, labels)
    # the former way: the masked copy (no update), then the full copy (updating the prototypes)
    two = [twin._decode(feats, l2i, mask, None), twin._decode(full, l2i, torch.ones_like(mask), labels)]
    for a, b in zip(one, two, strict=True):
        for x, y in zip(a, b, strict=True):
            assert torch.allclose(x, y, atol=1e-5), (x - y).abs().max()
    for x, y in zip(model.buffers(), twin.buffers(), strict=True):
        assert torch.allclose(x, y, atol=1e-6)
    sum(o.sum() for c in one for o in c).backward()
    sum(o.sum() for c in two for o in c).backward()
    for p, q in zip(params, [p for p in twin.parameters() if p.requires_grad], strict=True):
        if p.grad is not None or q.grad is not None:
            assert torch.allclose(p.grad, q.grad, atol=1e-3, rtol=1e-3)  # sums in another order


def test_mmr_strip_skip_adds_the_neighbours_strips_and_both_paths_agree():
    """``MMRConfig.strip_skip``: a fresh MMR's reconstruction of CAM_BACK is exactly its neighbours' strips at every
    level (zero in the interior; the outputs start at zero); trained weights add a correction, and
    ``reconstruct_all`` (exported graphs) gives what ``forward`` gives, with CAM_BACK_LEFT missing too (its
    strip: a mask token, nothing added)."""
    import dataclasses

    cfg = get_config("tiny")
    cfg = dataclasses.replace(cfg, mmr=dataclasses.replace(cfg.mmr, strip_skip=True))
    torch.manual_seed(0)
    mmr = M2Occ(cfg).eval().mmr
    b, n = 1, 6
    shapes = [(cfg.image_height // s, cfg.image_width // s) for s in cfg.fpn_strides]
    feats = [torch.randn(b, n, cfg.fpn_channels, h, w) for h, w in shapes]
    l2i = Rig.nuscenes().lidar2img(cfg.image_size)
    table = neighbour_table(l2i, cfg.image_size, cfg.fpn_strides[-1])
    wl_c, wr_c = table.w_left[3], table.w_right[3]
    with torch.no_grad():
        present = _mask(1, 6, [[3]])
        masked = [f * present.view(b, n, 1, 1, 1) for f in feats]
        _, _, _, recons = mmr(masked, present, [table])
        for f, r in zip(feats, recons, strict=True):
            w = f.shape[-1]
            scale = w // shapes[-1][1]
            wl, wr = wl_c * scale, wr_c * scale
            assert torch.equal(r[0][..., :wl], f[0, 5, ..., w - wl:])
            assert torch.equal(r[0][..., w - wr:], f[0, 4, ..., :wr])
            assert torch.count_nonzero(r[0][..., wl:w - wr]) == 0
        for prm in mmr.parameters():  # as if trained: every output layer non-zero
            prm.add_(torch.randn_like(prm) * 0.05)
        present = _mask(1, 6, [[3, 4]])
        masked = [f * present.view(b, n, 1, 1, 1) for f in feats]
        filled, _, _, _ = mmr(masked, present, [table])
        graph = mmr.reconstruct_all(masked, present, table.tensor())
        for a, g in zip(filled, graph, strict=True):
            assert torch.allclose(a, g, atol=1e-4)


@pytest.mark.parametrize("recipe", ["rvm", "both"])
def test_training_on_static_slots_gives_the_rebatched_losses_gradients_and_prototypes(recipe):
    """``slots`` (what ``m2occ train --compile`` runs) is the same training step as rebatching, up to rounding:
    the outputs, the MMR loss, every parameter's gradient and FMM's updated prototypes."""
    from m2occ.model.network.lifting import views_per_voxel

    cfg, model, images, l2i, mask, labels = _training_case("mmr_fmm", 6)
    slots = views_per_voxel(cfg.pc_range, cfg.volume_sizes, l2i, cfg.image_size)
    assert 0 < slots < len(cfg.camera_names)  # the slots path really takes fewer cameras than the rig has
    runs = []
    for s in (0, slots):
        m = copy.deepcopy(model)
        out = m(images, l2i, mask, labels=labels, recipe=recipe, slots=s)
        loss = sum(occupancy_loss(c, labels)[0] for c in out["supervised"]) + out["mmr_loss"]
        loss.backward()
        runs.append((out, loss, {n: p.grad for n, p in m.named_parameters()}, m))
    (a, la, ga, ma), (b, lb, gb, mb) = runs
    torch.testing.assert_close(lb, la, rtol=1e-5, atol=1e-5)
    for x, y in zip(a["aux_logits"], b["aux_logits"], strict=True):
        torch.testing.assert_close(y, x, rtol=1e-4, atol=1e-4)
    # Per tensor, the gradients' relative difference. The full copy's gradients of this random tiny net are
    # ill-conditioned (ReLU kinks: a 1e-5 change of the images moves them by ~1 %), so "both" gets that bound;
    # the masked copy's agree to rounding.
    bound = 1e-2 if recipe == "both" else 1e-4
    for n, g in ga.items():
        rel = float((gb[n] - g).norm() / g.norm().clamp(min=1e-12))
        assert rel < bound, f"{n}: gradients differ by {rel:.2e} (relative norm)"
    for fa, fb in zip(ma.fmm_volumes, mb.fmm_volumes, strict=True):
        torch.testing.assert_close(fb.prototypes, fa.prototypes, rtol=1e-4, atol=1e-5)
