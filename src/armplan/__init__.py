"""armplan: kinematics and motion planning for robot manipulators.

Quick start::

    import armplan
    robot = armplan.load_robot("irb120")
    pose = robot.fk([0, 0, 0, 0, 0, 0])          # tool0 in the base frame
    result = armplan.ik.solve(robot, pose, solver="clik", seed=0)

Conventions: SI units (m, rad); quaternions ordered (w, x, y, z); poses in the base frame.
"""

from typing import TYPE_CHECKING, Any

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

if TYPE_CHECKING:
    from . import ik
    from .ik import IKResult, IKStatus
    from .pose import Pose, PoseError
    from .robot import FKBatch, Robot, available_robots, load_robot

# the rest loads on first use (PEP 562): ``import armplan`` is light, so the command can set
# up its Ctrl-C handling before numpy, Pinocchio and numba load (see armplan._entry)
_LAZY = {
    "ik": ("armplan.ik", None),
    "IKResult": ("armplan.ik", "IKResult"),
    "IKStatus": ("armplan.ik", "IKStatus"),
    "Pose": ("armplan.pose", "Pose"),
    "PoseError": ("armplan.pose", "PoseError"),
    "FKBatch": ("armplan.robot", "FKBatch"),
    "Robot": ("armplan.robot", "Robot"),
    "available_robots": ("armplan.robot", "available_robots"),
    "load_robot": ("armplan.robot", "load_robot"),
}


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'armplan' has no attribute {name!r}")
    import importlib

    module_name, attribute = _LAZY[name]
    module = importlib.import_module(module_name)
    value = module if attribute is None else getattr(module, attribute)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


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
