"""Figures from evaluation records: means per family/category and overall, time percentiles, the worst samples.

Mean IoU and F-score count every sample (a failure scores 0); mean CD and normal consistency are over the
samples whose program executed, and failures are counted beside it. Program sizes are medians; parts whose
mesh folds or crosses itself are counted over all samples. "All" is the
mean over samples, not over groups.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

GROUP_KEYS = ("family", "category", "file")


@dataclass(frozen=True)
class Summary:
    samples: int
    failures: int
    iou: float  # mean, failures as 0
    cd: float | None  # mean over executed programs
    seconds_median: float | None
    seconds_p95: float | None
    seconds_mean: float | None
    seconds_total: float
    modes: dict[str, int]  # voxel occupancy mode -> samples
    fscore: float = float("nan")  # mean F-score at TAU, failures as 0
    normal_consistency: float | None = None  # mean over executed programs scored with normals
    literals_median: float | None = None
    characters_median: float | None = None
    literals_ratio_median: float | None = None  # over samples with a reference program
    implausible_parts: int = 0  # executed parts whose mesh folds or crosses itself, over all samples


def summarise(rows: list[dict]) -> Summary:
    cds = [r["cd"] for r in rows if r.get("ok") and r.get("cd") is not None]
    seconds = [r["seconds"] for r in rows if r.get("seconds") is not None]
    return Summary(
        samples=len(rows), failures=sum(1 for r in rows if not r.get("ok")),
        iou=float(np.mean([r.get("iou") or 0.0 for r in rows])) if rows else float("nan"),
        cd=float(np.mean(cds)) if cds else None,
        seconds_median=float(np.median(seconds)) if seconds else None,
        seconds_p95=float(np.percentile(seconds, 95)) if seconds else None,
        seconds_mean=float(np.mean(seconds)) if seconds else None,
        seconds_total=float(np.sum(seconds)) if seconds else 0.0,
        modes=dict(Counter(r["iou_mode"] for r in rows if r.get("iou_mode"))),
        fscore=float(np.mean([r.get("fscore") or 0.0 for r in rows])) if rows else float("nan"),
        normal_consistency=_mean(r.get("normal_consistency") for r in rows if r.get("ok")),
        literals_median=_median(r.get("literals") for r in rows),
        characters_median=_median(r.get("characters") for r in rows),
        literals_ratio_median=_median(r.get("literals_ratio") for r in rows),
        implausible_parts=sum(len(r.get("implausible") or ()) for r in rows))


def _mean(values) -> float | None:
    present = [v for v in values if v is not None]
    return float(np.mean(present)) if present else None


def _median(values) -> float | None:
    present = [v for v in values if v is not None]
    return float(np.median(present)) if present else None


def group_key(rows: list[dict]) -> str:
    """'family', 'category' or 'file': the field naming each record's group."""
    for key in GROUP_KEYS:
        if rows and key in rows[0]:
            return key
    raise ValueError("evaluation records name no family, category or file")


def by_group(rows: list[dict], order: list[str] | None = None) -> dict[str, Summary]:
    """Summary per group, in ``order`` (groups it lacks follow, sorted)."""
    key = group_key(rows)
    present = {r[key] for r in rows}
    names = [g for g in (order or []) if g in present] + sorted(present - set(order or []))
    return {g: summarise([r for r in rows if r[key] == g]) for g in names}


RANKINGS = ("iou", "fscore")  # what the worst samples can be ranked by


def worst(rows: list[dict], n: int = 8, by: str = "iou") -> list[dict]:
    """The ``n`` worst records: failures first, then lowest ``by`` (IoU or F-score), then highest CD."""
    if by not in RANKINGS:
        raise ValueError(f"worst(): argument 'by' must be one of {', '.join(RANKINGS)}, got {by!r}")
    return sorted(rows, key=lambda r: (bool(r.get("ok")), r.get(by) or 0.0, -(r.get("cd") or 0.0), r["id"]))[:n]


def running_text(summary: Summary) -> str:
    """The progress bar's running figures."""
    cd = "-" if summary.cd is None else f"{summary.cd:.2e}"
    return f"IoU {summary.iou:.3f} F {summary.fscore:.3f} CD {cd} fail {summary.failures}"
