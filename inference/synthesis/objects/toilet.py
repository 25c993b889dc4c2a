"""Toilets: a round or elongated bowl with its basin cut out (a body bridged through elliptical loops down to
the floor in one piece, an elliptical drum on an oval pedestal or a square skirt, or either hung on a wall
cistern panel with a flush plate); a close-coupled tank with a lid and a button or lever, a high tank on a
flush pipe, a bare flush valve, or none; a ring seat with a lid closed, raised or missing.

The back is towards -z (the wall), the front towards +z."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import L, N, P, PartCalls, call
from inference.synthesis.objects import kit
from inference.synthesis.parts.primitive import primitive_call
from inference.synthesis.sampling import upright

NAME = "toilet"
PAPER_NAME = "Toilet"


def bowl(rng: np.random.Generator, bw: float, bl: float, zc: float, top: float, bh: float,
         foot: bool | None) -> PartCalls:
    """The bowl with its basin cut out: a plain elliptical drum (``foot`` None), or a body bridged through
    elliptical loops, flaring from a narrow waist under the rim down to the floor (``foot``) or ending there."""
    wall = kit.dim(rng, 0.025, 0.04, 0.005)
    if foot is None:
        shell = kit.oval_cylinder("bowl", [0.0, top - bh / 2, zc], bw / 2, bl / 2, bh)
    else:
        waist = kit.dim(rng, 0.6, 0.75, 0.05)
        loops = [(top - bh, zc - bl * 0.05, waist * 0.9), (top - 0.06, zc, 0.95), (top, zc, 1.0)]
        if foot:
            loops = [(0.0, zc - bl * 0.08, waist * 0.85), (top - bh, zc - bl * 0.05, waist * 0.75)] + loops[1:]
        shell = bridged("bowl", loops, bw / 2, bl / 2, kit.dim(rng, 0.5, 1.0, 0.1))
    return kit.cut(shell, kit.sphere("basin", [0.0, top + 0.02, zc + 0.01], [bw / 2 - wall, bl / 2 - wall, bh]))


def bridged(label: str, loops: list[tuple[float, float, float]], rx: float, rz: float, smoothness: float) -> PartCalls:
    """A closed body bridged through horizontal ellipses ``(y, z, scale)`` of half-widths ``scale * (rx, rz)``."""
    calls, names = [], []
    for k, (y, z, scale) in enumerate(loops):
        name = N(f"ellipse {k + 1}")
        calls.append(call("create_circle", name=name, radius=L(round(rx * scale, 3)), location=P([0.0, y, z]),
                          rotation=upright().tolist(), scale=[1.0, round(rz / rx, 3), 1.0]))
        names.append(name)
    calls.append(call("bridge_edge_loops", name=N(), profile_name=names, number_cuts=4, smoothness=smoothness,
                      interpolation="PATH", fill_caps="both"))
    return PartCalls(label, calls)


def seat(bw: float, bl: float, zc: float, top: float, st: float) -> PartCalls:
    """A flattened torus: outer half-widths 1.25 x scale, tube height 0.5 x scale in Blender's default torus."""
    scale = [round(bw / 2 * 0.97 / 1.25, 3), round((bl - 0.06) / 2 / 1.25, 3), round(st / 2 / 0.25, 3)]
    return PartCalls("seat", [primitive_call("torus", [0.0, top - st / 2, zc + 0.03], scale, upright())])


def lid(rng: np.random.Generator, bw: float, bl: float, zc: float, top: float, st: float) -> list[PartCalls]:
    """Closed on the seat, raised upright behind it, or none."""
    lt, rx, rz = 0.02, bw / 2 * 0.97, (bl - 0.06) / 2
    kind = ("closed", "raised", "none")[rng.integers(3)]
    if kind == "closed":
        return [kit.oval_cylinder("lid", [0.0, top + lt / 2, zc + 0.03], rx, rz, lt)]
    if kind == "raised":  # upright, its lower edge resting on the seat's rear edge
        return [PartCalls("lid", [primitive_call("cylinder", [0.0, top - st / 2 + rz, zc + 0.03 - rz],
                                                 [rx, rz, lt / 2], kit.IDENTITY_Q)])]
    return []


def tank(rng: np.random.Generator, bw: float, front: float, base: float) -> list[PartCalls]:
    """A close-coupled tank standing on the bowl's rear from ``base``, its front at ``front``; lid and flush."""
    tw, th, td = round(bw + kit.dim(rng, 0.02, 0.12), 2), kit.dim(rng, 0.3, 0.42), kit.dim(rng, 0.15, 0.22)
    z = front - td / 2
    parts = [kit.box("tank", [0.0, base + th / 2, z], [tw, th, td], bevel=kit.dim(rng, 0.05, 0.2, 0.05)),
             kit.box("tank lid", [0.0, base + th + 0.015, z], [tw + 0.02, 0.03, td + 0.02], bevel=0.1)]
    if rng.random() < 0.5:
        parts.append(kit.cylinder("flush button", [0.0, base + th + 0.035, z], 0.025, 0.01))
    else:
        parts.append(kit.box("flush lever", [-tw / 2 + 0.06, base + th - 0.06, front + 0.01], [0.07, 0.015, 0.02]))
    return parts


