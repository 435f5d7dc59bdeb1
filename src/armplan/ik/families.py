"""Continuous solution families at singular poses.

At a singular configuration the Jacobian loses rank. When its null direction moves exactly two
joints i and j by equal amounts, the two axes are collinear (the IRB 120 at θ5 = 0: axes 4 and
6) and the whole line ``θ_i - s·θ_j = value``, all other joints fixed, reproduces the pose
exactly. Solutions on such a line are collapsed into a :class:`SolutionFamily` per connected
piece inside the joint limits, with representatives spread along it; each representative is
checked by FK before it is returned.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..angles import wrap_angle as _wrap
from ..pose import Pose
from ..robot.model import Robot
from .base import SolutionFamily

__all__ = ["RANK_TOL", "SHOULDER_TOL", "find_families", "null_pairs", "shoulder_families"]

RANK_TOL = 1e-7  # smallest/largest singular value below this: singular
# [m] the wrist centre this close to axis 1: θ1 is free (a family); rotating θ1 then moves it
# by at most twice this, a fifth of the solvers' 1e-9 FK check
SHOULDER_TOL = 1e-10


def null_pairs(J: NDArray[np.float64]) -> list[tuple[int, int, int] | None]:
    """For each Jacobian (k, 6, dof): ``(i, j, s)`` when it is singular and its null direction
    is ``e_i + s·e_j`` (|s| = 1), else None."""
    out: list[tuple[int, int, int] | None] = [None] * len(J)
    if J.shape[2] != 6 or len(J) == 0:
        return out
    # cheap screen first: σ_min <= RANK_TOL·σ_max implies |det J| = Πσ <= RANK_TOL·σ_max^6
    # <= RANK_TOL·|J|_F^6, so rows failing that bound are regular; only the others get an SVD
    frob = np.sqrt(np.einsum("nij,nij->n", J, J))
    maybe = np.flatnonzero(np.abs(np.linalg.det(J)) <= RANK_TOL * frob**6)
    if len(maybe) == 0:
        return out
    _, sv, Vt = np.linalg.svd(J[maybe])
    for k in np.flatnonzero(sv[:, -1] <= RANK_TOL * sv[:, 0]):
        row = int(maybe[k])
        n = Vt[k, -1]
        big = np.flatnonzero(np.abs(n) > 1e-6)
        if len(big) == 2 and abs(abs(n[big[0]]) - abs(n[big[1]])) <= 1e-6:
            i, j = int(big[0]), int(big[1])
            out[row] = (i, j, int(np.sign(n[i] * n[j])))
    return out


def find_families(
    robot: Robot,
    frame: str,
    target: Pose,
    Q: NDArray[np.float64],
    members: int,
    verify_tol: float,
    singular: NDArray[np.bool_] | None = None,
) -> tuple[tuple[SolutionFamily, ...], NDArray[np.float64]]:
    """Families among the solutions ``Q`` (k, dof) and the solutions with each family replaced
    by its representatives. ``singular`` (k,), when the caller knows each row's distance to the
    singular set (the closed-form wrist, :mod:`armplan.ik.wrist`), says which rows may belong
    to a family; otherwise the Jacobian's rank decides (:data:`RANK_TOL`)."""
    if singular is not None and not singular.any():  # nothing near a singular set
        return (), Q
    regular: list[NDArray[np.float64]] = []
    groups: dict[tuple, tuple[int, int, int, NDArray[np.float64]]] = {}
    _, J = robot.jacobian_batch(Q, frame)
    pairs = null_pairs(J)
    if singular is not None:
        pairs = [p if s else None for p, s in zip(pairs, singular, strict=True)]
    for q, pair in zip(Q, pairs, strict=True):
        if pair is None:
            regular.append(q)
            continue
        i, j, s = pair
        others = np.delete(q, [i, j])
        value = _wrap(q[i] - s * q[j])
        key = (i, j, s, *np.round(others, 6), round(value, 6))
        groups.setdefault(key, (i, j, s, q))
    families: list[SolutionFamily] = []
    for i, j, s, q in groups.values():
        families.extend(_sheets(robot, frame, target, q, i, j, s, members, verify_tol))
    out = regular + [m for f in families for m in f.members]
    return tuple(families), (np.array(out) if out else np.empty((0, robot.dof)))


def shoulder_families(Q: NDArray[np.float64]) -> tuple[SolutionFamily, ...]:
    """The families of solutions ``Q`` (k, dof) whose θ1 is free (the wrist centre on axis 1):
    one per arm solution (θ2, θ3) and wrist branch (the sign of θ5), its members the rows."""
    keys = np.round(np.column_stack([Q[:, 1:3], np.sign(np.round(Q[:, 4], 9))]), 6)
    families = []
    for key in np.unique(keys, axis=0):
        members = Q[(keys == key).all(axis=1)]
        theta2, theta3 = key[:2] + 0.0  # no "-0.000000"
        branch = {1.0: "θ5 > 0", -1.0: "θ5 < 0"}.get(float(key[2]), "θ5 = 0")
        text = (
            f"θ1 free: the wrist centre lies on axis 1 (θ2 = {theta2:.6f}, θ3 = {theta3:.6f} "
            f"rad, {branch}; θ4–θ6 follow θ1)"
        )
        families.append(SolutionFamily((0,), 0, float("nan"), text, members))
    return tuple(families)


def _sheets(
    robot: Robot,
    frame: str,
    target: Pose,
    q: NDArray[np.float64],
    i: int,
    j: int,
    s: int,
    members: int,
    verify_tol: float,
) -> list[SolutionFamily]:
    """One family per connected piece: ``θ_j = s·(θ_i - c)`` for each in-limit 2π shift."""
    base = q[i] - s * q[j]
    lo_i, hi_i = robot.sampling_bounds[0][i], robot.sampling_bounds[1][i]
    lo_j, hi_j = robot.sampling_bounds[0][j], robot.sampling_bounds[1][j]
    sheets = []
    for k in range(-4, 5):
        c = base + k * TWO_PI
        # θ_j = s(θ_i - c) inside [lo_j, hi_j]  <=>  θ_i inside c + s·[lo_j, hi_j]
        a, b = sorted((c + s * lo_j, c + s * hi_j))
        start, stop = max(lo_i, a), min(hi_i, b)
        if start > stop:
            continue
        t = np.linspace(start, stop, members) if stop > start else np.array([start])
        M = np.repeat(q[None, :], len(t), axis=0)
        M[:, i] = t
        M[:, j] = s * (t - c)
        ok = [max(robot.fk(m, frame).error(target)) <= verify_tol for m in M]
        M = M[np.array(ok, dtype=bool)]
        if len(M) == 0:
            continue
        op = "-" if s > 0 else "+"
        text = f"θ{i + 1} {op} θ{j + 1} = {c:.9f} rad (joints {i + 1} and {j + 1} collinear)"
        sheets.append(SolutionFamily((i, j), s, float(c), text, M))
    return sheets
