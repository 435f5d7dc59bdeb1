"""Robot models: loading URDFs into Pinocchio, kinematics, batched FK, generated arms."""

from .chain import Chain, FKBatch
from .loaders import available_robots, load_robot
from .model import Robot

__all__ = ["Chain", "FKBatch", "Robot", "available_robots", "load_robot"]
