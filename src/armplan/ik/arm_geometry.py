"""The geometry of a wrist-partitioned arm (joints 1–3 placing the wrist centre) that SIR's
search and its compiled kernel share: where Newton may step (:func:`arm_window`), axis 1
(:func:`axis_1`), and the wrist centre's cylindrical coordinates about axis 1
(:class:`Cylinder`). Joint 1 turns everything after it about axis 1, so the wrist centre's
height along the axis and its distance from it depend on θ2 and θ3 alone, and θ1 only adds
to its azimuth: the filter searches (θ2, θ3) on the first two (:func:`level0_cylinders`) and
θ1 follows in closed form (:func:`aligned_starts`). Lengths in metres, angles in radians,
points in the robot's base frame.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._checks import frozen
from ..angles import TWO_PI, wrap_angle
from ..robot.model import Robot
from .lm import LM
from .solutions import periodic_mask
from .structure import SphericalWrist
from .wrist import perpendicular

__all__ = [
    "LIMIT_SLACK",
    "Cylinder",
    "aligned_starts",
    "arm_cylinders",
    "arm_points",
    "arm_window",
    "axis_1",
    "cached",
    "cross_rows",
    "cylinder",
    "cylinder_coordinates",
    "level0_cylinders",
    "norm_cross",
    "other_side",
    "theta_copies",
]


LIMIT_SLACK = LM.max_step  # [rad] Newton may step this far beyond a limit (limits apply after)


def arm_window(robot: Robot) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Where the arm's Newton steps may go: the limits of joints 1–3 widened by
    :data:`LIMIT_SLACK`. Clipped at the limits themselves, a row heading for a solution
    3e-4 rad inside a limit overshot, was pinned there and stalled (the solution was lost);
    solutions beyond the limits are dropped afterwards with the others."""
    return robot.lower[:3] - LIMIT_SLACK, robot.upper[:3] + LIMIT_SLACK


def arm_points(
    robot: Robot, wrist: SphericalWrist, centres: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Wrist centres (M, 3) at arm joints ``centres`` (M, 3), and the lever arms (M, 3) of
    joints 1–3 about them."""
    Q = np.zeros((len(centres), robot.dof))
    Q[:, :3] = centres
    b, axes = robot.chain.frame_batch_axes(Q, wrist.wrist_frame, 3)
    point = b.position + b.rotation @ wrist.point_in_wrist_frame
    levers = np.stack([norm_cross(a, point - o) for a, o in axes], axis=1)
    return point, levers


def axis_1(robot: Robot, wrist: SphericalWrist) -> tuple[NDArray[np.float64], NDArray]:
    """Axis 1's unit direction and a point on it (cached)."""

    def line() -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        zero = np.zeros((1, robot.dof))
        _, axes = robot.chain.frame_batch_axes(zero, wrist.wrist_frame, 1)
        return axes[0][0][0], axes[0][1][0]

    return cached(robot, ("axis 1",), line)


_CACHE: weakref.WeakKeyDictionary[Robot, dict[tuple, Any]] = weakref.WeakKeyDictionary()


def cached(robot: Robot, key: tuple, make: Callable[[], Any]) -> Any:
    """Pose-independent arrays of a robot (the level-0 grids), computed once."""
    store = _CACHE.setdefault(robot, {})
    if key not in store:
        store[key] = make()
    return store[key]


def cross_rows(a: NDArray, b: NDArray) -> NDArray:
    """a × b row by row for stacks (M, 3)."""
    return np.stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ],
        axis=1,
    )


def norm_cross(a: NDArray, b: NDArray) -> NDArray:
    """|a × b| row by row for stacks (M, 3), without numpy.cross's overhead."""
    cx = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    cy = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    cz = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return np.sqrt(cx * cx + cy * cy + cz * cz)


@dataclass(frozen=True)
class Cylinder:
    """Axis 1 (unit ``axis`` through ``origin`` [m], in the base frame) with two unit vectors
    completing a right-handed frame (``e1``, ``e2``, ``axis``): a point's height along the
    axis [m], distance from it [m] and azimuth [rad] (from ``e1`` towards ``e2``), which θ1
    increases one for one. The arrays are read-only (it is cached per robot)."""

    axis: NDArray[np.float64]
    origin: NDArray[np.float64]
    e1: NDArray[np.float64]
    e2: NDArray[np.float64]


