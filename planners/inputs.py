"""A Python planner's start and goal, read without touching OMPL's start-state wrappers.

In the ompl 2.0.1 wheel, the wrappers that ``PlannerInputStates.nextStart()`` and
``ProblemDefinition.getStartState(i)`` return *own* the C++ state they point to: when such a
wrapper dies, Python deletes the problem's start state while the problem still holds it (a
later run reads freed memory; checked: a second solve then segfaults, or a state comes back
as the wrong type). So armplan's planners never ask OMPL for the start: the problem's checker
carries the query armplan set up (:func:`armplan.planning.plan.make_setup`), and a problem set
up otherwise is refused.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from armplan.errors import PlanningError
from armplan.planning.checks import checker_of
from armplan.planning.space import JointSpace

__all__ = ["start_and_goal"]


def start_and_goal(
    planner: ob.Planner, space: JointSpace
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The start and goal (dof,) of ``planner``'s problem, from its checker.

    Raises:
        PlanningError: the problem was not set up by armplan (its motion validator is not
            one of armplan's checkers, or carries no query).
    """
    query = checker_of(planner.getSpaceInformation(), space).query
    if query is None:
        raise PlanningError(
            f"{planner.getName()} plans problems set up by armplan (armplan.planning.plan, "
            "make_setup, bench plan): ompl 2.0.1's start-state wrappers delete the state "
            "they point to, so it does not read OMPL's start"
        )
    return query
