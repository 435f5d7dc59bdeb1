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
import os
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from ..collision import CollisionWorld
from .space import JointSpace, sweep_radii

__all__ = [
    "MAX_STEP_M",
    "CheckCounts",
    "Checker",
    "MotionChecker",
    "PathCheck",
    "SpaceInformationChecker",
    "checker_of",
    "decided",
    "revalidate",
    "set_batch_threads",
]

MAX_STEP_M = 0.005  # [m] the most any robot point moves between two checked states
_BATCH_THREADS = [min(2, os.cpu_count() or 1)]


def set_batch_threads(threads: int) -> None:
    """Threads each batched collision call of a :class:`MotionChecker` made from now on uses
    (default: 2, or 1 on a one-core machine; 2 threads beat 1 even on a batch of 8 states:
    37 against 60 µs on the IRB 120). Processes that share the cores lower it, or their
    OpenMP threads fight over the cores."""
    if threads < 1:
        from ..errors import InvalidArgumentError

        raise InvalidArgumentError(f"threads must be >= 1, got {threads}")
    _BATCH_THREADS[0] = int(threads)


MIN_STEP_M = 1e-6  # [m] a finer sweep step is no check at all: 1e-300 overflowed the step count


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
    # the start and goal of the problem this checker serves, when armplan set it up
    # (make_setup): planners read them here, not from OMPL (see planners/inputs.py)
    query: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None

    @abc.abstractmethod
    def state_free(self, q: NDArray[np.float64]) -> bool:
        """Whether configuration ``q`` (dof,) is free."""

    @abc.abstractmethod
    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        """Whether every configuration of the straight joint-space motion a → b is free."""

    def motions_free(self, A: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Whether each motion ``A[i]`` → ``B[i]`` ((m, dof) each) is free, as
        :meth:`motion_free` would answer it."""
        A, B = np.atleast_2d(A), np.atleast_2d(B)
        return self.segments_free(A, self.space.difference(A, B))

    def segments_free(
        self, A: NDArray[np.float64], D: NDArray[np.float64], first: bool = False
    ) -> NDArray[np.bool_]:
        """Whether each straight segment ``A[i]`` → ``A[i] + D[i]`` is free, taken as given
        (a circle joint may turn by more than π: the segment does not take the short way).
        With ``first``, only the first free segment in row order is certain to be reported
        free: the check may stop there (rows after it read False). Subclasses batch the work;
        this one checks motion by motion, in pieces that turn no circle joint by π."""
        A, D = np.atleast_2d(A), np.atleast_2d(D)
        free = np.zeros(len(A), dtype=bool)
        for i, (a, d) in enumerate(zip(A, D, strict=True)):
            turn = np.abs(d[self.space.circle]).max(initial=0.0)
            pieces = max(1, math.ceil(turn / 3.0))
            ends = self.space.wrap(a + np.linspace(0.0, 1.0, pieces + 1)[:, None] * d)
            free[i] = all(self.motion_free(p, q) for p, q in itertools.pairwise(ends))
            if free[i] and first:
                break
        return free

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
    threads: int = field(default_factory=lambda: _BATCH_THREADS[0])

    def __post_init__(self) -> None:
        if not (math.isfinite(self.max_step_m) and self.max_step_m >= MIN_STEP_M):
            from ..errors import InvalidArgumentError

            raise InvalidArgumentError(
                f"max_step_m must be at least {MIN_STEP_M:g} m, got {self.max_step_m}"
            )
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
        # coarse to fine (bisection order), in growing batches: a blocked motion, the common
        # case while a tree grows, is usually rejected by its first few states
        return bool(self.motions_free(a[None], b[None])[0])

    def segments_free(
        self, A: NDArray[np.float64], D: NDArray[np.float64], first: bool = False
    ) -> NDArray[np.bool_]:
        """Many segments (a planner's candidates) at once: each coarse-to-fine batch of
        :meth:`motion_free` gathers the next states of every segment still free into one
        collision call, so m segments cost three calls, not 3·m; only the states of a batch
        are interpolated. With ``first``, the segments that survive the two coarse batches
        are finished one at a time in row order, up to the first free one."""
        A, D = np.atleast_2d(A), np.atleast_2d(D)
        sweep = np.abs(D) @ self.radii
        steps = np.maximum(1, np.ceil(sweep / self.max_step_m)).astype(int).tolist()
        orders = [_bisection_order(n + 1) for n in steps]
        free = np.ones(len(A), dtype=bool)
        coarse = (0, 8), (8, 64)
        for lo, hi in coarse:
            self._check_rows(A, D, steps, orders, free, np.flatnonzero(free), lo, hi)
        if not first:
            self._check_rows(A, D, steps, orders, free, np.flatnonzero(free), 64, None)
            self.counts.motions += len(A)
            return free
        survivors = np.flatnonzero(free)
        for k in range(len(survivors)):
            if self._check_rows(A, D, steps, orders, free, survivors[k : k + 1], 64, None):
                free[survivors[k + 1 :]] = False
                break
        self.counts.motions += decided(free)
        return free

    def _check_rows(
        self,
        A: NDArray[np.float64],
        D: NDArray[np.float64],
        steps: list[int],
        orders: list[NDArray[np.intp]],
        free: NDArray[np.bool_],
        rows: NDArray[np.intp],
        lo: int,
        hi: int | None,
    ) -> bool:
        """Check states ``lo:hi`` (bisection order) of segments ``rows`` in one batch; clear
        ``free`` of those that hit; whether any of ``rows`` is still free."""
        parts = [(i, orders[i][lo:hi] / steps[i]) for i in rows]
        parts = [(i, t) for i, t in parts if len(t)]
        if parts:
            row = np.concatenate([np.full(len(t), i) for i, t in parts])
            t = np.concatenate([t for _, t in parts])
            chunk = self.space.wrap(A[row] + t[:, None] * D[row])
            self.counts.configurations += len(chunk)
            free[np.unique(row[self.swept.in_collision_batch(chunk, self.threads)])] = False
        return bool(free[rows].any())


def decided(free: NDArray[np.bool_]) -> int:
    """Segments a ``first`` check decided: those up to the first free one, or all."""
    hits = np.flatnonzero(free)
    return int(hits[0]) + 1 if len(hits) else len(free)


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

    @property
    def checker(self) -> Checker:
        return self._checker

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:
        space = self._checker.space
        return self._checker.motion_free(space.to_array(s1), space.to_array(s2))


@dataclass
class SpaceInformationChecker(Checker):
    """States and motions answered by OMPL's ``si`` itself (its validity checker and motion
    validator), for problems armplan did not set up."""

    si: ob.SpaceInformation
    space: JointSpace
    counts: CheckCounts = field(default_factory=CheckCounts)

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        return bool(self.si.isValid(self.space.new_state(q)))

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        self.counts.motions += 1
        return bool(self.si.checkMotion(self.space.new_state(a), self.space.new_state(b)))


def checker_of(si: ob.SpaceInformation, space: JointSpace) -> Checker:
    """The :class:`Checker` behind ``si``'s motion validator when it is one of ours (``si``'s
    ``getMotionValidator`` hands back the Python object), so a planner written in Python can
    check many motions in one batched call; else one that asks ``si`` motion by motion."""
    validator = si.getMotionValidator()
    if isinstance(validator, _MotionValidator):
        return validator.checker
    return SpaceInformationChecker(si, space)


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
