"""``load_model(name)`` and the model object the reconstruction engine and the CLI call.

Checking whether a model is installed needs no torch: :class:`ModelNotFound` is raised before torch loads.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from inference.model.folders import DEFAULT, find_model


class PartModel:
    """A loaded MeshCoder model: point cloud (in the dataset's normalised frame) -> program texts."""

    def __init__(self, folder: Path, device: str = "cpu") -> None:
        from inference.model.checkpoint import load_network

        self.folder = folder
        self.network, self.tokenizer = load_network(folder, device)
        self.config = self.network.cfg
        self.device = device
        # Whether the reconstruction engine's hybrid method should ask this model for candidates: a model
        # whose card shows it never beats the analytic fits says "hybrid": false (it then costs time only).
        self.in_hybrid = bool(json.loads((folder / "config.json").read_text()).get("hybrid", True))
        self._grammar = None  # built on the first constrained generate()

    def generate(self, points: np.ndarray, normals: np.ndarray | None = None, n: int = 4,
                 temperature: float = 0.7, top_p: float = 0.95, max_tokens: int | None = None,
                 seed: int = 0, constrained: bool = True, backend: str = "auto") -> list[str]:
        """``n`` programs (each with the standard header) for one cloud: the first is the greedy decode, the
        others are sampled at ``temperature`` / ``top_p`` (all greedy, so one program, when temperature is 0).
        Decoding stops at ``max_tokens`` (default: the config's ``train.val_max_tokens``) per program. The cloud
        is encoded once and the ``n`` rows decode in one batch. ``constrained`` keeps every program in the
        language of the training programs (``inference.model.grammar``: known API calls and parameters, objects
        named before use; a program cut by the token limit ends at its last finished line). ``backend`` picks
        the decoding step (``inference.model.steppers.make_stepper``: "hf" is the plain HF forward)."""
        import torch

        from inference.model.data import HEADER
        from inference.model.decoding import TokenGrammar

        points = _cloud("points", points)
        normals = None if normals is None else _cloud("normals", normals, len(points))
        if n < 1:
            raise ValueError(f"generate(): argument 'n' must be >= 1, got {n}")
        if temperature < 0 or not 0 < top_p <= 1:
            raise ValueError(f"generate(): need temperature >= 0 and 0 < top_p <= 1, got {temperature}, {top_p}")
        rows = 1 if temperature == 0 else n
        want = self.config.shape.points
        rng = np.random.default_rng(seed)
        pick = rng.choice(len(points), want, replace=len(points) < want)
        p = torch.as_tensor(points[pick], dtype=torch.float32, device=self.device)[None]
        q = None if normals is None else torch.as_tensor(normals[pick], dtype=torch.float32, device=self.device)[None]
        limit = max_tokens if max_tokens is not None else self.config.train.val_max_tokens
        if constrained and self._grammar is None:
            self._grammar = TokenGrammar(self.tokenizer)
        with torch.inference_mode():
            prefix = self.network.prefix(p, q)
            greedy = torch.arange(rows, device=self.device) == 0
            gen = torch.Generator(device=self.device).manual_seed(seed)
            rows_out = self.network.decode(prefix, greedy, temperature, top_p, limit, gen,
                                           self._grammar if constrained else None, backend)
        return [HEADER + self.tokenizer.decode(row.ids) for row in rows_out]


def _cloud(what: str, array: np.ndarray, n: int | None = None) -> np.ndarray:
    array = np.asarray(array, dtype=np.float32)
    if array.ndim != 2 or array.shape[1] != 3 or len(array) == 0:
        raise ValueError(f"generate(): argument {what!r} must be a non-empty (N, 3) array, got shape {array.shape}")
    if n is not None and len(array) != n:
        raise ValueError(f"generate(): {what} has {len(array)} rows, points have {n}")
    if not np.isfinite(array).all():
        raise ValueError(f"generate(): argument {what!r} holds NaN or infinite values")
    return array


def load_model(name: str | Path = DEFAULT, device: str = "cpu") -> PartModel:
    """A bundled model by name (``part-cpu``) or a model/run folder; :class:`ModelNotFound` when absent."""
    return PartModel(find_model(name), device)
