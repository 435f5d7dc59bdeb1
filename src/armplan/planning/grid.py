"""An explicit, conservative C-space grid to plan on: a cell is free only if no configuration
in it (closed) collides.

A configuration within half a cell of a cell's centre on every joint moves every robot point by
at most ``δ = Σ_j R_j · cell_j / 2`` from where it is at the centre (the sweep bound of
:mod:`armplan.planning.space`). So the cell is free if the robot grown by δ is free at the
centre: checked with a security margin of δ (stick links of the planar arm: capsules of
radius r + δ, for the analytic method). The planar
2R arm's grid is the thesis's analytic C-space (:func:`armplan.cspace.build_cspace`, its thick-
link method exact for capsules) on :func:`~armplan.cspace.scene_cspace.cspace_grid`; other
robots of 2 or 3 joints (the point robot, the 3R arm) check every centre with coal. Joints that
span the whole turn wrap. A path through free cells — centre to neighbouring centre, a
straight joint-space segment inside the union of the two closed cells — is therefore
collision-free in the continuous space; planners re-validate it anyway.
"""

from __future__ import annotations

import math
import time
import weakref
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..collision import CollisionWorld
from ..collision.scene import PLANAR, Scene
from ..errors import InvalidArgumentError
from .space import JointSpace, sweep_radii

__all__ = ["PlanningGrid", "conservative_grid"]

TWO_PI = 2.0 * math.pi
_CACHE: weakref.WeakKeyDictionary[CollisionWorld, dict[tuple[float, float], PlanningGrid]] = (
    weakref.WeakKeyDictionary()
)


@dataclass(frozen=True, eq=False)
class PlanningGrid:
    """Cells of ``cell`` (dof,) from ``lower`` (dof,); ``blocked`` (n1, …) True where some
    configuration of the closed cell may collide; ``wrap`` per joint."""

    lower: NDArray[np.float64]
    cell: NDArray[np.float64]
    wrap: tuple[bool, ...]
    blocked: NDArray[np.bool_]
    inflation_m: float
    method: str
    time_s: float

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.blocked.shape)

    def cell_of(self, q: NDArray[np.float64]) -> tuple[int, ...]:
        """The cell holding configuration ``q`` (dof,), angles wrapped on wrapping joints."""
        idx = []
        for j, n in enumerate(self.shape):
            x = float(q[j]) - float(self.lower[j])
            if self.wrap[j]:
                x %= TWO_PI
            idx.append(min(max(int(math.floor(x / float(self.cell[j]))), 0), n - 1))
        return tuple(idx)

    def centres(self, cells: NDArray[np.intp]) -> NDArray[np.float64]:
        """Centres (k, dof) of ``cells`` (k, dof)."""
        return self.lower + (np.asarray(cells, dtype=np.float64) + 0.5) * self.cell


def conservative_grid(
    world: CollisionWorld, resolution_deg: float = 1.0, resolution_m: float | None = None
) -> PlanningGrid:
    """The conservative grid of ``world`` (2- or 3-joint robots): revolute joints in cells of at
    most ``resolution_deg``, prismatic ones of at most ``resolution_m`` [m] (default: 1/200 of
    the joint's range). Cached per world and resolution."""
    key = (float(resolution_deg), float(resolution_m or 0.0))
    cached = _CACHE.setdefault(world, {})
    if key not in cached:
        cached[key] = _build(world, *key)
    return cached[key]


def _build(world: CollisionWorld, resolution_deg: float, resolution_m: float) -> PlanningGrid:
    robot = world.robot
    if robot.dof not in (2, 3):
        raise InvalidArgumentError(
            f"grid planners need a robot of 2 or 3 joints; {robot.name!r} has {robot.dof}"
        )
    if not (math.isfinite(resolution_deg) and 0 < resolution_deg <= 90):
        raise InvalidArgumentError(f"resolution_deg must be in (0, 90], got {resolution_deg}")
    start = time.perf_counter()
    space = JointSpace(robot)
    revolute = np.array([j.kind == "revolute" for j in robot.chain.joints])
    span = space.upper - space.lower
    res = np.where(
        revolute, math.radians(resolution_deg), resolution_m if resolution_m > 0 else span / 200
    )
    shape = np.maximum(1, np.ceil(span / res - 1e-9)).astype(int)
    cell = span / shape
    delta = float(sweep_radii(robot, world.geometry) @ (cell / 2))
    if robot.name in PLANAR and robot.dof == 2 and world.link_radius is not None:
        blocked, method, lower, cell = _analytic(world, resolution_deg, delta)
    else:
        grown = world.expanded(delta)
        lower = space.lower
        axes = [lower[j] + (np.arange(shape[j]) + 0.5) * cell[j] for j in range(robot.dof)]
        centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, robot.dof)
        blocked = grown.in_collision_batch(centres).reshape(tuple(shape))
        method = "sampled"
    return PlanningGrid(
        lower=np.asarray(lower, dtype=np.float64),
        cell=np.asarray(cell, dtype=np.float64),
        wrap=tuple(bool(c) for c in space.circle),
        blocked=blocked,
        inflation_m=delta,
        method=method,
        time_s=time.perf_counter() - start,
    )


def _analytic(
    world: CollisionWorld, resolution_deg: float, delta: float
) -> tuple[NDArray[np.bool_], str, NDArray[np.float64], NDArray[np.float64]]:
    from ..cspace.scene_cspace import build_cspace

    grown = CollisionWorld(
        world.robot,
        world.obstacles,
        world.frames,
        link_radius=(world.link_radius or 0.0) + delta,
        allowed=world.allowed,
        on_fixed_collision=world.on_fixed_collision,
    )
    scene = Scene(
        world.robot, grown, world.obstacles, world.frames, grown.link_radius, "<planning grid>"
    )
    result = build_cspace(scene, "analytic", resolution_deg, grown)
    return result.occupied, "analytic", result.grid.origin, result.grid.cell_size()
