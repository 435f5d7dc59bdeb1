"""Conversions between rotation representations, in numpy.

Conventions, used everywhere in armplan:

* Quaternions are ordered **(w, x, y, z)** (scalar first), as ABB controllers and most papers
  write them. Pinocchio and Eigen store **(x, y, z, w)**; convert with :func:`wxyz_to_xyzw`
  and :func:`xyzw_to_wxyz` at that boundary only.
  Matrix → quaternion returns the representative with ``w >= 0``.
* ``"ZYX"`` Euler angles ``(a, b, c)`` mean ``R = Rz(a) @ Ry(b) @ Rx(c)`` (intrinsic z-y'-x'',
  i.e. yaw, pitch, roll). ``"ZYZ"`` angles mean ``R = Rz(a) @ Ry(b) @ Rz(c)``.
* Roll-pitch-yaw ``(r, p, y)`` is the URDF convention ``R = Rz(y) @ Ry(p) @ Rx(r)``: the ZYX
  angles in reverse order.

Gimbal lock (what the inverse conversions return there):

* ZYX at pitch ``b = ±π/2`` (``|cos b| < 1e-9``): only ``a - c`` (b = +π/2) or ``a + c``
  (b = −π/2) is determined; the conversion returns ``c = 0`` and puts the whole rotation about
  the vertical into ``a``. RPY likewise returns ``roll = 0``.
* ZYZ at ``b = 0`` or ``b = π`` (``sin b < 1e-9``): only ``a + c`` (b = 0) or ``a - c``
  (b = π) is determined; the conversion returns ``c = 0``.

The returned angles always reproduce the rotation; away from the singularities they are
unique with ``b`` in ``[-π/2, π/2]`` (ZYX) or ``[0, π]`` (ZYZ) and ``a, c`` in ``(-π, π]``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._checks import as_array
from .errors import InvalidArgumentError, QuaternionError, RotationError

__all__ = [
    "EULER_ORDERS",
    "GIMBAL_EPS",
    "check_rotation",
    "euler_from_matrix",
    "matrix_from_euler",
    "matrix_from_quaternion",
    "quaternion_from_matrix",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotation_angle",
    "wxyz_to_xyzw",
    "xyzw_to_wxyz",
]

EULER_ORDERS = ("ZYX", "ZYZ")
GIMBAL_EPS = 1e-9
# a quaternion within this of unit norm is rescaled silently: one printed to four decimals
# (pendants, papers, simulators) is off by up to 1e-4; farther off it is an error, not noise
QUATERNION_NORM_TOL = 1e-3
# a matrix within this of orthonormal (max |RᵀR − I|) is projected onto the nearest rotation
# silently: one printed or rounded (a 4×4 typed to 8 decimals) is off by up to ~1e-8; farther
# off it is an error. Kept as given, a rounded target was "unreachable" for every solver.
ROTATION_TOL = 1e-3

Matrix = NDArray[np.float64]


def rot_x(angle: float) -> Matrix:
    """Rotation matrix about x by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(angle: float) -> Matrix:
    """Rotation matrix about y by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(angle: float) -> Matrix:
    """Rotation matrix about z by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def wxyz_to_xyzw(q_wxyz: ArrayLike) -> NDArray[np.float64]:
    """Reorder a quaternion from (w, x, y, z) to Pinocchio/Eigen's (x, y, z, w)."""
    q = as_array(q_wxyz, (4,), "quaternion (w, x, y, z)")
    return np.array([q[1], q[2], q[3], q[0]])


def xyzw_to_wxyz(q_xyzw: ArrayLike) -> NDArray[np.float64]:
    """Reorder a quaternion from Pinocchio/Eigen's (x, y, z, w) to (w, x, y, z)."""
    q = as_array(q_xyzw, (4,), "quaternion (x, y, z, w)")
    return np.array([q[3], q[0], q[1], q[2]])


