"""Held-out figures of a segmentation: semantic IoU per label, instance match after Hungarian assignment."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment


def iou_matrix(pred: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """(n_truth, n_pred) IoU of every true part's point set against every predicted part's."""
    n_p, n_t = int(pred.max()) + 1, int(truth.max()) + 1
    inter = np.zeros((n_t, n_p))
    np.add.at(inter, (truth, pred), 1)
    union = np.bincount(truth, minlength=n_t)[:, None] + np.bincount(pred, minlength=n_p)[None] - inter
    return inter / np.maximum(union, 1)


def instance_match(pred: np.ndarray, truth: np.ndarray) -> float:
    """Mean over the true parts (those with points) of the IoU with their matched predicted part (0 unmatched)."""
    _, truth = np.unique(truth, return_inverse=True)
    iou = iou_matrix(pred, truth)
    rows, cols = linear_sum_assignment(-iou)
    return float(iou[rows, cols].sum() / iou.shape[0])


@dataclass
class Scores:
    """Accumulates per-object results; :meth:`summary` gives the figures."""

    n_labels: int
    inter: np.ndarray = field(init=False)
    union: np.ndarray = field(init=False)
    count_right: list[bool] = field(default_factory=list)
    part_iou: list[float] = field(default_factory=list)
    category_right: list[bool] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.inter = np.zeros(self.n_labels)
        self.union = np.zeros(self.n_labels)

    def add(self, pred_sem: np.ndarray, true_sem: np.ndarray, pred_ids: np.ndarray, true_ids: np.ndarray,
            category_right: bool) -> None:
        """One object: per-point predicted / true class (true -1 = label outside the vocabulary) and part ids."""
        known = true_sem >= 0
        p, t = pred_sem[known], true_sem[known]
        self.inter += np.bincount(t[p == t], minlength=self.n_labels)
        self.union += np.bincount(p, minlength=self.n_labels) + np.bincount(t, minlength=self.n_labels)
        self.union -= np.bincount(t[p == t], minlength=self.n_labels)
        self.count_right.append(len(np.unique(pred_ids)) == len(np.unique(true_ids)))
        self.part_iou.append(instance_match(pred_ids, true_ids))
        self.category_right.append(bool(category_right))

    def summary(self) -> dict:
        seen = self.union > 0
        return {"objects": len(self.part_iou),
                "semantic_miou": float(np.mean(self.inter[seen] / self.union[seen])) if seen.any() else 0.0,
                "part_count_right": float(np.mean(self.count_right)),
                "mean_part_iou": float(np.mean(self.part_iou)),
                "category_accuracy": float(np.mean(self.category_right))}
