"""Occupancy metrics exactly as SurroundOcc computes them (docs/architecture.md ("Evaluation protocol")).

Over all voxels whose ground truth is not 255: geometry IoU = |gt!=0 & pred!=0| / |gt!=0 | pred!=0|;
per class k in 1..16: IoU_k = TP_k / (GT_k + PRED_k - TP_k) with counts summed over the whole dataset
(not averaged per sample); mIoU = the mean of the 16. Values are in percent. A class that never
occurs in GT nor prediction has IoU 0/0, reported as NaN and left out of the mean (SurroundOcc would
count it as 0; on nuScenes every class occurs, so the two agree there).

The state is three count vectors, so sharded runs merge by adding them (``merge``).
"""

from __future__ import annotations

import math

import numpy as np
import torch

from m2occ.model.network.config import CLASS_NAMES, IGNORE_LABEL, NUM_CLASSES


class OccupancyMetrics:
    def __init__(self) -> None:
        self.tp = np.zeros(NUM_CLASSES, dtype=np.int64)
        self.gt = np.zeros(NUM_CLASSES, dtype=np.int64)
        self.pred = np.zeros(NUM_CLASSES, dtype=np.int64)
        self.geo = np.zeros(3, dtype=np.int64)  # intersection, gt occupied, pred occupied

    def update(self, pred: np.ndarray | torch.Tensor, gt: np.ndarray | torch.Tensor) -> None:
        """pred, gt: integer grids of the same shape ([X, Y, Z] or batched)."""
        p = torch.as_tensor(pred).long().reshape(-1)
        g = torch.as_tensor(gt).long().reshape(-1)
        if p.shape != g.shape:
            raise ValueError(f"pred {tuple(pred.shape)} and gt {tuple(gt.shape)} differ in shape")
        keep = g != IGNORE_LABEL
        p, g = p[keep], g[keep]
        if ((p < 0) | (p >= NUM_CLASSES)).any():
            raise ValueError("predictions must be class indices 0..16")
        self.gt += torch.bincount(g, minlength=NUM_CLASSES)[:NUM_CLASSES].numpy()
        self.pred += torch.bincount(p, minlength=NUM_CLASSES).numpy()
        self.tp += torch.bincount(g[p == g], minlength=NUM_CLASSES)[:NUM_CLASSES].numpy()
        go, po = g != 0, p != 0
        self.geo += np.array([int((go & po).sum()), int(go.sum()), int(po.sum())])

    def merge(self, other: OccupancyMetrics) -> None:
        self.tp += other.tp
        self.gt += other.gt
        self.pred += other.pred
        self.geo += other.geo

    def state(self) -> dict[str, list[int]]:
        return {"tp": self.tp.tolist(), "gt": self.gt.tolist(), "pred": self.pred.tolist(), "geo": self.geo.tolist()}

    @staticmethod
    def from_state(state: dict[str, list[int]]) -> OccupancyMetrics:
        m = OccupancyMetrics()
        m.tp, m.gt, m.pred, m.geo = (np.array(state[k], dtype=np.int64) for k in ("tp", "gt", "pred", "geo"))
        return m

    def compute(self) -> dict:
        inter, g, p = (int(x) for x in self.geo)
        union = g + p - inter
        iou = 100.0 * inter / union if union else math.nan
        per_class = {}
        for k in range(1, NUM_CLASSES):
            u = int(self.gt[k] + self.pred[k] - self.tp[k])
            per_class[CLASS_NAMES[k]] = 100.0 * int(self.tp[k]) / u if u else math.nan
        vals = [v for v in per_class.values() if not math.isnan(v)]
        miou = float(np.mean(vals)) if vals else math.nan
        return {"iou": iou, "miou": miou, "per_class": per_class}
