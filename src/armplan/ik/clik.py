"""Closed-loop inverse kinematics (CLIK) on Pinocchio: damped least squares on the log6 error.

Each iteration takes the frame error ``e = log6(oMf^-1 · oMtarget)`` (a twist in the frame's
own axes), the Jacobian ``J = Jlog6(e) · J_local`` and the Levenberg–Marquardt step
``dq = J^T (J J^T + λ I)^-1 e`` with ``λ = damping · |e|² + 1e-12`` (large far from the target,
vanishing near it, so the last steps are Gauss–Newton and converge quadratically). Steps are
shortened to ``max_step`` rad and the result is clipped into the joint limits. Plain CLIK
ignores limits and clipping alone can stall against one, so an attempt that does not converge
within ``max_iterations`` is restarted from a random in-limit configuration drawn from the
seeded generator (up to ``restarts`` attempts in all); an attempt whose error has not dropped
by 1 % over ``stall_iterations`` iterations (typically: pinned against a limit) is restarted
early.

CLIK cannot prove a pose unreachable: when every attempt fails the status is
``"max_iterations"`` with the best residual seen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import InvalidArgumentError
from ..rotations import rotation_angle
from .base import IKProblem, IKResult, IKStats, IKStatus, register_solver

__all__ = ["CLIKOptions", "solve_clik"]


@dataclass(frozen=True)
class CLIKOptions:
    """Options of the ``"clik"`` solver.

    Attributes:
        max_iterations: iterations per attempt.
        restarts: attempts in all (the first from ``q_current`` when given, else random).
        damping: λ = damping · |e|² + 1e-12.
        max_step: largest joint step per iteration [rad].
        position_tol: [m]; rotation_tol: [rad]; both must hold to declare convergence.
        stall_iterations: restart an attempt whose error stopped falling for this many steps.
        distinct: run every attempt and return all distinct solutions found (else stop at the
            first).
        distinct_tol: two solutions closer than this in every joint [rad] are the same.
    """

    max_iterations: int = 60
    restarts: int = 50
    damping: float = 1e-2
    max_step: float = 0.5
    stall_iterations: int = 10
    position_tol: float = 1e-10
    rotation_tol: float = 1e-10
    distinct: bool = False
    distinct_tol: float = 1e-5

    def __post_init__(self) -> None:
        for name in ("max_iterations", "restarts", "stall_iterations"):
            if int(getattr(self, name)) < 1:
                raise InvalidArgumentError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in ("damping", "max_step", "position_tol", "rotation_tol", "distinct_tol"):
            value = float(getattr(self, name))
            if not np.isfinite(value) or value <= 0:
                raise InvalidArgumentError(f"{name} must be finite and > 0, got {value}")


@register_solver("clik", CLIKOptions)
def solve_clik(problem: IKProblem, opts: CLIKOptions) -> IKResult:
    """Run CLIK with restarts (see the module doc)."""
    robot, target = problem.robot, problem.target
    model, data = robot.model, robot.model.createData()
    fid = robot.frame_id(problem.frame)
    oMt = pin.SE3(target.rotation, target.position)
    iterations = fk_evals = 0
    found: list[NDArray[np.float64]] = []
    errors: list[tuple[float, float]] = []
    best = (np.inf, np.inf, robot.neutral())
    attempt = 0
    for attempt in range(opts.restarts):
        if attempt == 0 and problem.q_current is not None:
            q = problem.q_current.copy()
        else:
            q = robot.random_configuration(problem.rng)
        attempt_best, since_best = np.inf, 0
        for _ in range(opts.max_iterations):
            iterations += 1
            fk_evals += 1
            pin.forwardKinematics(model, data, robot.chain.to_pinocchio(q))
            oMf = pin.updateFramePlacement(model, data, fid)
            pos_err = float(np.linalg.norm(oMf.translation - target.position))
            rot_err = rotation_angle(oMf.rotation.T @ target.rotation)
            if pos_err + rot_err < best[0] + best[1]:
                best = (pos_err, rot_err, q.copy())
            if pos_err <= opts.position_tol and rot_err <= opts.rotation_tol:
                if not any(np.all(np.abs(q - s) <= opts.distinct_tol) for s in found):
                    found.append(q.copy())
                    errors.append((pos_err, rot_err))
                break
            fMt = oMf.actInv(oMt)
            e = pin.log6(fMt).vector
            norm = float(np.linalg.norm(e))
            if norm < 0.99 * attempt_best:
                attempt_best, since_best = norm, 0
            else:
                since_best += 1
                if since_best >= opts.stall_iterations:
                    break
            J = pin.Jlog6(fMt) @ pin.computeFrameJacobian(
                model, data, robot.chain.to_pinocchio(q), fid, pin.ReferenceFrame.LOCAL
            )
            lam = opts.damping * float(e @ e) + 1e-12
            dq = J.T @ np.linalg.solve(J @ J.T + lam * np.eye(6), e)
            biggest = float(np.max(np.abs(dq)))
            if biggest > opts.max_step:
                dq *= opts.max_step / biggest
            q = robot.clamp(q + dq)
        if found and not opts.distinct:
            break
    stats = IKStats(iterations=iterations, fk_evaluations=fk_evals, restarts=attempt)
    dof = robot.dof
    if found:
        return IKResult(
            IKStatus.SOLVED,
            np.array(found),
            np.array([e[0] for e in errors]),
            np.array([e[1] for e in errors]),
            target,
            "clik",
            problem.frame,
            stats,
        )
    return IKResult(
        IKStatus.MAX_ITERATIONS,
        np.empty((0, dof)),
        np.empty(0),
        np.empty(0),
        target,
        "clik",
        problem.frame,
        stats,
        best_q=best[2],
        best_position_error=best[0],
        best_rotation_error=best[1],
    )
