"""The OPW solver's common case in one numba kernel: the closed-form branches, the FK check of
each against the robot's own chain, every in-limit 2π copy and the two merges of
:func:`~armplan.ik.opw.solve_opw`, for one pose.

Why a kernel: the numpy path costs ~0.5 ms a pose in a few hundred small array calls (the FK
check, the copies, the merges) around 8 branches; the same steps on scalars take
microseconds. The kernel declines — and the numpy path runs — wherever the rare rules apply:
a branch on the wrist's singular set (a family), one whose FK error exceeds 1e-12 (to be
polished), or the wrist centre on axis 1 (the shoulder's family). A test holds the kernel to
the numpy path's solutions, in the same order, on poses of every kind.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from ..pose import Pose
from ..robot.model import Robot
from .chain_kernel import frame_chain, frame_pose
from .solutions_kernel import merge_flags, periodic_rows, pose_error

__all__ = ["branches", "opw_kernel"]

DECLINED = -1  # the kernel's answer where the numpy path must run
ROUGH = 1e-12  # [m] + [rad] a branch's FK error above this goes to the numpy path's polish


def opw_kernel(
    robot: Robot,
    target: Pose,
    singular_tol: float,
    reach_tol: float,
    verify_tol: float,
    duplicate_tol: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]] | None:
    """The in-limit solutions (k, 6) and their position and rotation errors of ``target`` on
    ``robot`` (with OPW parameters, tool0, revolute joints), or None where the numpy path
    must decide (see the module doc; the caller checks the shoulder's axis first)."""
    assert robot.opw is not None and bool(robot.revolute.all())
    o = robot.opw
    chain = frame_chain(robot, robot.frame_id("tool0"))
    Q, pos, rot, n = _solve(
        np.array([o.a1, o.a2, o.b, o.c1, o.c2, o.c3, o.c4]),
        np.array(o.offsets, dtype=np.float64),
        np.array(o.signs, dtype=np.float64),
        np.ascontiguousarray(target.rotation),
        np.ascontiguousarray(target.position),
        chain.arrays,
        robot.lower,
        robot.upper,
        float(singular_tol),
        float(reach_tol),
        float(verify_tol),
        float(duplicate_tol),
    )
    if n == DECLINED:
        return None
    return Q[:n], pos[:n], rot[:n]


@numba.njit(cache=True, nogil=True)
def branches(lengths, R, p, singular_tol, reach_tol, base, decline, out):
    """The closed-form branches (θ, before offsets and signs) into ``out`` (8, 6); their number.

    ``base`` replaces the wrist centre's azimuth unless NaN (the shoulder's family). A branch
    with |sin θ5| <= ``singular_tol`` lies on the wrist's singular set: with ``decline`` the
    answer is DECLINED, else it is put on the set (θ4 = θ5 = 0, θ6 from the rest). The one
    closed form: :func:`armplan.ik.opw.opw_branches` calls it too."""
    a1, a2, b, c1, c2, c3, c4 = lengths
    cx = p[0] - c4 * R[0, 2]
    cy = p[1] - c4 * R[1, 2]
    cz = p[2] - c4 * R[2, 2]
    radial = cx * cx + cy * cy - b * b
    if radial < 0:
        return 0
    nx1 = math.sqrt(radial) - a1
    if math.isnan(base):
        base = math.atan2(cy, cx)
    tz = cz - c1
    k = math.hypot(a2, c3)
    n = 0
    for arm in range(2):
        if arm == 0:
            t1 = base - math.atan2(b, nx1 + a1)
            reach = nx1
            phi = math.atan2(nx1, tz)
        else:
            t1 = base + math.atan2(b, nx1 + a1) - math.pi
            reach = nx1 + 2 * a1
            phi = -math.atan2(nx1 + 2 * a1, tz)
        s_sq = reach * reach + tz * tz
        s = math.sqrt(s_sq)
        if s == 0.0:
            continue
        cos2 = (s_sq + c2 * c2 - k * k) / (2 * s * c2)
        cos3 = (s_sq - c2 * c2 - k * k) / (2 * c2 * k)
        if abs(cos2) > 1.0 + reach_tol or abs(cos3) > 1.0 + reach_tol:
            continue
        acos2 = math.acos(max(-1.0, min(1.0, cos2)))
        acos3 = math.acos(max(-1.0, min(1.0, cos3)))
        for sign in (-1.0, 1.0):
            t2 = sign * acos2 + phi
            t3 = -sign * acos3 - math.atan2(a2, c3)
            s1, co1 = math.sin(t1), math.cos(t1)
            s23, c23 = math.sin(t2 + t3), math.cos(t2 + t3)
            r03 = np.array(
                [[c23 * co1, c23 * s1, -s23], [-s1, co1, 0.0], [s23 * co1, s23 * s1, c23]]
            )
            m = r03 @ R
            t5 = math.atan2(math.hypot(m[0, 2], m[1, 2]), m[2, 2])
            t4 = math.atan2(m[1, 2], m[0, 2])
            if abs(math.sin(t5)) <= singular_tol:
                if decline:
                    return DECLINED
                t4 = t5 = 0.0
            c4_, s4, c5, s5 = math.cos(t4), math.sin(t4), math.cos(t5), math.sin(t5)
            n00 = c5 * (c4_ * m[0, 0] + s4 * m[1, 0]) - s5 * m[2, 0]
            n10 = -s4 * m[0, 0] + c4_ * m[1, 0]
            t6 = math.atan2(n10, n00)
            row = (t1, t2, t3, t4, t5, t6)
            for j in range(6):
                out[n, j] = row[j]
            flip = (t1, t2, t3, t4 + math.pi, -t5, t6 - math.pi)
            for j in range(6):
                out[n + 1, j] = flip[j]
            n += 2
    return n


@numba.njit(cache=True, nogil=True)
def _solve(
    lengths,
    offsets,
    signs,
    R_target,
    p_target,
    chain,
    lower,
    upper,
    singular_tol,
    reach_tol,
    verify_tol,
    duplicate_tol,
):
    raw = np.empty((8, 6))
    n = branches(lengths, R_target, p_target, singular_tol, reach_tol, np.nan, True, raw)
    empty = np.empty((0, 6))
    none = np.empty(0)
    if n < 0:
        return empty, none, none, -1
    R, p = np.empty((3, 3)), np.empty(3)
    # joints as the robot counts them, each branch checked by the robot's own FK
    kept = np.empty((n, 6))
    kept_pos, kept_rot = np.empty(n), np.empty(n)
    good = 0
    for i in range(n):
        q = (raw[i] + offsets) * signs
        frame_pose(*chain, q, R, p)
        dp, angle = pose_error(R_target, p_target, R, p)
        if dp + angle > 1e-12:
            return empty, none, none, -1  # to be polished: the numpy path
        if dp <= verify_tol and angle <= verify_tol:
            kept[good] = q
            kept_pos[good], kept_rot[good] = dp, angle
            good += 1
    # every in-limit 2π copy, per branch the earlier joints' copies varying slowest; they
    # share its errors for the merges (those reported are recomputed below)
    Q, sources = periodic_rows(kept, good, lower, upper)
    m = len(Q)
    pos, rot = kept_pos[sources], kept_rot[sources]
    score = pos + rot
    # arm solutions (joints 1-3) closer than duplicate_tol are one: the rows of the best keep
    arms = merge_flags(Q, m, score, duplicate_tol, 3)
    own = np.zeros(m, dtype=np.bool_)
    for r in range(m):
        for a in range(m):
            if arms[a]:
                far = 0.0
                for j in range(3):
                    far = max(far, abs(Q[a, j] - Q[r, j]))
                if far <= 1e-9:
                    own[r] = True
                    break
    Q2, score2 = Q[own], score[own]
    unique = merge_flags(Q2, len(Q2), score2, duplicate_tol, 6)
    out = Q2[unique]
    # the errors of the rows returned: a copy clamped into a limit (COPY_TOL) moved a little
    out_pos, out_rot = np.empty(len(out)), np.empty(len(out))
    for i in range(len(out)):
        frame_pose(*chain, out[i], R, p)
        out_pos[i], out_rot[i] = pose_error(R_target, p_target, R, p)
    return out, out_pos, out_rot, len(out)


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
