"""Jars: a cylindrical, bellied or shouldered body of revolution, or a square / hexagonal prism, with a neck,
optional screw threads, and no lid, a screw cap, a domed lid with a knob, a cork, or a swing-top lid with its
wire clamp; optional label band and side handle."""

from __future__ import annotations

import numpy as np

from inference.synthesis.codegen import L, N, P, PartCalls, call
from inference.synthesis.objects import kit
from inference.synthesis.objects.vessels import profile
from inference.synthesis.sampling import upright

NAME = "jar"
PAPER_NAME = "Jar"
BODIES = ("cylinder", "bellied", "shouldered", "square", "hexagonal")
LIDS = ("none", "screw cap", "domed", "cork", "swing top")


def thread(centre: list[float], radius: float, wire: float, pitch: float, turns: int) -> PartCalls:
    """A helical screw thread of ``turns`` about the vertical through ``centre`` (its volume centroid)."""
    helper = N("circle")
    return PartCalls("thread", [call("create_circle", name=helper, radius=L(wire), center="MEDIAN"),
                                call("create_spiral", name=N(), profile_name=helper, dif_z=L(pitch),
                                     radius=L(radius), turns=int(turns), thickness=0.0, location=P(centre),
                                     rotation=upright().tolist(), fill_caps="both")])


def _body(rng: np.random.Generator, kind: str, r: float, h: float, neck: float) -> PartCalls:
    t = rng.uniform(0.003, 0.006)
    if kind in ("square", "hexagonal"):
        section = "square" if kind == "square" else "polygon"
        return kit.rod("body", [[0.0, 0.0, 0.0], [0.0, h, 0.0]], r * (0.9 if kind == "square" else 1.0), section,
                       sides=6)
    if kind == "cylinder":
        pts = [[0.0, 0.0], [r, 0.0], [r, h * 0.92], [neck, h]]
    elif kind == "bellied":
        pts = [[0.0, 0.0], [r * 0.75, 0.0], [r, h * 0.45], [neck, h]]
    else:
        pts = [[0.0, 0.0], [r, 0.0], [r, h * 0.7], [neck * 1.05, h * 0.9], [neck, h]]
    outline, codes = profile(pts, 2)
    return kit.revolve("body", [0.0, 0.0, 0.0], outline, codes, t)


def generate(rng: np.random.Generator) -> tuple[str, list[PartCalls]]:
    body = BODIES[rng.choice(len(BODIES), p=[0.25, 0.25, 0.25, 0.125, 0.125])]
    lid = LIDS[rng.integers(len(LIDS))]
    r, h = rng.uniform(0.035, 0.08), rng.uniform(0.07, 0.2)
    neck = r * rng.uniform(0.55, 0.9)
    neck_h = rng.uniform(0.01, 0.025)
    parts = [_body(rng, body, r, h, neck)]
    parts.append(kit.cylinder("neck", [0.0, h + neck_h / 2 - 0.002, 0.0], neck, neck_h + 0.004))
    top = h + neck_h
    if lid in ("none", "screw cap") and rng.random() < 0.8:
        turns = int(rng.integers(2, 4))
        parts.append(thread([0.0, h + neck_h * 0.5, 0.0], neck, neck_h * 0.08, neck_h * 0.6 / turns, turns))
    if lid == "none" and rng.random() < 0.5:
        parts.append(kit.ring("rim", [0.0, top, 0.0], neck * 0.97, rng.uniform(0.002, 0.004)))
    elif lid == "screw cap":
        cap_h = neck_h * rng.uniform(1.1, 1.5)
        parts.append(kit.cylinder("lid", [0.0, h + cap_h / 2, 0.0], neck * 1.1, cap_h))
    elif lid == "domed":
        dome_r, dome_h = neck * 1.12, neck * rng.uniform(0.3, 0.6)
        outline, codes = profile([[0.0, dome_h], [dome_r * 0.6, dome_h * 0.8], [dome_r, 0.0]], 1)
        parts.append(kit.revolve("lid", [0.0, top, 0.0], outline, codes, 0.004))
        knob_r = neck * rng.uniform(0.15, 0.25)
        if rng.random() < 0.5:
            parts.append(kit.sphere("knob", [0.0, top + dome_h + knob_r * 0.8, 0.0], [knob_r] * 3))
        else:
            parts.append(kit.cylinder("knob", [0.0, top + dome_h + knob_r / 2, 0.0], knob_r, knob_r * 1.2))
    elif lid == "cork":
        cork_h = neck * rng.uniform(0.5, 0.9)
        parts.append(kit.rod("lid", [[0.0, top - cork_h * 0.6, 0.0], [0.0, top + cork_h * 0.4, 0.0]], neck * 0.9,
                             radii=[0.9, 1.15]))
    elif lid == "swing top":
        t = 0.01
        parts.append(kit.cylinder("lid", [0.0, top + t / 2, 0.0], neck * 1.05, t))
        wire = rng.uniform(0.0012, 0.002)
        for sx in (-1, 1):
            parts.append(kit.rod("clamp", [[sx * neck * 1.15, h - neck_h, 0.0], [sx * neck * 1.15, top + t, 0.0],
                                           [0.0, top + t * 1.6, 0.0]], wire, smooth=True))
    if body not in ("square", "hexagonal") and rng.random() < 0.35:
        band = h * rng.uniform(0.3, 0.5)
        rb = r * (1.0 if body in ("cylinder", "shouldered") else 0.98) + 0.001
        parts.append(kit.revolve("label", [0.0, h * 0.15, 0.0], np.array([[rb, 0.0, 0.0], [rb, band, 0.0]]),
                                 [1, 1, 1, 1], 0.001))
    elif body in ("cylinder", "shouldered") and rng.random() < 0.3:
        mid = h * 0.5
        parts.append(kit.arc_rod("handle", [r - 0.003, mid + h * 0.25, 0.0], [r + h * 0.2, mid, 0.0],
                                 [r - 0.003, mid - h * 0.25, 0.0], rng.uniform(0.005, 0.008)))
    return NAME, parts
