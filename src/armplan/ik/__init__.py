"""Inverse kinematics: ``armplan.ik.solve(robot, target, solver=...)`` and the solvers.

Solvers register by name (:func:`register_solver`); importing this package registers the
built-in ones.
"""

from . import clik as _clik  # noqa: F401  (registers "clik")
from .base import (
    IKProblem,
    IKResult,
    IKStats,
    IKStatus,
    available_solvers,
    register_solver,
    solve,
)
from .clik import CLIKOptions

__all__ = [
    "CLIKOptions",
    "IKProblem",
    "IKResult",
    "IKStats",
    "IKStatus",
    "available_solvers",
    "register_solver",
    "solve",
]
