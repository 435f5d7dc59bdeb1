"""armplan's own motion planners (installed as ``armplan.planners``).

Importing this package registers them with :mod:`armplan.planning.registry` (which imports it
by itself the first time a planner is asked for by name): ``astar``, ``ucs``, ``bfs`` and
``greedy`` on the explicit C-space (:mod:`.grid_planner`, searching with :mod:`.grid_search`).
"""

from .grid_planner import GridPlanner
from .grid_search import GRID_METHODS, GridSearchResult, grid_search

__all__ = ["GRID_METHODS", "GridPlanner", "GridSearchResult", "grid_search"]
