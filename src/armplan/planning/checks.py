"""Validity of states and motions for OMPL, from a :class:`~armplan.collision.CollisionWorld`.

A motion between two configurations is checked at states close enough that no point of the robot
moves more than ``max_step_m`` between two of them (the sweep bound of
:mod:`armplan.planning.space`), each with a security margin of ``max_step_m / 2``: every
configuration of the motion lies within half a step of a checked state, so it moves no robot
point more than that margin from where the check saw it free — the whole motion is free, not
only its samples (no board of any thickness is crossed, no corner clipped). Self pairs get twice
the margin (both links move; :class:`~armplan.collision.CollisionWorld`'s ``margin``). The
price: a start or goal nearer than half a step to a collision cannot be left or reached, and
:func:`~armplan.planning.plan.require_free` says so. The states are checked coarse to fine in
batched collision calls: one Python callback per motion instead of one per state. Every path a
planner returns is checked again (:func:`revalidate`) state by state and motion by motion at
half the step, without the margin, one configuration at a time.
"""

from __future__ import annotations

import abc
import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from ..collision import CollisionWorld
from .space import JointSpace, sweep_radii

__all__ = ["MAX_STEP_M", "CheckCounts", "Checker", "MotionChecker", "PathCheck", "revalidate"]

MAX_STEP_M = 0.005  # [m] the most any robot point moves between two checked states


@dataclass
class CheckCounts:
    """Collision work of one query: single states, motions, and configurations checked."""

    states: int = 0
    motions: int = 0
    configurations: int = 0


class Checker(abc.ABC):
    """What OMPL asks of a problem — is this state free, is this motion free — answered by
    ``state_free`` and ``motion_free`` of a subclass, with ``counts`` of the work."""

    space: JointSpace
    counts: CheckCounts

    @abc.abstractmethod
    def state_free(self, q: NDArray[np.float64]) -> bool:
        """Whether configuration ``q`` (dof,) is free."""

    @abc.abstractmethod
    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        """Whether every configuration of the straight joint-space motion a → b is free."""

    def validity_function(self) -> Callable[[ob.State], bool]:
        space = self.space

        def valid(state: ob.State) -> bool:
            return self.state_free(space.to_array(state))

        return valid

    def motion_validator(self, si: ob.SpaceInformation) -> ob.MotionValidator:
        return _MotionValidator(si, self)


@dataclass
class MotionChecker(Checker):
    """States and motions of ``world``'s robot; ``max_step_m`` as in the module doc."""

    world: CollisionWorld
    space: JointSpace
    max_step_m: float = MAX_STEP_M
    counts: CheckCounts = field(default_factory=CheckCounts)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.max_step_m) and self.max_step_m > 0):
            from ..errors import InvalidArgumentError

            raise InvalidArgumentError(f"max_step_m must be > 0 m, got {self.max_step_m}")
        self.radii = sweep_radii(self.world.robot, self.world.geometry)
        self.swept = self.world.expanded(self.max_step_m / 2)

    def steps(self, a: NDArray[np.float64], b: NDArray[np.float64], max_step_m: float) -> int:
        """Intervals a → b needs so that no robot point moves more than ``max_step_m``."""
        sweep = float(np.abs(self.space.difference(a, b)) @ self.radii)
        return max(1, math.ceil(sweep / max_step_m))

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        within = bool(np.all((q >= self.space.lower - 1e-12) & (q <= self.space.upper + 1e-12)))
        return within and not self.world.in_collision(q)

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        """Whether the whole motion a → b is free: its states, ends included, are free with
        the margin of half a step (see the module doc)."""
        self.counts.motions += 1
        steps = self.steps(a, b, self.max_step_m)
        delta = self.space.difference(a, b)
        # coarse to fine (bisection order), in growing batches: a blocked motion, the common
        # case while a tree grows, is usually rejected by its first few states; only the
        # states of a batch are interpolated
        order = _bisection_order(steps + 1)
        done = 0
        for size in (8, 56, len(order)):
            t = order[done : done + size] / steps
            if not len(t):
                break
            chunk = self.space.wrap(a + t[:, None] * delta)
            self.counts.configurations += len(chunk)
            if self.swept.in_collision_batch(chunk, 2).any():
                return False
            done += size
        return True


@functools.lru_cache(maxsize=1024)
def _bisection_order(n: int) -> NDArray[np.intp]:
    """Indices 0..n-1 with the last (the motion's end) first, then by halving intervals
    (read-only: cached, motions of one length share it)."""
    if n <= 2:
        small = np.arange(n)[::-1].copy()
        small.setflags(write=False)
        return small
    # key: the trailing zeros of (i + 1) in binary, largest first: midpoints before quarters
    i = np.arange(1, n + 1)
    level = np.zeros(n, dtype=np.int64)
    rest = i.copy()
    while True:
        even = (rest % 2 == 0) & (rest > 0)
        if not even.any():
            break
        level[even] += 1
        rest[even] //= 2
    order = np.lexsort((i, -level))
    last = n - 1
    out = np.concatenate([[last], order[order != last]]).astype(np.intp)
    out.setflags(write=False)
    return out


class _MotionValidator(ob.MotionValidator):
    """OMPL's motion checks answered by one batched collision call per motion."""

    def __init__(self, si: ob.SpaceInformation, checker: Checker) -> None:
        super().__init__(si)
        self._checker = checker

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:
        space = self._checker.space
        return self._checker.motion_free(space.to_array(s1), space.to_array(s2))


@dataclass(frozen=True)
class PathCheck:
    """Outcome of :func:`revalidate`: the first bad state or motion, if any."""

    valid: bool
    configurations: int
    bad_state: int | None = None
    bad_motion: int | None = None


def revalidate(checker: MotionChecker, path: NDArray[np.float64]) -> PathCheck:
    """Check every state of ``path`` (k, dof) and every motion between consecutive states at
    half the planning step, one configuration at a time (not the batch the planner used)."""
    world, space = checker.world, checker.space
    n = 0
    for i, q in enumerate(path):
        n += 1
        if world.in_collision(q) or not np.all(
            (q >= space.lower - 1e-9) & (q <= space.upper + 1e-9)
        ):
            return PathCheck(False, n, bad_state=i)
    for i, (a, b) in enumerate(itertools.pairwise(path)):
        for q in space.interpolate(a, b, checker.steps(a, b, checker.max_step_m / 2))[1:-1]:
            n += 1
            if world.in_collision(q):
                return PathCheck(False, n, bad_motion=i)
    return PathCheck(True, n)
