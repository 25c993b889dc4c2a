"""The learned segmenter, when its weights are installed: semantic labels and the category for a working cloud.

Its part instances are not used as the decomposition: on the reference table (a mesh unlike the synthetic
training objects) starting from them gave voxel IoU 0.23 against 0.86 for the geometric decomposition, and
on synthetic objects no gain (see the segmenter's model card). Its labels name the geometric parts (a
part's majority label, where the points' label confidence is high) and its category names the object when
the category is confident.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LABEL_CONFIDENCE = 0.5  # mean label probability over a part's points needed to use the label
CATEGORY_CONFIDENCE = 0.9  # category probability needed to name the object (16 of 17 fresh synthetic objects: >= 0.97)


@dataclass
class Hint:
    part_ids: np.ndarray  # (N,) int
    labels: list[str]  # one per part id
    category: str | None
    confidence: np.ndarray  # (N,) label probability per point

    def label_of(self, members: np.ndarray) -> str | None:
        """The majority label of the points ``members`` (a boolean mask or indices), if confident."""
        if not np.any(members) or float(np.mean(self.confidence[members])) < LABEL_CONFIDENCE:
            return None
        label_id = int(np.argmax(np.bincount(self.part_ids[members])))
        return self.labels[label_id] if label_id < len(self.labels) else None


def learned_hint(points: np.ndarray, normals: np.ndarray, warnings: list[str]) -> Hint | None:
    """The segmenter's prediction, or None when no segmenter (or no weights) is installed."""
    try:
        from inference.reconstruct.decompose.segmenter import load_segmenter
    except ImportError:
        return None
    try:
        segmenter = load_segmenter()
        if segmenter is None:
            return None
        seg = segmenter.predict(points, normals)
        part_ids = np.asarray(seg.part_ids, dtype=int).reshape(-1)
        if len(part_ids) != len(points):
            raise ValueError(f"{len(part_ids)} part ids for {len(points)} points")
        confident = float(getattr(seg, "category_confidence", 1.0)) >= CATEGORY_CONFIDENCE
        confidence = np.asarray(seg.confidence, dtype=float).reshape(-1)
        return Hint(part_ids, [str(label) for label in seg.labels], (seg.category or None) if confident else None,
                    confidence)
    except Exception as exc:  # noqa: BLE001 - a broken segmenter falls back to the geometric path
        warnings.append(f"segmenter failed, using geometric decomposition: {type(exc).__name__}: {exc}")
        return None
