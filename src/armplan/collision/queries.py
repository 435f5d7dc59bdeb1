"""Planning queries stored in a scene file, so that a file is a benchmark problem::

    queries:
      - {name: around, start: [10, -20], goal: [120, 30], degrees: true}
      - {name: short, start: [0.1, 0.2], goal: [0.4, -0.3]}

``start`` and ``goal`` are configurations in the robot's joint order [rad, m]; with
``degrees: true`` the revolute joints are read in degrees (prismatic ones stay in metres).
Both must lie inside the joint limits; whether they collide is decided when planning (the error
then names the colliding pair). Names are unique.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._checks import frozen
from ..errors import ArmplanError
from ..robot.model import Robot

__all__ = ["QUERY_KEYS", "Query", "parse_queries"]

QUERY_KEYS = ("name", "start", "goal", "degrees")


@dataclass(frozen=True)
class Query:
    """A start and a goal configuration (dof,) [rad, m], named."""

    name: str
    start: NDArray[np.float64]
    goal: NDArray[np.float64]


def parse_queries(
    raw: Any, robot: Robot, fail: Callable[[str, str], Exception]
) -> tuple[Query, ...]:
    """The ``queries`` list of a scene; ``fail(where, message)`` makes the error to raise."""
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise fail("queries", f"must be a list of {{name, start, goal}}, got {raw!r}")
    queries: list[Query] = []
    for k, entry in enumerate(raw):
        where = f"queries[{k}]"
        if not isinstance(entry, dict):
            raise fail(where, f"a query must be a mapping, got {entry!r}")
        unknown = sorted(set(entry) - set(QUERY_KEYS))
        if unknown:
            raise fail(where, f"unknown field(s) {unknown}; valid: {', '.join(QUERY_KEYS)}")
        missing = [key for key in ("name", "start", "goal") if key not in entry]
        if missing:
            raise fail(where, f"a query needs field(s) {missing}")
        name = entry["name"]
        if not isinstance(name, str) or not name:
            raise fail(f"{where}.name", f"must be a non-empty string, got {name!r}")
        if any(q.name == name for q in queries):
            raise fail(f"{where}.name", f"{name!r} is used by an earlier query")
        degrees = entry.get("degrees", False)
        if not isinstance(degrees, bool):
            raise fail(f"{where}.degrees", f"must be true or false, got {degrees!r}")
        ends = []
        for key in ("start", "goal"):
            value = entry[key]
            if (
                not isinstance(value, list)
                or len(value) != robot.dof
                or not all(
                    isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                    for v in value
                )
            ):
                raise fail(
                    f"{where}.{key}",
                    f"needs {robot.dof} finite numbers ({', '.join(robot.joint_names)}), "
                    f"got {value!r}",
                )
            q = np.array(value, dtype=np.float64)
            if degrees:
                q = np.where(robot.revolute, np.radians(q), q)
            try:
                ends.append(robot.require_within_limits(q, key, degrees=degrees))
            except ArmplanError as exc:
                raise fail(f"{where}.{key}", str(exc)) from None
        queries.append(Query(name, frozen(ends[0]), frozen(ends[1])))
    return tuple(queries)