def cylinder(robot: Robot, wrist: SphericalWrist) -> Cylinder:
    """The :class:`Cylinder` of ``robot``'s axis 1 (cached)."""

    def make() -> Cylinder:
        axis, origin = axis_1(robot, wrist)
        e1 = perpendicular(axis)
        e2 = cross_rows(axis[None], e1[None])[0]
        return Cylinder(frozen(axis), frozen(origin), frozen(e1), frozen(e2))

    return cached(robot, ("cylinder",), make)


def cylinder_coordinates(
    cyl: Cylinder, W: NDArray[np.float64]
) -> tuple[tuple[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]:
    """((height, distance), azimuth), each (M,), of the points ``W`` (M, 3) about axis 1."""
    d = W - cyl.origin
    height = d @ cyl.axis
    x, y = d @ cyl.e1, d @ cyl.e2
    return (height, np.sqrt(x * x + y * y)), np.arctan2(y, x)


def arm_cylinders(
    robot: Robot, wrist: SphericalWrist, X2: NDArray[np.float64]
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Height (M,), distance (M,) and azimuth (M,) about axis 1 of the wrist centre at
    θ1 = 0 and (θ2, θ3) = ``X2`` (M, 2), with the levers (M, 2) of joints 2 and 3 about it."""
    X3 = np.zeros((len(X2), 3))
    X3[:, 1:] = X2
    point, levers = arm_points(robot, wrist, X3)
    (height, distance), azimuth = cylinder_coordinates(cylinder(robot, wrist), point)
    return height, distance, azimuth, levers[:, 1:]


def level0_cylinders(
    robot: Robot, wrist: SphericalWrist, grid: NDArray[np.float64], half: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Height, distance (:func:`arm_cylinders`) and error bounds (the levers times the cells'
    half-widths ``half``) of the level-0 ``grid`` (N, 2), the same for every pose: cached
    per robot and grid (the numpy path and :mod:`armplan.ik.sir_kernel` share them)."""

    def make() -> tuple[NDArray, NDArray, NDArray]:
        height, distance, _, levers = arm_cylinders(robot, wrist, grid)
        return height, distance, levers @ half

    return cached(robot, ("arm", len(grid), tuple(half.tolist())), make)


def aligned_starts(
    robot: Robot,
    wrist: SphericalWrist,
    X2: NDArray[np.float64],
    goal_azimuth: float,
    window: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None,
) -> NDArray[np.float64]:
    """Starts (k, 3) of (θ2, θ3) rows ``X2`` (m, 2): θ1 turning the wrist centre's azimuth
    onto the target's (``goal_azimuth`` [rad]), rows in order. θ1's copies 2π apart inside
    ``window`` (default Newton's, :func:`arm_window`) each give a start, the lowest first;
    none inside: the nearest, clipped into it; a periodic θ1 (searched modulo 2π): the one
    in [−π, π). A row whose wrist centre lies on axis 1 (azimuth 0 by convention) gets the
    target's azimuth."""
    if len(X2) == 0:
        return np.empty((0, 3))
    lo, hi = arm_window(robot) if window is None else window
    periodic = bool(periodic_mask(robot)[0])
    _, _, azimuth, _ = arm_cylinders(robot, wrist, X2)
    rows = []
    for theta, x in zip(wrap_angle(goal_azimuth - azimuth), X2, strict=True):
        for t in theta_copies(float(theta), float(lo[0]), float(hi[0]), periodic):
            rows.append((t, x[0], x[1]))
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


def theta_copies(theta: float, lo: float, hi: float, periodic: bool) -> list[float]:
    """``theta`` [rad] in [−π, π) and its copies 2π apart that lie in [lo, hi], the lowest
    first (see :func:`aligned_starts`)."""
    if periodic:
        return [theta]
    copies = [theta + k * TWO_PI for k in (-1, 0, 1)]
    inside = [t for t in copies if lo <= t <= hi]
    if inside:
        return inside
    nearest = min(copies, key=lambda t: max(lo - t, t - hi))
    return [min(max(nearest, lo), hi)]


def other_side(robot: Robot, Q3: NDArray[np.float64]) -> NDArray[np.float64]:
    """The rows of ``Q3`` (c, 3) with θ1 turned by π, where that stays inside Newton's
    window (else by −π; rows where neither does are left out)."""
    lo, hi = arm_window(robot)
    up, down = Q3[:, 0] + np.pi, Q3[:, 0] - np.pi
    out = Q3.copy()
    out[:, 0] = np.where(up <= hi[0], up, down)
    return out[(up <= hi[0]) | (down >= lo[0])]
