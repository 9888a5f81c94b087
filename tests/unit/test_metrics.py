import math

import numpy as np
import pytest

from m2occ.model.network.metrics import OccupancyMetrics


def test_hand_computed_grid_with_ignored_voxels():
    gt = np.array([0, 4, 4, 4, 7, 0, 255, 255, 11, 11]).reshape(2, 5, 1)
    pred = np.array([4, 4, 4, 0, 7, 0, 4, 0, 11, 4]).reshape(2, 5, 1)
    m = OccupancyMetrics()
    m.update(pred, gt)
    r = m.compute()
    # ignored voxels 6, 7 dropped. gt occupied: idx 1,2,3,4,8,9 (6); pred occupied: 0,1,2,4,8,9 (6); both: 1,2,4,8,9 (5)
    assert r["iou"] == pytest.approx(100 * 5 / 7)
    # car: gt {1,2,3}, pred {0,1,2,9}, tp {1,2}: 2 / (3 + 4 - 2)
    assert r["per_class"]["car"] == pytest.approx(100 * 2 / 5)
    assert r["per_class"]["pedestrian"] == pytest.approx(100.0)
    # driveable: gt {8,9}, pred {8}: 1 / 2
    assert r["per_class"]["driveable_surface"] == pytest.approx(50.0)
    assert math.isnan(r["per_class"]["bus"])
    assert r["miou"] == pytest.approx((40 + 100 + 50) / 3)


def test_counts_are_summed_over_the_dataset_not_averaged():
    m = OccupancyMetrics()
    m.update(np.array([4, 0]), np.array([4, 0]))  # perfect on sample 1
    m.update(np.array([0, 0, 0]), np.array([4, 4, 4]))  # all missed on sample 2
    assert m.compute()["per_class"]["car"] == pytest.approx(25.0)  # 1 / 4, not mean(100, 0)


def test_merge_equals_one_pass():
    rng = np.random.default_rng(0)
    a = [(rng.integers(0, 17, 50), rng.integers(0, 17, 50)) for _ in range(4)]
    whole = OccupancyMetrics()
    for p, g in a:
        whole.update(p, g)
    left, right = OccupancyMetrics(), OccupancyMetrics()
    for p, g in a[:2]:
        left.update(p, g)
    for p, g in a[2:]:
        right.update(p, g)
    left.merge(OccupancyMetrics.from_state(right.state()))
    assert left.compute() == whole.compute()


def test_shape_mismatch_is_an_error():
    with pytest.raises(ValueError, match="shape"):
        OccupancyMetrics().update(np.zeros(3), np.zeros(4))
