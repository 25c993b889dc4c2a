"""Microwaves: a cabinet with an open cooking cavity, a door with a glass window (closed, or swung open on its
hinges), a control column with a display and a button grid (array) or dial knobs, a bar, pocket or push-button
door release, a glass turntable on a roller ring or none, feet, and over-the-range models with a vent grille and
an underside light."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import PartCalls
from inference.synthesis.objects import appliance, hardware, kit
from inference.synthesis.sampling import axis_angle

NAME = "microwave"
PAPER_NAME = "Microwave"
Z = np.array([0.0, 0.0, 1.0])


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    style = ("keypad", "dials", "door open", "over the range")[rng.integers(4)]
    over_range = style == "over the range"
    if over_range:
        w, h, d = rng.uniform(0.74, 0.78), rng.uniform(0.38, 0.44), rng.uniform(0.38, 0.42)
    else:
        w, h, d = rng.uniform(0.45, 0.6), rng.uniform(0.26, 0.34), rng.uniform(0.34, 0.45)
    parts: list[PartCalls] = []
    base = 0.0 if over_range else rng.uniform(0.01, 0.02)
    if base:
        parts += appliance.feet(rng, w * 0.9, d * 0.9, base)
    panel_w = w * rng.uniform(0.2, 0.28)
    wall = rng.uniform(0.02, 0.035)
    vent = rng.uniform(0.05, 0.08) if over_range else 0.0
    body = kit.box("body", [0.0, base + h / 2, 0.0], [w, h, d], bevel=rng.uniform(0.0, 0.04))
    cav_w, cav_h = w - panel_w - 2 * wall, h - 2 * wall - vent
    cav_x = -w / 2 + wall + cav_w / 2
    cav_y = base + wall + cav_h / 2
    kit.cut(body, kit.box("cavity", [cav_x, cav_y, wall], [cav_w, cav_h, d]))
    parts.append(body)
    if rng.random() < 0.7:
        tr = min(cav_w, d) * rng.uniform(0.35, 0.45)
        floor = base + wall
        parts.append(kit.ring("roller ring", [cav_x, floor + 0.006, 0.0], tr * 0.6, 0.004))
        parts.append(kit.cylinder("turntable", [cav_x, floor + 0.014, 0.0], tr, 0.006))
        parts.append(kit.cylinder("spindle", [cav_x, floor + 0.006, 0.0], 0.01, 0.012))
    front = d / 2
    door_w, door_h, door_t = w - panel_w, h - vent, rng.uniform(0.03, 0.045)
    win_w, win_h = door_w * rng.uniform(0.6, 0.75), door_h * rng.uniform(0.55, 0.7)
    opened = style == "door open"
    hinge = np.array([-w / 2, 0.0, front])
    angle = rng.uniform(0.5, 0.6) * np.pi if opened else 0.0
    turn = axis_angle([0.0, 1.0, 0.0], -angle)
    along = np.array([np.cos(angle), 0.0, np.sin(angle)])  # the door's width direction (x when closed)
    normal = np.array([-np.sin(angle), 0.0, np.cos(angle)])
    door_c = hinge + along * door_w / 2 + normal * door_t / 2 + [0.0, base + door_h / 2, 0.0]
    win_c = door_c - along * (door_w - win_w) * 0.12
    door = kit.box("door", door_c, [door_w, door_h, door_t], rotation=turn)
    kit.cut(door, kit.box("window opening", win_c, [win_w, win_h, door_t * 3], rotation=turn))
    parts += [door, kit.box("glass", win_c, [win_w + 0.01, win_h + 0.01, 0.006], rotation=turn)]
    release = ("bar", "pocket", "button")[rng.integers(3)]
    grip = door_c + along * (door_w / 2 - 0.035) + normal * door_t / 2
    if release == "bar" and not opened:
        parts += hardware.bar_pull(rng, grip, door_h * rng.uniform(0.5, 0.8), vertical=True)
    elif release == "pocket" or opened:
        parts.append(kit.box("handle", grip + normal * 0.004, [0.02, door_h * 0.5, 0.008], rotation=turn))
    px = w / 2 - panel_w / 2
    py = base + (h - vent) / 2
    parts.append(kit.box("control panel", [px, py, front + 0.005], [panel_w - 0.01, h - vent - 0.02, 0.01]))
    parts.append(kit.box("display", [px, base + (h - vent) * 0.85, front + 0.012], [panel_w * 0.7, 0.035, 0.004]))
    if style != "dials" and rng.random() < 0.8:
        cols, rows = 3, int(rng.integers(3, 6))
        pitch = min(panel_w * 0.8 / cols, 0.035)
        parts.append(appliance.button_pad([px, py - 0.01, front + 0.013], cols, rows, [pitch, pitch * 0.8],
                                          [pitch * 0.7, pitch * 0.55, 0.006]))
    else:
        knobs = int(rng.integers(1, 3))
        r = min(panel_w * 0.3, 0.03)
        for k in range(knobs):
            y = py + (0.0 if knobs == 1 else (0.5 - k) * (h - vent) * 0.4)
            parts.append(kit.cylinder("knob", [px, y, front + 0.02], r, 0.02, axis=Z))
    if release == "button":
        parts.append(kit.box("door release", [px, base + (h - vent) * 0.15, front + 0.015],
                             [panel_w * 0.6, 0.025, 0.012], bevel=0.3))
    if over_range:
        parts.append(appliance.vents(rng, [0.0, base + h - vent / 2, front + 0.002], w * 0.8, vent * 0.6,
                                     label="vent grille"))
        for s in (-1, 1):
            parts.append(kit.box("light", [s * w * 0.3, base - 0.004, d * 0.1], [0.08, 0.008, 0.08]))
    return NAME, parts
