"""The searches of the SIR solver: wrist-partitioned (a 2-D filter for the arm, then the wrist
in closed form) and generic (one filter over all joints).

Each returns candidate configurations (c, dof) with the filter statistics and the number of
particle evaluations. The wrist-partitioned search returns exact solutions (its arm refined
by Newton, its wrist solved); the generic and uniform ones return estimates located to a
cell of the last level, which :mod:`armplan.ik.sir` refines. Merging and checks happen there.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidArgumentError
from ..pose import Pose
from ..robot.model import Robot
from .arm_geometry import (
    aligned_starts,
    arm_cylinders,
    arm_points,
    arm_window,
    axis_1,
    cached,
    cross_rows,
    cylinder,
    cylinder_coordinates,
    level0_cylinders,
    other_side,
)
from .arm_kernel import ITERATIONS, ROUNDING, arm_chain, arm_newton
from .families import SHOULDER_TOL
from .grid_filter import MAX_PARTICLES, LevelStats, cluster_estimates, grid_filter
from .lm import Residual, minimise
from .solutions import canonical, merge_duplicates, search_bounds
from .structure import SphericalWrist
from .wrist import wrist_solutions

__all__ = [
    "ARM_TOL",
    "NEWTON_EVALUATIONS",
    "QUADRANT",
    "Candidates",
    "generic_search",
    "uniform_search",
    "wrist_search",
]


@dataclass(frozen=True)
class Candidates:
    """Candidate configurations (c, dof); ``refined`` when already exact (wrist path)."""

    Q: NDArray[np.float64]
    levels: tuple[LevelStats, ...]
    evaluations: int
    refined: bool = False
    best_q: NDArray[np.float64] | None = None  # lowest-error particle seen (for residuals)
    shoulder: bool = False  # the wrist centre on axis 1: Q are members of θ1-free families


def _angle_between(Ra: NDArray[np.float64], Rb: NDArray[np.float64]) -> NDArray[np.float64]:
    """Angles (M,) of Ra^T Rb for stacks (M, 3, 3), from the trace (cheap; fine for weights)."""
    cos = 0.5 * (np.einsum("nij,nij->n", Ra, Rb) - 1.0)
    return np.arccos(np.clip(cos, -1.0, 1.0))


# [m] an arm solution places the wrist centre this close: Newton iterates to rounding
# (~1e-15), so a row left above it stalled on a wrong point, though its pose may still pass
# the 1e-9 FK check (1e-10 m from axis 1, θ1 off by 0.2 rad moves the wrist centre 2e-11 m)
ARM_TOL = 1e-14


def _refine_point(
    robot: Robot,
    wrist: SphericalWrist,
    target_point: NDArray[np.float64],
    Q3: NDArray[np.float64],
    kernel: bool = True,
) -> tuple[NDArray, NDArray]:
    """Joints 1–3 placing the wrist centre at ``target_point``: rows (c, 3), residuals [m].

    Gauss–Newton on the square 3 × 3 system, damped from a row's first slow step
    (:func:`armplan.ik.lm.minimise` with ``gauss_newton=True``), to rounding
    (:data:`~armplan.ik.arm_kernel.ROUNDING`): by the compiled :mod:`armplan.ik.arm_kernel`
    or, without ``kernel``, in numpy."""
    lo, hi = arm_window(robot)
    if kernel:
        return arm_newton(arm_chain(robot, wrist), target_point, Q3, lo, hi)
    result = minimise(
        _arm_residual(robot, wrist, target_point),
        Q3,
        converged=lambda e, _rows: np.einsum("ni,ni->n", e, e) < ROUNDING**2,
        iterations=ITERATIONS,
        clip=lambda X: np.clip(X, lo, hi),
        gauss_newton=True,
    )
    return result.X, result.norms


def _arm_residual(
    robot: Robot, wrist: SphericalWrist, target_point: NDArray[np.float64]
) -> Residual:
    def residual(X: NDArray, _rows: NDArray) -> tuple[NDArray, NDArray]:
        Q = np.zeros((len(X), robot.dof))
        Q[:, :3] = X
        batch, axes = robot.chain.frame_batch_axes(Q, wrist.wrist_frame, 3)
        point = batch.position + batch.rotation @ wrist.point_in_wrist_frame
        J = np.stack([cross_rows(a, point - o) for a, o in axes], axis=2)
        return target_point - point, J

    return residual


NEAR_SINGULAR = 0.1  # σ_min / σ_max of the arm's Jacobian below this: look for a partner
PARTNER_STEPS = (1e-3, 1e-2, 0.1)  # [rad] along the weakest direction, both ways
FOLD_PROBE = 1e-4  # [rad] finite-difference step for σ_min's slope


def _partners(
    robot: Robot,
    wrist: SphericalWrist,
    target_point: NDArray[np.float64],
    Q3: NDArray[np.float64],
    residual: NDArray[np.float64],
    kernel: bool = True,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``Q3`` (c, 3) and its ``residual`` (c,) with the solutions found next to those near a
    singular set of the arm, and theirs.

    Two solutions on either side of a fold of the arm's map (the two elbow branches of an
    almost stretched arm) can lie in one filter cell, which yields one candidate: the other
    was missed (θ3 within 0.004 rad of the stretched arm lost half of OPW's 16 solutions;
    random poses lost 8 of 177,828). Where the Jacobian is nearly singular, the partner
    mirrors the solution across the fold: along the weakest direction v, σ_min falls
    linearly to 0 at the fold, t_s = −σ_min / (dσ_min/dt), so Newton starts from
    ``x + 2 t_s v`` (the slope by a finite difference of :data:`FOLD_PROBE`); where Newton
    from that seed fails (the linear model misplaced the partner), from :data:`PARTNER_STEPS`
    each way. The steps used to run for every row near a fold: on ~10,000 such rows (random,
    near-limit and regression poses) they never found a solution the mirror had not, at six
    Newton rows each, most of a pose's Newton work."""
    arm = _arm_residual(robot, wrist, target_point)
    _, J = arm(Q3, np.arange(len(Q3)))
    # screen: σ_min < 0.1 σ_max implies |det J| = σ1σ2σ3 < 0.1 σ_max³ <= 0.1 |J|_F³, so only
    # the rows failing that bound can be near a singular set and get an SVD
    frobenius = np.sqrt(np.einsum("nij,nij->n", J, J))
    maybe = np.flatnonzero(np.abs(np.linalg.det(J)) <= NEAR_SINGULAR * frobenius**3)
    if len(maybe) == 0:
        return Q3, residual
    _, sv_maybe, Vt_maybe = np.linalg.svd(J[maybe])
    close = sv_maybe[:, -1] < NEAR_SINGULAR * sv_maybe[:, 0]
    near = maybe[close]
    if len(near) == 0:
        return Q3, residual
    sv = np.zeros((len(Q3), 3))
    sv[near] = sv_maybe[close]
    v = Vt_maybe[close, -1, :]
    _, J_probe = arm(Q3[near] + FOLD_PROBE * v, near)
    slope = (np.linalg.svd(J_probe, compute_uv=False)[:, -1] - sv[near, -1]) / FOLD_PROBE
    mirror = np.clip(-2.0 * sv[near, -1] / np.where(slope == 0, np.inf, slope), -1.0, 1.0)
    found, err = _refine_point(robot, wrist, target_point, Q3[near] + mirror[:, None] * v, kernel)
    missed = err >= ARM_TOL
    steps = np.concatenate([PARTNER_STEPS, -np.asarray(PARTNER_STEPS)])
    seeds = (Q3[near][missed, None, :] + steps[None, :, None] * v[missed, None, :]).reshape(-1, 3)
    more, more_err = _refine_point(robot, wrist, target_point, seeds, kernel)
    return (
        np.concatenate([Q3, found[~missed], more[more_err < ARM_TOL]]),
        np.concatenate([residual, err[~missed], more_err[more_err < ARM_TOL]]),
    )


