import torch

from m2occ.model.network.losses import (
    class_weights_from_counts,
    geo_scal_loss,
    occupancy_loss,
    output_weights,
    sem_scal_loss,
)
from m2occ.model.network.voxels import downsample_labels


def test_output_weights_match_surroundocc():
    assert output_weights(4) == [0.125, 0.25, 0.5, 1.0]
    assert output_weights(3) == [0.25, 0.5, 1.0]


def test_downsample_labels_rules():
    lab = torch.zeros(1, 4, 2, 2, dtype=torch.uint8)
    # block 0 (x 0..1): two cars, one pedestrian, rest empty -> car
    lab[0, 0, 0, 0] = 4
    lab[0, 1, 1, 1] = 4
    lab[0, 0, 1, 0] = 7
    # block 1 (x 2..3): all ignored except one empty -> empty
    lab[0, 2:] = 255
    lab[0, 3, 1, 1] = 0
    out = downsample_labels(lab, 2)
    assert out.shape == (1, 2, 1, 1) and out.dtype == torch.uint8
    assert out.flatten().tolist() == [4, 0]
    lab[0, 3, 1, 1] = 255
    assert downsample_labels(lab, 2).flatten().tolist() == [4, 255]
    assert torch.equal(downsample_labels(lab, 1), lab)


def test_scal_losses_prefer_the_right_answer():
    target = torch.tensor([0, 0, 4, 4, 7, 255]).view(1, 6, 1, 1)
    good = torch.full((1, 17, 6, 1, 1), -10.0)
    for i, c in enumerate([0, 0, 4, 4, 7, 0]):
        good[0, c, i] = 10.0
    bad = torch.full((1, 17, 6, 1, 1), -10.0)
    for i, c in enumerate([4, 4, 0, 0, 0, 0]):
        bad[0, c, i] = 10.0
    assert geo_scal_loss(good, target) < 0.01 < geo_scal_loss(bad, target)
    assert sem_scal_loss(good, target) < 0.01 < sem_scal_loss(bad, target)
    assert torch.isfinite(sem_scal_loss(good, torch.full_like(target, 255)))


def test_occupancy_loss_uses_every_output():
    labels = torch.randint(0, 17, (1, 8, 8, 4))
    outs = [torch.randn(1, 17, 2, 2, 1, requires_grad=True), torch.randn(1, 17, 4, 4, 2, requires_grad=True),
            torch.randn(1, 17, 8, 8, 4, requires_grad=True)]
    loss, parts = occupancy_loss(outs, labels)
    loss.backward()
    assert all(o.grad.abs().sum() > 0 for o in outs)
    assert set(parts) == {f"{t}{i}" for t in ("ce", "geo", "sem") for i in range(3)}


def test_class_weights_favour_rare_classes():
    counts = torch.tensor([1e9] + [1e3] * 8 + [1e6] * 8)
    w = class_weights_from_counts(counts)
    assert w[0] < w[9] < w[1]
    assert torch.isfinite(class_weights_from_counts(torch.zeros(17))).all()
