"""What became of each IK solution of a goal: free, in collision (with the pair), too close to
an obstacle for a motion to reach it, or outside the joint limits."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._checks import frozen
from ..angles import wrap_angle
from ..collision import CollisionWorld
from ..ik.opw import polished_branches
from ..ik.solutions import periodic_copies
from ..planning.plan import free_status
from ..pose import Pose

__all__ = ["GOAL_CLASSES", "GoalSolution", "classify", "outside_limits"]

GOAL_CLASSES = ("free", "collision", "too_close", "outside_limits")


@dataclass(frozen=True)
class GoalSolution:
    """One IK solution ``q`` of the goal and its ``status`` (one of :data:`GOAL_CLASSES`);
    ``pair`` the geometries that collide or come closest, ``clearance`` their signed
    distance [m] (NaN when the world has no pairs), ``label`` the IK branch name."""

    q: NDArray[np.float64]
    status: str
    pair: tuple[str, str] | None
    clearance: float
    label: str = ""

    def describe(self) -> str:
        if self.status == "free":
            return "free"
        if self.status == "outside_limits":
            return "outside the joint limits"
        assert self.pair is not None
        where = f"{self.pair[0]} against {self.pair[1]}"
        if self.status == "collision":
            return f"in collision: {where}"
        return (
            f"{1e3 * self.clearance:.3g} mm from a collision ({where}): in contact, no motion "
            "reaches it"
        )


def classify(
    world: CollisionWorld,
    Q: NDArray[np.float64],
    labels: tuple[str, ...] = (),
) -> tuple[GoalSolution, ...]:
    """Each row of ``Q`` (k, dof) classified against ``world`` by the planner's own rule
    (:func:`armplan.planning.plan.free_status`): in collision, in contact (no motion leaves
    it), free."""
    names = labels or ("",) * len(Q)
    out = []
    for q, label in zip(Q, names, strict=True):
        status, pair, clearance = free_status(world, q)
        out.append(GoalSolution(frozen(np.array(q)), status, pair, clearance, label))
    return tuple(out)


def outside_limits(world: CollisionWorld, target: Pose) -> tuple[GoalSolution, ...]:
    """The analytic solutions of ``target`` that no 2π copy brings inside the joint limits
    (robots with OPW parameters; none for others: their solvers list in-limit solutions
    only)."""
    robot = world.robot
    if robot.opw is None:
        return ()
    branches = polished_branches(robot, target)
    check = robot.fk_batch(branches) if len(branches) else None
    if check is None:
        return ()
    reached = np.linalg.norm(check.position - target.position, axis=1) <= 1e-9
    branches = branches[reached]
    _, source = periodic_copies(robot, branches)
    lost = np.setdiff1d(np.arange(len(branches)), source)
    wrapped = wrap_angle(branches[lost])
    return tuple(GoalSolution(frozen(q), "outside_limits", None, float("nan")) for q in wrapped)