def _explained(
    estimates: NDArray[np.float64], solutions: NDArray[np.float64], cell: NDArray[np.float64]
) -> NDArray[np.bool_]:
    """Which (θ2, θ3) ``estimates`` (c, 2) have one of the arm ``solutions``' (θ2, θ3) (s, 2)
    within a cell of them in both joints: an estimate whose Newton row stalled, or walked off
    to a solution elsewhere, is still explained when another row found a solution by it."""
    near = np.abs(estimates[:, None, :] - solutions[None, :, :]) <= cell
    return np.all(near, axis=2).any(axis=1)


QUADRANT = 0.25  # [cells] a quadrant's centre from its cell's centre, per joint
NEWTON_EVALUATIONS = 10  # FK evaluations counted per Newton row (statistics only)


def _quadrants(X: NDArray[np.float64], cell: NDArray[np.float64]) -> NDArray[np.float64]:
    """The centres (4c, 2) of the quadrants of the (θ2, θ3) cells (size ``cell``) centred on
    the rows of ``X``: where Newton from a cell's estimate fails, or leaves the cell for a
    solution elsewhere, the cell may still hold a solution in a corner (by a joint limit, or
    next to another solution); a start within a quarter cell of it converges."""
    signs = np.array(np.meshgrid(*[(-QUADRANT, QUADRANT)] * 2, indexing="ij")).reshape(2, -1).T
    return (X[:, None, :] + signs[None, :, :] * cell).reshape(-1, 2)


