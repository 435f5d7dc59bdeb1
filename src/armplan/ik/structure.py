"""Kinematic structure detected from the model: the spherical wrist of 6R arms.

When the axes of the last three joints of a 6-joint revolute chain meet in one point W, the
position of W depends on the first three joints only and the orientation on the last three:
IK splits into two 3-D problems (the IRB 120 and most industrial arms). W is found as the
least-squares intersection of the three axis lines at two random configurations; the split
is accepted when the lines pass within 1e-9 m of W both times.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..robot.model import Robot

__all__ = ["SphericalWrist", "detect_spherical_wrist"]

INTERSECTION_TOL = 1e-9


@dataclass(frozen=True)
class SphericalWrist:
    """A wrist partition of a 6-joint arm.

    Attributes:
        wrist_frame: Pinocchio frame id of joint 4 (its pose, at q4 = 0, depends on q1..q3).
        point_in_wrist_frame: W in that frame [m] (on axis 4, so q4 does not move it).
        point_in_tool: W in the tool frame [m] (on axis 6).
        tool_frame: name of the tool frame.
        axes: the unit axes of joints 4, 5, 6 (3, 3), rows, in the joint-4 frame at zero wrist
            angles.
        rest: the tool's rotation in the joint-4 frame at zero wrist angles (3, 3).
    """

    wrist_frame: int
    point_in_wrist_frame: NDArray[np.float64]
    point_in_tool: NDArray[np.float64]
    tool_frame: str
    axes: NDArray[np.float64]
    rest: NDArray[np.float64]


def _axis_lines(robot: Robot, q: NDArray[np.float64]) -> list[tuple[np.ndarray, np.ndarray]]:
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, robot.chain.to_pinocchio(q))
    lines = []
    for j in robot.chain.joints[3:6]:
        M = data.oMi[j.index]
        lines.append((np.array(M.translation), np.array(M.rotation) @ j.axis))
    return lines


def _intersection(lines: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, float]:
    A = np.zeros((3, 3))
    rhs = np.zeros(3)
    for origin, axis in lines:
        P = np.eye(3) - np.outer(axis, axis)
        A += P
        rhs += P @ origin
    point = np.linalg.lstsq(A, rhs, rcond=None)[0]
    worst = max(float(np.linalg.norm((np.eye(3) - np.outer(a, a)) @ (point - o))) for o, a in lines)
    return point, worst


def detect_spherical_wrist(robot: Robot, tool_frame: str) -> SphericalWrist | None:
    """The wrist partition of ``robot`` for ``tool_frame``, or None when it has none."""
    joints = robot.chain.joints
    if robot.dof != 6 or any(j.kind != "revolute" for j in joints):
        return None
    tool = robot.frame_id(tool_frame)
    if robot.model.frames[tool].parentJoint != joints[5].index:
        return None
    if any(j.mimics for j in robot.chain.path_joints(tool)):
        return None  # a mimic joint on the arm: the kernels cannot move it (generic search)
    rng = np.random.default_rng(12345)
    for _ in range(2):
        q = robot.random_configuration(rng)
        lines = _axis_lines(robot, q)
        # parallel axes 4 and 6 (or 5) do not define a point
        if abs(abs(lines[0][1] @ lines[1][1]) - 1.0) < 1e-9:
            return None
        point, worst = _intersection(lines)
        if worst > INTERSECTION_TOL:
            return None
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.chain.to_pinocchio(q))
    wrist_frame = next(
        i
        for i, f in enumerate(robot.model.frames)
        if f.type == pin.FrameType.JOINT and f.parentJoint == joints[3].index
    )
    in_wrist = data.oMf[wrist_frame].actInv(point)
    in_tool = data.oMf[tool].actInv(point)
    zero, start = np.zeros((1, robot.dof)), joints[3].index
    batch, axes = robot.chain.frame_batch_axes(zero, tool, 3, start)
    units = np.array([a[0] / np.linalg.norm(a[0]) for a, _ in axes])
    if abs(units[1] @ units[2]) > 1.0 - 1e-9:  # axes 5 and 6 parallel: not a wrist
        return None
    return SphericalWrist(
        wrist_frame,
        np.array(in_wrist),
        np.array(in_tool),
        tool_frame,
        units,
        np.array(batch.rotation[0]),
    )
