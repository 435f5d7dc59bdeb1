"""Analytic IK for ortho-parallel arms with a spherical wrist (OPW), our verification oracle.

Closed form of Brandstötter, Angerer and Hofbaur (2014): the wrist centre
``c = p - c4 · z_tool`` gives two shoulder angles θ1, two elbow solutions each from the law of
cosines on the triangle (c2, hypot(a2, c3), shoulder→wrist distance), and two wrist solutions
(θ4, θ5, θ6) and (θ4 + π, −θ5, θ6 − π) from the tool rotation: up to 8 branches. Joint ``i`` is
``(θ_i + offset_i) · sign_i``. Each branch is wrapped, expanded to its in-limit 2π copies and
kept only if Pinocchio FK reproduces the target to ``verify_tol`` (so a parameter set that does
not match the URDF can never produce a false solution).

Next to the wrist singularity the rule of :mod:`armplan.ik.wrist` holds: a branch with
|θ5| above ``singular_tol`` (1e-10 rad) is kept exactly as the closed form gives it (θ4 from
atan2 of terms of size ~θ5: known to ~1e-16/θ5 rad, the pose to rounding); at or below it the
branch is put on the singular set (θ5 = 0, θ4 = 0, θ6 from the rest) and reported as a family
θ4 + θ6 = const (:func:`~armplan.ik.families.find_families`, members spread inside the limits).
The shoulder likewise: with the wrist centre within ``shoulder_tol`` [m] of axis 1 (b = 0), θ1
is free and the branches of ``family_members`` azimuths over its limits are reported as
families (:func:`~armplan.ik.families.shoulder_families`).
The candidates (2π copies included) are checked by one batched FK call.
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
from .families import SHOULDER_TOL, find_families, shoulder_families
from .opw_kernel import branches, opw_kernel
from .refine import pose_errors_batch, refine_batch
from .solutions import merge_duplicates, periodic_copies
from .wrist import FAMILY_TOL

__all__ = ["OPWOptions", "opw_branches", "polished_branches", "solve_opw"]


# a triangle whose cosine is this far beyond ±1 is taken as closed (stretched or folded arm):
# rounding in the pose moves the cosine by ~1e-12 there (a pose computed from a stretched
# configuration was "unreachable" at 1e-12); FK verification rejects a wrong closure
REACH_TOL = 1e-9


@dataclass(frozen=True)
class OPWOptions:
    """Options of the ``"opw"`` solver: ``verify_tol`` [m and rad] for the FK check,
    ``singular_tol`` [rad]: |θ5| at or below it is a family (see the module doc),
    ``shoulder_tol`` [m]: the wrist centre this close to axis 1 makes θ1 free,
    ``family_members``: representatives per family, ``duplicate_tol`` [rad]: arm solutions
    (joints 1-3) and then solutions closer than this in every joint are one, as in SIR (next
    to the elbow singularity the two elbow branches come closer than that: the lower-residual
    one is kept); ``kernel``: the common case in one numba kernel
    (:mod:`armplan.ik.opw_kernel`; False runs the numpy path it is tested against)."""

    verify_tol: float = 1e-9
    singular_tol: float = FAMILY_TOL
    shoulder_tol: float = SHOULDER_TOL
    family_members: int = 8
    duplicate_tol: float = 1e-5
    kernel: bool = True

    def __post_init__(self) -> None:
        tolerances = (self.verify_tol, self.singular_tol, self.shoulder_tol, self.duplicate_tol)
        if not all(t > 0 for t in tolerances):
            raise InvalidArgumentError(
                "verify_tol, singular_tol, shoulder_tol and duplicate_tol must be > 0"
            )
        if int(self.family_members) < 1:
            raise InvalidArgumentError(f"family_members must be >= 1, got {self.family_members}")


def opw_branches(
    params: OPWParameters,
    target: Pose,
    singular_tol: float = FAMILY_TOL,
    base: float | None = None,
) -> NDArray[np.float64]:
    """The (up to 8) analytic branches (k, 6) [rad] of ``target``, unwrapped, before joint
    limits. Branches whose triangle does not close (out of reach) are absent; branches with
    |sin θ5| <= ``singular_tol`` are put on the singular set (θ4 = θ5 = 0, see the module
    doc). ``base`` replaces the wrist centre's azimuth (a member of the shoulder's family,
    where the wrist centre lies on axis 1 and the azimuth is undefined)."""
    lengths = np.array([params.a1, params.a2, params.b, params.c1, params.c2, params.c3, params.c4])
    out = np.empty((8, 6))
    n = branches(
        lengths,
        np.ascontiguousarray(target.rotation),
        np.ascontiguousarray(target.position),
        float(singular_tol),
        REACH_TOL,
        np.nan if base is None else float(base),
        False,
        out,
    )
    return (out[:n] + np.array(params.offsets)) * np.array(params.signs)


def polished_branches(robot, target: Pose, singular_tol: float = FAMILY_TOL) -> NDArray[np.float64]:
    """The analytic branches of ``target`` for ``robot`` (k, 6); see :func:`_branches`."""
    return _branches(robot, target, singular_tol)[0]


def _on_axis_1(params: OPWParameters, target: Pose, tol: float) -> bool:
    """Whether the wrist centre lies within ``tol`` [m] of axis 1 (possible when b = 0)."""
    c = target.position - params.c4 * target.rotation[:, 2]
    return params.b == 0 and math.hypot(c[0], c[1]) <= tol


def _branches(
    robot, target: Pose, singular_tol: float, members: int = 8, shoulder_tol: float = SHOULDER_TOL
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The analytic branches (k, 6) and their FK position and rotation errors (k,), those off
    the wrist's singular set and off by more than 1e-12 polished by two Gauss–Newton steps:
    the law of cosines loses digits on near-degenerate triangles (arm almost stretched or
    folded), where the closed form alone left FK residuals up to 2e-9 m (θ3 within 1e-7 rad
    of the stretched arm: every branch failed the 1e-9 check); after the polish they are at
    rounding level."""
    if _on_axis_1(robot.opw, target, shoulder_tol):  # θ1 free: ``members`` azimuths
        sign, offset = robot.opw.signs[0], robot.opw.offsets[0]
        azimuths = np.linspace(robot.lower[0], robot.upper[0], members) * sign - offset
        branches = np.concatenate(
            [opw_branches(robot.opw, target, singular_tol, float(t)) for t in azimuths]
        )
    else:
        branches = opw_branches(robot.opw, target, singular_tol)
    if len(branches) == 0:
        return branches, np.empty(0), np.empty(0)
    batch = robot.fk_batch(branches)
    pos, rot = pose_errors_batch(batch.position, batch.rotation, target)
    theta5 = branches[:, 4] * robot.opw.signs[4] - robot.opw.offsets[4]
    rough = np.flatnonzero((np.abs(np.sin(theta5)) > singular_tol) & (pos + rot > 1e-12))
    if len(rough):  # the limits are applied afterwards: branches outside them are polished too
        polished = refine_batch(
            robot,
            "tool0",
            target,
            branches[rough],
            max_iterations=2,
            position_tol=1e-16,
            rotation_tol=1e-16,
            clamp=False,
        )
        errors = polished.position_errors + polished.rotation_errors
        better = rough[errors < pos[rough] + rot[rough]]
        mine = errors < pos[rough] + rot[rough]
        branches[better] = polished.Q[mine]
        pos[better], rot[better] = polished.position_errors[mine], polished.rotation_errors[mine]
    return branches, pos, rot


