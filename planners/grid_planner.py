"""Grid search on the explicit C-space as OMPL planners: ``astar``, ``ucs``, ``bfs``, ``greedy``.

Each is an ``ob.Planner`` subclass, so it runs through ``SimpleSetup`` and
``ompl.tools.Benchmark`` like OMPL's own (and shows as ``geometric_astar`` in a benchmark
database). It searches the conservative grid of :func:`armplan.planning.conservative_grid`
(built once per world and resolution, then cached), from the start's cell to the goal's (those
two cells are searched even when the conservative grid blocks them: the start and goal
themselves are free), and returns start → the centres of the cells between → goal. The two end
segments are checked with the problem's motion validator; ``plan`` re-validates the whole path.
Parameters: ``resolution_deg`` (revolute joints, default 1°), ``resolution_m`` (prismatic
joints, default 1/200 of the range). ``expanded`` holds the expanded cells of the last query.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from armplan.collision import CollisionWorld
from armplan.errors import InvalidArgumentError
from armplan.planning.grid import conservative_grid
from armplan.planning.registry import register_planner
from armplan.planning.space import JointSpace

from .grid_search import GRID_METHODS, grid_search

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

    def solve(self, ptc: ob.PlannerTerminationCondition) -> ob.PlannerStatus:
        inputs = self.getPlannerInputStates()
        start, goal = inputs.nextStart(), inputs.nextGoal(ptc)
        if start is None:
            return ob.PlannerStatus(ob.PlannerStatus.INVALID_START)
        if goal is None:
            return ob.PlannerStatus(ob.PlannerStatus.INVALID_GOAL)
        q0, q1 = self.space.to_array(start), self.space.to_array(goal)
        grid = conservative_grid(self.world, self.resolution_deg, self.resolution_m)
        c0, c1 = grid.cell_of(q0), grid.cell_of(q1)
        blocked = grid.blocked
        if blocked[c0] or blocked[c1]:  # copy only then: the search caches on the grid's bytes
            blocked = blocked.copy()
            blocked[c0] = blocked[c1] = False
        found = grid_search(blocked, c0, c1, method=self.method, wrap=grid.wrap, spacing=grid.cell)
        self.expanded = found.expanded
        if not found.solved:
            return ob.PlannerStatus(ob.PlannerStatus.INFEASIBLE)
        waypoints = [q0, *grid.centres(found.path[1:-1]), q1]
        si = self.getSpaceInformation()
        path = og.PathGeometric(si)
        states = [self.space.new_state(q) for q in waypoints]
        if not (si.checkMotion(states[0], states[1]) and si.checkMotion(states[-2], states[-1])):
            return ob.PlannerStatus(ob.PlannerStatus.INFEASIBLE)
        for state in states:
            path.append(state)
        self.getProblemDefinition().addSolutionPath(path, False, 0.0, self.getName())
        return ob.PlannerStatus(ob.PlannerStatus.EXACT_SOLUTION)

    def clear(self) -> None:
        super().clear()


def _factory(method: str):
    def make(si: ob.SpaceInformation, world: CollisionWorld, params: dict[str, Any]) -> GridPlanner:
        unknown = sorted(set(params) - set(PARAMETERS))
        if unknown:
            raise InvalidArgumentError(
                f"{method} has no parameter(s) {unknown}; parameters: {', '.join(PARAMETERS)}"
            )
        try:
            values = {k: float(v) for k, v in params.items()}
        except (TypeError, ValueError):
            raise InvalidArgumentError(
                f"{method} parameters must be numbers, got {params!r}"
            ) from None
        return GridPlanner(si, world, method, **values)

    return make


for _method in GRID_METHODS:
    register_planner(_method, _factory(_method))
