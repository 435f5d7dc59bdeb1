"""Planning on armplan scenes through OMPL: joint spaces, motion validation, queries."""

from .checks import (
    CONTACT_M,
    Checker,
    MotionChecker,
    PathCheck,
    SpaceInformationChecker,
    checker_of,
    motion_checker_of,
    revalidate,
    set_batch_threads,
)
from .grid import PlanningGrid, conservative_grid
from .ompl_planners import OMPL_PLANNERS, make_ompl_planner
from .plan import PlanningContext, PlanResult, free_status, plan, require_free
from .registry import (
    available_planners,
    make_planner,
    planner_supports,
    register_planner,
    unsupported_reason,
)
from .space import JointSpace, sweep_radii

__all__ = [
    "CONTACT_M",
    "OMPL_PLANNERS",
    "Checker",
    "JointSpace",
    "MotionChecker",
    "PathCheck",
    "PlanResult",
    "PlanningContext",
    "PlanningGrid",
    "SpaceInformationChecker",
    "available_planners",
    "checker_of",
    "conservative_grid",
    "free_status",
    "make_ompl_planner",
    "make_planner",
    "motion_checker_of",
    "plan",
    "planner_supports",
    "register_planner",
    "require_free",
    "revalidate",
    "set_batch_threads",
    "sweep_radii",
    "unsupported_reason",
]
