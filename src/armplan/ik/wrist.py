"""The orientation half of a spherical wrist in closed form, its singular set decided on purpose.

With the wrist centre placed (joints 1–3), joints 4–6 must turn the joint-4 frame (at θ4 = 0)
into the required rotation ``R_req``. In that frame, with the axes ``a4, a5, a6`` and the tool's
rotation ``R0`` at zero wrist angles (:class:`~armplan.ik.structure.SphericalWrist`),
``R_req = e^[a4]θ4 · e^[a5]θ5 · e^[a6]θ6 · R0``. Axis 6 does not move itself, so θ4 and θ5 must
carry ``a6`` onto ``d = R_req R0ᵀ a6``: Paden–Kahan subproblem 2, with an intermediate vector
``z = e^[a5]θ5 a6`` on both cones, two branches ``±γ``; then θ5 and θ4 are subproblem 1
(``a6 → z`` about a5, ``z → d`` about a4), and θ6 is subproblem 1 on a vector perpendicular to a6.

The singular set: ``z`` parallel to a4 (the IRB 120 at θ5 = 0), where θ4 and θ6 turn about one
line and only θ4 − s·θ6 is fixed. The distance to it is ``δ``, the angle between ``d`` and the
line of a4 (the rotated a6 makes that angle with a4, whatever θ4). The rule:

- ``δ > family_tol``: two isolated branches, each exact. θ4 comes from components of size ~δ,
  so it is known to ~1e-16/δ rad, and the pose to rounding: SIR's Newton steps, by contrast,
  stalled in the flat valley next to the singularity (δ from 1e-9 to 1e-6 came back
  "unreachable").
- ``δ <= family_tol``: the family. One member is returned, on the singular set exactly (γ = 0,
  θ4 = 0, θ6 from the rest), whose pose error is at most δ (+ rounding);
  :func:`~armplan.ik.families.find_families` then spreads members along it. The two isolated
  branches at such a δ lie within δ of the family and are not listed apart.

``family_tol`` defaults to a tenth of the solvers' FK verification bound (1e-9 rad): a family
member then reproduces the pose within that bound with room to spare.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .structure import SphericalWrist

__all__ = ["FAMILY_TOL", "singular_distance", "wrist_solutions"]

FAMILY_TOL = 1e-10  # [rad] at or below this distance from the singular set, a family
REACH_TOL = 1e-12  # subproblem 2's discriminant above -this: the cones meet (rounding)


def wrist_solutions(
    wrist: SphericalWrist, R_req: NDArray[np.float64], family_tol: float = FAMILY_TOL
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """The wrist angles (m, 3) reaching each required rotation of ``R_req`` (k, 3, 3) and the
    row of ``R_req`` each answers (m,) (see the module doc; :func:`singular_distance` tells
    the family members). Angles are in (-π, π]; limits are applied by the caller."""
    a4, a5, a6 = wrist.axes
    M = R_req @ wrist.rest.T  # (k, 3, 3): e^[a4]θ4 e^[a5]θ5 e^[a6]θ6
    d = M @ a6  # (k, 3): where axis 6 must point
    cross = _cross(a4, d)
    delta = np.arctan2(np.linalg.norm(cross, axis=1), np.abs(d @ a4))
    singular = delta <= family_tol
    # subproblem 2: z = α a4 + β a5 ± γ (a4 × a5) with a4·z = x := a4·d, a5·z = y := a5·a6
    # and |z| = 1: γ²(1 − c²)² = 1 − c² − x² − y² + 2cxy, written as
    # |a4 × d|² − (c − y)² − cy·|a4 − d|², which keeps its digits next to the singular set
    # (there 1 − x² loses all of them: δ = 1e-9 would give γ = 0, the wrong branch)
    c, y = float(a4 @ a5), float(a5 @ a6)
    x = d @ a4
    n = _cross(a4, a5)
    alpha = (x - c * y) / (1.0 - c * c)
    beta = (y - c * x) / (1.0 - c * c)
    sine_sq = np.einsum("ij,ij->i", cross, cross)
    gap_sq = np.einsum("ij,ij->i", a4 - d, a4 - d)
    numerator = sine_sq - (c - y) ** 2 - c * y * gap_sq
    reach = (numerator >= -REACH_TOL) | singular
    gamma = np.sqrt(np.clip(numerator, 0.0, None)) / (1.0 - c * c)
    gamma[singular] = 0.0
    rows, signs = [], []
    for branch in (1.0, -1.0):
        take = np.flatnonzero(reach & ((branch > 0) | ~singular))  # one member per family
        rows.append(take)
        signs.append(np.full(len(take), branch))
    row = np.concatenate(rows)
    side = np.concatenate(signs)
    z = alpha[row, None] * a4 + beta[row, None] * a5 + (side * gamma[row])[:, None] * n
    theta5 = _about(a5, np.broadcast_to(a6, z.shape), z)
    theta4 = np.where(singular[row], 0.0, _about(a4, z, d[row]))
    R45 = _rotation(a4, theta4) @ _rotation(a5, theta5)
    rest = np.transpose(R45, (0, 2, 1)) @ M[row]  # e^[a6]θ6
    u = perpendicular(a6)
    theta6 = _about(a6, np.broadcast_to(u, z.shape), rest @ u)
    return np.stack([theta4, theta5, theta6], axis=1), row.astype(np.intp)


def singular_distance(wrist: SphericalWrist, Q456: NDArray[np.float64]) -> NDArray[np.float64]:
    """δ (m,) [rad] of wrist angles (m, 3): the angle between axis 4 and the line of axis 6 as
    θ5 turns it (θ4 turns both alike, θ6 neither)."""
    a4, a5, a6 = wrist.axes
    turned = _rotation(a5, Q456[:, 1]) @ a6
    return np.asarray(np.arctan2(np.linalg.norm(_cross(a4, turned), axis=1), np.abs(turned @ a4)))


def _about(
    axis: NDArray[np.float64], u: NDArray[np.float64], v: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Subproblem 1: the angles (m,) turning each ``u`` (m, 3) about the unit ``axis`` towards
    ``v`` (m, 3), from their parts perpendicular to it."""
    u_p = u - np.outer(u @ axis, axis)
    v_p = v - np.outer(v @ axis, axis)
    return np.arctan2(_cross(u_p, v_p) @ axis, np.einsum("ij,ij->i", u_p, v_p))


def _cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """a × b over the last axis (rows broadcast), without numpy.cross's overhead."""
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def _rotation(axis: NDArray[np.float64], angles: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rotations (m, 3, 3) by ``angles`` about the unit ``axis`` (Rodrigues)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


def perpendicular(axis: NDArray[np.float64]) -> NDArray[np.float64]:
    """A unit vector perpendicular to the unit ``axis``."""
    other = np.eye(3)[int(np.argmin(np.abs(axis)))]
    u = _cross(axis, other)
    return np.asarray(u / np.linalg.norm(u))
