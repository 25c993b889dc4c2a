"""The names every layer shares, written once: the reconstruction methods, and the program families (what each is
called, which proposers of the engine fit it, which synthesis generators draw it, its display title and its
published figure).

Names only, no callables: the engine (``inference.reconstruct.families.PROPOSERS``) and the synthesis
(``inference.synthesis.parts.FAMILIES``) map these names to their own functions and fail on import when a name
here has no function there, so neither imports the other and nothing here imports either. The panel's *Fit as*
list, the evaluation's column titles, the benchmarks and the paper figures all read this table.

A family's name is the engine's (``utensil``); a generator's name is the part dataset's ``family`` column
(``spoon`` and ``fork`` both draw utensils), mapped to its family by :func:`family_of_generator`.
"""

from __future__ import annotations

from dataclasses import dataclass

# Candidate sources of the engine: analytic proposers and the learned part model ('hybrid'), or either alone.
# The studio, the CLI and the engine offer these; the evaluation adds its 'box' baseline.
METHODS = ("hybrid", "fit", "model")


@dataclass(frozen=True)
class Generator:
    name: str  # the synthesis generator, and the part dataset's family column
    title: str  # column title in evaluation reports


@dataclass(frozen=True)
class Family:
    name: str
    title: str
    proposers: tuple[str, ...]  # the engine's proposers that fit it (fit_part(family=name) asks them all)
    generators: tuple[Generator, ...] = ()  # the synthesis generators that draw it (none: not synthesized)
    published_iou: float | None = None  # MeshCoder (arXiv 2508.14879) Table 4 part IoU %, as quoted in issue 9


FAMILIES: tuple[Family, ...] = (
    Family("primitive", "Primitive", ("box", "cylinder", "sphere", "cone", "torus"),
           (Generator("primitive", "Primitive"),), 94.81),
    Family("translation", "Translation", ("translation", "loop"), (Generator("translation", "Translation"),), 83.45),
    Family("bridge_loop", "Bridge", ("bridge_loop",), (Generator("bridge_loop", "Bridge"),), 89.16),
    Family("boolean", "Boolean", ("boolean",), (Generator("boolean", "Boolean"),), 96.13),
    Family("array", "Array", ("array",), (Generator("array", "Array"),), 78.90),
    Family("fill_grid", "Fill grid", ("fill_grid",), (Generator("fill_grid", "Fill grid"),)),
    Family("utensil", "Utensil", ("utensil",), (Generator("spoon", "Spoon"), Generator("fork", "Fork"))),
    Family("revolution", "Revolution", ("revolution",)),  # synthesis draws revolutions as 'translation' parts
)

BY_NAME: dict[str, Family] = {f.name: f for f in FAMILIES}
PROPOSER_NAMES: tuple[str, ...] = tuple(p for f in FAMILIES for p in f.proposers)
GENERATORS: tuple[Generator, ...] = tuple(g for f in FAMILIES for g in f.generators)


def family_of_generator(generator: str) -> Family:
    """The family a synthesis generator (a part dataset's family column) draws; KeyError for an unknown one."""
    for family in FAMILIES:
        if any(g.name == generator for g in family.generators):
            return family
    raise KeyError(f"no family has the generator {generator!r}")


def fit_as_choices() -> tuple[str, ...]:
    """What a caller may force in ``fit_part(family=...)``: each family's proposers, then the family itself
    when it has several (``primitive`` asks every primitive proposer)."""
    names = [name for f in FAMILIES for name in (*f.proposers, *([f.name] if len(f.proposers) > 1 else []))]
    return tuple(dict.fromkeys(names))
