"""Closed-loop inverse kinematics (CLIK) on Pinocchio: damped least squares on the log6 error.

Each iteration takes the frame error ``e = log6(oMf^-1 · oMtarget)`` (a twist in the frame's
own axes), the Jacobian ``J = Jlog6(e) · J_local`` and the damped step of armplan's one
Levenberg–Marquardt core (:func:`armplan.ik.lm.minimise`, rules :data:`~armplan.ik.lm.LM`),
clipped into the joint limits. Plain CLIK ignores limits and clipping alone can stall against
one, so an attempt that does not converge within ``max_iterations`` is restarted from a random
in-limit configuration drawn from the seeded generator (up to ``restarts`` attempts in all);
an attempt the core gives up on (slow steps in a row: typically pinned against a limit) is
restarted early.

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
from .lm import LM, LMRules, minimise

__all__ = ["CLIKOptions", "solve_clik"]


@dataclass(frozen=True)
class CLIKOptions:
    """Options of the ``"clik"`` solver.

    Attributes:
        max_iterations: iterations per attempt.
        restarts: attempts in all (the first from ``q_current`` when given, else random).
        damping: λ = damping · |e|² + floor (the core's :data:`~armplan.ik.lm.LM` by default,
            as are ``max_step`` and ``stall_iterations``).
        max_step: largest joint step per iteration [rad].
        position_tol: [m]; rotation_tol: [rad]; both must hold to declare convergence.
        stall_iterations: restart an attempt after this many slow steps in a row (each keeping
            more than the core's ``slow`` share of the error).
        distinct: run every attempt and return all distinct solutions found (else stop at the
            first).
        distinct_tol: two solutions closer than this in every joint [rad] are the same.
    """

    max_iterations: int = 60
    restarts: int = 50
    damping: float = LM.damping
    max_step: float = LM.max_step
    stall_iterations: int = LM.stalls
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


@dataclass
class _Seen:
    """Errors [m], [rad] of the configuration CLIK evaluated last, and the best one so far."""

    best_q: NDArray[np.float64]
    last: tuple[float, float] = (np.inf, np.inf)
    best: tuple[float, float] = (np.inf, np.inf)


@register_solver("clik", CLIKOptions)
def solve_clik(problem: IKProblem, opts: CLIKOptions) -> IKResult:
    """Run CLIK with restarts (see the module doc)."""
    robot, target = problem.robot, problem.target
    model, data = robot.model, robot.model.createData()
    fid = robot.frame_id(problem.frame)
    oMt = pin.SE3(target.rotation, target.position)
    rules = LMRules(damping=opts.damping, max_step=opts.max_step, stalls=opts.stall_iterations)
    seen = _Seen(robot.neutral())

    mask = problem.mask
    full = bool(mask.all())
    rows = np.flatnonzero(mask)

    def residual(X: NDArray[np.float64], _rows: NDArray[np.intp]) -> tuple[NDArray, NDArray]:
        q = X[0]
        qp = robot.chain.to_pinocchio(q)
        pin.computeJointJacobians(model, data, qp)  # also the joint placements: one FK pass
        oMf = pin.updateFramePlacement(model, data, fid)
        dp = target.position - oMf.translation
        pos_err = float(np.linalg.norm(dp[mask[:3]]))
        rot_err = rotation_angle(oMf.rotation.T @ target.rotation) if mask[3] else 0.0
        seen.last = (pos_err, rot_err)
        if pos_err + rot_err < sum(seen.best):
            seen.best, seen.best_q = (pos_err, rot_err), q.copy()
        if full:  # the pose: log6 in the frame's axes
            fMt = oMf.actInv(oMt)
            J_frame = pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL)
            J = pin.Jlog6(fMt) @ robot.chain.from_pinocchio_jacobian(J_frame)
            return pin.log6(fMt).vector[None], J[None]
        # a partial target: the constrained rows of [dp; log3] in base axes
        J = robot.chain.from_pinocchio_jacobian(
            pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        )
        e = np.concatenate([dp, pin.log3(target.rotation @ oMf.rotation.T)])
        return e[rows][None], J[rows][None]

    def converged(_e: NDArray[np.float64], _rows: NDArray[np.intp]) -> NDArray[np.bool_]:
        ok = seen.last[0] <= opts.position_tol and seen.last[1] <= opts.rotation_tol
        return np.array([ok])

    iterations = fk_evals = 0
    found: list[NDArray[np.float64]] = []
    errors: list[tuple[float, float]] = []
    attempt = 0
    for attempt in range(opts.restarts):
        if attempt == 0 and problem.q_current is not None:
            q0 = robot.clamp(problem.q_current.copy())
        else:
            q0 = robot.random_configuration(problem.rng)
        run = minimise(
            residual,
            q0[None],
            converged=converged,
            iterations=opts.max_iterations,
            clip=robot.clamp,
            rules=rules,
        )
        iterations += run.iterations
        fk_evals += run.evaluations
        q = run.X[0]
        if run.converged[0] and not any(np.all(np.abs(q - s) <= opts.distinct_tol) for s in found):
            found.append(q.copy())
            errors.append(seen.last)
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
        best_q=seen.best_q,
        best_position_error=seen.best[0],
        best_rotation_error=seen.best[1],
    )
