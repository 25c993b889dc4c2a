"""The family prior: a small MLP over a part's shape descriptor giving each program family's probability.

Inference is numpy only (the weights are read with ``safetensors.numpy``), so the engine uses it without torch.
The weights file holds the standardisation (``mean``, ``std``), the layers (``w0``, ``b0``, ``w1``, ...; ReLU
between them, softmax after the last) and, in its metadata, the family names in output order (``families``)
and the training record (``card``, JSON). Its model card is ``weights/MODEL_CARD.md``.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from inference.reconstruct.family_prior.features import descriptor
from inference.registry import BY_NAME

WEIGHTS = Path(__file__).parent / "weights" / "family_prior.safetensors"


class PriorError(ValueError):
    """A family prior's weights file that cannot be used; the message names the file and the problem."""


@dataclass(frozen=True)
class FamilyPrior:
    families: tuple[str, ...]  # inference.registry family names, in output order
    mean: np.ndarray
    std: np.ndarray
    layers: tuple[tuple[np.ndarray, np.ndarray], ...]  # (weights in x out, bias) per layer
    record: dict = field(default_factory=dict)  # the training record (config, data, figures)

    def logits(self, features: np.ndarray) -> np.ndarray:
        """Logits for a batch of descriptors (B x D)."""
        h = (np.atleast_2d(features) - self.mean) / self.std
        for i, (w, b) in enumerate(self.layers):
            h = h @ w + b
            if i < len(self.layers) - 1:
                h = np.maximum(h, 0.0)
        return h

    def probabilities_of(self, features: np.ndarray) -> np.ndarray:
        z = self.logits(features)
        z = np.exp(z - z.max(axis=1, keepdims=True))
        return z / z.sum(axis=1, keepdims=True)

    def probabilities(self, points: np.ndarray, seed: int = 0) -> dict[str, float]:
        """Each family's probability for the part ``points`` (any frame, scale and density), most likely first."""
        p = self.probabilities_of(descriptor(points, seed))[0]
        order = np.argsort(-p, kind="stable")
        return {self.families[i]: float(p[i]) for i in order}

    def tensors(self) -> dict[str, np.ndarray]:
        out = {"mean": self.mean, "std": self.std}
        for i, (w, b) in enumerate(self.layers):
            out[f"w{i}"], out[f"b{i}"] = w, b
        return {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in out.items()}

    def save(self, path: str | Path) -> Path:
        from safetensors.numpy import save_file

        from shape_api.atomic import atomic_path

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        metadata = {"families": json.dumps(list(self.families)), "card": json.dumps(self.record)}
        with atomic_path(path) as tmp:
            save_file(self.tensors(), str(tmp), metadata=metadata)
        return path


def read_prior(path: str | Path) -> FamilyPrior:
    """The prior stored at ``path``; PriorError naming the file when it is missing or not a prior."""
    from safetensors import SafetensorError, safe_open

    path = Path(path)
    if not path.is_file():
        raise PriorError(f"{path}: no family prior weights file")
    try:
        with safe_open(str(path), framework="numpy") as f:
            metadata = f.metadata() or {}
            tensors = {k: f.get_tensor(k).astype(float) for k in f.keys()}  # noqa: SIM118 - safe_open has no iter
        families = tuple(json.loads(metadata["families"]))
        record = json.loads(metadata.get("card", "{}"))
        layers = []
        while f"w{len(layers)}" in tensors:
            i = len(layers)
            layers.append((tensors[f"w{i}"], tensors[f"b{i}"]))
        prior = FamilyPrior(families, tensors["mean"], tensors["std"], tuple(layers), record)
    except (KeyError, ValueError, OSError, SafetensorError) as exc:
        raise PriorError(f"{path}: not a family prior ({type(exc).__name__}: {exc})") from None
    unknown = [f for f in families if f not in BY_NAME]
    if unknown or not layers or layers[-1][0].shape[1] != len(families):
        raise PriorError(f"{path}: its families {list(families)} do not match its output layer or the registry")
    return prior


@functools.lru_cache(maxsize=1)
def bundled_prior() -> FamilyPrior:
    """The prior shipped in the package (read once)."""
    return read_prior(WEIGHTS)
