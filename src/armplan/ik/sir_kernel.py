"""The wrist-partitioned SIR solve's common case in one numba kernel, for one pose or many.

The same steps as the numpy path (:func:`armplan.ik.sir_search.wrist_search`, then
:func:`armplan.ik.sir.solve_sir`'s checks), in the same order and with the same rules: the
level-0 grid of joints 2–3 weighted on the wrist centre's height along axis 1 and distance
from it (cached per robot, as there), systematic resampling from the one uniform the numpy
path would draw, non-maximum suppression with weighted estimates, θ1 in closed form, Newton
(:func:`~armplan.ik.arm_kernel.newton_row`), quadrant restarts for unexplained cells, the
solutions across axis 1, fold partners, the closed-form wrist (:mod:`armplan.ik.wrist`), the
FK check against the robot's own chain, the merges, every in-limit 2π copy and the branch
labels.

Why a kernel: the numpy path spends ~20× the kernel's time a pose in a few thousand small
array calls (``bench ik``'s ``batch`` line measures both); the arithmetic is microseconds. The
kernel declines — and the numpy path runs, from the same random state — wherever the rare
rules apply: the wrist centre on axis 1 (the shoulder's family), a wrist within
:data:`~armplan.ik.wrist.FAMILY_TOL` of its singular set (a family), no solution at all (the
unreachable result with its best residual), or more candidates than the caller allows. A
test holds the kernel to the numpy path's solutions on poses of every kind (random, near
every singular set, near the limits, unreachable).

:func:`solve_wrist_many` runs many poses in one call, in one chunk per core on threads (the
kernel releases the GIL; ``numba.prange`` refuses the kernel's tuple of arrays), which is
:func:`armplan.ik.solve_many`'s vectorised path.
"""

from __future__ import annotations

import math
import os
import weakref
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..robot.model import Robot
from .arm_geometry import arm_window, cylinder, level0_cylinders
from .arm_kernel import arm_chain, newton_row, residual, scratch
from .branches import SINGULAR_WRIST, joint_1_frame
from .chain_kernel import advance, frame_chain, frame_pose, walk
from .families import SHOULDER_TOL
from .grid_filter import BOUND_FLOOR, MARGIN, TOUCHING, level_grid
from .sir_search import (
    ARM_TOL,
    FOLD_PROBE,
    NEAR_SINGULAR,
    NEWTON_EVALUATIONS,
    PARTNER_STEPS,
    QUADRANT,
)
from .solutions import periodic_mask, search_bounds
from .solutions_kernel import canonical_rows, merge_flags, periodic_rows, pose_error, wrap
from .structure import SphericalWrist
from .wrist import FAMILY_TOL, REACH_TOL, perpendicular

__all__ = ["DECLINED", "WristModel", "WristSolve", "solve_wrist", "solve_wrist_many", "wrist_model"]

DECLINED = -1  # the kernel's answer where the numpy path must run
CAPACITY = 64  # solutions per pose the kernel returns at most (else it declines)
MIN_CHUNK = 32  # poses per thread at least: fewer are not worth a thread's start
_STEPS = np.array(PARTNER_STEPS + tuple(-s for s in PARTNER_STEPS))  # both ways, in order


@dataclass(frozen=True)
class WristModel:
    """What the kernel needs of a robot, its tool frame and a one-level schedule (cached).

    ``arrays`` is the tuple the kernel takes: the level-0 grid of (θ2, θ3) (N, 2), its wrist
    centres' heights and distances about axis 1 (N,) and error bounds (N,), the arm's chain,
    the tool frame's chain, the joint-1 frame's chain (for the shoulder label), the wrist's
    axes, rest rotation, a unit vector perpendicular to axis 6 and the wrist centre in the
    tool frame, the limits, which joints are periodic, Newton's window, the cell size (2,),
    axis 1's frame (:class:`~armplan.ik.sir_search.Cylinder`: axis, origin, e1, e2), the
    half-widths (2,)."""

    arrays: tuple
    cell_volume: float
    total_volume: float
    divisions: int


