"""OMPL's geometric planners by name, with their parameters set by name.

``params()`` cannot be reached from Python in the ompl 2.0.1 wheel (its ParamSet is not bound),
so a parameter ``name=value`` is applied through the planner's own setter: ``range`` →
``setRange``, ``goal_bias`` → ``setGoalBias``, ``max_nearest_neighbors`` →
``setMaxNearestNeighbors``; values are converted to the type the setter's getter returns.
OMPL's setters take any number (``range=nan`` or ``-1`` was accepted and planned with): a
numeric parameter must be finite and at least 0, and a bias (a probability) at most 1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from ompl import base as ob
from ompl import geometric as og

from ..errors import InvalidArgumentError, UnknownPlannerError

__all__ = ["OMPL_PLANNERS", "make_ompl_planner"]

OMPL_PLANNERS = (
    "RRTConnect",
    "RRT",
    "PRM",
    "PRMstar",
    "RRTstar",
    "InformedRRTstar",
    "BITstar",
    "FMT",
    "KPIECE1",
    "BKPIECE1",
    "LBKPIECE1",
)


def _setter(name: str) -> str:
    return "set" + "".join(part[:1].upper() + part[1:] for part in name.split("_"))


# parameters whose 0 OMPL accepts but that leave the planner unable to work
AT_LEAST_ONE = {
    "max_nearest_neighbors": "must be >= 1: a PRM connects each new state to that many "
    "neighbours (0 ran to the time limit without a word)",
}


def make_ompl_planner(
    name: str, si: ob.SpaceInformation, params: Mapping[str, Any] | None = None
) -> ob.Planner:
    """The OMPL planner ``name`` on ``si`` with ``params`` applied (see the module doc)."""
    if name not in OMPL_PLANNERS:
        raise UnknownPlannerError(
            f"unknown OMPL planner {name!r}; OMPL planners: {', '.join(OMPL_PLANNERS)}"
        )
    planner = getattr(og, name)(si)
    for key, value in (params or {}).items():
        setter = getattr(planner, _setter(key), None)
        if setter is None:
            settable = sorted(
                _param_name(a) for a in dir(planner) if a.startswith("set") and _numeric(planner, a)
            )
            raise InvalidArgumentError(
                f"{name} has no parameter {key!r}; parameters: {', '.join(settable)}"
            )
        getter = _getter(planner, _setter(key))
        current = getter() if getter is not None else None
        try:
            typed = _typed(current, value)
            if key.endswith("bias") and not typed <= 1:
                raise ValueError("a probability must be in [0, 1]")
            if key in AT_LEAST_ONE and not typed >= 1:
                raise ValueError(AT_LEAST_ONE[key])
            setter(typed)
        except (TypeError, ValueError) as exc:
            raise InvalidArgumentError(f"{name} parameter {key}={value!r}: {exc}") from None
    return planner


def _typed(current: Any, value: Any) -> Any:
    """``value`` as the type of the parameter's current value (bool, int, float)."""
    if isinstance(current, bool):
        text = str(value).lower()
        if text not in ("1", "0", "true", "false", "yes", "no", "on", "off"):
            raise ValueError("expected true or false")
        return text in ("1", "true", "yes", "on")
    if isinstance(current, int | float):
        if isinstance(value, bool):
            raise ValueError("expected a number, got a boolean")
        number = float(value)
        if not (math.isfinite(number) and number >= 0):
            raise ValueError("expected a finite number >= 0")
        if isinstance(current, float):
            return number
        if not number.is_integer():
            raise ValueError("expected a whole number")
        return int(number)
    return value


def _numeric(planner: ob.Planner, setter_name: str) -> bool:
    getter = _getter(planner, setter_name)
    try:
        return getter is not None and isinstance(getter(), bool | int | float)
    except TypeError:
        return False


def _getter(planner: ob.Planner, setter_name: str):
    base = setter_name[3:]
    return getattr(planner, "get" + base, None) or getattr(planner, "is" + base, None)


def _param_name(setter_name: str) -> str:
    out: list[str] = []
    for ch in setter_name[3:]:
        if ch.isupper() and out:
            out.append("_")
        out.append(ch.lower())
    return "".join(out)
