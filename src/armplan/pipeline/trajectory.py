"""A planned path timed within joint velocity and acceleration limits, by TOPP-RA.

TOPP-RA (``toppra``, Pham & Pham 2018) finds the time-optimal parameterisation of a given
geometric path under the limits: we give it the path, it gives the timing. A planner's path
is a polyline in joint space whose straight segments were checked collision-free; a smooth
trajectory through its corners cuts them, so:

1. the polyline is densified (points every :data:`DENSE_RAD` rad) and a cubic spline put
   through the points (``toppra.SplineInterpolator``, at rest at both ends), which stays
   within a fraction of a degree of the polyline except next to its corners;
2. TOPP-RA times it; the trajectory is sampled every ``dt`` and the samples re-checked, state
   by state and motion by motion, against the collision world
   (:func:`armplan.planning.checks.revalidate`);
3. if a sample or motion collides, the trajectory stops at every corner instead: each
   straight segment is timed on its own (rest to rest), which moves exactly along the
   checked path.

Circle joints (the planar arms' ±π joints) are unwrapped for the spline and wrapped back in
the samples. TOPP-RA enforces the limits at its grid points only: between them the spline's
curvature lets accelerations overshoot a little. The samples are re-checked and, where one
exceeds a limit, the whole trajectory is slowed uniformly by the factor k that brings it back
(times × k, so samples ``dt·k`` apart; velocities / k, accelerations / k²): every sample is
within the limits.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint
from numpy.typing import NDArray

from .._checks import frozen
from ..errors import InvalidArgumentError, PlanningError
from ..planning.checks import MotionChecker, revalidate

__all__ = ["DENSE_RAD", "Trajectory", "check_limits", "time_parameterise"]

DENSE_RAD = 0.05  # [rad] spacing of the densified polyline the spline goes through
GRID_POINTS = 1000  # TOPP-RA's grid points at least (its limits hold exactly there)
TINY_RAD = 1e-6  # [rad] a shorter path is timed in closed form (TOPP-RA fails on it)


@dataclass(frozen=True)
class Trajectory:
    """Samples of a timed trajectory: times (n,) [s], positions, velocities and accelerations
    (n, dof) [rad, rad/s, rad/s²]; ``duration`` [s]; ``method`` "spline" (smooth through the
    corners) or "stop_at_corners" (segment by segment, at rest at each waypoint);
    ``peak_ratio``: the largest |velocity| / limit or |acceleration| / limit over the
    samples."""

    times: NDArray[np.float64]
    positions: NDArray[np.float64]
    velocities: NDArray[np.float64]
    accelerations: NDArray[np.float64]
    duration: float
    method: str
    velocity_limits: NDArray[np.float64]
    acceleration_limits: NDArray[np.float64]

    @property
    def peak_ratio(self) -> float:
        v = np.abs(self.velocities) / self.velocity_limits
        a = np.abs(self.accelerations) / self.acceleration_limits
        return float(max(v.max(initial=0.0), a.max(initial=0.0)))

    @property
    def peak_velocities(self) -> NDArray[np.float64]:
        """Largest |velocity| of each joint [rad/s]."""
        return np.abs(self.velocities).max(axis=0)


def time_parameterise(
    checker: MotionChecker,
    path: NDArray[np.float64],
    velocity_limits: NDArray[np.float64],
    acceleration_limits: NDArray[np.float64],
    dt: float = 0.01,
) -> Trajectory:
    """The trajectory along ``path`` (k, dof) (see the module doc), sampled every ``dt`` s
    (``dt·k`` after a uniform slow-down), collision-free by ``checker``'s world.

    Raises:
        InvalidArgumentError: limits not positive and finite, or of the wrong length.
        PlanningError: TOPP-RA finds no parameterisation (never expected with positive
            limits and a path at rest at its ends).
    """
    dof = checker.space.robot.dof
    vmax = check_limits(velocity_limits, dof, "velocity_limits")
    amax = check_limits(acceleration_limits, dof, "acceleration_limits")
    if not (np.isfinite(dt) and dt > 0):
        raise InvalidArgumentError(f"dt must be > 0 s, got {dt}")
    points = _unwrapped(checker, np.asarray(path, dtype=np.float64))
    if len(points) < 2:  # already there: a trajectory of one sample
        q = checker.space.wrap(points[:1])
        zero = np.zeros_like(q)
        return Trajectory(
            frozen(np.zeros(1)), frozen(q), frozen(zero), frozen(zero), 0.0, "spline", vmax, amax
        )
    if np.abs(points[-1] - points[0]).max() + np.abs(np.diff(points, axis=0)).sum() < TINY_RAD:
        return _tiny(checker, points, vmax, amax)
    smooth = _timed([_densified(points)], vmax, amax, dt)
    samples = checker.space.wrap(smooth[1])
    if revalidate(checker, samples).valid:
        return _trajectory(smooth, samples, "spline", vmax, amax)
    corners = _timed([points[i : i + 2] for i in range(len(points) - 1)], vmax, amax, dt)
    return _trajectory(corners, checker.space.wrap(corners[1]), "stop_at_corners", vmax, amax)


def check_limits(values: Any, dof: int, name: str) -> NDArray[np.float64]:
    """``values`` as (dof,) limits, each finite and > 0 (InvalidArgumentError naming them)."""
    arr = np.asarray(values, dtype=np.float64).reshape(-1)
    if arr.shape != (dof,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise InvalidArgumentError(
            f"{name} must be {dof} finite values > 0, got {np.asarray(values).tolist()}"
        )
    return frozen(arr)


def _tiny(
    checker: MotionChecker,
    points: NDArray[np.float64],
    vmax: NDArray[np.float64],
    amax: NDArray[np.float64],
) -> Trajectory:
    """A path under :data:`TINY_RAD` (a start a rounding error from its goal): one straight
    move from the first to the last point, bang-bang at the acceleration limits (the
    slowest joint sets T = 2·sqrt(d/a)), sampled at its start, middle and end."""
    d = np.abs(points[-1] - points[0])
    T = float(2.0 * np.sqrt(np.max(d / amax)))
    mid = 0.5 * (points[0] + points[-1])
    positions = checker.space.wrap(np.stack([points[0], mid, points[-1]]))
    move = points[-1] - points[0]
    peak = move * (2.0 / T) if T > 0 else np.zeros_like(mid)
    push = move * (4.0 / T**2) if T > 0 else np.zeros_like(mid)
    velocities = np.stack([np.zeros_like(mid), peak, np.zeros_like(mid)])
    accelerations = np.stack([push, np.zeros_like(mid), -push])  # + to the middle, − after
    return Trajectory(
        frozen(np.array([0.0, T / 2, T])),
        frozen(positions),
        frozen(velocities),
        frozen(accelerations),
        T,
        "tiny",
        vmax,
        amax,
    )


def _unwrapped(checker: MotionChecker, path: NDArray[np.float64]) -> NDArray[np.float64]:
    """The path with circle joints unwrapped (continuous) and repeated points dropped."""
    points = path.copy()
    circles = checker.space.circle
    if circles.any():
        points[:, circles] = np.unwrap(points[:, circles], axis=0)
    keep = np.concatenate([[True], np.abs(np.diff(points, axis=0)).max(axis=1) > 1e-12])
    return points[keep]


def _densified(points: NDArray[np.float64]) -> NDArray[np.float64]:
    """The polyline through ``points`` with a point every :data:`DENSE_RAD` rad at most."""
    out = [points[:1]]
    for a, b in itertools.pairwise(points):
        n = max(1, int(np.ceil(np.abs(b - a).max() / DENSE_RAD)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


MAX_SAMPLES = 1_000_000  # samples of one trajectory at most (each a configuration and more)


def _timed(
    pieces: list[NDArray[np.float64]],
    vmax: NDArray[np.float64],
    amax: NDArray[np.float64],
    dt: float,
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Each piece (polyline) timed by TOPP-RA, rest to rest, one after the other; the pieces
    sampled every ``dt`` (and at each end): times, positions, velocities, accelerations."""
    times: list[NDArray] = []
    q: list[NDArray] = []
    qd: list[NDArray] = []
    qdd: list[NDArray] = []
    start = 0.0
    for piece in pieces:
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(piece, axis=0), axis=1))])
        # s in radians of joint travel, not normalised: q'(s) stays O(1) however short the
        # piece (normalised to [0, 1], a 1e-4 rad path left TOPP-RA without a solution)
        geometric = toppra.SplineInterpolator(s, piece, bc_type="clamped")
        constraints = [
            toppra.constraint.JointVelocityConstraint(np.stack([-vmax, vmax], axis=1)),
            toppra.constraint.JointAccelerationConstraint(np.stack([-amax, amax], axis=1)),
        ]
        grid = np.linspace(0.0, s[-1], max(GRID_POINTS, 4 * len(piece)))
        solver = toppra.algorithm.TOPPRA(
            constraints, geometric, gridpoints=grid, parametrizer="ParametrizeConstAccel"
        )
        timed = solver.compute_trajectory(0.0, 0.0)
        if timed is None:
            raise PlanningError("TOPP-RA found no time parameterisation of the path")
        duration = float(timed.duration)
        if duration / dt > MAX_SAMPLES:
            raise InvalidArgumentError(
                f"dt={dt:g} s samples the {duration:.3g} s trajectory {duration / dt:.3g} times; "
                f"at most {MAX_SAMPLES:,} samples: use dt >= {duration / MAX_SAMPLES:.3g} s"
            )
        t = np.unique(np.concatenate([np.arange(0.0, duration, dt), [duration]]))
        if times:
            t = t[1:]  # the previous piece ends where this one starts
        times.append(start + t)
        q.append(timed(t))
        qd.append(timed(t, 1))
        qdd.append(timed(t, 2))
        start += duration
    return np.concatenate(times), np.concatenate(q), np.concatenate(qd), np.concatenate(qdd)


def _trajectory(
    timed: tuple[NDArray, NDArray, NDArray, NDArray],
    positions: NDArray[np.float64],
    method: str,
    vmax: NDArray[np.float64],
    amax: NDArray[np.float64],
) -> Trajectory:
    times, _, qd, qdd = timed
    over_v = float((np.abs(qd) / vmax).max())
    over_a = float((np.abs(qdd) / amax).max())
    k = max(over_v, np.sqrt(over_a))
    k = 1.0 if k <= 1.0 else k * (1.0 + 1e-9)  # uniform slow-down where a sample overshoots
    return Trajectory(
        frozen(times * k),
        frozen(positions),
        frozen(qd / k),
        frozen(qdd / k**2),
        float(times[-1] * k),
        method,
        vmax,
        amax,
    )
