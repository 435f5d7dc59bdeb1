"""Grid search on the explicit C-space as OMPL planners: ``astar``, ``ucs``, ``bfs``, ``greedy``.

Each is an ``ob.Planner`` subclass, so it runs through ``SimpleSetup`` and
``ompl.tools.Benchmark`` like OMPL's own (and shows as ``geometric_astar`` in a benchmark
database). It searches the conservative grid of :func:`armplan.planning.conservative_grid`
(built once per world and resolution, then cached), from the start's cell to the goal's — or,
where the conservative grid blocks that cell, from the nearest free neighbouring cell the start
reaches by a free motion — and returns start → the centres of the cells → goal. The two end
segments are checked with the problem's motion validator; ``plan`` re-validates the whole path.
Parameters: ``resolution_deg`` (revolute joints, default 1°), ``resolution_m`` (prismatic
joints, default 1/200 of the range). ``expanded`` holds the expanded cells of the last query.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from armplan.collision import CollisionWorld
from armplan.errors import InvalidArgumentError
from armplan.planning.grid import PlanningGrid, conservative_grid
from armplan.planning.registry import register_planner
from armplan.planning.space import JointSpace

from .grid_search import GRID_METHODS, compile_kernels, grid_search
from .inputs import start_and_goal

__all__ = ["GridPlanner"]

PARAMETERS = ("resolution_deg", "resolution_m")


class GridPlanner(ob.Planner):
    """``method`` (one of :data:`~armplan.planners.grid_search.GRID_METHODS`) on the
    conservative grid of ``world``."""

    def __init__(
        self,
        si: ob.SpaceInformation,
        world: CollisionWorld,
        method: str = "astar",
        resolution_deg: float = 1.0,
        resolution_m: float | None = None,
    ) -> None:
        super().__init__(si, method)
        self.world, self.method = world, method
        self.resolution_deg, self.resolution_m = float(resolution_deg), resolution_m
        self.space = JointSpace(world.robot)
        self.expanded = np.zeros((0, world.robot.dof), dtype=np.intp)
        compile_kernels()

    def solve(self, ptc: ob.PlannerTerminationCondition) -> ob.PlannerStatus:
        self.expanded = np.zeros((0, self.world.robot.dof), dtype=np.intp)
        q0, q1 = start_and_goal(self, self.space)
        grid = conservative_grid(self.world, self.resolution_deg, self.resolution_m)
        if ptc():  # building the grid (first query only) used up the time
            return ob.PlannerStatus(ob.PlannerStatus.TIMEOUT)
        si = self.getSpaceInformation()
        c0, c1 = self._entry(grid, q0, si), self._entry(grid, q1, si)
        if c0 is None or c1 is None:
            return ob.PlannerStatus(ob.PlannerStatus.INFEASIBLE)
        found = grid_search(
            grid.blocked, c0, c1, method=self.method, wrap=grid.wrap, spacing=grid.cell
        )
        self.expanded = found.expanded
        if not found.solved:
            return ob.PlannerStatus(ob.PlannerStatus.INFEASIBLE)
        waypoints = [q0, *grid.centres(found.path), q1]
        path = og.PathGeometric(si)
        states = [self.space.new_state(q) for q in waypoints]
        for state in states:
            path.append(state)
        self.getProblemDefinition().addSolutionPath(path, False, 0.0, self.getName())
        return ob.PlannerStatus(ob.PlannerStatus.EXACT_SOLUTION)

    def _entry(
        self, grid: PlanningGrid, q: np.ndarray, si: ob.SpaceInformation
    ) -> tuple[int, ...] | None:
        """The free cell the search starts (or ends) at for configuration ``q``: its own cell
        if free, else the nearest free neighbouring cell whose centre ``q`` reaches by a free
        motion (checked by the problem's motion validator); None if there is none. Either way
        ``q`` → centre is checked, since ``q`` need not be its cell's centre."""
        own = grid.cell_of(q)
        candidates = [own] if not grid.blocked[own] else []
        if not candidates:
            offsets = itertools.product((-1, 0, 1), repeat=len(own))
            near = []
            for off in offsets:
                cell = tuple(
                    (c + o) % n if w else c + o
                    for c, o, n, w in zip(own, off, grid.shape, grid.wrap, strict=True)
                )
                inside = all(0 <= c < n for c, n in zip(cell, grid.shape, strict=True))
                if inside and not grid.blocked[cell]:
                    centre = grid.centres(np.array([cell]))[0]
                    gap = float(np.linalg.norm(self.space.difference(q, centre)))
                    near.append((gap, cell))
            candidates = [cell for _, cell in sorted(near)]
        state = self.space.new_state(q)
        for cell in candidates:
            if si.checkMotion(state, self.space.new_state(grid.centres(np.array([cell]))[0])):
                return cell
        return None

    def exploration(self) -> dict[str, np.ndarray]:
        """The expanded cells of the last query as configurations (their centres)."""
        if not len(self.expanded):
            return {"expanded": np.zeros((0, self.world.robot.dof))}
        grid = conservative_grid(self.world, self.resolution_deg, self.resolution_m)
        return {"expanded": grid.centres(self.expanded)}

    @property
    def explored_count(self) -> int:
        """Cells the last query expanded."""
        return len(self.expanded)

    def clear(self) -> None:
        super().clear()
        self.expanded = np.zeros((0, self.world.robot.dof), dtype=np.intp)


def _factory(method: str):
    def make(si: ob.SpaceInformation, world: CollisionWorld, params: dict[str, Any]) -> GridPlanner:
        unknown = sorted(set(params) - set(PARAMETERS))
        if unknown:
            raise InvalidArgumentError(
                f"{method} has no parameter(s) {unknown}; parameters: {', '.join(PARAMETERS)}"
            )
        values = {}
        for key, value in params.items():
            try:
                values[key] = float(value)
            except (TypeError, ValueError):
                raise InvalidArgumentError(
                    f"{method} parameter {key}={value!r}: expected a number"
                ) from None
        if "resolution_m" in values and world.robot.revolute.all():
            raise InvalidArgumentError(
                f"{method} parameter resolution_m sizes prismatic joints' cells; "
                f"{world.robot.name!r} has none (use resolution_deg)"
            )
        return GridPlanner(si, world, method, **values)

    return make


def _supports(world: CollisionWorld) -> str | None:
    if world.robot.dof in (2, 3):
        return None
    return (
        f"grid planners need a robot of 2 or 3 joints; {world.robot.name!r} has {world.robot.dof}"
    )


for _method in GRID_METHODS:
    register_planner(_method, _factory(_method), supports=_supports)
