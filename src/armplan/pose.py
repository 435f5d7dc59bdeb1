"""Rigid-body poses: position [m] and orientation, in a stated frame.

A :class:`Pose` is immutable and validated. It converts between the representations users hold:
position + quaternion **(w, x, y, z)**, rotation matrix, ZYX/ZYZ Euler angles, roll-pitch-yaw
and the 4×4 homogeneous matrix. Angle conventions and gimbal-lock behaviour are documented in
:mod:`armplan.rotations`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import rotations as rot
from ._checks import as_array, frozen
from .errors import InvalidArgumentError, ShapeError

__all__ = ["Pose", "PoseError"]


def _vec3(position: ArrayLike) -> NDArray[np.float64]:
    return as_array(position, (3,), "position")


class PoseError(NamedTuple):
    """Difference between two poses: translation [m] and rotation angle [rad]."""

    position_m: float
    rotation_rad: float


@dataclass(frozen=True, eq=False)
class Pose:
    """A pose: ``position`` (3,) [m] and ``rotation`` (3, 3), the frame's axes in the parent.

    ``Pose(position, rotation)`` checks shapes, finiteness and that ``rotation`` is a proper
    rotation (orthonormal within 1e-3, det +1; a rounded one is projected onto the nearest
    rotation). Arrays are stored read-only.
    Compose with ``a @ b`` (``a`` then ``b`` expressed in ``a``), invert with :meth:`inverse`.
    """

    position: NDArray[np.float64]
    rotation: NDArray[np.float64] = field(default_factory=lambda: np.eye(3))

    def __post_init__(self) -> None:
        p = as_array(self.position, (3,), "position")
        R = rot.check_rotation(self.rotation)
        object.__setattr__(self, "position", frozen(p))
        object.__setattr__(self, "rotation", frozen(R))

    @classmethod
    def _trusted(cls, position: NDArray[np.float64], rotation: NDArray[np.float64]) -> Pose:
        """A Pose from arrays already known to be valid (FK output, products of poses).

        Skips the checks (they cost ~25 µs, more than FK itself); still stores read-only copies.
        """
        pose = object.__new__(cls)
        object.__setattr__(pose, "position", frozen(position))
        object.__setattr__(pose, "rotation", frozen(rotation))
        return pose

    # constructors ---------------------------------------------------------------------------
    @classmethod
    def identity(cls) -> Pose:
        """The identity pose."""
        return cls._trusted(np.zeros(3), np.eye(3))

    @classmethod
    def from_quaternion(cls, position: ArrayLike, wxyz: ArrayLike, normalize: bool = False) -> Pose:
        """Pose from position [m] and a unit quaternion **(w, x, y, z)** (scalar first); a
        norm within 1e-3 of 1 (a quaternion printed to four decimals) is rescaled silently.

        Raises:
            QuaternionError: zero quaternion, or norm off 1 by more than 1e-3 without
                ``normalize=True``.
        """
        return cls(_vec3(position), rot.matrix_from_quaternion(wxyz, normalize=normalize))

    @classmethod
    def from_rotation(cls, position: ArrayLike, rotation: ArrayLike) -> Pose:
        """Pose from position [m] and a (3, 3) rotation matrix."""
        return cls(_vec3(position), as_array(rotation, (3, 3), "rotation"))

    @classmethod
    def from_matrix(cls, matrix: ArrayLike) -> Pose:
        """Pose from a 4×4 homogeneous transform (last row must be ``[0, 0, 0, 1]``)."""
        T = as_array(matrix, (4, 4), "homogeneous matrix")
        if np.max(np.abs(T[3] - [0.0, 0.0, 0.0, 1.0])) > 1e-12:
            raise InvalidArgumentError(
                f"homogeneous matrix must end with the row [0, 0, 0, 1], got {T[3].tolist()}"
            )
        return cls(T[:3, 3], T[:3, :3])

    @classmethod
    def from_euler(cls, position: ArrayLike, angles: ArrayLike, order: str = "ZYX") -> Pose:
        """Pose from position [m] and Euler angles [rad]: ``"ZYX"`` = Rz(a)Ry(b)Rx(c),
        ``"ZYZ"`` = Rz(a)Ry(b)Rz(c)."""
        return cls(_vec3(position), rot.matrix_from_euler(angles, order))

    @classmethod
    def from_rpy(cls, position: ArrayLike, rpy: ArrayLike) -> Pose:
        """Pose from position [m] and roll, pitch, yaw [rad] (URDF: Rz(yaw)Ry(pitch)Rx(roll))."""
        r, p, y = as_array(rpy, (3,), "rpy")
        return cls(_vec3(position), rot.matrix_from_euler((y, p, r), "ZYX"))

    @classmethod
    def from_xyzquat_pinocchio(cls, xyzquat: ArrayLike) -> Pose:
        """Pose from Pinocchio's 7-vector ``(x, y, z, qx, qy, qz, qw)`` (quaternion LAST)."""
        v = as_array(xyzquat, (7,), "xyzquat (x, y, z, qx, qy, qz, qw)")
        return cls.from_quaternion(v[:3], rot.xyzw_to_wxyz(v[3:]))

    # accessors ------------------------------------------------------------------------------
    @property
    def quaternion_wxyz(self) -> NDArray[np.float64]:
        """Orientation as a unit quaternion **(w, x, y, z)** with ``w >= 0``."""
        return rot.quaternion_from_matrix(self.rotation)

    @property
    def matrix(self) -> NDArray[np.float64]:
        """The 4×4 homogeneous transform."""
        T = np.eye(4)
        T[:3, :3] = self.rotation
        T[:3, 3] = self.position
        return T

    def euler(self, order: str = "ZYX") -> NDArray[np.float64]:
        """Euler angles ``(a, b, c)`` [rad] in ``order``; at gimbal lock ``c = 0``."""
        return rot.euler_from_matrix(self.rotation, order)

    @property
    def rpy(self) -> NDArray[np.float64]:
        """Roll, pitch, yaw [rad] (URDF convention); at pitch = ±π/2 roll = 0."""
        yaw, pitch, roll = rot.euler_from_matrix(self.rotation, "ZYX")
        return np.array([roll, pitch, yaw])

    # algebra --------------------------------------------------------------------------------
    def __matmul__(self, other: Pose) -> Pose:
        if not isinstance(other, Pose):
            return NotImplemented
        return Pose._trusted(
            self.position + self.rotation @ other.position, self.rotation @ other.rotation
        )

    def inverse(self) -> Pose:
        """The inverse transform."""
        Rt = self.rotation.T
        return Pose._trusted(-Rt @ self.position, Rt)

    def transform_points(self, points: ArrayLike) -> NDArray[np.float64]:
        """Map points (N, 3) or (3,) from this frame into the parent frame."""
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim not in (1, 2) or pts.shape[-1] != 3:
            raise ShapeError(f"points must be (3,) or (N, 3), got shape {pts.shape}")
        return pts @ self.rotation.T + self.position

    def error(self, other: Pose) -> PoseError:
        """Translation error ``|p_a - p_b|`` [m] and the angle of ``R_a^T R_b`` [rad]."""
        if not isinstance(other, Pose):
            raise InvalidArgumentError(
                f"error() compares two Poses, got {type(other).__name__} (Pose.from_matrix for "
                "a 4×4 array)"
            )
        return PoseError(
            float(np.linalg.norm(self.position - other.position)),
            rot.rotation_angle(self.rotation.T @ other.rotation),
        )

    def isclose(self, other: Pose, position_tol: float = 1e-9, rotation_tol: float = 1e-9) -> bool:
        """True when both errors are within the tolerances [m], [rad]."""
        err = self.error(other)
        return err.position_m <= position_tol and err.rotation_rad <= rotation_tol

    def __repr__(self) -> str:
        p = ", ".join(f"{v:.6g}" for v in self.position)
        q = ", ".join(f"{v:.6g}" for v in self.quaternion_wxyz)
        return f"Pose(position=[{p}], quaternion_wxyz=[{q}])"
