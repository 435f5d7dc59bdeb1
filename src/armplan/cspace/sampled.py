"""The sampled C-space: every grid cell's centre checked by the collision world (coal) — the
brute-force ground truth, and the only method for 3-joint arms (voxel grids)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..collision.world import CollisionWorld
from ..errors import InvalidArgumentError
from .grid import CGrid

__all__ = ["sampled_cspace", "voxel_centres"]


def voxel_centres(resolution_deg: float, dof: int) -> tuple[NDArray[np.float64], ...]:
    """Cell centres per axis of the torus [-π, π)^dof at ``resolution_deg``."""
    n = int(round(360.0 / resolution_deg))
    c = np.asarray(-math.pi + (np.arange(n) + 0.5) * (2 * math.pi / n), dtype=np.float64)
    return (c,) * dof


def sampled_cspace(
    world: CollisionWorld,
    grid: CGrid | None = None,
    resolution_deg: float = 1.0,
    chunk: int = 200_000,
) -> NDArray[np.bool_]:
    """Occupancy of every cell centre: (n1, n2) for 2 joints (on ``grid``), (n, n, n) voxels
    on the torus for 3 joints. Checked in parallel batches of ``chunk``."""
    dof = world.robot.dof
    if dof == 2:
        g = grid or CGrid(resolution_deg)
        Q = g.configurations()
        shape: tuple[int, ...] = g.shape
    elif dof == 3:
        axes = voxel_centres(grid.resolution_deg if grid else resolution_deg, 3)
        Q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        shape = tuple(len(a) for a in axes)
    else:
        raise InvalidArgumentError(
            f"a sampled C-space needs a 2- or 3-joint robot, got {dof} joints"
        )
    out = (
        np.concatenate(
            [world.in_collision_batch(Q[i : i + chunk]) for i in range(0, len(Q), chunk)]
        )
        if len(Q)
        else np.zeros(0, bool)
    )
    return out.reshape(shape)
