"""Similarity transforms of shape-API scripts: canonical part frames and the code rewrite that applies them."""

from .frame import canonical_frame
from .rewriter import transform_code
from .rotations import Similarity, invert_similarity, similarity_matrix
from .source import TransformError

__all__ = ["canonical_frame", "transform_code", "invert_similarity", "similarity_matrix", "Similarity",
           "TransformError"]
