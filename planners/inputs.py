"""What OMPL hands a planner written in Python: its start and goal as configurations."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from armplan.planning.space import JointSpace

__all__ = ["start_and_goal"]


def start_and_goal(
    planner: ob.Planner, space: JointSpace, ptc: ob.PlannerTerminationCondition
) -> tuple[NDArray[np.float64], NDArray[np.float64]] | ob.PlannerStatus:
    """The next start and goal of ``planner``'s problem as (dof,) arrays, or the status to
    return when one is missing (each start is handed out once per ``clear``)."""
    inputs = planner.getPlannerInputStates()
    start, goal = inputs.nextStart(), inputs.nextGoal(ptc)
    if start is None:
        return ob.PlannerStatus(ob.PlannerStatus.INVALID_START)
    if goal is None:
        return ob.PlannerStatus(ob.PlannerStatus.INVALID_GOAL)
    return space.to_array(start), space.to_array(goal)
