"""Held-out figures of a segmenter on object datasets, and the choice of its clustering radius.

    python -m inference.reconstruct.decompose.segmenter.evaluate [--weights W] --data DIR [DIR ...]
        [--split test] [--limit N]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

import numpy as np

from inference.reconstruct.decompose.segmenter.data import Objects, load_objects
from inference.reconstruct.decompose.segmenter.instances import ClusterParams
from inference.reconstruct.decompose.segmenter.scores import Scores
from inference.reconstruct.decompose.segmenter.segmenter import Inference, Segmenter, load_segmenter

RADII = (0.02, 0.03, 0.05, 0.08)
# Candidate clusterings tried on the val split: each radius, clustering per label or all labels together.
CANDIDATES = tuple(ClusterParams(radius=r, per_label=p) for p in (True, False) for r in RADII)


def _inferred(seg: Segmenter, objects: Objects) -> list[Inference]:
    return [seg.infer(p, n) for p, n in zip(objects.points, objects.normals, strict=True)]


def _score(seg: Segmenter, objects: Objects, raws: Sequence[Inference], params: ClusterParams) -> dict:
    index = {label: i for i, label in enumerate(seg.labels)}
    scores = Scores(len(seg.labels))
    for k, raw in enumerate(raws):
        out = seg.parts(raw, params)
        pred_sem = np.asarray([index[label] for label in out.labels])[out.part_ids]
        true_sem = np.asarray([index.get(label, -1) for label in objects.part_labels[k]])[objects.part_ids[k]]
        scores.add(pred_sem, true_sem, out.part_ids, objects.part_ids[k], out.category == objects.categories[k])
    return scores.summary()


def evaluate(seg: Segmenter, objects: Objects) -> dict:
    """Semantic mIoU, part-count accuracy, mean matched part IoU and category accuracy over ``objects``."""
    return _score(seg, objects, _inferred(seg, objects), seg.params)


def tune_clustering(seg: Segmenter, objects: Objects,
                    candidates: Sequence[ClusterParams] = CANDIDATES) -> tuple[ClusterParams, list[dict]]:
    """The clustering with the best mean matched part IoU on ``objects``, and the figures of every candidate."""
    raws = _inferred(seg, objects)
    table = [{"params": c.to_dict(), **_score(seg, objects, raws, c)} for c in candidates]
    best = max(range(len(table)), key=lambda i: table[i]["mean_part_iou"])
    return candidates[best], table


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m inference.reconstruct.decompose.segmenter.evaluate",
                                 description=__doc__)
    ap.add_argument("--weights", help="segmenter weights (default: the shipped ones)")
    ap.add_argument("--data", nargs="+", required=True, help="object dataset folders")
    ap.add_argument("--split", default="test", choices=["train", "val", "test"])
    ap.add_argument("--limit", type=int, default=0,
                    help="at most this many objects, drawn as the training run's test figures are (0: all)")
    args = ap.parse_args(argv)
    seg = load_segmenter(args.weights)
    if seg is None:
        print("no segmenter weights installed", file=sys.stderr)
        return 2
    objects = load_objects(args.data, [args.split]).sample(args.limit, 2)
    print(json.dumps(evaluate(seg, objects), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
