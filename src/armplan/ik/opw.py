"""Analytic IK for ortho-parallel arms with a spherical wrist (OPW), our verification oracle.

Closed form of Brandstötter, Angerer and Hofbaur (2014): the wrist centre
``c = p - c4 · z_tool`` gives two shoulder angles θ1, two elbow solutions each from the law of
cosines on the triangle (c2, hypot(a2, c3), shoulder→wrist distance), and two wrist solutions
(θ4, θ5, θ6) and (θ4 + π, −θ5, θ6 − π) from the tool rotation: up to 8 branches. Joint ``i`` is
``(θ_i + offset_i) · sign_i``. Each branch is wrapped, expanded to its in-limit 2π copies and
kept only if Pinocchio FK reproduces the target to ``verify_tol`` (so a parameter set that does
not match the URDF can never produce a false solution).

At the wrist singularity (θ5 = 0) only θ4 + θ6 is determined; the oracle returns the member
with θ4 from the formula (atan2 of near-zero terms) and flags the pose in ``singular``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidArgumentError
from ..pose import Pose
from ..robot.opw import OPWParameters
from .base import IKProblem, IKResult, IKStats, IKStatus, register_solver
from .refine import pose_errors_batch, refine_batch
from .solutions import expand_periodic, merge_duplicates

__all__ = ["OPWOptions", "opw_branches", "polished_branches", "solve_opw"]


@dataclass(frozen=True)
class OPWOptions:
    """Options of the ``"opw"`` solver: ``verify_tol`` [m and rad] for the FK check."""

    verify_tol: float = 1e-9
    singular_tol: float = 1e-9

    def __post_init__(self) -> None:
        if not self.verify_tol > 0 or not self.singular_tol > 0:
            raise InvalidArgumentError("verify_tol and singular_tol must be > 0")


def opw_branches(params: OPWParameters, target: Pose) -> NDArray[np.float64]:
    """The (up to 8) analytic branches (k, 6) [rad] of ``target``, unwrapped, before joint
    limits. Branches whose triangle does not close (out of reach) are absent."""
    R, p = target.rotation, target.position
    a1, a2, b, c1, c2, c3, c4 = (
        params.a1,
        params.a2,
        params.b,
        params.c1,
        params.c2,
        params.c3,
        params.c4,
    )
    c = p - c4 * R[:, 2]
    radial = c[0] ** 2 + c[1] ** 2 - b * b
    if radial < 0:
        return np.empty((0, 6))
    nx1 = math.sqrt(radial) - a1
    base = math.atan2(c[1], c[0])
    tz = c[2] - c1
    k = math.hypot(a2, c3)
    out: list[list[float]] = []
    arms = (
        (base - math.atan2(b, nx1 + a1), nx1, math.atan2(nx1, tz)),
        (base + math.atan2(b, nx1 + a1) - math.pi, nx1 + 2 * a1, -math.atan2(nx1 + 2 * a1, tz)),
    )
    for t1, reach, phi in arms:
        s_sq = reach * reach + tz * tz
        s = math.sqrt(s_sq)
        if s == 0.0:
            continue
        cos2 = (s_sq + c2 * c2 - k * k) / (2 * s * c2)
        cos3 = (s_sq - c2 * c2 - k * k) / (2 * c2 * k)
        if abs(cos2) > 1.0 + 1e-12 or abs(cos3) > 1.0 + 1e-12:
            continue
        acos2 = math.acos(max(-1.0, min(1.0, cos2)))
        acos3 = math.acos(max(-1.0, min(1.0, cos3)))
        for sign in (-1.0, 1.0):
            t2 = sign * acos2 + phi
            t3 = -sign * acos3 - math.atan2(a2, c3)
            s1, co1 = math.sin(t1), math.cos(t1)
            s23, c23 = math.sin(t2 + t3), math.cos(t2 + t3)
            m = R[0, 2] * s23 * co1 + R[1, 2] * s23 * s1 + R[2, 2] * c23
            # tool z in the forearm frame is (sin θ5 sin θ4, ·, ·): its component off the
            # forearm axis gives sin θ5 without the cancellation of sqrt(1 - m²)
            y4 = R[1, 2] * co1 - R[0, 2] * s1
            x4 = R[0, 2] * c23 * co1 + R[1, 2] * c23 * s1 - R[2, 2] * s23
            t5 = math.atan2(math.hypot(x4, y4), m)
            t4 = math.atan2(y4, x4)
            t6 = math.atan2(
                R[0, 1] * s23 * co1 + R[1, 1] * s23 * s1 + R[2, 1] * c23,
                -R[0, 0] * s23 * co1 - R[1, 0] * s23 * s1 - R[2, 0] * c23,
            )
            out.append([t1, t2, t3, t4, t5, t6])
            out.append([t1, t2, t3, t4 + math.pi, -t5, t6 - math.pi])
    theta = np.array(out).reshape(-1, 6)
    return (theta + np.array(params.offsets)) * np.array(params.signs)


def _fix_singular_wrists(
    robot, target: Pose, branches: NDArray[np.float64], tol: float
) -> NDArray[np.float64]:
    """At θ5 = 0 the closed form's θ4 and θ6 are atan2 of rounding noise: pick θ4 = 0 (one
    member of the family θ4 + θ6 = const) and take θ6 from the remaining rotation about the
    last axis (with Pinocchio FK for the arm, exact)."""
    out = branches.copy()
    axis6 = robot.chain.joints[5].axis
    for row in out:
        if abs(math.sin(row[4])) > tol:
            continue
        row[3], row[5] = 0.0, 0.0
        frames = robot.fk_frames(row)
        tool, joint6 = frames["tool0"], frames[robot.joint_names[5]]
        a = tool.rotation.T @ joint6.rotation @ axis6  # axis 6 in tool coordinates
        M = tool.rotation.T @ target.rotation  # the rotation left for joint 6
        vee = np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])
        row[5] = math.atan2(0.5 * float(vee @ a), 0.5 * (np.trace(M) - 1.0))
    return out


def polished_branches(robot, target: Pose, singular_tol: float = 1e-9) -> NDArray[np.float64]:
    """The analytic branches of ``target`` for ``robot`` (k, 6), exact at the wrist
    singularity, each polished by two Gauss–Newton steps: the law of cosines loses digits on
    near-degenerate triangles (arm almost stretched or folded), where the closed form alone
    leaves residuals up to ~2e-12; after the polish they are at rounding level."""
    branches = _fix_singular_wrists(robot, target, opw_branches(robot.opw, target), singular_tol)
    if len(branches) == 0:
        return branches
    # the limits are applied afterwards: branches outside them are polished too
    polished = refine_batch(
        robot,
        "tool0",
        target,
        branches,
        max_iterations=2,
        position_tol=1e-16,
        rotation_tol=1e-16,
        clamp=False,
    )
    better = (polished.position_errors + polished.rotation_errors) < _residual(
        robot, target, branches
    )
    out = branches.copy()
    out[better] = polished.Q[better]
    return out


def _residual(robot, target: Pose, Q: NDArray[np.float64]) -> NDArray[np.float64]:
    batch = robot.fk_batch(Q)
    pos, rot = pose_errors_batch(batch.position, batch.rotation, target)
    return pos + rot


@register_solver("opw", OPWOptions)
def solve_opw(problem: IKProblem, opts: OPWOptions) -> IKResult:
    """All in-limit analytic solutions (see the module doc)."""
    robot, target = problem.robot, problem.target
    if robot.opw is None or problem.frame != "tool0":
        raise InvalidArgumentError(
            f"solver 'opw' needs OPW parameters for base → tool0; robot {robot.name!r} "
            f"{'has none' if robot.opw is None else 'has them for tool0 only'}"
        )
    branches = _fix_singular_wrists(
        robot, target, opw_branches(robot.opw, target), opts.singular_tol
    )
    candidates = expand_periodic(robot, branches)
    kept, pos, rot = [], [], []
    for q in candidates:
        err = robot.fk(q).error(target)
        if err.position_m <= opts.verify_tol and err.rotation_rad <= opts.verify_tol:
            kept.append(q)
            pos.append(err.position_m)
            rot.append(err.rotation_rad)
    stats = IKStats(iterations=1, fk_evaluations=len(candidates))
    if not kept:
        return IKResult(
            IKStatus.UNREACHABLE,
            np.empty((0, 6)),
            np.empty(0),
            np.empty(0),
            target,
            "opw",
            problem.frame,
            stats,
        )
    Q = np.array(kept)
    unique = merge_duplicates(Q, 1e-9)
    return IKResult(
        IKStatus.SOLVED,
        Q[unique],
        np.array(pos)[unique],
        np.array(rot)[unique],
        target,
        "opw",
        problem.frame,
        stats,
    )