_MODELS: weakref.WeakKeyDictionary[Robot, dict[tuple, WristModel]] = weakref.WeakKeyDictionary()


def wrist_model(robot: Robot, wrist: SphericalWrist, frame: str, divisions: int) -> WristModel:
    """The :class:`WristModel` of ``robot``'s wrist partition for ``frame`` (cached)."""
    models = _MODELS.setdefault(robot, {})
    key = (frame, divisions)
    if key not in models:
        lo, hi = search_bounds(robot)
        grid, half = level_grid(lo[1:3], hi[1:3], divisions)
        height, distance, bounds = level0_cylinders(robot, wrist, grid, half)
        window_lo, window_hi = arm_window(robot)
        cyl = cylinder(robot, wrist)
        tool = frame_chain(robot, robot.frame_id(frame))
        first = frame_chain(robot, joint_1_frame(robot))
        arrays = (
            grid,
            height,
            distance,
            bounds,
            arm_chain(robot, wrist).arrays,
            tool.arrays,
            first.arrays,
            np.ascontiguousarray(wrist.axes, dtype=np.float64),
            np.ascontiguousarray(wrist.rest, dtype=np.float64),
            perpendicular(wrist.axes[2]),
            np.asarray(wrist.point_in_tool, dtype=np.float64),
            robot.lower.copy(),
            robot.upper.copy(),
            periodic_mask(robot),
            window_lo,
            window_hi,
            (hi[1:3] - lo[1:3]) / divisions,
            np.array(cyl.axis),  # writable copies: a read-only array is another numba type
            np.array(cyl.origin),
            np.array(cyl.e1),
            np.array(cyl.e2),
            half,
        )
        models[key] = WristModel(
            arrays, float(np.prod(2.0 * half)), float(np.prod(hi[1:3] - lo[1:3])), divisions
        )
    return models[key]


@dataclass(frozen=True)
class WristSolve:
    """One pose's kernel answer: ``count`` solutions (or :data:`DECLINED`), their errors and
    label codes (indices into :data:`LABELS`), the cells alive after resampling, the particle
    evaluations and the candidates FK checked (the numpy path's statistics)."""

    count: int
    Q: NDArray[np.float64]
    position_errors: NDArray[np.float64]
    rotation_errors: NDArray[np.float64]
    labels: NDArray[np.int64]
    alive: int
    evaluations: int
    candidates: int


def solve_wrist(
    model: WristModel,
    R: NDArray[np.float64],
    p: NDArray[np.float64],
    u: float,
    kappa: float,
    draws: int,
    tols: NDArray[np.float64],
    max_candidates: int,
) -> WristSolve:
    """One pose (R, p) of the tool frame; ``u`` the systematic resampling's uniform; ``tols``
    (merge, position, rotation, verify, duplicate) as in :class:`~armplan.ik.sir.SIROptions`."""
    out = solve_wrist_many(
        model, R[None], p[None], np.array([u]), kappa, draws, tols, max_candidates
    )
    return out[0]