def _blobs(out, kappa: float) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Representatives of the surviving cells and their SIR estimates (weighted means)."""
    weights = np.exp(-0.5 * np.sum((out.errors / kappa) ** 2, axis=1))
    return cluster_estimates(out.centres, out.problems, -weights, out.half_widths, weights)


def wrist_search(
    robot: Robot,
    wrist: SphericalWrist,
    target: Pose,
    schedule: Sequence[int],
    kappa: float,
    resampling: str,
    rng: np.random.Generator,
    draws: Sequence[int] | None = None,
    refine: bool = True,
    members: int = 8,
    merge: float = 1e-5,
    kernel: bool = True,
) -> Candidates:
    """Joints 1–3 place the wrist centre, then joints 4–6 give the orientation in closed form
    for each arm solution (:mod:`armplan.ik.wrist`).

    The arm: joint 1 turns everything after it about axis 1, so the wrist centre's height
    along axis 1 and its distance from it depend on θ2 and θ3 alone, and θ1 is the angle
    between the azimuths of the wrist centre at θ1 = 0 and of its target. The filter
    searches (θ2, θ3) on that height and distance (:func:`level0_cylinders`); each estimate
    gets θ1 in closed form (:func:`aligned_starts`, every copy inside Newton's window), and
    damped Newton on the three joints refines it (with ``refine``; without, the estimates are
    used as they are). A 3-D filter over θ1 as well could not tell θ1 apart where the wrist
    centre is near axis 1 (its cells' bounds are dominated by θ2 and θ3), and the slowest
    poses ran Newton from every cell along θ1 (see the CHANGELOG).

    The shoulder's singular set, decided as the wrist's: with the wrist centre at most
    :data:`SHOULDER_TOL` [m] from axis 1, θ1 is free; each distinct (θ2, θ3)
    then gives ``members`` values of θ1 spread over its limits, the wrist solved for each
    (``shoulder`` is set: the caller reports them as families). Farther from the axis the
    solutions are isolated, θ1 known to ~1e-15 m / the distance. Arm solutions closer than
    ``merge`` (SIR's ``duplicate_tol``) in every joint are one, the lowest-residual one kept,
    as in OPW: 1e-9 m from axis 1, two
    Newton rows ended 1.3e-6 rad apart in θ1 (rounding), and their wrists 1.02e-5 apart."""
    lo, hi = search_bounds(robot)
    goal = target.position + target.rotation @ wrist.point_in_tool
    (heights, distances), azimuths = cylinder_coordinates(cylinder(robot, wrist), goal[None])
    goal_h, goal_rho, goal_azimuth = float(heights[0]), float(distances[0]), float(azimuths[0])
    evaluations = 0

    def arm_error(
        centres: NDArray, _problems: NDArray, h: NDArray, level: int
    ) -> tuple[NDArray, NDArray]:
        if level == 0:  # the level-0 grid is the same for every pose: cached per robot
            height, distance, bounds = level0_cylinders(robot, wrist, centres, h)
        else:
            height, distance, _, levers = arm_cylinders(robot, wrist, centres)
            bounds = levers @ h
        dh, dr = height - goal_h, distance - goal_rho
        return np.sqrt(dh * dh + dr * dr)[:, None], bounds[:, None]

    arm = grid_filter(lo[1:3], hi[1:3], 1, arm_error, schedule, kappa, rng, resampling, draws)
    evaluations += sum(s.particles for s in arm.levels)
    best = np.zeros(robot.dof)
    best[:3] = _best_start(robot, wrist, arm.best, goal_azimuth)
    if len(arm.centres) == 0:
        return Candidates(np.empty((0, robot.dof)), arm.levels, evaluations, best_q=best)
    estimates = _blobs(arm, kappa)[1]
    # unrefined, the estimates are the answer: θ1 inside the limits, not Newton's window
    limits = None if refine else (robot.lower[:3], robot.upper[:3])
    starts = aligned_starts(robot, wrist, estimates, goal_azimuth, limits)
    if refine:
        Q3, residual = _refine_point(robot, wrist, goal, starts, kernel)
        cell = (hi[1:3] - lo[1:3]) / np.prod(schedule)
        failed = estimates[~_explained(estimates, Q3[residual < ARM_TOL, 1:], cell)]
        if len(failed):  # from the quadrants of their cells (see _quadrants)
            seeds = aligned_starts(robot, wrist, _quadrants(failed, cell), goal_azimuth)
            more, more_residual = _refine_point(robot, wrist, goal, seeds, kernel)
            Q3, residual = np.concatenate([Q3, more]), np.concatenate([residual, more_residual])
        evaluations += NEWTON_EVALUATIONS * len(Q3)
        if np.any(residual < np.inf):
            best[:3] = Q3[int(np.argmin(residual))]
        Q3, residual = Q3[residual < ARM_TOL], residual[residual < ARM_TOL]
        keep = merge_duplicates(Q3, merge, residual)  # rows reaching one solution: one row
        Q3, residual = Q3[keep], residual[keep]
        if len(Q3):
            Q3, residual = _across_axis(robot, wrist, goal, goal_rho, Q3, residual, cell, merge,
                                        kernel)  # fmt: skip
            Q3, residual = _partners(robot, wrist, goal, Q3, residual, kernel)
    else:
        Q3, residual = starts, np.zeros(len(starts))
    if len(Q3) == 0:
        return Candidates(np.empty((0, robot.dof)), arm.levels, evaluations, best_q=best)
    padded = np.zeros((len(Q3), robot.dof))
    padded[:, :3] = Q3
    shoulder = refine and _on_axis_1(robot, wrist, goal)
    if shoulder:  # any θ1 will do: one per (θ2, θ3), then spread
        distinct = Q3[merge_duplicates(canonical(robot, padded)[:, 1:3], merge, residual)]
        spread = np.linspace(robot.lower[0], robot.upper[0], members)
        Q3 = np.repeat(distinct, members, axis=0)
        Q3[:, 0] = np.tile(spread, len(distinct))
    else:
        Q3 = Q3[merge_duplicates(canonical(robot, padded)[:, :3], merge, residual)]

    padded = np.zeros((len(Q3), robot.dof))
    padded[:, :3] = Q3
    R_pre = robot.chain.frame_batch(padded, wrist.wrist_frame).rotation
    R_req = np.transpose(R_pre, (0, 2, 1)) @ target.rotation
    Q456, problems = wrist_solutions(wrist, R_req)
    Q = np.concatenate([Q3[problems], Q456], axis=1)
    return Candidates(Q, arm.levels, evaluations, refined=refine, best_q=best, shoulder=shoulder)


def _across_axis(
    robot: Robot,
    wrist: SphericalWrist,
    goal: NDArray[np.float64],
    goal_rho: float,
    Q3: NDArray[np.float64],
    residual: NDArray[np.float64],
    cell: NDArray[np.float64],
    merge: float,
    kernel: bool = True,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``Q3`` (c, 3) and its ``residual`` with the solutions across axis 1 from those whose
    cell can reach it, merged.

    The filter's distance from axis 1 folds where the arm passes through the axis: the
    solutions reaching the wrist centre's target from its side and from the other (θ1 + π,
    the arm leaning back over the axis) come within a cell of each other in (θ2, θ3) when
    the target is within a cell's reach of the axis, and one estimate stands for both (without
    this step, solutions within ~0.03 m of the axis were lost). Where the
    target's distance from the axis is at most what one cell of (θ2, θ3) moves the wrist
    centre (the levers of joints 2 and 3 at the solution times the cell), Newton starts from
    the solution turned by π about axis 1."""
    _, levers = arm_points(robot, wrist, Q3)
    near = goal_rho <= levers[:, 1] * cell[0] + levers[:, 2] * cell[1]
    seeds = other_side(robot, Q3[near])
    if len(seeds) == 0:
        return Q3, residual
    found, err = _refine_point(robot, wrist, goal, seeds, kernel)
    ok = err < ARM_TOL
    Q3, residual = np.concatenate([Q3, found[ok]]), np.concatenate([residual, err[ok]])
    keep = merge_duplicates(Q3, merge, residual)
    return Q3[keep], residual[keep]


def _best_start(
    robot: Robot, wrist: SphericalWrist, x2: NDArray[np.float64], goal_azimuth: float
) -> NDArray[np.float64]:
    """The filter's best (θ2, θ3) with its θ1 (the first copy; θ1 = 0 where none fits)."""
    rows = aligned_starts(robot, wrist, np.asarray(x2, dtype=np.float64)[None], goal_azimuth)
    return rows[0] if len(rows) else np.array([0.0, *x2])


def _on_axis_1(robot: Robot, wrist: SphericalWrist, point: NDArray[np.float64]) -> bool:
    """Whether ``point`` (the wrist centre's target) lies within SHOULDER_TOL [m] of axis 1."""
    axis, origin = axis_1(robot, wrist)
    return bool(np.linalg.norm(cross_rows((point - origin)[None], axis[None])) <= SHOULDER_TOL)


def _pose_error_fn(robot: Robot, frame_id: int, target: Pose, mask: NDArray[np.bool_]):
    """Each particle's (position, rotation) error and their bounds over a cell of half-widths
    ``h``; the masked components only (a free rotation: error 0). At the filter's level 0
    (``level == 0``: the same grid for every pose) the frame's poses and the position bounds
    are computed once per robot, frame and grid: on the UR5 that grid is 6⁶ = 46,656
    particles, most of a pose's FK work."""
    axes_kept = mask[:3]

    def poses_and_bounds(centres: NDArray, h: NDArray) -> tuple[NDArray, NDArray, NDArray, float]:
        b, levers, turns = robot.chain.frame_batch_levers(centres, frame_id)
        pos_bound = np.zeros(len(centres))
        for k in range(robot.dof):  # in joint order (the same bits as an explicit sum)
            pos_bound += levers[:, k] * h[k]
        rot_bound = sum(turns[k] * h[k] for k in range(robot.dof)) or 1.0
        return b.position, b.rotation, pos_bound, rot_bound

    def error(
        centres: NDArray, _problems: NDArray, h: NDArray, level: int = -1
    ) -> tuple[NDArray, NDArray]:
        if level == 0:
            key = ("grid", frame_id, len(centres), tuple(h.tolist()))
            position, rotation, pos_bound, rot_bound = cached(
                robot, key, lambda: poses_and_bounds(centres, h)
            )
        else:
            position, rotation, pos_bound, rot_bound = poses_and_bounds(centres, h)
        dp = np.linalg.norm((position - target.position)[:, axes_kept], axis=1)
        if mask[3]:
            rot = _angle_between(rotation, np.broadcast_to(target.rotation, rotation.shape))
        else:
            rot = np.zeros(len(centres))
        rot_bound = np.full(len(centres), float(rot_bound))
        return np.stack([dp, rot], axis=1), np.stack([pos_bound, rot_bound], axis=1)

    return error


def generic_search(
    robot: Robot,
    frame: str,
    target: Pose,
    schedule: Sequence[int],
    kappa: float,
    resampling: str,
    rng: np.random.Generator,
    draws: Sequence[int] | None = None,
    mask: NDArray[np.bool_] | None = None,
) -> Candidates:
    """One filter over all joints on the pose error, or its ``mask``ed part (UR5, Panda, a
    planar arm reaching a point, any chain)."""
    lo, hi = search_bounds(robot)
    fid = robot.frame_id(frame)
    error = _pose_error_fn(robot, fid, target, np.ones(6, bool) if mask is None else mask)
    out = grid_filter(lo, hi, 1, error, schedule, kappa, rng, resampling, draws)
    estimates = _blobs(out, kappa)[1] if len(out.centres) else np.empty((0, robot.dof))
    return Candidates(estimates, out.levels, sum(s.particles for s in out.levels), best_q=out.best)


def uniform_search(
    robot: Robot,
    frame: str,
    target: Pose,
    particles: int,
    rounds: int,
    kappa: float,
    rng: np.random.Generator,
    mask: NDArray[np.bool_] | None = None,
) -> Candidates:
    """Attempt 1 (the baseline): uniform random particles over the whole search window,
    weighted and resampled, then jittered by a Gaussian that shrinks each round."""
    if particles > MAX_PARTICLES:
        raise InvalidArgumentError(
            f"particles = {particles:,} is more than {MAX_PARTICLES:,} (each round holds "
            f"them all, ~{particles * 8 * (robot.dof + 6) / 2**30:.3g} GiB)"
        )
    lo, hi = search_bounds(robot)
    fid = robot.frame_id(frame)
    error = _pose_error_fn(robot, fid, target, np.ones(6, bool) if mask is None else mask)
    scale = np.array([0.3, 1.0])  # metres per radian weighting of the two components
    X = lo + (hi - lo) * rng.random((particles, robot.dof))
    spread = (hi - lo) / 4.0
    levels = []
    sigma = 1.0
    for r in range(rounds):
        e = error(X, np.zeros(len(X), dtype=np.intp), np.zeros(robot.dof))[0] / scale
        w = np.exp(-0.5 * np.sum(e**2, axis=1) / (kappa * sigma) ** 2)
        if not np.any(w > 0):
            w = np.exp(-0.5 * (np.sum(e**2, axis=1) - np.min(np.sum(e**2, axis=1))))
        w /= w.sum()
        positions = (rng.random() + np.arange(particles)) / particles
        idx = np.minimum(np.searchsorted(np.cumsum(w), positions, side="right"), particles - 1)
        unique = np.unique(idx)
        levels.append(LevelStats(r, 0, particles, len(unique), float(len(unique)) / particles))
        if r == rounds - 1:
            X = X[unique]
            break
        X = np.clip(X[idx] + rng.normal(size=X.shape) * spread, lo, hi)
        spread /= 3.0
        sigma /= 3.0
    return Candidates(X, tuple(levels), particles * rounds)
