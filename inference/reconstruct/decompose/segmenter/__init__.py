"""Learned part segmentation: a point network giving each point a part instance, its semantic label and the
object's category (``load_segmenter() -> Segmenter | None``, ``Segmenter.predict(points, normals)``)."""

from inference.reconstruct.decompose.segmenter.segmenter import Segmentation, Segmenter, SegmenterError, load_segmenter

__all__ = ["Segmentation", "Segmenter", "SegmenterError", "load_segmenter"]
