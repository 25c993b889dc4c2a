"""The simulated-scan options shared by ``meshcoder sample --scan`` and ``meshcoder eval meshes --scan``."""

from __future__ import annotations

import argparse

from app.cli._common import InputError, positive_int


def add_scan_options(group) -> None:
    """``--scan VIEWS``, ``--elevation`` and ``--noise`` (the command adds ``--up`` and ``--normals``)."""
    group.add_argument("--scan", type=positive_int, metavar="VIEWS", help="number of viewpoints (e.g. 3)")
    group.add_argument("--elevation", type=float, default=30.0, metavar="DEG",
                       help="the views' height above the horizon in degrees (default: 30)")
    group.add_argument("--noise", type=float, default=0.005, metavar="F",
                       help="range noise, as a fraction of the bounding-box diagonal (default: 0.005)")


def scan_settings(args: argparse.Namespace):
    """The ``inference.scan.ScanSettings`` the options ask for, None without ``--scan``; InputError naming a bad
    value."""
    if args.scan is None:
        return None
    from inference.scan import ScanSettings

    try:
        return ScanSettings(views=args.scan, elevation_deg=args.elevation, noise=args.noise, up=args.up,
                            keep_normals=args.normals)
    except ValueError as exc:
        raise InputError(str(exc)) from None


def scan_words(args: argparse.Namespace) -> list[str]:
    """The scan options as command-line words (none without ``--scan``)."""
    if args.scan is None:
        return []
    return ["--scan", str(args.scan), "--elevation", f"{args.elevation:g}", "--noise", f"{args.noise:g}"]
