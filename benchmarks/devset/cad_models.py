"""Dev-set objects modelled with a real CAD kernel (build123d on OpenCascade), in categories the generator lacks.

Each model is a function of a few proportions returning its parts as labelled groups (``Labelled``: a label
such as ``leg`` and that label's pieces, one per part instance), in millimetres, Z up (the CAD convention),
resting on z = 0. :func:`build` fuses them into the one solid the dev set's STL holds; the labelled pieces are
the true parts a segmentation is scored against. ``MODELS`` lists the dev set's instances: (name, category,
model, parameters). Fillets, chamfers, shells, holes and patterns are the kernel's, not approximations.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from build123d import (
    Align,
    Axis,
    Box,
    Cylinder,
    GridLocations,
    Part,
    Plane,
    PolarLocations,
    Pos,
    Rot,
    Sphere,
    chamfer,
    extrude,
    fillet,
    offset,
    scale,
)
from build123d import Polygon as Polygon2D

BOTTOM = (Align.CENTER, Align.CENTER, Align.MIN)
Labelled = list[tuple[str, list[Part]]]  # (part label, its instances), in fusing order


def _union(parts: list[Part]) -> Part:
    whole = parts[0]
    for p in parts[1:]:
        whole = whole + p
    return whole


def fuse(groups: Labelled) -> Part:
    """The one solid of a model: each group's instances united, then the groups in order."""
    return _union([_union(pieces) for _, pieces in groups])


def stool(seat_d: float = 340, height: float = 450, legs: int = 3, seat_t: float = 30) -> Labelled:
    """A round stool: filleted disc seat, splayed-free legs on a polar pattern, a ring of stretchers."""
    seat = Pos(0, 0, height - seat_t) * Cylinder(seat_d / 2, seat_t, align=BOTTOM)
    seat = fillet(seat.edges().sort_by(Axis.Z)[-1:], seat_t * 0.4)
    leg_r = seat_d * 0.055
    ring = seat_d * 0.36
    legs_part = [loc * Cylinder(leg_r, height - seat_t, align=BOTTOM) for loc in PolarLocations(ring, legs)]
    stretcher_z = height * 0.35
    rails = []
    for i in range(legs):
        a, b = (2 * math.pi * i / legs, 2 * math.pi * (i + 1) / legs)
        (ax, ay), (bx, by) = (ring * math.cos(a), ring * math.sin(a)), (ring * math.cos(b), ring * math.sin(b))
        length = math.hypot(bx - ax, by - ay)
        angle = math.degrees(math.atan2(by - ay, bx - ax))
        rails.append(Pos((ax + bx) / 2, (ay + by) / 2, stretcher_z) * Rot(0, 90, angle) *
                     Cylinder(leg_r * 0.45, length))
    return [("seat", [seat]), ("leg", legs_part), ("stretcher", rails)]


def square_stool(side: float = 320, height: float = 480, seat_t: float = 28) -> Labelled:
    """A square stool: chamfered seat, four square legs on a grid, apron rails between them."""
    seat = Pos(0, 0, height - seat_t) * Box(side, side, seat_t, align=BOTTOM)
    seat = chamfer(seat.edges().group_by(Axis.Z)[-1], seat_t * 0.3)
    leg = side * 0.1
    span = side - 1.6 * leg
    legs = [loc * Box(leg, leg, height - seat_t, align=BOTTOM) for loc in GridLocations(span, span, 2, 2)]
    apron_h = side * 0.12
    z = height - seat_t - apron_h
    aprons = [Pos(0, y, z) * Box(span, leg * 0.5, apron_h, align=BOTTOM) for y in (-span / 2, span / 2)]
    aprons += [Pos(x, 0, z) * Box(leg * 0.5, span, apron_h, align=BOTTOM) for x in (-span / 2, span / 2)]
    return [("seat", [seat]), ("leg", legs), ("apron", aprons)]


