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

import functools
import math
import time
import weakref
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._checks import frozen
from ..angles import TWO_PI
from ..collision import CollisionWorld
from ..collision.scene import PLANAR, Scene
from ..errors import InvalidArgumentError
from .space import JointSpace, sweep_radii

__all__ = ["PlanningGrid", "conservative_grid"]

CLEARANCE_CAP = 64  # [cells] farther clearances are stored as this
MAX_CELLS = 4_000_000  # a 3-joint grid of 1.6° cells; ~50 s of collision checks here
_CACHE: weakref.WeakKeyDictionary[
    CollisionWorld, dict[tuple[float, float | None], PlanningGrid]
] = weakref.WeakKeyDictionary()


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

    @functools.cached_property
    def clearance(self) -> NDArray[np.int32]:
        """Per cell, the chessboard distance in cells to the nearest blocked cell, across the
        seam of wrapping joints (0 on a blocked cell; a cell of clearance c has every cell up
        to c − 1 away on all joints free), at most :data:`CLEARANCE_CAP`. What grid lookups
        use to skip free space (:func:`~armplan.planning.grid_checks.segment_free`); by
        ``scipy.ndimage.distance_transform_cdt`` on the grid padded across the seams."""
        free = ~self.blocked
        if free.all():
            return np.full(self.shape, CLEARANCE_CAP, dtype=np.int32)
        pad = [(CLEARANCE_CAP, CLEARANCE_CAP) if w else (0, 0) for w in self.wrap]
        padded = np.pad(free, pad, mode="wrap")
        inside = tuple(slice(lo, lo + n) for (lo, _), n in zip(pad, self.shape, strict=True))
        from scipy import ndimage  # here: scipy.ndimage costs every command ~0.2 s

        distance = ndimage.distance_transform_cdt(padded, metric="chessboard")[inside]
        out = np.minimum(distance, CLEARANCE_CAP).astype(np.int32)
        out.setflags(write=False)
        return out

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
    most ``resolution_deg``, prismatic ones of at most ``resolution_m`` [m] (None: 1/200 of
    the joint's range). Cached per world and resolution; at most :data:`MAX_CELLS` cells.

    Raises:
        InvalidArgumentError: a robot of another size, a resolution out of range, too many
            cells (the message gives the count and a resolution that fits).
    """
    if not (math.isfinite(resolution_deg) and 0 < resolution_deg <= 90):
        raise InvalidArgumentError(f"resolution_deg must be in (0, 90], got {resolution_deg}")
    if resolution_m is not None and not (math.isfinite(resolution_m) and resolution_m > 0):
        raise InvalidArgumentError(f"resolution_m must be > 0 m (or None), got {resolution_m}")
    key = (float(resolution_deg), None if resolution_m is None else float(resolution_m))
    cached = _CACHE.setdefault(world, {})
    if key not in cached:
        cached[key] = _build(world, resolution_deg, resolution_m)
    return cached[key]


def _build(
    world: CollisionWorld, resolution_deg: float, resolution_m: float | None
) -> PlanningGrid:
    robot = world.robot
    if robot.dof not in (2, 3):
        raise InvalidArgumentError(
            f"grid planners need a robot of 2 or 3 joints; {robot.name!r} has {robot.dof}"
        )
    start = time.perf_counter()
    space = JointSpace(robot)
    span = space.upper - space.lower
    res = np.where(
        robot.revolute,
        math.radians(resolution_deg),
        span / 200 if resolution_m is None else resolution_m,
    )
    shape = np.maximum(1, np.ceil(span / res - 1e-9)).astype(int)
    cells = int(np.prod(shape))
    if cells > MAX_CELLS:
        fit = resolution_deg * (cells / MAX_CELLS) ** (1 / robot.dof)
        raise InvalidArgumentError(
            f"a grid of {cells:,} cells {tuple(shape.tolist())} is more than {MAX_CELLS:,}; "
            f"use resolution_deg >= {fit:.3g} (or a coarser resolution_m)"
        )
    radii = sweep_radii(robot, world.geometry)
    if robot.name in PLANAR and robot.dof == 2 and world.link_radius is not None:
        blocked, lower, cell, delta = _analytic(world, resolution_deg, radii)
        method = "analytic"
    else:
        lower, cell = space.lower, span / shape
        delta = float(radii @ (cell / 2))
        axes = [lower[j] + (np.arange(shape[j]) + 0.5) * cell[j] for j in range(robot.dof)]
        centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, robot.dof)
        blocked = world.expanded(delta).in_collision_batch(centres).reshape(tuple(shape))
        method = "sampled"
    blocked = np.array(blocked, dtype=bool)
    blocked.setflags(write=False)
    return PlanningGrid(
        lower=frozen(lower),
        cell=frozen(cell),
        wrap=tuple(bool(c) for c in space.circle),
        blocked=blocked,
        inflation_m=delta,
        method=method,
        time_s=time.perf_counter() - start,
    )


def _analytic(
    world: CollisionWorld, resolution_deg: float, radii: NDArray[np.float64]
) -> tuple[NDArray[np.bool_], NDArray[np.float64], NDArray[np.float64], float]:
    """The 2R arm's grid from the analytic C-space of its links grown by δ (plus the world's
    margin) on :func:`cspace_grid`'s cells; δ from those very cells."""
    from ..cspace.scene_cspace import build_cspace, cspace_grid

    grid = cspace_grid(world.robot, resolution_deg)
    cell = grid.cell_size()
    delta = float(radii @ (cell / 2))
    radius = (world.link_radius or 0.0) + world.margin + delta
    grown = CollisionWorld(
        world.robot,
        world.obstacles,
        world.frames,
        link_radius=radius,
        allowed=world.allowed,
        on_fixed_collision=world.on_fixed_collision,
    )
    scene = Scene(world.robot, grown, world.obstacles, world.frames, radius, "<planning grid>")
    result = build_cspace(scene, "analytic", resolution_deg, grown)
    return result.occupied, grid.origin, cell, delta
