"""Compiled twins of :mod:`armplan.ik.solutions` and of the pose error, for the IK kernels
(:mod:`armplan.ik.opw_kernel`, :mod:`armplan.ik.sir_kernel`): merging near-duplicates, every
in-limit 2π copy, the position and rotation error of a pose. Each follows its numpy original
step for step (same order, same rules); the kernels' tests hold them to it."""

from __future__ import annotations

import math

import numba
import numpy as np

from ..angles import TWO_PI
from .solutions import COPY_TOL

__all__ = ["canonical_rows", "merge_flags", "periodic_rows", "pose_error", "wrap"]


@numba.njit(cache=True, nogil=True)
def wrap(angle):
    """:func:`armplan.angles.wrap_angle` of one angle: into [-π, π)."""
    return (angle + math.pi) % TWO_PI - math.pi


@numba.njit(cache=True, nogil=True)
def canonical_rows(Q, periodic):
    """:func:`armplan.ik.solutions.canonical`: a copy of the rows ``Q`` with the ``periodic``
    columns wrapped into [-π, π) (the first ``Q.shape[1]`` entries of ``periodic``)."""
    out = Q.copy()
    for j in range(Q.shape[1]):
        if periodic[j]:
            for r in range(len(Q)):
                out[r, j] = wrap(Q[r, j])
    return out


@numba.njit(cache=True, nogil=True)
def merge_flags(Q, count, score, tol, cols):
    """:func:`armplan.ik.solutions.merge_duplicates` on the first ``cols`` columns of the first
    ``count`` rows: keep flags (the lowest score of each group)."""
    order = np.argsort(score[:count], kind="mergesort")
    alive = np.ones(count, dtype=np.bool_)
    keep = np.zeros(count, dtype=np.bool_)
    for i in order:
        if not alive[i]:
            continue
        keep[i] = True
        for r in range(count):
            if alive[r]:
                far = False
                for j in range(cols):
                    if abs(Q[i, j] - Q[r, j]) > tol:
                        far = True
                        break
                if not far:
                    alive[r] = False
    return keep


@numba.njit(cache=True, nogil=True)
def periodic_rows(Q, count, lower, upper):
    """:func:`armplan.ik.solutions.periodic_copies` for revolute joints: every in-limit 2π copy
    (m, dof) of the first ``count`` rows of ``Q`` and the row each came from (m,), per row the
    earlier joints' copies varying slowest, clamped into the limits."""
    dof = Q.shape[1]
    copies = []
    sources = []
    first = np.empty(dof, dtype=np.int64)
    last = np.empty(dof, dtype=np.int64)
    wrapped = np.empty(dof)
    for i in range(count):
        ok = True
        for j in range(dof):
            lo, hi = lower[j] - COPY_TOL, upper[j] + COPY_TOL
            lo_f, hi_f = max(lo, -1e3), min(hi, 1e3)  # unbounded: one turn around 0
            if not np.isfinite(lower[j]):
                lo_f, hi_f = -math.pi, math.pi - 1e-15
            wrapped[j] = wrap(Q[i, j])
            first[j] = math.ceil((lo_f - wrapped[j]) / TWO_PI)
            last[j] = math.floor((hi_f - wrapped[j]) / TWO_PI)
            if last[j] < first[j]:
                ok = False
        if not ok:
            continue
        k = first.copy()
        while True:
            row = np.empty(dof)
            for j in range(dof):
                row[j] = min(max(wrapped[j] + k[j] * TWO_PI, lower[j]), upper[j])
            copies.append(row)
            sources.append(i)
            j = dof - 1
            while j >= 0:
                k[j] += 1
                if k[j] <= last[j]:
                    break
                k[j] = first[j]
                j -= 1
            if j < 0:
                break
    out = np.empty((len(copies), dof))
    source = np.empty(len(copies), dtype=np.int64)
    for r in range(len(copies)):
        out[r] = copies[r]
        source[r] = sources[r]
    return out, source


@numba.njit(cache=True, nogil=True)
def pose_error(R_target, p_target, R, p):
    """(position error [m], rotation angle [rad]) of the pose (R, p) to the target, as
    :func:`armplan.ik.refine.pose_errors_batch` measures them (the angle of R_t Rᵀ from its
    skew part and trace)."""
    dp = math.sqrt(
        (p[0] - p_target[0]) ** 2 + (p[1] - p_target[1]) ** 2 + (p[2] - p_target[2]) ** 2
    )
    M = R_target @ R.T
    v0, v1, v2 = M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]
    angle = math.atan2(0.5 * math.sqrt(v0 * v0 + v1 * v1 + v2 * v2),
                       0.5 * (M[0, 0] + M[1, 1] + M[2, 2] - 1.0))  # fmt: skip
    return dp, angle


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