def bench(length: float = 1400, depth: float = 380, height: float = 450, slats: int = 5) -> Labelled:
    """A slatted bench: filleted slats with gaps, two trestle ends with a cut-out arch, a stretcher."""
    slat_t = 28
    gap = depth * 0.04
    slat_w = (depth - gap * (slats - 1)) / slats
    seat = []
    for i in range(slats):
        y = -depth / 2 + slat_w / 2 + i * (slat_w + gap)
        s = Pos(0, y, height - slat_t) * Box(length, slat_w, slat_t, align=BOTTOM)
        seat.append(fillet(s.edges().filter_by(Axis.X), slat_t * 0.3))
    end_t = 50
    ends = []
    for x in (-length / 2 + length * 0.12, length / 2 - length * 0.12):
        end = Pos(x, 0, 0) * Box(end_t, depth * 0.9, height - slat_t, align=BOTTOM)
        arch = Pos(x, 0, 0) * Rot(0, 90, 0) * Cylinder(depth * 0.28, end_t * 2)
        ends.append(end - arch)
    stretcher = Pos(0, 0, height * 0.25) * Box(length * 0.76, 40, 60, align=BOTTOM)
    return [("slat", seat), ("trestle", ends), ("stretcher", [stretcher])]


def crate(length: float = 500, width: float = 350, height: float = 300, wall: float = 8) -> Labelled:
    """An open crate: a shelled box with filleted vertical edges, hand holes in the short walls and two rows of
    ventilation slots in the long walls."""
    body = Box(length, width, height, align=BOTTOM)
    body = fillet(body.edges().filter_by(Axis.Z), min(length, width) * 0.06)
    body = offset(body, amount=-wall, openings=body.faces().sort_by(Axis.Z)[-1])
    hand = Pos(0, 0, height * 0.82) * Box(length * 2, width * 0.35, height * 0.09)
    body = body - fillet(hand.edges().filter_by(Axis.X), height * 0.04)
    slots = [Pos(length * 0.12 * (i - 2.5), 0, height * z) * Box(length * 0.05, width * 2, height * 0.14)
             for i in range(6) for z in (0.3, 0.55)]
    return [("body", [body - _union(slots)])]


def peg_rack(length: float = 900, pegs: int = 12, board_h: float = 110) -> Labelled:
    """A wall peg rack: a chamfered board with two screw holes and a row of identical rounded pegs."""
    board_t = 22
    board = Box(length, board_t, board_h, align=BOTTOM)
    board = chamfer(board.edges().filter_by(Axis.X).group_by(Axis.Y)[0], board_t * 0.3)
    holes = _union([Pos(x, 0, board_h / 2) * Rot(90, 0, 0) * Cylinder(4, board_t * 3)
                    for x in (-length * 0.46, length * 0.46)])
    pitch = length * 0.86 / (pegs - 1)
    pegs_part = []
    for i in range(pegs):
        x = -length * 0.43 + i * pitch
        peg = Pos(x, -board_t / 2, board_h / 2) * Rot(90, 0, 0) * Cylinder(9, 80, align=BOTTOM)
        knob = Pos(x, -board_t / 2 - 80, board_h / 2) * Sphere(13)
        pegs_part.append(peg + knob)
    return [("board", [board - holes]), ("peg", pegs_part)]


def bracket_shelf(length: float = 800, depth: float = 240, brackets: int = 2, boards: int = 1) -> Labelled:
    """A wall shelf: board(s) with rounded front edge on triangular brackets with lightening holes."""
    board_t = 18
    shelves, brackets_part = [], []
    height = depth * 1.1
    for k in range(boards):
        z = height + k * depth * 1.3
        board = Pos(0, depth / 2, z) * Box(length, depth, board_t, align=BOTTOM)
        shelves.append(fillet(board.edges().filter_by(Axis.X).group_by(Axis.Y)[-1], board_t * 0.4))
    for x in ([-length * 0.35, length * 0.35] if brackets == 2 else
              [-length * 0.4 + i * length * 0.8 / (brackets - 1) for i in range(brackets)]):
        tri = Polygon2D((0, 0), (depth * 0.92, height), (0, height), align=None)
        plate = extrude(Plane.YZ * Pos(0, 0, x - 6) * tri, 12)
        hole = Pos(x, depth * 0.25, height * 0.7) * Rot(0, 90, 0) * Cylinder(depth * 0.09, 40)
        brackets_part.append(plate - hole)
    return [("shelf", shelves), ("bracket", brackets_part)]


