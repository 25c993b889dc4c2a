"""The trained segmenter: weights on disk (safetensors + JSON metadata) and ``predict`` on a point cloud."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from scipy.spatial import cKDTree

from inference.reconstruct.decompose.segmenter.frame import to_frame
from inference.reconstruct.decompose.segmenter.instances import ClusterParams, cluster
from inference.reconstruct.decompose.segmenter.network import NetConfig, SegNet

FORMAT = "meshcoder-segmenter/1"
DEFAULT_WEIGHTS = Path(__file__).parent / "weights" / "segmenter.safetensors"
PREDICT_POINTS = 2048


class SegmenterError(ValueError):
    """Unusable weights or input; the message names the file or the value."""


@dataclass
class Segmentation:
    """``part_ids`` (N,) part index per input point; ``labels[k]`` the semantic label of part k (parts in the
    paper's part order); ``category`` the predicted object category; ``confidence`` (N,) the probability of
    each point's semantic label; ``category_confidence`` the probability of ``category``."""

    part_ids: np.ndarray
    labels: list[str]
    category: str
    confidence: np.ndarray
    category_confidence: float = 1.0


@dataclass
class Inference:
    """Network outputs: the cloud in the frame, the subsample ``pick`` it ran on, per-pick-point label
    probabilities (M, L) and offsets to the part centre (M, 3), category probabilities (K,)."""

    frame: np.ndarray
    pick: np.ndarray
    probabilities: np.ndarray
    offsets: np.ndarray
    category: np.ndarray


class Segmenter:
    """The network with its label and category vocabularies and clustering parameters."""

    def __init__(self, net: SegNet, labels: list[str], categories: list[str], params: ClusterParams,
                 n_points: int = PREDICT_POINTS, info: dict | None = None) -> None:
        if len(labels) != net.config.n_labels or len(categories) != net.config.n_categories:
            raise SegmenterError(f"segmenter: {len(labels)} labels / {len(categories)} categories for a network "
                                 f"with {net.config.n_labels} / {net.config.n_categories} outputs")
        self.net = net.eval()
        self.labels = list(labels)
        self.categories = list(categories)
        self.params = params
        self.n_points = int(n_points)
        self.info = dict(info or {})

    def infer(self, points: np.ndarray, normals: np.ndarray | None = None) -> Inference:
        """The network's outputs on (a subsample of) a cloud, before clustering."""
        pts = _checked(points, "points")
        nrm = None if normals is None else _checked(normals, "normals")
        if nrm is not None and len(nrm) != len(pts):
            raise SegmenterError(f"predict(): {len(nrm)} normals for {len(pts)} points")
        frame, _, _ = to_frame(pts.astype(np.float64))
        pick = np.arange(len(frame))
        if len(frame) > self.n_points:
            pick = np.sort(np.random.default_rng(0).choice(len(frame), self.n_points, replace=False))
        p = torch.from_numpy(frame[pick])[None]
        n = torch.zeros_like(p) if nrm is None else torch.from_numpy(nrm[pick])[None]
        with torch.no_grad():
            sem, off, cat = self.net(p, n)
        return Inference(frame, pick, torch.softmax(sem[0], -1).numpy(), off[0].numpy(),
                         torch.softmax(cat[0], -1).numpy())

    def parts(self, raw: Inference, params: ClusterParams | None = None) -> Segmentation:
        """Cluster the network's outputs into parts (``params`` defaults to the segmenter's own)."""
        sub = raw.frame[raw.pick]
        ids, part_label = cluster(sub, raw.offsets, raw.probabilities, params or self.params)
        conf = raw.probabilities.max(1)
        if len(sub) < len(raw.frame):
            _, near = cKDTree(sub).query(raw.frame)
            ids, conf = ids[near], conf[near]
        best = int(raw.category.argmax())
        return Segmentation(ids, [self.labels[c] for c in part_label], self.categories[best],
                            conf.astype(np.float32), float(raw.category[best]))

    def predict(self, points: np.ndarray, normals: np.ndarray | None = None) -> Segmentation:
        """Parts of a cloud in the working frame (Y up, centred, longest side 1; re-normalised here anyway)."""
        return self.parts(self.infer(points, normals))

    def save(self, path: str | Path) -> Path:
        from safetensors.torch import save_file

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = {"format": FORMAT, "config": json.dumps(self.net.config.to_dict()), "labels": json.dumps(self.labels),
                "categories": json.dumps(self.categories), "cluster": json.dumps(self.params.to_dict()),
                "n_points": str(self.n_points), "info": json.dumps(self.info)}
        state = {k: v.detach().contiguous() for k, v in self.net.state_dict().items()}
        save_file(state, str(path), metadata=meta)
        return path


def _checked(values: np.ndarray, what: str) -> np.ndarray:
    arr = np.asarray(values, dtype=np.float32)
    if arr.ndim != 2 or arr.shape[1] != 3 or len(arr) == 0:
        raise SegmenterError(f"predict(): {what} must be a non-empty (N, 3) array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise SegmenterError(f"predict(): {what} hold NaN or infinite values")
    return arr


def read_segmenter(path: str | Path) -> Segmenter:
    """The segmenter stored at ``path``; SegmenterError naming the file when it is missing or not one."""
    from safetensors import SafetensorError, safe_open

    path = Path(path)
    if not path.is_file():
        raise SegmenterError(f"{path}: no such segmenter weights file")
    try:
        with safe_open(str(path), framework="pt") as fh:
            meta = fh.metadata() or {}
            state = {k: fh.get_tensor(k) for k in fh.keys()}  # noqa: SIM118 (safe_open has no iteration)
    except (SafetensorError, OSError, ValueError) as exc:
        raise SegmenterError(f"{path}: not a readable safetensors file ({exc})") from exc
    if meta.get("format") != FORMAT:
        raise SegmenterError(f"{path}: not segmenter weights (format {meta.get('format')!r}, expected {FORMAT!r})")
    try:
        config = NetConfig.from_dict(json.loads(meta["config"]))
        labels, categories = json.loads(meta["labels"]), json.loads(meta["categories"])
        params = ClusterParams(**json.loads(meta["cluster"]))
        n_points, info = int(meta["n_points"]), json.loads(meta.get("info", "{}"))
    except (KeyError, TypeError, ValueError) as exc:
        raise SegmenterError(f"{path}: bad segmenter metadata ({exc!r})") from exc
    net = SegNet(config)
    try:
        net.load_state_dict(state)
    except RuntimeError as exc:
        raise SegmenterError(f"{path}: weights do not fit the network they describe ({exc})") from exc
    return Segmenter(net, labels, categories, params, n_points, info)


def load_segmenter(path: str | Path | None = None) -> Segmenter | None:
    """The shipped segmenter (``weights/segmenter.safetensors`` in this package), or None when no weights are
    installed; with ``path``, that file (SegmenterError when it is missing or unusable)."""
    if path is None:
        if not DEFAULT_WEIGHTS.is_file():
            return None
        path = DEFAULT_WEIGHTS
    return read_segmenter(path)
