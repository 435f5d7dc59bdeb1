"""Batched Levenberg–Marquardt refinement of IK candidates, in numpy.

Every candidate row takes the damped steps of :func:`armplan.ik.lm.minimise` (rules:
:data:`~armplan.ik.lm.LM`) on the error ``e = [p_t - p; log3(R_t R^T)]`` (base axes) with the
frame Jacobian from :meth:`Robot.jacobian_batch`, clipped into the joint limits. Rows stop when
both errors are inside the tolerances, or give up after the core's slow steps in a row (a
candidate pinned against a limit, or in the basin of a solution outside the limits).
One numpy pass per iteration refines all rows together.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..pose import Pose
from ..robot.model import Robot
from .lm import minimise
from .mask import masked_errors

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
    position: NDArray[np.float64],
    rotation: NDArray[np.float64],
    target: Pose,
    mask: NDArray[np.bool_] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Position errors [m] and rotation angles [rad] of poses (N, 3), (N, 3, 3) to ``target``;
    with a task ``mask`` those of its constrained components (:mod:`armplan.ik.mask`)."""
    _, angle = log3_batch(target.rotation @ np.transpose(rotation, (0, 2, 1)))
    if mask is None:
        return np.linalg.norm(position - target.position, axis=1), angle
    return masked_errors(position - target.position, angle, mask)


def refine_batch(
    robot: Robot,
    frame: str,
    target: Pose,
    Q0: NDArray[np.float64],
    *,
    max_iterations: int = 30,
    position_tol: float = 1e-10,
    rotation_tol: float = 1e-10,
    clamp: bool = True,
    mask: NDArray[np.bool_] | None = None,
) -> RefineResult:
    """Refine every row of ``Q0`` (k, dof) towards ``target`` (see the module doc);
    ``clamp=False`` ignores the joint limits (polishing solutions that may lie outside);
    ``mask`` (:mod:`armplan.ik.mask`) keeps the residual's constrained rows only."""
    rows = np.flatnonzero(np.ones(6, dtype=bool) if mask is None else mask)
    n_position = int(np.sum(rows < 3))

    def residual(Q: NDArray[np.float64], _rows: NDArray[np.intp]) -> tuple[NDArray, NDArray]:
        batch, J = robot.jacobian_batch(Q, frame)
        w, _ = log3_batch(target.rotation @ np.transpose(batch.rotation, (0, 2, 1)))
        e = np.concatenate([target.position - batch.position, w], axis=1)
        return e[:, rows], J[:, rows]

    def converged(e: NDArray[np.float64], _rows: NDArray[np.intp]) -> NDArray[np.bool_]:
        p, r = e[:, :n_position], e[:, n_position:]
        return (np.einsum("ni,ni->n", p, p) <= position_tol**2) & (
            np.einsum("ni,ni->n", r, r) <= rotation_tol**2
        )

    limit = robot.clamp if clamp else None
    Q = np.array(Q0, dtype=np.float64, copy=True)
    if limit is not None:
        Q = limit(Q)
    if len(Q) == 0:
        empty = np.empty(0)
        return RefineResult(Q, empty, empty, np.zeros(0, dtype=bool), 0, 0)
    result = minimise(residual, Q, converged=converged, iterations=max_iterations, clip=limit)
    e = result.residuals
    return RefineResult(
        result.X,
        np.linalg.norm(e[:, :n_position], axis=1),
        np.linalg.norm(e[:, n_position:], axis=1),
        result.converged,
        result.iterations,
        result.evaluations,
    )
