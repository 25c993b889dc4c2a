"""What reconstruction returns: executed candidates, solved parts, the whole object, and its input error."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from shape_api.executor.result import Result


class ReconstructionError(ValueError):
    """Input that cannot be reconstructed (empty, one point, a line, non-finite...); the message names the problem."""


@dataclass
class Candidate:
    """One executed part program, in the coordinates of the caller's points.

    ``cd`` is the L2 Chamfer distance to the part's points with both mapped by the points' bounding box
    (centre, longest side 2); ``iou`` the voxel IoU at 32³; ``seconds`` the time spent producing and
    scoring it; ``source`` one of 'fit', 'model', 'refined', 'box', 'copied' (a congruent solved part's program
    moved onto this part, ``fit.copies``), 'mirrored' (a
    part's mirror image, completing an unseen side).
    """

    family: str
    code: str
    cd: float
    iou: float
    seconds: float
    source: str


@dataclass
class ReconstructedPart:
    """One part of the result: its block of ``Reconstruction.code`` and the input points it explains.

    ``inferred_share``: the share of the part's executed surface with no input point near it (within
    ``completion.INFERRED_REACH`` spacings): what the program infers rather than measures, such as a scan's
    unseen side, a face hidden against another part, or a whole part mirrored from the seen side (1.0). NaN
    until the object program has been run (the provisional parts of progress reports)."""

    name: str
    label: str
    family: str
    cd: float
    iou: float
    seconds: float
    code: str
    point_indices: np.ndarray
    candidates: list[Candidate] = field(default_factory=list)
    inferred_share: float = float("nan")


@dataclass
class Reconstruction:
    """The object program (``code``), its parts, and its figures against the input (CD as in Candidate).
    ``run`` is the executor's run of ``code`` exactly as written (its parts, or why it failed)."""

    code: str
    parts: list[ReconstructedPart]
    cd: float
    iou: float
    seconds: float
    category: str | None = None
    warnings: list[str] = field(default_factory=list)
    run: Result | None = None
