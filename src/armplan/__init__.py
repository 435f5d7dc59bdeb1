"""armplan: kinematics and motion planning for robot manipulators.

Quick start::

    import armplan
    robot = armplan.load_robot("irb120")
    pose = robot.fk([0, 0, 0, 0, 0, 0])          # tool0 in the base frame
    result = armplan.ik.solve(robot, pose, solver="clik", seed=0)

Conventions: SI units (m, rad); quaternions ordered (w, x, y, z); poses in the base frame.
"""

from . import ik
from ._version import __version__
from .errors import (
    ArmplanError,
    CollisionSetupError,
    InvalidArgumentError,
    JointLimitError,
    MissingMeshError,
    NonFiniteError,
    PlanningError,
    QuaternionError,
    RotationError,
    ShapeError,
    SRDFError,
    UnknownFrameError,
    UnknownPlannerError,
    UnknownRobotError,
    UnknownSolverError,
    UnsupportedRobotError,
    URDFError,
)
from .ik import IKResult, IKStatus
from .pose import Pose, PoseError
from .robot import FKBatch, Robot, available_robots, load_robot

__all__ = [
    "ArmplanError",
    "CollisionSetupError",
    "FKBatch",
    "IKResult",
    "IKStatus",
    "InvalidArgumentError",
    "JointLimitError",
    "MissingMeshError",
    "NonFiniteError",
    "PlanningError",
    "Pose",
    "PoseError",
    "QuaternionError",
    "Robot",
    "RotationError",
    "SRDFError",
    "ShapeError",
    "URDFError",
    "UnknownFrameError",
    "UnknownPlannerError",
    "UnknownRobotError",
    "UnknownSolverError",
    "UnsupportedRobotError",
    "__version__",
    "available_robots",
    "ik",
    "load_robot",
]