def bathtub(length: float = 1700, width: float = 750, height: float = 560, wall: float = 40) -> Labelled:
    """A bathtub: a box filleted all round, shelled from the top, a drain hole, a rolled rim."""
    tub = Box(length, width, height, align=BOTTOM)
    tub = fillet(tub.edges().filter_by(Axis.Z), width * 0.2)
    tub = fillet(tub.edges().group_by(Axis.Z)[0], height * 0.25)
    tub = offset(tub, amount=-wall, openings=tub.faces().sort_by(Axis.Z)[-1])
    drain = Pos(length * 0.36, 0, 0) * Cylinder(25, wall * 3)
    return [("tub", [tub - drain])]


def toilet(depth: float = 680, width: float = 380, height: float = 400) -> Labelled:
    """A toilet-like object: an elliptic bowl (a scaled cylinder, its bottom filleted, hollowed by a smaller
    one) on a pedestal, a seat ring and a tank with rounded corners."""
    rx, ry, bowl_h = depth * 0.34, width / 2, height * 0.45
    outer = fillet(scale(Cylinder(1, 1, align=BOTTOM), (rx, ry, bowl_h)).edges().sort_by(Axis.Z)[0:1], bowl_h * 0.3)
    inner = Pos(0, 0, 18) * scale(Cylinder(1, 1, align=BOTTOM), (rx - 18, ry - 18, bowl_h))
    bowl = Pos(depth * 0.08, 0, height * 0.55) * (outer - inner)
    pedestal = Pos(depth * 0.06, 0, 0) * scale(Cylinder(1, height * 0.55, align=BOTTOM), (depth * 0.18, width * 0.3, 1))
    seat = Pos(depth * 0.08, 0, height) * scale(Cylinder(1, 20, align=BOTTOM), (depth * 0.36, width * 0.52, 1))
    hole = Pos(depth * 0.1, 0, height) * scale(Cylinder(1, 60), (depth * 0.24, width * 0.33, 1))
    tank = Pos(-depth * 0.36, 0, height * 0.55) * Box(depth * 0.26, width * 1.05, height * 0.95, align=BOTTOM)
    tank = fillet(tank.edges().filter_by(Axis.Z), 25)
    return [("bowl", [bowl]), ("pedestal", [pedestal]), ("seat", [seat - hole]), ("tank", [tank])]


def louvered_window(width: float = 900, height: float = 1200, louvres: int = 10, tilt: float = 35) -> Labelled:
    """A louvered window: a chamfered rectangular frame and a column of identical tilted slats."""
    depth = 90
    frame_w = 60
    frame = Box(width, depth, height, align=BOTTOM) - Pos(0, 0, frame_w) * Box(
        width - 2 * frame_w, depth * 2, height - 2 * frame_w, align=BOTTOM)
    frame = chamfer(frame.edges().filter_by(Axis.Y), 8)
    inner_h = height - 2 * frame_w
    pitch = inner_h / louvres
    slats = [Pos(0, 0, frame_w + pitch * (i + 0.5)) * Rot(tilt, 0, 0) *
             Box(width - 2 * frame_w, depth * 0.9, 10) for i in range(louvres)]
    return [("frame", [frame]), ("louver", slats)]


def lidded_box(length: float = 300, width: float = 200, height: float = 140, lid_gap: float = 4) -> Labelled:
    """A lidded box: a shelled, filleted body and its lid (top plate with a lip and a knob) resting above it."""
    wall = 6
    body = fillet(Box(length, width, height, align=BOTTOM).edges().filter_by(Axis.Z), 14)
    body = offset(body, amount=-wall, openings=body.faces().sort_by(Axis.Z)[-1])
    lid_t = 12
    lid = Pos(0, 0, height + lid_gap) * Box(length + 8, width + 8, lid_t, align=BOTTOM)
    lid = fillet(lid.edges().filter_by(Axis.Z), 16)
    lid = chamfer(lid.edges().group_by(Axis.Z)[-1], 4)
    lip = Pos(0, 0, height + lid_gap - 10) * Box(length - 2 * wall - 2, width - 2 * wall - 2, 10, align=BOTTOM)
    knob = Pos(0, 0, height + lid_gap + lid_t) * Cylinder(18, 22, align=BOTTOM)
    knob = fillet(knob.edges().sort_by(Axis.Z)[-1:], 6)
    return [("body", [body]), ("lid", [lid]), ("lip", [lip]), ("knob", [knob])]


