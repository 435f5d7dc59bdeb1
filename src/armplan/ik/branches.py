"""Branch names of wrist-partitioned arm solutions: shoulder, elbow, wrist.

* shoulder ``front``/``back``: the wrist centre W lies ahead of / behind the shoulder along
  the x axis of the joint-1 frame (the direction the arm faces at θ1);
* elbow ``up``/``down``: the elbow (origin of joint 3) lies on the positive / negative side of
  the shoulder→wrist line, measured about the joint-2 axis (for the IRB 120: above or below);
* wrist ``noflip``/``flip``: θ5 > 0 or θ5 < 0 (wrapped); ``singular`` at θ5 = 0.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..angles import wrap_angle
from ..robot.model import Robot
from .structure import SphericalWrist

__all__ = ["LABELS", "SINGULAR_WRIST", "branch_labels", "joint_1_frame"]

SINGULAR_WRIST = 1e-9  # [rad] |θ5| below this: the wrist label "singular"
# every label, in the order of the compiled path's codes: shoulder * 6 + elbow * 3 + wrist
LABELS = tuple(
    f"{s}/{e}/{w}"
    for s in ("front", "back")
    for e in ("up", "down")
    for w in ("noflip", "flip", "singular")
)


def joint_1_frame(robot: Robot) -> int:
    """The Pinocchio frame of joint 1 (its x axis names the shoulder's side)."""
    return next(
        i
        for i, f in enumerate(robot.model.frames)
        if f.type == pin.FrameType.JOINT and f.parentJoint == robot.chain.joints[0].index
    )


def branch_labels(robot: Robot, wrist: SphericalWrist, Q: NDArray[np.float64]) -> tuple[str, ...]:
    """One ``"shoulder/elbow/wrist"`` label per row of ``Q`` (k, 6)."""
    if len(Q) == 0:
        return ()
    b, axes = robot.chain.frame_batch_axes(Q, wrist.wrist_frame, 3)
    W = b.position + b.rotation @ wrist.point_in_wrist_frame
    (_, _), (y2, S), (_, E) = axes
    x1 = robot.chain.frame_batch(Q, joint_1_frame(robot)).rotation[:, :, 0]
    front = np.einsum("ni,ni->n", W - S, x1) >= 0
    up = np.einsum("ni,ni->n", np.cross(E - S, W - S), y2) >= 0
    t5 = wrap_angle(Q[:, 4])
    labels = []
    for f, u, t in zip(front, up, t5, strict=True):
        wrist_name = "singular" if abs(t) < SINGULAR_WRIST else ("noflip" if t > 0 else "flip")
        labels.append(f"{'front' if f else 'back'}/{'up' if u else 'down'}/{wrist_name}")
    return tuple(labels)
