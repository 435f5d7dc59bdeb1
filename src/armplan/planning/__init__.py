"""Planning on armplan scenes through OMPL: joint spaces, motion validation, queries."""

from .checks import MAX_STEP_M, MotionChecker, PathCheck, revalidate
from .grid import PlanningGrid, conservative_grid
from .ompl_planners import OMPL_PLANNERS, make_ompl_planner
from .plan import PlanResult, plan, require_free
from .registry import (
    available_planners,
    make_planner,
    planner_supports,
    register_planner,
    unsupported_reason,
)
from .space import JointSpace, sweep_radii

__all__ = [
    "MAX_STEP_M",
    "OMPL_PLANNERS",
    "JointSpace",
    "MotionChecker",
    "PathCheck",
    "PlanResult",
    "PlanningGrid",
    "available_planners",
    "conservative_grid",
    "make_ompl_planner",
    "make_planner",
    "plan",
    "planner_supports",
    "register_planner",
    "require_free",
    "revalidate",
    "sweep_radii",
    "unsupported_reason",
]
