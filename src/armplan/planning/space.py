"""A robot's joint space as OMPL sees it, and the joint step that bounds how far the robot moves.

Revolute joints whose limits are the whole turn [-π, π] (or that are unbounded) are circles: OMPL
``SO2StateSpace`` components, so interpolation and distance take the short way round; the
others are bounded ``RealVectorStateSpace`` intervals (one of them for a robot without circles).
Configurations cross this boundary as (dof,) arrays in armplan's joint order.

Sweep bound: a point at distance ρ from a revolute joint's axis moves at most ρ·|Δθ| when that
joint turns by Δθ, and a prismatic joint moves everything it carries by |Δd|. With R_j an upper
bound of the distance from joint j's axis to any robot geometry it carries, no point of the robot
moves more than ``Σ_j R_j |Δq_j|`` along a straight joint-space motion. R_j, by the triangle
inequality: the part perpendicular to the axis of the first offset beyond joint j (that offset is
fixed in joint j's frame, so its part along the axis never turns about it), plus the norms of
the later offsets (the joints between may point them anywhere), each geometry's offset and its
bounding radius. Measured from the axis rather than from the joint's origin, the IRB 120's R_1
drops from 1.04 to 0.75 m/rad (its shoulder sits 0.29 m up axis 1), and motions need ~20 %
fewer checked states.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from ..angles import wrap_angle
from ..robot.model import Robot

__all__ = ["JointSpace", "circle_joints", "sweep_radii"]


def _is_circle(lower: float, upper: float) -> bool:
    return not (math.isfinite(lower) and math.isfinite(upper)) or (
        abs(lower + math.pi) < 1e-9 and abs(upper - math.pi) < 1e-9
    )


def circle_joints(robot: Robot) -> NDArray[np.bool_]:
    """(dof,) True for the joints that are circles (see the module doc)."""
    circles = [_is_circle(a, b) for a, b in zip(robot.lower, robot.upper, strict=True)]
    return robot.cyclic & np.array(circles, dtype=bool)


def sweep_radii(robot: Robot, geometry: Any = None) -> NDArray[np.float64]:
    """R_j (dof,) [m per rad; 1 for prismatic joints]: see the module doc. ``geometry`` is the
    Pinocchio GeometryModel whose shapes count (default: the robot's collision model). A
    mimic joint adds its own R, times ``|multiplier|``, to its master's (both move)."""
    model = robot.model
    geom = robot.collision_model if geometry is None else geometry
    joints = [*robot.chain.joints, *robot.chain.mimic_joints]
    prismatic = {j.index for j in joints if j.kind == "prismatic"}
    radii = np.zeros(robot.dof)
    for joint in joints:
        if joint.kind != "revolute":
            radii[joint.idx_v] += abs(joint.multiplier)
            continue
        carried = {joint.index}
        for k in range(joint.index + 1, model.njoints):
            if model.parents[k] in carried:
                carried.add(k)
        reach = 0.0
        for obj in geom.geometryObjects:
            if obj.parentJoint not in carried:
                continue
            obj.geometry.computeLocalAABB()
            # coal's aabb_radius is measured from aabb_center, not from the shape's origin
            centre = obj.placement.act(np.asarray(obj.geometry.aabb_center))
            lever = _lever(model, obj.parentJoint, joint, centre, prismatic)
            reach = max(reach, lever + float(obj.geometry.aabb_radius))
        ee = model.frames[robot.ee_frame_id]
        if ee.parentJoint in carried:
            lever = _lever(model, ee.parentJoint, joint, ee.placement.translation, prismatic)
            reach = max(reach, lever)
        radii[joint.idx_v] += abs(joint.multiplier) * reach
    return radii


def _lever(
    model: Any, parent: int, joint: Any, point: NDArray[np.float64], prismatic: set[int]
) -> float:
    """The most ``point`` (in the frame of joint ``parent``, carried by ``joint``) can be from
    ``joint``'s axis (see the module doc)."""
    axis = joint.axis
    if parent == joint.index:
        p = np.asarray(point, dtype=np.float64)
        return float(np.linalg.norm(p - (p @ axis) * axis))
    child = parent
    while model.parents[child] != joint.index:
        child = model.parents[child]
    first = np.asarray(model.jointPlacements[child].translation, dtype=np.float64)
    later = _chain_length(model, parent, joint.index, prismatic) - float(np.linalg.norm(first))
    perp = float(np.linalg.norm(first - (first @ axis) * axis))
    return perp + later + float(np.linalg.norm(point))


def _chain_length(model: Any, joint: int, ancestor: int, prismatic: set[int]) -> float:
    """The most the origin of ``joint`` can be from that of ``ancestor``: the joint offsets
    between them plus the longest travel of each prismatic joint on the way (``ancestor``'s
    own excluded, it moves everything rigidly)."""
    total = 0.0
    while joint != ancestor and joint > 0:
        total += float(np.linalg.norm(model.jointPlacements[joint].translation))
        parent = model.parents[joint]
        if parent != ancestor and parent in prismatic:
            q = model.joints[parent].idx_q
            travel = max(abs(model.lowerPositionLimit[q]), abs(model.upperPositionLimit[q]))
            total += float(travel) if np.isfinite(travel) else 0.0
        joint = parent
    return total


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

    def length(self, path: NDArray[np.float64]) -> float:
        """Length of a (k, dof) path in OMPL's metric of this space (what its benchmarks
        report): Euclidean over the joints without circles; with circles the compound space's
        sum of the joints' distances, the short way round [rad, m]."""
        if len(path) < 2:
            return 0.0
        steps = np.abs(np.array([self.difference(a, b) for a, b in itertools.pairwise(path)]))
        if self.compound:
            return float(steps.sum())
        return float(np.linalg.norm(steps, axis=1).sum())
