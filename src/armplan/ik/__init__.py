"""Inverse kinematics: ``armplan.ik.solve(robot, target, solver=...)`` and the solvers.

Solvers register by name (:func:`register_solver`); importing this package registers the
built-in ones.
"""

from . import clik as _clik  # noqa: F401  (registers "clik")
from . import opw as _opw  # noqa: F401  (registers "opw")
from . import sir as _sir  # noqa: F401  (registers "sir")
from .base import (
    IKProblem,
    IKResult,
    IKStats,
    IKStatus,
    SolutionFamily,
    available_solvers,
    register_solver,
    solve,
    solve_many,
)
from .clik import CLIKOptions
from .mask import MASKS
from .opw import OPWOptions
from .sir import SIROptions

__all__ = [
    "MASKS",
    "CLIKOptions",
    "IKProblem",
    "IKResult",
    "IKStats",
    "IKStatus",
    "OPWOptions",
    "SIROptions",
    "SolutionFamily",
    "available_solvers",
    "register_solver",
    "solve",
    "solve_many",
]
