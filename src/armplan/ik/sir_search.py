"""The searches of the SIR solver: wrist-partitioned (two 3-D filters) and generic (all joints).

Each returns candidate configurations (c, dof), roughly located (to a cell of the last
level), plus the filter statistics and the number of particle evaluations. Refinement,
merging and checks happen in :mod:`armplan.ik.sir`.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..pose import Pose
from ..robot.model import Robot
from .grid_filter import LevelStats, cluster_estimates, grid_filter
from .refine import log3_batch
from .solutions import canonical, merge_duplicates, search_bounds
from .structure import SphericalWrist

__all__ = ["Candidates", "generic_search", "uniform_search", "wrist_search"]


@dataclass(frozen=True)
class Candidates:
    """Candidate configurations (c, dof); ``refined`` when already exact (wrist path)."""

    Q: NDArray[np.float64]
    levels: tuple[LevelStats, ...]
    evaluations: int
    refined: bool = False
    best_q: NDArray[np.float64] | None = None  # lowest-error particle seen (for residuals)


def _angle_between(Ra: NDArray[np.float64], Rb: NDArray[np.float64]) -> NDArray[np.float64]:
    """Angles (M,) of Ra^T Rb for stacks (M, 3, 3), from the trace (cheap; fine for weights)."""
    cos = 0.5 * (np.einsum("nij,nij->n", Ra, Rb) - 1.0)
    return np.arccos(np.clip(cos, -1.0, 1.0))


MAX_STEP = 0.3  # largest Newton step per joint [rad]
Residual = Callable[[NDArray[np.float64], NDArray[np.intp]], tuple[NDArray, NDArray]]


def _newton3(
    residual: Residual,
    X: NDArray[np.float64],
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    iterations: int = 15,
) -> tuple[NDArray, NDArray]:
    """Damped Newton on 3 joints for many rows at once: ``residual(X_rows, rows) -> (e (m, 3),
    J (m, 3, 3))`` with ``de = -J dX``. Rows stop below 1e-12, or give up after 3 steps that
    cut the residual by < 10 % (pinned against a limit, or heading for a solution outside the
    limits). Returns the rows (c, 3) and their residual norms (c,)."""
    X = np.array(X, dtype=np.float64, copy=True)
    err = np.full(len(X), np.inf)
    stalls = np.zeros(len(X), dtype=np.intp)
    active = np.arange(len(X))
    for _ in range(iterations):
        e, J = residual(X[active], active)
        new = np.linalg.norm(e, axis=1)
        slow = new > 0.9 * err[active]
        stalls[active] = np.where(slow, stalls[active] + 1, 0)
        err[active] = new
        go = (new >= 1e-12) & (stalls[active] < 3)
        if not np.any(go):
            break
        active, e, J = active[go], e[go], J[go]
        lam = 1e-3 * err[active] ** 2 + 1e-12
        A = np.transpose(J, (0, 2, 1)) @ J + lam[:, None, None] * np.eye(3)
        dX = np.linalg.solve(A, np.einsum("nji,nj->ni", J, e)[:, :, None])[:, :, 0]
        dX *= np.minimum(1.0, MAX_STEP / np.maximum(np.abs(dX).max(axis=1), 1e-300))[:, None]
        X[active] = np.clip(X[active] + dX, lo, hi)
    return X, err


def _refine_point(
    robot: Robot, wrist: SphericalWrist, target_point: NDArray[np.float64], Q3: NDArray[np.float64]
) -> tuple[NDArray, NDArray]:
    """Joints 1–3 placing the wrist centre at ``target_point``: rows (c, 3), residuals [m]."""

    def residual(X: NDArray, _rows: NDArray) -> tuple[NDArray, NDArray]:
        Q = np.zeros((len(X), robot.dof))
        Q[:, :3] = X
        batch, axes = robot.chain.frame_batch_axes(Q, wrist.wrist_frame, 3)
        point = batch.position + batch.rotation @ wrist.point_in_wrist_frame
        J = np.stack([_cross_rows(a, point - o) for a, o in axes], axis=2)
        return target_point - point, J

    return _newton3(residual, Q3, robot.lower[:3], robot.upper[:3])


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
) -> Candidates:
    """Joints 1–3 place the wrist centre, then joints 4–6 give the orientation. With
    ``refine`` each half is refined by damped Newton before it is used (the wrist filter needs
    the exact arm), otherwise the filter's cell centres are returned as they are."""
    lo, hi = search_bounds(robot)
    w_local = wrist.point_in_wrist_frame
    goal = target.position + target.rotation @ wrist.point_in_tool
    evaluations = 0

    def arm_points(centres: NDArray) -> tuple[NDArray, NDArray]:
        """Wrist centres (M, 3) and lever arms (M, 3) of joints 1–3 about them."""
        Q = np.zeros((len(centres), robot.dof))
        Q[:, :3] = centres
        b, axes = robot.chain.frame_batch_axes(Q, wrist.wrist_frame, 3)
        point = b.position + b.rotation @ w_local
        levers = np.stack([_norm_cross(a, point - o) for a, o in axes], axis=1)
        return point, levers

    def arm_error(
        centres: NDArray, _problems: NDArray, h: NDArray, level: int
    ) -> tuple[NDArray, NDArray]:
        if level == 0:  # the level-0 grid is the same for every pose: cached per robot
            point, levers = _cached(robot, ("arm", len(centres)), lambda: arm_points(centres))
        else:
            point, levers = arm_points(centres)
        err = np.linalg.norm(point - goal, axis=1)
        return err[:, None], (levers @ h)[:, None]

    arm = grid_filter(lo[:3], hi[:3], 1, arm_error, schedule, kappa, rng, resampling, draws)
    evaluations += sum(s.particles for s in arm.levels)
    best = np.zeros(robot.dof)
    best[:3] = arm.best
    if len(arm.centres) == 0:
        return Candidates(np.empty((0, robot.dof)), arm.levels, evaluations, best_q=best)
    Q3 = _blobs(arm, kappa)[1]
    if refine:
        Q3, residual = _refine_point(robot, wrist, goal, Q3)
        evaluations += 10 * len(Q3)
        if np.any(residual < np.inf):
            best[:3] = Q3[int(np.argmin(residual))]
        Q3 = Q3[residual < 1e-9]
    if len(Q3) == 0:
        return Candidates(np.empty((0, robot.dof)), arm.levels, evaluations, best_q=best)
    padded = np.zeros((len(Q3), robot.dof))
    padded[:, :3] = Q3
    keep = merge_duplicates(canonical(robot, padded)[:, :3], 1e-7)
    Q3 = Q3[keep]

    padded = np.zeros((len(Q3), robot.dof))
    padded[:, :3] = Q3
    R_pre = robot.chain.frame_batch(padded, wrist.wrist_frame).rotation
    R_req = np.transpose(R_pre, (0, 2, 1)) @ target.rotation
    tool = robot.frame_id(wrist.tool_frame)
    start = robot.chain.joints[3].index

    def wrist_rotations(centres: NDArray) -> NDArray:
        Q = np.zeros((len(centres), robot.dof))
        Q[:, 3:] = centres
        return robot.chain.frame_batch_from(Q, tool, start).rotation

    def wrist_error(
        centres: NDArray, problems: NDArray, h: NDArray, level: int
    ) -> tuple[NDArray, NDArray]:
        if level == 0:  # one grid, repeated per arm solution: rotations cached per robot
            n_grid = len(centres) // len(Q3)
            grid = _cached(robot, ("wrist", n_grid), lambda: wrist_rotations(centres[:n_grid]))
            R_w = np.tile(grid, (len(Q3), 1, 1))
        else:
            R_w = wrist_rotations(centres)
        err = _angle_between(R_w, R_req[problems])[:, None]
        return err, np.full_like(err, float(np.sum(h)))

    hand = grid_filter(
        lo[3:], hi[3:], len(Q3), wrist_error, schedule, kappa, rng, resampling, draws
    )
    evaluations += sum(s.particles for s in hand.levels)
    best[3:] = hand.best
    if len(hand.centres) == 0:
        return Candidates(
            np.empty((0, robot.dof)), arm.levels + hand.levels, evaluations, best_q=best
        )
    keep, Q456 = _blobs(hand, kappa)
    problems = hand.problems[keep]
    if refine:
        Q456, residual = _refine_wrist(robot, tool, start, R_req[problems], Q456)
        evaluations += 10 * len(Q456)
        good = residual < 1e-11
        problems, Q456 = problems[good], Q456[good]
    Q = np.concatenate([Q3[problems], Q456], axis=1)
    return Candidates(Q, arm.levels + hand.levels, evaluations, refined=refine, best_q=best)