def tray(length: float = 450, width: float = 320, depth: float = 45, handles: bool = True) -> Labelled:
    """A serving tray: a shallow filleted box shelled from the top, with slot handles in its short walls."""
    wall = 5
    t = Box(length, width, depth, align=BOTTOM)
    t = fillet(t.edges().filter_by(Axis.Z), min(length, width) * 0.08)
    t = offset(t, amount=-wall, openings=t.faces().sort_by(Axis.Z)[-1])
    if handles:
        for x in (-length / 2, length / 2):
            slot = Pos(x, 0, depth * 0.62) * Box(wall * 6, width * 0.3, depth * 0.25)
            t = t - fillet(slot.edges().filter_by(Axis.X), depth * 0.1)
    return [("tray", [t])]


def planter(top_d: float = 360, height: float = 320, ribs: int = 12) -> Labelled:
    """A ribbed planter: a cylinder with a chamfered foot, shelled open, a drain hole, a ring of ribs."""
    body = Cylinder(top_d / 2, height, align=BOTTOM)
    body = chamfer(body.edges().sort_by(Axis.Z)[0:1], top_d * 0.12)
    body = offset(body, amount=-10, openings=body.faces().sort_by(Axis.Z)[-1])
    drain = Cylinder(15, 60)
    rib_parts = [loc * Box(14, 14, height * 0.8, align=BOTTOM) for loc in PolarLocations(top_d / 2, ribs)]
    return [("body", [body - drain]), ("rib", [Pos(0, 0, height * 0.1) * r for r in rib_parts])]


Model = Callable[..., Labelled]

# (name, category, model, parameters): two proportions for the categories with the most variety.
MODELS: list[tuple[str, str, Model, dict]] = [
    ("cad_stool_round3", "stool", stool, {}),
    ("cad_stool_round4_tall", "stool", stool, {"seat_d": 380, "height": 760, "legs": 4, "seat_t": 36}),
    ("cad_stool_square", "stool", square_stool, {}),
    ("cad_bench_slatted", "bench", bench, {}),
    ("cad_bench_short", "bench", bench, {"length": 900, "depth": 320, "height": 430, "slats": 3}),
    ("cad_crate", "crate", crate, {}),
    ("cad_peg_rack12", "rack", peg_rack, {}),
    ("cad_peg_rack6", "rack", peg_rack, {"length": 600, "pegs": 6, "board_h": 90}),
    ("cad_shelf_brackets", "shelf", bracket_shelf, {}),
    ("cad_shelf_two_tier", "shelf", bracket_shelf, {"length": 1000, "depth": 200, "brackets": 3, "boards": 2}),
    ("cad_bathtub", "bathtub", bathtub, {}),
    ("cad_toilet", "toilet", toilet, {}),
    ("cad_louvered_window", "window", louvered_window, {}),
    ("cad_louvered_window_wide", "window", louvered_window, {"width": 1400, "height": 800, "louvres": 6,
                                                            "tilt": 25}),
    ("cad_lidded_box", "box", lidded_box, {}),
    ("cad_tray", "tray", tray, {}),
    ("cad_tray_long", "tray", tray, {"length": 600, "width": 220, "depth": 30, "handles": False}),
    ("cad_planter", "planter", planter, {}),
]


def build_labelled(name: str) -> Labelled:
    """The named model's labelled parts."""
    for model_name, _, model, params in MODELS:
        if model_name == name:
            return model(**params)
    raise KeyError(f"no CAD model called {name!r}")


def build(name: str) -> Part:
    """The named model, built as one solid."""
    return fuse(build_labelled(name))