def high_tank(rng: np.random.Generator, bw: float, back: float, base: float) -> list[PartCalls]:
    """A tank high on the wall fed down to the bowl's rear by a flush pipe."""
    tw, th, td = round(bw + kit.dim(rng, 0.0, 0.1), 2), kit.dim(rng, 0.2, 0.26), kit.dim(rng, 0.14, 0.2)
    y = kit.dim(rng, 1.6, 1.9)
    z = back - td / 2 + 0.02
    return [kit.box("tank", [0.0, y + th / 2, z], [tw, th, td], bevel=0.1),
            kit.rod("flush pipe", [[0.0, base - 0.02, back + 0.03], [0.0, base + 0.1, back + 0.03],
                                   [0.0, base + 0.16, z], [0.0, y + 0.01, z]], 0.02)]


def flush_valve(rng: np.random.Generator, back: float, base: float) -> list[PartCalls]:
    """A bare flush valve: a pipe up from the bowl's rear, a valve body, a lever and a supply pipe to the wall."""
    y = base + kit.dim(rng, 0.2, 0.3)
    z = back + 0.03
    return [kit.rod("flush pipe", [[0.0, base - 0.02, z], [0.0, y, z]], 0.018),
            kit.cylinder("flush valve", [0.0, y + 0.04, z], 0.03, 0.08),
            kit.rod("flush lever", [[0.03, y + 0.05, z], [0.12, y + 0.06, z + 0.02]], 0.006),
            kit.rod("supply pipe", [[0.0, y + 0.06, z - 0.03], [0.0, y + 0.06, z - 0.15]], 0.012)]


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    elongated = rng.random() < 0.5
    bw = kit.dim(rng, 0.34, 0.4)
    bl = round(bw * (kit.dim(rng, 1.2, 1.35, 0.05) if elongated else kit.dim(rng, 1.05, 1.12)), 2)
    hs, st = kit.dim(rng, 0.38, 0.43), kit.dim(rng, 0.03, 0.05)
    mount = ("one piece", "pedestal", "skirt", "wall")[rng.integers(4)]
    flush = "panel" if mount == "wall" else ("tank", "tank", "high tank", "valve")[rng.integers(4)]
    top, bh = hs - st, kit.dim(rng, 0.14, 0.2)
    back = 0.0  # the wall; the bowl's rear touches it
    zc = back + bl / 2
    foot = {"one piece": True, "wall": False if rng.random() < 0.7 else None}.get(mount)
    parts = [bowl(rng, bw, bl, zc, top, bh, foot), seat(bw, bl, zc, hs, st)]
    if mount == "pedestal":
        ph = top - bh + 0.01
        parts.append(kit.oval_cylinder("pedestal", [0.0, ph / 2, zc - bl * 0.08], round(bw * 0.3, 3),
                                       round(bl * 0.35, 3), ph))
    elif mount == "skirt":
        sh = top - bh + 0.01  # a square skirt up to the bowl's underside
        parts.append(kit.box("pedestal", [0.0, sh / 2, zc - 0.02], [bw * 0.85, sh, bl * 0.8],
                             bevel=kit.dim(rng, 0.05, 0.2, 0.05)))
    if flush == "panel":
        ph, pd, pw = kit.dim(rng, 0.95, 1.15), kit.dim(rng, 0.12, 0.2), kit.dim(rng, 0.45, 0.6)
        parts.append(kit.box("cistern panel", [0.0, ph / 2, back - pd / 2], [pw, ph, pd]))
        plate_y = round(ph - kit.dim(rng, 0.15, 0.25), 2)
        parts.append(kit.box("flush plate", [0.0, plate_y, back + 0.005], [0.22, 0.15, 0.01]))
        button = kit.box("flush button", [-0.05, plate_y, back + 0.012], [0.08, 0.11, 0.006], apply=True)
        parts.append(kit.array_line(button, 2, [0.1, 0.0, 0.0]))
    elif flush == "tank":
        parts += tank(rng, bw, back + 0.04, top - 0.02)
    elif flush == "high tank":
        parts += high_tank(rng, bw, back, top)
    else:
        parts += flush_valve(rng, back, top)
    parts += lid(rng, bw, bl, zc, hs, st)
    return NAME, parts