def _refine_wrist(
    robot: Robot, tool: int, start: int, R_req: NDArray[np.float64], Q456: NDArray[np.float64]
) -> tuple[NDArray, NDArray]:
    """Joints 4–6 giving the wrist rotation ``R_req`` (c, 3, 3) relative to the joint-4 frame:
    rows (c, 3), residual angles [rad]."""

    def residual(X: NDArray, rows: NDArray) -> tuple[NDArray, NDArray]:
        Q = np.zeros((len(X), robot.dof))
        Q[:, 3:] = X
        batch, axes = robot.chain.frame_batch_axes(Q, tool, 3, start)
        w, _ = log3_batch(R_req[rows] @ np.transpose(batch.rotation, (0, 2, 1)))
        return w, np.stack([a for a, _ in axes], axis=2)

    return _newton3(residual, Q456, robot.lower[3:], robot.upper[3:])


_CACHE: weakref.WeakKeyDictionary[Robot, dict[tuple, Any]] = weakref.WeakKeyDictionary()


def _cached(robot: Robot, key: tuple, make: Callable[[], Any]) -> Any:
    """Pose-independent arrays of a robot (the level-0 grids), computed once."""
    store = _CACHE.setdefault(robot, {})
    if key not in store:
        store[key] = make()
    return store[key]


