"""Point cloud or mesh to an executed, part-segmented MeshCoder program, on a CPU: ``reconstruct`` for an object,
``fit_part`` for one part (stages: inputs -> decompose -> fit -> assembly in engine.py)."""

from inference.reconstruct.engine import reconstruct
from inference.reconstruct.fit.search import fit_part
from inference.reconstruct.result import Candidate, ReconstructedPart, Reconstruction, ReconstructionError

__all__ = ["reconstruct", "fit_part", "Reconstruction", "ReconstructedPart", "Candidate", "ReconstructionError"]