def solve_wrist_many(
    model: WristModel,
    R: NDArray[np.float64],
    p: NDArray[np.float64],
    u: NDArray[np.float64],
    kappa: float,
    draws: int,
    tols: NDArray[np.float64],
    max_candidates: int,
) -> list[WristSolve]:
    """Poses (n, 3, 3), (n, 3) with their uniforms (n,): one :class:`WristSolve` each."""
    n = len(u)
    Q = np.zeros((n, CAPACITY, 6))
    pos, rot = np.zeros((n, CAPACITY)), np.zeros((n, CAPACITY))
    labels = np.zeros((n, CAPACITY), dtype=np.int64)
    stats = np.zeros((n, 4), dtype=np.int64)
    # fresh writable copies: a read-only array (a Pose's frozen rotation) is another numba
    # type, and each type is another ~35 s compile
    R = np.array(R, dtype=np.float64, order="C")
    p = np.array(p, dtype=np.float64, order="C")
    u = np.array(u, dtype=np.float64)
    tols = np.array(tols, dtype=np.float64)

    def run(start: int, stop: int) -> None:
        _poses(model.arrays, R, p, u, float(kappa), int(draws), tols, int(max_candidates),
               Q, pos, rot, labels, stats, start, stop)  # fmt: skip

    workers = max(1, min(_cores(), n // MIN_CHUNK))
    if workers <= 1:
        run(0, n)
    else:  # the kernel releases the GIL: one chunk of poses per core
        bounds = np.linspace(0, n, workers + 1).astype(int)
        with ThreadPoolExecutor(workers) as pool:
            list(pool.map(run, bounds[:-1], bounds[1:]))
    return [
        WristSolve(
            int(stats[i, 0]),
            Q[i, : max(stats[i, 0], 0)],
            pos[i, : max(stats[i, 0], 0)],
            rot[i, : max(stats[i, 0], 0)],
            labels[i, : max(stats[i, 0], 0)],
            int(stats[i, 1]),
            int(stats[i, 2]),
            int(stats[i, 3]),
        )
        for i in range(n)
    ]


def _cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


@numba.njit(cache=True, nogil=True)
def _poses(model, R, p, u, kappa, draws, tols, max_candidates, Q, pos, rot, labels, stats,
           start, stop):  # fmt: skip
    """Poses ``start`` to ``stop`` (one thread's chunk)."""
    for i in range(start, stop):
        _pose(model, R[i], p[i], u[i], kappa, draws, tols, max_candidates, Q[i], pos[i],
              rot[i], labels[i], stats[i])  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _cross(a, b):
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


@numba.njit(cache=True, nogil=True)
def _about(axis, u, v):
    """Subproblem 1 (wrist._about): the angle turning ``u`` about ``axis`` towards ``v``."""
    u_p = u - (u @ axis) * axis
    v_p = v - (v @ axis) * axis
    return math.atan2(_cross(u_p, v_p) @ axis, u_p @ v_p)


@numba.njit(cache=True, nogil=True)
def _rotation(axis, angle):
    """Rodrigues, as wrist._rotation writes it: I + sin K + (1 − cos) K²."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


@numba.njit(cache=True, nogil=True)
def _sigma(J):
    """Singular values and right vectors of a 3×3 Jacobian."""
    _, s, Vt = np.linalg.svd(np.ascontiguousarray(J))
    return s, Vt


@numba.njit(cache=True, nogil=True)
def _det(J):
    return (
        J[0, 0] * (J[1, 1] * J[2, 2] - J[1, 2] * J[2, 1])
        - J[0, 1] * (J[1, 0] * J[2, 2] - J[1, 2] * J[2, 0])
        + J[0, 2] * (J[1, 0] * J[2, 1] - J[1, 1] * J[2, 0])
    )


@numba.njit(cache=True, nogil=True)
def _newton_all(arm, goal, X, lo, hi):
    """Newton from every row of ``X`` (c, 3), in place; the residuals (c,)."""
    work, e, J, A, g, M, v, dx = scratch()
    err = np.empty(len(X))
    for i in range(len(X)):
        err[i] = newton_row(arm, goal, X[i], lo, hi, work, e, J, A, g, M, v, dx)
    return err


@numba.njit(cache=True, nogil=True)
def _jacobian(arm, goal, x):
    work, e, J = scratch()[:3]
    residual(arm, goal, x, work, e, J)
    return J


@numba.njit(cache=True, nogil=True)
def _pose(model, R_t, p_t, u, kappa, draws, tols, max_candidates, out_Q, out_pos, out_rot,
          out_labels, stats):  # fmt: skip
    """One pose: writes the solutions into the ``out_*`` rows and (count, alive, evaluations,
    candidates) into ``stats``; count :data:`DECLINED` where the numpy path must run."""
    (grid, height, distance, bounds, arm, tool, first, wrist_axes, rest, perp, point_tool, lower,
     upper, periodic, lo, hi, cell, axis1, origin1, e1, e2, half) = model  # fmt: skip
    merge, position_tol, rotation_tol, verify_tol, duplicate_tol = tols
    stats[0] = DECLINED
    goal = p_t + R_t @ point_tool
    d = goal - origin1
    if math.sqrt(np.sum(_cross(d, axis1) ** 2)) <= SHOULDER_TOL:
        return  # the shoulder's family
    goal_h, x, y = _dot3(d, axis1), _dot3(d, e1), _dot3(d, e2)
    goal_rho, goal_azimuth = math.sqrt(x * x + y * y), math.atan2(y, x)
    # level 0: weights from the height and distance errors in cells, systematic resampling
    n_grid = len(grid)
    weights = np.empty(n_grid)
    for i in range(n_grid):
        dh, dr = height[i] - goal_h, distance[i] - goal_rho
        ratio = math.sqrt(dh * dh + dr * dr) / max(bounds[i], BOUND_FLOOR)
        weights[i] = math.exp(-0.5 * (ratio / kappa) ** 2) if ratio <= MARGIN else 0.0
    cum = np.cumsum(weights)
    total = cum[n_grid - 1]
    if not total > 0:
        return  # no cell alive: the unreachable result
    counts = np.zeros(n_grid, dtype=np.int64)
    for r in range(draws):
        position = total * ((u + r) / draws)
        counts[min(np.searchsorted(cum, position, side="right"), n_grid - 1)] += 1
    alive = np.flatnonzero(counts > 0)
    stats[1] = len(alive)
    # non-maximum suppression, best weight first, each cell's estimate the weighted mean of
    # the cells touching it
    w = weights[alive]
    centres = grid[alive]
    order = np.argsort(-w, kind="mergesort")
    step = 2.0 * half * TOUCHING
    suppressed = np.zeros(len(alive), dtype=np.bool_)
    estimates = np.empty((len(alive), 2))
    n_est = 0
    for i in order:
        if suppressed[i]:
            continue
        mean = np.zeros(2)
        w_sum = 0.0
        for k in range(len(alive)):
            if (abs(centres[k, 0] - centres[i, 0]) <= step[0]
                    and abs(centres[k, 1] - centres[i, 1]) <= step[1]):  # fmt: skip
                suppressed[k] = True
                mean += w[k] * centres[k]
                w_sum += w[k]
        estimates[n_est] = mean / w_sum if w_sum > 0 else centres[i]
        n_est += 1
    estimates = estimates[:n_est]
    # θ1 in closed form, Newton from each start; from the quadrants of the cells it did not
    # explain
    cyl = (origin1, e1, e2)  # the azimuth's frame
    X = _aligned(arm, cyl, estimates, goal_azimuth, lo[0], hi[0], periodic[0])
    res = _newton_all(arm, goal, X, lo, hi)
    failed = np.empty((n_est * 4, 2))
    n_failed = 0
    for i in range(n_est):
        explained = False
        for k in range(len(X)):
            if (res[k] < ARM_TOL and abs(estimates[i, 0] - X[k, 1]) <= cell[0]
                    and abs(estimates[i, 1] - X[k, 2]) <= cell[1]):  # fmt: skip
                explained = True
                break
        if not explained:
            for s0 in (-QUADRANT, QUADRANT):
                for s1 in (-QUADRANT, QUADRANT):
                    failed[n_failed, 0] = estimates[i, 0] + s0 * cell[0]
                    failed[n_failed, 1] = estimates[i, 1] + s1 * cell[1]
                    n_failed += 1
    if n_failed:
        more = _aligned(arm, cyl, failed[:n_failed], goal_azimuth, lo[0], hi[0], periodic[0])
        more_res = _newton_all(arm, goal, more, lo, hi)
        X = np.concatenate((X, more))
        res = np.concatenate((res, more_res))
    evaluations = n_grid + NEWTON_EVALUATIONS * len(X)
    good = res < ARM_TOL
    X, res = X[good], res[good]
    keep = merge_flags(X, len(X), res, merge, 3)
    X, res = X[keep], res[keep]
    if len(X) == 0:
        return  # the unreachable result
    X, res = _across_axis(arm, goal, goal_rho, X, res, cell, lo, hi, merge)
    X, res = _partners(arm, goal, X, res, lo, hi)
    # one row per arm solution, compared modulo 2π on periodic joints
    X = X[merge_flags(canonical_rows(X, periodic), len(X), res, merge, 3)]
    # the wrist in closed form for each arm solution
    candidates, singular = _wrists(arm, wrist_axes, rest, perp, R_t, X)
    if singular or len(candidates) > max_candidates:
        return  # a wrist on its singular set (the family), or more than the caller allows
    stats[2] = evaluations
    stats[3] = len(candidates)
    # the FK check, merges, 2π copies and the check again, as solve_sir's
    R, p = np.empty((3, 3)), np.empty(3)
    t_rot, t_trans, t_axes, t_cols, t_fR, t_ft = tool
    m = len(candidates)
    errors = np.empty((m, 2))
    converged = np.zeros(m, dtype=np.bool_)
    for i in range(m):
        frame_pose(t_rot, t_trans, t_axes, t_cols, t_fR, t_ft, candidates[i], R, p)
        errors[i, 0], errors[i, 1] = pose_error(R_t, p_t, R, p)
        converged[i] = errors[i, 0] <= position_tol and errors[i, 1] <= rotation_tol
    C = candidates[converged]
    score = errors[converged, 0] + errors[converged, 1]
    C = C[merge_flags(canonical_rows(C, periodic), len(C), score, duplicate_tol, 6)]
    copies, _ = periodic_rows(C, len(C), lower, upper)
    count = 0
    a4, a5, a6 = wrist_axes[0], wrist_axes[1], wrist_axes[2]
    for i in range(len(copies)):
        q = copies[i]
        frame_pose(t_rot, t_trans, t_axes, t_cols, t_fR, t_ft, q, R, p)
        dp, angle = pose_error(R_t, p_t, R, p)
        if not (dp <= verify_tol and angle <= verify_tol):
            continue
        turned = _rotation(a5, q[4]) @ a6
        if math.atan2(math.sqrt(np.sum(_cross(a4, turned) ** 2)), abs(turned @ a4)) <= FAMILY_TOL:
            return  # on the wrist's singular set after all: the family
        if count == CAPACITY:
            return
        out_Q[count] = q
        out_pos[count], out_rot[count] = dp, angle
        out_labels[count] = _label(arm, first, q)
        count += 1
    if count:
        stats[0] = count


@numba.njit(cache=True, nogil=True)
def _aligned(arm, cyl, X2, goal_azimuth, window_lo, window_hi, periodic):
    """arm_geometry.aligned_starts: rows (k, 3) of (θ2, θ3) rows ``X2`` with θ1 turning the
    wrist centre's azimuth onto the target's, in the copies arm_geometry.theta_copies
    gives."""
    origin1, e1, e2 = cyl
    rows = np.empty((3 * len(X2), 3))
    m = 0
    x3, W = np.zeros(3), np.empty(3)
    R, axis_world, origin = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
    for i in range(len(X2)):
        x3[1], x3[2] = X2[i, 0], X2[i, 1]
        _wrist_centre(arm, x3, W, R, axis_world, origin)
        d = W - origin1
        theta = wrap(goal_azimuth - math.atan2(_dot3(d, e2), _dot3(d, e1)))
        if periodic:
            rows[m, 0], rows[m, 1], rows[m, 2] = theta, X2[i, 0], X2[i, 1]
            m += 1
            continue
        first = m
        nearest, gap = theta, np.inf
        for k in (-1.0, 0.0, 1.0):
            t = theta + k * TWO_PI
            if window_lo <= t <= window_hi:
                rows[m, 0], rows[m, 1], rows[m, 2] = t, X2[i, 0], X2[i, 1]
                m += 1
            elif max(window_lo - t, t - window_hi) < gap:
                nearest, gap = t, max(window_lo - t, t - window_hi)
        if m == first:  # no copy inside: the nearest, clipped into the window
            rows[m, 0] = min(max(nearest, window_lo), window_hi)
            rows[m, 1], rows[m, 2] = X2[i, 0], X2[i, 1]
            m += 1
    return rows[:m].copy()


@numba.njit(cache=True, nogil=True, inline="always")
def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@numba.njit(cache=True, nogil=True)
def _wrist_centre(arm, x, out, R, axis_world, origin):
    """The wrist centre (3,) at arm joints ``x`` into ``out``; on the way the arm's rotation,
    joint axes and origins into the scratch ``R``, ``axis_world``, ``origin`` (3, 3)."""
    rotations, translations, axes, columns, frame_R, frame_t, point_local = arm
    walk(rotations, translations, axes, columns, frame_R, frame_t, x, R, out, axis_world, origin)
    advance(out, R, point_local)


@numba.njit(cache=True, nogil=True)
def _across_axis(arm, goal, goal_rho, X, res, cell, lo, hi, merge):
    """sir_search._across_axis: the solutions across axis 1 (arm_geometry.other_side) of
    those whose (θ2, θ3) cell can reach the axis, merged."""
    seeds = np.empty((len(X), 3))
    n = 0
    for i in range(len(X)):
        J = _jacobian(arm, goal, X[i])
        lever_2 = math.sqrt(J[0, 1] ** 2 + J[1, 1] ** 2 + J[2, 1] ** 2)
        lever_3 = math.sqrt(J[0, 2] ** 2 + J[1, 2] ** 2 + J[2, 2] ** 2)
        up, down = X[i, 0] + math.pi, X[i, 0] - math.pi
        if goal_rho <= lever_2 * cell[0] + lever_3 * cell[1] and (up <= hi[0] or down >= lo[0]):
            seeds[n] = X[i]
            seeds[n, 0] = up if up <= hi[0] else down
            n += 1
    if n == 0:
        return X, res
    seeds = seeds[:n].copy()
    err = _newton_all(arm, goal, seeds, lo, hi)
    ok = err < ARM_TOL
    X, res = np.concatenate((X, seeds[ok])), np.concatenate((res, err[ok]))
    keep = merge_flags(X, len(X), res, merge, 3)
    return X[keep], res[keep]


@numba.njit(cache=True, nogil=True)
def _partners(arm, goal, X, res, lo, hi):
    """sir_search._partners: the solutions across a fold of the arm's map from those near
    it (mirrored by σ_min's slope; where that seed fails, PARTNER_STEPS both ways along the
    weakest direction)."""
    near = []
    sigma = []
    direction = []
    for i in range(len(X)):
        J = _jacobian(arm, goal, X[i])
        frobenius = math.sqrt(np.sum(J * J))
        if abs(_det(J)) > NEAR_SINGULAR * frobenius**3:
            continue
        s, Vt = _sigma(J)
        if s[2] < NEAR_SINGULAR * s[0]:
            near.append(i)
            sigma.append(s[2])
            direction.append(Vt[2].copy())
    if len(near) == 0:
        return X, res
    k = len(near)
    mirrors = np.empty((k, 3))
    for n in range(k):
        x, v = X[near[n]], direction[n]
        s_probe, _ = _sigma(_jacobian(arm, goal, x + FOLD_PROBE * v))
        slope = (s_probe[2] - sigma[n]) / FOLD_PROBE
        mirror = -2.0 * sigma[n] / slope if slope != 0 else 0.0
        mirrors[n] = x + min(max(mirror, -1.0), 1.0) * v
    err = _newton_all(arm, goal, mirrors, lo, hi)
    missed = np.flatnonzero(err >= ARM_TOL)
    steps = np.empty((len(missed) * len(_STEPS), 3))
    for n in range(len(missed)):
        x, v = X[near[missed[n]]], direction[missed[n]]
        for j in range(len(_STEPS)):
            steps[len(_STEPS) * n + j] = x + _STEPS[j] * v
    step_err = _newton_all(arm, goal, steps, lo, hi)
    found = np.concatenate((mirrors[err < ARM_TOL], steps[step_err < ARM_TOL]))
    found_err = np.concatenate((err[err < ARM_TOL], step_err[step_err < ARM_TOL]))
    return np.concatenate((X, found)), np.concatenate((res, found_err))


@numba.njit(cache=True, nogil=True)
def _wrists(arm, wrist_axes, rest, perp, R_t, X):
    """wrist.wrist_solutions for each arm solution: rows (m, 6), the + branches of all rows
    first, and whether a wrist lies on its singular set (then no rows)."""
    a4, a5, a6 = wrist_axes[0], wrist_axes[1], wrist_axes[2]
    rotations, translations, axes, columns, frame_R, frame_t, _ = arm
    R, p = np.empty((3, 3)), np.empty(3)
    n_x = len(X)
    Ms = np.empty((n_x, 3, 3))
    ds = np.empty((n_x, 3))
    gammas = np.empty(n_x)
    reach = np.zeros(n_x, dtype=np.bool_)
    c, y = a4 @ a5, a5 @ a6
    n_axis = _cross(a4, a5)
    for i in range(n_x):
        frame_pose(rotations, translations, axes, columns, frame_R, frame_t, X[i], R, p)
        M = (R.T @ R_t) @ rest.T
        d = M @ a6
        cross = _cross(a4, d)
        sine_sq = cross @ cross
        if math.atan2(math.sqrt(sine_sq), abs(d @ a4)) <= FAMILY_TOL:
            return np.empty((0, 6)), True
        gap = a4 - d
        numerator = sine_sq - (c - y) ** 2 - c * y * (gap @ gap)
        reach[i] = numerator >= -REACH_TOL
        gammas[i] = math.sqrt(max(numerator, 0.0)) / (1.0 - c * c)
        Ms[i], ds[i] = M, d
    rows = np.empty((2 * n_x, 6))
    m = 0
    for side in (1.0, -1.0):
        for i in range(n_x):
            if not reach[i]:
                continue
            d, M = ds[i], Ms[i]
            x = d @ a4
            alpha = (x - c * y) / (1.0 - c * c)
            beta = (y - c * x) / (1.0 - c * c)
            z = alpha * a4 + beta * a5 + (side * gammas[i]) * n_axis
            theta5 = _about(a5, a6, z)
            theta4 = _about(a4, z, d)
            R45 = _rotation(a4, theta4) @ _rotation(a5, theta5)
            theta6 = _about(a6, perp, (R45.T @ M) @ perp)
            rows[m, :3] = X[i]
            rows[m, 3], rows[m, 4], rows[m, 5] = theta4, theta5, theta6
            m += 1
    return rows[:m], False


@numba.njit(cache=True, nogil=True)
def _label(arm, first, q):
    """branches.branch_labels' code of ``q``: the shoulder's side, the elbow's, the wrist's."""
    R, p, W = np.empty((3, 3)), np.empty(3), np.empty(3)
    axis_world, origin = np.empty((3, 3)), np.empty((3, 3))
    _wrist_centre(arm, q, W, R, axis_world, origin)
    f_rot, f_trans, f_axes, f_cols, f_R, f_t = first
    frame_pose(f_rot, f_trans, f_axes, f_cols, f_R, f_t, q, R, p)
    S, E, y2 = origin[1], origin[2], axis_world[1]
    side = (W[0] - S[0]) * R[0, 0] + (W[1] - S[1]) * R[1, 0] + (W[2] - S[2]) * R[2, 0]
    back = 0 if side >= 0 else 1
    down = 0 if _cross(E - S, W - S) @ y2 >= 0 else 1
    t5 = wrap(q[4])
    wrist = 2 if abs(t5) < SINGULAR_WRIST else (0 if t5 > 0 else 1)
    return back * 6 + down * 3 + wrist


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
