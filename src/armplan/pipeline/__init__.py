"""Plan to a pose: all IK solutions → the collision-free ones → a plan → a timed trajectory
(:func:`plan_to_pose`); the trajectory by TOPP-RA (:func:`time_parameterise`)."""

from .goals import GOAL_CLASSES, GoalSolution, classify
from .run import ACCELERATION_PER_VELOCITY, CHOICES, STATUSES, PipelineResult, plan_to_pose
from .trajectory import Trajectory, time_parameterise

__all__ = [
    "ACCELERATION_PER_VELOCITY",
    "CHOICES",
    "GOAL_CLASSES",
    "STATUSES",
    "GoalSolution",
    "PipelineResult",
    "Trajectory",
    "classify",
    "plan_to_pose",
    "time_parameterise",
]
