"""A robot's joint space as OMPL sees it, and the joint step that bounds how far the robot moves.

Revolute joints whose limits are the whole turn [-π, π] (or that are unbounded) are circles: OMPL
``SO2StateSpace`` components, so interpolation and distance take the short way round; the
others are bounded ``RealVectorStateSpace`` intervals (one of them for a robot without circles).
Configurations cross this boundary as (dof,) arrays in armplan's joint order.

The sweep bound (how far a joint motion moves any robot point) is
:func:`armplan.robot.sweep.sweep_radii`, re-exported here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from ..angles import wrap_angle
from ..robot.model import Robot
from ..robot.sweep import sweep_radii

__all__ = ["JointSpace", "circle_joints", "sweep_radii"]


def _is_circle(lower: float, upper: float) -> bool:
    return not (math.isfinite(lower) and math.isfinite(upper)) or (
        abs(lower + math.pi) < 1e-9 and abs(upper - math.pi) < 1e-9
    )


def circle_joints(robot: Robot) -> NDArray[np.bool_]:
    """(dof,) True for the joints that are circles (see the module doc)."""
    circles = [_is_circle(a, b) for a, b in zip(robot.lower, robot.upper, strict=True)]
    return robot.cyclic & np.array(circles, dtype=bool)


@dataclass
class JointSpace:
    """OMPL state space of ``robot``'s joints (see the module doc)."""

    robot: Robot

    def __post_init__(self) -> None:
        lo, hi = self.robot.lower, self.robot.upper
        self.circle = circle_joints(self.robot)
        self.lower = np.where(self.circle, -math.pi, lo)
        self.upper = np.where(self.circle, math.pi, hi)
        dof = self.robot.dof
        if not self.circle.any():
            space = ob.RealVectorStateSpace(dof)
            bounds = ob.RealVectorBounds(dof)
            for i in range(dof):
                bounds.setLow(i, float(self.lower[i]))
                bounds.setHigh(i, float(self.upper[i]))
            space.setBounds(bounds)
            self.compound = False
        else:
            space = ob.CompoundStateSpace()
            for i in range(dof):
                if self.circle[i]:
                    space.addSubspace(ob.SO2StateSpace(), 1.0)
                else:
                    sub = ob.RealVectorStateSpace(1)
                    sub.setBounds(float(self.lower[i]), float(self.upper[i]))
                    space.addSubspace(sub, 1.0)
            self.compound = True
        self.space = space

    # conversions ----------------------------------------------------------------------------
    def to_array(self, state: ob.State) -> NDArray[np.float64]:
        """(dof,) configuration of an OMPL state."""
        if not self.compound:
            return np.array(state[0 : self.robot.dof])
        return np.array(
            [state[i].value if self.circle[i] else state[i][0] for i in range(self.robot.dof)]
        )

    def fill(self, state: ob.State, q: NDArray[np.float64]) -> ob.State:
        """Write configuration ``q`` (dof,) into ``state``; returns it."""
        values = [float(v) for v in q]
        if not self.compound:
            state[0 : self.robot.dof] = values
            return state
        for i, v in enumerate(values):
            if self.circle[i]:
                state[i].value = wrap_angle(v)
            else:
                state[i][0] = v
        return state

    def new_state(self, q: NDArray[np.float64]) -> ob.State:
        return self.fill(self.space.allocState(), q)

    # geometry of motions ----------------------------------------------------------------------
    def difference(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
        """b − a, the short way round on circle joints."""
        d = np.asarray(b, dtype=np.float64) - np.asarray(a, dtype=np.float64)
        if self.circle.any():
            d = np.where(self.circle, wrap_angle(d), d)
        return d

    def interpolate(
        self, a: NDArray[np.float64], b: NDArray[np.float64], steps: int
    ) -> NDArray[np.float64]:
        """``steps + 1`` configurations (steps+1, dof) from a to b inclusive, circle joints
        wrapped into [-π, π)."""
        t = np.linspace(0.0, 1.0, steps + 1)[:, None]
        out = a + t * self.difference(a, b)
        return self.wrap(out)

    def wrap(self, Q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Circle joints of ``Q`` wrapped into [-π, π)."""
        if not self.circle.any():
            return Q
        return np.where(self.circle, wrap_angle(Q), Q)

    def distances(self, a: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.float64]:
        """The distance from ``a`` (dof,) to each row of ``B`` (k, dof) in the metric of
        :meth:`length` [rad, m], (k,): a path's length is the sum of its steps' distances."""
        steps = np.asarray(B, dtype=np.float64) - np.asarray(a, dtype=np.float64)
        return self._step_lengths(np.atleast_2d(steps))

    def length(self, path: NDArray[np.float64]) -> float:
        """Length of a (k, dof) path in OMPL's metric of this space (what its benchmarks
        report): Euclidean over the joints without circles; with circles the compound space's
        sum of the joints' distances, the short way round [rad, m]."""
        path = np.asarray(path, dtype=np.float64)
        if len(path) < 2:
            return 0.0
        return float(self._step_lengths(np.diff(path, axis=0)).sum())

    def _step_lengths(self, steps: NDArray[np.float64]) -> NDArray[np.float64]:
        """The length of each joint-space step (rows of ``steps``), in OMPL's metric."""
        if self.circle.any():
            steps = np.where(self.circle, wrap_angle(steps), steps)
        steps = np.abs(steps)
        if self.compound:
            return steps.sum(axis=1)
        return np.linalg.norm(steps, axis=1)
