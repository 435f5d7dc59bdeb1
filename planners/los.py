"""The Line-Of-Sight (LOS) planners, as searches on a :class:`~armplan.planning.checks.Checker`.

All of them walk from the start in steps of ``step`` (rad or m, the joint space's units), each
step along a free segment (a *sight line*), and stop with success when the segment from where
they stand to the goal is free. Segments are straight lines in joint coordinates (on a circle
joint they may cross ±π); the parts of a segment beyond a bounded joint's limits are ignored
(the segment is cut where it leaves them), and a segment whose part inside is shorter than
``step`` is not a way to go.

``published`` — the thesis's method in 2-D, reproduced as published. With α₀ the slope angle of
the start→goal segment and L its length: when the sight line to the goal is blocked, rotate the
candidate segment (length L) about the current point by a further ε·π/100 and test again until a
rotated one is free; the rotation accumulates from α₀ over the whole run and is never reset; its
sense is counter-clockwise when the start→goal slope is positive (or zero or infinite),
clockwise when negative. Reading "a further ε·π/100" literally, every blocked sight line turns
the heading at least once. The method has no memory: it stops with "cycle" when it comes back to
a cell it stood in (cells of half a step) with the same heading (to half a turn increment), which
it would then repeat (to that resolution) forever; with "stalled" when a full turn finds no free
segment.

``nd`` (LOSnD, any dimension) — the rotation is re-measured from the current→goal direction u at
every step: candidates in rings of growing angle φ_k = k·ε·π/100 about u, in each plane spanned
by u and a direction of an orthonormal basis of u's complement, both senses (2·(n−1) per ring;
in 2-D the two senses of LOS's rotation), segments reaching ``lookahead`` steps ahead (10 by
default; the distance to the goal when nearer): a free direction need not see as far as the
goal, and each step then fully checks a short segment rather than one as long as the way left. The
rings of a batch are tested in one call (:meth:`Checker.segments_free`), in order: ring by
ring, within a ring the one nearest the previous heading first; the first free candidate wins.
Stops with "cycle" when it stands in a cell (1/2 step) for the third time, "stalled" when no
ring up to φ = π has a free candidate.

``star`` (LOS*) — ``nd`` with a memory: a step never ends in a cell it has stood in (the goal is
reached by the sight line, not by a step), so it cannot cycle; it stops "stalled" in a dead end.

Why our own code: no library ships LOS. Its cost is the collision checks, which are batched.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from armplan.angles import TWO_PI
from armplan.errors import InvalidArgumentError
from armplan.planning.checks import Checker
from armplan.planning.grid_checks import GridChecker

from . import los_kernel as kernel

__all__ = [
    "LOS_VARIANTS",
    "PARAMETER_RULES",
    "LOSTrace",
    "check_parameter",
    "compile_kernels",
    "los_search",
]

LOS_VARIANTS = ("published", "nd", "star")
# name → (valid?, what is valid): one rule for los_search and the planners' parameters
PARAMETER_RULES: dict[str, tuple[Callable[[float], bool], str]] = {
    "step": (lambda v: math.isfinite(v) and v > 0, "> 0"),
    # 0.01 at least: a full turn is then 20,000 candidate sight lines
    "epsilon": (lambda v: math.isfinite(v) and 0.01 <= v <= 100, "in [0.01, 100]"),
    "max_steps": (lambda v: math.isfinite(v) and v == int(v) and v >= 1, "a whole number >= 1"),
    "lookahead": (lambda v: math.isfinite(v) and v >= 1, ">= 1 (steps)"),
    "patience": (lambda v: math.isfinite(v) and v == int(v) and v >= 1, "a whole number >= 1"),
}


def check_parameter(name: str, value: float, owner: str = "LOS") -> None:
    """InvalidArgumentError unless ``value`` is valid for the LOS parameter ``name``."""
    valid, what = PARAMETER_RULES[name]
    if not valid(float(value)):
        raise InvalidArgumentError(f"{owner} parameter {name}={value!r}: expected {what}")


BATCH_TURNS = 8  # published LOS: rotations tested per batched call
SLICE = 256  # published LOS on a grid: segments the kernel tests between two polls of stop()
RING_BATCHES = (2, 8, 32)  # LOSnD / LOS*: rings per batched call, then 32 at a time


@dataclass
class LOSTrace:
    """What one LOS search did.

    Attributes:
        status: "solved", "stalled" (no free way on), "cycle" (it would repeat forever),
            "budget" (``max_steps`` steps taken), "timeout".
        path: the points it stood on, start first (and the goal last when solved).
        reason: a sentence on why it stopped.
        batches: the candidate segments tested, in order, as (origins (m, dof),
            displacements (m, dof), free (m,)) per batched call (per slice of the compiled
            grid walk); :meth:`segments` joins them.
    """

    status: str = "timeout"
    path: list[NDArray[np.float64]] = field(default_factory=list)
    reason: str = ""
    batches: list[tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]] = field(
        default_factory=list
    )

    def segments(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
        """Every segment tested (the rotated sight lines of the figures): origins (m, dof),
        displacements (m, dof) and which were free (m,)."""
        if not self.batches:
            dof = len(self.path[0]) if self.path else 0
            return np.zeros((0, dof)), np.zeros((0, dof)), np.zeros(0, dtype=bool)
        origins, moves, free = zip(*self.batches, strict=True)
        return np.concatenate(origins), np.concatenate(moves), np.concatenate(free)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    @property
    def explored(self) -> int:
        """States the search explored: the points it stood on and the candidate ends tested."""
        return len(self.path) + sum(len(f) for _, _, f in self.batches)


def los_search(
    checker: Checker,
    start: NDArray[np.float64],
    goal: NDArray[np.float64],
    *,
    variant: str = "published",
    step: float,
    epsilon: float = 1.0,
    max_steps: int = 10_000,
    lookahead: float = 10.0,
    patience: int | None = None,
    stop: Callable[[], bool] = lambda: False,
) -> LOSTrace:
    """Walk from ``start`` towards ``goal`` with the LOS ``variant`` (one of
    :data:`LOS_VARIANTS`, see the module doc) on ``checker``'s validity; ``stop()`` is polled
    every step and between candidate batches (a time limit; published LOS on a grid checker
    polls between slices of :data:`SLICE` tested segments). LOSnD's and LOS*'s candidate
    segments reach ``lookahead`` steps ahead (or to the goal's distance, if nearer). With
    ``patience``, the walk also stops ("stalled") when that many steps have not brought it
    half a step nearer the goal than it has been. Raises InvalidArgumentError for a bad variant
    or parameter."""
    if variant not in LOS_VARIANTS:
        raise InvalidArgumentError(
            f"unknown LOS variant {variant!r}; variants: {', '.join(LOS_VARIANTS)}"
        )
    space = checker.space
    dof = len(space.lower)
    if variant == "published" and dof != 2:
        raise InvalidArgumentError(f"published LOS works in 2-D; this space has {dof} joints")
    given = {"step": step, "epsilon": epsilon, "max_steps": max_steps, "lookahead": lookahead}
    if patience is not None:
        given["patience"] = patience
    for name, value in given.items():
        check_parameter(name, value)
    if variant == "published" and isinstance(checker, GridChecker):
        return _grid_walk(checker, start, goal, step, epsilon, max_steps, patience, stop)
    walk = _Walk(checker, np.asarray(start, float), np.asarray(goal, float), step, epsilon)
    walk.lookahead = lookahead * step
    walk.stop = stop
    turn = _published_turn if variant == "published" else _ring_turn
    memory = variant == "star"
    nearest, since = walk.length, 0
    for _ in range(max_steps):
        if stop():
            walk.trace.reason = "the time limit was reached"
            return walk.trace
        if walk.sight_to_goal():
            return walk.trace
        move = turn(walk, memory)
        if move is None:
            return walk.trace
        if walk.advance(move, variant):
            return walk.trace
        if patience is None:
            continue
        gap = float(np.linalg.norm(walk.space.difference(walk.current, walk.goal)))
        nearest, since = (gap, 0) if gap < nearest - step / 2 else (nearest, since + 1)
        if since >= patience:
            walk.finish("stalled", f"{patience} steps brought it no nearer the goal")
            return walk.trace
    if not walk.sight_to_goal():
        walk.finish("budget", f"{max_steps} steps taken without reaching the goal")
    return walk.trace


def compile_kernels(checker: Checker) -> None:
    """Compile (or load from numba's cache) the grid walk of :mod:`.los_kernel` now when
    ``checker`` is a grid checker: the first call takes seconds on a fresh install, and the
    planners call this when they are made, so that it never lands inside a timed solve."""
    if isinstance(checker, GridChecker) and not _COMPILED:
        here = np.array(checker.space.lower, dtype=np.float64)
        probe = GridChecker(checker.grid, checker.space)  # its counts are thrown away
        _grid_walk(probe, here, here, 1.0, 1.0, 1, None, lambda: False)
        _COMPILED.append(True)


_COMPILED: list[bool] = []  # whether compile_kernels ran in this process


def _grid_walk(
    checker: GridChecker,
    start: NDArray[np.float64],
    goal: NDArray[np.float64],
    step: float,
    epsilon: float,
    max_steps: int,
    patience: int | None,
    stop: Callable[[], bool],
) -> LOSTrace:
    """The published walk on ``checker``'s grid, in :mod:`.los_kernel` (why: see there): the
    trace :class:`_Walk` would give, and the same counts added to ``checker.counts``."""
    space = checker.space
    start = np.array(start, dtype=np.float64)
    goal = np.array(goal, dtype=np.float64)
    offset = space.difference(start, goal)
    length = float(np.linalg.norm(offset))
    walk = (
        *checker.kernel_grid(),
        np.asarray(space.circle, dtype=np.bool_),
        np.asarray(space.lower, dtype=np.float64),
        np.asarray(space.upper, dtype=np.float64),
        goal,
        float(step),
        epsilon * math.pi / 100,  # the turn increment
        math.atan2(offset[1], offset[0]),  # α₀
        -1.0 if offset[0] * offset[1] < 0 else 1.0,  # the sense of rotation
        length,
        int(max_steps),
        -1 if patience is None else int(patience),
    )
    where = np.array([start[0], start[1], 0.0, length])  # point, rotation, nearest gap yet
    counters = np.zeros(kernel.COUNTERS, np.int64)
    memory = kernel.new_memory()
    trace = LOSTrace(path=[start.copy()])
    while counters[kernel.STATUS] == kernel.RUNNING:
        if stop():
            turning = " while it turned" if counters[kernel.TURNING] else ""
            trace.reason = "the time limit was reached" + turning
            break
        origins, moves, free, points = kernel.walk_slice(
            *walk, where, counters, memory, BATCH_TURNS, SLICE
        )
        if len(free):
            trace.batches.append((origins, moves, free))
        trace.path.extend(points)
    endings = {
        kernel.SOLVED: ("solved", "the goal came in sight"),
        kernel.STALLED: ("stalled", "a full turn found no free sight line"),
        kernel.CYCLE: ("cycle", "it came back to a cell it stood in, heading the same way"),
        kernel.BUDGET: ("budget", f"{max_steps} steps taken without reaching the goal"),
        kernel.IMPATIENT: ("stalled", f"{patience} steps brought it no nearer the goal"),
    }
    status = int(counters[kernel.STATUS])
    if status in endings:
        trace.status, trace.reason = endings[status]
    checker.counts.motions += int(counters[kernel.MOTIONS])
    checker.counts.configurations += int(counters[kernel.LOOKED])
    return trace


class _Walk:
    """The state of one search: where it stands, its heading and rotation, what it saw."""

    def __init__(
        self,
        checker: Checker,
        start: NDArray[np.float64],
        goal: NDArray[np.float64],
        step: float,
        epsilon: float,
    ) -> None:
        self.checker, self.space = checker, checker.space
        self._bounded = ~np.asarray(checker.space.circle, dtype=bool)
        self.goal, self.step = goal, step
        self.turn = epsilon * math.pi / 100
        self.current = start.copy()
        self.trace = LOSTrace(path=[start.copy()])
        offset = self.space.difference(start, goal)
        self.length = float(np.linalg.norm(offset))  # L, the start→goal length
        self.alpha0 = math.atan2(offset[1], offset[0]) if len(offset) == 2 else 0.0
        self.sense = -1.0 if offset[0] * offset[1] < 0 else 1.0
        self.rotation = 0.0  # published LOS's accumulated rotation from alpha0
        self.lookahead = math.inf  # LOSnD / LOS*: how far a candidate segment reaches
        self.stop: Callable[[], bool] = lambda: False  # polled between candidate batches
        self.heading: NDArray[np.float64] | None = None
        self.visits: dict[tuple[int, ...], int] = {}  # cells stood in, and how often
        self.headings: set[tuple[int, ...]] = set()  # published LOS: (cell, heading) pairs
        self._visit(start)

    def finish(self, status: str, reason: str) -> None:
        self.trace.status, self.trace.reason = status, reason

    def sight_to_goal(self) -> bool:
        """Whether the goal is in sight; if so, go there."""
        offset = self.space.difference(self.current, self.goal)[None]
        free = self.checker.segments_free(self.current[None], offset)
        self.trace.batches.append((self.current[None].copy(), offset, free))
        free = bool(free[0])
        if free:
            self.trace.path.append(self.goal.copy())
            self.finish("solved", "the goal came in sight")
        return free

    def candidates(
        self, directions: NDArray[np.float64], length: float, memory: bool, least: float
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """Segments (m, dof) of ``length`` along unit ``directions``, cut at the limits, and
        which is the first free one in row order (at most one flag is set: the check stops
        there). Segments shorter than ``least`` are not a way to go. Only the segments the
        check decided (those before the first free one, and it) are recorded."""
        reach = np.minimum(length, self._inside(directions))
        segments = directions * reach[:, None]
        ok = reach >= least * (1 - 1e-12)
        if memory:
            ends = self.space.wrap(
                self.current + np.minimum(self.step, reach)[:, None] * directions
            )
            ok &= np.array([self._cell(e) not in self.visits for e in ends], dtype=bool)
        free = np.zeros(len(directions), dtype=bool)
        if ok.any():
            rows = np.flatnonzero(ok)
            base = np.repeat(self.current[None], len(rows), axis=0)
            verdict = self.checker.segments_free(base, segments[rows], first=True)
            decided = int(np.flatnonzero(verdict)[0]) + 1 if verdict.any() else len(rows)
            free[rows] = verdict
            self.trace.batches.append((base[:decided], segments[rows[:decided]], verdict[:decided]))
        return segments, free

    def advance(self, move: NDArray[np.float64], variant: str) -> bool:
        """Step by ``move`` (a heading times the step, or less where the way is shorter);
        whether the search ended (LOSnD standing in a cell for the third time: a cycle)."""
        self.heading = move / float(np.linalg.norm(move))
        self.current = self.space.wrap(self.current + move)
        self.trace.path.append(self.current.copy())
        if self._visit(self.current) >= 3 and variant == "nd":
            self.finish("cycle", "it stood in the same cell for the third time")
            return True
        return False

    def _cell(self, q: NDArray[np.float64]) -> tuple[int, ...]:
        size = self.step / 2
        return tuple(math.floor(x / size) for x in self.space.wrap(q).tolist())

    def _visit(self, q: NDArray[np.float64]) -> int:
        key = self._cell(q)
        self.visits[key] = self.visits.get(key, 0) + 1
        return self.visits[key]

    def _inside(self, directions: NDArray[np.float64]) -> NDArray[np.float64]:
        """How far (m,) from the current point each unit direction stays within the limits of
        the bounded joints (inf along circle joints)."""
        if not self._bounded.any():
            return np.full(len(directions), np.inf)
        u = directions[:, self._bounded]
        here = self.current[self._bounded]
        limit = np.where(u > 0, self.space.upper[self._bounded], self.space.lower[self._bounded])
        moving = u != 0
        room = np.full(u.shape, np.inf)
        np.divide(limit - here, u, out=room, where=moving)
        return np.asarray(np.maximum(room, 0.0).min(axis=1))


def _published_turn(walk: _Walk, memory: bool) -> NDArray[np.float64] | None:
    """Rotate by further ε·π/100 increments from the accumulated rotation until a segment of
    length L is free (:data:`BATCH_TURNS` increments per batched call); the step to take, or
    None (stalled, or a cycle: the same cell and heading as before)."""
    limit = math.ceil(TWO_PI / walk.turn)
    turned = 0
    while turned < limit:
        if turned and walk.stop():
            walk.trace.reason = "the time limit was reached while it turned"
            return None
        k = np.arange(1, min(BATCH_TURNS, limit - turned) + 1)
        angles = walk.alpha0 + walk.rotation + walk.sense * walk.turn * k
        directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)
        _, free = walk.candidates(directions, walk.length, memory, walk.step)
        if free.any():
            first = int(np.flatnonzero(free)[0])
            walk.rotation += walk.sense * walk.turn * int(k[first])
            key = (*walk._cell(walk.current), _turn_index(walk))
            if key in walk.headings:
                walk.finish("cycle", "it came back to a cell it stood in, heading the same way")
                return None
            walk.headings.add(key)
            return np.asarray(directions[first]) * walk.step
        walk.rotation += walk.sense * walk.turn * len(k)
        turned += len(k)
    walk.finish("stalled", "a full turn found no free sight line")
    return None


def _turn_index(walk: _Walk) -> int:
    """The accumulated heading in units of half an increment, modulo a full turn."""
    per_turn = max(1, round(2 * TWO_PI / walk.turn))
    return round((walk.alpha0 + walk.rotation) % TWO_PI / (walk.turn / 2)) % per_turn


def _ring_turn(walk: _Walk, memory: bool) -> NDArray[np.float64] | None:
    """LOSnD / LOS*: the step along the first free candidate, ring by ring about the
    current→goal direction (see the module doc; nearer the goal than a step, the step is the
    distance); None when no ring up to π has one."""
    offset = walk.space.difference(walk.current, walk.goal)
    distance = float(np.linalg.norm(offset))
    u = offset / distance
    basis = _complement(u)
    rings = math.ceil(math.pi / walk.turn)
    done = 0
    for size in (*RING_BATCHES, *[RING_BATCHES[-1]] * math.ceil(rings / RING_BATCHES[-1])):
        k = np.arange(done + 1, min(done + size, rings) + 1)
        if not len(k):
            break
        if done and walk.stop():
            walk.trace.reason = "the time limit was reached while it turned"
            return None
        phi = np.minimum(k * walk.turn, math.pi)
        perpendicular = np.empty((2 * len(basis), len(u)))
        perpendicular[0::2], perpendicular[1::2] = basis, -basis  # +e_1, -e_1, +e_2, ...
        if walk.heading is not None:  # within a ring, nearest the previous heading first
            perpendicular = perpendicular[
                np.argsort(-(perpendicular @ walk.heading), kind="stable")
            ]
        ring_phi = np.repeat(phi, len(perpendicular))
        directions = np.cos(ring_phi)[:, None] * u + np.sin(ring_phi)[:, None] * np.tile(
            perpendicular, (len(k), 1)
        )
        segments, free = walk.candidates(
            directions, min(distance, walk.lookahead), memory, min(walk.step, distance)
        )
        done += len(k)
        if free.any():
            i = int(np.flatnonzero(free)[0])
            return np.asarray(directions[i]) * min(walk.step, float(np.linalg.norm(segments[i])))
    walk.finish(
        "stalled",
        "no free sight line in any direction"
        + (" that leads to a cell not yet visited" if memory else ""),
    )
    return None


def _complement(u: NDArray[np.float64]) -> NDArray[np.float64]:
    """An orthonormal basis (n-1, n) of the directions perpendicular to the unit ``u``."""
    n = len(u)
    q, _ = np.linalg.qr(np.column_stack([u, np.eye(n)]))
    return np.asarray(q[:, 1:n].T)
