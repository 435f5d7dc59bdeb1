"""The armplan exception hierarchy.

Every error armplan raises on purpose derives from :class:`ArmplanError`, so a caller can
catch one type. Messages name what was wrong and what would have been valid.
"""

from __future__ import annotations

__all__ = [
    "ArmplanError",
    "CollisionSetupError",
    "InvalidArgumentError",
    "JointLimitError",
    "MissingDependencyError",
    "MissingMeshError",
    "NonFiniteError",
    "PlanningError",
    "QuaternionError",
    "RotationError",
    "SRDFError",
    "ShapeError",
    "URDFError",
    "UnknownFrameError",
    "UnknownPlannerError",
    "UnknownRobotError",
    "UnknownSolverError",
    "UnsupportedRobotError",
    "ViewerError",
]


class ArmplanError(Exception):
    """Base class of every error raised by armplan."""


class InvalidArgumentError(ArmplanError, ValueError):
    """An argument has a value outside what is accepted (the message says what is valid)."""


class ShapeError(InvalidArgumentError):
    """An array has the wrong shape (the message gives the expected and the actual shape)."""


class NonFiniteError(InvalidArgumentError):
    """An array that must be finite holds NaN or infinity."""


class QuaternionError(InvalidArgumentError):
    """A quaternion is zero or not of unit norm (and normalisation was not asked for)."""


class RotationError(InvalidArgumentError):
    """A matrix given as a rotation is not orthonormal with determinant +1."""


class JointLimitError(InvalidArgumentError):
    """A configuration lies outside the joint limits where the limits matter."""


class UnknownRobotError(ArmplanError, LookupError):
    """A robot name is neither built in nor an example-robot-data robot nor a file."""


class UnknownFrameError(ArmplanError, LookupError):
    """A frame name does not exist in the robot model (the message lists the frames)."""


class UnknownSolverError(ArmplanError, LookupError):
    """An IK solver name is not registered (the message lists the registered ones)."""


class UnknownPlannerError(ArmplanError, LookupError):
    """A planner name is not registered (the message lists the registered ones)."""


class PlanningError(InvalidArgumentError):
    """A planning query cannot be posed: start or goal outside the limits or in collision
    (the message names the joint or the colliding pair)."""


class URDFError(ArmplanError):
    """A URDF file or string could not be read or parsed (carries the parser's message)."""


class SRDFError(URDFError):
    """An SRDF file could not be read or names links the robot does not have."""


class MissingMeshError(URDFError):
    """A mesh referenced by a URDF cannot be found in the file's folder or the package dirs."""


class CollisionSetupError(ArmplanError):
    """A collision world cannot be used as given (a fixed geometry overlaps an obstacle);
    ``pairs`` holds the (link, obstacle) names."""

    pairs: tuple[tuple[str, str], ...] = ()


class UnsupportedRobotError(ArmplanError):
    """The model holds a joint type armplan does not handle (free-flyer, spherical, ...)."""


class MissingDependencyError(ArmplanError, ImportError):
    """An optional dependency is not installed (the message names the package and the extra)."""


class ViewerError(ArmplanError):
    """The meshcat viewer could not start (its server ended at once)."""
