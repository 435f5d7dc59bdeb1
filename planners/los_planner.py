"""The LOS family as OMPL planners: ``LOS``, ``LOSnD``, ``LOS*`` and ``LOS+RRTConnect``.

Each is an ``ob.Planner`` subclass, so it runs through ``SimpleSetup`` and
``ompl.tools.Benchmark`` like OMPL's own (``geometric_LOS``, ``geometric_LOSnD``, … in a
benchmark database). The searches are those of :mod:`.los`: ``LOS`` the published 2-D method
(point robot, 2R C-space), ``LOSnD`` its n-D form, ``LOS*`` the n-D form with a memory. They
check candidate segments in batches through the problem's checker
(:func:`~armplan.planning.checks.checker_of`).

``LOS+RRTConnect``: LOS* first, for at most ``detour`` times the start→goal length of walking
(its budget) and until ``patience`` steps in a row bring it no nearer the goal (where it
stalled); if it has not reached the goal, OMPL's RRTConnect continues with every point LOS*
stood on as a root of its start tree (they are all reachable from the start), in the time left.
RRTConnect is probabilistically complete and so is the combination; the path is LOS*'s walk up
to the root RRTConnect's path leaves from, then RRTConnect's path.

A search that stops short of the goal (stalled, a cycle, its step budget) returns its walk as an
approximate solution, up to its point nearest the goal (the start alone when it stalled there):
``plan`` reports it "approximate", the benchmark as not solved; a search the time limit stopped
before its first step, "timeout".
After a solve, ``trace`` holds the walk (:class:`~.los.LOSTrace`: points, candidate segments, why it
stopped) and ``explored_count`` the states explored (points stood on, candidate ends tested, and
RRTConnect's vertices). Parameters: ``step`` (default 1/50 of the space's maximum extent),
``epsilon`` (the turn increment is ε·π/100; default 1 in 2-D, 5 above), ``max_steps`` (default
10,000), ``lookahead`` (LOSnD's and LOS*'s candidate reach in steps, default 10), for
``LOS+RRTConnect`` also ``detour`` (default 3), ``patience`` (default 5) and ``range``
(RRTConnect's).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from armplan.collision import CollisionWorld
from armplan.errors import InvalidArgumentError
from armplan.planning.checks import checker_of
from armplan.planning.plan import explored_states
from armplan.planning.registry import register_planner
from armplan.planning.space import JointSpace

from .inputs import start_and_goal
from .los import PARAMETER_RULES, LOSTrace, check_parameter, compile_kernels, los_search

__all__ = ["LOS_PLANNERS", "LOSPlanner"]

LOS_PLANNERS = {"LOS": "published", "LOSnD": "nd", "LOS*": "star", "LOS+RRTConnect": "star"}
PARAMETERS = ("step", "epsilon", "max_steps", "lookahead")
HYBRID_PARAMETERS = (*PARAMETERS, "detour", "patience", "range")


class LOSPlanner(ob.Planner):
    """The LOS planner ``name`` (a key of :data:`LOS_PLANNERS`) on ``si`` for ``world``."""

    def __init__(
        self,
        si: ob.SpaceInformation,
        world: CollisionWorld,
        name: str = "LOS",
        step: float | None = None,
        epsilon: float | None = None,
        max_steps: int = 10_000,
        lookahead: float = 10.0,
        detour: float = 3.0,
        patience: int = 5,
        range: float | None = None,  # OMPL's name for RRTConnect's step
    ) -> None:
        super().__init__(si, name)
        self.world, self.variant = world, LOS_PLANNERS[name]
        self.hybrid = name == "LOS+RRTConnect"
        self.space = JointSpace(world.robot)
        extent = si.getMaximumExtent()
        self.step = float(step) if step is not None else extent / 50
        if self.step > extent:
            raise InvalidArgumentError(
                f"{name} parameter step={self.step:g} is longer than the whole space "
                f"(its extent {extent:.4g}): give a step <= {extent:.4g}"
            )
        default_epsilon = 1.0 if world.robot.dof == 2 else 5.0
        self.epsilon = float(epsilon) if epsilon is not None else default_epsilon
        self.max_steps, self.detour, self.range = int(max_steps), float(detour), range
        self.patience, self.lookahead = int(patience), float(lookahead)
        self.trace = LOSTrace()
        self.explored_count = 0
        if self.variant == "published":
            compile_kernels(checker_of(si, self.space))

    def solve(self, ptc: ob.PlannerTerminationCondition) -> ob.PlannerStatus:
        self.trace, self.explored_count = LOSTrace(), 0
        q0, q1 = start_and_goal(self, self.space)
        si = self.getSpaceInformation()
        budget = self.max_steps
        if self.hybrid:
            length = float(np.linalg.norm(self.space.difference(q0, q1)))
            budget = min(budget, max(1, math.ceil(self.detour * length / self.step)))
        self.trace = los_search(
            checker_of(si, self.space),
            q0,
            q1,
            variant=self.variant,
            step=self.step,
            epsilon=self.epsilon,
            max_steps=budget,
            lookahead=self.lookahead,
            patience=self.patience if self.hybrid else None,
            stop=lambda: bool(ptc()),
        )
        self.explored_count = self.trace.explored
        waypoints = self.trace.path
        exact = self.trace.status == "solved"
        if not exact and self.hybrid and not ptc():
            tail = self._rrt_connect(si, waypoints, q1, ptc)
            if tail is not None:
                gaps = [np.linalg.norm(self.space.difference(w, tail[0])) for w in waypoints]
                root = int(np.argmin(gaps))
                waypoints, exact = [*waypoints[:root], *tail], True
        if len(waypoints) < 2 and self.trace.status == "timeout":
            return ob.PlannerStatus(ob.PlannerStatus.TIMEOUT)
        if not exact:  # an approximate path ends where the walk came nearest the goal
            gaps = [np.linalg.norm(self.space.difference(w, q1)) for w in waypoints]
            waypoints = waypoints[: int(np.argmin(gaps)) + 1]
        path = og.PathGeometric(si)
        for q in waypoints:
            path.append(self.space.new_state(q))
        gap = 0.0 if exact else float(np.linalg.norm(self.space.difference(waypoints[-1], q1)))
        self.getProblemDefinition().addSolutionPath(path, not exact, gap, self.getName())
        return ob.PlannerStatus(
            ob.PlannerStatus.EXACT_SOLUTION if exact else ob.PlannerStatus.APPROXIMATE_SOLUTION
        )

    def exploration(self) -> dict[str, Any]:
        """The last walk: the points it stood on, the candidate segments it tested (origins,
        displacements, which were free), why it stopped, and how many states RRTConnect
        added (LOS+RRTConnect)."""
        origins, moves, free = self.trace.segments()
        dof = self.world.robot.dof
        points = np.array(self.trace.path) if self.trace.path else np.zeros((0, dof))
        return {
            "points": points,
            "segment_origins": origins,
            "segment_moves": moves,
            "segment_free": free,
            "stop": self.trace.status,
            "reason": self.trace.reason,
            "rrt_states": self.explored_count - self.trace.explored,
        }

    def _rrt_connect(
        self,
        si: ob.SpaceInformation,
        roots: list[np.ndarray],
        goal: np.ndarray,
        ptc: ob.PlannerTerminationCondition,
    ) -> list[np.ndarray] | None:
        """RRTConnect from all ``roots`` to ``goal`` until ``ptc``: its path, or None."""
        pdef = ob.ProblemDefinition(si)
        for q in roots:
            pdef.addStartState(self.space.new_state(q))
        pdef.setGoalState(self.space.new_state(goal))
        rrt = og.RRTConnect(si)
        if self.range is not None:
            rrt.setRange(float(self.range))
        rrt.setProblemDefinition(pdef)
        rrt.setup()
        status = rrt.solve(ptc)
        self.explored_count += explored_states(rrt, si)
        if status.getStatus() != ob.PlannerStatus.EXACT_SOLUTION:
            return None
        found = pdef.getSolutionPath()
        return [self.space.to_array(found.getState(i)) for i in range(found.getStateCount())]

    def clear(self) -> None:
        super().clear()
        self.trace, self.explored_count = LOSTrace(), 0


def _factory(name: str):
    allowed = HYBRID_PARAMETERS if name == "LOS+RRTConnect" else PARAMETERS

    def make(si: ob.SpaceInformation, world: CollisionWorld, params: dict[str, Any]) -> LOSPlanner:
        unknown = sorted(set(params) - set(allowed))
        if unknown:
            raise InvalidArgumentError(
                f"{name} has no parameter(s) {unknown}; parameters: {', '.join(allowed)}"
            )
        values: dict[str, Any] = {}
        for key, value in params.items():
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise InvalidArgumentError(
                    f"{name} parameter {key}={value!r}: expected a number"
                ) from None
            if key in PARAMETER_RULES:
                check_parameter(key, value, name)
            elif not (math.isfinite(number) and number > 0):  # detour, range
                raise InvalidArgumentError(f"{name} parameter {key}={value!r}: expected > 0")
            values[key] = int(number) if key in ("max_steps", "patience") else number
        return LOSPlanner(si, world, name, **values)

    return make


def _two_joints(world: CollisionWorld) -> str | None:
    if world.robot.dof == 2:
        return None
    return (
        f"published LOS works in 2-D (a point robot, a 2R arm's C-space); {world.robot.name!r} "
        f"has {world.robot.dof} joints: use LOSnD, LOS* or LOS+RRTConnect"
    )


for _name in LOS_PLANNERS:
    register_planner(_name, _factory(_name), supports=_two_joints if _name == "LOS" else None)
