"""Published figures of other systems, each on its own test set: shown beside ours, never mixed with them.

Only figures with a source in this project's records are given; the rest read 'n/a offline' (no paper text
was available when this was written). Keys are our family/category names; 'all' is the overall figure.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from inference.registry import FAMILIES, GENERATORS

NOT_AVAILABLE = "n/a offline"


@dataclass(frozen=True)
class Published:
    method: str
    source: str
    iou_percent: dict[str, float] = field(default_factory=dict)
    cd_e2: dict[str, float] = field(default_factory=dict)  # L2 CD × 10²


# MeshCoder (arXiv 2508.14879) Table 4 part IoU, as quoted in issue 9.
PARTS = (
    Published("MeshCoder", "paper Table 4, quoted in issue 9",
              iou_percent={f.name: f.published_iou for f in FAMILIES if f.published_iou is not None}),
    Published("PLAD", NOT_AVAILABLE),
    Published("Shape2Prog", NOT_AVAILABLE),
)

# MeshCoder Table 1 overall object figures (86.75 % IoU, CD 6.3e-4), as quoted in issue 9.
OBJECTS = (
    Published("MeshCoder", "paper Table 1, quoted in issue 9", iou_percent={"all": 86.75}, cd_e2={"all": 0.063}),
    Published("PLAD", NOT_AVAILABLE),
    Published("Shape2Prog", NOT_AVAILABLE),
)

# Column titles of the part dataset's families (its generators), in the registry's order.
FAMILY_TITLES = {g.name: g.title for g in GENERATORS}
