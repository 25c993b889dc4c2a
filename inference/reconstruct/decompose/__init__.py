"""Decomposition stage: a cloud split into parts (whole-object revolution, whole boxes, merged chunks, label
groups named by the learned segmenter)."""
