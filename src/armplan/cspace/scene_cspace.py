"""C-spaces of scenes: pick the method, time the construction, compare methods."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..collision.obstacles import Obstacle, Point
from ..collision.scene import Scene
from ..collision.world import CollisionWorld
from ..errors import InvalidArgumentError
from ..robot.model import Robot
from .analytic import build_analytic
from .grid import CGrid
from .sampled import sampled_cspace, touched_cells
from .thick import grow_obstacles

__all__ = [
    "METHODS",
    "CSpaceResult",
    "Reference",
    "build_cspace",
    "cspace_grid",
    "iou",
    "planar_lengths",
    "reference_cspace",
]

METHODS = ("analytic", "sampled")


@dataclass(frozen=True)
class CSpaceResult:
    """An occupancy grid ``[i1, i2]`` and how it was made."""

    occupied: NDArray[np.bool_]
    grid: CGrid
    method: str
    time_s: float
    checks: int

    @property
    def occupied_fraction(self) -> float:
        return float(self.occupied.mean())


def planar_lengths(robot: Robot) -> tuple[float, float]:
    """(l1, l2) [m] of a planar 2R arm built by :func:`armplan.robot.planar.planar_arm_urdf`:
    the offset of joint 2 and of the end-effector frame."""
    joints = robot.chain.joints
    if robot.dof != 2 or any(abs(j.axis[2]) != 1.0 for j in joints):
        raise InvalidArgumentError(
            f"the analytic C-space needs a planar 2R arm with z axes; "
            f"{robot.name!r} has {robot.dof} joints"
        )
    l1 = float(np.linalg.norm(joints[1].placement_translation))
    ee = robot.model.frames[robot.ee_frame_id]
    return l1, float(np.linalg.norm(np.asarray(ee.placement.translation)))


def iou(a: NDArray[np.bool_], b: NDArray[np.bool_]) -> float:
    """Intersection over union of two occupancy grids (1 when both are empty)."""
    union = np.count_nonzero(a | b)
    return 1.0 if union == 0 else np.count_nonzero(a & b) / union


def cspace_grid(robot: Robot, resolution_deg: float = 1.0) -> CGrid:
    """The torus grid when every joint's limits span the full turn (±π: angles wrap), else the
    box of the limits without wrap."""
    lower, upper = np.asarray(robot.lower, float), np.asarray(robot.upper, float)
    if robot.dof != 2 or np.all(upper - lower >= TWO_PI - 1e-9):
        return CGrid(resolution_deg)
    return CGrid(
        resolution_deg, (float(lower[0]), float(lower[1])), (float(upper[0]), float(upper[1]))
    )


def build_cspace(
    scene: Scene,
    method: str = "analytic",
    resolution_deg: float = 1.0,
    world: CollisionWorld | None = None,
) -> CSpaceResult:
    """The C-space of ``scene`` by ``method`` ("analytic": planar 2R arms; "sampled": any 2-
    or 3-joint arm) on :func:`cspace_grid`'s grid of ``resolution_deg`` (the torus, or the box
    of narrower joint limits). With thick links (the world's
    ``link_radius`` r > 0) the analytic method builds the C-space of the obstacles grown by r
    (:func:`armplan.cspace.thick.grow_obstacles`, exact for capsule links)."""
    if method not in METHODS:
        raise InvalidArgumentError(f"method {method!r} is not one of {', '.join(METHODS)}")
    world = world or scene.world
    grid = cspace_grid(scene.robot, resolution_deg)
    before = world.checks
    start = time.perf_counter()
    if method == "sampled":
        occupied = sampled_cspace(world, grid)
        checks = world.checks - before
    else:
        if world.link_radius is None:
            raise InvalidArgumentError(
                "the analytic C-space needs stick links (a scene or world with link_radius); "
                "this world checks the URDF's collision shapes: use the sampled method"
            )
        l1, l2 = planar_lengths(scene.robot)
        obstacles: Sequence[Obstacle] = scene.obstacles
        frames = dict(scene.frames)
        if world.link_radius > 0:
            obstacles = grow_obstacles(obstacles, frames, world.link_radius)
            frames = {}
        analytic = build_analytic(obstacles, l1, l2, grid, frames)
        occupied, checks = analytic.occupied, analytic.checks
    return CSpaceResult(occupied, grid, method, time.perf_counter() - start, checks)


@dataclass(frozen=True)
class Reference:
    """The ground truth the analytic C-space is scored against: the ``sampled`` C-space (cell
    centres) plus the ``touched`` cells of C-obstacles of measure zero — point obstacles with
    zero-thickness links, whose curves hold no cell centre (:func:`touched_cells`; an empty
    grid when there are none) — found in ``touched_s``."""

    sampled: CSpaceResult
    touched: NDArray[np.bool_]
    touched_s: float

    @property
    def occupied(self) -> NDArray[np.bool_]:
        return self.sampled.occupied | self.touched


def reference_cspace(
    scene: Scene,
    resolution_deg: float = 1.0,
    world: CollisionWorld | None = None,
    sampled: CSpaceResult | None = None,
) -> Reference:
    """The sampled C-space of ``scene`` (or ``sampled``, already built) and, with
    zero-thickness links, the cells its point obstacles' curves pass through (coal distances
    minimised along the cell edges)."""
    world = world or scene.world
    sampled = sampled or build_cspace(scene, "sampled", resolution_deg, world)
    points = [o for o in world.obstacles if isinstance(o, Point)]
    start = time.perf_counter()
    touched = np.zeros(sampled.grid.shape, dtype=bool)
    if points and world.link_radius == 0.0 and world.robot.dof == 2:
        only_points = CollisionWorld(world.robot, points, world.frames, link_radius=0.0)
        touched = touched_cells(only_points, sampled.grid)
    return Reference(sampled, touched, time.perf_counter() - start)
