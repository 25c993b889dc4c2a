"""Procedural indoor-object generators, one module per category: ``generate(rng) -> (object name, parts)``."""

from inference.synthesis.objects import (
    armchair,
    bed,
    beverage_fridge,
    bookcase,
    bottle,
    bowl,
    cabinet,
    ceiling_classic_lamp,
    ceiling_light,
    chair,
    desk,
    desk_lamp,
    dining_table,
    dishwasher,
    door,
    floor_lamp,
    hardware,
    lite_door,
    louver_door,
    microwave,
    mug,
    office_chair,
    sofa,
    tv,
    vase,
    window,
)

_MODULES = (chair, armchair, office_chair, sofa, dining_table, desk, desk_lamp, floor_lamp, bookcase, cabinet,
            bottle, mug, bowl, vase, door, window, bed,
            hardware, lite_door, louver_door, beverage_fridge,
            dishwasher, microwave, tv, ceiling_light,
            ceiling_classic_lamp)
CATEGORIES = {m.NAME.replace(" ", "_"): m.generate for m in _MODULES}
