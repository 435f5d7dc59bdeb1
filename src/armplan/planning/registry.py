"""One registry of planners by name: OMPL's geometric planners and armplan's own.

A factory takes ``(si, world, params)`` — OMPL's SpaceInformation, the
:class:`~armplan.collision.CollisionWorld` the problem lives in, and the parameters given by
name — and returns an ``ob.Planner``, so every planner runs the same way through
``SimpleSetup`` and ``ompl.tools.Benchmark``. armplan's own planners live above this layer, in
``armplan.planners``, and register themselves when it is imported. The registry finds such
packages through the ``armplan.planners`` entry-point group (declared in ``pyproject.toml``;
another package can add planners the same way) the first time it is asked for a name, so the
lower layer never names the higher one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from importlib import metadata
from typing import Any

from ompl import base as ob

from ..collision import CollisionWorld
from ..errors import InvalidArgumentError, UnknownPlannerError
from .ompl_planners import OMPL_PLANNERS, make_ompl_planner
from .space import circle_joints

__all__ = [
    "PLUGIN_GROUP",
    "PlannerFactory",
    "available_planners",
    "make_planner",
    "planner_supports",
    "plans_goal_sets",
    "register_planner",
    "unsupported_reason",
]

PLUGIN_GROUP = "armplan.planners"
PlannerFactory = Callable[[ob.SpaceInformation, CollisionWorld, Mapping[str, Any]], ob.Planner]
Supports = Callable[[CollisionWorld], "str | None"]  # why it cannot plan there, or None
_OURS: dict[str, tuple[PlannerFactory, Supports | None]] = {}
_GOAL_SETS: set[str] = set()  # armplan's planners that plan to a whole goal set at once
# OMPL planners that fail on the compound spaces of robots with circle joints (checked)
INFORMED = ("BITstar", "InformedRRTstar")
PROJECTED = ("KPIECE1", "BKPIECE1", "LBKPIECE1")
CIRCLES = "this robot's full-turn joints make a compound (SO2) space: use another planner"
_LOADED: list[bool] = []


def register_planner(
    name: str,
    factory: PlannerFactory,
    supports: Supports | None = None,
    goal_sets: bool = False,
) -> None:
    """Make ``factory`` available as ``name``; ``supports(world)`` returns why the planner
    cannot plan in ``world``, or None where it can (default: anywhere); ``goal_sets``: the
    planner reads the whole goal set of its problem (the checker's ``goals``), so
    :func:`~armplan.planning.plan.plan` gives it all goals at once rather than one at a time.
    A name already taken is an InvalidArgumentError."""
    if name in OMPL_PLANNERS or name in _OURS:
        raise InvalidArgumentError(f"planner name {name!r} is taken; choose another")
    _OURS[name] = (factory, supports)
    if goal_sets:
        _GOAL_SETS.add(name)


def plans_goal_sets(name: str) -> bool:
    """Whether armplan's planner ``name`` plans to a whole goal set at once (see
    :func:`register_planner`)."""
    _load_plugins()
    return name in _GOAL_SETS


def _load_plugins() -> None:
    if _LOADED:
        return
    for entry in metadata.entry_points(group=PLUGIN_GROUP):
        try:
            entry.load()
        except ImportError as exc:
            raise UnknownPlannerError(
                f"planner plugin {entry.name!r} ({entry.value}) failed to load: {exc}"
            ) from exc
    _LOADED.append(True)


def unsupported_reason(name: str, world: CollisionWorld) -> str | None:
    """Why the planner ``name`` cannot plan in ``world``, or None where it can."""
    _load_plugins()
    if name in _OURS:
        supports = _OURS[name][1]
        return None if supports is None else supports(world)
    if name in OMPL_PLANNERS and circle_joints(world.robot).any():
        if name in INFORMED:
            return f"{name}'s informed sampler needs a RealVector state space; {CIRCLES}"
        if name in PROJECTED:
            return f"{name} needs a projection, which OMPL lacks here; {CIRCLES}"
    return None


def planner_supports(name: str, world: CollisionWorld) -> bool:
    """Whether the planner ``name`` can plan in ``world`` (see :func:`unsupported_reason`)."""
    return unsupported_reason(name, world) is None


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
    reason = unsupported_reason(name, world) if name in (*_OURS, *OMPL_PLANNERS) else None
    if reason is not None:
        raise InvalidArgumentError(reason)
    if name in _OURS:
        return _OURS[name][0](si, world, dict(params or {}))
    if name in OMPL_PLANNERS:
        return make_ompl_planner(name, si, params)
    raise UnknownPlannerError(
        f"unknown planner {name!r}; planners: {', '.join(available_planners())}"
    )
