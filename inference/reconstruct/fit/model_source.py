"""Candidates from the learned part model (inference.model), when one is installed; none otherwise."""

from __future__ import annotations

import functools

import numpy as np

from inference.assembly import script_body
from shape_api.transform import TransformError, transform_code

MODEL_NAME = "part-cpu"
PART_SIDE = 1.5  # the part dataset's longest side is drawn in [1, 1.96]: aim at the middle


@functools.lru_cache(maxsize=1)
def _model():
    try:
        from inference.model import load_model
    except ImportError:
        return None
    try:
        return load_model(MODEL_NAME)
    except (LookupError, OSError, ImportError):  # ModelNotFound is a LookupError; unreadable weights
        return None


def model_available() -> bool:
    return _model() is not None


def model_codes(points: np.ndarray, normals: np.ndarray | None, n: int, warnings: list[str],
                hybrid: bool = False) -> list[str]:
    """Up to ``n`` part programs from the model, in the coordinates of ``points`` (the part dataset frame
    is a centring and a scale of them, undone with transform_code). For the hybrid method (``hybrid``) only a
    model whose config says it helps there (``in_hybrid``) is asked."""
    model = _model()
    if model is None or n < 1 or (hybrid and not model.in_hybrid):
        return []
    low, high = points.min(axis=0), points.max(axis=0)
    s = PART_SIDE / max(float(np.max(high - low)), 1e-12)
    T = -s * (low + high) / 2
    try:
        codes = model.generate(points * s + T, normals=normals, n=n, temperature=0.7)
    except Exception as exc:  # noqa: BLE001 - a failing model must not stop reconstruction
        warnings.append(f"part model failed: {type(exc).__name__}: {exc}")
        return []
    back = []
    for code in codes:
        try:
            back.append(transform_code(script_body(code), np.eye(3), -T / s, 1.0 / s, digits=6))
        except (TransformError, SyntaxError, ValueError):
            continue  # not a straight-line program: it cannot be placed, so it is no candidate
    return back
