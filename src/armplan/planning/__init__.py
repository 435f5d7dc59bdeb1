"""Planning on armplan scenes through OMPL: joint spaces, motion validation, queries."""

from .checks import MAX_STEP_M, MotionChecker, PathCheck, revalidate
from .ompl_planners import OMPL_PLANNERS, make_ompl_planner
from .plan import PlanResult, plan, require_free
from .space import JointSpace, sweep_radii

__all__ = [
    "MAX_STEP_M",
    "OMPL_PLANNERS",
    "JointSpace",
    "MotionChecker",
    "PathCheck",
    "PlanResult",
    "make_ompl_planner",
    "plan",
    "require_free",
    "revalidate",
    "sweep_radii",
]
