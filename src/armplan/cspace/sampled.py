"""The sampled C-space: every grid cell's centre checked by the collision world (coal) — the
brute-force ground truth, and the only method for 3-joint arms (voxel grids).

A C-obstacle of measure zero — a point obstacle with zero-thickness links gives a curve — holds
no cell centre, so centre sampling sees nothing of it. :func:`touched_cells` is the ground truth
for those: every cell whose closure holds a colliding configuration (the supercover), found on
the cells' edges by minimising coal's distance along them."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize_scalar

from ..collision.obstacles import Point
from ..collision.world import CollisionWorld
from ..errors import InvalidArgumentError
from .grid import CGrid

__all__ = ["sampled_cspace", "touched_cells", "voxel_centres"]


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


def _rates(world: CollisionWorld) -> NDArray[np.float64]:
    """(2, pairs): how fast [m/rad] each link–point distance can change with each joint of a
    2-joint arm among point obstacles. Joint 1 turns the whole arm about the base, so relative
    to the arm a point p moves at |p| (its distance from the axis); joint 2 turns link 2 about
    the elbow, where p moves at most at |p| + |elbow|, and leaves link 1 where it is."""
    robot = world.robot
    elbow = float(np.linalg.norm(robot.chain.joints[1].placement_translation))
    geometry = world.geometry
    rates = np.zeros((2, len(geometry.collisionPairs)))
    for k, pair in enumerate(geometry.collisionPairs):
        link, point = geometry.geometryObjects[pair.first], geometry.geometryObjects[pair.second]
        rho = float(np.linalg.norm(np.asarray(point.placement.translation)[:2]))
        rates[0, k] = rho
        rates[1, k] = rho + elbow if link.parentJoint >= 2 else 0.0
    return rates


def touched_cells(
    world: CollisionWorld, grid: CGrid, tol: float = 1e-8, xatol: float = 1e-11
) -> NDArray[np.bool_]:
    """Cells (n1, n2) whose closure holds a configuration within ``tol`` [m] of a point
    obstacle, for a 2-joint stick-link arm (a world with ``link_radius``) among points: the
    supercover of their C-obstacles — curves when the links have zero thickness, which centre
    sampling misses.

    A cell is certainly free when every link–point distance at its centre exceeds what the
    cell's motions can close (rate × half-width, summed over the joints; see :func:`_rates`):
    one batched check of every centre with the links inflated by that much. In each remaining
    cell the centre is checked, then the cell's four edges (one joint moving, the other on a
    grid line): along each, the squared coal distance of each pair that could reach zero there
    is minimised by bounded Brent steps to ``xatol`` [rad] — an edge crossing the C-obstacle
    has a zero there (squared, the distance is smooth at it; pair by pair, since the smallest
    over pairs can have another link's local minimum beside the zero). A C-obstacle inside
    one cell without meeting its edges (a curve shorter than a cell) would be missed.
    """
    if (
        world.robot.dof != 2
        or world.link_radius is None
        or not all(isinstance(o, Point) for o in world.obstacles)
    ):
        raise InvalidArgumentError(
            "touched cells need a 2-joint arm with stick links (a world with link_radius) "
            "among point obstacles"
        )
    half = grid.cell_size() / 2
    rates = _rates(world)
    reach = float(np.max(rates.T @ half)) if rates.size else 0.0
    swept = CollisionWorld(
        world.robot, world.obstacles, world.frames, link_radius=world.link_radius + reach
    )
    Q = grid.configurations()
    near = swept.in_collision_batch(Q)
    touched = np.zeros(len(Q), dtype=bool)
    touched[near] = world.in_collision_batch(Q[near])
    lines = [grid.origin[k] + np.arange(grid.shape[k] + 1) * 2 * half[k] for k in (0, 1)]
    edges: dict[tuple[int, int, int], bool] = {}

    def edge_touches(axis: int, i: int, j: int) -> bool:
        """The edge where joint ``axis`` moves over its cell (i for θ1, j for θ2) and the other
        joint stays on its grid line (j or i)."""
        key = (axis, i, j)
        if key not in edges:
            cell, fixed = (i, lines[1][j]) if axis == 0 else (j, lines[0][i])
            lo, width = lines[axis][cell], lines[axis][cell + 1] - lines[axis][cell]

            def at(y: float) -> tuple[float, float]:
                return (lo + y, fixed) if axis == 0 else (fixed, lo + y)

            def f(y: float, k: int) -> float:
                # y from the edge's start: Brent's relative tolerance (√eps·|y|) stays below
                # xatol, unlike on angles near ±π
                return float(world.pair_distances(at(y))[k]) ** 2

            middle = world.pair_distances(at(width / 2))
            close = np.flatnonzero(middle <= rates[axis] * width / 2 + tol)
            edges[key] = any(
                minimize_scalar(
                    f, bounds=(0.0, width), args=(k,), method="bounded", options={"xatol": xatol}
                ).fun
                <= tol * tol
                for k in close
            )
        return edges[key]

    n2 = grid.shape[1]
    for c in np.flatnonzero(near & ~touched):
        i, j = divmod(int(c), n2)
        touched[c] = (
            edge_touches(0, i, j)
            or edge_touches(0, i, j + 1)
            or edge_touches(1, i, j)
            or edge_touches(1, i + 1, j)
        )
    return touched.reshape(grid.shape)
