"""Procedural indoor-object generators, one module per category: ``generate(rng) -> (object name, parts)``."""

from inference.synthesis.objects import (
    armchair,
    bar_chair,
    bathtub,
    bed,
    bookcase,
    bottle,
    bowl,
    cabinet,
    cell_shelf,
    chair,
    cocktail_table,
    desk,
    desk_lamp,
    dining_table,
    door,
    floor_lamp,
    large_shelf,
    mug,
    office_chair,
    sidetable_desk,
    sofa,
    toilet,
    triangle_shelf,
    tv_stand,
    vase,
    window,
)

_MODULES = (chair, armchair, office_chair, sofa, dining_table, desk, desk_lamp, floor_lamp, bookcase, cabinet,
            bottle, mug, bowl, vase, door, window, bed,
            bar_chair, cell_shelf, large_shelf, triangle_shelf, sidetable_desk, cocktail_table, tv_stand, bathtub,
            toilet)
CATEGORIES = {m.NAME.replace(" ", "_"): m.generate for m in _MODULES}
