"""Dishwashers: built-in (controls on the door's top edge), freestanding (worktop, front control panel with knob,
buttons and display), open (door let down flat, upper and lower wire racks pulled out with tines, a spray arm and
a cutlery basket), two-drawer, and compact countertop models (glass window, side controls, feet); handles are
bars, pockets or a full-width rail."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import appliance, hardware, kit
from inference.synthesis.sampling import axis_angle

NAME = "dishwasher"
PAPER_NAME = "Dishwasher"
Z = [0.0, 0.0, 1.0]


def _handle(rng: np.random.Generator, x: float, y: float, z: float, w: float) -> list[PartCalls]:
    style = rng.integers(3)
    if style == 0:
        return hardware.bar_pull(rng, [x, y, z], w * rng.uniform(0.3, 0.7), vertical=False)
    if style == 1:
        return [kit.box("handle", [x, y, z + 0.004], [w * rng.uniform(0.2, 0.35), 0.03, 0.008], bevel=0.3)]
    return [kit.cylinder("handle", [x, y, z + 0.03], 0.012, w * 0.9, axis=[1.0, 0.0, 0.0]),
            kit.box("handle mount", [x - w * 0.43, y, z + 0.015], [0.02, 0.02, 0.03]),
            kit.box("handle mount", [x + w * 0.43, y, z + 0.015], [0.02, 0.02, 0.03])]


def _controls(rng: np.random.Generator, y: float, z: float, w: float, h: float) -> list[PartCalls]:
    """A control strip facing +z: a row of buttons, and a knob and a display or not."""
    parts = [kit.box("control panel", [0.0, y, z + 0.01], [w, h, 0.02])]
    n = int(rng.integers(3, 9))
    parts.append(appliance.button_pad([w * 0.15, y, z + 0.022], n, 1, [0.03, 0.0], [0.02, h * 0.35, 0.006]))
    if rng.random() < 0.6:
        parts.append(kit.cylinder("knob", [-w * 0.3, y, z + 0.03], h * 0.3, 0.025, axis=Z))
    if rng.random() < 0.6:
        parts.append(kit.box("display", [-w * 0.05, y, z + 0.021], [0.08, h * 0.4, 0.004]))
    return parts


def _rack(rng: np.random.Generator, y: float, z: float, w: float, d: float, tines: bool) -> list[PartCalls]:
    parts = appliance.wire_rack(rng, [0.0, y, z], w, d)
    side = rng.uniform(0.08, 0.15)
    for s in (-1, 1):  # the basket's side walls: a row of upright wires along each side
        n = int(rng.integers(6, 14))
        pitch = d / n
        wire = kit.cylinder("rack", [s * (w / 2 - 0.005), y + side / 2, z - d / 2 + pitch / 2], 0.003, side,
                            apply=True)
        parts.append(kit.array_line(wire, n, [0.0, 0.0, pitch]))
    if tines:
        rows, cols = int(rng.integers(2, 4)), int(rng.integers(6, 14))
        tine = kit.cylinder("tine", [-w / 2 + w / (cols + 1), y + side * 0.6, z - d / 2 + d / (rows + 1)], 0.0025,
                            side * 1.2, apply=True)
        parts.append(kit.array_grid(tine, (cols, rows), ([w / (cols + 1), 0.0, 0.0], [0.0, 0.0, d / (rows + 1)])))
    return parts


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("built-in", "freestanding", "open", "drawers", "countertop")[rng.integers(5)]
    parts: list[PartCalls] = []
    if style == "countertop":
        w, h, d = rng.uniform(0.42, 0.55), rng.uniform(0.42, 0.5), rng.uniform(0.42, 0.5)
        foot = 0.02
        parts += appliance.feet(rng, w, d, foot)
        parts.append(kit.box("body", [0.0, foot + h / 2, 0.0], [w, h, d], bevel=rng.uniform(0.0, 0.05)))
        dw = w * rng.uniform(0.7, 0.8)
        dx = -w / 2 + dw / 2
        door = kit.box("door", [dx, foot + h / 2, d / 2 + 0.015], [dw, h - 0.02, 0.03])
        kit.cut(door, kit.box("opening", [dx, foot + h * 0.55, d / 2 + 0.015], [dw * 0.7, h * 0.5, 0.1]))
        parts += [door, kit.box("window", [dx, foot + h * 0.55, d / 2 + 0.015], [dw * 0.7, h * 0.5, 0.006])]
        parts.append(kit.box("control panel", [dx + dw / 2 + (w - dw) / 2, foot + h / 2, d / 2 + 0.01],
                             [w - dw - 0.01, h - 0.02, 0.02]))
        parts.append(appliance.button_pad([w / 2 - (w - dw) / 2, foot + h * 0.5, d / 2 + 0.022], 1,
                                          int(rng.integers(3, 7)), [0.0, 0.035], [0.03, 0.02, 0.006]))
        parts.append(kit.box("handle", [dx, foot + h - 0.06, d / 2 + 0.035], [dw * 0.5, 0.02, 0.015], bevel=0.3))
        return NAME, parts
    w, h, d = rng.choice([0.45, 0.6]) + rng.uniform(-0.01, 0.01), rng.uniform(0.8, 0.87), rng.uniform(0.55, 0.62)
    kick = rng.uniform(0.08, 0.14)
    parts.append(kit.box("toe kick", [0.0, kick / 2, -0.03], [w - 0.02, kick, d - 0.06]))
    front = d / 2
    top = 0.0
    if style == "freestanding":
        top = rng.uniform(0.02, 0.04)
        parts.append(kit.box("worktop", [0.0, h - top / 2, 0.01], [w + 0.01, top, d + 0.02], bevel=0.1))
    body_h = h - kick - top
    body_y = kick + body_h / 2
    if style == "open":
        wall = rng.uniform(0.02, 0.035)
        parts.append(appliance.shell("tub", [0.0, body_y, 0.0], [w, body_h, d], wall))
        door_t = rng.uniform(0.04, 0.06)
        parts.append(kit.box("door", [0.0, kick + door_t / 2, front + body_h / 2], [w, door_t, body_h]))
        inner_w, inner_d = w - 2 * wall - 0.02, d - wall - 0.04
        pull = inner_d * rng.uniform(0.2, 0.6)  # the lower rack is drawn out onto the door
        parts += _rack(rng, kick + wall + 0.05, pull, inner_w, inner_d, tines=True)
        if rng.random() < 0.7:
            upper_pull = inner_d * rng.uniform(0.0, 0.4)
            parts += _rack(rng, kick + body_h * 0.58, upper_pull, inner_w, inner_d, tines=rng.random() < 0.5)
        arm = kit.box("spray arm", [0.0, kick + wall + 0.025, -0.02], [inner_w * 0.8, 0.012, 0.03],
                      rotation=axis_angle([0.0, 1.0, 0.0], rng.uniform(0.0, np.pi)))
        parts.append(arm)
        if rng.random() < 0.6:
            bw = inner_w * 0.25
            basket = [inner_w / 2 - bw / 2, kick + wall + 0.12, pull + inner_d / 4]
            parts.append(appliance.shell("cutlery basket", basket, [bw, 0.14, inner_d * 0.3], 0.005))
        parts.append(kit.box("control panel", [0.0, kick + body_h - 0.03, front - 0.01], [w, 0.06, 0.02]))
        return NAME, parts
    parts.append(kit.box("body", [0.0, body_y, -0.01], [w, body_h, d - 0.02]))
    if style == "drawers":
        panel = rng.uniform(0.06, 0.1)
        parts += _controls(rng, kick + body_h - panel / 2, front, w, panel)
        n = 2
        dh = (body_h - panel) / n
        for k in range(n):
            y = kick + dh * (k + 0.5)
            parts.append(kit.box("drawer", [0.0, y, front + 0.015], [w - 0.004, dh - 0.006, 0.03]))
            parts += _handle(rng, 0.0, y + dh * 0.3, front + 0.03, w)
        return NAME, parts
    if style == "freestanding":
        panel = rng.uniform(0.08, 0.12)
        parts += _controls(rng, kick + body_h - panel / 2, front, w, panel)
        door_h = body_h - panel
        parts.append(kit.box("door", [0.0, kick + door_h / 2, front + 0.02], [w - 0.004, door_h - 0.004, 0.04]))
        parts += _handle(rng, 0.0, kick + door_h - 0.07, front + 0.04, w)
        return NAME, parts
    # built-in: a full-height door with the controls on its top edge
    parts.append(kit.box("door", [0.0, body_y, front + 0.02], [w - 0.004, body_h - 0.004, 0.04]))
    strip = kit.box("control panel", [0.0, kick + body_h + 0.004, front + 0.02], [w - 0.04, 0.008, 0.035])
    parts.append(strip)
    n = int(rng.integers(4, 10))
    parts.append(kit.array_line(kit.box("button", [-w * 0.4 + 0.02, kick + body_h + 0.01, front + 0.02],
                                        [0.018, 0.006, 0.015], apply=True), n, [w * 0.6 / n, 0.0, 0.0]))
    parts += _handle(rng, 0.0, kick + body_h - rng.uniform(0.05, 0.1), front + 0.04, w)
    return NAME, parts
