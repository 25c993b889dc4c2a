"""Measures reconstruction methods on part, object and mesh test sets by the paper's protocol, as a report."""

from inference.evaluate.methods import METHODS, EvaluationError, Program, WarmPools, resolve_method
from inference.evaluate.report import write_report
from inference.evaluate.runner import evaluate
from inference.evaluate.samples import Sample, dataset_samples, mesh_samples

__all__ = ["METHODS", "EvaluationError", "Program", "Sample", "WarmPools", "dataset_samples", "evaluate",
           "mesh_samples", "resolve_method", "write_report"]
