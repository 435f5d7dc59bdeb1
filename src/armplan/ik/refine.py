"""Batched Levenberg–Marquardt refinement of IK candidates, in numpy.

Every candidate row takes steps ``dq = J^T (J J^T + λ I)^-1 e`` with the error
``e = [p_t - p; log3(R_t R^T)]`` (base axes) and the frame Jacobian from
:meth:`Robot.jacobian_batch`, ``λ = damping · |e|² + 1e-12`` (vanishing at the solution, so
the last steps are Gauss–Newton and converge quadratically), steps capped at ``max_step``
rad and clipped into the joint limits. Rows stop when both errors are inside the tolerances,
or give up after ``stall_iterations`` steps in a row that cut their error by less than 10 % (a
candidate pinned against a limit, or in the basin of a solution outside the limits).
One numpy pass per iteration refines all rows together.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..pose import Pose
from ..robot.model import Robot

__all__ = ["RefineResult", "log3_batch", "pose_errors_batch", "refine_batch"]


@dataclass(frozen=True)
class RefineResult:
    """Refined rows, their errors [m], [rad], which converged, and the work done."""

    Q: NDArray[np.float64]
    position_errors: NDArray[np.float64]
    rotation_errors: NDArray[np.float64]
    converged: NDArray[np.bool_]
    iterations: int
    fk_evaluations: int


def log3_batch(R: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rotation vectors (N, 3) and angles (N,) of rotations (N, 3, 3); exact away from π."""
    v = 0.5 * np.stack(
        [R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], axis=1
    )
    s = np.linalg.norm(v, axis=1)
    c = 0.5 * (R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2] - 1.0)
    theta = np.arctan2(s, c)
    scale = np.where(s > 1e-300, theta / np.maximum(s, 1e-300), 1.0)
    return v * scale[:, None], theta


def pose_errors_batch(
    position: NDArray[np.float64], rotation: NDArray[np.float64], target: Pose
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Position errors [m] and rotation angles [rad] of poses (N, 3), (N, 3, 3) to ``target``."""
    dp = np.linalg.norm(position - target.position, axis=1)
    _, angle = log3_batch(target.rotation @ np.transpose(rotation, (0, 2, 1)))
    return dp, angle


def refine_batch(
    robot: Robot,
    frame: str,
    target: Pose,
    Q0: NDArray[np.float64],
    *,
    max_iterations: int = 30,
    position_tol: float = 1e-10,
    rotation_tol: float = 1e-10,
    damping: float = 1e-3,
    max_step: float = 0.3,
    stall_iterations: int = 4,
    clamp: bool = True,
) -> RefineResult:
    """Refine every row of ``Q0`` (k, dof) towards ``target`` (see the module doc);
    ``clamp=False`` ignores the joint limits (polishing solutions that may lie outside)."""
    limit = robot.clamp if clamp else np.asarray
    Q = limit(np.array(Q0, dtype=np.float64, copy=True))
    k = Q.shape[0]
    pos_err, rot_err = np.full(k, np.inf), np.full(k, np.inf)
    done = np.zeros(k, dtype=bool)
    dropped = np.zeros(k, dtype=bool)  # stalled rows (pinned at a limit, wrong basin)
    stalls = np.zeros(k, dtype=np.intp)
    iterations = fk_evals = 0
    eye = np.eye(6)
    for _ in range(max_iterations + 1):
        active = np.flatnonzero(~done & ~dropped)
        if active.size == 0:
            break
        batch, J = robot.jacobian_batch(Q[active], frame)
        fk_evals += active.size
        dp = target.position - batch.position
        w, angle = log3_batch(target.rotation @ np.transpose(batch.rotation, (0, 2, 1)))
        new_pos, new_rot = np.linalg.norm(dp, axis=1), angle
        slow = (new_pos + new_rot) > 0.9 * (pos_err[active] + rot_err[active])
        stalls[active] = np.where(slow, stalls[active] + 1, 0)
        pos_err[active], rot_err[active] = new_pos, new_rot
        finished = (pos_err[active] <= position_tol) & (rot_err[active] <= rotation_tol)
        done[active[finished]] = True
        gave_up = ~finished & (stalls[active] >= stall_iterations)
        dropped[active[gave_up]] = True
        if iterations == max_iterations:
            break
        go = ~finished & ~gave_up
        if not np.any(go):
            break
        iterations += 1
        rows = active[go]
        e = np.concatenate([dp[go], w[go]], axis=1)
        Jg = J[go]
        lam = damping * np.einsum("ni,ni->n", e, e) + 1e-12
        A = Jg @ np.transpose(Jg, (0, 2, 1)) + lam[:, None, None] * eye
        dq = np.einsum("nji,nj->ni", Jg, np.linalg.solve(A, e[:, :, None])[:, :, 0])
        biggest = np.max(np.abs(dq), axis=1)
        dq *= np.minimum(1.0, max_step / np.maximum(biggest, 1e-300))[:, None]
        Q[rows] = limit(Q[rows] + dq)
    return RefineResult(Q, pos_err, rot_err, done, iterations, fk_evals)
