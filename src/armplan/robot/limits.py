"""A robot's joint limits in armplan's coordinates: position and velocity limits per degree of
freedom, narrowed so that every mimic joint stays inside its own (a master may only move as
far as its followers can follow)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import URDFError
from .chain import Chain
from .joints import JointInfo

__all__ = ["joint_limits"]


def joint_limits(
    model: pin.Model, chain: Chain
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(lower, upper, velocity) (dof,) of ``chain``'s degrees of freedom, in armplan's
    coordinates ([rad] or [m]; [rad/s] or [m/s]): the model's, ±inf for an unbounded joint,
    each master's narrowed for its mimic joints. URDFError where a mimic joint cannot stay
    inside its limits for any value of its master."""
    lower, upper = np.empty(chain.dof), np.empty(chain.dof)
    for j in chain.joints:
        if j.unbounded:
            lower[j.idx_v], upper[j.idx_v] = -np.inf, np.inf
        else:
            lower[j.idx_v] = model.lowerPositionLimit[j.idx_q]
            upper[j.idx_v] = model.upperPositionLimit[j.idx_q]
    speeds = np.asarray(model.velocityLimit, dtype=np.float64)
    velocity = np.array([speeds[j.pin_v] for j in chain.joints])
    for follower in chain.mimic_joints:
        _narrow(model, follower, lower, upper, velocity)
    return lower, upper, velocity


def _narrow(
    model: pin.Model,
    follower: JointInfo,
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    velocity: NDArray[np.float64],
) -> None:
    """Narrow the master's ``lower``/``upper`` (and ``velocity``) limits in place so that the
    mimic joint ``follower`` stays inside its own."""
    c, m, o = follower.idx_v, follower.multiplier, follower.offset
    if follower.unbounded:
        lo, hi = -np.inf, np.inf
    else:
        lo = float(model.lowerPositionLimit[follower.idx_q])
        hi = float(model.upperPositionLimit[follower.idx_q])
    if m == 0.0:
        inside = lo <= o <= hi
    else:
        a, b = sorted(((lo - o) / m, (hi - o) / m))
        lower[c], upper[c] = max(lower[c], a), min(upper[c], b)
        inside = lower[c] <= upper[c]
        v = float(model.velocityLimit[follower.pin_v])
        if np.isfinite(v) and v > 0:
            velocity[c] = min(velocity[c], v / abs(m))
    if not inside:
        raise URDFError(
            f"mimic joint {follower.name!r} (= {m:g} · {follower.mimics} + {o:g}) cannot stay "
            f"inside its limits [{lo:g}, {hi:g}] for any value of {follower.mimics!r} in its own"
        )
