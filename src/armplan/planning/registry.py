"""One registry of planners by name: OMPL's geometric planners and armplan's own.

A factory takes ``(si, world, params)`` — OMPL's SpaceInformation, the
:class:`~armplan.collision.CollisionWorld` the problem lives in, and the parameters given by
name — and returns an ``ob.Planner``, so every planner runs the same way through
``SimpleSetup`` and ``ompl.tools.Benchmark``. armplan's own planners live above this layer, in
``armplan.planners``, and register themselves when it is imported; the registry imports it the
first time it is asked for a name (plugin discovery, as entry points would do), so the lower
layer never names them.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any

from ompl import base as ob

from ..collision import CollisionWorld
from ..errors import UnknownPlannerError
from .ompl_planners import OMPL_PLANNERS, make_ompl_planner

__all__ = ["PlannerFactory", "available_planners", "make_planner", "register_planner"]

PlannerFactory = Callable[[ob.SpaceInformation, CollisionWorld, Mapping[str, Any]], ob.Planner]
_OURS: dict[str, PlannerFactory] = {}
_PLUGINS = ["armplan.planners"]


def register_planner(name: str, factory: PlannerFactory) -> None:
    """Make ``factory`` available as ``name`` (an OMPL planner's name cannot be taken)."""
    if name in OMPL_PLANNERS:
        raise UnknownPlannerError(f"{name!r} is an OMPL planner's name; choose another")
    _OURS[name] = factory


def _load_plugins() -> None:
    while _PLUGINS:
        importlib.import_module(_PLUGINS.pop())


def available_planners() -> tuple[str, ...]:
    """armplan's planners, then OMPL's."""
    _load_plugins()
    return (*_OURS, *OMPL_PLANNERS)


def make_planner(
    name: str,
    si: ob.SpaceInformation,
    world: CollisionWorld,
    params: Mapping[str, Any] | None = None,
) -> ob.Planner:
    """The planner ``name`` on ``si`` for ``world`` with ``params``."""
    _load_plugins()
    if name in _OURS:
        return _OURS[name](si, world, dict(params or {}))
    if name in OMPL_PLANNERS:
        return make_ompl_planner(name, si, params)
    raise UnknownPlannerError(
        f"unknown planner {name!r}; planners: {', '.join(available_planners())}"
    )
