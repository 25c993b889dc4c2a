"""The part families of the paper's part dataset, each a probabilistic program ``generate(rng) -> PartCalls``,
keyed by the generator names of :mod:`inference.registry` (``spoon`` and ``fork`` draw its ``utensil`` family)."""

from inference.registry import GENERATORS
from inference.synthesis.parts import array, boolean, bridge_loop, fill_grid, primitive, translation, utensil

_GENERATE = {
    "primitive": primitive.generate,
    "translation": translation.generate,
    "bridge_loop": bridge_loop.generate,
    "boolean": boolean.generate,
    "array": array.generate,
    "fill_grid": fill_grid.generate,
    "spoon": utensil.spoon,
    "fork": utensil.fork,
}
# in the registry's order (the dataset draws families in this order); a registry name without a generator fails here
FAMILIES = {g.name: _GENERATE[g.name] for g in GENERATORS}
