"""Procedural indoor-object generators, one module per category: ``generate(rng) -> (object name, parts)``.

Each module has a ``NAME`` (lower-case words; its key is the name with ``_`` for spaces, as stored in datasets)
and a ``PAPER_NAME``: the MeshCoder paper's category name (its Table 2), or None for our extras.
"""

from inference.synthesis.objects import (
    armchair,
    bar_chair,
    bathtub,
    bed,
    beverage_fridge,
    bookcase,
    bottle,
    bowl,
    cabinet,
    ceiling_classic_lamp,
    ceiling_light,
    cell_shelf,
    chair,
    chopsticks,
    cocktail_table,
    desk,
    desk_lamp,
    dining_table,
    dishwasher,
    door,
    floor_lamp,
    fork,
    hardware,
    jar,
    lamp,
    large_shelf,
    lid,
    lite_door,
    louver_door,
    microwave,
    mug,
    office_chair,
    plate,
    sidetable_desk,
    sofa,
    spoon,
    toilet,
    triangle_shelf,
    tv,
    tv_stand,
    vase,
    window,
    wineglass,
)

_MODULES = (chair, armchair, office_chair, sofa, dining_table, desk, desk_lamp, floor_lamp, bookcase, cabinet,
            bottle, mug, bowl, vase, door, window, bed,
            hardware, lite_door, louver_door, beverage_fridge, dishwasher, microwave, tv, ceiling_light,
            ceiling_classic_lamp,
            chopsticks, fork, spoon, jar, lid, plate, wineglass, lamp,
            bar_chair, cell_shelf, large_shelf, triangle_shelf, sidetable_desk, cocktail_table, tv_stand, bathtub,
            toilet)
CATEGORIES = {m.NAME.replace(" ", "_"): m.generate for m in _MODULES}
PAPER_NAMES = {m.NAME.replace(" ", "_"): m.PAPER_NAME for m in _MODULES}  # key -> paper name (None: an extra)
PAPER_CATEGORIES = tuple(key for key, paper in PAPER_NAMES.items() if paper)  # the keys of the paper's categories
SELECTIONS = {"all": tuple(CATEGORIES), "paper": PAPER_CATEGORIES}


def _spellings() -> dict[str, str]:
    """Every accepted spelling, lower-cased: the key, its words, the paper name."""
    out = {}
    for key, paper in PAPER_NAMES.items():
        out[key] = out[key.replace("_", " ")] = key
        if paper:
            out[paper.lower()] = key
    return out


def category_key(name: str) -> str:
    """The key of a category given its key or paper name, any case (``TableDining``, ``dining_table``)."""
    key = _spellings().get(str(name).strip().lower())
    if key is None:
        choices = ", ".join(f"{k} ({p})" if p else k for k, p in PAPER_NAMES.items())
        raise ValueError(f"unknown object category {name!r}; choose a key or paper name from: {choices}; "
                         f"or 'all' (every category) or 'paper' (the paper's {len(PAPER_CATEGORIES)})")
    return key


def select(name: str) -> list[str]:
    """The category keys that ``name`` selects: 'all', 'paper', or one category by key or paper name."""
    group = SELECTIONS.get(str(name).strip().lower())
    return list(group) if group is not None else [category_key(name)]