def matrix_from_quaternion(q_wxyz: ArrayLike, normalize: bool = False) -> Matrix:
    """Rotation matrix of a unit quaternion given as **(w, x, y, z)**.

    A norm within :data:`QUATERNION_NORM_TOL` (1e-3) of 1 is rescaled silently, so values
    printed to four or five decimals are taken as meant. The norm is computed after scaling by
    the largest component, so neither 1e200 nor 1e-160 components overflow or vanish.

    Args:
        q_wxyz: quaternion, scalar first.
        normalize: rescale any non-zero quaternion, however far its norm is from 1.

    Raises:
        QuaternionError: zero quaternion, or norm off unit by more than 1e-3 without
            ``normalize``.
    """
    given = as_array(q_wxyz, (4,), "quaternion (w, x, y, z)")
    largest = float(np.max(np.abs(given)))
    if largest == 0.0:
        raise QuaternionError("quaternion (w, x, y, z) is zero; a rotation needs a unit quaternion")
    q = given / largest
    norm = float(np.linalg.norm(q))
    if abs(norm * largest - 1.0) > QUATERNION_NORM_TOL and not normalize:
        shown = ", ".join(f"{v:.10g}" for v in given)
        raise QuaternionError(
            f"quaternion (w, x, y, z) = [{shown}] has norm {norm * largest:.9g};"
            f" it must be 1 within {QUATERNION_NORM_TOL:g}, unless normalisation is asked for"
        )
    w, x, y, z = q / norm
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def quaternion_from_matrix(rotation: ArrayLike) -> NDArray[np.float64]:
    """Unit quaternion **(w, x, y, z)** of a rotation matrix, with ``w >= 0`` (Shepperd)."""
    R = as_array(rotation, (3, 3), "rotation")
    trace = R[0, 0] + R[1, 1] + R[2, 2]
    diag = (R[0, 0], R[1, 1], R[2, 2])
    if trace >= max(diag):
        s = 2.0 * math.sqrt(max(1.0 + trace, 0.0))
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif diag[0] >= diag[1] and diag[0] >= diag[2]:
        s = 2.0 * math.sqrt(max(1.0 + R[0, 0] - R[1, 1] - R[2, 2], 0.0))
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif diag[1] >= diag[2]:
        s = 2.0 * math.sqrt(max(1.0 - R[0, 0] + R[1, 1] - R[2, 2], 0.0))
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(max(1.0 - R[0, 0] - R[1, 1] + R[2, 2], 0.0))
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    out = np.asarray(q)
    out /= np.linalg.norm(out)
    return -out if out[0] < 0 else out


def check_rotation(
    rotation: ArrayLike, name: str = "rotation", tol: float = ROTATION_TOL
) -> Matrix:
    """Return ``rotation`` as a (3, 3) rotation: as given when orthonormal to rounding, else
    the nearest rotation (polar decomposition, ``U Vᵀ`` of its SVD) when within ``tol``.

    Raises:
        RotationError: ``|R^T R - I|`` exceeds ``tol`` or the determinant is not +1.
    """
    R = as_array(rotation, (3, 3), name)
    ortho = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if ortho > tol:
        raise RotationError(f"{name} is not orthonormal: max |R^T R - I| = {ortho:.3g} > {tol:g}")
    det = float(np.linalg.det(R))
    if det < 0:
        raise RotationError(
            f"{name} has determinant {det:.6g}; a rotation needs +1 (is it a reflection?)"
        )
    if ortho > 1e-14:  # rounded: the nearest rotation, so poses and IK targets are exact
        U, _, Vt = np.linalg.svd(R)
        R = U @ Vt
    return R


def matrix_from_euler(angles: ArrayLike, order: str = "ZYX") -> Matrix:
    """Rotation matrix of Euler angles ``(a, b, c)`` [rad] in ``order`` ("ZYX" or "ZYZ")."""
    a, b, c = as_array(angles, (3,), "euler angles")
    if order == "ZYX":
        return rot_z(a) @ rot_y(b) @ rot_x(c)
    if order == "ZYZ":
        return rot_z(a) @ rot_y(b) @ rot_z(c)
    raise InvalidArgumentError(f"euler order {order!r} is not supported; use one of {EULER_ORDERS}")


def euler_from_matrix(rotation: ArrayLike, order: str = "ZYX") -> NDArray[np.float64]:
    """Euler angles ``(a, b, c)`` [rad] of a rotation matrix; see the module doc for gimbal lock."""
    R = as_array(rotation, (3, 3), "rotation")
    if order == "ZYX":
        cb = math.hypot(R[0, 0], R[1, 0])
        b = math.atan2(-R[2, 0], cb)
        if cb < GIMBAL_EPS:
            return np.array([math.atan2(-R[0, 1], R[1, 1]), b, 0.0])
        return np.array([math.atan2(R[1, 0], R[0, 0]), b, math.atan2(R[2, 1], R[2, 2])])
    if order == "ZYZ":
        sb = math.hypot(R[0, 2], R[1, 2])
        b = math.atan2(sb, R[2, 2])
        if sb < GIMBAL_EPS:
            return np.array([math.atan2(-R[0, 1], R[1, 1]), b, 0.0])
        return np.array([math.atan2(R[1, 2], R[0, 2]), b, math.atan2(R[2, 1], -R[2, 0])])
    raise InvalidArgumentError(f"euler order {order!r} is not supported; use one of {EULER_ORDERS}")


def rotation_angle(rotation: ArrayLike) -> float:
    """Angle [rad] in ``[0, π]`` of a rotation matrix, accurate near 0 and near π."""
    R = np.asarray(rotation, dtype=np.float64)
    sin_twice = math.sqrt(
        (R[2, 1] - R[1, 2]) ** 2 + (R[0, 2] - R[2, 0]) ** 2 + (R[1, 0] - R[0, 1]) ** 2
    )
    cos_twice = R[0, 0] + R[1, 1] + R[2, 2] - 1.0
    return math.atan2(sin_twice, cos_twice)