def _cross_rows(a: NDArray, b: NDArray) -> NDArray:
    """a × b row by row for stacks (M, 3)."""
    return np.stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ],
        axis=1,
    )


def _norm_cross(a: NDArray, b: NDArray) -> NDArray:
    """|a × b| row by row for stacks (M, 3), without numpy.cross's overhead."""
    cx = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    cy = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    cz = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return np.sqrt(cx * cx + cy * cy + cz * cz)


def _pose_error_fn(robot: Robot, frame_id: int, target: Pose):
    revolute = np.array([j.kind == "revolute" for j in robot.chain.joints])

    def error(
        centres: NDArray, _problems: NDArray, h: NDArray, _level: int = 0
    ) -> tuple[NDArray, NDArray]:
        b, axes = robot.chain.frame_batch_axes(centres, frame_id, robot.dof)
        dp = np.linalg.norm(b.position - target.position, axis=1)
        rot = _angle_between(b.rotation, np.broadcast_to(target.rotation, b.rotation.shape))
        pos_bound = np.zeros(len(centres))
        for k, (axis, origin) in enumerate(axes):
            lever = _norm_cross(axis, b.position - origin) if revolute[k] else 1.0
            pos_bound += lever * h[k]
        rot_bound = np.full(len(centres), float(np.sum(h[revolute])) or 1.0)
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
) -> Candidates:
    """One filter over all joints on the full pose error (UR5, Panda, any chain)."""
    lo, hi = search_bounds(robot)
    fid = robot.frame_id(frame)
    out = grid_filter(
        lo, hi, 1, _pose_error_fn(robot, fid, target), schedule, kappa, rng, resampling, draws
    )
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
) -> Candidates:
    """Attempt 1 (the baseline): uniform random particles over the whole search window,
    weighted and resampled, then jittered by a Gaussian that shrinks each round."""
    lo, hi = search_bounds(robot)
    fid = robot.frame_id(frame)
    error = _pose_error_fn(robot, fid, target)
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
