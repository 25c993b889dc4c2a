"""``meshcoder reconstruct --ray ADDRESS``: many inputs reconstructed on Ray actors, each with its own warm pool.

Inputs are read here and sent as points, so the cluster's machines need not share this file system; each
result comes back whole (its code, parts and figures) and is written here as the local loop writes it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from app.cli._common import InputError
from inference.ray_cluster import ActorPool, RayError


class ReconstructWorker:
    """Runs the engine on a pool of ``workers`` Blender workers of its own with fixed ``options``."""

    def __init__(self, workers: int, options: dict) -> None:
        from inference.reconstruct.pools import make_pool

        self.pool = make_pool(workers)
        self.options = options

    def run(self, item: tuple) -> object:
        """The Reconstruction of (points, normals, part_ids), or the ReconstructionError it raised."""
        from inference.reconstruct import ReconstructionError, reconstruct

        points, normals, part_ids = item
        try:
            return reconstruct(points, normals, pool=self.pool, part_ids=part_ids, **self.options)
        except ReconstructionError as exc:
            return exc

    def close(self) -> None:
        self.pool.close()


def reconstruct_on_ray(paths: Sequence[Path], address: str, actors: int, seed: int, **options) -> list:
    """The Reconstruction of every input in ``paths`` (in their order), computed on ``actors`` Ray actors of one
    Blender worker each; InputError for an unreadable input, an input the engine refuses or an unreachable cluster."""
    from inference.loading import load_input
    from inference.pointcloud import PointCloudError

    def items():
        for path in paths:
            try:
                loaded = load_input(path, seed=seed)
            except (PointCloudError, ValueError) as exc:
                raise InputError(str(exc)) from None
            yield loaded.points, loaded.normals, loaded.part_ids

    try:
        pool = ActorPool(address, actors, ReconstructWorker, {"workers": 1, "options": {"seed": seed, **options}})
    except RayError as exc:
        raise InputError(f"reconstruct: {exc}") from None
    results: list = [None] * len(paths)
    try:
        for index, result in pool.run_unordered(items()):
            if isinstance(result, Exception):
                raise InputError(f"{paths[index]}: {result}")
            results[index] = result
    finally:
        pool.close()
    return results