@register_solver("opw", OPWOptions)
def solve_opw(problem: IKProblem, opts: OPWOptions) -> IKResult:
    """All in-limit analytic solutions (see the module doc)."""
    robot, target = problem.robot, problem.target
    if robot.opw is None or problem.frame != "tool0":
        raise InvalidArgumentError(
            f"solver 'opw' needs OPW parameters for base → tool0; robot {robot.name!r} "
            f"{'has none' if robot.opw is None else 'has them for tool0 only'}"
        )
    if not problem.mask.all():
        raise InvalidArgumentError(
            "solver 'opw' solves the full pose only (mask 'pose'); use 'sir' or 'clik' for "
            "a partial target"
        )
    if (
        opts.kernel
        and robot.revolute.all()
        and not _on_axis_1(robot.opw, target, opts.shoulder_tol)
    ):
        fast = opw_kernel(
            robot, target, opts.singular_tol, REACH_TOL, opts.verify_tol, opts.duplicate_tol
        )
        if fast is not None:
            Q, pos, rot = fast
            status = IKStatus.SOLVED if len(Q) else IKStatus.UNREACHABLE
            stats = IKStats(iterations=1, fk_evaluations=8)
            return IKResult(status, Q, pos, rot, target, "opw", problem.frame, stats)
    branches, pos, rot = _branches(
        robot, target, opts.singular_tol, opts.family_members, opts.shoulder_tol
    )
    good = (pos <= opts.verify_tol) & (rot <= opts.verify_tol)
    # 2π copies reproduce their branch's pose: they share its errors for the merges (the
    # errors reported are those of the rows returned: a copy clamped onto a limit moved)
    kept, source = periodic_copies(robot, branches[good])
    pos, rot = pos[good][source], rot[good][source]
    stats = IKStats(iterations=1, fk_evaluations=len(branches))
    if not len(kept):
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
    # as in SIR: arm solutions (joints 1-3) closer than duplicate_tol are one, with the wrist
    # solutions of the best of them (two elbow branches 2e-6 rad apart: one arm)
    arms = kept[merge_duplicates(kept[:, :3], opts.duplicate_tol, pos + rot), :3]
    own = np.array([np.abs(arms - q[:3]).max(axis=1).min() <= 1e-9 for q in kept], dtype=bool)
    kept, pos, rot = kept[own], pos[own], rot[own]
    unique = merge_duplicates(kept, opts.duplicate_tol, pos + rot)
    Q = kept[unique]
    theta5 = Q[:, 4] * robot.opw.signs[4] - robot.opw.offsets[4]
    singular = np.abs(np.sin(theta5)) <= opts.singular_tol
    families: tuple = ()
    if _on_axis_1(robot.opw, target, opts.shoulder_tol):
        families = shoulder_families(Q)
    elif singular.any():
        families, Q = find_families(
            robot, "tool0", target, Q, opts.family_members, opts.verify_tol, singular
        )
    batch = robot.fk_batch(Q)
    pos, rot = pose_errors_batch(batch.position, batch.rotation, target)
    stats = IKStats(iterations=1, fk_evaluations=len(branches) + len(Q))
    return IKResult(
        IKStatus.SOLVED,
        Q,
        pos,
        rot,
        target,
        "opw",
        problem.frame,
        stats,
        families=families,
    )
