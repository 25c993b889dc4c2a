"""The point network: per-point semantic logits and offsets to the part centre, and the object's category.

Context comes from pooling point features into axis-aligned voxel grids of falling resolution (max per cell)
and handing each point its cell's feature back, then a global max. Every step costs O(points x channels), no
neighbour search, so training and inference are cheap on a CPU. Points are expected in the working frame
(centred, longest side 1), i.e. inside [-0.5, 0.5]^3; points outside are clamped into the border cells.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import torch
from torch import nn


@dataclass(frozen=True)
class NetConfig:
    n_labels: int
    n_categories: int
    width: int = 64
    grids: tuple[int, ...] = field(default=(16, 8, 4))

    def to_dict(self) -> dict:
        return {**asdict(self), "grids": list(self.grids)}

    @classmethod
    def from_dict(cls, values: dict) -> NetConfig:
        return cls(**{**values, "grids": tuple(values["grids"])})


def mlp(*sizes: int, last_plain: bool = True) -> nn.Sequential:
    mods: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        mods.append(nn.Linear(a, b))
        if i < len(sizes) - 2 or not last_plain:
            mods += [nn.LayerNorm(b), nn.ReLU()]
    return nn.Sequential(*mods)


def cell_index(points: torch.Tensor, grid: int) -> torch.Tensor:
    """(B, N) flat cell index (batch offset included) of each point in a grid^3 over [-0.5, 0.5]^3."""
    ijk = ((points + 0.5) * grid).floor().long().clamp(0, grid - 1)
    flat = (ijk[..., 0] * grid + ijk[..., 1]) * grid + ijk[..., 2]
    return flat + torch.arange(points.shape[0], device=points.device).unsqueeze(1) * grid ** 3


def grid_pool(features: torch.Tensor, cells: torch.Tensor, n_cells: int) -> torch.Tensor:
    """Each point's feature replaced by the max over the points sharing its cell: (B, N, C) -> (B, N, C)."""
    b, n, c = features.shape
    flat = features.reshape(b * n, c)
    index = cells.reshape(b * n, 1).expand(-1, c)
    pooled = flat.new_full((n_cells, c), -1e4).scatter_reduce(0, index, flat, reduce="amax", include_self=True)
    return pooled.gather(0, index).reshape(b, n, c)


class SegNet(nn.Module):
    """(B, N, 3) points + (B, N, 3) normals -> semantic logits (B, N, L), offsets (B, N, 3), category (B, K)."""

    def __init__(self, config: NetConfig) -> None:
        super().__init__()
        self.config = config
        w = config.width
        self.embed = mlp(6, w, w, last_plain=False)
        self.stages = nn.ModuleList(mlp(2 * w + 3, w, w, last_plain=False) for _ in config.grids)
        local = w * (len(config.grids) + 1)
        self.glob = mlp(local, 2 * w)
        self.point_head = mlp(local + 2 * w, 2 * w, config.n_labels + 3)
        self.category_head = mlp(2 * w, 2 * w, config.n_categories)

    def forward(self, points: torch.Tensor,
                normals: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        f = self.embed(torch.cat([points, normals], dim=-1))
        feats = [f]
        b = points.shape[0]
        for grid, stage in zip(self.config.grids, self.stages, strict=True):
            pooled = grid_pool(f, cell_index(points, grid), b * grid ** 3)
            centre = ((points + 0.5) * grid).floor().clamp(0, grid - 1)
            local_pos = (points + 0.5) * grid - centre - 0.5  # position inside the cell, in [-0.5, 0.5]
            f = stage(torch.cat([f, pooled, local_pos], dim=-1))
            feats.append(f)
        local = torch.cat(feats, dim=-1)
        g = self.glob(local).amax(dim=1)
        out = self.point_head(torch.cat([local, g.unsqueeze(1).expand(-1, local.shape[1], -1)], dim=-1))
        return out[..., :-3], out[..., -3:], self.category_head(g)
