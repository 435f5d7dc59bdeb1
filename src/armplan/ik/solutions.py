"""Solution-set bookkeeping shared by the solvers: 2π copies, canonical angles, merging.

A revolute joint whose range is wider than 2π reaches the same angle more than once: θ and
θ ± 2π are *different configurations* (the cables wind differently) that give the same pose.
Searches run modulo 2π on such joints (:func:`search_bounds`) and :func:`expand_periodic`
then lists every in-limit copy.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..errors import InvalidArgumentError
from ..robot.model import Robot

__all__ = [
    "canonical",
    "expand_periodic",
    "merge_duplicates",
    "periodic_copies",
    "periodic_mask",
    "search_bounds",
]


def periodic_mask(robot: Robot) -> NDArray[np.bool_]:
    """Revolute joints whose range spans at least 2π (searched modulo 2π)."""
    return robot.cyclic & ((robot.upper - robot.lower) >= TWO_PI)


def search_bounds(robot: Robot) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-joint search window: [-π, π) on periodic joints, the limits elsewhere.
    InvalidArgumentError for an unbounded joint that is not periodic (a continuous joint
    driving a mimic joint by a fractional multiplier): a grid cannot cover it."""
    lo, hi = robot.lower.copy(), robot.upper.copy()
    mask = periodic_mask(robot)
    lo[mask], hi[mask] = -np.pi, np.pi
    endless = [robot.joint_names[j] for j in np.flatnonzero(~(np.isfinite(lo) & np.isfinite(hi)))]
    if endless:
        raise InvalidArgumentError(
            f"SIR searches bounded or periodic joints; {', '.join(endless)} is unbounded and "
            "not periodic (a mimic joint turns by a fraction of it): give it limits, or use "
            "solver 'clik'"
        )
    return lo, hi


def canonical(robot: Robot, Q: NDArray[np.float64]) -> NDArray[np.float64]:
    """``Q`` (k, dof) with periodic joints wrapped into [-π, π)."""
    out = np.array(Q, dtype=np.float64, copy=True)
    mask = periodic_mask(robot)
    out[:, mask] = (out[:, mask] + np.pi) % TWO_PI - np.pi
    return out


def merge_duplicates(
    Q: NDArray[np.float64], tol: float, score: NDArray[np.float64] | None = None
) -> NDArray[np.intp]:
    """Indices of one representative per group of rows equal within ``tol`` in every joint.

    With ``score`` the best (lowest) row of each group is kept. Rows are compared as given:
    wrap them first (:func:`canonical`) where angles may differ by 2π.
    """
    Q = np.asarray(Q, dtype=np.float64)
    order = np.argsort(score, kind="stable") if score is not None else np.arange(len(Q))
    if len(Q) == 0:
        return np.zeros(0, dtype=np.intp)
    # all pairwise distances at once, then one pass in order: a kept row retires its group
    distance = np.abs(Q[:, None, :] - Q[None, :, :]).max(axis=2)
    alive = np.ones(len(Q), dtype=bool)
    kept: list[int] = []
    for i in order.tolist():
        if alive[i]:
            kept.append(i)
            alive &= distance[i] > tol
    return np.array(sorted(kept), dtype=np.intp)


COPY_TOL = 1e-12  # [rad] a copy this far outside a limit is clamped in, not dropped


def expand_periodic(
    robot: Robot, Q: NDArray[np.float64], tol: float = COPY_TOL
) -> NDArray[np.float64]:
    """Every in-limit 2π copy (k', dof) of the solutions ``Q`` (k, dof).

    On each revolute joint the angle is taken modulo 2π and every representative inside the
    limits (within ``tol``) is listed: several on periodic joints, at most one elsewhere.
    Prismatic joints are only checked against their limits. Rows without any in-limit
    representative are dropped.
    """
    return periodic_copies(robot, Q, tol)[0]


def periodic_copies(
    robot: Robot, Q: NDArray[np.float64], tol: float = COPY_TOL
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """:func:`expand_periodic`'s copies and the row of ``Q`` each came from (k',), in the
    same order (per row, the copies of earlier joints vary slowest), one joint at a time
    over all rows."""
    out = np.array(np.atleast_2d(Q), dtype=np.float64)
    source = np.arange(len(out))
    for j, joint in enumerate(robot.chain.joints):
        lo, hi = robot.lower[j] - tol, robot.upper[j] + tol
        if joint.kind != "revolute":
            keep = (out[:, j] >= lo) & (out[:, j] <= hi)
            out, source = out[keep], source[keep]
            continue
        lo_f, hi_f = max(lo, -1e3), min(hi, 1e3)  # unbounded: one turn around 0
        if not np.isfinite(robot.lower[j]):
            lo_f, hi_f = -np.pi, np.pi - 1e-15
        base = (out[:, j] + np.pi) % TWO_PI - np.pi
        k_lo = np.ceil((lo_f - base) / TWO_PI).astype(np.intp)
        k_hi = np.floor((hi_f - base) / TWO_PI).astype(np.intp)
        count = np.maximum(k_hi - k_lo + 1, 0)
        rows = np.repeat(np.arange(len(out)), count)
        first = np.cumsum(count) - count
        k = k_lo[rows] + np.arange(len(rows)) - first[rows]
        out = out[rows]
        out[:, j] = base[rows] + k * TWO_PI
        source = source[rows]
    if not len(out):
        return np.empty((0, robot.dof)), source
    return robot.clamp(out), source
