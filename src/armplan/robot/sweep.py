"""How far a joint motion moves the robot: the sweep bound.

A point at distance ρ from a revolute joint's axis moves at most ρ·|Δθ| when that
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

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .model import Robot

__all__ = ["geometry_sweep_radii", "sweep_radii"]


def sweep_radii(robot: Robot, geometry: Any = None) -> NDArray[np.float64]:
    """R_j (dof,) [m per rad; 1 for prismatic joints]: see the module doc. ``geometry`` is the
    Pinocchio GeometryModel whose shapes count (default: the robot's collision model), the
    end-effector frame counted too. A mimic joint adds its own R, times ``|multiplier|``, to
    its master's (both move)."""
    per_geometry = geometry_sweep_radii(robot, geometry, end_effector=True)
    return per_geometry.max(axis=1, initial=0.0)


def geometry_sweep_radii(
    robot: Robot, geometry: Any = None, end_effector: bool = False
) -> NDArray[np.float64]:
    """R_jg (dof, n) [m per rad; 1 for prismatic joints]: no point of geometry g moves more
    than ``Σ_j R_jg |Δq_j|`` along a straight joint-space motion (see the module doc); 0 for a
    geometry joint j does not carry. With ``end_effector`` a last column for the robot's
    end-effector frame (a point)."""
    model = robot.model
    geom = robot.collision_model if geometry is None else geometry
    joints = [*robot.chain.joints, *robot.chain.mimic_joints]
    prismatic = {j.index for j in joints if j.kind == "prismatic"}
    objects = list(geom.geometryObjects)
    radii = np.zeros((robot.dof, len(objects) + int(end_effector)))
    ee = model.frames[robot.ee_frame_id]
    for joint in joints:
        carried = {joint.index}
        for k in range(joint.index + 1, model.njoints):
            if model.parents[k] in carried:
                carried.add(k)
        if joint.kind != "revolute":
            for g, obj in enumerate(objects):
                if obj.parentJoint in carried:
                    radii[joint.idx_v, g] += abs(joint.multiplier)
            if end_effector and ee.parentJoint in carried:
                radii[joint.idx_v, -1] += abs(joint.multiplier)
            continue
        for g, obj in enumerate(objects):
            if obj.parentJoint not in carried:
                continue
            obj.geometry.computeLocalAABB()
            # coal's aabb_radius is measured from aabb_center, not from the shape's origin
            centre = obj.placement.act(np.asarray(obj.geometry.aabb_center))
            lever = _lever(model, obj.parentJoint, joint, centre, prismatic)
            reach = lever + float(obj.geometry.aabb_radius)
            radii[joint.idx_v, g] += abs(joint.multiplier) * reach
        if end_effector and ee.parentJoint in carried:
            lever = _lever(model, ee.parentJoint, joint, ee.placement.translation, prismatic)
            radii[joint.idx_v, -1] += abs(joint.multiplier) * lever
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
