"""armplan's own motion planners (installed as ``armplan.planners``).

Importing this package registers them with :mod:`armplan.planning.registry` (which imports it
by itself the first time a planner is asked for by name): ``astar``, ``ucs``, ``bfs`` and
``greedy`` on the explicit C-space (:mod:`.grid_planner`, searching with :mod:`.grid_search`);
the Line-Of-Sight family ``LOS``, ``LOSnD``, ``LOS*`` and ``LOS+RRTConnect``
(:mod:`.los_planner`, searching with :mod:`.los`); ``RRTC``, RRTConnect compiled with the
clearance kernel (:mod:`.rrtc_planner`, searching with :mod:`.rrtc_kernel`).
"""

from .grid_planner import GridPlanner
from .grid_search import GRID_METHODS, GridSearchResult, grid_search
from .los import LOS_VARIANTS, LOSTrace, los_search
from .los_planner import LOS_PLANNERS, LOSPlanner
from .rrtc_planner import RRTCPlanner

__all__ = [
    "GRID_METHODS",
    "LOS_PLANNERS",
    "LOS_VARIANTS",
    "GridPlanner",
    "GridSearchResult",
    "LOSPlanner",
    "LOSTrace",
    "RRTCPlanner",
    "grid_search",
    "los_search",
]
