"""Held-out figures of a segmenter on object datasets, and the choice of its clustering radius; its transfer
to the development set (meshes made outside the project), where each mesh's pieces are the true parts.

    python -m inference.reconstruct.decompose.segmenter.evaluate [--weights W] --data DIR [DIR ...]
        [--split test] [--limit N]
    python -m inference.reconstruct.decompose.segmenter.evaluate [--weights W] --devset DIR [--split test]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from inference.devset import Entry, mesh_path, read_manifest, select
from inference.loading import load_input
from inference.reconstruct.decompose.segmenter.data import Objects, load_objects
from inference.reconstruct.decompose.segmenter.instances import ClusterParams
from inference.reconstruct.decompose.segmenter.scores import Scores
from inference.reconstruct.decompose.segmenter.segmenter import Inference, Segmenter, load_segmenter
from shape_api.transform.rotations import UP_ROTATIONS

DEVSET_POINTS = 4096  # the training clouds' size
SHARED = Path(__file__).resolve().parents[4].parent / "shared"  # ../shared beside the repository

RADII = (0.02, 0.03, 0.05, 0.08)
# Candidate clusterings tried on the val split: each radius, clustering per label or all labels together.
CANDIDATES = tuple(ClusterParams(radius=r, per_label=p) for p in (True, False) for r in RADII)


def _inferred(seg: Segmenter, objects: Objects) -> list[Inference]:
    return [seg.infer(p, n) for p, n in zip(objects.points, objects.normals, strict=True)]


def _score(seg: Segmenter, objects: Objects, raws: Sequence[Inference], params: ClusterParams,
           per_category: bool = False) -> dict:
    index = {label: i for i, label in enumerate(seg.labels)}
    scores = Scores(len(seg.labels))
    by_category: dict[str, Scores] = {}
    for k, raw in enumerate(raws):
        out = seg.parts(raw, params)
        pred_sem = np.asarray([index[label] for label in out.labels])[out.part_ids]
        true_sem = np.asarray([index.get(label, -1) for label in objects.part_labels[k]])[objects.part_ids[k]]
        figures = (pred_sem, true_sem, out.part_ids, objects.part_ids[k], out.category == objects.categories[k])
        scores.add(*figures)
        if per_category:
            by_category.setdefault(objects.categories[k], Scores(len(seg.labels))).add(*figures)
    summary = scores.summary()
    if per_category:
        summary["per_category"] = {c: by_category[c].summary() for c in sorted(by_category)}
    return summary


def evaluate(seg: Segmenter, objects: Objects, per_category: bool = False) -> dict:
    """Semantic mIoU, part-count accuracy, mean matched part IoU and category accuracy over ``objects`` (and,
    with ``per_category``, the same figures for each category under ``per_category``)."""
    return _score(seg, objects, _inferred(seg, objects), seg.params, per_category)


def tune_clustering(seg: Segmenter, objects: Objects,
                    candidates: Sequence[ClusterParams] = CANDIDATES) -> tuple[ClusterParams, list[dict]]:
    """The clustering with the best mean matched part IoU on ``objects``, and the figures of every candidate."""
    raws = _inferred(seg, objects)
    table = [{"params": c.to_dict(), **_score(seg, objects, raws, c)} for c in candidates]
    best = max(range(len(table)), key=lambda i: table[i]["mean_part_iou"])
    return candidates[best], table


def true_parts(folder: str | Path, entry: Entry, points: np.ndarray,
               piece_ids: np.ndarray | None) -> tuple[np.ndarray, list[str] | None] | None:
    """Each point's true part and the parts' labels: from the entry's labelled samples (CAD models; a copy's
    turned and scaled like its mesh), else a published object's pieces (one mesh a part, no labels), else None.
    The package meshes' pieces are how their files were exported (a traffic cone in 18), not parts."""
    if entry.parts is None:
        return None if piece_ids is None or entry.source != "reference" else (piece_ids, None)
    with np.load(Path(folder) / entry.parts) as data:
        samples, part, labels = data["points"].astype(np.float64), data["part"], [str(x) for x in data["labels"]]
    if entry.rotation is not None:
        samples = samples @ np.asarray(entry.rotation).T * float(entry.scale or 1.0)
    _, near = cKDTree(samples).query(points)
    return part[near], labels


def evaluate_devset(seg: Segmenter, folder: str | Path, split: str = "test",
                    shared: str | Path | None = SHARED) -> dict:
    """The segmenter on the dev set's ``split``, against each object's true parts (:func:`true_parts`): part
    count right and mean matched part IoU per object, semantic mIoU over the true labels the segmenter knows.
    Objects without known parts are listed, not scored."""
    index = {label: i for i, label in enumerate(seg.labels)}
    scores = Scores(len(seg.labels))
    rows, unknown = [], []
    for entry in select(read_manifest(folder), split):
        if entry.source == "reference" and entry.copy_of is None and not (shared and Path(shared).is_dir()):
            continue  # read in place from the shared folder, which this machine lacks
        loaded = load_input(mesh_path(folder, entry, shared), n=DEVSET_POINTS)
        truth = true_parts(folder, entry, loaded.points, loaded.part_ids)
        if truth is None:
            unknown.append(entry.name)
            continue
        ids, labels = truth
        turn = UP_ROTATIONS[entry.up].T  # the segmenter's frame is Y up
        out = seg.predict(loaded.points @ turn, None if loaded.normals is None else loaded.normals @ turn)
        true_sem = (np.asarray([index.get(x, -1) for x in labels])[ids] if labels else np.full(len(ids), -1))
        pred_sem = np.asarray([index[x] for x in out.labels])[out.part_ids]
        scores.add(pred_sem, true_sem, out.part_ids, ids, False)
        rows.append({"name": entry.name, "category": entry.category, "true_parts": len(np.unique(ids)),
                     "predicted_parts": len(out.labels), "part_iou": scores.part_iou[-1],
                     "labelled": labels is not None, "predicted_category": out.category})
    summary = scores.summary()
    summary.pop("category_accuracy")  # the dev set's categories are not the generator's
    return {"split": split, **summary, "without_parts": unknown, "rows": rows}


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m inference.reconstruct.decompose.segmenter.evaluate",
                                 description=__doc__)
    ap.add_argument("--weights", help="segmenter weights (default: the shipped ones)")
    source = ap.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", nargs="+", help="object dataset folders")
    source.add_argument("--devset", help="a development-set folder (docs/devset.md): its meshes' pieces as parts")
    ap.add_argument("--shared", type=Path, default=SHARED, help=f"the shared folder (default {SHARED})")
    ap.add_argument("--split", default="test", choices=["train", "val", "test"])
    ap.add_argument("--limit", type=int, default=0,
                    help="at most this many objects, drawn as the training run's test figures are (0: all)")
    args = ap.parse_args(argv)
    seg = load_segmenter(args.weights)
    if seg is None:
        print("no segmenter weights installed", file=sys.stderr)
        return 2
    if args.devset:
        if args.split == "train":
            ap.error("the development set has val and test halves only")
        print(json.dumps(evaluate_devset(seg, args.devset, args.split, args.shared), indent=1))
        return 0
    objects = load_objects(args.data, [args.split]).sample(args.limit, 2)
    print(json.dumps(evaluate(seg, objects, per_category=True), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
